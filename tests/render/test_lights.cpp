// Renderer tests of the light interface: ray offsets and MIS far from the origin's scale,
// light selection (noise-free irradiance selection, unbiased selection with MIS), the
// pixel-class and configuration passes. Expected values come from numerical integrals
// written here, not from the core.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <lights/light.h>
#include <nusselt/cap_geometry.h>
#include <render.h>

#include "test_estimates.h"
#include "test_integrals.h"

namespace nr = nusselt::render;
using nusselt::kMaps;
using nusselt::Map;

namespace {

using namespace nusselt_test;
constexpr int kW = 24, kH = 16;

// The plane of test_render.cpp: 5x5 diffuse, albedo (0.7, 0.5, 0.3), seen from (0, 0, 4).
const double kAlbedo[3] = {0.7, 0.5, 0.3};
std::string plane_scene(const std::string& lights, int ne = 1, int nb = 0,
                        const std::string& filter = "box") {
  char integrator[256];
  std::snprintf(integrator, sizeof integrator,
                "<integrator type=\"direct\"><integer name=\"emitter_samples\" value=\"%d\"/>"
                "<integer name=\"bsdf_samples\" value=\"%d\"/></integrator>",
                ne, nb);
  return std::string("<scene version=\"3.0.0\">") + integrator + R"(
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="16"/>
      <rfilter type=")" +
         filter + R"("/></film>
  </sensor>
  <shape type="rectangle">
    <transform name="to_world"><scale value="5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf>
  </shape>
  )" + lights +
         "\n</scene>\n";
}

V plane_point(int x, int y) {
  const double tx = std::tan(20 * kPi / 180), ty = tx * kH / kW;
  return {4 * (2 * (x + 0.5) / kW - 1) * tx, 4 * (1 - 2 * (y + 0.5) / kH) * ty, 0};
}

std::string sphere_light(V c, double r, double L) {
  return sphere_light_xml(c.x, c.y, c.z, r, L);
}

nr::RenderOptions opts(Map m, int spp, uint64_t seed = 1) {
  nr::RenderOptions o;
  o.light_sampling = m;
  o.spp = spp;
  o.seed = seed;
  o.threads = 2;
  return o;
}

// Issue 11.1: a sphere light over the floor and one object 20,000 units away. The ray
// offset must not grow with the scene's extent, and the light's pdf must refer to the
// point the BSDF rays start from; else a rim band of BSDF directions hits the light with
// light pdf 0 (full MIS weight): bias and fireflies of albedo Le / spp.
TEST(Offsets, FarObjectLeavesMisUnbiased) {
  const V c{1.8, 0.3, 1.0}; // out of view
  const double r = 0.5, L = 20;
  const std::string far = R"(<shape type="sphere"><point name="center" x="20000" y="0" z="0"/>
    <float name="radius" value="1"/></shape>)";
  const auto light_only =
      nr::load_scene_string(plane_scene(sphere_light(c, r, L) + far, 1, 0), "a");
  const auto mis = nr::load_scene_string(plane_scene(sphere_light(c, r, L) + far, 1, 1), "b");
  const int spp = 16;
  for (Map m : {Map::radial, Map::cone}) {
    nr::RenderOptions o = opts(m, spp);
    o.pixel_centers = true;
    o.light_selection = nr::LightSelection::all;
    // Light sampling alone, per pixel: with the projected map exact (against the integral),
    // with the cone an estimate at 256 spp.
    nr::RenderOptions ref_o = o;
    if (m == Map::cone) ref_o.spp = 256;
    const nr::Image ref = nr::render(*light_only, ref_o).image;
    const nr::Image im = nr::render(*mis, o).image;
    double worst_firefly = 0, sum_ref = 0, sum = 0, worst_exact = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          const size_t i = (size_t(y) * kW + x) * 3 + size_t(ch);
          // A BSDF sample that hits the light gets MIS weight F^2 / (F^2 + pi^2) < 0.1 here;
          // a firefly (weight 1) adds albedo Le / spp to one pixel.
          worst_firefly =
              std::max(worst_firefly, (im.rgb[i] - ref.rgb[i]) / (kAlbedo[ch] * L / spp));
          sum_ref += ref.rgb[i], sum += im.rgb[i];
          if (m == Map::radial && x % 5 == 0 && y % 5 == 0) {
            const double e = kAlbedo[ch] / kPi * L * sphere_F(c, r, plane_point(x, y));
            worst_exact = std::max(worst_exact, std::abs(ref.rgb[i] - e) / e);
          }
        }
    EXPECT_LT(worst_firefly, 0.5) << nusselt::map_name(m) << ": a firefly";
    EXPECT_LT(worst_exact, 1e-4) << "light sampling alone";
    // MIS's only noise is whether a BSDF sample hits the light; over 16 spp x 384 pixels its
    // mean has a relative standard error below 0.1 % (measured over seeds below).
    Estimate a = mean_over_seeds(*light_only, o, m == Map::cone ? 8 : 2);
    Estimate b = mean_over_seeds(*mis, o, 8);
    if (m == Map::radial) a.se = 0; // exact
    expect_agree(a, b, std::string("MIS vs light sampling, ") + nusselt::map_name(m));
    EXPECT_LT(std::abs(b.mean - a.mean), 0.004 * a.mean) << nusselt::map_name(m);
    EXPECT_NEAR(sum, sum_ref, 0.01 * sum_ref);
  }
}

