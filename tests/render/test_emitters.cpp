// spot and envmap against Mitsuba 3's definitions, recomputed here: a spot over a diffuse
// plane, every pixel centre against I falloff(theta) cos / d^2 (falloff written out here),
// and an envmap-lit white plane against its irradiance by quadrature of the map's own
// interpolant, with light samples only, BSDF samples only, and both (MIS).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <render.h>

#include "test_scenes.h"

namespace nr = nusselt::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

double spot_falloff(double theta, double cutoff, double beam) {
  if (theta >= cutoff) return 0;
  return theta <= beam ? 1 : (cutoff - theta) / (cutoff - beam);
}

TEST(Spot, FalloffIsMitsubas) {
  const std::string xml = R"(<scene version="3.0.0">
  <integrator type="direct"><integer name="emitter_samples" value="1"/>
    <integer name="bsdf_samples" value="0"/></integrator>)" +
                          nusselt_test::sensor_xml("0, 0, 4", "0, 1, 0", 40, 1, 24, 16) + R"(
  <shape type="rectangle"><transform name="to_world"><scale value="5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf></shape>
  <emitter type="spot"><rgb name="intensity" value="2, 3, 4"/>
    <float name="cutoff_angle" value="30"/><float name="beam_width" value="15"/>
    <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
  </emitter>
</scene>)";
  const auto scene = nr::load_scene_string(xml, "spot.xml");
  nr::RenderOptions o;
  o.pixel_centers = true;
  const nr::Image im = nr::render(*scene, o).image;
  const double tx = std::tan(20 * kPi / 180), ty = tx * 16 / 24;
  const double I[3] = {2, 3, 4}, albedo[3] = {0.7, 0.5, 0.3};
  int lit = 0, ramp = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      const double px = 4 * (2 * (x + 0.5) / 24 - 1) * tx, py = 4 * (1 - 2 * (y + 0.5) / 16) * ty;
      const double d2 = px * px + py * py + 9, d = std::sqrt(d2);
      const double theta = std::acos(3 / d);
      const double f = spot_falloff(theta, kPi / 6, kPi / 12);
      lit += f > 0, ramp += f > 0 && f < 1;
      for (int k = 0; k < 3; ++k) {
        const double e = albedo[k] / kPi * I[k] * f * (3 / d) / d2;
        EXPECT_NEAR(im.rgb[size_t(y * 24 + x) * 3 + size_t(k)], e, 1e-6 * (1 + e)) << x << "," << y;
      }
    }
  EXPECT_GT(lit, 100);
  EXPECT_GT(ramp, 30); // the linear ramp is tested, not only the full beam
}

// The lat-long map written here: texel (k, j) = f(j) g(k) (1, 0.8, 0.6).
constexpr int kW = 16, kH = 9;
double f_row(int j) {
  return 2 + std::cos(kPi * j / (kH - 1));
}
double g_col(int k) {
  return 1 + 0.5 * std::sin(2 * kPi * k / kW);
}

// Irradiance of a plane facing local +y (the map's up) from Mitsuba's interpolant: linear
// in theta between rows at theta_j = j pi / (H - 1), and over phi periodic piecewise linear
// between columns, whose integral is 2 pi times the columns' mean.
double envmap_irradiance() {
  double gm = 0;
  for (int k = 0; k < kW; ++k) gm += g_col(k) / kW;
  const int n = 200000;
  double acc = 0;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * (kPi / 2) / n, y = th / kPi * (kH - 1);
    const int j = int(y);
    const double f = (1 - (y - j)) * f_row(j) + (y - j) * f_row(j + 1);
    acc += f * std::cos(th) * std::sin(th) * (kPi / 2) / n;
  }
  return 2 * kPi * gm * acc;
}

class Envmap : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(Envmap, WhitePlaneIrradianceMatchesQuadrature) {
  nr::Image map;
  map.width = kW, map.height = kH;
  for (int j = 0; j < kH; ++j)
    for (int k = 0; k < kW; ++k)
      for (double c : {1.0, 0.8, 0.6}) map.rgb.push_back(float(f_row(j) * g_col(k) * c));
  const std::string path = ::testing::TempDir() + "/nusselt_envmap.pfm";
  nr::write_image(path, map);
  const auto [ne, nb] = GetParam();
  const std::string xml = R"(<scene version="3.0.0">
  <integrator type="direct"><integer name="emitter_samples" value=")" +
                          std::to_string(ne) + R"("/><integer name="bsdf_samples" value=")" +
                          std::to_string(nb) + R"("/></integrator>)" +
                          nusselt_test::sensor_xml("0, 4, 0", "0, 0, 1", 40, 256, 16, 16) + R"(
  <shape type="rectangle">
    <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></shape>
  <emitter type="envmap"><string name="filename" value=")" +
                          path + R"("/><float name="scale" value="0.5"/></emitter>
</scene>)";
  const auto scene = nr::load_scene_string(xml, "envmap.xml");
  nr::RenderOptions o;
  o.seed = 11;
  const nr::Image im = nr::render(*scene, o).image;
  const double E = 0.5 * envmap_irradiance();
  const double color[3] = {1, 0.8, 0.6};
  for (int c = 0; c < 3; ++c) {
    double sum = 0, sum2 = 0;
    const int n = kW * kW;
    for (int i = 0; i < n; ++i) {
      const double v = im.rgb[size_t(i) * 3 + size_t(c)];
      sum += v, sum2 += v * v;
    }
    const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    const double expect = color[c] * E / kPi;
    EXPECT_NEAR(mean, expect, 5 * se + 1e-4 * expect) << "channel " << c << " ne " << ne;
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies, Envmap,
                         ::testing::Values(std::make_pair(4, 0), std::make_pair(0, 4),
                                           std::make_pair(2, 2)));

} // namespace
