// nusselt selftest: an adversarial sweep of the core. Walks (alpha, beta) densely around
// every configuration boundary (beta = +-alpha, 0, +-pi/2, alpha + |beta| = pi/2; alpha near
// 0, 0.00465 and pi/2, with nextafter neighbours), plus random world-space lights (spheres,
// suns, points inside spheres, odd normals), in float and double, for all three maps, at
// (s, t) on the corners, edges, 1/2, 1 - 2^-24 and random points. Every sample goes through
// the checks of selftest_checks.h; the table counts the failures; exit 1 if any.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nusselt/nusselt.h>

#include "cli_util.h"
#include "commands.h"
#include "common/rng.h"
#include "selftest_checks.h"

namespace {

using namespace nusselt;
using namespace nusselt::selftest;

constexpr Map kMaps[3] = {Map::cone, Map::parallel, Map::radial};

// One light to sweep, in the API type T.
template <class T>
struct Light {
  enum Kind { local, sphere, distant } kind = local;
  T alpha = 0, beta = 0;      // local
  Vec3<T> c{}, p{}, n{}, d{}; // sphere centre / point / normal; distant direction
  T r = 0;                    // sphere radius or distant angular radius
};

template <class T>
T up(T x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<T>::infinity());
  for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<T>::infinity());
  return x;
}

// The largest T not above pi/2 (float(pi/2) rounds up, which the core rejects).
template <class T>
T half_pi_t() {
  T h = T(kHalfPi);
  while (double(h) > kHalfPi) h = up(h, -1);
  return h;
}

template <class T>
std::vector<T> alpha_walk() {
  const T hp = half_pi_t<T>();
  std::vector<double> bases = {double(std::numeric_limits<T>::denorm_min()),
                               double(std::numeric_limits<T>::min()),
                               1e-30,
                               1e-20,
                               1e-12,
                               1e-8,
                               1e-6,
                               1e-4,
                               0.00465,
                               0.01,
                               0.1,
                               0.5,
                               1,
                               1.4,
                               double(hp)};
  if (sizeof(T) == 8) bases.push_back(1e-300);
  std::vector<T> out = {T(0)};
  for (double b : bases)
    for (int k = -2; k <= 2; ++k) out.push_back(up(T(b), k));
  for (int j = 1; j <= 17; ++j) out.push_back(T(kHalfPi - std::pow(10.0, -j)));
  std::vector<T> ok;
  for (T a : out)
    if (a >= 0 && double(a) <= kHalfPi) ok.push_back(a);
  std::sort(ok.begin(), ok.end());
  ok.erase(std::unique(ok.begin(), ok.end()), ok.end());
  return ok;
}

template <class T>
std::vector<T> beta_walk(T a, Pcg32& rng) {
  const T hp = half_pi_t<T>();
  std::vector<T> b;
  auto pm = [&b](T x) {
    b.push_back(x);
    b.push_back(-x);
  };
  for (int k = -3; k <= 3; ++k) pm(up(a, k));
  for (int j : {1, 2, 4, 6, 8, 12}) {
    pm(T(double(a) * (1 + std::pow(10.0, -j))));
    pm(T(double(a) * (1 - std::pow(10.0, -j))));
  }
  b.push_back(0);
  for (double x : {double(std::numeric_limits<T>::denorm_min()), 1e-30, 1e-12, 1e-6, 1e-3})
    pm(T(x));
  for (int k = 0; k <= 2; ++k) pm(up(hp, -k));
  pm(T(kHalfPi - 1e-6));
  for (int k = -1; k <= 1; ++k) pm(up(T(kHalfPi - double(a)), k)); // cap touching the zenith
  for (int i = 0; i < 4; ++i) b.push_back(T(double(a) * (2 * rng.next_double() - 1)));
  for (int i = 0; i < 4; ++i) b.push_back(T(kHalfPi * (2 * rng.next_double() - 1)));
  std::vector<T> ok;
  for (T x : b)
    if (std::fabs(double(x)) <= kHalfPi) ok.push_back(x);
  std::sort(ok.begin(), ok.end());
  ok.erase(std::unique(ok.begin(), ok.end()), ok.end());
  return ok;
}

