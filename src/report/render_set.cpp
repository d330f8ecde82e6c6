// Phase 1: plan the report and render every image it compares.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <unistd.h>

#include <nusselt/config.h>

#include "common/rng.h"
#include "report/phases.h"

namespace nusselt::report {

std::string strategy_key(const Strategy& s) {
  return std::string(map_name(s.map)) + "_" + rd::light_selection_name(s.selection);
}

std::string strategy_label(const Strategy& s) {
  return std::string(map_name(s.map)) + " / " + rd::light_selection_name(s.selection);
}

std::string num_text(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string entry_key(const Strategy& s, rd::SamplerKind sampler) {
  return strategy_key(s) + "_" + rd::sampler_name(sampler);
}

Strategy parse_strategy(const std::string& item, const std::string& what) {
  const size_t colon = item.find(':');
  Strategy st;
  if (colon == std::string::npos || !parse_map(item.substr(0, colon).c_str(), &st.map) ||
      !rd::parse_light_selection(item.substr(colon + 1), &st.selection))
    throw std::invalid_argument(what + ": '" + item + "' is not MAP:SELECTION (maps " +
                                kMapChoices + "; selections as `nusselt render " +
                                "--light-selection`)");
  return st;
}

std::vector<Strategy> parse_entries(const std::string& text) {
  std::vector<Strategy> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    const Strategy st = parse_strategy(item, "--entries");
    bool seen = false;
    for (const Strategy& o : out) seen = seen || (o.map == st.map && o.selection == st.selection);
    if (!seen) out.push_back(st);
  }
  bool cone = false;
  for (const Strategy& st : out) cone = cone || st.map == Map::cone;
  if (!cone)
    throw std::invalid_argument("--entries: at least one cone entry is needed (the baseline)");
  return out;
}

std::vector<Strategy> default_strategies() {
  std::string text;
  for (const char* e : kDefaultEntries) text += (text.empty() ? "" : ",") + std::string(e);
  return parse_entries(text);
}

const Entry* ReportResult::find(const Strategy& s, rd::SamplerKind sampler) const {
  for (const Entry& e : entries)
    if (e.strategy.map == s.map && e.strategy.selection == s.selection && e.sampler == sampler)
      return &e;
  return nullptr;
}

const Entry& ReportResult::baseline_of(rd::SamplerKind sampler) const {
  for (size_t k = 0; k < baseline_keys.size() && k < std::size(kSamplers); ++k)
    if (kSamplers[k] == sampler)
      for (const Entry& e : entries)
        if (e.key == baseline_keys[k]) return e;
  for (const Entry& e : entries)
    if (e.sampler == sampler && e.strategy.map == Map::cone) return e;
  return entries.front();
}

std::vector<Strategy> ReportResult::strategies() const {
  std::vector<Strategy> out;
  for (const Entry& e : entries) {
    bool seen = false;
    for (const Strategy& o : out)
      seen = seen || (o.map == e.strategy.map && o.selection == e.strategy.selection);
    if (!seen) out.push_back(e.strategy);
  }
  return out;
}

std::shared_ptr<const rd::Scene> plan(const ReportOptions& o, ReportResult& res) {
  if (o.spp_list.empty()) throw std::invalid_argument("the spp list is empty");
  for (int s : o.spp_list)
    if (s < 1) throw std::invalid_argument("spp values must be positive");
  res.spp_list = o.spp_list;
  std::sort(res.spp_list.begin(), res.spp_list.end());
  res.spp_list.erase(std::unique(res.spp_list.begin(), res.spp_list.end()), res.spp_list.end());
  res.max_spp = res.spp_list.back();

  std::shared_ptr<const rd::Scene> scene;
  if (!o.scene_xml.empty()) {
    scene = rd::load_scene_string(o.scene_xml, o.scene_name + ".xml", o.defines, o.scene_dir);
    res.scene = o.scene_name + " (generated)";
  } else if (o.scene_path.empty()) {
    scene = rd::load_scene_string(rd::default_scene_xml(), "default.xml", o.defines);
    res.scene = "built-in default scene (scenes/default.xml)";
  } else {
    scene = rd::load_scene_file(o.scene_path, o.defines);
    res.scene = o.scene_path;
  }
  const rd::SceneInfo info = rd::scene_info(*scene);
  int W = o.width, H = o.height;
  if (W <= 0 && H <= 0) {
    const int longer = std::max(info.width, info.height);
    const double f = longer > kDefaultSize ? double(kDefaultSize) / longer : 1.0;
    W = std::max(1, int(std::lround(info.width * f)));
    H = std::max(1, int(std::lround(info.height * f)));
  } else if (W <= 0) {
    W = std::max(1, int(std::lround(double(H) * info.width / info.height)));
  } else if (H <= 0) {
    H = std::max(1, int(std::lround(double(W) * info.height / info.width)));
  }
  res.width = W;
  res.height = H;
  res.integrator = info.integrator;
  res.generator = "nusselt report " + std::to_string(NUSSELT_VERSION_MAJOR) + "." +
                  std::to_string(NUSSELT_VERSION_MINOR) + "." +
                  std::to_string(NUSSELT_VERSION_PATCH);
  res.command = o.command_line;
  res.threads = o.threads;
  res.hardware_threads = int(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  res.seed = o.seed;
  res.cpu_timing = o.cpu_timing;
  res.error_clamp = o.error_clamp;
  res.plots = o.plots;
  const int ref_spp = o.reference_spp > 0 ? o.reference_spp : std::max(1024, 16 * res.max_spp);
  res.reference.spp = 2 * std::max(1, ref_spp / 2);
  res.reference.strategy =
      parse_strategy(o.reference.empty() ? "radial:all" : o.reference, "--reference");
  res.reference.sampler = rd::SamplerKind::sobol;
  res.reference.pixel_centers = true;
  if (o.antialiased) {
    Reference aa = res.reference;
    aa.pixel_centers = false;
    const int spp = o.aa_reference_spp > 0 ? o.aa_reference_spp : res.reference.spp;
    aa.spp = 2 * std::max(1, spp / 2);
    res.aa_reference = aa;
  }
  const std::vector<Strategy> strategies =
      o.entries.empty() ? default_strategies() : parse_entries(o.entries);
  for (const Strategy& st : strategies) {
    for (rd::SamplerKind sa : kSamplers) {
      Entry e;
      e.strategy = st;
      e.sampler = sa;
      e.key = entry_key(st, sa);
      res.entries.push_back(std::move(e));
    }
  }
  return scene;
}

namespace {

class Renderer {
public:
  Renderer(const ReportOptions& o, const rd::Scene& scene, const ReportResult& res)
      : o_(o), scene_(scene), res_(res) {}

  // Fills the run's timing and image; what seeds its random streams.
  rd::RenderResult render(const Strategy& st, rd::SamplerKind sa, int spp, bool pixel_centers,
                          bool passes, const std::string& what, Run* run) {
    rd::RenderOptions ro;
    ro.spp = spp;
    ro.light_sampling = st.map;
    ro.light_selection = st.selection;
    ro.sampler = sa;
    ro.seed = seed_for(what);
    ro.threads = o_.threads;
    ro.width = res_.width;
    ro.height = res_.height;
    ro.pixel_centers = pixel_centers;
    ro.passes = passes;
    ro.cancel = o_.cancel;
    const double cpu0 = process_cpu_seconds();
    rd::RenderResult r = rd::render(scene_, ro);
    const double cpu = process_cpu_seconds() - cpu0;
    if (run) {
      run->spp = spp;
      run->wall_seconds = r.seconds;
      run->cpu_seconds = cpu;
      run->seconds = o_.cpu_timing ? cpu : r.seconds;
      run->samples = r.samples;
    }
    if (o_.cpu_timing) r.seconds = cpu;
    return r;
  }

private:
  uint64_t seed_for(const std::string& what) const {
    uint64_t h = 1469598103934665603ULL; // FNV-1a
    for (char c : what) h = (h ^ uint64_t(uint8_t(c))) * 1099511628211ULL;
    return mix64(o_.seed * 0x9E3779B97F4A7C15ULL ^ h);
  }

  const ReportOptions& o_;
  const rd::Scene& scene_;
  const ReportResult& res_;
};

// Two independent halves, each in chunks (independent seeds, weighted by spp) so that
// progress shows; the first chunk also renders the pixel-class pass when asked.
void render_reference(Renderer& renderer, Reference& ref, const std::string& name,
                      double error_clamp, Progress& progress, rd::RenderResult* pass) {
  const int half_spp = ref.spp / 2;
  const int chunks = half_spp >= 64 ? 4 : 1;
  double wall = 0;
  auto half = [&](const char* h) {
    rd::Image acc;
    double seconds = 0;
    int done = 0;
    for (int k = 0; k < chunks; ++k) {
      const int spp = k + 1 < chunks ? half_spp / chunks : half_spp - done;
      progress.begin(name + " " + h + " " + std::to_string(k + 1) + "/" + std::to_string(chunks) +
                     " (" + std::to_string(spp) + " spp)");
      const bool with_pass = pass && k == 0 && *h == 'A';
      Run run;
      rd::RenderResult r = renderer.render(ref.strategy, ref.sampler, spp, ref.pixel_centers,
                                           with_pass, name + "-" + h + std::to_string(k), &run);
      progress.finish(spp, run.seconds);
      if (k == 0) {
        acc = r.image;
        for (float& v : acc.rgb) v *= float(spp);
      } else {
        for (size_t i = 0; i < acc.rgb.size(); ++i) acc.rgb[i] += float(spp) * r.image.rgb[i];
      }
      seconds += run.seconds;
      wall += run.wall_seconds;
      done += spp;
      if (with_pass) {
        pass->pixel_class = std::move(r.pixel_class);
        pass->configurations = std::move(r.configurations);
        pass->alpha_beta = std::move(r.alpha_beta);
      }
    }
    for (float& v : acc.rgb) v /= float(done);
    return std::pair{acc, seconds};
  };
  const auto [a, sa] = half("A");
  const auto [b, sb] = half("B");
  ref.seconds = sa + sb;
  ref.wall_seconds = wall;
  // MSE(a, b) = 2 var(half); the mean of the halves has var(half) / 2.
  ref.floor =
      error_maps({a.width, a.height, a.rgb.data()}, {b.width, b.height, b.rgb.data()}, error_clamp);
  for (double& v : ref.floor.se) v /= 4;
  for (double& v : ref.floor.rse) v /= 4;
  ref.estimated_mse = stats(ref.floor).mse;
  ref.image = a;
  for (size_t i = 0; i < ref.image.rgb.size(); ++i) ref.image.rgb[i] = 0.5f * (a.rgb[i] + b.rgb[i]);
}

// The anti-aliased (secondary) comparison renders the entries of ReportOptions::aa_samplers.
bool aa_entry(const ReportOptions& o, const Entry& e) {
  for (const std::string& name : o.aa_samplers)
    if (name == rd::sampler_name(e.sampler)) return true;
  return false;
}

} // namespace

void render_set(const ReportOptions& o, const rd::Scene& scene, ReportResult& res,
                Progress& progress) {
  Renderer renderer(o, scene, res);
  const size_t n = res.entries.size();
  const int max_spp = res.max_spp;
  double list_units = 0;
  for (int s : res.spp_list) list_units += s;
  // Units are spp; equal-time renders are counted at max_spp until measured.
  double total = res.reference.spp + (list_units + max_spp) * double(n);
  if (res.aa_reference) {
    total += res.aa_reference->spp;
    for (const Entry& e : res.entries) total += aa_entry(o, e) ? max_spp : 0;
  }
  progress.set_total(total);

  rd::RenderResult pass;
  render_reference(renderer, res.reference, "reference", o.error_clamp, progress, &pass);
  res.pixel_class = std::move(pass.pixel_class);
  res.configurations = std::move(pass.configurations);
  res.alpha_beta.counts = std::move(pass.alpha_beta);
  if (res.pixel_class.size() != size_t(res.width) * size_t(res.height))
    res.pixel_class.clear(); // the renderer gave no pass: no per-region tables

  for (int spp : res.spp_list) {
    for (Entry& e : res.entries) {
      Run run;
      run.tag = "spp" + std::to_string(spp);
      run.files = spp == max_spp;
      progress.begin(e.key + " " + std::to_string(spp) + " spp");
      run.image =
          renderer.render(e.strategy, e.sampler, spp, true, false, e.key + "-" + run.tag, &run)
              .image;
      progress.finish(spp, run.seconds);
      e.runs.push_back(std::move(run));
    }
  }
  for (Entry& e : res.entries) {
    // Seconds per spp from the largest renders (least dominated by fixed costs).
    double sec = 0, spp = 0;
    for (const Run& r : e.runs)
      if (r.spp * 4 >= max_spp) sec += r.seconds, spp += r.spp;
    e.seconds_per_spp = spp > 0 ? sec / spp : e.runs.back().seconds / e.runs.back().spp;
    const Run& last = e.runs.back();
    e.seconds_per_sample = last.samples > 0 ? last.seconds / double(last.samples) : 0;
  }

  // Equal time: the spp that fits the budget, predicted from the measured seconds per spp.
  // Default budget: the cheapest cone entry with the independent sampler at the largest spp.
  const Entry* baseline = nullptr;
  for (const Entry& e : res.entries)
    if (e.strategy.map == Map::cone && e.sampler == rd::SamplerKind::independent &&
        (!baseline || e.runs.back().seconds < baseline->runs.back().seconds))
      baseline = &e;
  if (!baseline) baseline = &res.entries.front();
  res.time_budget = o.time_budget ? *o.time_budget : baseline->runs.back().seconds;
  res.time_budget_source = o.time_budget
                               ? "--time-budget"
                               : "time of " + baseline->key + " (the cheapest cone entry) at " +
                                     std::to_string(max_spp) + " spp";
  std::vector<int> planned;
  double units = 0;
  for (const Entry& e : res.entries) {
    const double est = e.seconds_per_spp > 0 ? res.time_budget / e.seconds_per_spp : max_spp;
    planned.push_back(int(std::clamp(std::floor(est + 0.5), 1.0, 1e7)));
    units += planned.back();
  }
  progress.add_total(units - double(max_spp) * double(n));
  for (size_t k = 0; k < n; ++k) {
    Entry& e = res.entries[k];
    Run& run = e.equal_time;
    run.tag = "time";
    run.files = true;
    progress.begin(e.key + " equal time (" + std::to_string(planned[k]) + " spp)");
    run.image =
        renderer.render(e.strategy, e.sampler, planned[k], true, false, e.key + "-time", &run)
            .image;
    progress.finish(planned[k], run.seconds);
  }

  if (!res.aa_reference) return;
  render_reference(renderer, *res.aa_reference, "anti-aliased reference", o.error_clamp, progress,
                   nullptr);
  for (Entry& e : res.entries) {
    if (!aa_entry(o, e)) continue;
    Run run;
    run.tag = "aa";
    progress.begin(e.key + " anti-aliased " + std::to_string(max_spp) + " spp");
    rd::RenderResult r =
        renderer.render(e.strategy, e.sampler, max_spp, false, false, e.key + "-aa", &run);
    run.image = std::move(r.image);
    res.aa_filter_radius = r.filter_radius;
    progress.finish(max_spp, run.seconds);
    e.antialiased = std::move(run);
  }
}

} // namespace nusselt::report
