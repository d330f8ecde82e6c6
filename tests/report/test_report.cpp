// Report helpers (error metrics, power-law fits, window search, map-figure data) and the
// measure / JSON / HTML phases on a synthetic result (no rendering).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

// cone: error 0.1 everywhere. Projected maps: 0.05 everywhere with independent and
// stratified samples; with Sobol 0.02 on the diffuse half but 0.3 in the penumbra, so
// they lose there, per sample.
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
  for (const Strategy& st : kStrategies) {
    for (rd::SamplerKind sa : kSamplers) {
      Entry e;
      e.strategy = st;
      e.sampler = sa;
      e.key = entry_key(st, sa);
      const bool cone = st.map == Map::cone, sobol = sa == rd::SamplerKind::sobol;
      const double dl = cone ? 0.1 : sobol ? 0.02 : 0.05, dr = cone ? 0.1 : sobol ? 0.3 : 0.05;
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
  EXPECT_NEAR(rad.equal_time.rmse_vs_cone, 0.5, 1e-5);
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
  EXPECT_NEAR(sobol.ratio, std::sqrt((0.02 * 0.02 + 0.3 * 0.3) / 2) / 0.1, 1e-4);
  // Where (per region, with the ratios) and why (it loses per sample too).
  EXPECT_NE(sobol.why.find("does not beat"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("lower in diffuse 0.2x"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("higher in penumbra 3x"), std::string::npos) << sobol.why;
  EXPECT_NE(sobol.why.find("loses even per sample"), std::string::npos) << sobol.why;
}

TEST(ReportJson, KeepsTheKeysAndAddsSelection) {
  ReportResult res = synthetic();
  ReportOptions o;
  o.crop_count = 1;
  measure(o, res);
  const auto j = to_json(res);
  ASSERT_EQ(j.at("results").size(), 15u);
  const auto& first = j.at("results").at(0);
  EXPECT_EQ(first.at("strategy"), "cone");
  EXPECT_EQ(first.at("selection"), "power");
  EXPECT_EQ(first.at("sampler"), "independent");
  EXPECT_EQ(first.at("equal_spp").at("rmse_vs_cone"), 1.0);
  const auto& rad = j.at("results").at(9); // radial / irradiance / independent
  EXPECT_EQ(rad.at("key"), "radial_irradiance_independent");
  EXPECT_NEAR(rad.at("equal_time").at("rmse_vs_cone").get<double>(), 0.5, 1e-5);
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
