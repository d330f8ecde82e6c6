// The selftest sweep (selftest_sweep.h): every light of the walk, every map, through the
// checks of selftest_checks.h, in parallel with TBB. Lights are cut into fixed chunks whose
// results are merged in chunk order, so the counts and the reproducers kept do not depend on
// the thread count or the scheduling.
#include "selftest_sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace nusselt::selftest {

void Row::merge(const Row& o) {
  if (o.worst_area > worst_area) worst_area_at = o.worst_area_at;
  samples += o.samples;
  for (int i = 0; i < kFlagCount; ++i) flags[i] += o.flags[i];
  worst_area = std::max(worst_area, o.worst_area);
  area_measured += o.area_measured;
  worst_inverse_ratio = std::max(worst_inverse_ratio, o.worst_inverse_ratio);
  worst_outside_ulps = std::max(worst_outside_ulps, o.worst_outside_ulps);
}

Row SweepResult::total() const {
  Row t;
  for (const Row& r : rows) t.merge(r);
  return t;
}

uint64_t SweepResult::failures() const {
  const Row t = total();
  uint64_t n = rejected_bad;
  for (int f = 0; f < kFlagCount; ++f)
    if ((1u << f) & kFailureFlags) n += t.flags[f];
  return n;
}

namespace {

// What one chunk of lights found; merged in chunk order.
struct Partial {
  Row rows[kRows];
  std::vector<std::string> examples[kFlagCount * kRows];
  uint64_t empty = 0, rejected = 0;
};

template <class T>
void sweep_light(const Light<T>& L, uint64_t per_map, uint64_t seed, int max_examples,
                 Partial& out) {
  const Built<T> b = build(L);
  if (!b.cap.valid()) {
    ++out.rejected;
    return;
  }
  if (b.cap.empty()) ++out.empty;
  const bool world = L.kind != Light<T>::local;
  const bool tiny = b.ref.alpha < 1e-4L && !b.ref.hemisphere;
  static const std::vector<Vec2<T>> special = special_points<T>();
  for (int m = 0; m < kMapCount; ++m) {
    Pcg32 rng(seed, uint64_t(m));
    const int ri = row_index(sizeof(T) == 4, m, world);
    Row& row = out.rows[ri];
    for (uint64_t i = 0; i < per_map; ++i) {
      const Vec2<T> u = i < special.size() ? special[i] : random_point(rng, special);
      const bool interior = u.x > T(0.01) && u.x < T(0.99) && u.y > T(0.01) && u.y < T(0.99);
      // The area check costs 5 samples: measure it on every 4th interior double sample.
      const bool area = sizeof(T) == 8 && interior && !tiny && (i & 3) == 0;
      const CheckResult r = check_sample(b.cap, b.twin, b.ref, kMaps[m], u, area);
      ++row.samples;
      if (r.area_error >= 0) {
        ++row.area_measured;
        if (r.area_error > row.worst_area) {
          row.worst_area = r.area_error;
          if (r.area_error > 1e-4) row.worst_area_at = describe(L, kMaps[m], u);
        }
      }
      if (!(r.flags & kInverse))
        row.worst_inverse_ratio = std::max(row.worst_inverse_ratio, r.inverse_ratio);
      row.worst_outside_ulps = std::max(row.worst_outside_ulps, r.outside_excess);
      if (!r.flags) continue;
      for (int f = 0; f < kFlagCount; ++f) {
        if (!(r.flags & (1u << f))) continue;
        ++row.flags[f];
        std::vector<std::string>& ex = out.examples[f * kRows + ri];
        if (!((1u << f) & kFailureFlags) || int(ex.size()) >= max_examples) continue;
        char extra[128] = "";
        if ((1u << f) == kOutside)
          std::snprintf(extra, sizeof extra, " (%.3g ulp outside)", r.outside_excess);
        if ((1u << f) == kInverse)
          std::snprintf(extra, sizeof extra, " (|du| = %.3g, %.3g x tolerance)", r.inverse_error,
                        r.inverse_ratio);
        if ((1u << f) == kPdfMismatch)
          std::snprintf(extra, sizeof extra, " (relative %.3g)", r.pdf_rel_error);
        ex.push_back(describe(L, kMaps[m], u) + extra);
      }
    }
  }
}

// Invalid set-ups must be rejected (valid() false), and sampling them must return a finite
// direction with pdf 0. Returns the number of violations; one reproducer line each.
template <class T>
uint64_t check_rejections(std::vector<std::string>& examples) {
  uint64_t bad_count = 0;
  int i = 0;
  for (const ProjectedCap<T>& c : invalid_setups<T>()) {
    bool ok = !c.valid() && c.empty();
    for (Map m : kMaps) {
      const DirectionSample<T> d = c.sample(m, {T(0.3), T(0.7)});
      ok = ok && d.pdf == 0 && std::isfinite(d.direction.x) && std::isfinite(d.direction.y) &&
           std::isfinite(d.direction.z) && c.pdf(m, d.direction) == 0;
      const Vec2<T> v = c.invert(m, d.direction);
      ok = ok && std::isfinite(v.x) && std::isfinite(v.y);
    }
    if (!ok) {
      ++bad_count;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s invalid set-up #%d accepted or sampled badly",
                    sizeof(T) == 4 ? "float" : "double", i);
      examples.push_back(buf);
    }
    ++i;
  }
  return bad_count;
}

