// Light trees (issue 29): `bvh` (pbrt-v4's BVHLightSampler) and `tree` (ours). The pmf
// sums to 1 and is what the descent does (chi-square over 10^6 descents); ours bounds what
// it claims to; every selection converges to `all` on mixed lights; bvh and tree agree with
// a long uniform render at 10^4 lights; the edge cases of the issue. Fixed seeds.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <light_tree.h>
#include <lights/light.h>
#include <render.h>
#include <scene_gen.h>

#include "test_estimates.h"

namespace nr = nusselt::render;
using nr::LightTree;
using nr::V3;
using nusselt::Map;
using nusselt_test::Estimate;
using nusselt_test::expect_agree;
using nusselt_test::mean_over_seeds;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string sphere(V3 c, double r, double L) {
  return nusselt_test::sphere_light_xml(c.x, c.y, c.z, r, L);
}

// Sphere lights of random size and power over the floor, a mesh light, a point light, a sun
// and a constant environment (the last three optional).
std::string mixed_lights(int spheres, uint64_t seed, bool infinite = true) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::string s;
  for (int i = 0; i < spheres; ++i)
    s += sphere({4 * u(g) - 2, 4 * u(g) - 2, 0.3 + 2 * u(g)}, 0.05 + 0.25 * u(g), 1 + 20 * u(g));
  s += R"(<shape type="rectangle"><transform name="to_world"><scale value="0.3"/>
    <rotate x="1" angle="160"/><translate x="0.2" y="-0.9" z="1.1"/></transform>
    <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
  <emitter type="point"><point name="position" x="-0.8" y="0.6" z="1"/><rgb name="intensity" value="1"/></emitter>)";
  if (infinite)
    s += R"(<emitter type="directional"><vector name="direction" x="-0.7" y="0.3" z="-0.3"/>
    <rgb name="irradiance" value="2"/><float name="angle" value="3"/></emitter>
  <emitter type="constant"><rgb name="radiance" value="0.05"/></emitter>)";
  return s;
}

std::string scene_xml(const std::string& lights, const std::string& integrator = "direct",
                      int nb = 1, int size = 16) {
  const std::string integ =
      integrator == "direct"
          ? "<integrator type=\"direct\"><integer name=\"bsdf_samples\" value=\"" +
                std::to_string(nb) + "\"/></integrator>"
          : "<integrator type=\"path\"><integer name=\"max_depth\" value=\"3\"/></integrator>";
  return "<scene version=\"3.0.0\">" + integ + R"(
  <sensor type="perspective"><float name="fov" value="60"/>
    <transform name="to_world"><lookat origin="0, -4, 3" target="0, 0, 0" up="0, 0, 1"/></transform>
    <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value=")" +
         std::to_string(size) + R"("/><integer name="height" value=")" + std::to_string(size) +
         R"("/><rfilter type="box"/></film></sensor>
  <shape type="rectangle"><transform name="to_world"><scale value="3"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf></shape>
  <shape type="cube"><transform name="to_world"><scale value="0.25"/><translate x="0.3" y="0.3" z="0.3"/></transform>
    <bsdf type="roughplastic"><float name="alpha" value="0.2"/></bsdf></shape>
  )" + lights +
         "\n</scene>\n";
}

// A tree over a scene's lights, and the irradiance weights the integrator would use.
struct Fixture {
  std::shared_ptr<const nr::Scene> scene;
  std::vector<std::unique_ptr<nr::Light>> lights;
  explicit Fixture(const std::string& xml, Map map = Map::radial)
      : scene(nr::load_scene_string(xml, "tree")), lights(nr::make_lights(*scene, map)) {}
  double weight(size_t i, const nr::ShadingPoint& sp) const {
    nr::LightSetup s;
    lights[i]->prepare(sp, true, &s);
    return s.usable ? std::max(0.0, s.weight) : 0;
  }
  auto weigher(const nr::ShadingPoint& sp) const {
    return [this, sp](size_t i) { return weight(i, sp); };
  }
};

nr::ShadingPoint random_point(std::mt19937_64& g, double extent = 2.5) {
  std::uniform_real_distribution<double> u(-1, 1);
  nr::ShadingPoint sp;
  sp.o = V3(extent * u(g), extent * u(g), 1.2 * extent * (u(g) + 1) / 2);
  V3 n;
  do n = V3(u(g), u(g), u(g));
  while (!(dot(n, n) > 1e-4 && dot(n, n) <= 1));
  sp.n = normalize(n);
  return sp;
}

