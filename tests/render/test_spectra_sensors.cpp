// Spectra (Mitsuba's RGB-variant conversion against CIE integrals computed here), sensors
// (Mitsuba's default 50 mm lens, fov axes, orthographic, near clip, crop window) and the
// path integrator's depth semantics.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <accel.h>
#include <camera.h>
#include <render.h>
#include <scene.h>
#include <spectra/spectrum.h>

namespace nr = nusselt::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const nr::Scene> load(const std::string& body, const std::string& base = ".") {
  return nr::load_scene_string("<scene version=\"3.0.0\">\n" + body + "\n</scene>\n", "t.xml", {},
                               base);
}

// The CIE tables of the test data file (standard data), linear between the 5 nm nodes.
struct Cie {
  std::vector<double> nm, x, y, z, d65;
  Cie() {
    std::ifstream f(std::string(NUSSELT_TEST_DATA_DIR) + "/cie1931_d65_5nm.csv");
    std::string line;
    while (std::getline(f, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream in(line);
      double a, b, c, d, e;
      in >> a >> b >> c >> d >> e;
      nm.push_back(a), x.push_back(b), y.push_back(c), z.push_back(d), d65.push_back(e);
    }
  }
};
const Cie& cie() {
  static const Cie c;
  return c;
}

double lerp_at(const std::vector<double>& xs, const std::vector<double>& ys, double w) {
  if (w < xs.front() || w > xs.back()) return 0;
  size_t k = 0;
  while (k + 2 < xs.size() && xs[k + 1] <= w) ++k;
  const double t = (w - xs[k]) / (xs[k + 1] - xs[k]);
  return (1 - t) * ys[k] + t * ys[k + 1];
}

// The exact integral over [360, 830] nm of spectrum * CMF (* D65): on each interval between
// the union of all nodes every factor is linear, so Simpson's rule is exact there.
nr::V3 exact_xyz(const std::vector<double>& wl, const std::vector<double>& v, bool d65) {
  const Cie& c = cie();
  std::vector<double> nodes = c.nm;
  for (double w : wl)
    if (w > 360 && w < 830) nodes.push_back(w);
  std::sort(nodes.begin(), nodes.end());
  auto f = [&](double w) {
    const double s = lerp_at(wl, v, w) * (d65 ? lerp_at(c.nm, c.d65, w) : 1.0);
    return nr::V3(lerp_at(c.nm, c.x, w), lerp_at(c.nm, c.y, w), lerp_at(c.nm, c.z, w)) * s;
  };
  nr::V3 sum(0);
  for (size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double a = nodes[i], b = nodes[i + 1];
    if (!(b > a)) continue;
    sum += ((b - a) / 6) * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
  }
  return sum;
}

nr::V3 srgb(nr::V3 c) { // XYZ -> linear sRGB (IEC 61966-2-1 / Mitsuba's matrix)
  return {3.240479 * c.x - 1.537150 * c.y - 0.498535 * c.z,
          -0.969256 * c.x + 1.875991 * c.y + 0.041556 * c.z,
          0.055648 * c.x - 0.204043 * c.y + 1.057311 * c.z};
}

// Mitsuba's normalisation: values / 106.75..., D65 / 98.997... (its definitions).
nr::V3 expected(const std::vector<double>& wl, const std::vector<double>& v, bool emitter) {
  nr::V3 xyz = exact_xyz(wl, v, !emitter) / 106.7502593994140625;
  if (!emitter) xyz = xyz / 98.99741751876255;
  return srgb(xyz);
}

void expect_rel(nr::V3 got, nr::V3 want, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], tol * std::max(1e-3, std::abs(want[k]))) << what << " ch " << k;
}

// Mitsuba sums the integrand at 1000 points with weight 470/1000: its sum differs from the
// exact integral by about 0.1 %.
constexpr double kRiemann = 3e-3;

