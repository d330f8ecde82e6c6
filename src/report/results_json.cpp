// results.json: the ReportResult written once, at the end.
#include <string>

#include <nusselt/cap_geometry.h>

#include "report/phases.h"

namespace nusselt::report {
namespace {

using ojson = nlohmann::ordered_json;

ojson stats_json(const ErrorStats& s) {
  return {{"mse", s.mse}, {"rmse", s.rmse}, {"relmse", s.relmse}};
}

ojson rect_json(const Rect& r) {
  return {{"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h}};
}

ojson fit_json(const Fit& f) {
  return f.ok ? ojson{{"rate", f.rate}, {"log10_c", f.log10_c}} : ojson::object();
}

ojson run_json(const ReportResult& res, const Entry& e, const Run& r) {
  ojson j = stats_json(r.stats);
  j["hdr_mse"] = r.hdr_mse;
  j["spp"] = r.spp;
  j["seconds"] = r.seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;
  j["samples"] = r.samples;
  j["seconds_per_sample"] = r.samples > 0 ? r.seconds / double(r.samples) : 0.0;
  j["efficiency"] = r.efficiency;
  j["rmse_vs_cone"] = r.rmse_vs_cone;
  j["mse_vs_cone"] = r.mse_vs_cone;
  j["efficiency_vs_cone"] = r.efficiency_vs_cone;
  if (r.unmasked) j["away_from_emitters"] = stats_json(*r.unmasked);
  const std::string base = e.key + "_" + r.tag;
  j["png"] = "images/" + base + ".png";
  j["error_png"] = "errors/" + base + ".png";
  if (r.files) j["exr"] = "exr/" + base + ".exr";
  if (!r.region_stats.empty()) {
    ojson g = ojson::object();
    for (size_t k = 0; k < res.regions.size(); ++k) {
      ojson q = stats_json(r.region_stats[k]);
      if (k < r.region_rmse_vs_cone.size()) q["rmse_vs_cone"] = r.region_rmse_vs_cone[k];
      g[res.regions[k].name] = q;
    }
    j["regions"] = g;
  }
  if (!r.crop_stats.empty()) {
    ojson cr = ojson::object();
    for (size_t k = 0; k < res.crops.size(); ++k) {
      ojson q = stats_json(r.crop_stats[k]);
      if (r.files) {
        q["png"] = "crops/" + res.crops[k].name + "_" + base + ".png";
        q["error_png"] = "crops/" + res.crops[k].name + "_err_" + base + ".png";
      }
      cr[res.crops[k].name] = q;
    }
    j["crops"] = cr;
  }
  return j;
}

ojson reference_json(const Reference& r, const std::string& exr, const std::string& png) {
  return {{"strategy", map_name(r.strategy.map)},
          {"selection", rd::light_selection_name(r.strategy.selection)},
          {"sampler", rd::sampler_name(r.sampler)},
          {"pixel_centers", r.pixel_centers},
          {"spp", r.spp},
          {"seconds", r.seconds},
          {"wall_seconds", r.wall_seconds},
          {"estimated_mse", r.estimated_mse},
          {"estimated_mse_method", "MSE between two independent halves / 4"},
          {"smallest_compared_mse", r.smallest_compared_mse},
          {"mse_fraction_of_smallest",
           r.smallest_compared_mse > 0 ? r.estimated_mse / r.smallest_compared_mse : 0.0},
          {"exr", exr},
          {"png", png}};
}

ojson definitions(const ReportResult& res) {
  char clamp[64];
  std::snprintf(clamp, sizeof clamp, "%g", res.error_clamp);
  const std::string mse =
      "mean over pixels and RGB channels of (image - reference)^2" +
      (res.error_clamp > 0 ? ", radiance clamped to [0, " + std::string(clamp) + "]"
                           : std::string());
  return {
      {"measured", "light transport only: every camera ray of the reference and of every compared "
                   "image goes through its pixel centre (no filter jitter), so two images "
                   "differ only by the light-transport estimate; the filter-jittered "
                   "(anti-aliased) comparison is the secondary table"},
      {"mse", mse},
      {"hdr_mse", "the same without clamping (results.json only)"},
      {"rmse", "sqrt(MSE)"},
      {"relmse", "mean over pixels and channels of (image - reference)^2 / (reference^2 + "
                 "0.01), same clamping"},
      {"seconds", res.cpu_timing ? "CPU seconds of the render, all threads (user + system): "
                                   "robust to other load on the machine"
                                 : "wall-clock seconds of the render"},
      {"seconds_per_sample", "seconds / camera samples (pixels x spp): the cost per sample"},
      {"efficiency", "1 / (MSE x seconds)"},
      {"baseline", "per sampler, the cone entry of any light selection with the lowest RMSE at "
                   "equal time (`baselines`): the best a renderer could do with cone sampling "
                   "here, so that no ratio flatters the projected maps by a weak baseline"},
      {"rmse_vs_cone", "RMSE / RMSE of the cone baseline with the same sampler and mode "
                       "(< 1: better)"},
      {"efficiency_vs_cone", "efficiency / efficiency of the cone baseline with the same "
                             "sampler and mode (> 1: better)"},
      {"cost_vs_cone", "seconds per sample / the cone baseline's"},
      {"equal_time_verdict", "per sampler at equal time: the best projected entry against the "
                             "best cone entry of any selection (best_cone), both named"},
      {"same_selection", "at equal time: each projected entry against cone with the same "
                         "light selection and sampler (the map's own effect)"},
      {"alpha_beta", "the reference pass's (shading point, light) set-ups by the cap's angular "
                     "radius alpha and elevation beta (radians; alpha bins log-spaced)"},
      {"cone_relative_variance", "Var/E^2 of one cone sample's estimate of an unoccluded "
                                 "diffuse point's irradiance from the cap (quadrature); the "
                                 "projected maps' is 0"},
      {"regions", "pixel classes of the reference's pass at the pixel centres (diffuse: every "
                  "tested light sample unoccluded; penumbra: some; shadow: none; glossy: any "
                  "non-diffuse surface)"},
      {"configurations", "(shading point, sphere or sun light) set-ups of the reference's pass, "
                         "by the projected cap's configuration"},
      {"away_from_emitters", "anti-aliased runs: the same errors outside the pixels whose "
                             "filter footprint sees an emitter directly"},
      {"rate", "least-squares slope of log10 MSE against log10 spp (or seconds)"},
  };
}

ojson alpha_beta_json(const AlphaBeta& ab) {
  std::vector<double> ae, be;
  for (int i = 0; i <= rd::kAlphaBins; ++i) ae.push_back(rd::alpha_bin_edge(i));
  for (int k = 0; k <= rd::kBetaBins; ++k) be.push_back(rd::beta_bin_edge(k));
  return {{"alpha_edges", ae},
          {"beta_edges", be},
          {"counts", ab.counts},
          {"total", ab.total},
          {"median_alpha", ab.median_alpha},
          {"small_alpha", kSmallAlpha},
          {"small_fraction", ab.small_fraction},
          {"horizon_fraction", ab.horizon_fraction},
          {"mean_cone_relative_variance", ab.mean_cone_relvar}};
}

} // namespace

ojson to_json(const ReportResult& res) {
  ojson j;
  j["generator"] = res.generator;
  j["command"] = res.command;
  j["scene"] = res.scene;
  j["integrator"] = res.integrator;
  j["width"] = res.width;
  j["height"] = res.height;
  j["threads"] = res.threads;
  j["hardware_threads"] = res.hardware_threads;
  j["seed"] = res.seed;
  j["spp_list"] = res.spp_list;
  j["max_spp"] = res.max_spp;
  j["timing"] = res.cpu_timing ? "cpu" : "wall";
  j["time_budget_seconds"] = res.time_budget;
  j["time_budget_source"] = res.time_budget_source;
  j["reference"] = reference_json(res.reference, "reference.exr", "images/reference.png");
  if (res.aa_reference)
    j["antialiased_reference"] =
        reference_json(*res.aa_reference, "exr/reference_aa.exr", "images/reference_aa.png");
  j["definitions"] = definitions(res);
  j["error_clamp"] = res.error_clamp;
  j["error_map_log10_range"] = {res.vmin, res.vmax};
  ojson crops = ojson::array();
  for (const Crop& c : res.crops) {
    ojson q = rect_json(c.rect);
    q["name"] = c.name;
    q["label"] = c.label;
    q["criterion"] = c.criterion;
    q["reference_png"] = "crops/" + c.name + "_reference.png";
    q["reference_estimated_mse"] = c.reference_estimated_mse;
    crops.push_back(q);
  }
  j["crops"] = crops;
  ojson regions = ojson::array();
  for (const Region& g : res.regions)
    regions.push_back({{"name", g.name},
                       {"label", g.label},
                       {"pixels", g.pixels},
                       {"fraction", g.fraction},
                       {"reference_estimated_mse", g.reference_estimated_mse}});
  j["regions"] = regions;
  if (!res.pixel_class.empty()) j["regions_png"] = "images/regions.png";
  ojson conf = ojson::object();
  uint64_t total = 0;
  for (uint64_t c : res.configurations) total += c;
  for (size_t k = 0; k < res.configurations.size(); ++k)
    conf[configuration_name(Configuration(k))] = {
        {"count", res.configurations[k]},
        {"fraction", total > 0 ? double(res.configurations[k]) / double(total) : 0.0}};
  j["configurations"] = conf;

  ojson baselines = ojson::array();
  for (size_t k = 0; k < res.baseline_keys.size() && k < std::size(kSamplers); ++k)
    baselines.push_back(
        {{"sampler", rd::sampler_name(kSamplers[k])}, {"key", res.baseline_keys[k]}});
  j["baselines"] = baselines;
  ojson rs = ojson::array();
  for (const Entry& e : res.entries) {
    ojson r;
    r["key"] = e.key;
    r["strategy"] = map_name(e.strategy.map);
    r["selection"] = rd::light_selection_name(e.strategy.selection);
    r["sampler"] = rd::sampler_name(e.sampler);
    r["seconds_per_spp"] = e.seconds_per_spp;
    r["seconds_per_sample"] = e.seconds_per_sample;
    r["cost_vs_cone"] = e.cost_vs_cone;
    r["equal_spp"] = run_json(res, e, e.equal_spp());
    r["equal_time"] = run_json(res, e, e.equal_time);
    if (e.antialiased) r["antialiased"] = run_json(res, e, *e.antialiased);
    ojson conv = ojson::array();
    for (const Run& run : e.runs) conv.push_back(run_json(res, e, run));
    r["convergence"] = conv;
    r["mse_vs_spp_fit"] = fit_json(e.spp_fit);
    r["mse_vs_time_fit"] = fit_json(e.time_fit);
    ojson cf = ojson::object();
    for (size_t k = 0; k < res.crops.size() && k < e.crop_fits.size(); ++k)
      cf[res.crops[k].name] = fit_json(e.crop_fits[k]);
    r["crop_mse_vs_spp_fit"] = cf;
    rs.push_back(r);
  }
  j["results"] = rs;
  ojson verdicts = ojson::array();
  for (const Verdict& v : res.verdicts)
    verdicts.push_back({{"sampler", rd::sampler_name(v.sampler)},
                        {"best_projected", v.best_key},
                        {"best_cone", v.cone_key},
                        {"cone", v.cone_key},
                        {"best_rmse", v.best_rmse},
                        {"best_cone_rmse", v.cone_rmse},
                        {"cone_rmse", v.cone_rmse},
                        {"rmse_ratio", v.ratio},
                        {"projected_wins", v.holds},
                        {"explanation", v.why}});
  j["equal_time_verdict"] = verdicts;
  ojson same = ojson::array();
  for (const SameSelection& q : res.same_selection)
    same.push_back({{"key", q.key},
                    {"cone", q.cone_key},
                    {"sampler", rd::sampler_name(q.sampler)},
                    {"selection", rd::light_selection_name(q.selection)},
                    {"rmse", q.rmse},
                    {"cone_rmse", q.cone_rmse},
                    {"rmse_ratio", q.ratio},
                    {"efficiency_ratio", q.efficiency_ratio}});
  j["same_selection"] = same;
  ojson findings = ojson::array();
  for (const Finding& f : res.findings) findings.push_back({{"name", f.name}, {"text", f.text}});
  j["findings"] = findings;
  j["alpha_beta"] = alpha_beta_json(res.alpha_beta);
  if (!res.variance_png.empty()) j["cone_variance_png"] = res.variance_png;
  j["convergence_plots"] = res.convergence_plots;
  ojson maps = ojson::array();
  for (const MapFigureInfo& m : res.map_figures)
    maps.push_back({{"name", m.name},
                    {"label", m.label},
                    {"alpha", m.alpha},
                    {"beta", m.beta},
                    {"configuration", m.configuration},
                    {"projected_solid_angle", m.projected_solid_angle},
                    {"png", m.png},
                    {"data", m.data}});
  j["map_figures"] = maps;
  j["plots"] = res.plots;
  j["total_seconds"] = res.total_seconds;
  return j;
}

} // namespace nusselt::report
