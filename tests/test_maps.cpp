// Properties of the maps in every configuration class, float and double (math.md §7):
// containment, zero variance, inverse round trips, Jacobian = F, continuity, edge sweep,
// and the bound on the work of the one-dimensional inversions.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <vector>

#include "common/rng.h"
#include "selftest_checks.h"
#include "test_support.h"

namespace {

using namespace nusselt;
using namespace testing_support;

template <class T>
class Maps : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Maps, Types);

// A 64 x 64 grid of (s, t) including the edges, corners, 1/2 and 1 - 2^-24.
std::vector<Vec2<double>> edge_grid() {
  std::vector<double> v = {0.0, 0x1p-24, 1e-9, 0.5 - 1e-9, 0.5, 0.5 + 1e-9, 1 - 0x1p-24, 1.0};
  for (int i = 0; i < 56; ++i) v.push_back((i + 0.5) / 56);
  std::vector<Vec2<double>> g;
  for (double s : v)
    for (double t : v) g.push_back({s, t});
  return g;
}

TYPED_TEST(Maps, SamplesAreFiniteInsideTheCapAndAboveTheHorizon) {
  using T = TypeParam;
  for (const CapCase& c : cap_cases()) {
    const auto cap = ProjectedCap<T>::local(T(c.alpha), T(c.beta));
    const double alpha = cap.geometry().alpha(), beta = cap.geometry().beta();
    for (Map m : kAllMaps) {
      double worst = 0;
      for (const Vec2<double>& u : edge_grid()) {
        const DirectionSample<T> ds = cap.sample(m, {T(u.x), T(u.y)});
        const Vec3<T> w = ds.local;
        ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z) &&
                    std::isfinite(ds.pdf))
            << case_label(c, m, type_name<T>()) << " u=" << u.x << "," << u.y;
        // pdf = cos / F: zero exactly on the horizon (edges of the square may map there)
        if (m == Map::cone || ds.local.z > T(0)) {
          ASSERT_GT(ds.pdf, T(0)) << case_label(c, m, type_name<T>());
        }
        const double len = std::sqrt(double(w.x) * w.x + double(w.y) * w.y + double(w.z) * w.z);
        ASSERT_NEAR(len, 1.0, 4 * eps<T>())
            << case_label(c, m, type_name<T>()) << " u=" << u.x << "," << u.y;
        if (m != Map::cone) {
          ASSERT_GE(w.z, T(0)) << case_label(c, m, type_name<T>());
        }
        worst = std::fmax(worst, double(cap_excess(beta, alpha, w)));
      }
      EXPECT_LE(worst, cap_tolerance<T>(alpha, beta)) << case_label(c, m, type_name<T>());
    }
  }
}

TYPED_TEST(Maps, ZeroVarianceForAnUnoccludedLambertianPoint) {
  using T = TypeParam;
  // An unoccluded Lambertian point under a uniform light of radiance Le: every one-sample
  // estimate Le cos / pdf must equal the irradiance Le F, with F integrated independently on
  // the sphere (reference_integral.h: no plane geometry, no sweep areas, long double).
  // Tolerance: the rounding of the sample to T, plus the claimed accuracy of the core's F
  // (1e-11 relative, Geometry.ProjectedSolidAngleMatchesSphereIntegral).
  const double Le = 3.0;
  for (const CapCase& c : cap_cases()) {
    const T a = T(c.alpha), b = T(c.beta);
    const auto cap = ProjectedCap<T>::local(a, b);
    // float(pi/2) > pi/2 is read as pi/2 (cap_geometry.h)
    const double irradiance =
        Le * double(reference::projected_solid_angle(std::fmin(double(a), kHalfPi),
                                                     std::fmin(double(b), kHalfPi)));
    ASSERT_GT(irradiance, 0) << c.name;
    for (Map m : kProjectedMaps) {
      double worst = 0;
      int used = 0;
      nusselt::Pcg32 rng(7);
      for (int i = 0; i < 4096; ++i) {
        const DirectionSample<T> ds = cap.sample(m, {T(rng.next_double()), T(rng.next_double())});
        if (ds.local.z == T(0)) continue; // on the horizon: contributes 0 / 0 with measure 0
        ASSERT_GT(ds.pdf, T(0)) << case_label(c, m, type_name<T>());
        const double estimate = Le * double(ds.local.z) / double(ds.pdf);
        worst = std::fmax(worst, std::fabs(estimate / irradiance - 1));
        ++used;
      }
      EXPECT_GT(used, 4000) << case_label(c, m, type_name<T>());
      EXPECT_LE(worst, 4 * eps<T>() + 1e-11) << case_label(c, m, type_name<T>());
    }
  }
}

TYPED_TEST(Maps, PdfOfSampledDirectionMatchesSamplePdf) {
  using T = TypeParam;
  for (const CapCase& c : cap_cases()) {
    const auto cap = ProjectedCap<T>::local(T(c.alpha), T(c.beta));
    for (Map m : kAllMaps) {
      nusselt::Pcg32 rng(11);
      for (int i = 0; i < 1024; ++i) {
        const DirectionSample<T> ds = cap.sample(m, {T(rng.next_double()), T(rng.next_double())});
        const T p = cap.pdf(m, ds.direction);
        ASSERT_NEAR(double(p), double(ds.pdf), 8 * eps<T>() * double(ds.pdf) + 1e-300)
            << case_label(c, m, type_name<T>());
      }
    }
  }
}