TEST(Spectra, ReflectanceListAgainstCieIntegral) {
  const std::vector<double> wl{400, 500, 600, 700}, v{0.78, 0.78, 0.2, 0.5};
  nr::spectra::Tabulated t{wl, v};
  bool clamped = true;
  const nr::V3 got = nr::spectra::tabulated_to_srgb(t, nr::spectra::Role::reflectance, &clamped);
  const nr::V3 want = expected(wl, v, false);
  EXPECT_FALSE(clamped);
  expect_rel(got, want, kRiemann, "list");
  // A constant 1 over the whole range is white under D65: (1, 1, 1) before clamping.
  const std::vector<double> wl1{360, 830}, one{1, 1};
  const nr::V3 white = expected(wl1, one, false);
  expect_rel(white, nr::V3(1), 2e-3, "white (expected)");
  const nr::V3 half =
      nr::spectra::tabulated_to_srgb({wl1, {0.5, 0.5}}, nr::spectra::Role::reflectance);
  expect_rel(half, nr::V3(0.5), 3e-3, "grey 0.5");
}

TEST(Spectra, EmissionIsNotWeightedByD65) {
  const std::vector<double> wl{360, 830}, one{1, 1};
  const nr::V3 got = nr::spectra::tabulated_to_srgb({wl, one}, nr::spectra::Role::emission);
  const nr::V3 want = expected(wl, one, true);
  expect_rel(got, want, kRiemann, "equal-energy emission");
  EXPECT_GT(got.x, 1.15); // purple-ish: E white is not D65 white
  // A single value in an emitter: value * xyz_to_srgb(1, 1, 1).
  expect_rel(nr::spectra::uniform_to_srgb(2, nr::spectra::Role::emission), 2.0 * srgb(nr::V3(1)),
             1e-12, "uniform emission");
  expect_rel(nr::spectra::uniform_to_srgb(0.3, nr::spectra::Role::reflectance), nr::V3(0.3), 1e-12,
             "uniform reflectance");
}

TEST(Spectra, BlackbodyAgainstPlanckIntegral) {
  const double T = 5000, h = 6.62607004e-34, c = 2.99792458e8, k = 1.38064852e-23;
  std::vector<double> wl, v;
  for (double w = 360; w <= 830; w += 0.5) {
    const double l = w * 1e-9;
    wl.push_back(w);
    v.push_back(1e-9 * 2 * h * c * c / (std::pow(l, 5) * (std::exp(h * c / (k * l * T)) - 1)));
  }
  expect_rel(nr::spectra::blackbody_srgb(T), expected(wl, v, true), kRiemann, "blackbody");
}

TEST(Spectra, ParsedAsMitsubaDoes) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream f(dir + "/nusselt_refl.spd");
    f << "# a comment\n400 0.78\n500 0.78\n\n600 0.2\n700 0.5\n";
  }
  auto s = load(
      R"(<bsdf type="diffuse"><spectrum name="reflectance" value="400:0.78, 500:0.78, 600:0.2, 700:0.5"/></bsdf>
<bsdf type="diffuse"><spectrum name="reflectance" filename="nusselt_refl.spd"/></bsdf>
<bsdf type="diffuse"><spectrum name="reflectance" value="0.25"/></bsdf>
<shape type="sphere"><emitter type="area"><spectrum name="radiance" value="3"/></emitter></shape>
<shape type="sphere"><emitter type="area"><spectrum name="radiance" value="360:1, 830:1"/></emitter></shape>
<shape type="sphere"><emitter type="area"><spectrum type="blackbody" name="radiance">
  <float name="temperature" value="5000"/></spectrum></emitter></shape>)",
      dir);
  const nr::V3 want = expected({400, 500, 600, 700}, {0.78, 0.78, 0.2, 0.5}, false);
  expect_rel(s->bsdfs[0].reflectance, want, kRiemann, "inline pairs");
  expect_rel(s->bsdfs[1].reflectance, want, kRiemann, ".spd file");
  expect_rel(s->bsdfs[2].reflectance, nr::V3(0.25), 1e-12, "single value");
  expect_rel(s->emitters[0].radiance, 3.0 * srgb(nr::V3(1)), 1e-12, "uniform radiance");
  expect_rel(s->emitters[1].radiance, expected({360, 830}, {1, 1}, true), kRiemann, "list");
  EXPECT_GT(s->emitters[2].radiance.x, s->emitters[2].radiance.z); // 5000 K: reddish
  // Errors: file:line and what is wrong.
  for (
      const char* bad :
      {R"(<bsdf type="diffuse"><spectrum name="reflectance" value="400:0.5"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum name="reflectance" value="500:0.5, 400:0.5"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum name="reflectance" value="400-0.5, 500:1"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum name="reflectance" value="400:1e308, 500:-1e308"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum name="reflectance" value="0.1 0.2 0.3"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum name="reflectance" filename="nope.spd"/></bsdf>)",
       R"(<bsdf type="diffuse"><spectrum type="blackbody" name="reflectance"><float name="temperature" value="5000"/></spectrum></bsdf>)"}) {
    try {
      load(bad, dir);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const nr::SceneError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("t.xml:2: ", 0), 0u) << e.what();
    }
  }
}