int world_count(const SweepOptions& o) {
  return o.world > 0 ? o.world : 2000;
}

} // namespace

uint64_t sweep_light_count(const SweepOptions& o) {
  return all_lights<float>(o.seed, world_count(o)).size() +
         all_lights<double>(o.seed, world_count(o)).size();
}

SweepResult run_sweep(const SweepOptions& opt,
                      const std::function<void(uint64_t lights_done)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult res;
  const std::vector<Light<float>> lf = all_lights<float>(opt.seed, world_count(opt));
  const std::vector<Light<double>> ld_ = all_lights<double>(opt.seed, world_count(opt));
  res.float_lights = lf.size();
  res.double_lights = ld_.size();
  const uint64_t n_lights = lf.size() + ld_.size();
  // Samples per (light, map); the lights with index < extra / kMapCount get one more per map.
  const uint64_t maps = kMapCount;
  const uint64_t per = opt.samples / (n_lights * maps), extra = opt.samples % (n_lights * maps);
  auto count_for = [&](uint64_t light) { return per + (light < extra / maps ? 1 : 0); };

  res.rejected_bad = check_rejections<float>(res.examples[0]);
  res.rejected_bad += check_rejections<double>(res.examples[0]);

  constexpr uint64_t kChunk = 64;
  const size_t n_chunks = size_t((n_lights + kChunk - 1) / kChunk);
  std::vector<Partial> parts(n_chunks);
  res.threads = opt.threads ? opt.threads : unsigned(tbb::info::default_concurrency());
  tbb::task_arena arena(int(res.threads));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n_chunks, 1),
        [&](const tbb::blocked_range<size_t>& range) {
          for (size_t c = range.begin(); c != range.end(); ++c) {
            const uint64_t begin = c * kChunk, end = std::min(n_lights, begin + kChunk);
            for (uint64_t i = begin; i < end; ++i) {
              const uint64_t seed = mix64(opt.seed * 0x9e3779b97f4a7c15ULL + i);
              if (i < lf.size())
                sweep_light(lf[i], count_for(i), seed, opt.examples, parts[c]);
              else
                sweep_light(ld_[i - lf.size()], count_for(i), seed, opt.examples, parts[c]);
            }
            if (progress) progress(end - begin);
          }
        },
        tbb::simple_partitioner());
  });

  for (const Partial& p : parts) {
    for (int i = 0; i < kRows; ++i) res.rows[i].merge(p.rows[i]);
    for (int k = 0; k < kFlagCount * kRows; ++k)
      for (const std::string& e : p.examples[k])
        if (int(res.examples[k].size()) < opt.examples) res.examples[k].push_back(e);
    res.empty_caps += p.empty;
    res.rejected += p.rejected;
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

} // namespace nusselt::selftest