TEST(Maps, PdfIsZeroOutsideTheCapAndBelowTheHorizon) {
  const auto cap = ProjectedCap<double>::local(0.3, 0.1); // ellipse + lune
  EXPECT_EQ(cap.pdf(Map::parallel, {0, 0, 1}), 0.0);      // zenith: outside the cap
  EXPECT_EQ(cap.pdf(Map::cone, {0, 0, 1}), 0.0);
  const Vec3<double> below{std::cos(-0.1), 0, std::sin(-0.1)}; // in the cap, below horizon
  EXPECT_EQ(cap.pdf(Map::radial, below), 0.0);
  EXPECT_GT(cap.pdf(Map::cone, below), 0.0); // the cone strategy samples it
}

// Round trip (s, t) -> direction -> (s, t), interior of the square; bounds per type.
TYPED_TEST(Maps, InverseRoundTrip) {
  using T = TypeParam;
  // double: a few ulps of the area function; float: the direction is rounded to float,
  // which moves (s, t) by ~ a float ulp relative to the region (measured ~3e-6).
  const double bound = sizeof(T) == 4 ? 2e-5 : 1e-11;
  for (const CapCase& c : cap_cases()) {
    const auto cap = ProjectedCap<T>::local(T(c.alpha), T(c.beta));
    for (Map m : kAllMaps) {
      double worst = 0;
      for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
          const Vec2<T> u{T(0.01 + 0.98 * (i + 0.5) / 40), T(0.01 + 0.98 * (j + 0.5) / 40)};
          const Vec2<T> v = cap.invert(m, cap.sample(m, u).direction);
          worst = std::fmax(worst,
                            std::fmax(std::fabs(double(v.x - u.x)), std::fabs(double(v.y - u.y))));
        }
      std::printf("[ %-40s ] round trip %.2g\n", case_label(c, m, type_name<T>()).c_str(), worst);
      EXPECT_LE(worst, bound) << case_label(c, m, type_name<T>());
    }
  }
}

// |d(x, y)/d(s, t)| = F by central differences, away from the lines where the maps switch
// formula (t = 1/2 and the switch height / angle), where they are continuous but not smooth.
TEST(Maps, JacobianEqualsProjectedSolidAngle) {
  for (const CapCase& c : cap_cases()) {
    const CapGeometry g = make_cap_geometry(c.alpha, c.beta);
    const double F = g.projected_solid_angle;
    for (Map m : kPlaneMaps) {
      auto map = [&](double s, double t) {
        return m == Map::parallel ? parallel_map(g, s, t) : radial_map(g, s, t);
      };
      const double sw = m == Map::parallel ? g.parallel_switch : g.radial_switch;
      const double h = 1e-6;
      double worst = 0;
      for (int i = 0; i < 24; ++i)
        for (int j = 0; j < 24; ++j) {
          const double s = 0.03 + 0.94 * i / 23, t = 0.03 + 0.94 * j / 23;
          const double area = std::fabs(2 * t - 1) * F / 2;
          if (g.config == Configuration::ellipse_lune && std::fabs(area - sw) < 4 * h * F) continue;
          const PlanePoint a = map(s + h, t), b = map(s - h, t), cc = map(s, t + h),
                           d = map(s, t - h);
          // (gap, y) has the same |Jacobian| as (x, y) (x = sqrt(1-y^2) - gap) and keeps
          // its precision in thin regions, where x - xe is a small difference.
          using detail::right_gap;
          const double xs = (right_gap(g, a) - right_gap(g, b)) / (2 * h),
                       ys = (a.y - b.y) / (2 * h);
          const double xt = (right_gap(g, cc) - right_gap(g, d)) / (2 * h),
                       yt = (cc.y - d.y) / (2 * h);
          worst = std::fmax(worst, std::fabs(std::fabs(xs * yt - xt * ys) / F - 1));
        }
      EXPECT_LT(worst, 1e-5) << c.name << "/" << map_name(m);
    }
  }
}