std::string sensor(const std::string& params, int w = 30, int h = 20,
                   const std::string& type = "perspective", const std::string& film = "") {
  return "<sensor type=\"" + type + "\">" + params +
         "<film type=\"hdrfilm\"><integer name=\"width\" value=\"" + std::to_string(w) +
         "\"/><integer name=\"height\" value=\"" + std::to_string(h) + "\"/>" + film +
         "</film></sensor>";
}

// tan of the angle between the ray through film position (x, y) and the optical axis.
double tan_off_axis(const nr::Camera& c, double x, double y) {
  nr::V3 o, d;
  c.ray(x, y, &o, &d);
  const double cz = nr::dot(d, c.forward);
  return std::sqrt(std::max(0.0, 1 - cz * cz)) / cz;
}

TEST(Sensor, DefaultIsA50mmLensOn35mmFilm) {
  // 35 mm film: 36 x 24 mm, diagonal 43.27 mm; the film's diagonal spans it at 50 mm.
  for (const auto& wh : {std::pair<int, int>{30, 20}, {20, 20}, {16, 40}}) {
    auto s = load(sensor("", wh.first, wh.second));
    const nr::Camera c(*s, wh.first, wh.second, true);
    const double diag_mm = std::sqrt(36.0 * 36 + 24 * 24);
    const double w = wh.first, h = wh.second, dl = std::sqrt(w * w + h * h);
    EXPECT_NEAR(tan_off_axis(c, w, h / 2), diag_mm / 2 * (w / dl) / 50, 1e-9) << w << "x" << h;
    EXPECT_NEAR(tan_off_axis(c, 0, 0), diag_mm / 2 / 50, 1e-9);
  }
  // 35 mm lens, square film: the fov is ~17% narrower than the old 39.3 degree default.
  auto s = load(sensor(R"(<string name="focal_length" value="35mm"/>)", 20, 20));
  const nr::Camera c(*s, 20, 20, true);
  EXPECT_NEAR(tan_off_axis(c, 20, 10), std::sqrt(36.0 * 36 + 24 * 24) / 2 / std::sqrt(2.0) / 35,
              1e-9);
}

TEST(Sensor, FovAxes) {
  const double t = std::tan(30 * kPi / 180); // fov 60
  struct Case {
    const char* axis;
    double x, y; // film point at the fov's edge for 30 x 20
  } cases[] = {
      {"x", 30, 10}, {"y", 15, 0}, {"diagonal", 0, 0}, {"smaller", 15, 0}, {"larger", 30, 10}};
  for (const Case& k : cases) {
    auto s = load(
        sensor(std::string(R"(<float name="fov" value="60"/><string name="fov_axis" value=")") +
               k.axis + "\"/>"));
    const nr::Camera c(*s, 30, 20, true);
    EXPECT_NEAR(tan_off_axis(c, k.x, k.y), t, 1e-9) << k.axis;
  }
}

