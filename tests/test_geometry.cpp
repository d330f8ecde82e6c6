// Set-up: configuration classification and areas against the independent long-double
// integral over the sphere (reference_integral.h), on a grid of > 2000 (alpha, beta).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "test_support.h"

namespace {

using namespace nusselt;
using namespace testing_support;

struct AB {
  double alpha, beta;
};

// alphas from 1e-6 to pi/2 (sun-sized and near-hemisphere included); betas uniform over
// (-alpha, pi/2] plus geometric approaches to -alpha, 0, alpha and pi/2.
std::vector<AB> area_grid() {
  const double alphas[] = {1e-6, 1e-4, 0.00465, 0.01, 0.05,           0.1,    0.3, 0.5, 0.8, 1.0,
                           1.2,  1.4,  1.5,     1.55, kHalfPi - 1e-6, kHalfPi};
  std::vector<AB> grid;
  for (double a : alphas) {
    for (int i = 1; i <= 100; ++i)
      grid.push_back({a, std::fmin(kHalfPi, -a + (kHalfPi + a) * i / 100)});
    for (int k = 1; k <= 8; ++k) {
      const double f = std::pow(10.0, -k);
      for (double b : {-a * (1 - f), -a * f, a * f, a * (1 - f), a * (1 + f), kHalfPi - f})
        if (b > -a && b <= kHalfPi) grid.push_back({a, b});
    }
  }
  return grid;
}

template <class T>
class Geometry : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Geometry, Types);

TYPED_TEST(Geometry, ProjectedSolidAngleMatchesSphereIntegral) {
  using T = TypeParam;
  // Claimed bounds (measured: see docs/numerics.md): double 1e-11 relative; float the
  // rounding of the double result. Float cannot hold F below ~1e-30 to relative accuracy.
  const double bound = sizeof(T) == 4 ? 1e-6 : 1e-11;
  const double abs_floor = 0;
  const auto grid = area_grid();
  ASSERT_GE(grid.size(), 2000u);
  double worst = 0;
  AB worst_at{0, 0};
  int checked = 0;
  double worst_by_config[6] = {0, 0, 0, 0, 0, 0};
  int count_by_config[6] = {0, 0, 0, 0, 0, 0};
  for (const AB& ab : grid) {
    const T a = T(ab.alpha), b = T(ab.beta);
    if (!(double(b) > -double(a))) continue; // float rounding moved it out of range
    const auto cap = ProjectedCap<T>::local(a, b);
    ASSERT_TRUE(cap.valid()) << ab.alpha << " " << ab.beta;
    // float(pi/2) > pi/2 is read as pi/2 (cap_geometry.h)
    const Real ref = reference::projected_solid_angle(std::fmin(double(a), kHalfPi),
                                                      std::fmin(double(b), kHalfPi));
    if (sizeof(T) == 4 && ref < 1e-30) continue;
    const double err = double(std::fabs(Real(cap.projected_solid_angle()) - ref));
    if (err <= abs_floor) continue;
    const double rel = err / double(ref);
    ++checked;
    const int k = int(cap.configuration());
    worst_by_config[k] = std::fmax(worst_by_config[k], rel);
    ++count_by_config[k];
    if (rel > worst) worst = rel, worst_at = {double(a), double(b)};
  }
  std::printf("[ %s ] %d caps, worst relative error of F %.3g at alpha=%.9g beta=%.9g\n",
              type_name<T>(), checked, worst, worst_at.alpha, worst_at.beta);
  for (int k = 0; k < 6; ++k)
    if (count_by_config[k])
      std::printf("[ %s ]   %-13s %4d caps, worst %.3g\n", type_name<T>(),
                  configuration_name(Configuration(k)), count_by_config[k], worst_by_config[k]);
  EXPECT_LT(worst, bound);
}