// The maps move continuously: across t = 1/2, across the switch, and as beta crosses the
// configuration boundaries beta = alpha and beta = 0.
TEST(Maps, ContinuousAcrossSwitchesAndConfigurations) {
  auto dist = [](const CapGeometry& g1, PlanePoint p, const CapGeometry& g2, PlanePoint q) {
    return std::hypot((g1.xe + p.dx) - (g2.xe + q.dx), p.y - q.y);
  };
  for (const CapCase& c : cap_cases()) {
    const CapGeometry g = make_cap_geometry(c.alpha, c.beta);
    const double size = g.ay; // region scale
    for (Map m : kPlaneMaps) {
      auto map = [&](const CapGeometry& gg, double s, double t) {
        return m == Map::parallel ? parallel_map(gg, s, t) : radial_map(gg, s, t);
      };
      for (double s : {0.0, 0.3, 0.7, 1.0}) {
        EXPECT_LT(dist(g, map(g, s, 0.5 - 1e-12), g, map(g, s, 0.5 + 1e-12)), 1e-9 * size)
            << c.name;
        if (g.config == Configuration::ellipse_lune && g.half_ellipse > 0) {
          // Both formulas at the switch area give the same point.
          int it = 0;
          const PlanePoint p = m == Map::parallel
                                   ? detail::parallel_lower_band(g, s, g.parallel_switch, &it)
                                   : detail::radial_circle_sector(g, s, g.radial_switch, &it);
          // 1 - u at the switch without cancellation: F/2 - switch = (ax ay / 2)(v - sin v),
          // v = pi - 2 asin(yl/ay) = 2 asin(sqrt(ay^2 - yl^2) / ay)
          const double v = 2 * std::asin(std::sqrt(g.ay2_minus_yl2) / g.ay);
          const double u_comp = g.ax * g.ay * detail::x_minus_sin(v) / g.projected_solid_angle;
          const PlanePoint q =
              m == Map::parallel
                  ? detail::parallel_ellipse_band(g, s, g.parallel_switch, u_comp, &it)
                  : detail::radial_ellipse_sector(g, s, g.radial_switch_angle);
          // tolerance: 1e-9 of the region, or 1e-12 of the map's slope in t there (a thin
          // ellipse makes the map steep: a t-ulp then moves the point by more than 1e-9)
          const double t = 0.5 + (m == Map::parallel ? g.parallel_switch : g.radial_switch) /
                                     g.projected_solid_angle;
          const double slope = dist(g, map(g, s, t + 1e-7), g, map(g, s, t - 1e-7)) / 2e-7;
          EXPECT_LT(dist(g, p, g, q), 1e-9 * size + 1e-12 * slope)
              << c.name << "/" << map_name(m) << " s=" << s;
        }
      }
    }
  }
  for (double alpha : {0.00465, 0.5, 1.4}) {
    for (double b0 : {alpha, 0.0}) {
      const double d = 1e-12 * alpha;
      const CapGeometry lo = make_cap_geometry(alpha, b0 - d),
                        hi = make_cap_geometry(alpha, b0 + d);
      for (Map m : kPlaneMaps)
        for (double s : {0.1, 0.5, 0.9})
          for (double t : {0.05, 0.3, 0.6, 0.95}) {
            const PlanePoint p = m == Map::parallel ? parallel_map(lo, s, t) : radial_map(lo, s, t);
            const PlanePoint q = m == Map::parallel ? parallel_map(hi, s, t) : radial_map(hi, s, t);
            EXPECT_LT(dist(lo, p, hi, q), 1e-5 * std::sin(alpha))
                << "alpha=" << alpha << " beta=" << b0 << " " << map_name(m) << " s=" << s
                << " t=" << t;
          }
    }
  }
}

// alpha in {1e-6, sun, 0.5, pi/2 - 1e-6, pi/2}, beta at and next to -alpha, 0, alpha,
// pi/2: never NaN or inf, never outside, never below the horizon.
TYPED_TEST(Maps, EdgeSweep) {
  using T = TypeParam;
  int checked = 0;
  for (double a : {1e-6, 0.00465, 0.5, kHalfPi - 1e-6, kHalfPi}) {
    const T at = T(a);
    std::vector<T> betas;
    for (double b0 : {-a, 0.0, a, kHalfPi}) {
      const T bt = T(std::fmin(b0, kHalfPi));
      betas.insert(betas.end(), {bt, std::nextafter(bt, T(-2)), std::nextafter(bt, T(2))});
    }
    for (T b : betas) {
      const auto cap = ProjectedCap<T>::local(at, b);
      if (!cap.valid()) continue; // nextafter(pi/2) beyond the accepted range
      for (Map m : kAllMaps)
        for (double s : {0.0, 0.5, 1 - 0x1p-24, 1.0})
          for (double t : {0.0, 0.5, 1 - 0x1p-24, 1.0}) {
            const DirectionSample<T> ds = cap.sample(m, {T(s), T(t)});
            ++checked;
            ASSERT_TRUE(std::isfinite(ds.local.x) && std::isfinite(ds.local.y) &&
                        std::isfinite(ds.local.z) && std::isfinite(ds.pdf))
                << "alpha=" << a << " beta=" << b << " " << map_name(m) << " s=" << s << " t=" << t;
            if (cap.empty()) continue;
            if (m != Map::cone) {
              ASSERT_GE(ds.local.z, T(0));
            }
            ASSERT_LE(double(cap_excess(cap.geometry().beta(), cap.geometry().alpha(), ds.local)),
                      cap_tolerance<T>(cap.geometry().alpha(), cap.geometry().beta()))
                << "alpha=" << a << " beta=" << b << " " << map_name(m) << " s=" << s << " t=" << t;
          }
    }
  }
  EXPECT_GT(checked, 1000);
}