TEST(Sensor, OrthographicNearClipAndCrop) {
  auto s = load(sensor(R"(<transform name="to_world"><scale value="2"/>
    <lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <float name="near_clip" value="0.5"/>)",
                       30, 20, "orthographic"));
  const nr::Camera c(*s, 30, 20, true);
  nr::V3 o, d;
  c.ray(0, 10, &o, &d);        // the left edge: camera +x (Mitsuba's x is left), scaled by 2
  EXPECT_NEAR(o.x, -2, 1e-12); // looking down -z with y up, the left is world -x
  EXPECT_NEAR(o.y, 0, 1e-12);
  EXPECT_NEAR(o.z, 5 - 2 * 0.5, 1e-12); // the near plane, scaled by to_world too
  EXPECT_NEAR(d.z, -1, 1e-12);
  c.ray(15, 0, &o, &d); // the top edge: y = extent / aspect
  EXPECT_NEAR(o.y, 2 * 20.0 / 30, 1e-12);

  // Perspective near clip: the ray starts on the near plane.
  s = load(sensor(R"(<float name="fov" value="50"/><float name="near_clip" value="0.25"/>)"));
  const nr::Camera p(*s, 30, 20, true);
  p.ray(0, 0, &o, &d);
  EXPECT_NEAR(nr::dot(o - p.origin, p.forward), 0.25, 1e-12);

  // Crop window: the image is the window; its rays are the full film's.
  s = load(
      sensor(R"(<float name="fov" value="50"/>)", 30, 20, "perspective",
             R"(<integer name="crop_offset_x" value="7"/><integer name="crop_offset_y" value="3"/>
      <integer name="crop_width" value="10"/><integer name="crop_height" value="5"/>)"));
  EXPECT_EQ(nr::scene_info(*s).width, 10);
  EXPECT_EQ(nr::scene_info(*s).height, 5);
  const nr::Camera cropped(*s, 30, 20, true), full(*s, 30, 20, false);
  nr::V3 o2, d2;
  cropped.ray(0.5, 0.5, &o, &d);
  full.ray(7.5, 3.5, &o2, &d2);
  EXPECT_NEAR(nr::length(d - d2), 0, 1e-15);
  nr::RenderOptions opt;
  opt.threads = 1;
  EXPECT_EQ(nr::render(*s, opt).image.width, 10);
  EXPECT_THROW(
      load(sensor(
          "", 30, 20, "perspective",
          R"(<integer name="crop_offset_x" value="25"/><integer name="crop_width" value="10"/>)")),
      nr::SceneError);
  EXPECT_THROW(
      load(sensor(R"(<float name="fov" value="50"/><string name="focal_length" value="50mm"/>)")),
      nr::SceneError);
}

TEST(Sensor, FarClipShowsWhatLiesBehind) {
  // The plane 4 ahead under a constant sky 0.25: with far_clip 3 every camera ray sees the
  // sky; with 5 the plane (albedo 0.5: about 0.125).
  auto scene = [&](const char* far, const char* integrator) {
    return load(
        std::string("<integrator type=\"") + integrator + "\"/>" +
        sensor(std::string(R"(<float name="fov" value="40"/><float name="far_clip" value=")") +
                   far + R"("/>
  <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>)",
               6, 4) +
        R"(<emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
<shape type="rectangle"><transform name="to_world"><scale value="5"/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)");
  };
  nr::RenderOptions opt;
  opt.threads = 1, opt.spp = 16;
  for (const char* integrator : {"direct", "path"}) {
    const nr::Image near = nr::render(*scene("3", integrator), opt).image;
    for (float v : near.rgb) EXPECT_EQ(v, 0.25f) << integrator;
    const nr::Image far = nr::render(*scene("5", integrator), opt).image;
    EXPECT_NEAR(far.rgb[3 * (2 * 6 + 3)], 0.125, 0.04) << integrator;
  }
}

TEST(Sensor, MitsubaDefaultsWithoutSensorOrIntegrator) {
  // No <integrator>: a path tracer (max_depth -1, rr_depth 5). No <sensor>: 45 degrees along
  // x, looking along +z from below the bounding box, at the distance that frames it.
  const auto s = load(R"(<shape type="sphere"><point name="center" x="1" y="2" z="3"/></shape>)");
  EXPECT_EQ(s->integrator, "path");
  EXPECT_EQ(s->max_depth, -1);
  EXPECT_EQ(s->rr_depth, 5);
  const double distance = 2 / (2 * std::tan(22.5 * kPi / 180)); // the box is 2 wide
  const nr::V3 eye = s->camera_to_world.point(nr::V3(0));
  EXPECT_NEAR(nr::length(eye - nr::V3(1, 2, 2 - distance)), 0, 1e-12);
  EXPECT_NEAR(s->near_clip, distance / 100, 1e-12);
  const nr::Camera c(*s, 768, 576, true);
  EXPECT_NEAR(tan_off_axis(c, 768, 288), std::tan(22.5 * kPi / 180), 1e-9);
  EXPECT_EQ(nr::scene_info(*s).width, 768); // Mitsuba's hdrfilm default 768 x 576
  EXPECT_EQ(nr::scene_info(*s).height, 576);
}

