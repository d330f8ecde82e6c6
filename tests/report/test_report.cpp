// Report helpers (error metrics, power-law fits, window search, map-figure data) and the
// measure / JSON / HTML phases on a synthetic result (no rendering).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "report/cone_variance.h"
#include "report/findings.h"
#include "report/map_figure.h"
#include "report/metrics.h"
#include "report/phases.h"

using namespace nusselt;
using namespace nusselt::report;

TEST(ReportMetrics, MseRelMseAndClamp) {
  const std::vector<float> ref{0.5f, 0.5f, 0.5f, 10.f, 10.f, 10.f};
  const std::vector<float> img{0.6f, 0.4f, 0.5f, 20.f, 20.f, 20.f};
  const ErrorMaps e = error_maps({2, 1, img.data()}, {2, 1, ref.data()}, 1.0);
  // The second pixel is clamped to 1 in both: no error.
  EXPECT_NEAR(e.se[0], (0.01 + 0.01) / 3, 1e-7);
  EXPECT_EQ(e.se[1], 0.0);
  const ErrorStats s = stats(e);
  EXPECT_NEAR(s.mse, (0.02 / 3) / 2, 1e-7);
  EXPECT_NEAR(s.relmse, (0.02 / 3 / 0.26) / 2, 1e-6);
  const ErrorMaps u = error_maps({2, 1, img.data()}, {2, 1, ref.data()}, 0);
  EXPECT_NEAR(u.se[1], 100.0, 1e-9);
  const ErrorStats w = stats_where(u, {false, true});
  EXPECT_NEAR(w.mse, 100.0, 1e-9);
  EXPECT_EQ(stats_where(u, {false, false}).mse, 0.0);
  EXPECT_THROW(stats_where(u, {true}), std::invalid_argument);
}

TEST(ReportMetrics, PowerLawFit) {
  std::vector<double> x{1, 4, 16, 64}, y;
  for (double v : x) y.push_back(3.0 * std::pow(v, -1.5));
  double rate = 0, c = 0;
  ASSERT_TRUE(fit_power_law(x, y, &rate, &c));
  EXPECT_NEAR(rate, -1.5, 1e-12);
  EXPECT_NEAR(c, std::log10(3.0), 1e-12);
  EXPECT_FALSE(fit_power_law({1}, {1}, &rate, &c));
}

TEST(ReportMetrics, BestWindowAvoidsTaken) {
  const int W = 32, H = 16;
  std::vector<double> v(W * H, 0.0);
  v[5 * W + 5] = 10; // hot spot
  v[10 * W + 25] = 5;
  const SummedArea a(W, H, v);
  auto score = [&](const Rect& r) { return a.sum(r); };
  Rect r;
  ASSERT_TRUE(best_window(W, H, 8, 8, {}, score, &r, nullptr));
  EXPECT_TRUE(r.x <= 5 && 5 < r.x + 8 && r.y <= 5 && 5 < r.y + 8);
  Rect r2;
  ASSERT_TRUE(best_window(W, H, 8, 8, {r}, score, &r2, nullptr));
  EXPECT_FALSE(overlaps(r, r2));
  EXPECT_TRUE(r2.x <= 25 && 25 < r2.x + 8);
}

// Every warped stratum point of both maps lies in the cap, above the horizon, for each
// configuration the report draws.
TEST(ReportMapFigure, PointsInsideTheRegion) {
  for (auto [alpha, beta] : {std::pair{0.45, 0.9}, {0.8, 0.25}, {0.8, -0.25}}) {
    MapFigureOptions o;
    o.alpha = alpha;
    o.beta = beta;
    const auto j = map_figure_data(o);
    const auto cap = ProjectedCap<double>::local(alpha, beta);
    const auto& maps = j.at("maps");
    ASSERT_EQ(maps.size(), 2u);
    for (const auto& m : maps) {
      const auto& pts = m.at("points");
      ASSERT_EQ(pts.size(), 256u);
      for (const auto& p : pts) {
        const double x = p.at(0).get<double>(), y = p.at(1).get<double>();
        const double z2 = 1 - x * x - y * y;
        ASSERT_GE(z2, -1e-12);
        EXPECT_TRUE(cap.in_cap({x, y, std::sqrt(std::fmax(0.0, z2))})) << alpha << " " << beta;
      }
      EXPECT_EQ(m.at("cells").size(), 256u);
    }
  }
  MapFigureOptions bad;
  bad.alpha = 0.3;
  bad.beta = -0.5;
  EXPECT_THROW(map_figure_data(bad), std::invalid_argument);
}

