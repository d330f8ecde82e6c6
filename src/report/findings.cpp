#include "report/findings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nusselt/cap_geometry.h>

#include "report/cone_variance.h"

namespace nusselt::report {
namespace {

constexpr double kPi = 3.14159265358979323846;

double alpha_centre(int i) {
  return std::sqrt(rd::alpha_bin_edge(i) * rd::alpha_bin_edge(i + 1));
}
double beta_centre(int j) {
  return 0.5 * (rd::beta_bin_edge(j) + rd::beta_bin_edge(j + 1));
}

std::string num(double v, int digits = 3) {
  return num_text(v, digits);
}

std::string label(const Entry& e) {
  return strategy_label(e.strategy);
}

int region_index(const ReportResult& res, rd::PixelClass cls) {
  for (size_t k = 0; k < res.regions.size(); ++k)
    if (res.regions[k].cls == cls) return int(k);
  return -1;
}

// Per sampler, the best projected entry's equal-time RMSE in region k over the best cone
// entry's: "independent 0.52x (radial / all vs cone / all), ...", with the smallest and
// largest ratio.
struct RegionRatios {
  std::string text;
  double lo = 0, hi = 0;
  bool any = false;
};

RegionRatios region_ratios(const ReportResult& res, int k) {
  RegionRatios r;
  for (rd::SamplerKind sa : kSamplers) {
    const Entry* b = best_projected(res, sa);
    if (!b || res.baseline_of(sa).strategy.map != Map::cone) continue;
    const Entry& c = res.baseline_of(sa);
    const double cr = c.equal_time.region_stats[size_t(k)].rmse;
    if (!(cr > 0)) continue;
    const double q = b->equal_time.region_stats[size_t(k)].rmse / cr;
    r.text += (r.text.empty() ? "" : ", ") + std::string(rd::sampler_name(sa)) + " " + num(q) +
              "x (" + label(*b) + " vs " + label(c) + ")";
    r.lo = r.any ? std::min(r.lo, q) : q;
    r.hi = r.any ? std::max(r.hi, q) : q;
    r.any = true;
  }
  return r;
}

std::string verdict_word(const RegionRatios& r) {
  if (r.hi < 0.9) return "lower than the cone's for every sampler";
  if (r.lo > 1.1) return "higher than the cone's for every sampler";
  if (r.lo >= 0.9 && r.hi <= 1.1) return "about even with the cone's (within 10%)";
  return "mixed against the cone's";
}

std::string region_head(const ReportResult& res, int k) {
  const Region& g = res.regions[size_t(k)];
  return num(100 * g.fraction) + "% of the pixels (" + std::to_string(g.pixels) + ")";
}

} // namespace

const Entry* best_projected(const ReportResult& res, rd::SamplerKind sampler) {
  const Entry* best = nullptr;
  for (const Entry& e : res.entries)
    if (e.sampler == sampler && e.strategy.map != Map::cone &&
        (!best || e.equal_time.stats.rmse < best->equal_time.stats.rmse))
      best = &e;
  return best;
}

AlphaBeta summarize_alpha_beta(const std::vector<uint64_t>& counts,
                               const std::vector<uint64_t>& configurations) {
  AlphaBeta ab;
  ab.counts = counts;
  if (counts.size() != size_t(rd::kAlphaBins) * rd::kBetaBins) return ab;
  std::vector<uint64_t> per_alpha(rd::kAlphaBins, 0);
  double small = 0, var_sum = 0, var_n = 0;
  for (int i = 0; i < rd::kAlphaBins; ++i)
    for (int j = 0; j < rd::kBetaBins; ++j) {
      const uint64_t n = counts[size_t(i) * rd::kBetaBins + size_t(j)];
      if (!n) continue;
      ab.total += n;
      per_alpha[size_t(i)] += n;
      const double a = alpha_centre(i), b = beta_centre(j);
      if (a < kSmallAlpha) small += double(n);
      const double v = cone_relative_variance(a, b);
      if (v >= 0) var_sum += double(n) * v, var_n += double(n);
    }
  if (!ab.total) return ab;
  ab.small_fraction = small / double(ab.total);
  uint64_t all = 0;
  for (uint64_t c : configurations) all += c;
  const auto at = [&](Configuration c) {
    return size_t(c) < configurations.size() ? configurations[size_t(c)] : 0;
  };
  const uint64_t seen = all - at(Configuration::invisible) - at(Configuration::invalid);
  ab.horizon_fraction =
      seen > 0 ? double(at(Configuration::ellipse_lune) + at(Configuration::lune)) / double(seen)
               : 0;
  ab.mean_cone_relvar = var_n > 0 ? var_sum / var_n : 0;
  uint64_t acc = 0;
  for (int i = 0; i < rd::kAlphaBins; ++i) {
    acc += per_alpha[size_t(i)];
    if (2 * acc >= ab.total) {
      ab.median_alpha = alpha_centre(i);
      break;
    }
  }
  return ab;
}

namespace {

// A region's finding: its share of the pixels, the verdict word and the ratios, and why.
void region_finding(const ReportResult& res, rd::PixelClass cls, const char* name, const char* head,
                    const char* why, std::vector<Finding>* out) {
  const int k = region_index(res, cls);
  if (k < 0) return;
  const RegionRatios r = region_ratios(res, k);
  if (!r.any) return;
  out->push_back({name, std::string(head) + ", " + region_head(res, k) +
                            ": the best projected entry's RMSE at equal time is " +
                            verdict_word(r) + ": " + r.text + ". " + why});
}

std::string small_lights_text(const AlphaBeta& ab) {
  // The cone's relative variance over the small caps alone.
  double vs = 0, ns = 0;
  for (int i = 0; i < rd::kAlphaBins; ++i)
    for (int j = 0; j < rd::kBetaBins; ++j) {
      const uint64_t n = ab.counts[size_t(i) * rd::kBetaBins + size_t(j)];
      const double v = cone_relative_variance(alpha_centre(i), beta_centre(j));
      if (n && alpha_centre(i) < kSmallAlpha && v >= 0) vs += double(n) * v, ns += double(n);
    }
  std::string t = num(100 * ab.small_fraction) + "% of the scene's " + std::to_string(ab.total) +
                  " (shading point, light) set-ups are caps of alpha < " + num(kSmallAlpha) +
                  " rad (median alpha " + num(ab.median_alpha) +
                  " rad); over all set-ups one cone sample's relative variance at an "
                  "unoccluded diffuse point averages (at the histogram's bin centres) " +
                  num(ab.mean_cone_relvar) + " (projected: 0)";
  if (ns > 0)
    t += ", over the small caps alone " + num(vs / ns) +
         ": cos(theta) hardly varies over a small cap, so exact projected sampling of it "
         "removes little, and what is left is visibility and the BSDF";
  return t + ". " + num(100 * ab.horizon_fraction) +
         "% of the visible set-ups cross the horizon (ellipse + lune and lune), where the cone "
         "wastes samples below it.";
}

} // namespace

std::vector<Finding> findings(const ReportResult& res) {
  std::vector<Finding> out;
  region_finding(res, rd::PixelClass::diffuse, "pays", "Unoccluded diffuse pixels",
                 "There the projected maps' estimate has no variance from the light at all "
                 "(exactly 0 for a diffuse point).",
                 &out);
  if (res.alpha_beta.total > 0) out.push_back({"small_lights", small_lights_text(res.alpha_beta)});
  region_finding(res, rd::PixelClass::glossy, "glossy_mis", "Glossy pixels",
                 "With MIS the BSDF samples carry sharp lobes, and a light sample's density "
                 "follows the cosine over the light, not the lobe: the map does not help where "
                 "the lobe, not the cosine, varies.",
                 &out);
  region_finding(res, rd::PixelClass::shadow, "shadow", "Fully shadowed pixels",
                 "Every light sample there is occluded; the error is visibility (and indirect "
                 "light), which the map does not reduce, and equal time gives the cheaper "
                 "sampler more samples.",
                 &out);
  return out;
}

nlohmann::ordered_json variance_figure_data(const std::vector<Overlay>& overlays,
                                            const std::string& title) {
  const int na = 97, nb = 121;
  std::vector<double> alphas, betas;
  for (int i = 0; i < na; ++i)
    alphas.push_back(rd::kAlphaMin * std::pow(kPi / 2 / rd::kAlphaMin, double(i) / (na - 1)));
  for (int j = 0; j < nb; ++j) betas.push_back((double(j) / (nb - 1) - 0.5) * kPi);
  const std::vector<double> v = cone_relative_variance_grid(alphas, betas);
  std::vector<double> ae, be;
  for (int i = 0; i <= rd::kAlphaBins; ++i) ae.push_back(rd::alpha_bin_edge(i));
  for (int j = 0; j <= rd::kBetaBins; ++j) be.push_back(rd::beta_bin_edge(j));
  nlohmann::ordered_json ov = nlohmann::ordered_json::array();
  for (const Overlay& o : overlays) {
    uint64_t total = 0;
    for (uint64_t c : o.counts) total += c;
    if (!total || o.counts.size() != size_t(rd::kAlphaBins) * rd::kBetaBins) continue;
    std::vector<double> f;
    for (uint64_t c : o.counts) f.push_back(double(c) / double(total));
    ov.push_back({{"label", o.label}, {"fraction", f}});
  }
  return {{"title", title},    {"alpha", alphas},  {"beta", betas}, {"cone_relative_variance", v},
          {"alpha_edges", ae}, {"beta_edges", be}, {"overlays", ov}};
}

} // namespace nusselt::report