double pmf_sum(const LightTree& t, const Fixture& f, const nr::ShadingPoint& sp) {
  double sum = 0;
  for (size_t i = 0; i < f.lights.size(); ++i) sum += t.pmf(sp, i, f.weigher(sp));
  return sum;
}

bool in_box(const nr::LightNode& n, V3 o) {
  for (int k = 0; k < 3; ++k)
    if (o[k] < n.lo[k] || o[k] > n.hi[k]) return false;
  return true;
}

constexpr LightTree::Mode kModes[] = {LightTree::Mode::bvh, LightTree::Mode::tree};
const char* mode_name(LightTree::Mode m) {
  return m == LightTree::Mode::bvh ? "bvh" : "tree";
}

} // namespace

// The pmf sums to 1 where every light is above the horizon (floor points) and at most 1
// anywhere: less the probability that the descent ends in nothing (a node whose bound is
// positive but whose children, or whose cluster's lights, weigh 0 there; counted in
// PmfIsTheFrequencyOfTheDescent and TreeWastesFewerDescentsThanBvh).
TEST(LightTree, PmfSumsToOne) {
  const Fixture f(scene_xml(mixed_lights(60, 7)));
  std::mt19937_64 g(11);
  for (LightTree::Mode m : kModes) {
    const LightTree t(f.lights, m);
    EXPECT_LT(t.bytes(), 256 * f.lights.size()) << mode_name(m);
    for (int k = 0; k < 300; ++k) {
      nr::ShadingPoint sp = random_point(g);
      EXPECT_LE(pmf_sum(t, f, sp), 1 + 1e-12) << mode_name(m) << " at point " << k;
      sp.o.z = 1e-6, sp.n = V3(0, 0, 1);
      EXPECT_NEAR(pmf_sum(t, f, sp), 1, 1e-12) << mode_name(m) << " at floor point " << k;
    }
  }
}

// Over 10^6 descents at a point each light turns up as often as pmf() says, and the descent
// ends in nothing as often as 1 - sum(pmf) (chi-square over the lights of expected count
// >= 5, the rest pooled), and select()'s probability is pmf() for the light it picks.
TEST(LightTree, PmfIsTheFrequencyOfTheDescent) {
  const Fixture f(scene_xml(mixed_lights(40, 3)));
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u01(0, 1);
  const int draws = 1000000;
  for (LightTree::Mode m : kModes) {
    const LightTree t(f.lights, m);
    for (int point = 0; point < 2; ++point) {
      nr::ShadingPoint sp = random_point(g);
      if (point == 0) sp.o = V3(0.1, 0.2, 0), sp.n = V3(0, 0, 1); // on the floor
      const auto w = f.weigher(sp);
      std::vector<double> pmf(f.lights.size());
      for (size_t i = 0; i < pmf.size(); ++i) pmf[i] = t.pmf(sp, i, w);
      std::vector<double> count(f.lights.size(), 0);
      int failed = 0, wrong_p = 0;
      for (int k = 0; k < draws; ++k) {
        double x = u01(g), p = 0;
        size_t light = 0;
        if (!t.select(sp, &x, &light, &p, w)) {
          ++failed;
          continue;
        }
        count[light] += 1;
        wrong_p += std::abs(p - pmf[light]) > 1e-12 * pmf[light];
        EXPECT_TRUE(x >= 0 && x < 1);
      }
      EXPECT_EQ(wrong_p, 0) << mode_name(m);
      double chi2 = 0, pooled_e = 0, pooled_o = 0, total = 0;
      int dof = -1;
      for (double q : pmf) total += q;
      const double e_fail = std::max(0.0, 1 - total) * draws;
      if (e_fail < 0.5)
        EXPECT_LE(failed, 5) << mode_name(m);
      else
        pooled_e += e_fail, pooled_o += failed;
      for (size_t i = 0; i < pmf.size(); ++i) {
        const double e = pmf[i] * draws;
        if (e == 0) {
          EXPECT_EQ(count[i], 0) << mode_name(m) << ": light " << i << " has pmf 0";
          continue;
        }
        if (e < 5) {
          pooled_e += e, pooled_o += count[i];
          continue;
        }
        chi2 += (count[i] - e) * (count[i] - e) / e, ++dof;
      }
      if (pooled_e > 0) chi2 += (pooled_o - pooled_e) * (pooled_o - pooled_e) / pooled_e, ++dof;
      // p < 1e-6 for a chi-square of dof degrees of freedom, about
      EXPECT_LT(chi2, dof + 7 * std::sqrt(2.0 * dof) + 10) << mode_name(m) << ", dof " << dof;
    }
  }
}