// The one-dimensional inversions converge in a bounded number of steps (safeguarded Newton
// from a shape-aware guess); measured maxima over a dense sweep are below these bounds.
TEST(Maps, InversionIterationsAreBounded) {
  int worst_par = 0, worst_rad = 0;
  nusselt::Pcg32 rng(3);
  for (int k = 0; k < 4000; ++k) {
    const double alpha = k % 4 == 0 ? 0.00465 : 0.001 + 1.569 * rng.next_double();
    const double beta = -alpha + (kHalfPi + alpha) * std::pow(rng.next_double(), 2);
    const CapGeometry g = make_cap_geometry(alpha, beta);
    for (int i = 0; i < 16; ++i) {
      const double s = rng.next_double(), t = rng.next_double();
      int it = 0;
      parallel_map(g, s, t, &it);
      worst_par = std::max(worst_par, it);
      radial_map(g, s, t, &it);
      worst_rad = std::max(worst_rad, it);
    }
  }
  std::printf("max inversion steps: parallel %d, radial %d\n", worst_par, worst_rad);
  // measured 6 and 5 (7 and 7 before the cusp-aware guess and the residual stop)
  EXPECT_LE(worst_par, 12);
  EXPECT_LE(worst_rad, 12);
}

// The most and the mean Newton steps of both maps' inversions over a grid of caps of one
// configuration (alpha, beta = ratio alpha), heights t and chord positions s = 0, 1/2, those
// samples only for which keep(g, t) holds.
struct InversionSteps {
  int worst_par = 0, worst_rad = 0, samples = 0;
  double mean_par = 0, mean_rad = 0;
};

template <class Keep>
InversionSteps inversion_steps(Configuration config, std::initializer_list<double> alphas,
                               std::initializer_list<double> ratios, const std::vector<double>& ts,
                               Keep keep) {
  InversionSteps r;
  for (double alpha : alphas)
    for (double ratio : ratios) {
      const CapGeometry g = make_cap_geometry(alpha, alpha * ratio);
      EXPECT_EQ(g.config, config) << alpha << " " << ratio;
      for (double t : ts)
        for (double s : {0.0, 0.5}) {
          if (!keep(g, t)) continue;
          int it = 0;
          parallel_map(g, s, t, &it);
          r.worst_par = std::max(r.worst_par, it);
          r.mean_par += it;
          radial_map(g, s, t, &it);
          r.worst_rad = std::max(r.worst_rad, it);
          r.mean_rad += it;
          ++r.samples;
        }
    }
  r.mean_par /= r.samples;
  r.mean_rad /= r.samples;
  return r;
}

InversionSteps lune_inversion_steps(std::initializer_list<double> alphas,
                                    std::initializer_list<double> ratios,
                                    const std::vector<double>& ts) {
  return inversion_steps(Configuration::lune, alphas, ratios, ts,
                         [](const CapGeometry&, double) { return true; });
}

std::vector<double> uniform_ts() {
  std::vector<double> ts;
  for (int k = 1; k < 64; ++k) ts.push_back(k / 64.0);
  return ts;
}

// Over the whole lune (t on a uniform grid, no end points), the inversions' mean steps:
// above the middle of the area the height guess follows the lune's shape between the
// triangle's and the cusp's laws (lune_shape_distance), close enough for the fourth-order
// step that the second step's prediction ends the solve. With the two laws alone, 2.34
// (parallel) and 2.41 (radial: its guess is the ray through the parallel map's chord), most
// samples above the middle taking a third step. Measured 2.03 and 2.17 (the bench's dense
// sweep, which has the ends, 1.92 and 1.94: docs/performance.md, round 12).
TEST(Maps, LuneInversionsTakeAboutTwoStepsOnAverage) {
  const InversionSteps r =
      lune_inversion_steps({0.00465, 0.05, 0.2, 0.4, 0.62, 0.86, 1.08, 1.23, 1.35, 1.5},
                           {-0.95, -0.8, -0.65, -0.5, -0.35, -0.2, -0.05}, uniform_ts());
  std::printf("steps over the lune: parallel mean %.3f (max %d), radial mean %.3f (max %d)\n",
              r.mean_par, r.worst_par, r.mean_rad, r.worst_rad);
  EXPECT_LE(r.mean_par, 2.1);
  EXPECT_LE(r.mean_rad, 2.25);
  EXPECT_LE(r.worst_par, 4);
  EXPECT_LE(r.worst_rad, 6);
}

// The parallel map's ellipse+lune below the tangency height (the lower band): its guess is
// the root of the cubic Hermite model of the band's area, exact at both ends with the
// chord's width there (lower_band_guess). From the linear guess (a constant width), 2.76
// steps on average on this grid, max 5; measured 2.12, max 3.
TEST(Maps, LowerBandInversionTakesAboutTwoStepsOnAverage) {
  const InversionSteps r = inversion_steps(
      Configuration::ellipse_lune, {0.00465, 0.05, 0.2, 0.4, 0.62, 0.86, 1.08, 1.23, 1.35, 1.5},
      {0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95}, uniform_ts(), [](const CapGeometry& g, double t) {
        return std::fabs(2 * t - 1) * g.projected_solid_angle / 2 <= g.parallel_switch;
      });
  std::printf("lower band: %d samples, mean %.3f steps, max %d\n", r.samples, r.mean_par,
              r.worst_par);
  EXPECT_GT(r.samples, 5000);
  EXPECT_LE(r.mean_par, 2.25);
  EXPECT_LE(r.worst_par, 4);
}