TYPED_TEST(Geometry, SunSizedCapAtEveryElevation) {
  using T = TypeParam;
  const double alpha = 0.00465;
  const double bound = sizeof(T) == 4 ? 1e-4 : 1e-10; // issue 2, item 7
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    double beta = -alpha + (kHalfPi + alpha) * std::pow(i / 2000.0, 3); // dense near -alpha
    if (i % 3 == 0)
      beta = (i % 2 ? -1 : 1) * std::pow(10.0, -1 - 7.0 * i / 2000); // |beta| < 1e-6 too
    beta = std::fmin(beta, kHalfPi);
    const T a = T(alpha), b = T(beta);
    if (!(double(b) > -double(a))) continue;
    const auto cap = ProjectedCap<T>::local(a, b);
    const Real ref = reference::projected_solid_angle(double(a), std::fmin(double(b), kHalfPi));
    if (sizeof(T) == 4 && ref < 1e-30) continue;
    worst = std::fmax(worst, double(std::fabs((Real(cap.projected_solid_angle()) - ref) / ref)));
  }
  std::printf("[ %s ] sun cap: worst relative error of F %.3g\n", type_name<T>(), worst);
  EXPECT_LT(worst, bound);
}

TEST(Geometry, ReferenceIntegralIsConverged) {
  // The reference itself: the fully visible case has the closed form pi sin^2(a) sin(b).
  for (double a : {1e-5, 0.3, 1.2}) {
    const Real ref = reference::projected_solid_angle(a, 1.4);
    const Real exact = 3.141592653589793238462643383279502884L * std::sin(Real(a)) *
                       std::sin(Real(a)) * std::sin(Real(1.4));
    EXPECT_LT(double(std::fabs(ref / exact - 1)), 1e-16);
  }
  // and the view factor of a hemisphere-sized cap centred on the horizon: F = pi/2.
  EXPECT_NEAR(double(reference::projected_solid_angle(kHalfPi, 0)), kHalfPi, 1e-17);
}

TEST(Geometry, ClassifiesConfigurations) {
  EXPECT_EQ(ProjectedCap<double>::local(0.5, 0.5).configuration(), Configuration::ellipse);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, std::nextafter(0.5, 0.0)).configuration(),
            Configuration::ellipse_lune);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, 0.0).configuration(), Configuration::ellipse_lune);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, -1e-300).configuration(), Configuration::lune);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, std::nextafter(-0.5, 0.0)).configuration(),
            Configuration::lune);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, -0.5).configuration(), Configuration::invisible);
  EXPECT_EQ(ProjectedCap<double>::local(0.5, -1.5).configuration(), Configuration::invisible);
  EXPECT_EQ(ProjectedCap<double>::local(0.0, 1.0).configuration(), Configuration::invisible);
  EXPECT_TRUE(ProjectedCap<float>::local(0.5f, -0.6f).empty());
  EXPECT_EQ(ProjectedCap<float>::local(0.5f, -0.6f).projected_solid_angle(), 0.0f);
}

// CapGeometry has no default initialisers (a set-up writes each field once): every set-up
// must write every field. Built twice, into storage filled with 0x00 and with 0xff bytes,
// the two results agree byte for byte (the doubles, which come first without padding) and
// field for field (the three one-byte fields last) only if nothing was left unwritten.
template <class Build>
void expect_every_field_written(const Build& build, const char* what) {
  static_assert(
      offsetof(CapGeometry, lune_rays_from_top) % sizeof(double) == 0 &&
          offsetof(CapGeometry, config) == offsetof(CapGeometry, lune_rays_from_top) + 1 &&
          offsetof(CapGeometry, radial_left_out) == offsetof(CapGeometry, lune_rays_from_top) + 2 &&
          sizeof(CapGeometry) <= offsetof(CapGeometry, lune_rays_from_top) + 8,
      "CapGeometry: doubles first, then the two bools and the configuration (layout)");
  alignas(CapGeometry) unsigned char zeros[sizeof(CapGeometry)], ones[sizeof(CapGeometry)];
  std::memset(zeros, 0x00, sizeof zeros);
  std::memset(ones, 0xff, sizeof ones);
  CapGeometry* a = new (zeros) CapGeometry; // default-initialised: the bytes stay
  CapGeometry* b = new (ones) CapGeometry;
  build(*a);
  build(*b);
  EXPECT_EQ(std::memcmp(zeros, ones, offsetof(CapGeometry, lune_rays_from_top)), 0) << what;
  EXPECT_EQ(a->lune_rays_from_top, b->lune_rays_from_top) << what;
  EXPECT_EQ(a->config, b->config) << what;
  EXPECT_EQ(a->radial_left_out, b->radial_left_out) << what;
  EXPECT_EQ(configuration_name(a->config), std::string(what)) << what;
}