// A 10 x 10 diffuse plane at z = 0 under a point light, a small sphere light in view; one
// ray through each pixel centre.
std::string depth_scene(const std::string& integrator) {
  return R"(<integrator type="path">)" + integrator + "</integrator>" +
         sensor(R"(<float name="fov" value="40"/>
  <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
  <sampler type="independent"><integer name="sample_count" value="1"/></sampler>)",
                9, 9, "perspective", R"(<rfilter type="box"/>)") +
         R"(
<shape type="rectangle"><transform name="to_world"><scale value="5"/></transform>
  <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
<shape type="sphere"><point name="center" x="-0.566" y="0.566" z="0.5"/><float name="radius" value="0.2"/>
  <emitter type="area"><rgb name="radiance" value="7"/></emitter></shape>
<emitter type="point"><point name="position" x="0" y="0" z="2"/><rgb name="intensity" value="3"/></emitter>)";
}

TEST(Integrator, PathDepthsAsMitsuba) {
  nr::RenderOptions opt;
  opt.pixel_centers = true, opt.threads = 1;
  const auto px = [](const nr::Image& im, int x, int y) {
    return im.rgb[3 * size_t(y * im.width + x)];
  };
  // The centre pixel sees the plane at the origin: the point light at height 2 gives
  // 0.5 / pi * 3 / 4 directly; pixel (2, 2) sees the sphere light (radiance 7).
  const double direct = 0.5 / kPi * 3 / 4;
  auto im = [&](const std::string& params) {
    return nr::render(*load(depth_scene(params)), opt).image;
  };
  const nr::Image d0 = im(R"(<integer name="max_depth" value="0"/>)");
  const nr::Image d1 = im(R"(<integer name="max_depth" value="1"/>)");
  const nr::Image d2 = im(R"(<integer name="max_depth" value="2"/>)");
  EXPECT_EQ(px(d0, 4, 4), 0);
  EXPECT_EQ(px(d0, 2, 2), 0); // max_depth 0: nothing, not even the emitters
  EXPECT_EQ(px(d1, 4, 4), 0); // 1: only the emitters seen directly
  EXPECT_NEAR(px(d1, 2, 2), 7, 1e-6);
  // 2: direct light (the point light is exact; the sphere light adds its sampled share).
  EXPECT_GE(px(d2, 4, 4), direct * (1 - 1e-6));
  EXPECT_GE(px(d2, 2, 2), 7 * (1 - 1e-6)); // plus the light its diffuse surface reflects
  const nr::Image h =
      im(R"(<integer name="max_depth" value="2"/><boolean name="hide_emitters" value="true"/>)");
  EXPECT_NEAR(px(h, 2, 2), px(d2, 2, 2) - 7, 1e-5); // hidden: the emission, not the reflection
  EXPECT_THROW(load(depth_scene(R"(<integer name="rr_depth" value="0"/>)")), nr::SceneError);
  EXPECT_THROW(load(depth_scene(R"(<integer name="max_depth" value="-2"/>)")), nr::SceneError);
}

TEST(Integrator, MomentRendersItsNestedIntegrator) {
  std::string xml = depth_scene(R"(<integer name="max_depth" value="1"/>)");
  xml.replace(0, std::string(R"(<integrator type="path">)").size(),
              R"(<integrator type="moment"><integrator type="path">)");
  xml.replace(xml.find("</integrator>"), 13, "</integrator></integrator>");
  auto s = load(xml);
  EXPECT_EQ(s->integrator, "path");
  EXPECT_EQ(s->max_depth, 1);
  bool said = false;
  for (const std::string& w : s->warnings) said |= w.find("moment") != std::string::npos;
  EXPECT_TRUE(said);
  for (const char* smp : {"multijitter", "ldsampler", "orthogonal"}) {
    auto t = load(std::string("<sensor type=\"perspective\"><sampler type=\"") + smp +
                  "\"><integer name=\"sample_count\" value=\"8\"/></sampler></sensor>");
    EXPECT_EQ(t->sampler, nr::SamplerKind::sobol) << smp;
    EXPECT_EQ(t->spp, 8);
  }
}

} // namespace
