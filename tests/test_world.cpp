// World-space set-up: spheres and distant lights seen from arbitrary points and normals give
// the local (alpha, beta) of the geometry, an orthonormal frame, and directions that hit the
// light; bad input is refused with a Status naming the problem.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "common/rng.h"
#include "selftest_checks.h"
#include "test_support.h"

namespace {

using namespace nusselt;
using namespace testing_support;
using V = Vec3<double>;

V random_unit(nusselt::Pcg32& rng) {
  const double z = 2 * rng.next_double() - 1, phi = 2 * kPi * rng.next_double();
  const double r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

TEST(World, SphereFrameAndAnglesMatchTheGeometry) {
  nusselt::Pcg32 rng(42);
  for (int i = 0; i < 2000; ++i) {
    const V n = random_unit(rng), p{rng.next_double(), rng.next_double(), rng.next_double()};
    const double d = 0.5 + 10 * rng.next_double(), r = d * (0.01 + 0.98 * rng.next_double());
    const V c = p + d * random_unit(rng);
    const auto cap = ProjectedCap<double>::sphere(c, r, p, n);
    ASSERT_TRUE(cap.valid());
    const Frame& f = cap.frame();
    EXPECT_NEAR(dot(f.x, f.y), 0, 1e-14);
    EXPECT_NEAR(dot(f.x, f.z), 0, 1e-14);
    EXPECT_NEAR(length(cross(f.x, f.y) - f.z), 0, 1e-14);
    const V dir = (1 / length(c - p)) * (c - p);
    EXPECT_NEAR(cap.geometry().sin_alpha, r / length(c - p), 1e-14);
    EXPECT_NEAR(cap.geometry().sin_beta, dot(n, dir), 1e-14);
    EXPECT_GE(dot(dir, f.x), -1e-15); // x points towards the cap centre's projection
  }
}

TYPED_TEST_SUITE_P(WorldTyped);
template <class T>
class WorldTyped : public ::testing::Test {};

TYPED_TEST_P(WorldTyped, SampledDirectionsHitTheSphereAboveTheHorizon) {
  using T = TypeParam;
  nusselt::Pcg32 rng(7);
  int tested = 0;
  for (int i = 0; i < 400; ++i) {
    const V n = random_unit(rng), p{0, 0, 0};
    const double d = 1 + 5 * rng.next_double(), r = d * (0.02 + 0.9 * rng.next_double());
    const V c = d * random_unit(rng);
    const auto cap = ProjectedCap<T>::sphere(vec_cast<T>(c), T(r), vec_cast<T>(p), vec_cast<T>(n));
    if (cap.empty()) continue;
    for (Map m : kAllMaps)
      for (int k = 0; k < 16; ++k) {
        const auto ds = cap.sample(m, {T(rng.next_double()), T(rng.next_double())});
        const V w = vec_cast<double>(ds.direction);
        ASSERT_NEAR(length(w), 1.0, 8 * eps<T>());
        // the ray hits the sphere (within float slack at the silhouette)
        const V cw = c - dot(c, w) * w; // closest approach
        EXPECT_LE(length(cw), r * (1 + 64 * eps<T>()) + 1e-12) << map_name(m);
        if (m != Map::cone) {
          EXPECT_GE(dot(w, vec_cast<double>(vec_cast<T>(n))), -8 * eps<T>());
        }
        ++tested;
      }
  }
  EXPECT_GT(tested, 10000);
}

TYPED_TEST_P(WorldTyped, DistantLightMatchesLocal) {
  using T = TypeParam;
  const double alpha = 0.00465;
  for (double beta : {-0.003, 0.0, 0.002, 0.3, 1.2}) {
    // n = z, light in the x-z plane at elevation beta
    const auto w =
        ProjectedCap<T>::distant({T(std::cos(beta)), 0, T(std::sin(beta))}, T(alpha), {0, 0, 1});
    const auto l = ProjectedCap<T>::local(T(alpha), T(beta));
    ASSERT_EQ(w.configuration(), l.configuration());
    EXPECT_NEAR(double(w.projected_solid_angle()), double(l.projected_solid_angle()),
                1e-5 * double(l.projected_solid_angle()));
  }
}

// A set-up for one map (Map::parallel or Map::cone: the radial map's own fields left out;
// Map::hybrid: the lune's left out) is the set-up for any map, but for those fields: every
// map samples, inverts and weighs its caps bit for bit alike, the radial map completing the
// fields for each call. Sphere, sun and local set-ups over every configuration, sun-sized
// and near-hemisphere caps, the inside of a sphere and invisible caps.
template <class T>
void expect_map_set_up_matches(const ProjectedCap<T>& any, const ProjectedCap<T>& one,
                               Map set_up_for, int* partial) {
  const CapGeometry &a = any.geometry(), &o = one.geometry();
  ASSERT_EQ(a.config, o.config);
  ASSERT_TRUE(same_bits(any.frame(), one.frame()));
  const bool has_radial_fields =
      a.config == Configuration::ellipse_lune || a.config == Configuration::lune;
  *partial += has_radial_fields;
  EXPECT_FALSE(a.radial_left_out);
  const bool left_out =
      set_up_for == Map::hybrid ? a.config == Configuration::lune : set_up_for != Map::radial;
  EXPECT_EQ(o.radial_left_out, has_radial_fields && left_out);
  // the shared fields, bit for bit (the doubles up to phi_l, and half_lune, parallel_switch)
  EXPECT_EQ(std::memcmp(&a, &o, offsetof(CapGeometry, phi_l)), 0);
  EXPECT_TRUE(same_bits(a.half_lune, o.half_lune));
  EXPECT_TRUE(same_bits(a.parallel_switch, o.parallel_switch));
  if (o.radial_left_out) {
    CapGeometry c = o;
    detail::set_radial_fields(c);
    EXPECT_EQ(std::memcmp(&a, &c, offsetof(CapGeometry, lune_rays_from_top)), 0);
    EXPECT_EQ(a.lune_rays_from_top, c.lune_rays_from_top);
    EXPECT_EQ(c.radial_left_out, false);
  }
  // complete_for(m): the set-up for m, field for field, where m samples it with the radial map
  // (a renderer's cap built for its weight alone); otherwise nothing changes
  for (Map m : kMaps) {
    ProjectedCap<T> done = one;
    done.complete_for(m);
    const CapGeometry& d = done.geometry();
    const bool completes = o.radial_left_out && one.sampling_map(m) == Map::radial;
    EXPECT_EQ(one.lacks_fields_for(m), completes) << map_name(m);
    EXPECT_EQ(std::memcmp(&d, completes ? &a : &o, offsetof(CapGeometry, lune_rays_from_top)), 0)
        << "completed for " << map_name(m);
    EXPECT_EQ(d.lune_rays_from_top, (completes ? a : o).lune_rays_from_top);
    EXPECT_EQ(d.radial_left_out, o.radial_left_out && !completes);
    EXPECT_EQ(d.config, o.config);
  }
  nusselt::Pcg32 rng(11);
  for (int k = 0; k < 24; ++k) {
    const Vec2<T> u{T(rng.next_double()), T(k % 3 == 0 ? 0.5 : rng.next_double())};
    for (Map m : kMaps) {
      const DirectionSample<T> sa = any.sample(m, u), so = one.sample(m, u);
      ASSERT_TRUE(same_bits(sa.direction, so.direction)) << map_name(m);
      ASSERT_TRUE(same_bits(sa.pdf, so.pdf)) << map_name(m);
      for (Map inv : kMaps) {
        ASSERT_TRUE(same_bits(any.invert(inv, sa.direction), one.invert(inv, sa.direction)))
            << map_name(m) << " inverted by " << map_name(inv);
        ASSERT_TRUE(same_bits(any.pdf(inv, sa.direction), one.pdf(inv, sa.direction)));
      }
    }
  }
}

TYPED_TEST_P(WorldTyped, SetUpForOneMapSamplesAsTheSetUpForAny) {
  using T = TypeParam;
  nusselt::Pcg32 rng(2018);
  int partial = 0;
  for (double alpha : {0.00465, 0.3, 1.0, 1.5, 1.5707}) {
    for (double f : {-1.2, -0.999, -0.5, -0.01, 0.0, 0.01, 0.5, 0.999, 1.0, 1.5}) {
      const double beta = std::max(-kHalfPi, std::min(kHalfPi, f * alpha));
      const V n = random_unit(rng), t1 = detail::any_orthonormal(n), t2 = cross(n, t1);
      const double phi = 2 * kPi * rng.next_double();
      const V dir = std::cos(beta) * (std::cos(phi) * t1 + std::sin(phi) * t2) + std::sin(beta) * n;
      const V p{0.25, -0.5, 1.0};
      const double r = 0.5 + rng.next_double(), d = r / std::sin(alpha);
      const Vec3<T> ct = vec_cast<T>(p + d * dir), pt = vec_cast<T>(p), nt = vec_cast<T>(n);
      for (Map m : kMaps) {
        SCOPED_TRACE(::testing::Message()
                     << "alpha " << alpha << " beta " << beta << " for " << map_name(m));
        expect_map_set_up_matches(ProjectedCap<T>::sphere(ct, T(r), pt, nt),
                                  ProjectedCap<T>::sphere(ct, T(r), pt, nt, m), m, &partial);
        expect_map_set_up_matches(ProjectedCap<T>::distant(vec_cast<T>(dir), T(alpha), nt),
                                  ProjectedCap<T>::distant(vec_cast<T>(dir), T(alpha), nt, m), m,
                                  &partial);
        expect_map_set_up_matches(ProjectedCap<T>::local(T(alpha), T(beta)),
                                  ProjectedCap<T>::local(T(alpha), T(beta), m), m, &partial);
        // inside the sphere: the hemisphere, nothing of the radial map's own
        expect_map_set_up_matches(ProjectedCap<T>::sphere(pt, T(r), pt, nt),
                                  ProjectedCap<T>::sphere(pt, T(r), pt, nt, m), m, &partial);
      }
    }
  }
  EXPECT_GT(partial, 150); // ellipse+lune and lune cases were among them
}

// A sun's set-up from its light constant (AngularRadius: the angle with its sine and cosine,
// computed once) is the set-up from the angle, bit for bit: geometry, frame, status and
// samples, for sun-sized, small-angle-branch, large and hemispherical radii, at and below
// the horizon, and for the radii and directions the set-up refuses.
template <class T>
void expect_light_constant_set_up_matches(const Vec3<T>& dir, double alpha, const Vec3<T>& n) {
  for (Map m : kMaps) {
    const ProjectedCap<T> a = ProjectedCap<T>::distant(dir, T(alpha), n, m);
    const ProjectedCap<T> b = ProjectedCap<T>::distant(dir, AngularRadius(double(T(alpha))), n, m);
    ASSERT_EQ(a.status(), b.status()) << alpha;
    ASSERT_EQ(std::memcmp(&a.geometry(), &b.geometry(), offsetof(CapGeometry, lune_rays_from_top)),
              0)
        << alpha << " " << map_name(m);
    ASSERT_EQ(a.configuration(), b.configuration());
    ASSERT_TRUE(same_bits(a.frame(), b.frame()));
    const Vec2<T> u{T(0.3), T(0.8)};
    ASSERT_TRUE(same_bits(a.sample(m, u).direction, b.sample(m, u).direction));
    ASSERT_TRUE(same_bits(a.sample(m, u).pdf, b.sample(m, u).pdf));
  }
}

TYPED_TEST_P(WorldTyped, DistantLightFromItsConstantMatchesTheAngle) {
  using T = TypeParam;
  nusselt::Pcg32 rng(47);
  const double nan = std::nan("");
  for (double alpha : {0.00465, 0.0625, 0.0626, 0.3, 1.0, 1.5707, kHalfPi, 0.0, -0.1, 2.0, nan}) {
    for (double f : {-1.2, -0.5, 0.0, 0.5, 1.0, 3.0}) {
      const double beta = std::max(-kHalfPi, std::min(kHalfPi, f * (alpha > 0 ? alpha : 0.1)));
      const V n = random_unit(rng), t1 = detail::any_orthonormal(n);
      const V dir = std::cos(beta) * t1 + std::sin(beta) * n;
      expect_light_constant_set_up_matches(vec_cast<T>(2.5 * dir), alpha, vec_cast<T>(n));
    }
  }
  expect_light_constant_set_up_matches(Vec3<T>{0, 0, 0}, 0.1, Vec3<T>{0, 0, 1});
  expect_light_constant_set_up_matches(Vec3<T>{0, 0, 1}, 0.1, Vec3<T>{0, 0, 0});
  EXPECT_EQ(AngularRadius(nan).sin, 0.0);
  EXPECT_EQ(AngularRadius(-1.0).cos, 0.0);
}

REGISTER_TYPED_TEST_SUITE_P(WorldTyped, SampledDirectionsHitTheSphereAboveTheHorizon,
                            DistantLightMatchesLocal, SetUpForOneMapSamplesAsTheSetUpForAny,
                            DistantLightFromItsConstantMatchesTheAngle);
using Types = ::testing::Types<float, double>;
INSTANTIATE_TYPED_TEST_SUITE_P(FloatDouble, WorldTyped, Types);

TEST(World, RejectsBadInputWithAStatus) {
  const double nan = std::nan("");
  EXPECT_EQ(ProjectedCap<double>::sphere({nan, 0, 0}, 1, {0, 0, 0}, {0, 0, 1}).status(),
            Status::not_finite);
  EXPECT_EQ(ProjectedCap<double>::sphere({0, 0, 5}, 0, {0, 0, 0}, {0, 0, 1}).status(),
            Status::nonpositive_radius);
  EXPECT_EQ(ProjectedCap<double>::sphere({0, 0, 5}, -1, {0, 0, 0}, {0, 0, 1}).status(),
            Status::nonpositive_radius);
  EXPECT_EQ(ProjectedCap<double>::sphere({0, 0, 5}, 1, {0, 0, 0}, {0, 0, 0}).status(),
            Status::degenerate_normal);
  EXPECT_EQ(ProjectedCap<double>::sphere({0, 0, 5}, 1, {0, 0, 0}, {0, nan, 1}).status(),
            Status::not_finite);
  EXPECT_EQ(ProjectedCap<float>::distant({0, 0, 0}, 0.1f, {0, 0, 1}).status(),
            Status::degenerate_direction);
  EXPECT_EQ(ProjectedCap<float>::distant({0, 0, 1}, 0.0f, {0, 0, 1}).status(),
            Status::nonpositive_radius);
  EXPECT_EQ(ProjectedCap<float>::distant({0, 0, 1}, 2.0f, {0, 0, 1}).status(),
            Status::alpha_out_of_range);
  EXPECT_EQ(ProjectedCap<double>::distant({0, 0, 1}, INFINITY, {0, 0, 1}).status(),
            Status::not_finite);
  // every refused set-up samples nothing and never returns NaN
  const auto bad = ProjectedCap<double>::sphere({0, 0, 5}, -1, {0, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(bad.empty());
  const auto s = bad.sample(Map::radial, {0.5, 0.5});
  EXPECT_EQ(s.pdf, 0.0);
  EXPECT_TRUE(is_finite(s.direction));
}

// A refused set-up returns the normal (pdf 0) whenever the normal itself is valid, even
// when the light was rejected first; world +z only when the normal is bad too.
TEST(World, RefusedSetUpReturnsTheNormal) {
  const double nan = std::nan("");
  const Vec3<double> n{0, 0.6, -0.8};
  for (Map m : kMaps) {
    for (const auto& cap : {ProjectedCap<double>::sphere({nan, 0, 0}, 1, {0, 0, 0}, {0, 3, -4}),
                            ProjectedCap<double>::sphere({0, 0, 5}, -1, {0, 0, 0}, {0, 3, -4}),
                            ProjectedCap<double>::distant({0, 0, 0}, 0.1, {0, 3, -4}),
                            ProjectedCap<double>::distant({0, 0, 1}, 2.0, {0, 3, -4})}) {
      ASSERT_FALSE(cap.valid());
      const auto s = cap.sample(m, {0.3, 0.7});
      EXPECT_EQ(s.pdf, 0.0);
      EXPECT_NEAR(s.direction.x, n.x, 1e-15);
      EXPECT_NEAR(s.direction.y, n.y, 1e-15);
      EXPECT_NEAR(s.direction.z, n.z, 1e-15);
    }
    const auto bad_normal = ProjectedCap<double>::sphere({0, 0, 5}, 1, {0, 0, 0}, {0, 0, 0});
    EXPECT_EQ(bad_normal.status(), Status::degenerate_normal);
    const auto s = bad_normal.sample(m, {0.3, 0.7});
    EXPECT_EQ(s.pdf, 0.0);
    EXPECT_EQ(s.direction.z, 1.0);
  }
  // the light's error still outranks the normal's
  EXPECT_EQ(ProjectedCap<double>::sphere({nan, 0, 0}, 1, {0, 0, 0}, {0, 0, 0}).status(),
            Status::not_finite);
}

TEST(World, LightCentredOnTheNormalHasAValidFrame) {
  const auto cap = ProjectedCap<double>::sphere({0, 0, 3}, 1, {0, 0, 0}, {0, 0, 1});
  ASSERT_EQ(cap.configuration(), Configuration::ellipse);
  EXPECT_NEAR(length(cap.frame().x), 1, 1e-15);
  EXPECT_NEAR(dot(cap.frame().x, cap.frame().z), 0, 1e-15);
}

TEST(World, PointOnTheSurfaceIsInside) {
  const auto cap = ProjectedCap<double>::sphere({0, 0, 1}, 1, {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(cap.configuration(), Configuration::inside);
}

TEST(World, UnnormalisedNormalIsNormalised) {
  const auto a = ProjectedCap<double>::sphere({0, 1, 3}, 1, {0, 0, 0}, {0, 0, 7});
  const auto b = ProjectedCap<double>::sphere({0, 1, 3}, 1, {0, 0, 0}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(a.projected_solid_angle(), b.projected_solid_angle());
}

// World-space set-ups describe the cap by sines and cosines, and take the differences of
// angles from them, so the ellipse touches the unit circle at (xl, +-yl) and F agrees with
// the local set-up of the derived angles. Regression: mixing an angle rounded near pi/2
// with the world-space cosine put (xl, yl) 9% off the circle and broke area preservation
// by 4% (found by `nusselt selftest`: a hemisphere-sized sun almost on the normal, and
// spheres seen from just above their surface).
TEST(World, TangencyPointIsOnTheUnitCircle) {
  const V d{0x1.c84116bc95126p+17, 0x1.47f110f6f77c5p+18, 0x1.ac2843d364786p+16};
  const V n{0x1.2441ca6e1a6bbp+263, 0x1.a4217ff645863p+263, 0x1.12425ff71addfp+262};
  std::vector<ProjectedCap<double>> caps{ProjectedCap<double>::distant(d, 0x1.921fb54442d13p+0, n)};
  nusselt::Pcg32 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const V nn = random_unit(rng);
    const double gap = std::ldexp(1.0, -20 - int(rng.next_u32() % 30)); // 1e-6 .. 1e-15
    const V c = 1000.0 * random_unit(rng);
    caps.push_back(ProjectedCap<double>::sphere(c, (1 - gap) * length(c), {0, 0, 0}, nn));
    caps.push_back(ProjectedCap<double>::distant(nn + gap * random_unit(rng),
                                                 kHalfPi - gap * rng.next_double(), nn));
  }
  int partial = 0;
  for (const auto& cap : caps) {
    ASSERT_TRUE(cap.valid());
    const CapGeometry& g = cap.geometry();
    const CapGeometry l = make_cap_geometry(g.alpha(), g.beta());
    EXPECT_NEAR(g.projected_solid_angle, l.projected_solid_angle, 1e-12);
    if (g.config != Configuration::ellipse_lune && g.config != Configuration::lune) continue;
    ++partial;
    EXPECT_NEAR(g.xl * g.xl + g.yl * g.yl, 1, 1e-14) << g.alpha() << " " << g.beta();
  }
  EXPECT_GT(partial, 100);
  // area preservation of the hemisphere-sized sun: |dw/ds x dw/dt| pdf = 1
  const auto& cap = caps[0];
  for (Map m : {Map::parallel, Map::radial}) {
    const double h = 1e-5, s = 0.5, t = 0.5;
    auto w = [&](double a, double b) { return cap.sample(m, {a, b}).local; };
    const V ds = (1 / (2 * h)) * (w(s + h, t) - w(s - h, t));
    const V dt = (1 / (2 * h)) * (w(s, t + h) - w(s, t - h));
    EXPECT_NEAR(length(cross(ds, dt)) * cap.sample(m, {s, t}).pdf, 1, 1e-6) << map_name(m);
  }
}

// The set-up's (sin, cos) pairs of alpha and beta are put on the unit circle by the linear
// correction 1.5 - l2/2 (detail::near_unit_inverse_length), exact only where the pair came in
// within 2^-30 of unit length: after it they are unit to 4 ulps of 1 (the correction's
// rounding, the products' two and the 1.5 ulps by which cos^2(alpha), computed beside the
// square root, differs from the square of cos(alpha)), at every scale, for tiny gaps d - r,
// caps centred on the normal or next to it, and in float. Measured: 2.27.
TEST(World, SinesAndCosinesAreOnTheUnitCircle) {
  nusselt::Pcg32 rng(17);
  double worst = 0;
  auto check = [&](const CapGeometry& g, const char* what) {
    if (!g.visible() || g.config == Configuration::inside) return;
    using L = long double; // the check's own roundings far below the ulps it measures
    const double ea =
        double(std::fabs(L(g.sin_alpha) * g.sin_alpha + L(g.cos_alpha) * g.cos_alpha - 1));
    const double eb =
        double(std::fabs(L(g.sin_beta) * g.sin_beta + L(g.cos_beta) * g.cos_beta - 1));
    worst = std::fmax(worst, std::fmax(ea, eb) / 0x1p-52);
    ASSERT_LE(std::fmax(ea, eb), 4 * 0x1p-52)
        << what << " alpha=" << g.alpha() << " beta=" << g.beta();
  };
  for (int i = 0; i < 20000; ++i) {
    const V n = random_unit(rng), dir = random_unit(rng);
    const double scale = std::ldexp(1.0, int(rng.next_u32() % 1200) - 600);
    const double gap = std::ldexp(1.0, -int(rng.next_u32() % 52)); // r = (1 - gap) d
    const V c = scale * dir;
    const V nn = i % 3 == 0 ? n : i % 3 == 1 ? dir : dir + 1e-9 * n; // on and near the normal
    check(ProjectedCap<double>::sphere(c, (1 - gap) * length(c), {0, 0, 0}, nn).geometry(),
          "sphere");
    check(ProjectedCap<double>::distant(dir, kHalfPi * rng.next_double(), nn).geometry(),
          "distant");
    const auto f = ProjectedCap<float>::sphere(vec_cast<float>(c), float((1 - gap) * length(c)),
                                               {0, 0, 0}, vec_cast<float>(nn));
    check(f.geometry(), "float sphere");
  }
  std::printf("[ measured ] |sin^2 + cos^2 - 1| <= %.2f ulps of 1\n", worst);
}

// Found by fuzz_core: a light exactly on the normal has cos(beta) = 0 in its set-up, not
// cos(double(pi/2)) = 6e-17, which moved caps below 1e-16 rad off their centre.
TEST(World, TinyCapOnTheNormalStaysOnItsCentre) {
  // a centre along the normal but longer than 1 by rounding: proj = c - (c.n) n is along n
  const auto on = ProjectedCap<double>::distant({0, 0, 1}, 0.1, {0, 0, 1});
  EXPECT_NEAR(dot(on.frame().x, on.frame().z), 0, 1e-16);
  EXPECT_NEAR(length(on.frame().x), 1, 1e-15);
  const auto odd = ProjectedCap<double>::sphere({0, 0, 1.0000000000000002}, 0.5, {0, 0, 0},
                                                {0, 0, 0.9999999999999999});
  EXPECT_NEAR(length(odd.frame().x), 1, 1e-15);
  EXPECT_NEAR(dot(odd.frame().x, odd.frame().z), 0, 1e-16);
  for (double a : {1e-48, 1e-20, 4e-11, 1e-3}) {
    const auto cap = ProjectedCap<double>::distant({0, 0, 3}, a, {0, 0, 1});
    ASSERT_FALSE(cap.empty());
    for (Map m : {Map::cone, Map::parallel, Map::radial}) {
      const auto smp = cap.sample(m, {0.3, 0.7});
      const V w = smp.direction;
      const double angle = std::atan2(std::hypot(w.x, w.y), w.z);
      EXPECT_LE(angle, a * (1 + 1e-12)) << a << " " << map_name(m);
      EXPECT_NEAR(cap.pdf(m, w), smp.pdf, 1e-12 * smp.pdf) << a << " " << map_name(m);
    }
  }
}

// Found by fuzz_core: spheres at scales where (d - r)(d + r) underflows (d ~ 1e-200 and
// below) came out as alpha = pi/2; normals of denormal length overflowed 1 / max|n|.
TEST(World, ExtremeScalesKeepTheirAngles) {
  const V c1{0x1.1p-991, 0x1.f04p-1004, 0x1.fc90fdap-1020}, p1{0, 0, 0x1.f730be03fp-1020};
  const auto a = ProjectedCap<double>::sphere(c1, 0x1.fp-1020, p1, {0, 0x1p-15, 0});
  ASSERT_TRUE(a.valid());
  const V v1 = std::ldexp(1.0, 1000) * (c1 - p1); // scaled up: |c1 - p1|^2 underflows
  EXPECT_NEAR(a.geometry().alpha(), std::ldexp(0x1.fp-1020, 1000) / length(v1), 1e-12 * 3.4e-9);
  const double k = 0x1.1111111111111p-750;
  const auto b = ProjectedCap<double>::sphere({k, k, k}, k, {0, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(b.valid());
  EXPECT_NEAR(b.geometry().alpha(), std::asin(1 / std::sqrt(3.0)), 1e-15);
  // the same light at unit scale: the same geometry
  const auto b1 = ProjectedCap<double>::sphere({1, 1, 1}, 1, {0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(b.projected_solid_angle(), b1.projected_solid_angle(), 1e-15);
  const auto n = ProjectedCap<double>::distant({1, 1, 1}, 0.1, {0x1p-1070, 0x1p-1072, 0});
  ASSERT_TRUE(n.valid());
  EXPECT_NEAR(length(n.frame().z), 1, 1e-15);
  EXPECT_NEAR(n.frame().z.x, 4 / std::sqrt(17.0), 1e-15);
}

} // namespace

// fuzz_core findings (fuzz/corpus/fuzz_core/regress-unit-*): the frame's x axis scaled by
// 1 / cos(beta) instead of its own length left world directions 4+ ulps off unit length.
TEST(World, WorldDirectionsAreUnitAtExtremeScales) {
  struct Case {
    Vec3<double> c;
    double r;
    Vec3<double> p, n;
    Vec2<double> u;
  };
  const Case cases[] = {
      {{0x0.001000100ffd8p-1022, 0x0.0000000000066p-1022, 0x1.0013828282828p-383},
       0x1.8282831282828p-381,
       {0x1.0012828282828p-1007, 0x1.8p-381, 0x1.8382828282828p-1021},
       {0x1.01200cafffff7p-1021, 0x0.000007cp-1022, 0x0.0004p-1022},
       {0x0.0120035p-1022, 0x1.f00007cp-48}},
      {{0x1.1515151515151p+278, 0x1.1515151515151p+278, 0x1.1515100055151p+278},
       0x1.1515151515151p+278,
       {0x1.1515125515133p+278, 0x0.55151515151d1p-1022, 0x1.1515151515151p+278},
       {0x1.0513351515151p+280, 0x1.15151a8515125p+278, 0x1.c51519c515151p+275},
       {0x0p+0, 0x0p+0}},
  };
  for (const Case& k : cases) {
    const auto cap = ProjectedCap<double>::sphere(k.c, k.r, k.p, k.n);
    ASSERT_TRUE(cap.valid());
    ASSERT_FALSE(cap.empty());
    for (Map m : kMaps) {
      const Vec3<double> w = cap.sample(m, k.u).direction;
      const long double len =
          std::sqrt((long double)w.x * w.x + (long double)w.y * w.y + (long double)w.z * w.z);
      EXPECT_LE(std::fabs(double(len - 1)), 4 * 2.220446049250313e-16) << map_name(m);
    }
  }
}

// The one failure of the 1e9-sample selftest (docs/numerics.md): a sphere of angular radius
// 1e-6 centred 2e-15 rad below the horizon, behind a normal of length ~1e-16. Its lune's cusp
// lies 4.7e-30 right of a 2.2e-21-wide ellipse, nearly straight above its centre; named by
// their angle from the x axis, the rays near it were 2.2e-16 apart (the spacing of doubles
// near pi/2), wider than the ellipse, and the world-space radial inverse on the cusp ray
// (t = 0) returned u whose sample lay up to 1e-8 rad from the direction (47 of 120,006 points
// of a sweep). The rays near a vertical cusp are now named by their angle from the vertical.
TEST(World, LuneWithAVerticalCuspInvertsInWorldSpace) {
  const V c{0x1.ff53e3c5f113cp-5, -0x1.e2ee954e6cb54p-9, -0x1.863cba900141ap-4};
  const V p{0x1.00e591c0b4b0fp-4, -0x1.16d1c550abde8p-8, -0x1.8aecfe07c9e72p-4};
  const V n{-0x1.d10946f8b60c3p-52, -0x1.36385896b519cp-52, 0x1.01763b8a37466p-55};
  const double r = 0x1.6918ea4c9b6f1p-30;
  const auto cap = ProjectedCap<double>::sphere(c, r, p, n);
  ASSERT_EQ(cap.configuration(), Configuration::lune);
  const auto ref = selftest::sphere_reference(c, r, p, n, false);
  int failures = 0;
  for (int i = 0; i <= 2000; ++i)
    for (double t : {0.0, 1.0}) {
      const Vec2<double> u{0.98 + 0.02 * i / 2000, t};
      const selftest::CheckResult res = selftest::check_sample(cap, cap, ref, Map::radial, u);
      failures += (res.flags & selftest::kFailureFlags) != 0;
    }
  EXPECT_EQ(failures, 0);
}