TEST(Geometry, EverySetUpWritesEveryField) {
  struct Case {
    double alpha, beta;
    const char* config;
  };
  for (const Case c :
       {Case{0.5, 0.7, "ellipse"}, Case{0.5, 0.2, "ellipse_lune"}, Case{0.5, -0.2, "lune"},
        Case{0.5, -0.7, "invisible"}, Case{0.0, 0.3, "invisible"}, Case{0.00465, -0.001, "lune"}}) {
    expect_every_field_written(
        [&](CapGeometry& g) { ASSERT_EQ(detail::set_up_local(g, c.alpha, c.beta), Status::ok); },
        c.config);
    // the world-space set-ups' form: sines and cosines, the difference of the angles from them
    const double sa = std::sin(c.alpha), ca = std::cos(c.alpha);
    const double sb = std::sin(c.beta), cb = std::cos(c.beta);
    // with and without the radial map's own fields, and with the ellipse+lune's alone
    for (Map map : {Map::radial, Map::parallel, Map::hybrid}) {
      expect_every_field_written(
          [&](CapGeometry& g) {
            detail::build_cap_geometry(g, sa, ca, sb, cb, detail::sin_difference(sa, ca, sb, cb),
                                       map);
          },
          c.config);
      expect_every_field_written(
          [&](CapGeometry& g) {
            ASSERT_EQ(detail::set_up_local(g, c.alpha, c.beta, map), Status::ok);
          },
          c.config);
    }
  }
  expect_every_field_written([](CapGeometry& g) { detail::set_up_inside(g); }, "inside");
  // the invalid geometry is all zeros, and so is a default ProjectedCap's
  const CapGeometry none{};
  EXPECT_EQ(none.config, Configuration::invalid);
  EXPECT_EQ(none.projected_solid_angle, 0.0);
  EXPECT_EQ(ProjectedCap<float>{}.configuration(), Configuration::invalid);
  EXPECT_TRUE(ProjectedCap<double>{}.empty());
}

TEST(Geometry, RejectsBadLocalInput) {
  const double nan = std::nan("");
  EXPECT_EQ(ProjectedCap<double>::local(nan, 0.1).status(), Status::not_finite);
  EXPECT_EQ(ProjectedCap<double>::local(0.1, INFINITY).status(), Status::not_finite);
  EXPECT_EQ(ProjectedCap<double>::local(-0.1, 0.1).status(), Status::alpha_out_of_range);
  EXPECT_EQ(ProjectedCap<double>::local(1.6, 0.1).status(), Status::alpha_out_of_range);
  EXPECT_EQ(ProjectedCap<float>::local(0.1f, 1.6f).status(), Status::beta_out_of_range);
  const auto bad = ProjectedCap<double>::local(nan, 0.1);
  EXPECT_TRUE(bad.empty());
  EXPECT_EQ(bad.configuration(), Configuration::invalid);
  EXPECT_STRNE(status_message(bad.status()), "ok");
}

TEST(Geometry, SolidAngleIsExactForTinyCaps) {
  for (double a : {1e-8, 1e-4, 0.00465, 0.5}) {
    const Real h = std::sin(Real(a) / 2), ref = 4 * 3.141592653589793238462643383279502884L * h * h;
    const auto cap = ProjectedCap<double>::local(a, 1.0);
    EXPECT_LT(double(std::fabs(Real(cap.solid_angle()) / ref - 1)), 1e-15) << a;
  }
}