// Issue 12: with irradiance selection and a projected map, an unoccluded diffuse plane
// under several sphere lights and a sun of one colour is noise-free at 1 spp with one
// shadow ray per pixel: the estimate is albedo/pi sum_i L_i F_i for every choice.
TEST(LightSelection, IrradianceSelectionIsNoiseFree) {
  struct Sph {
    V c;
    double r, L;
  };
  const Sph sph[] = {{{2.0, 1.2, 1.6}, 0.4, 6},
                     {{-1.6, -1.1, 2.2}, 0.3, 10},
                     {{2.4, -0.5, 0.3}, 0.5, 3}}; // the last one crosses the horizon
  const double sun_elev = 25 * kPi / 180, sun_half = 4 * kPi / 180, E = 1.5;
  const V to_sun{-std::cos(sun_elev) * 0.6, std::cos(sun_elev) * 0.8, std::sin(sun_elev)};
  std::string lights;
  for (const Sph& s : sph) lights += sphere_light(s.c, s.r, s.L);
  char sun[400];
  std::snprintf(sun, sizeof sun,
                "<emitter type=\"directional\"><vector name=\"direction\" x=\"%.17g\" "
                "y=\"%.17g\" z=\"%.17g\"/><rgb name=\"irradiance\" value=\"%g\"/>"
                "<float name=\"angle\" value=\"%.17g\"/></emitter>",
                -to_sun.x, -to_sun.y, -to_sun.z, E, 2 * sun_half * 180 / kPi);
  const auto scene = nr::load_scene_string(plane_scene(lights + sun), "sel");
  const double sun_L = E / (kPi * std::sin(sun_half) * std::sin(sun_half));
  const double sun_F = cap_F(to_sun, std::sin(sun_half));
  std::vector<double> expect(size_t(kW) * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      double sum = sun_L * sun_F;
      for (const Sph& s : sph) sum += s.L * sphere_F(s.c, s.r, plane_point(x, y));
      expect[size_t(y) * kW + x] = sum / kPi;
    }
  auto worst = [&](const nr::Image& im) {
    double w = 0;
    for (size_t p = 0; p < expect.size(); ++p)
      for (int ch = 0; ch < 3; ++ch) {
        const double e = kAlbedo[ch] * expect[p];
        w = std::max(w, std::abs(im.rgb[3 * p + size_t(ch)] - e) / e);
      }
    return w;
  };
  for (Map m : {Map::parallel, Map::radial, Map::hybrid}) {
    nr::RenderOptions o = opts(m, 1);
    o.pixel_centers = true;
    o.passes = true;
    const nr::RenderResult r = nr::render(*scene, o);
    EXPECT_EQ(r.light_selection, nr::LightSelection::irradiance) << "the default";
    EXPECT_LT(worst(r.image), 1e-4) << nusselt::map_name(m);
    o.light_selection = nr::LightSelection::power;
    EXPECT_GT(worst(nr::render(*scene, o).image), 1e-2) << "power selection is not noise-free";
  }
  nr::RenderOptions o = opts(Map::cone, 1);
  o.pixel_centers = true;
  o.light_selection = nr::LightSelection::irradiance;
  EXPECT_GT(worst(nr::render(*scene, o).image), 1e-2) << "cone sampling is not noise-free";
}