Vec3<double> random_unit(Pcg32& rng) {
  const double z = 2 * rng.next_double() - 1, phi = kTwoPi * rng.next_double();
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

template <class T>
Vec3<T> to_t(Vec3<double> v) {
  return {T(v.x), T(v.y), T(v.z)};
}

// Random world-space lights whose (alpha, beta) come from the boundary walks.
template <class T>
std::vector<Light<T>> world_walk(const std::vector<T>& alphas, int count, Pcg32& rng) {
  std::vector<Light<T>> out;
  const Vec3<double> axes[] = {{0, 0, 1}, {0, 0, -1},      {1, 0, 0},
                               {0, 1, 0}, {0, -1e-30, -1}, {1e-300, 0, 1}};
  for (int i = 0; i < count; ++i) {
    // Normal: random or axis-aligned (the branches of the frame construction), any length.
    Vec3<double> n = i % 4 == 0 ? axes[(i / 4) % 6] : random_unit(rng);
    const double nscale = std::pow(10.0, (sizeof(T) == 4 ? 30 : 100) * (2 * rng.next_double() - 1));
    Vec3<double> tangent = cross(n, random_unit(rng));
    tangent = (1 / length(tangent)) * tangent;
    const double nl = length(n);
    n = (1 / nl) * n;
    const T a = alphas[rng.next_u32() % alphas.size()];
    std::vector<T> betas = beta_walk<T>(a, rng);
    const double beta = double(betas[rng.next_u32() % betas.size()]);
    const Vec3<double> c = std::cos(beta) * tangent + std::sin(beta) * n;
    Light<T> L;
    L.n = to_t<T>(nscale * n);
    if (!is_finite(L.n) || length(vec_cast<double>(L.n)) == 0) L.n = to_t<T>(n);
    const int kind = int(rng.next_u32() % 8);
    if (kind < 4) {
      L.kind = Light<T>::distant;
      L.d = to_t<T>(std::pow(10.0, 6 * (2 * rng.next_double() - 1)) * c);
      L.r = a > 0 ? a : T(1e-3);
    } else {
      L.kind = Light<T>::sphere;
      const double dist = std::pow(10.0, 3 * (2 * rng.next_double() - 1));
      const Vec3<double> p = std::pow(10.0, 3 * (2 * rng.next_double() - 1)) * random_unit(rng);
      double r = dist * std::sin(double(a));
      if (kind == 6) r = dist * (1 + rng.next_double()); // inside
      if (kind == 7 && i % 2) r = dist;                  // on the surface
      if (!(r > 0)) r = dist * 1e-3;
      L.p = to_t<T>(p);
      L.c = to_t<T>(p + dist * c);
      L.r = T(r);
      if (!(L.r > 0)) L.r = std::numeric_limits<T>::min();
    }
    out.push_back(L);
  }
  return out;
}

template <class T>
std::vector<Light<T>> all_lights(uint64_t seed, int world_count) {
  Pcg32 rng(seed, sizeof(T));
  std::vector<Light<T>> out;
  const std::vector<T> alphas = alpha_walk<T>();
  for (T a : alphas)
    for (T b : beta_walk<T>(a, rng)) {
      Light<T> L;
      L.alpha = a;
      L.beta = b;
      out.push_back(L);
    }
  const auto w = world_walk<T>(alphas, world_count, rng);
  out.insert(out.end(), w.begin(), w.end());
  return out;
}

template <class T>
struct Built {
  ProjectedCap<T> cap;
  ProjectedCap<double> twin;
  Reference ref;
};

template <class T>
Built<T> build(const Light<T>& L) {
  switch (L.kind) {
  case Light<T>::local:
    return {ProjectedCap<T>::local(L.alpha, L.beta),
            ProjectedCap<double>::local(double(L.alpha), double(L.beta)),
            local_reference(L.alpha, L.beta)};
  case Light<T>::sphere: {
    const ProjectedCap<T> cap = ProjectedCap<T>::sphere(L.c, L.r, L.p, L.n);
    return {cap,
            ProjectedCap<double>::sphere(vec_cast<double>(L.c), double(L.r), vec_cast<double>(L.p),
                                         vec_cast<double>(L.n)),
            sphere_reference(L.c, L.r, L.p, L.n, cap.configuration() == Configuration::inside)};
  }
  case Light<T>::distant:
    break;
  }
  return {ProjectedCap<T>::distant(L.d, L.r, L.n),
          ProjectedCap<double>::distant(vec_cast<double>(L.d), double(L.r), vec_cast<double>(L.n)),
          distant_reference(L.d, L.r, L.n)};
}

template <class T>
std::string describe(const Light<T>& L, Map map, Vec2<T> u) {
  char buf[512];
  if (L.kind == Light<T>::local)
    std::snprintf(buf, sizeof buf, "%s %s local(alpha=%a, beta=%a) u=(%a, %a)",
                  sizeof(T) == 4 ? "float" : "double", map_name(map), double(L.alpha),
                  double(L.beta), double(u.x), double(u.y));
  else if (L.kind == Light<T>::sphere)
    std::snprintf(buf, sizeof buf,
                  "%s %s sphere(c=(%a,%a,%a), r=%a, p=(%a,%a,%a), n=(%a,%a,%a)) u=(%a, %a)",
                  sizeof(T) == 4 ? "float" : "double", map_name(map), double(L.c.x), double(L.c.y),
                  double(L.c.z), double(L.r), double(L.p.x), double(L.p.y), double(L.p.z),
                  double(L.n.x), double(L.n.y), double(L.n.z), double(u.x), double(u.y));
  else
    std::snprintf(buf, sizeof buf, "%s %s distant(d=(%a,%a,%a), alpha=%a, n=(%a,%a,%a)) u=(%a, %a)",
                  sizeof(T) == 4 ? "float" : "double", map_name(map), double(L.d.x), double(L.d.y),
                  double(L.d.z), double(L.r), double(L.n.x), double(L.n.y), double(L.n.z),
                  double(u.x), double(u.y));
  return buf;
}

// Counters of one table row: (type, map, space).
struct Row {
  uint64_t samples = 0;
  uint64_t flags[kFlagCount] = {};
  double worst_area = 0;
  uint64_t area_measured = 0;
  double worst_inverse_ratio = 0;
  double worst_outside_ulps = 0;
  std::string worst_area_at; // the sample of worst_area, for the report
  void merge(const Row& o) {
    if (o.worst_area > worst_area) worst_area_at = o.worst_area_at;
    samples += o.samples;
    for (int i = 0; i < kFlagCount; ++i) flags[i] += o.flags[i];
    worst_area = std::max(worst_area, o.worst_area);
    area_measured += o.area_measured;
    worst_inverse_ratio = std::max(worst_inverse_ratio, o.worst_inverse_ratio);
    worst_outside_ulps = std::max(worst_outside_ulps, o.worst_outside_ulps);
  }
};
constexpr int kRows = 2 * 3 * 2;
int row_index(bool is_float, int map, bool world) {
  return (is_float ? 0 : 6) + map * 2 + (world ? 1 : 0);
}

struct Shared {
  std::mutex mu;
  Row rows[kRows];
  std::vector<std::string> examples[kFlagCount * kRows]; // per (flag, row)
  uint64_t caps = 0, empty_caps = 0, rejected = 0;
  void merge(const Row (&r)[kRows]) {
    for (int i = 0; i < kRows; ++i) rows[i].merge(r[i]);
  }
};

// The (s, t) grid every (cap, map) starts with, most important first.
template <class T>
std::vector<Vec2<T>> special_points() {
  const T one_minus = T(1 - 0x1p-24), prev1 = up(T(1), -1),
          tiny = std::numeric_limits<T>::denorm_min();
  const T half = T(0.5);
  std::vector<Vec2<T>> p = {{half, half},
                            {0, 0},
                            {1, 1},
                            {0, 1},
                            {1, 0},
                            {half, 0},
                            {half, 1},
                            {0, half},
                            {1, half},
                            {one_minus, half},
                            {half, one_minus},
                            {prev1, prev1},
                            {one_minus, one_minus},
                            {tiny, half},
                            {half, tiny},
                            {tiny, tiny},
                            {prev1, half},
                            {half, prev1},
                            {T(0x1p-24), half},
                            {half, T(0x1p-24)},
                            {1, prev1},
                            {prev1, 1},
                            {0, prev1},
                            {prev1, 0},
                            {half, up(half, -1)},
                            {half, up(half, 1)}};
  return p;
}

template <class T>
Vec2<T> random_point(Pcg32& rng, const std::vector<Vec2<T>>& special) {
  const uint32_t k = rng.next_u32() % 8;
  T s = sizeof(T) == 4 ? T(rng.next_float()) : T(rng.next_double());
  T t = sizeof(T) == 4 ? T(rng.next_float()) : T(rng.next_double());
  if (k == 0) s = special[rng.next_u32() % special.size()].x; // on an edge / special line
  if (k == 1) t = special[rng.next_u32() % special.size()].y;
  return {s, t};
}

struct Options {
  uint64_t samples = 10000000;
  unsigned threads = 0;
  uint64_t seed = 1;
  int world = 0; // world-space lights per type; 0: automatic
  int examples = 1;
};

template <class T>
void sweep_light(const Light<T>& L, uint64_t per_map, uint64_t seed, Row (&rows)[kRows], Shared& sh,
                 const Options& opt, uint64_t* empty, uint64_t* rejected) {
  const Built<T> b = build(L);
  if (!b.cap.valid()) {
    ++*rejected;
    return;
  }
  if (b.cap.empty()) ++*empty;
  const bool world = L.kind != Light<T>::local;
  const bool tiny = b.ref.alpha < 1e-4L && !b.ref.hemisphere;
  static const std::vector<Vec2<T>> special = special_points<T>();
  for (int m = 0; m < 3; ++m) {
    Pcg32 rng(seed, uint64_t(m));
    const int ri = row_index(sizeof(T) == 4, m, world);
    Row& row = rows[ri];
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
        if ((1u << f) & kFailureFlags) {
          std::lock_guard<std::mutex> lock(sh.mu);
          std::vector<std::string>& ex = sh.examples[f * kRows + ri];
          if (int(ex.size()) < opt.examples) {
            char extra[128] = "";
            if (f == 2) std::snprintf(extra, sizeof extra, " (%.3g ulp outside)", r.outside_excess);
            if (f == 7)
              std::snprintf(extra, sizeof extra, " (|du| = %.3g, %.3g x tolerance)",
                            r.inverse_error, r.inverse_ratio);
            if (f == 6) std::snprintf(extra, sizeof extra, " (relative %.3g)", r.pdf_rel_error);
            ex.push_back(describe(L, kMaps[m], u) + extra);
          }
        }
      }
    }
  }
}