TEST(Geometry, TangencyPointIsOnTheCircle) {
  for (const auto& c : cap_cases()) {
    const CapGeometry g = make_cap_geometry(c.alpha, c.beta);
    if (g.config != Configuration::ellipse_lune && g.config != Configuration::lune) continue;
    const Real xl = g.xl, yl = g.yl;
    EXPECT_NEAR(double(xl * xl + yl * yl), 1.0, 4e-16) << c.name;
    // and on the ellipse: ((xl - xe)/ax)^2 + (yl/ay)^2 = 1
    if (g.ax > 0) {
      const Real ex = (xl - Real(g.xe)) / g.ax, ey = yl / g.ay;
      EXPECT_NEAR(double(ex * ex + ey * ey), 1.0, 1e-6) << c.name;
    }
  }
}

} // namespace

// ---- the inline elementary functions of detail/fast_math.h -----------------------------
// Maximum error in ulps of the double result against long double libm (x87: 64-bit
// significand), densely over the ranges the core calls them on, plus the points where an
// argument reduction or a quadrant switch could lose digits.
namespace {

double ulps(double got, long double ref) {
  const double r = double(ref);
  const double ulp = std::nextafter(std::fabs(r), HUGE_VAL) - std::fabs(r);
  return double(std::fabs((long double)got - ref) / (long double)(r == 0 ? 4.9e-324 : ulp));
}

// Dense uniform grid of [lo, hi] plus the neighbours of the given special points.
std::vector<double> dense(double lo, double hi, int n, std::initializer_list<double> special) {
  std::vector<double> xs;
  for (int i = 0; i <= n; ++i) xs.push_back(lo + (hi - lo) * i / n);
  for (double s : special) {
    double a = s, b = s;
    for (int k = 0; k < 64; ++k, a = std::nextafter(a, -HUGE_VAL), b = std::nextafter(b, HUGE_VAL))
      for (double x : {a, b})
        if (x >= lo && x <= hi) xs.push_back(x);
  }
  for (double e = 1e-300; e < 1; e *= 3.7)
    for (double x : {e, -e})
      if (x >= lo && x <= hi) xs.push_back(x);
  return xs;
}

} // namespace

TEST(FastMath, SinCosOnMinusPiToPiWithinTheirBounds) {
  const double q = kHalfPi;
  double es = 0, ec = 0, eo = 0;
  for (double x : dense(-kPi - 0.3, kPi + 0.3, 2000000,
                        {0, 0.0625, -0.0625, q / 2, q, 1.5 * q, 2 * q, -q, -2 * q})) {
    const detail::SinCos sc = detail::sin_cos(x);
    const long double lx = x;
    es = std::fmax(es, ulps(sc.sin, sinl(lx)));
    ec = std::fmax(ec, ulps(sc.cos, cosl(lx)));
    const long double h = sinl(lx / 2);
    eo = std::fmax(eo, ulps(sc.one_minus_cos, 2 * h * h));
  }
  std::printf("sin_cos max error: sin %.3f, cos %.3f, 1 - cos %.3f ulp\n", es, ec, eo);
  // the stated bounds (docs/numerics.md): sin, cos 1.5 ulp; 1 - cos 2 ulp
  EXPECT_LE(es, 1.5);
  EXPECT_LE(ec, 1.5);
  EXPECT_LE(eo, 2.0);
}