// Irradiance selection weighs every light at every shading point and samples one. A fully
// visible sphere's weight mean(Le) F needs no cap (F = pi sin^2(alpha) sin(beta)): the
// projected maps leave its set-up deferred until it is sampled or asked a pdf (complete()),
// the cone never builds one. The weight matches the quadrature of F (exact here: the
// integrand is linear in cos and trigonometric of degree 1) and the completed cap's F; a
// cap crossing the horizon is built at once (for the parallel map: complete() adds the radial
// map's own fields to the one that is sampled, bit for bit the set-up without a weight), and
// nothing is deferred without a weight.
TEST(LightSelection, FullyVisibleWeightNeedsNoCap) {
  const V above{1.6, 1.0, 1.2}, across{2.4, -0.5, 0.3};
  const auto scene = nr::load_scene_string(
      plane_scene(sphere_light(above, 0.3, 5) + sphere_light(across, 0.5, 3)), "defer");
  const V p = plane_point(5, 7);
  const nr::ShadingPoint sp{nr::V3(p.x, p.y, p.z), nr::V3(0, 0, 1), 0};
  ASSERT_EQ(scene->emitters.size(), 2u);
  for (Map m : kMaps) {
    SCOPED_TRACE(nusselt::map_name(m));
    const auto full = nr::make_sphere_light(*scene, scene->emitters[0], m);
    nr::LightSetup s;
    full->prepare(sp, true, &s);
    EXPECT_TRUE(s.usable);
    EXPECT_EQ(s.deferred, m != Map::cone);
    EXPECT_EQ(s.configuration, int(nusselt::Configuration::ellipse));
    const double F = sphere_F(above, 0.3, p);
    EXPECT_NEAR(s.weight, 5 * F, 1e-10 * 5 * F);
    full->complete(sp, &s);
    EXPECT_FALSE(s.deferred);
    if (m != Map::cone) {
      EXPECT_NEAR(s.cap.projected_solid_angle(), F, 1e-12 * F);
    }
    nr::LightSample ls;
    ASSERT_TRUE(full->sample(sp, s, {0.3, 0.7}, &ls));
    EXPECT_GT(ls.pdf, 0);
    EXPECT_DOUBLE_EQ(full->pdf(sp, s, ls.w, nullptr), ls.pdf);
    nr::LightSetup no_weight;
    full->prepare(sp, false, &no_weight);
    EXPECT_FALSE(no_weight.deferred);
    EXPECT_TRUE(no_weight.usable);

    const auto partial = nr::make_sphere_light(*scene, scene->emitters[1], m);
    nr::LightSetup t;
    partial->prepare(sp, true, &t);
    EXPECT_TRUE(t.usable);
    EXPECT_NE(t.configuration, int(nusselt::Configuration::ellipse));
    const double Fp = sphere_F(across, 0.5, p);
    EXPECT_NEAR(t.weight, 3 * Fp, 1e-4 * 3 * Fp);
    // built at once for its F, without the radial map's own fields: they wait for complete()
    const bool radial =
        nusselt::sampling_map(m, nusselt::Configuration(t.configuration)) == Map::radial;
    EXPECT_EQ(t.deferred, radial);
    EXPECT_EQ(t.cap_for_weight, radial);
    partial->complete(sp, &t);
    EXPECT_FALSE(t.deferred);
    EXPECT_FALSE(t.cap_for_weight);
    nr::LightSetup u;
    partial->prepare(sp, false, &u);
    EXPECT_FALSE(u.deferred);
    if (m != Map::cone) { // then completed, the set-up without a weight, field for field
      const nusselt::CapGeometry &gt = t.cap.geometry(), &gu = u.cap.geometry();
      EXPECT_EQ(std::memcmp(&gt, &gu, offsetof(nusselt::CapGeometry, lune_rays_from_top)), 0);
      EXPECT_EQ(gt.radial_left_out, gu.radial_left_out);
    }
    nr::LightSample lt, lu;
    ASSERT_TRUE(partial->sample(sp, t, {0.3, 0.7}, &lt));
    ASSERT_TRUE(partial->sample(sp, u, {0.3, 0.7}, &lu));
    EXPECT_EQ(lt.w.x, lu.w.x);
    EXPECT_EQ(lt.w.y, lu.w.y);
    EXPECT_EQ(lt.w.z, lu.w.z);
    EXPECT_EQ(lt.pdf, lu.pdf);
  }
}