namespace {

constexpr int kW = 16, kH = 8;

// The reference is 0.5 everywhere; the left half of the image is unoccluded diffuse, the
// right half penumbra. A run is the reference offset by +-d (alternating), d per half.
rd::Image offset_image(double d_left, double d_right) {
  rd::Image im;
  im.width = kW;
  im.height = kH;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double d = (x < kW / 2 ? d_left : d_right) * ((x + y) % 2 ? 1 : -1);
      for (int c = 0; c < 3; ++c) im.rgb.push_back(float(0.5 + d));
    }
  return im;
}

Run run_of(const std::string& tag, int spp, double seconds, rd::Image im) {
  Run r;
  r.tag = tag;
  r.spp = spp;
  r.seconds = r.cpu_seconds = r.wall_seconds = seconds;
  r.samples = uint64_t(kW) * kH * uint64_t(spp);
  r.image = std::move(im);
  return r;
}

// cone: error 0.06 everywhere with every light (the best cone entry), 0.12 uniform, 0.1
// by power. Projected maps: 0.05 everywhere with independent and stratified samples; with
// Sobol 0.02 on the diffuse half but 0.3 in the penumbra, so they lose there, per sample.
double cone_error(rd::LightSelection s) {
  return s == rd::LightSelection::all ? 0.06 : s == rd::LightSelection::uniform ? 0.12 : 0.1;
}

ReportResult synthetic() {
  ReportResult res;
  res.width = kW;
  res.height = kH;
  res.spp_list = {4, 16};
  res.max_spp = 16;
  res.reference.spp = 64;
  res.reference.image = offset_image(0, 0);
  res.reference.floor = error_maps({kW, kH, res.reference.image.rgb.data()},
                                   {kW, kH, res.reference.image.rgb.data()}, 1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      res.pixel_class.push_back(x < kW / 2 ? rd::PixelClass::diffuse : rd::PixelClass::penumbra);
  res.configurations = {0, 10, 60, 20, 10, 0};
  for (const Strategy& st : default_strategies()) {
    for (rd::SamplerKind sa : kSamplers) {
      Entry e;
      e.strategy = st;
      e.sampler = sa;
      e.key = entry_key(st, sa);
      const bool cone = st.map == Map::cone, sobol = sa == rd::SamplerKind::sobol;
      const double c = cone_error(st.selection);
      const double dl = cone ? c : sobol ? 0.02 : 0.05, dr = cone ? c : sobol ? 0.3 : 0.05;
      const double cost = cone ? 1.0 : 2.0; // seconds per 16 spp
      for (int spp : res.spp_list)
        e.runs.push_back(
            run_of("spp" + std::to_string(spp), spp, cost * spp / 16, offset_image(dl, dr)));
      e.seconds_per_sample = cost / (16.0 * kW * kH);
      e.equal_time = run_of("time", cone ? 16 : 8, 1.0, offset_image(dl, dr));
      res.entries.push_back(std::move(e));
    }
  }
  return res;
}

} // namespace