// The band solver's unreduced form: sin_cos itself up to pi/4, and within sin_cos's bounds
// on the little beyond that its guesses may reach (3e-7 relative).
TEST(FastMath, SinCosToQuarterPiIsSinCosWithoutReduction) {
  const double q = kHalfPi / 2;
  double es = 0, ec = 0, eo = 0;
  for (double x : dense(0, q * (1 + 1e-6), 400000, {q, 0.0625})) {
    const detail::SinCos a = detail::sin_cos_to_quarter_pi(x);
    if (x <= q) {
      const detail::SinCos b = detail::sin_cos(x);
      ASSERT_EQ(a.sin, b.sin) << x;
      ASSERT_EQ(a.cos, b.cos) << x;
      ASSERT_EQ(a.one_minus_cos, b.one_minus_cos) << x;
    }
    const long double lx = x, h = sinl(lx / 2);
    es = std::fmax(es, ulps(a.sin, sinl(lx)));
    ec = std::fmax(ec, ulps(a.cos, cosl(lx)));
    eo = std::fmax(eo, ulps(a.one_minus_cos, 2 * h * h));
  }
  EXPECT_LE(es, 1.5);
  EXPECT_LE(ec, 1.5);
  EXPECT_LE(eo, 2.0);
}

// The radial whole ellipse's sin_cos_pi(u, 1 - u) against sin(pi u) with the argument
// reduced exactly in long double (sin(pi min(u, 1 - u)), cos(pi u) = sin(pi (1/2 - u))), from
// both of the sweep target's forms: u exact with 1 - u rounded (t >= 1/2) and 1 - u exact
// with u rounded (t < 1/2), over a dense grid of t and the neighbours of the points where
// the reduction switches (t = 0, 1/8, 1/4, 3/8, 1/2 and their mirrors).
TEST(FastMath, SinCosPiWithinTheBoundsOfSinCos) {
  double es = 0, ec = 0, eo = 0;
  for (double t : dense(0, 1, 2000000, {0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1})) {
    const double u = std::fabs(2 * t - 1), u_comp = 2 * std::fmin(t, 1 - t);
    const detail::SinCos sc = detail::sin_cos_pi(u, u_comp);
    // the exact value of u: whichever of the two is exact (t >= 1/2: u = 2t - 1 exactly)
    const long double lu = t >= 0.5 ? (long double)u : 1.0L - (long double)u_comp;
    const long double lc = t >= 0.5 ? 1.0L - (long double)u : (long double)u_comp; // 1 - u
    const long double v = lu <= lc ? lu : lc, pi = 3.141592653589793238462643383279502884L;
    const long double h = sinl(pi * lu / 2);
    const double a = ulps(sc.sin, sinl(pi * v)), b = ulps(sc.cos, sinl(pi * (0.5L - lu)));
    es = std::fmax(es, a), ec = std::fmax(ec, b);
    eo = std::fmax(eo, ulps(sc.one_minus_cos, 2 * h * h));
    ASSERT_GE(sc.sin, 0) << t; // the upper half: sin(pi u) >= 0
  }
  // exact where the angle is a multiple of pi/2 (sin_cos(kPi * u) left an ulp of pi there)
  EXPECT_EQ(detail::sin_cos_pi(1, 0).sin, 0);
  EXPECT_EQ(detail::sin_cos_pi(0.5, 0.5).cos, 0);
  EXPECT_EQ(detail::sin_cos_pi(0, 1).cos, 1);
  std::printf("sin_cos_pi max error: sin %.3f, cos %.3f, 1 - cos %.3f ulp\n", es, ec, eo);
  // sin_cos's bounds plus the rounding of pi w (inherent in an angle held in double, and
  // the same for the sin_cos(pi u) this replaced: 1 - cos 4.08 ulp there too): up to half an
  // ulp of the angle, which moves sin and cos by up to half an ulp and 1 - cos ~ angle^2 / 2
  // by up to two
  EXPECT_LE(es, 2.0);
  EXPECT_LE(ec, 2.0);
  EXPECT_LE(eo, 4.5);
}