// Near a lune's cusp (t -> 1 and its mirror t -> 0) the sweep area flattens (f' -> 0) and
// its rounding exceeds what f' can resolve: the guess follows the cusp's law (z^3, not the
// triangle's z^2: lune_height_guess) and the solve stops where f's noise drives the steps
// out of the bracket (solve_increasing_curved). Before both, these sweeps took up to 53
// evaluations (t within an ulp of 1 in double) and 27 (t = 1 - 2^-24).
TEST(Maps, LuneInversionsNearTheCuspAreShort) {
  std::vector<double> ts;
  for (double e = 0x1p-53; e < 1e-2; e *= 3.1) ts.insert(ts.end(), {1 - e, e});
  const InversionSteps r =
      lune_inversion_steps({0.00465, 0.05, 0.3, 0.62, 0.86, 1.08, 1.23, 1.35, 1.5},
                           {-0.999, -0.95, -0.8, -0.5, -0.2, -0.01}, ts);
  std::printf("steps near the cusp: parallel max %d (mean %.2f), radial max %d\n", r.worst_par,
              r.mean_par, r.worst_rad);
  EXPECT_LE(r.worst_par, 12);
  EXPECT_LE(r.worst_rad, 12);
}

// Near t = 1/2 the target area is tiny and the root lies next to the lune's horizontal ray,
// which the radial lune names x = -pi/2 where its cusp is nearer the vertical: the doubles
// there are 2.2e-16 apart, the root lies within rounding of the bracket's end and every
// Newton step overshoots it. False position (the bracket's ends have known residuals) ends
// the solve there; bisection took 20 evaluations to close the bracket (t = 1/2 + 2^-53).
TEST(Maps, LuneInversionsNextToTheHorizontalRayAreShort) {
  std::vector<double> ts;
  for (double e = 0x1p-53; e < 1e-2; e *= 3.1) ts.insert(ts.end(), {0.5 + e, 0.5 - e / 2});
  const InversionSteps r =
      lune_inversion_steps({0.00465, 0.05, 0.3, 0.62, 0.86, 0.94, 1.08, 1.23, 1.35, 1.5},
                           {-0.999, -0.95, -0.877, -0.8, -0.5, -0.2, -0.01}, ts);
  std::printf("steps next to the horizontal ray: parallel max %d, radial max %d\n", r.worst_par,
              r.worst_rad);
  EXPECT_LE(r.worst_par, 12);
  EXPECT_LE(r.worst_rad, 12);
}

TEST(Maps, InsideTheSphereIsCosineWeightedHemisphere) {
  const auto cap = ProjectedCap<double>::sphere({0, 0, 0}, 2.0, {0.5, 0, 0}, {0, 0, 1});
  ASSERT_EQ(cap.configuration(), Configuration::inside);
  EXPECT_DOUBLE_EQ(cap.projected_solid_angle(), kPi);
  EXPECT_DOUBLE_EQ(cap.solid_angle(), 4 * kPi);
  for (Map m : kProjectedMaps) {
    const auto ds = cap.sample(m, {0.3, 0.8});
    EXPECT_GE(ds.direction.z, 0.0);
    EXPECT_NEAR(ds.pdf, ds.direction.z / kPi, 1e-15);
  }
  EXPECT_NEAR(cap.sample(Map::cone, {0.3, 0.8}).pdf, 1 / (4 * kPi), 1e-15);
}

TEST(Maps, EmptyCapReturnsTheNormalWithZeroPdf) {
  const auto cap = ProjectedCap<float>::local(0.2f, -0.5f);
  const auto ds = cap.sample(Map::radial, {0.5f, 0.5f});
  EXPECT_EQ(ds.pdf, 0.0f);
  EXPECT_EQ(ds.direction.z, 1.0f);
}

} // namespace