TEST(ReportMeasure, ComparesWithConeAndExplainsTheVerdict) {
  ReportResult res = synthetic();
  ReportOptions o;
  o.crop_count = 1;
  measure(o, res);
  const Entry& rad =
      *res.find({Map::radial, rd::LightSelection::irradiance}, rd::SamplerKind::independent);
  EXPECT_NEAR(rad.equal_time.stats.rmse, 0.05, 1e-6);
  // Against the best cone entry (cone / all), not cone / power.
  ASSERT_EQ(res.baseline_keys.size(), 3u);
  for (const std::string& k : res.baseline_keys) EXPECT_EQ(k.rfind("cone_all_", 0), 0u) << k;
  EXPECT_NEAR(rad.equal_time.rmse_vs_cone, 0.05 / 0.06, 1e-5);
  EXPECT_NEAR(rad.cost_vs_cone, 2.0, 1e-12);
  ASSERT_EQ(res.regions.size(), 2u); // diffuse and penumbra; no shadow or glossy pixels
  EXPECT_EQ(res.regions[0].name, "diffuse");
  EXPECT_NEAR(res.regions[1].fraction, 0.5, 1e-12);
  ASSERT_EQ(res.crops.size(), 1u);
  EXPECT_EQ(res.crops[0].name, "cone_worst");
  ASSERT_EQ(res.verdicts.size(), 3u);
  EXPECT_TRUE(res.verdicts[0].holds);
  EXPECT_TRUE(res.verdicts[1].holds);
  const Verdict& sobol = res.verdicts[2];
  EXPECT_EQ(sobol.sampler, rd::SamplerKind::sobol);
  EXPECT_FALSE(sobol.holds);
  EXPECT_EQ(sobol.cone_key, "cone_all_sobol");
  EXPECT_NEAR(sobol.ratio, std::sqrt((0.02 * 0.02 + 0.3 * 0.3) / 2) / 0.06, 1e-4);
  // Where (per region, with the ratios) and why (it loses per sample too).
  EXPECT_NE(sobol.why.find("does not beat"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("lower in diffuse 0.333x"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("higher in penumbra 5x"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("loses even per sample"), std::string::npos) << sobol.why;
  // The map's own effect: every projected entry with `all` against cone / all; irradiance
  // selection has no cone twin here.
  ASSERT_EQ(res.same_selection.size(), 9u);
  for (const SameSelection& q : res.same_selection) {
    EXPECT_EQ(q.selection, rd::LightSelection::all);
    EXPECT_EQ(q.cone_key, std::string("cone_all_") + rd::sampler_name(q.sampler));
  }
  EXPECT_NEAR(res.same_selection[0].ratio, 0.05 / 0.06, 1e-5);
  // The finding on unoccluded diffuse pixels names the ratios.
  ASSERT_FALSE(res.findings.empty());
  EXPECT_EQ(res.findings[0].name, "pays");
  EXPECT_NE(res.findings[0].text.find("sobol 0.333x"), std::string::npos) << res.findings[0].text;
}

TEST(ReportJson, KeepsTheKeysAndAddsSelection) {
  ReportResult res = synthetic();
  ReportOptions o;
  o.crop_count = 1;
  measure(o, res);
  const auto j = to_json(res);
  ASSERT_EQ(j.at("results").size(), 3 * std::size(kDefaultEntries));
  auto result = [&](const std::string& key) {
    for (const auto& r : j.at("results"))
      if (r.at("key") == key) return r;
    ADD_FAILURE() << "no " << key;
    return j.at("results").at(0);
  };
  const auto& first = j.at("results").at(0);
  EXPECT_EQ(first.at("strategy"), "cone");
  EXPECT_EQ(first.at("selection"), "all");
  EXPECT_EQ(first.at("sampler"), "independent");
  EXPECT_EQ(first.at("equal_spp").at("rmse_vs_cone"), 1.0);
  const auto power = result("cone_power_independent");
  EXPECT_EQ(power.at("key"), "cone_power_independent");
  EXPECT_NEAR(power.at("equal_time").at("rmse_vs_cone").get<double>(), 0.1 / 0.06, 1e-5);
  const auto rad = result("radial_irradiance_independent");
  EXPECT_EQ(rad.at("key"), "radial_irradiance_independent");
  EXPECT_NEAR(rad.at("equal_time").at("rmse_vs_cone").get<double>(), 0.05 / 0.06, 1e-5);
  EXPECT_EQ(j.at("baselines").at(1).at("key"), "cone_all_stratified");
  const auto& v = j.at("equal_time_verdict").at(0);
  EXPECT_EQ(v.at("best_cone"), "cone_all_independent");
  EXPECT_NEAR(v.at("best_cone_rmse").get<double>(), 0.06, 1e-6);
  EXPECT_EQ(j.at("same_selection").size(), 9u);
  EXPECT_EQ(j.at("same_selection").at(0).at("cone"), "cone_all_independent");
  EXPECT_NEAR(rad.at("equal_time").at("regions").at("penumbra").at("rmse").get<double>(), 0.05,
              1e-6);
  EXPECT_NEAR(j.at("configurations").at("ellipse").at("fraction").get<double>(), 0.6, 1e-12);
  EXPECT_EQ(j.at("equal_time_verdict").at(2).at("projected_wins"), false);
}

TEST(ReportHtml, NumbersFromTheResultAndNoEarlyScriptEnd) {
  ReportResult res = synthetic();
  res.command = "nusselt report </script><b>";
  ReportOptions o;
  o.crop_count = 1;
  measure(o, res);
  const auto j = to_json(res);
  const std::string h = build_html(res, j);
  size_t scripts = 0, ends = 0;
  for (size_t at = h.find("<script"); at != std::string::npos; at = h.find("<script", at + 1))
    ++scripts;
  for (size_t at = h.find("</script>"); at != std::string::npos; at = h.find("</script>", at + 1))
    ++ends;
  EXPECT_EQ(scripts, ends);
  EXPECT_NE(h.find("projected sampling does not win"), std::string::npos);
  EXPECT_NE(h.find("light transport only"), std::string::npos);
  EXPECT_NE(h.find("Where the gain is"), std::string::npos);
  EXPECT_NE(h.find("Where the method pays"), std::string::npos);
  EXPECT_NE(h.find("Where it does not"), std::string::npos);
  // One sentence names the baseline of every ratio and why.
  EXPECT_NE(h.find("cone / all for independent, cone / all for stratified"), std::string::npos);
  EXPECT_NE(h.find("data-mode=\"same_selection\""), std::string::npos);
  EXPECT_EQ(h.find("Secondary: anti-aliased"), std::string::npos); // none rendered
}

// A renderer without the passes: no regions, no configurations; the page says so.
TEST(ReportMeasure, WithoutPassesLeavesTheRegionTablesOut) {
  ReportResult res = synthetic();
  res.pixel_class.clear();
  res.configurations.clear();
  ReportOptions o;
  o.crop_count = 1;
  measure(o, res);
  EXPECT_TRUE(res.regions.empty());
  for (const Entry& e : res.entries) EXPECT_TRUE(e.equal_time.region_stats.empty());
  ASSERT_EQ(res.verdicts.size(), 3u);
  EXPECT_EQ(res.verdicts[2].why.find("Per region"), std::string::npos);
  const auto j = to_json(res);
  EXPECT_TRUE(j.at("regions").empty());
  EXPECT_FALSE(j.at("results").at(0).at("equal_time").contains("regions"));
  const std::string h = build_html(res, j);
  EXPECT_NE(h.find("gave no pixel-class pass"), std::string::npos);
  EXPECT_EQ(h.find("set-ups by configuration"), std::string::npos);
}

TEST(ReportEntries, ParsesMapsAndSelections) {
  const auto v = parse_entries("cone:all,radial:irradiance,cone:all,hybrid:uniform");
  ASSERT_EQ(v.size(), 3u); // the repeat dropped
  EXPECT_EQ(v[1].map, Map::radial);
  EXPECT_EQ(v[1].selection, rd::LightSelection::irradiance);
  EXPECT_EQ(v[2].map, Map::hybrid);
  EXPECT_THROW(parse_entries("cone:nothing"), std::invalid_argument);
  EXPECT_THROW(parse_entries("cone"), std::invalid_argument);
  EXPECT_THROW(parse_entries("radial:all"), std::invalid_argument); // no cone baseline
  EXPECT_THROW(parse_entries(""), std::invalid_argument);
  const auto d = default_strategies();
  EXPECT_EQ(d.size(), std::size(kDefaultEntries));
  EXPECT_EQ(d.front().map, Map::cone);
}

// The cap about the normal (beta = pi/2): E[cos] = (1 + cos a) / 2 and
// E[cos^2] = (1 + cos a + cos^2 a) / 3 in closed form.
TEST(ReportConeVariance, CapAboutTheNormalMatchesTheClosedForm) {
  for (double a : {0.01, 0.2, 0.7, 1.2, 1.5707963267948966}) {
    const ConeMoments m = cone_moments(a, kPi / 2);
    const double c = std::cos(a);
    EXPECT_NEAR(m.mean, (1 + c) / 2, 1e-12) << a;
    EXPECT_NEAR(m.mean_square, (1 + c + c * c) / 3, 1e-12) << a;
    const double rv = (1 + c + c * c) / 3 / ((1 + c) * (1 + c) / 4) - 1;
    EXPECT_NEAR(cone_relative_variance(a, kPi / 2), rv, 1e-10) << a;
  }
}

// A cap wholly above the horizon (beta >= alpha): E[w] = axis (1 + cos a) / 2, and
// E[w w^T] = m2 axis axis^T + (1 - m2) / 2 (I - axis axis^T), m2 = (1 + cos a + cos^2 a) / 3.
TEST(ReportConeVariance, CapAboveTheHorizonMatchesTheClosedForm) {
  for (auto [a, b] : {std::pair{0.1, 0.3}, {0.5, 0.5}, {0.3, 1.2}, {1.0, 1.1}}) {
    const ConeMoments m = cone_moments(a, b);
    const double c = std::cos(a), m2 = (1 + c + c * c) / 3, sb = std::sin(b), cb = std::cos(b);
    EXPECT_NEAR(m.mean, sb * (1 + c) / 2, 1e-12) << a << " " << b;
    EXPECT_NEAR(m.mean_square, sb * sb * m2 + cb * cb * (1 - m2) / 2, 1e-12) << a << " " << b;
  }
}

// Across the horizon there is no closed form: a second estimator, a fine midpoint rule in
// (u, phi) of the clipped cosine itself.
TEST(ReportConeVariance, CapAcrossTheHorizonMatchesAMidpointRule) {
  for (auto [a, b] : {std::pair{0.6, 0.2}, {0.6, -0.3}, {0.05, 0.01}, {1.3, 0.0}}) {
    const int n = 1200;
    const double ca = std::cos(a);
    double s1 = 0, s2 = 0;
    for (int i = 0; i < n; ++i) {
      const double u = ca + (1 - ca) * (i + 0.5) / n, r = std::sqrt(1 - u * u);
      for (int k = 0; k < n; ++k) {
        const double phi = 2 * kPi * (k + 0.5) / n;
        const double c = std::max(0.0, u * std::sin(b) + r * std::cos(b) * std::cos(phi));
        s1 += c, s2 += c * c;
      }
    }
    const double N = double(n) * n;
    const ConeMoments m = cone_moments(a, b);
    EXPECT_NEAR(m.mean, s1 / N, 2e-5 * (s1 / N)) << a << " " << b;
    EXPECT_NEAR(m.mean_square, s2 / N, 2e-5 * (s2 / N)) << a << " " << b;
  }
  EXPECT_LT(cone_relative_variance(0.3, -0.3), 0); // wholly below: no irradiance
  EXPECT_LT(cone_relative_variance(0.0, 0.5), 0);
  // Small caps: the cone's cosine hardly varies (relative variance ~ alpha^2).
  EXPECT_LT(cone_relative_variance(0.01, 0.5), 1e-4);
  EXPECT_GT(cone_relative_variance(0.01, 0.0), 0.1); // but not across the horizon
}

TEST(ReportAlphaBeta, BinsAndSummary) {
  EXPECT_EQ(rd::alpha_beta_bin(-0.1, 0), -1);
  EXPECT_EQ(rd::alpha_beta_bin(0.1, 2.0), -1);
  EXPECT_EQ(rd::alpha_beta_bin(1e-6, -kPi / 2), 0); // tiny alphas in the first bin
  for (int i = 0; i < rd::kAlphaBins; ++i) {
    EXPECT_LT(rd::alpha_bin_edge(i), rd::alpha_bin_edge(i + 1));
    const double a = 1.01 * rd::alpha_bin_edge(i),
                 b = 0.5 * (rd::beta_bin_edge(3) + rd::beta_bin_edge(4));
    EXPECT_EQ(rd::alpha_beta_bin(a, b), i * rd::kBetaBins + 3);
  }
  EXPECT_NEAR(rd::alpha_bin_edge(rd::kAlphaBins), kPi / 2, 1e-12);
  std::vector<uint64_t> counts(size_t(rd::kAlphaBins) * rd::kBetaBins, 0);
  counts[size_t(rd::alpha_beta_bin(0.01, 0.8))] = 30; // small, above the horizon
  counts[size_t(rd::alpha_beta_bin(0.5, 0.05))] = 10; // large, across it
  // invalid, invisible, ellipse, ellipse_lune, lune, inside: 4 of the 10 visible cross.
  const AlphaBeta ab = summarize_alpha_beta(counts, {0, 5, 6, 3, 1, 0});
  EXPECT_EQ(ab.total, 40u);
  EXPECT_NEAR(ab.small_fraction, 0.75, 1e-12);
  EXPECT_NEAR(ab.horizon_fraction, 0.4, 1e-12);
  EXPECT_LT(ab.median_alpha, kSmallAlpha);
  EXPECT_GT(ab.mean_cone_relvar, 0);
}
