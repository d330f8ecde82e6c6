// Report helpers: JSON output, error metrics, power-law fits, window search, map-figure data.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "report/json.h"
#include "report/map_figure.h"
#include "report/metrics.h"

using namespace nusselt;
using namespace nusselt::report;

TEST(ReportJson, EscapesAndRoundTripsNumbers) {
  Json j = Json::object();
  j.set("s", "a\"b</script>\n");
  j.set("x", 0.1);
  j.set("n", std::nan(""));
  j.set("list", Json::array_of(std::vector<int>{1, 2}));
  EXPECT_EQ(j.dump(),
            "{\"s\":\"a\\\"b\\u003c/script\\u003e\\n\",\"x\":0.1,\"n\":null,\"list\":[1,2]}");
  EXPECT_EQ(json_number(1.0 / 3), "0.3333333333333333");
  EXPECT_EQ(json_number(64), "64");
}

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
    const Json j = map_figure_data(o);
    const auto cap = ProjectedCap<double>::local(alpha, beta);
    const Json& maps = *j.find("maps");
    ASSERT_EQ(maps.size(), 2u);
    for (size_t m = 0; m < maps.size(); ++m) {
      const Json& pts = *maps.at(m).find("points");
      ASSERT_EQ(pts.size(), 256u);
      for (size_t k = 0; k < pts.size(); ++k) {
        const double x = pts.at(k).at(0).number(), y = pts.at(k).at(1).number();
        const double z2 = 1 - x * x - y * y;
        ASSERT_GE(z2, -1e-12);
        EXPECT_TRUE(cap.in_cap({x, y, std::sqrt(std::fmax(0.0, z2))})) << alpha << " " << beta;
      }
      EXPECT_EQ(maps.at(m).find("cells")->size(), 256u);
    }
  }
  MapFigureOptions bad;
  bad.alpha = 0.3;
  bad.beta = -0.5;
  EXPECT_THROW(map_figure_data(bad), std::invalid_argument);
}
