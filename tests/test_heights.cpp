// The height z^2 = 1 - x^2 - y^2 of both maps' whole-ellipse points (radial_map.h,
// radial_whole_ellipse; parallel_map.h, parallel_whole_ellipse; docs/math.md §5-6) against
// 113-bit arithmetic: near the horizon and the
// rim of a sun-sized cap z^2 is ~1e-12 while x^2 + y^2 ~ 1, so double would keep nothing of
// it and long double (64 bits) about 1e-7; __float128 keeps ~1e-22 relative.
#include <gtest/gtest.h>

#if defined(NUSSELT_TEST_QUADMATH)
#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <nusselt/nusselt.h>

namespace {

using namespace nusselt;
using q = __float128;

// Relative error of a double against the quad reference, in ulps of the reference, less the
// reference's own absolute error (1 - x^2 - y^2 in quad: ~1e-33).
double rel_ulps(double got, q ref) {
  const q err = fabsq(q(got) - ref) - q(1e-32);
  if (!(err > 0)) return 0;
  return ref == 0 ? 1e300 : double(err / fabsq(ref)) / 2.220446049250313e-16;
}

// The parallel map's band angle phi for t, as the map finds it (its sweep target and band
// solve), in 113 bits from the (sin, cos) pair it returns.
q parallel_band_angle(const CapGeometry& g, double t) {
  const detail::SweepTarget target = detail::sweep_target(g, t);
  int it = 0;
  const detail::BandAngle b = detail::band_angle(g, target.area, target.u_comp, &it);
  return atan2q(q(b.sin_phi), q(b.cos_phi));
}

// The radial map's whole-ellipse angle pi u as the map holds it (detail::sin_cos_pi): the
// kernel's argument x = pi w rounded, w the exactly reduced u, and the symmetries that
// take it back to pi u in 113 bits.
q radial_whole_angle(const CapGeometry& g, double t) {
  const detail::SweepTarget target = detail::sweep_target(g, t);
  const double v = std::min(target.u, target.u_comp), w = std::min(v, 0.5 - v);
  const q x = q(kPi * w), pi = 2 * acosq(q(0));
  const q pv = v > 0.25 ? pi / 2 - x : x; // pi min(u, 1 - u)
  return target.u_comp < target.u ? pi - pv : pv;
}

struct Worst {
  double z2 = 0, dx = 0, y = 0;
};

// A map's point for each (s, t) of a grid up to 2^-40 from the ends, against the exact
// point at the map's own angle, which ref(g, s, t, &dx, &y) gives in 113 bits: so the
// comparison measures the height formula and not the rounding of its argument.
template <class MapFn, class RefFn>
Worst check_points(double alpha, double beta, const MapFn& map, const RefFn& ref) {
  const CapGeometry g = make_cap_geometry(alpha, beta);
  EXPECT_EQ(g.config, Configuration::ellipse) << alpha << " " << beta;
  const q ca = cosq(alpha), cb = cosq(beta);
  std::vector<double> ss = {0, 0x1p-40, 1e-9, 0.25, 0.5, 0.9, 1 - 1e-9, 1 - 0x1p-40, 1};
  std::vector<double> ts = {0.5, 0.5 + 1e-12, 0.5 + 1e-6, 0.6, 0.75, 0.9, 1 - 1e-9, 1, 0.25, 0};
  Worst w;
  for (double s : ss)
    for (double t : ts) {
      const PlanePoint p = map(g, s, t);
      q dx, y;
      ref(g, s, t, &dx, &y);
      const q x = ca * cb + dx;
      const q z2 = 1 - x * x - y * y;
      w.z2 = std::max(w.z2, rel_ulps(p.z2, z2));
      if (fabsq(dx) > q(1e-300)) w.dx = std::max(w.dx, rel_ulps(p.dx, dx));
      if (fabsq(y) > q(1e-300)) w.y = std::max(w.y, rel_ulps(std::fabs(p.y), fabsq(y)));
    }
  return w;
}

// Fully visible caps on, near and above the horizon, from sun-sized to a hemisphere.
struct Case {
  double alpha, beta;
};
std::vector<Case> whole_ellipse_cases() {
  const double sun = 0.00465;
  return {
      {sun, sun},                      // sun touching the horizon
      {sun, std::nextafter(sun, 1.0)}, // one ulp above it
      {sun, sun + 1e-12},              // the rim 1e-12 rad above the horizon
      {sun, sun + 1e-6},               // ...
      {sun, 0.3},                      // sun well above
      {sun, kHalfPi},                  // sun at the zenith
      {1e-8, 1e-8},                    // tiny cap on the horizon
      {0.3, 0.3 + 1e-9},               // medium cap just above the horizon
      {0.3, 1.0},                      // medium cap
      {1.2, 1.2},                      // large cap on the horizon
      {1.5, kHalfPi},                  // near-hemisphere cap at the zenith
      {kHalfPi - 1e-9, kHalfPi},       // hemisphere less 1e-9
      {1.0, kHalfPi - 1e-12},          // cap a hair off the zenith
  };
}

// The radial map: the angle tp = pi |2t - 1| as radial_whole_angle, its point sqrt(s) (ax cos, ay
// sin).
TEST(Heights, WholeEllipseHeightIsExactUpToTheRimAndTheHorizon) {
  Worst all;
  for (const Case& c : whole_ellipse_cases()) {
    const q sa = sinq(c.alpha), sb = sinq(c.beta);
    const Worst w = check_points(
        c.alpha, c.beta,
        [](const CapGeometry& g, double s, double t) { return radial_map(g, s, t); },
        [&](const CapGeometry& g, double s, double t, q* dx, q* y) {
          const q tp = radial_whole_angle(g, t), rho = sqrtq(q(s));
          *dx = rho * sa * sb * cosq(tp), *y = rho * sa * sinq(tp);
        });
    SCOPED_TRACE(testing::Message() << "alpha " << c.alpha << " beta " << c.beta);
    // every term of z^2 is positive: a few roundings each (measured: z^2 <= 2.8 ulps, dx and
    // y <= 1.3; the sector formula of ellipse+lune gives <= 3.1 here, 1 - x^2 - y^2 1e27)
    all.z2 = std::max(all.z2, w.z2), all.dx = std::max(all.dx, w.dx), all.y = std::max(all.y, w.y);
    EXPECT_LE(w.z2, 6.0);
    EXPECT_LE(w.dx, 4.0);
    EXPECT_LE(w.y, 4.0);
  }
  std::printf("radial whole-ellipse point: z^2 %.2f, dx %.2f, y %.2f ulps\n", all.z2, all.dx,
              all.y);
}

// The parallel map (parallel_whole_ellipse): the band angle phi = atan2(sin phi, cos phi) of
// the (sin, cos) pair its solve found (whose 1.27 ulps test_band.cpp bounds), the point at
// chord position 2s - 1. The sum of squares measured 3.35 ulps on z^2 here; the product of
// the chord's gaps it replaced, 2.8e8 on the hemisphere less 1e-9.
TEST(Heights, ParallelWholeEllipseHeightIsExactUpToTheRimAndTheHorizon) {
  Worst all;
  for (const Case& c : whole_ellipse_cases()) {
    const q sa = sinq(c.alpha), sb = sinq(c.beta);
    const Worst w = check_points(
        c.alpha, c.beta,
        [](const CapGeometry& g, double s, double t) { return parallel_map(g, s, t); },
        [&](const CapGeometry& g, double s, double t, q* dx, q* y) {
          const q phi = parallel_band_angle(g, t);
          *dx = (2 * q(s) - 1) * sa * fabsq(sb) * cosq(phi), *y = sa * sinq(phi);
        });
    SCOPED_TRACE(testing::Message() << "alpha " << c.alpha << " beta " << c.beta);
    all.z2 = std::max(all.z2, w.z2), all.dx = std::max(all.dx, w.dx), all.y = std::max(all.y, w.y);
    EXPECT_LE(w.z2, 8.0);
    EXPECT_LE(w.dx, 4.0);
    EXPECT_LE(w.y, 4.0);
  }
  std::printf("parallel whole-ellipse point: z^2 %.2f, dx %.2f, y %.2f ulps\n", all.z2, all.dx,
              all.y);
}

// The parallel map's upper band of an ellipse+lune (parallel_ellipse_band: above the tangency
// height yl, the chord spans the whole ellipse). There z^2 vanishes at the tangency point
// (xl, yl), the inherent zero where the rim meets the horizon, and near it z^2 depends on the
// cap's angles with an unbounded gain: a relative error against the exact angles would
// measure that conditioning, not the formula. So the test is one of backward error: the
// height must be the exact height, at the map's own angle and chord position, of a cap whose
// alpha and beta lie within 4 ulps of the given ones (plus 4 ulps of z^2 for the final
// roundings). With z^2 = sin^2(a) 4 s (1 - s) cos^2(phi) + k^2 and
// k = cos(a) sin(b) - (2s - 1) sin(a) cos(b) cos(phi), the heights over that box of angles
// span [min t1 + min k^2, max t1 + max k^2] (min k^2 = 0 where k changes sign in the box).
// Measured: 0 ulps beyond the box; the product of the chord's gaps to the circle it replaced,
// 290 ulps beyond it for (0.3, 0.01) and 3.4e5 for (0.00465, 1e-5), just above yl at s = 1.
TEST(Heights, ParallelUpperBandHeightIsBackwardExact) {
  const double sun = 0.00465;
  const std::vector<Case> cases = {
      {0.3, 0.2},       {0.3, 0.01},
      {sun, 0.004},     {sun, 1e-5},
      {sun, 1e-7},      {1.2, 1.1},
      {1.5707, 1.5706}, {kHalfPi - 1e-9, kHalfPi - 2e-9},
      {1.0, 0.5},       {kHalfPi - 1e-9, 1e-3},
  };
  const q ulp = q(2.220446049250313e-16);
  double worst = 0;
  int points = 0;
  for (const Case& c : cases) {
    const CapGeometry g = make_cap_geometry(c.alpha, c.beta);
    ASSERT_EQ(g.config, Configuration::ellipse_lune) << c.alpha << " " << c.beta;
    // t over the band, and densely just above the switch (the tangency height)
    const double t_switch = 0.5 + g.parallel_switch / g.projected_solid_angle;
    std::vector<double> ts = {1, 1 - 1e-9, 1 - 1e-15};
    for (int k = 0; k < 200; ++k) ts.push_back(t_switch + (1 - t_switch) * k / 200.0);
    for (int k = 1; k <= 60; ++k) {
      ts.push_back(t_switch * (1 + k * 1e-13));
      ts.push_back(t_switch + (1 - t_switch) * k * 1e-6);
    }
    double case_worst = 0;
    for (double s : {0.0, 0x1p-40, 1e-9, 0.25, 0.5, 0.9, 1 - 1e-9, 1 - 0x1p-40, 1.0})
      for (double t : ts) {
        const double area = std::fabs(2 * t - 1) * (g.projected_solid_angle / 2);
        if (!(t <= 1) || !(area > g.parallel_switch)) continue;
        const q cp = cosq(parallel_band_angle(g, t)), w = 2 * q(s) - 1;
        q t1_lo = 1e300, t1_hi = -1, k_lo = 1e300, k_hi = -1e300, z2 = 0;
        for (int i = -1; i <= 1; ++i)
          for (int j = -1; j <= 1; ++j) {
            const q a = q(c.alpha) * (1 + 4 * i * ulp), be = q(c.beta) * (1 + 4 * j * ulp);
            const q t1 = sinq(a) * sinq(a) * 4 * q(s) * (1 - q(s)) * cp * cp;
            const q k = cosq(a) * sinq(be) - w * sinq(a) * cosq(be) * cp;
            if (i == 0 && j == 0) z2 = t1 + k * k;
            t1_lo = std::min(t1_lo, t1), t1_hi = std::max(t1_hi, t1);
            k_lo = std::min(k_lo, k), k_hi = std::max(k_hi, k);
          }
        const q k2_lo = k_lo > 0 ? k_lo * k_lo : k_hi < 0 ? k_hi * k_hi : q(0);
        const q lo = (t1_lo + k2_lo) * (1 - 4 * ulp);
        const q hi = (t1_hi + std::max(k_lo * k_lo, k_hi * k_hi)) * (1 + 4 * ulp);
        const PlanePoint p = parallel_map(g, s, t);
        const q got = q(p.z2);
        const q beyond = got < lo ? lo - got : got > hi ? got - hi : q(0);
        if (z2 > 0) case_worst = std::max(case_worst, double(beyond / z2 / ulp));
        ++points;
      }
    EXPECT_EQ(case_worst, 0.0) << "alpha " << c.alpha << " beta " << c.beta
                               << ": z^2 this many ulps outside the heights of nearby caps";
    worst = std::max(worst, case_worst);
  }
  EXPECT_GT(points, 20000);
  std::printf("parallel upper band: %d points, worst %.3g ulps outside the box\n", points, worst);
}

// The hemisphere seen from inside the sphere (unit disk about the normal): z^2 = 1 - s.
TEST(Heights, InsideTheSphereHeightIsOneMinusS) {
  const CapGeometry g = make_inside_geometry();
  for (double s : {0.0, 1e-9, 0.5, 1 - 1e-12, 1.0})
    for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
      const PlanePoint p = radial_map(g, s, t);
      EXPECT_LE(rel_ulps(p.z2, 1 - q(s)), 1.0) << s << " " << t;
    }
}

} // namespace
#else
TEST(Heights, WholeEllipseHeightIsExactUpToTheRimAndTheHorizon) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(Heights, ParallelWholeEllipseHeightIsExactUpToTheRimAndTheHorizon) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(Heights, ParallelUpperBandHeightIsBackwardExact) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
#endif