// Invalid set-ups: must be rejected (valid() false), and sampling them must return the
// normal with pdf 0, never NaN. Returns the number of violations.
template <class T>
uint64_t check_rejections(Shared& sh) {
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  std::vector<ProjectedCap<T>> bad = {
      ProjectedCap<T>::local(nan, 0),
      ProjectedCap<T>::local(T(0.1), nan),
      ProjectedCap<T>::local(inf, 0),
      ProjectedCap<T>::local(T(-0.1), 0),
      ProjectedCap<T>::local(T(2), 0),
      ProjectedCap<T>::local(T(0.1), T(2)),
      ProjectedCap<T>::local(T(0.1), T(-2)),
      ProjectedCap<T>::sphere({0, 0, 2}, T(1), {0, 0, 0}, {0, 0, 0}),
      ProjectedCap<T>::sphere({0, 0, 2}, T(1), {0, 0, 0}, {nan, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, 2}, T(0), {0, 0, 0}, {0, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, 2}, T(-1), {0, 0, 0}, {0, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, 2}, nan, {0, 0, 0}, {0, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, inf}, T(1), {0, 0, 0}, {0, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, 2}, T(1), {0, nan, 0}, {0, 0, 1}),
      ProjectedCap<T>::sphere({0, 0, 2}, inf, {0, 0, 0}, {0, 0, 1}),
      ProjectedCap<T>::distant({0, 0, 0}, T(0.1), {0, 0, 1}),
      ProjectedCap<T>::distant({0, 0, 1}, T(0), {0, 0, 1}),
      ProjectedCap<T>::distant({0, 0, 1}, T(2), {0, 0, 1}),
      ProjectedCap<T>::distant({0, 0, 1}, T(0.1), {0, 0, 0}),
      ProjectedCap<T>::distant({inf, 0, 1}, T(0.1), {0, 0, 1}),
      ProjectedCap<T>::distant({0, 0, 1}, T(0.1), {0, 0, nan}),
  };
  uint64_t bad_count = 0;
  int i = 0;
  for (const ProjectedCap<T>& c : bad) {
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
      std::lock_guard<std::mutex> lock(sh.mu);
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s invalid set-up #%d accepted or sampled badly",
                    sizeof(T) == 4 ? "float" : "double", i);
      sh.examples[0].push_back(buf);
    }
    ++i;
  }
  return bad_count;
}

