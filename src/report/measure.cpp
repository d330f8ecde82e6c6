// Phase 2: measure every run against its reference, choose the crops, and compare each
// entry with the cone baseline (ratios, cost per sample, the verdict per sampler).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "report/findings.h"
#include "report/phases.h"

namespace nusselt::report {
namespace {

ImageView view(const rd::Image& im) {
  return {im.width, im.height, im.rgb.data()};
}

void measure_run(Run& run, const rd::Image& ref, double clamp) {
  run.errors = error_maps(view(run.image), view(ref), clamp);
  run.hdr_mse = mse(view(run.image), view(ref));
  run.stats = stats(run.errors);
}

double luminance(const rd::Image& im, size_t i) {
  return 0.2126 * im.rgb[3 * i] + 0.7152 * im.rgb[3 * i + 1] + 0.0722 * im.rgb[3 * i + 2];
}

// Automatic crops: windows where the comparison says the most. Each criterion picks the
// best window not overlapping the earlier ones; the page states the criterion.
std::vector<Crop> choose_crops(const ReportResult& res, int count) {
  const rd::Image& ref = res.reference.image;
  const int W = ref.width, H = ref.height;
  const int side = std::max(8, std::min(W, H) / 5);
  const int cw = std::min(side, W), ch = std::min(side, H);
  // The cone baseline, and the projected entry a renderer would run per light sample
  // (radial / irradiance, else the first projected entry).
  auto errors = [&](rd::SamplerKind sa) -> const ErrorMaps& {
    const Entry* e = res.find({Map::radial, rd::LightSelection::irradiance}, sa);
    for (const Entry& x : res.entries)
      if (!e && x.sampler == sa && x.strategy.map != Map::cone) e = &x;
    return (e ? *e : res.baseline_of(sa)).equal_spp().errors;
  };
  const ErrorMaps& cone_ind = res.baseline_of(rd::SamplerKind::independent).equal_spp().errors;
  const ErrorMaps& rad_str = errors(rd::SamplerKind::stratified);
  const ErrorMaps& rad_ind = errors(rd::SamplerKind::independent);
  const ErrorMaps& rad_sob = errors(rd::SamplerKind::sobol);
  std::vector<double> lit(size_t(W) * size_t(H));
  for (size_t i = 0; i < lit.size(); ++i) lit[i] = luminance(ref, i) > 1e-4 ? 1.0 : 0.0;
  const SummedArea a_lit(W, H, lit), a_cone(W, H, cone_ind.rse), a_rstr(W, H, rad_str.rse),
      a_rind(W, H, rad_ind.rse), a_rsob(W, H, rad_sob.rse);
  const double tiny = 1e-12, min_lit = 0.5 * cw * ch;
  struct Criterion {
    const char *name, *label, *why;
    std::function<double(const Rect&)> score;
  };
  const std::vector<Criterion> criteria = {
      {"cone_worst", "where cone sampling is worst",
       "highest mean relative squared error of the cone baseline (independent) at the largest spp",
       [&](const Rect& r) { return a_lit.sum(r) < min_lit ? -1.0 : a_cone.sum(r); }},
      {"largest_gain", "where projected sampling gains most",
       "highest ratio of the cone baseline's error (independent) to radial / irradiance / "
       "stratified error",
       [&](const Rect& r) {
         return a_lit.sum(r) < min_lit ? -1.0 : (a_cone.sum(r) + tiny) / (a_rstr.sum(r) + tiny);
       }},
      {"residual", "where projected sampling keeps error (visibility: penumbrae, shadows)",
       "highest mean relative squared error of radial / irradiance / sobol",
       [&](const Rect& r) { return a_lit.sum(r) < min_lit ? -1.0 : a_rsob.sum(r); }},
      {"stratification", "where stratification helps most",
       "highest ratio of radial / irradiance independent error to stratified error",
       [&](const Rect& r) {
         return a_lit.sum(r) < min_lit ? -1.0 : (a_rind.sum(r) + tiny) / (a_rstr.sum(r) + tiny);
       }},
  };
  std::vector<Crop> out;
  std::vector<Rect> taken;
  for (const Criterion& c : criteria) {
    if (int(out.size()) >= count) break;
    Rect r;
    if (!best_window(W, H, cw, ch, taken, c.score, &r, nullptr)) continue;
    taken.push_back(r);
    out.push_back({c.name, c.label, c.why, r, 0});
  }
  return out;
}

std::vector<Crop> given_crops(const std::vector<CropRequest>& req, int W, int H) {
  std::vector<Crop> out;
  for (const CropRequest& q : req) {
    Rect r{int(std::floor(q.x * W)), int(std::floor(q.y * H)),
           std::max(1, int(std::lround(q.w * W))), std::max(1, int(std::lround(q.h * H)))};
    r.x = std::clamp(r.x, 0, W - 1);
    r.y = std::clamp(r.y, 0, H - 1);
    r.w = std::min(r.w, W - r.x);
    r.h = std::min(r.h, H - r.y);
    out.push_back({q.name, q.name, "given with --crop", r, 0});
  }
  return out;
}

// The measured regions of the reference's pass; classes without pixels are left out.
std::vector<Region> regions_of(const ReportResult& res) {
  struct Def {
    rd::PixelClass cls;
    const char* label;
  };
  const Def defs[] = {
      {rd::PixelClass::diffuse, "unoccluded diffuse (every light sample unoccluded)"},
      {rd::PixelClass::penumbra, "penumbra (diffuse, some light samples occluded)"},
      {rd::PixelClass::shadow, "shadow (diffuse, every light sample occluded)"},
      {rd::PixelClass::glossy, "glossy (rough plastic, rough conductor)"},
  };
  std::vector<Region> out;
  if (res.pixel_class.empty()) return out;
  for (const Def& d : defs) {
    Region r;
    r.cls = d.cls;
    r.name = rd::pixel_class_name(d.cls);
    r.label = d.label;
    r.in.resize(res.pixel_class.size());
    for (size_t i = 0; i < r.in.size(); ++i) r.in[i] = res.pixel_class[i] == d.cls;
    r.pixels = size_t(std::count(r.in.begin(), r.in.end(), true));
    if (r.pixels == 0) continue;
    r.fraction = double(r.pixels) / double(r.in.size());
    r.reference_estimated_mse = stats_where(res.reference.floor, r.in).mse;
    out.push_back(std::move(r));
  }
  return out;
}

void compare(Run& run, const Run& cone) {
  run.efficiency = run.stats.mse > 0 && run.seconds > 0 ? 1 / (run.stats.mse * run.seconds) : 0;
  const double ceff =
      cone.stats.mse > 0 && cone.seconds > 0 ? 1 / (cone.stats.mse * cone.seconds) : 0;
  run.rmse_vs_cone = cone.stats.rmse > 0 ? run.stats.rmse / cone.stats.rmse : 0;
  run.mse_vs_cone = cone.stats.mse > 0 ? run.stats.mse / cone.stats.mse : 0;
  run.efficiency_vs_cone = ceff > 0 ? run.efficiency / ceff : 0;
  run.region_rmse_vs_cone.clear();
  for (size_t k = 0; k < run.region_stats.size() && k < cone.region_stats.size(); ++k) {
    const double c = cone.region_stats[k].rmse;
    run.region_rmse_vs_cone.push_back(c > 0 ? run.region_stats[k].rmse / c : 0);
  }
}

Fit fit(const std::vector<double>& x, const std::vector<double>& y) {
  Fit f;
  f.ok = fit_power_law(x, y, &f.rate, &f.log10_c);
  return f;
}

std::string num(double v, int digits = 3) {
  return num_text(v, digits);
}

std::string label(const Entry& e) {
  return strategy_label(e.strategy);
}

// Where and why the best projected entry wins or loses at equal time against the best
// cone entry, from the numbers.
Verdict verdict(const ReportResult& res, rd::SamplerKind sampler) {
  Verdict v;
  v.sampler = sampler;
  const Entry& cone = res.baseline_of(sampler);
  const Entry* best = best_projected(res, sampler);
  v.cone_key = cone.key;
  v.cone_rmse = cone.equal_time.stats.rmse;
  if (!best) return v;
  v.best_key = best->key;
  v.best_rmse = best->equal_time.stats.rmse;
  v.ratio = v.cone_rmse > 0 ? v.best_rmse / v.cone_rmse : 0;
  v.holds = v.best_rmse < v.cone_rmse;
  const std::string s = rd::sampler_name(sampler);
  std::string w = label(*best) + " / " + s + ": RMSE " + num(v.best_rmse, 4) + " vs " +
                  label(cone) + " " + num(v.cone_rmse, 4) + " (" + num(v.ratio) +
                  "x) at equal time, with " + std::to_string(best->equal_time.spp) +
                  " spp against the cone's " + std::to_string(cone.equal_time.spp) +
                  " (cost per sample " + num(best->cost_vs_cone) + "x the cone's)";
  const double at_spp = best->equal_spp().rmse_vs_cone;
  w += "; at equal spp its RMSE is " + num(at_spp) + "x the cone's";
  std::string better, worse;
  for (size_t k = 0; k < res.regions.size(); ++k) {
    const double c = cone.equal_time.region_stats[k].rmse;
    const double b = best->equal_time.region_stats[k].rmse;
    if (!(c > 0)) continue;
    std::string item = res.regions[k].name + " " + num(b / c) + "x";
    std::string& list = b < c ? better : worse;
    list += (list.empty() ? "" : ", ") + item;
  }
  if (!better.empty() || !worse.empty())
    w += ". Per region at equal time: " + (better.empty() ? "" : "lower in " + better) +
         (better.empty() || worse.empty() ? "" : "; ") +
         (worse.empty() ? "" : "higher in " + worse);
  if (!v.holds) {
    w = "Projected sampling does not beat the cone here. " + w + ". ";
    if (at_spp < 1)
      w += "It wins per sample but its extra cost per sample (" + num(best->cost_vs_cone) +
           "x) leaves too few samples in the time budget.";
    else
      w += "It loses even per sample: the remaining error is visibility (shadow rays that "
           "miss), which the map does not reduce, not the light's projected solid angle.";
  }
  v.why = w + (w.back() == '.' ? "" : ".");
  return v;
}

// The baseline of each sampler: its cone entry with the lowest equal-time RMSE.
void choose_baselines(ReportResult& res) {
  res.baseline_keys.clear();
  for (rd::SamplerKind sa : kSamplers) {
    const Entry* best = nullptr;
    for (const Entry& e : res.entries)
      if (e.sampler == sa && e.strategy.map == Map::cone &&
          (!best || e.equal_time.stats.rmse < best->equal_time.stats.rmse))
        best = &e;
    res.baseline_keys.push_back(best ? best->key : std::string());
  }
}

std::vector<SameSelection> same_selection(const ReportResult& res) {
  std::vector<SameSelection> out;
  for (const Entry& e : res.entries) {
    if (e.strategy.map == Map::cone) continue;
    const Entry* c = res.find({Map::cone, e.strategy.selection}, e.sampler);
    if (!c) continue;
    SameSelection q;
    q.key = e.key;
    q.cone_key = c->key;
    q.sampler = e.sampler;
    q.selection = e.strategy.selection;
    q.rmse = e.equal_time.stats.rmse;
    q.cone_rmse = c->equal_time.stats.rmse;
    q.ratio = q.cone_rmse > 0 ? q.rmse / q.cone_rmse : 0;
    const double ce = c->equal_time.stats.mse * c->equal_time.seconds;
    const double ee = e.equal_time.stats.mse * e.equal_time.seconds;
    q.efficiency_ratio = ee > 0 ? ce / ee : 0;
    out.push_back(q);
  }
  return out;
}

} // namespace

void measure(const ReportOptions& o, ReportResult& res) {
  const double clamp = o.error_clamp;
  const int W = res.width, H = res.height;
  for (Entry& e : res.entries) {
    for (Run& r : e.runs) measure_run(r, res.reference.image, clamp);
    measure_run(e.equal_time, res.reference.image, clamp);
    if (e.antialiased && res.aa_reference)
      measure_run(*e.antialiased, res.aa_reference->image, clamp);
  }
  res.crops = o.crops.empty() ? choose_crops(res, o.crop_count) : given_crops(o.crops, W, H);
  for (Crop& c : res.crops)
    c.reference_estimated_mse =
        stats(res.reference.floor, c.rect.x, c.rect.y, c.rect.w, c.rect.h).mse;
  res.regions = regions_of(res);
  // Directly seen emitters and their filter footprint: their pixel-coverage noise is the
  // same for every strategy.
  std::vector<bool> away;
  if (!res.pixel_class.empty()) {
    away = rd::emitter_mask(res.pixel_class, W, H, res.aa_filter_radius);
    away.flip();
  }
  auto per_part = [&](Run& r) {
    for (const Crop& c : res.crops)
      r.crop_stats.push_back(stats(r.errors, c.rect.x, c.rect.y, c.rect.w, c.rect.h));
    for (const Region& g : res.regions) r.region_stats.push_back(stats_where(r.errors, g.in));
  };
  for (Entry& e : res.entries) {
    for (Run& r : e.runs) per_part(r);
    per_part(e.equal_time);
    if (e.antialiased && !away.empty())
      e.antialiased->unmasked = stats_where(e.antialiased->errors, away);
  }

  choose_baselines(res);
  double smallest = -1;
  for (Entry& e : res.entries) {
    const Entry& cone = res.cone_of(e);
    for (size_t k = 0; k < e.runs.size(); ++k) compare(e.runs[k], cone.runs[k]);
    compare(e.equal_time, cone.equal_time);
    if (e.antialiased && cone.antialiased) compare(*e.antialiased, *cone.antialiased);
    e.cost_vs_cone =
        cone.seconds_per_sample > 0 ? e.seconds_per_sample / cone.seconds_per_sample : 0;
    std::vector<double> xs, ts, ys;
    for (const Run& r : e.runs) {
      xs.push_back(r.spp);
      ts.push_back(r.seconds);
      ys.push_back(r.stats.mse);
      if (smallest < 0 || r.stats.mse < smallest) smallest = r.stats.mse;
    }
    smallest = std::min(smallest, e.equal_time.stats.mse);
    e.spp_fit = fit(xs, ys);
    e.time_fit = fit(ts, ys);
    for (size_t k = 0; k < res.crops.size(); ++k) {
      std::vector<double> cy;
      for (const Run& r : e.runs) cy.push_back(r.crop_stats[k].mse);
      e.crop_fits.push_back(fit(xs, cy));
    }
  }
  res.reference.smallest_compared_mse = std::max(0.0, smallest);
  if (res.aa_reference) {
    double s = -1;
    for (const Entry& e : res.entries)
      if (e.antialiased && (s < 0 || e.antialiased->stats.mse < s)) s = e.antialiased->stats.mse;
    res.aa_reference->smallest_compared_mse = std::max(0.0, s);
  }
  res.verdicts.clear();
  for (size_t k = 0; k < std::size(kSamplers); ++k)
    if (!res.baseline_keys[k].empty()) res.verdicts.push_back(verdict(res, kSamplers[k]));
  res.same_selection = same_selection(res);
  res.alpha_beta = summarize_alpha_beta(res.alpha_beta.counts, res.configurations);
  res.findings = findings(res);

  // Error-map colour range (log10 of relative squared error): a 5-decade window whose top
  // is the 99.5th percentile of the cone baseline (independent) at the largest spp.
  const double top = std::max(
      1e-12, quantile(res.baseline_of(rd::SamplerKind::independent).equal_spp().errors.rse, 0.995));
  res.vmax = std::ceil(std::log10(top));
  res.vmin = res.vmax - 5;
}

} // namespace nusselt::report