// Every selection mode, with and without MIS, estimates the same image as `all`: mesh and
// sphere area lights, a point light, a sun, occluders and glossy plates.
TEST(LightSelection, SelectionModesAgreeWithAll) {
  const std::string lights =
      sphere_light({1.2, 0.5, 0.3}, 0.5, 4) + sphere_light({-0.5, -0.3, 1.5}, 0.2, 20) + R"(
  <emitter type="directional"><vector name="direction" x="-0.7" y="0.3" z="-0.3"/>
    <rgb name="irradiance" value="2"/><float name="angle" value="3"/></emitter>
  <emitter type="point"><point name="position" x="-0.8" y="0.6" z="1"/><rgb name="intensity" value="1"/></emitter>
  <shape type="rectangle"><transform name="to_world"><scale value="0.3"/>
    <rotate x="1" angle="160"/><translate x="0.2" y="-0.9" z="1.1"/></transform>
    <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
  <shape type="cube"><transform name="to_world"><scale value="0.25"/><translate x="0.3" y="0.3" z="0.3"/></transform></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="0.6"/><rotate x="1" angle="-25"/>
      <translate x="-0.6" y="0.3" z="0.2"/></transform>
    <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf></shape>)";
  auto check = [&](const nr::Scene& scene, Map m, const std::string& what_scene) {
    nr::RenderOptions o = opts(m, 16);
    o.light_selection = nr::LightSelection::all;
    const Estimate all = mean_over_seeds(scene, o, 6);
    for (nr::LightSelection sel :
         {nr::LightSelection::uniform, nr::LightSelection::power, nr::LightSelection::irradiance}) {
      o.light_selection = sel;
      const Estimate e = mean_over_seeds(scene, o, 6);
      const std::string what = std::string(nr::light_selection_name(sel)) + " vs all, " +
                               nusselt::map_name(m) + ", " + what_scene;
      expect_agree(all, e, what);
      EXPECT_LT(std::abs(all.mean - e.mean), 0.03 * all.mean) << what;
    }
  };
  for (int nb : {0, 1}) {
    const auto scene = nr::load_scene_string(plane_scene(lights, 1, nb, "gaussian"), "modes");
    for (Map m : {Map::cone, Map::radial}) check(*scene, m, "bsdf_samples " + std::to_string(nb));
  }
  // The path integrator: MIS at every vertex with the previous vertex's selection.
  std::string path_xml = plane_scene(lights, 1, 1, "gaussian");
  const size_t from = path_xml.find("<integrator type=\"direct\">");
  path_xml.replace(from, path_xml.find("</integrator>") - from,
                   "<integrator type=\"path\"><integer name=\"max_depth\" value=\"3\"/>");
  check(*nr::load_scene_string(path_xml, "modes_path"), Map::radial, "path");
}