// Ours: `sum` bounds the sum of the node's weights, `seen` each one; at points inside the
// bounding spheres and boxes, on both sides of the horizon, for every node of the tree.
TEST(LightTree, NodeBoundsBound) {
  for (Map map : {Map::radial, Map::cone}) {
    const Fixture f(scene_xml(mixed_lights(80, 9, false)), map);
    const LightTree t(f.lights, LightTree::Mode::tree);
    std::mt19937_64 g(13);
    int positive = 0, straddling = 0, inside = 0;
    for (int k = 0; k < 200; ++k) {
      const nr::ShadingPoint sp = random_point(g);
      std::vector<double> w(f.lights.size());
      for (size_t i = 0; i < w.size(); ++i) w[i] = f.weight(i, sp);
      for (const nr::LightNode& node : t.nodes()) {
        double sum = 0, most = 0;
        for (uint32_t j = node.first; j < node.first + node.count; ++j)
          sum += w[t.order()[j]], most = std::max(most, w[t.order()[j]]);
        const nr::NodeBounds b = nr::node_bounds(node, sp.o, sp.n);
        const bool point_inside = std::isinf(node.radiance_sum) && in_box(node, sp.o);
        if (!point_inside) { // else no bound (light_tree.h)
          EXPECT_GE(b.sum, sum * (1 - 1e-9)) << "node of " << node.count;
          EXPECT_GE(b.seen, most * (1 - 1e-9)) << "node of " << node.count;
        }
        EXPECT_LE(b.seen, b.sum);
        positive += b.seen > 0;
        const V3 c =
            0.5 * (V3(node.lo[0], node.lo[1], node.lo[2]) + V3(node.hi[0], node.hi[1], node.hi[2]));
        const double r = length(V3(node.hi[0], node.hi[1], node.hi[2]) - c);
        const double h = dot(c - sp.o, sp.n);
        straddling += std::abs(h) < r && length(c - sp.o) > r;
        inside += length(c - sp.o) <= r;
      }
    }
    EXPECT_GT(positive, 1000);
    EXPECT_GT(straddling, 1000); // nodes straddling the tangent plane were tested
    EXPECT_GT(inside, 1000);     // and points inside nodes' bounding spheres
  }
}