TEST(FastMath, Atan2WithinOneAndAHalfUlpInEveryQuadrant) {
  double e = 0;
  for (double t : dense(-kPi, kPi, 1000000, {0, kHalfPi, kPi, -kHalfPi, -kPi, kPi / 4})) {
    for (double scale : {1.0, 1e-200, 3e250}) {
      const double y = std::sin(t) * scale, x = std::cos(t) * scale;
      e = std::fmax(e, ulps(detail::arctan2(y, x), atan2l(y, x)));
    }
  }
  // ratios at the table's nodes and midpoints, and one coordinate far below the other
  for (int i = 0; i <= 1600; ++i) {
    const double r = i / 1600.0;
    e = std::fmax(e, ulps(detail::arctan2(r, 1), atan2l(r, 1)));
    e = std::fmax(e, ulps(detail::arctan2(1, r), atan2l(1, r)));
  }
  for (double tiny : {5e-324, 1e-310, 1e-200, 1e-30})
    for (double x : {1.0, -1.0}) e = std::fmax(e, ulps(detail::arctan2(tiny, x), atan2l(tiny, x)));
  std::printf("arctan2 max error: %.3f ulp\n", e);
  EXPECT_LE(e, 1.5);
  EXPECT_EQ(detail::arctan2(0.0, 1.0), 0.0);
  EXPECT_EQ(detail::arctan2(0.0, -1.0), kPi);
  EXPECT_TRUE(std::isnan(detail::arctan2(NAN, 1.0)));
}

TEST(FastMath, AsinWithinTwoAndAHalfUlpOnTheUnitInterval) {
  double e = 0;
  for (double x : dense(-1, 1, 2000000, {1, -1, 0.5, 0.125}))
    e = std::fmax(e, ulps(detail::arcsin(x), asinl(x)));
  std::printf("arcsin max error: %.3f ulp\n", e);
  EXPECT_LE(e, 2.5); // the rounding of sqrt(1 - x^2) and of the ratio, then atan's own
  EXPECT_TRUE(std::isnan(detail::arcsin(1.0000000000000002)));
}

// cube_root (the solvers' guesses) to 1e-14 relative over every magnitude, and the cubic model
// root of the radial circle sector's guess (radial_map.h) to 1e-6 of its 64-bit root: as good a
// start as the exact root (the Kepler solve's step counts are the same).
TEST(FastMath, CubeRootForTheGuessesWithinItsBound) {
  double e = 0;
  for (double x = 1e-300; x < 1e300; x *= 1.000123)
    e = std::fmax(e, double(std::fabs(detail::cube_root(x) / cbrtl((long double)x) - 1)));
  for (double x : {0.0, 0x1p-1074, 1e-310, 1e305}) EXPECT_EQ(detail::cube_root(x), std::cbrt(x));
  std::printf("cube_root max relative error %.3g\n", e); // measured 6.4e-15
  EXPECT_LE(e, 1e-14);
  double ec = 0;
  for (double p = 1e-12; p < 1e3; p *= 1.37)
    for (double q = 1e-15; q < 1e4; q *= 1.41) {
      const double t = detail::kepler_cubic_guess(p, q);
      long double r = cbrtl((long double)q);
      for (int i = 0; i < 100; ++i) r -= (r * (r * r + p) - q) / (3 * r * r + p);
      ec = std::fmax(ec, double(std::fabs(t / r - 1)));
    }
  std::printf("cubic guess max relative error %.3g\n", ec); // measured 4.6e-7
  EXPECT_LE(ec, 1e-6);
}

TEST(FastMath, MinMaxFollowFminFmax) {
  const double v[] = {-1.0, 0.0, 2.5, HUGE_VAL, -HUGE_VAL, NAN};
  for (double a : v)
    for (double b : v) {
      const double m = detail::min_of(a, b), M = detail::max_of(a, b);
      if (std::isnan(a) && std::isnan(b)) {
        EXPECT_TRUE(std::isnan(m) && std::isnan(M));
      } else {
        EXPECT_EQ(m, std::fmin(a, b)) << a << " " << b;
        EXPECT_EQ(M, std::fmax(a, b)) << a << " " << b;
      }
    }
}