// The set-up of a (shading point, light) is built once, and shared by the light sample
// and the MIS pdf of the BSDF sample: one sphere light wholly above every point of the
// plane gives exactly pixels x spp set-ups, all of them `ellipse`.
TEST(Passes, OneSetupPerShadingPointAndLight) {
  const auto scene =
      nr::load_scene_string(plane_scene(sphere_light({1.6, 1.0, 1.2}, 0.3, 5), 1, 1), "once");
  for (Map m : kMaps) {
    nr::RenderOptions o = opts(m, 4);
    o.passes = true;
    const nr::RenderResult r = nr::render(*scene, o);
    ASSERT_EQ(r.configurations.size(), 6u);
    uint64_t total = 0;
    for (uint64_t n : r.configurations) total += n;
    EXPECT_EQ(total, uint64_t(kW) * kH * 4) << nusselt::map_name(m);
    EXPECT_EQ(r.configurations[size_t(nusselt::Configuration::ellipse)], total);
    EXPECT_EQ(r.light_sampling, m);
  }
}

// Pixel classes from the pixel centre's ray, checked against the geometry: a light seen
// directly, the umbra of an occluder, open floor, a glossy plate, and the sky beyond.
TEST(Passes, PixelClassesAndEmitterMask) {
  const std::string xml = R"(<scene version="3.0.0">
  <integrator type="direct"/>
  <sensor type="perspective"><float name="fov" value="60"/>
    <transform name="to_world"><lookat origin="0, -3, 1.2" target="0, 0, 0.6" up="0, 0, 1"/></transform>
    <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="24"/>
      <rfilter type="gaussian"/></film></sensor>
  <shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
    <bsdf type="diffuse"/></shape>
  <shape type="sphere"><point name="center" x="0" y="0.5" z="1.5"/><float name="radius" value="0.15"/>
    <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="0.5"/><translate x="-1.2" y="0" z="0.01"/></transform>
    <bsdf type="roughconductor"><float name="alpha" value="0.2"/></bsdf></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1" y="0.5" z="0.75"/></transform>
    <bsdf type="diffuse"/></shape>
</scene>)";
  const auto scene = nr::load_scene_string(xml, "classes");
  nr::RenderOptions o = opts(Map::radial, 1);
  o.passes = true;
  const nr::RenderResult r = nr::render(*scene, o);
  ASSERT_EQ(r.pixel_class.size(), size_t(32 * 24));
  EXPECT_EQ(r.filter_radius, 2);
  // The camera's ray through the centre of pixel (x, y): Mitsuba's look-at frame.
  const double t = std::tan(30 * kPi / 180), ty = t * 24 / 32, fl = std::sqrt(9 + 0.36);
  const V org{0, -3, 1.2}, f{0, 3 / fl, -0.6 / fl}, up{0, 0.6 / fl, 3 / fl};
  int seen[nr::kPixelClasses] = {}, checked[nr::kPixelClasses] = {};
  auto check = [&](nr::PixelClass c, nr::PixelClass want, int x, int y) {
    EXPECT_EQ(c, want) << nr::pixel_class_name(c) << " at " << x << "," << y;
    ++checked[int(want)];
  };
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      const double nx = 2 * (x + 0.5) / 32 - 1, ny = 1 - 2 * (y + 0.5) / 24;
      const V d{nx * t, ny * ty * up.y + f.y, ny * ty * up.z + f.z};
      const nr::PixelClass c = r.pixel_class[size_t(y) * 32 + x];
      ++seen[int(c)];
      const V oc = V{0, 0.5, 1.5} - org;
      const double b = dot(oc, d) / dot(d, d);
      const V perp{oc.x - b * d.x, oc.y - b * d.y, oc.z - b * d.z};
      const double miss2 = dot(perp, perp);
      if (miss2 < 0.15 * 0.15 * 0.95) {
        check(c, nr::PixelClass::emitter, x, y);
        continue;
      }
      if (miss2 < 0.15 * 0.15 * 1.05) continue; // the light's rim
      EXPECT_NE(c, nr::PixelClass::emitter) << x << "," << y;
      auto at = [&](double z, double* px, double* py) {
        const double s = (z - org.z) / d.z;
        *px = org.x + s * d.x, *py = org.y + s * d.y;
        return s > 0;
      };
      double px, py;
      if (at(0.75, &px, &py) && std::abs(px - 1) < 0.35 && std::abs(py - 0.5) < 0.35)
        continue; // the occluder (or its edge)
      if (!(d.z < 0) || !at(0, &px, &py) || std::abs(px) > 2.05 || std::abs(py) > 2.05) {
        if (!(d.z < 0) || std::abs(px) > 2.1 || std::abs(py) > 2.1)
          check(c, nr::PixelClass::background, x, y);
        continue;
      }
      if (std::abs(px + 1.2) < 0.45 && std::abs(py) < 0.45) check(c, nr::PixelClass::glossy, x, y);
      // The occluder's umbra: projected from the light's centre it covers x in [1.4, 2.6],
      // y in [-0.1, 1.1] on the floor; the light's radius shrinks that by 0.15 (and more).
      if (px > 1.65 && px < 1.95 && py > 0.15 && py < 0.85) check(c, nr::PixelClass::shadow, x, y);
      // Open floor, far from the plate, the umbra and the penumbra around it.
      if (std::abs(px) < 0.6 && py < 1.5) check(c, nr::PixelClass::diffuse, x, y);
    }
  for (nr::PixelClass c : {nr::PixelClass::emitter, nr::PixelClass::background,
                           nr::PixelClass::glossy, nr::PixelClass::shadow, nr::PixelClass::diffuse})
    EXPECT_GT(checked[int(c)], 0) << nr::pixel_class_name(c) << ": no pixel checked";
  EXPECT_GT(seen[int(nr::PixelClass::penumbra)], 0);
  const std::vector<bool> mask = nr::emitter_mask(r.pixel_class, 32, 24, r.filter_radius);
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      bool expect = false;
      for (int yy = std::max(0, y - 2); yy <= std::min(23, y + 2); ++yy)
        for (int xx = std::max(0, x - 2); xx <= std::min(31, x + 2); ++xx)
          expect |= r.pixel_class[size_t(yy) * 32 + xx] == nr::PixelClass::emitter;
      EXPECT_EQ(mask[size_t(y) * 32 + x], expect);
    }
}