namespace {

// Inputs found by `nusselt selftest` and the fuzzers: each once gave NaN, inf, a negative
// pdf, a direction outside the cap or pdf(direction) = 0 for a sampled direction.
TEST(MapsRegression, AdversarialInputs) {
  struct D {
    double alpha, beta;
    Map map;
    double s, t;
  };
  const D cases[] = {
      {0x1.5798eap-27, -1e-30, Map::parallel, 0.5, 0.5},
      {0x1.19799812dea0fp-40, -0x1.ff90991d18f05p-42, Map::radial, 0.5, 0.5},
      {0x1.19799812dea0fp-40, -0x1.ff90991d18f05p-42, Map::parallel, 0.5, 0.5},
      {0x1.30be0ded288ccp-8, 0x1.49f31c68da367p+0, Map::parallel, 0x1.fffffffffffffp-1,
       0x1.fffffffffffffp-1},
      {0x1.0c6f7a0b5ed8bp-20, 0x1.0c6f7a38680fcp-20, Map::radial, 1.0, 0.5},
      {0x1.a36e2eb1c432bp-14, -0x1.354147eae47e1p-17, Map::parallel, 0.5, 0x1.fffffffffffffp-1},
      {0x1p-1074, 0.0, Map::parallel, 0.5, 0.5},
  };
  for (const D& d : cases) {
    const auto cap = ProjectedCap<double>::local(d.alpha, d.beta);
    const auto s = cap.sample(d.map, {d.s, d.t});
    ASSERT_TRUE(std::isfinite(s.pdf) && s.pdf >= 0 && is_finite(s.direction))
        << d.alpha << " " << d.beta;
    if (cap.empty()) continue;
    EXPECT_LE(double(cap_excess(cap.geometry().beta(), cap.geometry().alpha(), s.local)),
              cap_tolerance<double>(cap.geometry().alpha(), cap.geometry().beta()));
    if (s.local.z > 0) {
      EXPECT_NEAR(cap.pdf(d.map, s.direction), s.pdf, 1e-12 * s.pdf);
    }
  }
  // float: tiny caps whose F is not representable are empty, never inf/NaN
  const auto tiny = ProjectedCap<float>::local(1e-30f, 0.5f);
  EXPECT_TRUE(tiny.empty());
  EXPECT_EQ(tiny.sample(Map::cone, {0.5f, 0.5f}).pdf, 0.0f);
  const auto rim = ProjectedCap<float>::local(0x1.197994p-40f, 1e-3f);
  const auto rs = rim.sample(Map::parallel, {0.5f, 0.5f});
  EXPECT_EQ(rim.pdf(Map::parallel, rs.direction), rs.pdf);
  // the inside policy at the poles of the disk: finite, unit, on the horizon
  const auto in = ProjectedCap<double>::sphere({0, 0, 0.5}, 1.0, {0, 0, 0}, {0, 0, 1});
  for (double t : {0.0, 1.0, 1e-300, 1 - 1e-16}) {
    const auto s = in.sample(Map::parallel, {0.5, t});
    EXPECT_TRUE(std::isfinite(s.pdf) && is_finite(s.direction));
    EXPECT_NEAR(length(s.direction), 1.0, 1e-15);
  }
  // normals of tiny triangles: normalised without underflow
  const auto w = ProjectedCap<double>::distant({0, 0, 1}, 0.1, {1e-200, 0, 1e-200});
  ASSERT_TRUE(w.valid());
  EXPECT_NEAR(length(w.frame().z), 1.0, 1e-15);
}

// Map::hybrid is the radial map on caps with the ellipse's centre in the region and the
// parallel map on lunes, bit for bit: samples, iteration counts, inverses and pdfs, through
// ProjectedCap (set up for the hybrid map: the lune's radial fields left out) and the plane
// maps; every configuration, sun-sized and near-hemisphere caps, the inside of a sphere.
template <class T>
void expect_hybrid_is_its_parts(const ProjectedCap<T>& cap, const char* what) {
  const Configuration c = cap.configuration();
  const Map part = c == Configuration::lune ? Map::parallel : Map::radial;
  for (Map m : {Map::cone, Map::parallel, Map::radial}) ASSERT_EQ(cap.sampling_map(m), m);
  if (cap.empty()) return;
  ASSERT_EQ(cap.sampling_map(Map::hybrid), part) << what;
  EXPECT_EQ(cap.geometry().radial_left_out, c == Configuration::lune) << what;
  nusselt::Pcg32 rng(23);
  for (const Vec2<double>& e : edge_grid()) {
    const Vec2<T> u = rng.next_u32() % 2 ? Vec2<T>{T(e.x), T(e.y)}
                                         : Vec2<T>{T(rng.next_double()), T(rng.next_double())};
    int ih = -1, ip = -1;
    const DirectionSample<T> h = cap.sample(Map::hybrid, u, &ih), p = cap.sample(part, u, &ip);
    ASSERT_TRUE(same_bits(h.direction, p.direction) && same_bits(h.local, p.local) &&
                same_bits(h.pdf, p.pdf) && ih == ip)
        << what << " " << configuration_name(c) << " u=(" << u.x << ", " << u.y << ")";
    ASSERT_TRUE(same_bits(cap.invert(Map::hybrid, h.direction), cap.invert(part, h.direction)))
        << what;
    ASSERT_TRUE(same_bits(cap.pdf(Map::hybrid, h.direction), cap.pdf(part, h.direction)));
    if (sizeof(T) == 8) {
      const CapGeometry& g = cap.geometry();
      const PlanePoint a = hybrid_map(g, double(u.x), double(u.y));
      const PlanePoint b = part == Map::parallel ? parallel_map(g, double(u.x), double(u.y))
                                                 : radial_map(g, double(u.x), double(u.y));
      ASSERT_TRUE(same_bits(a.dx, b.dx) && same_bits(a.y, b.y) && same_bits(a.z2, b.z2));
      const PlanePoint q = direction_to_plane(g, vec_cast<double>(h.local));
      ASSERT_TRUE(same_bits(hybrid_map_inverse(g, q), part == Map::parallel
                                                          ? parallel_map_inverse(g, q)
                                                          : radial_map_inverse(g, q)));
    }
  }
}

TYPED_TEST(Maps, HybridIsRadialOrParallelBitForBit) {
  using T = TypeParam;
  int lunes = 0, others = 0;
  for (const CapCase& c : cap_cases()) {
    const auto cap = ProjectedCap<T>::local(T(c.alpha), T(c.beta), Map::hybrid);
    expect_hybrid_is_its_parts(cap, c.name);
    (cap.configuration() == Configuration::lune ? lunes : others) += 1;
  }
  nusselt::Pcg32 rng(41);
  for (int i = 0; i < 64; ++i) {
    const double alpha = i % 4 == 0 ? 0.00465 : 0.01 + 1.55 * rng.next_double();
    const double beta = -alpha + (kHalfPi + alpha) * rng.next_double();
    const Vec3<T> n{T(0), T(0.6), T(0.8)}, p{T(1), T(-2), T(0.5)};
    const Vec3<double> t1 = detail::any_orthonormal(vec_cast<double>(n));
    const Vec3<double> dir = std::cos(beta) * t1 + std::sin(beta) * vec_cast<double>(n);
    const double d = 2 / std::sin(alpha);
    const auto sphere = ProjectedCap<T>::sphere(vec_cast<T>(vec_cast<double>(p) + d * dir), T(2), p,
                                                n, Map::hybrid);
    const auto sun = ProjectedCap<T>::distant(vec_cast<T>(dir), T(alpha), n, Map::hybrid);
    expect_hybrid_is_its_parts(sphere, "sphere");
    expect_hybrid_is_its_parts(sun, "sun");
    (sphere.configuration() == Configuration::lune ? lunes : others) += 1;
  }
  const auto inside = ProjectedCap<T>::sphere({0, 0, 0}, T(1), {T(0.2), 0, 0}, {0, 0, 1});
  ASSERT_EQ(inside.configuration(), Configuration::inside);
  expect_hybrid_is_its_parts(inside, "inside");
  EXPECT_GT(lunes, 10);
  EXPECT_GT(others, 10);
}

// Every plane point lifts onto the unit sphere before the final normalisation: the
// squared length x^2 + y^2 + z^2 of what the maps compute is 1 to a few ulps. The
// direction's normalisation relies on it (detail::near_unit_inverse_length: within 2^-30),
// and a point off the sphere is a wrong point, not a rounding to hide: the radial lune of a
// thin ellipse whose ax underflowed to 0 put its cusp ray's points at the ellipse centre
// with z = 0 (off by 2^-16), which the old normalisation turned into a horizon direction.
TEST(Maps, PlanePointsLieOnTheUnitSphere) {
  std::vector<CapCase> cases = cap_cases();
  const double tiny = 0x0.0000000000001p-1022; // beta's whose ellipse width underflows
  for (double a : {0.3, 0x1.30be0ded288ccp-8, 0x1.fffffffffffffp-2, 1.5})
    for (double b : {tiny, -tiny, 0.0, -0.0, 1e-300, -1e-300}) cases.push_back({"thin", a, b});
  double worst = 0;
  for (const CapCase& c : cases) {
    Status st;
    const CapGeometry g = make_cap_geometry(c.alpha, c.beta, &st);
    ASSERT_EQ(st, Status::ok) << c.name;
    for (Map m : kPlaneMaps) {
      for (const Vec2<double>& u : edge_grid()) {
        int it = 0;
        const PlanePoint p =
            m == Map::radial ? radial_map(g, u.x, u.y, &it) : parallel_map(g, u.x, u.y, &it);
        const double x = g.xe + p.dx, l2 = x * x + p.y * p.y + std::fmax(0.0, p.z2);
        const double off = std::fabs(l2 - 1) / eps<double>();
        worst = std::fmax(worst, off);
        ASSERT_LE(off, 16) << case_label(c, m, "double") << " beta=" << c.beta << " u=(" << u.x
                           << ", " << u.y << ") point (" << x << ", " << p.y << ", " << p.z2 << ")";
      }
    }
  }
  std::printf("[ measured ] |x^2 + y^2 + z^2 - 1| <= %.2f ulps\n", worst);
}

// Inverse cases found by `nusselt selftest`: near cusps, on thin ellipses (|beta| ~ 1e-30,
// even denormal) and on a zero-width chord, u is not determined by the direction, or a
// rounded direction lies just outside the region; the inverse must still return a
// preimage: sample(invert(w)) = w to the precision of T. Before the fixes these came back
// 1e-9 (double) to 0.6 (a whole chord) away.
template <class T>
void expect_inverse_is_a_preimage(T alpha, T beta, Map map, T s, T t) {
  const auto cap = ProjectedCap<T>::local(alpha, beta);
  ASSERT_FALSE(cap.empty());
  const auto w = cap.sample(map, {s, t});
  const Vec2<T> v = cap.invert(map, w.direction);
  // the backward error in the double twin (the float API rounds the same arithmetic),
  // the criterion of `nusselt selftest`
  const auto twin = ProjectedCap<double>::local(alpha, beta);
  const auto b = selftest::inverse_backward_error(twin, map, vec_cast<double>(w.direction),
                                                  std::numeric_limits<T>::epsilon());
  EXPECT_LE(b.error, b.tolerance) << map_name(map) << " alpha=" << alpha << " beta=" << beta
                                  << " u=(" << s << ", " << t << ") v=(" << v.x << ", " << v.y
                                  << ")";
  // and in absolute terms: before the fixes these were 1e-9 (double) to 0.64
  EXPECT_LT(b.error, sizeof(T) == 4 ? 1e-7 : 1e-10) << map_name(map) << " alpha=" << alpha;
}

// Found by fuzz_core (round 11): a sphere 6e257 across seen from 2.4e-5 of its radius, its
// centre 2e-161 below the horizon. The cusp's offset from the ellipse centre, dx_l =
// cos(a) sin^2(b) / cos(b), underflows to the smallest subnormal, and the sweeps to the cusp
// (which divide it by ax) took it for a number: the parallel map's t came back 4.4e-9 off
// (at t = 7e-9) and the radial map's ray was 45 degrees off after 100 steps. Those sweeps now
// need a normal dx_l (sweep_to_cusp_loses_less), and this lune is solved from the bottom,
// where L - A(y) keeps ~30 ulps of L near the cusp: the round trip of t is absolute, to a few
// ulps of 1/2 (measured 5e-18 to 8e-17 at the t below on the round-11 core, 6e-17 on round
// 12's, whose height guess starts the solve elsewhere; 1e-20 at the fuzzer's own t was that
// solve's luck).
TEST(MapsRegression, SweepToTheCuspNeedsANormalTangencyOffset) {
  const Vec3<double> c{4.739229312711658e-303, 8.622156957723823e-308, 1.9843586351458787e-176};
  const Vec3<double> p{6.444099150936363e+257, 2.49247129141e-312, 8.587390178735494e-308};
  const Vec3<double> n{1.3949525426242146e+97, 2.889633997093773e+214, 6.444099150936363e+257};
  for (Map m : {Map::parallel, Map::radial}) {
    const auto cap = ProjectedCap<double>::sphere(c, 6.443947341523311e+257, p, n, m);
    ASSERT_EQ(cap.configuration(), Configuration::lune);
    EXPECT_LT(cap.geometry().dxl, 1e-300); // the subnormal offset this input produces
    for (double t : {7.041531802087774e-09, 1e-8, 3e-8, 1e-7, 1e-6, 1e-4}) {
      int it = 0;
      const DirectionSample<double> d = cap.sample(m, {0.5, t}, &it);
      const Vec2<double> v = cap.invert(m, d.direction);
      EXPECT_NEAR(v.y, t, 1e-15) << map_name(m) << " t=" << t;
      EXPECT_LE(it, 12) << map_name(m) << " t=" << t;
    }
  }
}

TEST(MapsRegression, InverseReturnsAPreimage) {
  const double one_minus = 0x1.fffffep-1;
  expect_inverse_is_a_preimage<double>(0x1.ffffffffffffep-1, -0x1.4484bfeebc2ap-100, Map::radial,
                                       0.5, 0);
  expect_inverse_is_a_preimage<double>(0x1.fffffffffffffp-1, 0x0.0000000000001p-1022, Map::radial,
                                       0.5, 0);
  expect_inverse_is_a_preimage<double>(0x1.0000000000001p-1, -0x1.4484bfeebc2ap-100, Map::radial,
                                       0.5, 0);
  expect_inverse_is_a_preimage<double>(0.3, -0x0.0000000000001p-1022, Map::radial, 0.5, 0.3);
  expect_inverse_is_a_preimage<double>(0.3, -0x0.0000000000001p-1022, Map::radial, 0.5, 0);
  expect_inverse_is_a_preimage<double>(0.3, 0x0.0000000000001p-1022, Map::radial, 0.5, 0);
  expect_inverse_is_a_preimage<double>(0x1.999999999999cp-4, 0x1.921fa47d4b30dp+0, Map::radial, 1,
                                       0x1.8000dcf690a4ep-1);
  expect_inverse_is_a_preimage<float>(1.0f, 0x1.921fa4p+0f, Map::radial, 1.0f, 0x1.80025p-1f);
  expect_inverse_is_a_preimage<double>(0x1.921fb54441b8p+0, 0x1.921fb54441b7ep+0, Map::parallel, 0,
                                       0x1.7bb7dc842p-17);
  expect_inverse_is_a_preimage<double>(0x1.91de2c0cf70aep+0, -0x1.8dd963ee1d883p+0, Map::parallel,
                                       one_minus, one_minus);
  expect_inverse_is_a_preimage<double>(0x1.ffffffffffffep-2, 0x1.0c6f7a0b5ed8dp-20, Map::parallel,
                                       0.5, 0);
  expect_inverse_is_a_preimage<float>(0x1.78861cp+0f, -0x1.041b04p-1f, Map::parallel,
                                      0x1.fffffep-1f, 0x1.fffffep-1f);
  expect_inverse_is_a_preimage<float>(0x1.47ae14p-7f, -0x1.197998p-40f, Map::radial, 0x1.0110f8p-3f,
                                      0x1p-24f);
  expect_inverse_is_a_preimage<float>(0x1.a36e32p-14f, 0x1p-149f, Map::radial, 0.5f, 0.0f);
}

} // namespace