// Stopping where the steps predict an error below 1/16 ulp (converged_by_prediction) still
// returns the root to the rounding of f, with Newton's steps and with taylor_step's third-
// and fourth-order ones: Kepler's w + sin w = c, against a 64-bit root.
TEST(Solve, PredictedStopReturnsTheRootToAnUlp) {
  using nusselt::detail::Solve;
  double worst[3] = {0, 0, 0};
  long steps[3] = {0, 0, 0};
  for (int k = 1; k < 2000; ++k) {
    const double c = (nusselt::kHalfPi + 1) * k / 2000;
    long double ref = c / 2;
    for (int i = 0; i < 60; ++i) ref -= (ref + sinl(ref) - c) / (1 + cosl(ref));
    const double ulp = std::nextafter(double(ref), 2.0) - double(ref);
    for (int order = 0; order < 3; ++order) {
      const Solve s = nusselt::detail::solve_increasing_curved(
          [order](double w, double* d, double* dd, double* ddd) {
            *d = 1 + std::cos(w);
            if (order >= 1) *dd = -std::sin(w);
            if (order >= 2) *ddd = -std::cos(w);
            return w + std::sin(w);
          },
          c, 0.0, nusselt::kHalfPi, c / 2);
      worst[order] = std::max(worst[order], double(std::fabs(s.x - ref) / ulp));
      steps[order] += s.iterations;
    }
  }
  // f rounds to an ulp of c and f' is in [1, 2]: the root is determined to about an ulp;
  // measured 1.50 / 1.54 / 1.47 ulps (Newton / third / fourth order), 3.38 / 2.62 / 2.41
  // steps (Halley's own third-order step: 2.63; 3.31 without the predicted stop)
  for (int order = 0; order < 3; ++order) EXPECT_LE(worst[order], 2.0) << "order " << order;
  EXPECT_LT(steps[2], steps[1]);
  EXPECT_LT(steps[1], steps[0]);
  EXPECT_LE(double(steps[2]) / 1999, 2.5);
  std::printf("predicted stop: worst %.2f / %.2f / %.2f ulps, %.3f / %.3f / %.3f steps (Newton "
              "/ third / fourth order)\n",
              worst[0], worst[1], worst[2], double(steps[0]) / 1999, double(steps[1]) / 1999,
              double(steps[2]) / 1999);
}

// The higher-order steps (taylor_step) reach the Newton solve's root, to the stopping rule's
// 8 ulp, in fewer steps; wrong derivatives cost steps, never the root.
TEST(Solve, HigherOrderStepsReachTheNewtonRootInFewerSteps) {
  using nusselt::detail::Solve;
  const auto f = [](double x) { return x * x * x + 0.01 * x; }; // increasing, flat near 0
  // f', then f'' and f''' as given (the last two rows wrong in sign and size)
  const double derivatives[5][2] = {{0, 0}, {6, 0}, {6, 6}, {-1e3, 0}, {6, -1e4}};
  long steps[5] = {0, 0, 0, 0, 0};
  for (int k = 1; k < 1000; ++k) {
    const double target = f(2.0) * k / 1000;
    double newton_root = 0;
    for (int m = 0; m < 5; ++m) {
      const double c2 = derivatives[m][0], c3 = derivatives[m][1];
      const Solve s = nusselt::detail::solve_increasing_curved(
          [&](double x, double* d, double* dd, double* ddd) {
            *d = 3 * x * x + 0.01;
            *dd = c2 * x, *ddd = c3;
            return f(x);
          },
          target, 0.0, 2.0, 1.0);
      if (m == 0) newton_root = s.x;
      EXPECT_NEAR(s.x, newton_root, 16 * 2.220446049250313e-16 * newton_root)
          << "target " << target << ", derivatives " << m;
      EXPECT_LE(s.iterations, 100);
      steps[m] += s.iterations;
    }
  }
  EXPECT_LT(steps[1], steps[0]);
  EXPECT_LT(steps[2], steps[1]);
  std::printf("steps: Newton %ld, third order %ld, fourth %ld; wrong f'' %ld, wrong f''' %ld\n",
              steps[0], steps[1], steps[2], steps[3], steps[4]);
}