// Bit-identical images, passes and counts for any thread count, in every selection mode,
// for both integrators (per-pixel seeds; counters merged by summation).
TEST(Determinism, SelectionModesAndPassesForAnyThreadCount) {
  const std::string lights =
      sphere_light({1.2, 0.5, 0.3}, 0.5, 4) + sphere_light({-0.5, -0.3, 1.5}, 0.2, 20) + R"(
  <emitter type="directional"><vector name="direction" x="-0.7" y="0.3" z="-0.3"/>
    <rgb name="irradiance" value="2"/><float name="angle" value="3"/></emitter>
  <shape type="cube"><transform name="to_world"><scale value="0.25"/><translate x="0.3" y="0.3" z="0.3"/></transform></shape>)";
  const auto direct = nr::load_scene_string(plane_scene(lights, 1, 1, "gaussian"), "det");
  std::string path_xml = plane_scene(lights, 1, 1, "gaussian");
  const std::string from = "<integrator type=\"direct\">";
  path_xml.replace(path_xml.find(from), path_xml.find("</integrator>") - path_xml.find(from),
                   "<integrator type=\"path\"><integer name=\"max_depth\" value=\"4\"/>");
  const auto path = nr::load_scene_string(path_xml, "det_path");
  for (const nr::Scene* scene : {direct.get(), path.get()})
    for (nr::LightSelection sel : {nr::LightSelection::all, nr::LightSelection::uniform,
                                   nr::LightSelection::power, nr::LightSelection::irradiance}) {
      nr::RenderOptions o = opts(Map::radial, 4, 3);
      o.light_selection = sel;
      o.passes = true;
      o.threads = 1;
      const nr::RenderResult a = nr::render(*scene, o);
      o.threads = 3;
      const nr::RenderResult b = nr::render(*scene, o);
      EXPECT_EQ(a.image.rgb, b.image.rgb) << nr::light_selection_name(sel);
      EXPECT_EQ(a.pixel_class, b.pixel_class);
      EXPECT_EQ(a.configurations, b.configurations);
    }
}

} // namespace