// The issue's edge cases, for both trees: a point inside a light (and its bounding
// sphere), a light below the horizon (never picked by `tree`), coincident lights, lights of
// zero power, a scene of only infinite lights and one of only dark lights.
TEST(LightTree, EdgeCases) {
  std::string lights = sphere({0, 0, 1}, 0.5, 3) + sphere({2, 0, -1}, 0.2, 5); // 2nd: below
  for (int i = 0; i < 5; ++i) lights += sphere({-1, 1, 1}, 0.1, 4);            // coincident
  lights += sphere({1, 1, 1}, 0.2, 0) + sphere({1, -1, 1}, 0.2, 0);            // dark
  const Fixture f(scene_xml(lights));
  for (LightTree::Mode m : kModes) {
    const LightTree t(f.lights, m);
    EXPECT_EQ(t.order().size(), 7u) << "dark lights are left out";
    std::mt19937_64 g(3);
    for (const V3 o : {V3(0, 0, 0.9), V3(0.3, 0.2, 0), V3(-1, 1, 0.5), V3(0.5, 0.5, 0.6)}) {
      const nr::ShadingPoint sp{o, V3(0, 0, 1), -1};
      const auto w = f.weigher(sp);
      EXPECT_NEAR(pmf_sum(t, f, sp), 1, 1e-12) << mode_name(m);
      for (size_t i : {size_t(7), size_t(8)}) EXPECT_EQ(t.pmf(sp, i, w), 0);
      if (m == LightTree::Mode::tree) {
        EXPECT_EQ(t.pmf(sp, 1, w), 0) << "below the horizon";
      }
      const double p0 = t.pmf(sp, 2, w);
      for (size_t i = 3; i < 7; ++i) EXPECT_NEAR(t.pmf(sp, i, w), p0, 1e-6 * p0) << "coincident";
      for (int k = 0; k < 2000; ++k) {
        double x = std::uniform_real_distribution<double>(0, 1)(g), p;
        size_t light;
        ASSERT_TRUE(t.select(sp, &x, &light, &p, w));
        EXPECT_LT(light, 7u);
        if (m == LightTree::Mode::tree) {
          EXPECT_NE(light, 1u);
        }
      }
    }
  }
  const Fixture only_infinite(
      scene_xml(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <emitter type="directional"><vector name="direction" x="0" y="0" z="-1"/><float name="angle" value="1"/></emitter>)"));
  const Fixture dark(scene_xml(sphere({0, 0, 1}, 0.5, 0)));
  for (LightTree::Mode m : kModes) {
    const nr::ShadingPoint sp{V3(0, 0, 0), V3(0, 0, 1), -1};
    const LightTree ti(only_infinite.lights, m);
    EXPECT_NEAR(pmf_sum(ti, only_infinite, sp), 1, 1e-15);
    const LightTree td(dark.lights, m);
    double x = 0.5, p;
    size_t light;
    EXPECT_FALSE(td.select(sp, &x, &light, &p, dark.weigher(sp)));
    EXPECT_EQ(td.pmf(sp, 0, dark.weigher(sp)), 0);
  }
}

// The tree of a few lights is one cluster: `tree` is irradiance selection there, exactly.
TEST(LightTree, FewLightsAreIrradianceSelection) {
  const Fixture f(scene_xml(mixed_lights(3, 2)));
  const LightTree t(f.lights, LightTree::Mode::tree);
  ASSERT_EQ(t.nodes().size(), 9u); // 5 bounded lights, pbrt's tree of single-light leaves
  std::mt19937_64 g(1);
  for (int k = 0; k < 50; ++k) {
    const nr::ShadingPoint sp = random_point(g);
    double total = 0;
    for (size_t i = 0; i < f.lights.size(); ++i) total += f.weight(i, sp);
    for (size_t i = 0; i < f.lights.size(); ++i)
      EXPECT_NEAR(t.pmf(sp, i, f.weigher(sp)), total > 0 ? f.weight(i, sp) / total : 0, 1e-14);
  }
}

// Every selection converges to `all` on the mixed lights (sphere, mesh, point, sun,
// constant environment), with and without MIS, direct and path, cone and radial.
TEST(LightTree, SelectionsAgreeWithAll) {
  const std::string lights = mixed_lights(12, 21);
  for (const std::string integrator : {"direct0", "direct1", "path"}) {
    const auto scene = nr::load_scene_string(
        scene_xml(lights, integrator == "path" ? "path" : "direct", integrator == "direct1"),
        integrator);
    for (Map m : {Map::cone, Map::radial}) {
      if (integrator == "path" && m == Map::cone) continue;
      nr::RenderOptions o;
      o.light_sampling = m, o.spp = 8, o.threads = 2, o.pixel_centers = true;
      o.light_selection = nr::LightSelection::all;
      const Estimate all = mean_over_seeds(*scene, o, 6, 4000);
      for (nr::LightSelection sel :
           {nr::LightSelection::uniform, nr::LightSelection::power, nr::LightSelection::irradiance,
            nr::LightSelection::bvh, nr::LightSelection::tree}) {
        o.light_selection = sel;
        const Estimate e = mean_over_seeds(*scene, o, 6, 4000);
        const std::string what = std::string(nr::light_selection_name(sel)) + " vs all, " +
                                 nusselt::map_name(m) + ", " + integrator;
        expect_agree(all, e, what);
        EXPECT_LT(std::abs(all.mean - e.mean), 0.03 * all.mean) << what;
      }
    }
  }
}

// Same seed, same image, whatever the thread count.
TEST(LightTree, DeterministicForAnyThreadCount) {
  const auto scene = nr::load_scene_string(scene_xml(mixed_lights(30, 4), "path"), "det");
  for (nr::LightSelection sel : {nr::LightSelection::bvh, nr::LightSelection::tree}) {
    nr::RenderOptions o;
    o.spp = 2, o.light_selection = sel, o.seed = 9;
    o.threads = 1;
    const nr::Image a = nr::render(*scene, o).image;
    o.threads = 3;
    const nr::Image b = nr::render(*scene, o).image;
    EXPECT_EQ(a.rgb, b.rgb) << nr::light_selection_name(sel);
  }
}

// At 10^4 lights (the many-lights scene, a 6 x 4 film of pixel centres) bvh and tree agree
// with a long uniform render within their error bars.
TEST(LightTree, AgreeWithUniformAtTenThousandLights) {
  const auto scene = nr::load_scene_string(nr::many_lights_scene_xml(10000, 3, true), "many",
                                           {{"width", "6"}, {"height", "4"}});
  nr::RenderOptions o;
  o.threads = 2, o.pixel_centers = true;
  o.light_selection = nr::LightSelection::uniform, o.spp = 2048;
  const Estimate uni = mean_over_seeds(*scene, o, 8, 4000);
  for (nr::LightSelection sel : {nr::LightSelection::bvh, nr::LightSelection::tree}) {
    o.light_selection = sel, o.spp = 256;
    const Estimate e = mean_over_seeds(*scene, o, 8, 4000);
    expect_agree(uni, e, std::string(nr::light_selection_name(sel)) + " vs uniform");
    EXPECT_LT(e.se, uni.se) << nr::light_selection_name(sel) << ": fewer samples, less noise";
  }
}

// Descents that pick nothing, or a light that cannot reach the point (weight 0), are
// wasted samples: at points amid the lights with any normal, tree wastes fewer than bvh
// (whose importance takes |cos| at the point, so it picks lights below the horizon);
// on the floor neither wastes any.
TEST(LightTree, TreeWastesFewerDescentsThanBvh) {
  for (int scene = 0; scene < 2; ++scene) {
    const Fixture f(scene == 0 ? scene_xml(mixed_lights(60, 7))
                               : nr::many_lights_scene_xml(2000, 1, false));
    std::mt19937_64 g(11);
    std::uniform_real_distribution<double> u01(0, 1);
    double useful_share[2][2];
    for (LightTree::Mode m : kModes) {
      const LightTree t(f.lights, m);
      for (int floor = 0; floor < 2; ++floor) {
        double useful = 0, n = 0;
        for (int k = 0; k < 300; ++k) {
          nr::ShadingPoint sp = random_point(g);
          if (floor) sp.o.z = 1e-6, sp.n = V3(0, 0, 1);
          for (int j = 0; j < 100; ++j) {
            double x = u01(g), p;
            size_t light;
            n += 1;
            if (t.select(sp, &x, &light, &p, f.weigher(sp))) useful += f.weight(light, sp) > 0;
          }
        }
        useful_share[int(m)][floor] = useful / n;
      }
    }
    // measured: mixed 0.70 (bvh) and 0.88 (tree); many lights 0.53 and 0.83; floors 1
    EXPECT_GT(useful_share[1][0], useful_share[0][0] + 0.1) << "scene " << scene;
    EXPECT_EQ(useful_share[0][1], 1) << "scene " << scene;
    EXPECT_EQ(useful_share[1][1], 1) << "scene " << scene;
  }
}

// The pixel-class pass with a light tree tests 64 lights and directions picked by the
// tree, not 16 directions of every light (O(N) a pixel): the classes that do not depend on
// the lights are the same as with `all`, and the diffuse ones mostly (an occluded light
// that the tree seldom picks can go untested).
TEST(LightTree, PixelClassesWithATree) {
  const auto scene = nr::load_scene_string(scene_xml(mixed_lights(30, 8), "direct", 1, 32), "pc");
  nr::RenderOptions o;
  o.spp = 1, o.threads = 2, o.passes = true;
  o.light_selection = nr::LightSelection::all;
  const std::vector<nr::PixelClass> all = nr::render(*scene, o).pixel_class;
  for (nr::LightSelection sel : {nr::LightSelection::bvh, nr::LightSelection::tree}) {
    o.light_selection = sel;
    const std::vector<nr::PixelClass> t = nr::render(*scene, o).pixel_class;
    ASSERT_EQ(t.size(), all.size());
    int lit = 0, same = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      const bool by_lights = all[i] == nr::PixelClass::diffuse ||
                             all[i] == nr::PixelClass::penumbra || all[i] == nr::PixelClass::shadow;
      if (!by_lights) {
        EXPECT_EQ(t[i], all[i]) << i;
        continue;
      }
      ++lit, same += t[i] == all[i];
    }
    EXPECT_GT(lit, 300);
    // measured: 606 of 626 (bvh), 591 of 626 (tree)
    EXPECT_GE(same, 0.9 * lit) << nr::light_selection_name(sel);
  }
}