int run_selftest(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int world = opt.world > 0 ? opt.world : 2000;
  const std::vector<Light<float>> lf = all_lights<float>(opt.seed, world);
  const std::vector<Light<double>> ld_ = all_lights<double>(opt.seed, world);
  const uint64_t n_lights = lf.size() + ld_.size();
  // Samples per (light, map), the remainder spread over the first lights.
  const uint64_t per = opt.samples / (n_lights * 3), extra = opt.samples % (n_lights * 3);
  auto count_for = [&](uint64_t light) {
    // The lights with index < extra / 3 get one more sample per map (up to 2 left over).
    return per + (light < extra / 3 ? 1 : 0);
  };
  Shared sh;
  const uint64_t rejected_bad = check_rejections<float>(sh) + check_rejections<double>(sh);
  std::atomic<uint64_t> next{0};
  unsigned nthreads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < nthreads; ++k)
    pool.emplace_back([&] {
      Row rows[kRows];
      uint64_t empty = 0, rejected = 0;
      for (;;) {
        const uint64_t begin = next.fetch_add(64);
        if (begin >= n_lights) break;
        const uint64_t end = std::min(n_lights, begin + 64);
        for (uint64_t i = begin; i < end; ++i) {
          const uint64_t seed = mix64(opt.seed * 0x9e3779b97f4a7c15ULL + i);
          if (i < lf.size())
            sweep_light(lf[i], count_for(i), seed, rows, sh, opt, &empty, &rejected);
          else
            sweep_light(ld_[i - lf.size()], count_for(i), seed, rows, sh, opt, &empty, &rejected);
        }
      }
      std::lock_guard<std::mutex> lock(sh.mu);
      sh.merge(rows);
      sh.empty_caps += empty;
      sh.rejected += rejected;
    });
  for (std::thread& t : pool) t.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Row total;
  for (const Row& r : sh.rows) total.merge(r);
  std::printf(
      "nusselt selftest: %" PRIu64 " lights (%zu float, %zu double; %" PRIu64 " empty, %" PRIu64
      " rejected by the core as out of range), %" PRIu64 " samples, %u threads, %.1f s\n\n",
      n_lights, lf.size(), ld_.size(), sh.empty_caps, sh.rejected, total.samples, nthreads, secs);
  std::printf("%-6s %-8s %-5s %11s %5s %5s %7s %6s %8s %8s %9s %8s | %9s %9s %10s %10s\n", "type",
              "map", "space", "samples", "nan", "inf", "outside", "below", "not_unit", "pdf_zero",
              "pdf_mism", "inverse", "hor_pdf0", "cone_blw", "worst_area", "inv/tol");
  auto print_row = [](const char* type, const char* map, const char* space, const Row& r) {
    std::printf("%-6s %-8s %-5s %11" PRIu64 " %5" PRIu64 " %5" PRIu64 " %7" PRIu64 " %6" PRIu64
                " %8" PRIu64 " %8" PRIu64 " %9" PRIu64 " %8" PRIu64 " | %9" PRIu64 " %9" PRIu64
                " %10.2e %10.2e\n",
                type, map, space, r.samples, r.flags[0], r.flags[1], r.flags[2], r.flags[3],
                r.flags[4], r.flags[5], r.flags[6], r.flags[7], r.flags[8], r.flags[9],
                r.area_measured ? r.worst_area : 0.0, r.worst_inverse_ratio);
  };
  for (int i = 0; i < kRows; ++i)
    print_row(i < 6 ? "float" : "double", map_name(kMaps[(i % 6) / 2]), i % 2 ? "world" : "local",
              sh.rows[i]);
  print_row("all", "", "", total);
  std::printf("\ncolumns left of | fail the test; hor_pdf0 = pdf 0 exactly on the horizon (z = 0), "
              "cone_blw = cone samples below the horizon (expected), worst_area = max "
              "| |dw/ds x dw/dt| pdf - 1 | (double, interior u, alpha >= 1e-4, %" PRIu64
              " points), inv/tol = worst passing inverse error over its tolerance\n",
              total.area_measured);
  for (int i = 0; i < kRows; ++i)
    if (!sh.rows[i].worst_area_at.empty())
      std::printf("  worst_area %.3g: %s\n", sh.rows[i].worst_area,
                  sh.rows[i].worst_area_at.c_str());
  uint64_t failures = rejected_bad;
  for (int f = 0; f < kFlagCount; ++f)
    if ((1u << f) & kFailureFlags) failures += total.flags[f];
  if (rejected_bad)
    std::printf("invalid set-ups not rejected cleanly: %" PRIu64 "\n", rejected_bad);
  for (int f = 0; f < kFlagCount * kRows; ++f)
    for (const std::string& e : sh.examples[f])
      std::printf("  %s: %s\n", flag_name(f / kRows), e.c_str());
  std::printf("%s: %" PRIu64 " failures\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}

} // namespace

int cmd_selftest(int argc, char** argv) {
  CLI::App app("Adversarial sweep of the core: every configuration boundary, float and double, "
               "all three maps; counts NaN, inf, outside-cap, below-horizon, pdf and inverse "
               "failures; exit 1 on any.",
               "selftest");
  Options opt;
  double samples = 1e7;
  app.add_option("--samples", samples, "total number of samples, e.g. 1e9 (default 1e7)");
  app.add_option("--threads", opt.threads, "worker threads (default: all cores)");
  app.add_option("--seed", opt.seed, "seed of the random parts of the walk (default 1)");
  app.add_option("--world", opt.world, "random world-space lights per type (default 2000)");
  app.add_option("--examples", opt.examples, "failures printed per kind and table row (default 1)");
  return nusselt::cli::run(app, argc, argv, [&] {
    if (!(samples >= 1 && samples <= 1e15) || samples != std::floor(samples))
      throw nusselt::cli::UsageError("--samples must be a whole number in [1, 1e15]");
    opt.samples = uint64_t(samples);
    if (opt.threads > 1024) throw nusselt::cli::UsageError("--threads must be at most 1024");
    if (opt.world < 0) throw nusselt::cli::UsageError("--world must be >= 0");
    return run_selftest(opt);
  });
}
