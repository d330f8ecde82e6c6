// The report's one typed result: filled by the phases (render the set, measure, write
// files and plots) and turned into results.json once, at the end (results_json.cpp). The
// page (html.cpp) is built from it too, so every number on the page is one of
// results.json.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nusselt/map.h>

#include "render/render.h"
#include "report/metrics.h"

namespace nusselt::report {

namespace rd = nusselt::render;

// A compared light-sampling strategy: the map and how lights are chosen per emitter
// sample.
struct Strategy {
  Map map = Map::radial;
  rd::LightSelection selection = rd::LightSelection::all;
};

// The default entries, "map:selection", one per line (cone first: the baselines). A
// selection added to render::LightSelection is one more line here, e.g. "cone:bvh" or
// "radial:tree".
// `tree` is not among them: with at most 8 lights (the built-in scene has 5) the tree is one
// exact cluster, i.e. irradiance selection; the suite's many_lights scene compares it.
constexpr const char* kDefaultEntries[] = {
    "cone:all",   "cone:uniform", "cone:power",          "cone:bvh",          "parallel:all",
    "radial:all", "hybrid:all",   "parallel:irradiance", "radial:irradiance", "hybrid:irradiance",
};
constexpr rd::SamplerKind kSamplers[] = {rd::SamplerKind::independent, rd::SamplerKind::stratified,
                                         rd::SamplerKind::sobol};

// "cone:all,radial:irradiance" -> strategies, in that order, without repeats. Maps by the
// core's parse_map, selections by render::parse_light_selection, so that every map and
// selection either knows is accepted. Throws std::invalid_argument naming a bad item.
std::vector<Strategy> parse_entries(const std::string& text);
// One "map:selection"; `what` names the option in the error.
Strategy parse_strategy(const std::string& item, const std::string& what);
// kDefaultEntries.
std::vector<Strategy> default_strategies();

// "radial / irradiance"
std::string strategy_label(const Strategy& s);
// %.*g
std::string num_text(double v, int digits = 3);
// "radial_irradiance"
std::string strategy_key(const Strategy& s);
// An entry's key in results.json: "radial_irradiance_sobol"
std::string entry_key(const Strategy& s, rd::SamplerKind sampler);

struct Fit {
  bool ok = false;
  double rate = 0, log10_c = 0;
};

// One render, measured against its reference.
struct Run {
  std::string tag; // "spp16" | "time" | "aa"
  int spp = 0;
  double seconds = 0; // the timing the comparison uses (CPU or wall)
  double wall_seconds = 0, cpu_seconds = 0;
  uint64_t samples = 0;
  bool files = false; // crops and an EXR are written for it
  ErrorStats stats;
  double hdr_mse = 0;                      // unclamped
  std::vector<ErrorStats> crop_stats;      // one per ReportResult::crops
  std::vector<ErrorStats> region_stats;    // one per ReportResult::regions
  std::vector<double> region_rmse_vs_cone; // per region: RMSE / the cone baseline's
  // Against the cone baseline of the same sampler (ReportResult::baseline_of) and mode.
  double efficiency = 0, rmse_vs_cone = 0, mse_vs_cone = 0, efficiency_vs_cone = 0;
  std::optional<ErrorStats> unmasked; // AA runs: outside the emitters' filter footprint
  // Working data (not in results.json).
  rd::Image image;
  ErrorMaps errors;
};

// One strategy x sampler.
struct Entry {
  Strategy strategy;
  rd::SamplerKind sampler = rd::SamplerKind::independent;
  std::string key; // "radial_irradiance_sobol"
  double seconds_per_spp = 0, seconds_per_sample = 0, cost_vs_cone = 0;
  std::vector<Run> runs;          // one per spp of the list (pixel centres): convergence
  Run equal_time;                 // pixel centres
  std::optional<Run> antialiased; // filter-jittered at the largest spp (secondary)
  Fit spp_fit, time_fit;
  std::vector<Fit> crop_fits;
  const Run& equal_spp() const { return runs.back(); }
};

struct Reference {
  Strategy strategy;
  rd::SamplerKind sampler = rd::SamplerKind::sobol;
  bool pixel_centers = true;
  int spp = 0;
  double seconds = 0, wall_seconds = 0;
  double estimated_mse = 0;         // MSE(half A, half B) / 4
  double smallest_compared_mse = 0; // of the images compared with it
  rd::Image image;
  ErrorMaps floor; // per-pixel estimate of its own error
};

struct Crop {
  std::string name, label, criterion;
  Rect rect;
  double reference_estimated_mse = 0;
};

// A pixel class of the reference's pass with its pixels (per-region errors).
struct Region {
  rd::PixelClass cls = rd::PixelClass::diffuse;
  std::string name, label;
  size_t pixels = 0;
  double fraction = 0; // of the image
  std::vector<bool> in;
  double reference_estimated_mse = 0;
};

// Per sampler at equal time: the best projected entry against the best cone entry of any
// selection (the baseline of that sampler).
struct Verdict {
  rd::SamplerKind sampler = rd::SamplerKind::independent;
  std::string best_key, cone_key; // cone_key: the best cone entry (= best_cone)
  double best_rmse = 0, cone_rmse = 0, ratio = 0;
  bool holds = false; // best projected RMSE < best cone RMSE
  std::string why;    // where and why, with the numbers (also when it holds)
};

// At equal time: a projected entry against cone with the same light selection and sampler
// (the map's own effect).
struct SameSelection {
  std::string key, cone_key;
  rd::SamplerKind sampler = rd::SamplerKind::independent;
  rd::LightSelection selection = rd::LightSelection::all;
  double rmse = 0, cone_rmse = 0, ratio = 0, efficiency_ratio = 0;
};

// Where the method pays and where it does not: one computed sentence each, with numbers.
struct Finding {
  std::string name; // "small_lights" | "glossy_mis" | "shadow" | "pays"
  std::string text;
};

// A coarse 2-D histogram of (alpha, beta) set-ups (render::RenderResult::alpha_beta).
struct AlphaBeta {
  std::vector<uint64_t> counts; // render::kAlphaBins x render::kBetaBins, alpha major
  uint64_t total = 0;
  double median_alpha = 0;     // radians
  double small_fraction = 0;   // alpha < kSmallAlpha
  double horizon_fraction = 0; // |beta| < alpha (the cap crosses the horizon)
  double mean_cone_relvar = 0; // of one cone sample, over the set-ups (unoccluded)
};
constexpr double kSmallAlpha = 0.05; // radians: "small lights" (about 3 degrees)

struct MapFigureInfo {
  std::string name, label, configuration, png, data;
  double alpha = 0, beta = 0, projected_solid_angle = 0;
};

struct ReportResult {
  std::string generator, command, scene, integrator;
  int width = 0, height = 0, threads = 0, hardware_threads = 0;
  uint64_t seed = 0;
  std::vector<int> spp_list;
  int max_spp = 0;
  bool cpu_timing = true;
  double time_budget = 0;
  std::string time_budget_source;
  double error_clamp = 1;
  double vmin = -6, vmax = -1;           // error-map colour range (log10)
  Reference reference;                   // pixel centres: the primary comparison
  std::optional<Reference> aa_reference; // filter-jittered: the secondary comparison
  std::vector<Entry> entries;
  std::vector<Crop> crops;
  std::vector<Region> regions;               // empty when the renderer gives no pass
  std::vector<rd::PixelClass> pixel_class;   // the reference's pass (working data)
  int aa_filter_radius = 2;                  // pixels: the emitters' footprint in AA renders
  std::vector<uint64_t> configurations;      // by nusselt::Configuration value; may be empty
  std::vector<Verdict> verdicts;             // one per sampler
  std::vector<SameSelection> same_selection; // one per projected entry with a cone twin
  std::vector<Finding> findings;
  AlphaBeta alpha_beta;
  std::string variance_png; // plots/cone_variance.png (plots only)
  std::vector<std::string> convergence_plots;
  std::vector<MapFigureInfo> map_figures;
  bool plots = true;
  double total_seconds = 0;

  const Entry* find(const Strategy& s, rd::SamplerKind sampler) const;
  // The baseline of a sampler: the cone entry with the lowest equal-time RMSE (set by
  // measure(); before, the first cone entry).
  std::vector<std::string> baseline_keys; // per kSamplers
  const Entry& baseline_of(rd::SamplerKind sampler) const;
  const Entry& cone_of(const Entry& e) const { return baseline_of(e.sampler); }
  std::vector<Strategy> strategies() const; // of the entries, in order, without repeats
};

} // namespace nusselt::report
