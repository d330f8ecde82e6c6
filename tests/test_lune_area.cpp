// The lune's sweep area A(y) = ApC(y) - ApE(y) (cap_geometry.h, lune_sweep_area; docs/math.md
// §8) against 113-bit arithmetic. A(y) is the difference of two nearly equal areas for thin
// lunes; the core sums positive series or polynomials instead wherever it can (cap_geometry.h,
// lune_sweep), and each Newton step of both maps' lune inversions evaluates it.
#include <gtest/gtest.h>

#if defined(NUSSELT_TEST_QUADMATH)
#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <nusselt/nusselt.h>

namespace {

using namespace nusselt;
using q = __float128;

// G(u) = \int_0^u (1 - sqrt(1 - t^2)) dt: its series below 1/8 (terms ~ 64^-k), the closed
// form above (which loses at most ~9 of 113 bits there).
q circle_gap_area_q(q u) {
  if (u < q(0.125)) {
    q c = q(0.5), p = u * u * u, sum = 0, u2 = u * u; // C_1 = 1/2, p = u^(2k+1)
    for (int k = 1; k < 60; ++k) {
      sum += c * p / (2 * k + 1);
      c = c * (2 * k - 1) / (2 * k + 2);
      p *= u2;
    }
    return sum;
  }
  return u - (u * sqrtq(1 - u * u) + asinq(u)) / 2;
}

struct Lune {
  q area;         // A(y)
  q cancellation; // ApC(y) / A(y): the bits the reference's own difference loses
};

// A(y) for the exact angles: ApC(y) = eps y - G(y), ApE(y) = ax ay (asin v + v sqrt(1 - v^2)) / 2.
Lune lune_area_q(double alpha, double beta, double y) {
  const q sa = sinq(alpha), ca = cosq(alpha), sb = fabsq(sinq(beta));
  const q h_a = sinq(q(alpha) / 2), h_b = sinq(q(beta) / 2);
  const q eps = 2 * h_a * h_a + ca * 2 * h_b * h_b; // 1 - cos a cos b
  const q ax = sa * sb, ay = sa, v = std::min(q(1), q(y) / ay);
  const q apc = eps * q(y) - circle_gap_area_q(q(y));
  const q ape = ax * ay * (asinq(v) + v * sqrtq(1 - v * v)) / 2;
  return {apc - ape, apc / (apc - ape)};
}

TEST(LuneArea, SweepAreaIsExactOnBothSidesOfTheSeriesSwitch) {
  const double sun = 0.00465;
  // above pi/4 the series' polynomial below v = 1/2, the polynomial form below v = 1/sqrt(2)
  // elsewhere, up to alpha = 1.445 (cos^2(alpha) = 1/64), the series beyond
  const std::vector<double> alphas = {sun,  0.05, 0.4,  0.7, 0.785, 0.9, 1.0, 1.047,
                                      1.08, 1.16, 1.27, 1.3, 1.45,  1.5, 1.55};
  // beta / alpha: lunes (beta < 0) and ellipse+lune (beta > 0) from thick to thin
  const std::vector<double> ratios = {-0.999, -0.9, -0.5, -0.1, -1e-3, 1e-3, 0.3, 0.8, 0.99};
  // heights as fractions of yl (v = y / ay), up to the cusp where the Newton steps of both
  // maps' lune inversions end, and the switches below
  const std::vector<double> fractions = {1e-6, 0.01, 0.1,   0.3,    0.45,    0.5,      0.55, 0.7,
                                         0.9,  0.99, 0.999, 0.9999, 0.99999, 0.999999, 1.0};
  // lune_sweep's branches: v <= 1/2 and a^2 > 1/2: the series' polynomial; v <= 1/sqrt(2) and
  // cos^2(alpha) < 1/64: series; v <= 1/sqrt(2): polynomial; else the closed form (a^2 <= 3/4)
  // or the regrouping
  double worst_poly = 0, worst_series_poly = 0, worst_series = 0, worst_closed = 0,
         worst_regrouping = 0;
  int compared = 0;
  for (double a : alphas)
    for (double r : ratios) {
      const double b = a * r;
      const CapGeometry g = make_cap_geometry(a, b);
      ASSERT_TRUE(g.config == Configuration::lune || g.config == Configuration::ellipse_lune);
      std::vector<double> ys;
      for (double f : fractions) ys.push_back(f * g.yl);
      // the switches: v = 1/2 (series and closed form) and v = 1/sqrt(2) (polynomial)
      for (double sw : {0.5, 0.70710678118654752}) {
        ys.push_back(sw * g.ay);
        ys.push_back(std::nextafter(sw * g.ay, 0.0));
        ys.push_back(std::nextafter(sw * g.ay, 1.0));
      }
      if (0.6 * g.ay < g.yl) ys.push_back(0.6 * g.ay); // above 1/2, where it exists
      for (double y : ys) {
        if (!(y > 0) || y > g.yl) continue;
        const Lune ref = lune_area_q(a, b, y);
        if (!(ref.cancellation < q(0x1p40))) continue; // the reference keeps < 73 bits there
        const double got = detail::lune_sweep_area(g, y);
        const double ulps = double(fabsq(q(got) - ref.area) / ref.area) / 2.220446049250313e-16;
        SCOPED_TRACE(testing::Message() << "alpha " << a << " beta " << b << " y " << y);
        const double v = std::min(1.0, y / g.ay), a2 = g.ay * g.ay, w = v * v;
        if (v <= 0.5 && a2 > 0.5) {
          // the series' positive terms with h's polynomial coefficients (15 terms, divided
          // differences by Estrin's scheme): measured <= 3.97, the series 3.91 on these heights
          EXPECT_LE(ulps, 8.0);
          worst_series_poly = std::max(worst_series_poly, ulps);
        } else if (v > 0.5 && w <= 0.5 && g.cos2_alpha < 1.0 / 64) {
          // positive series: measured <= 4.0 (2.5 before the near-cusp heights)
          EXPECT_LE(ulps, 8.0);
          worst_series = std::max(worst_series, ulps);
        } else if (w <= 0.5) {
          // polynomial: the difference h(w) - a^2 h(a^2 w) keeps 1 - a^2 >= 1/64 of h: measured
          // <= 3.5 here, 6.5 on a denser sweep down to cos^2(alpha) = 1/64 (it replaced the
          // regrouping for a^2 > 3/4, whose O(v) terms cancel to O(v^5): 145 ulps near the cusp)
          EXPECT_LE(ulps, 8.0);
          worst_poly = std::max(worst_poly, ulps);
        } else if (g.cos2_alpha > 0.25) {
          // a^3 G(v) - G(y) in closed form, now only above v = 1/sqrt(2) (a^2 <= 3/4), cancels
          // by 40 / (18 v^2 (1 - a^2)) <= 18x at most (the v^3 terms): measured <= 22.4 ulps
          // (18.5 before the near-cusp heights; docs/numerics.md; 110 ulps when it also served
          // 1/2 < v <= 1/sqrt(2))
          EXPECT_LE(ulps, 32.0);
          worst_closed = std::max(worst_closed, ulps);
        } else {
          // the regrouping above v = 1/sqrt(2), a^2 > 3/4: its O(v) terms cancel to D's
          // O(v^5 / 40), up to ~100 ulps of D, a third of A at the cusp of a thin lune: measured
          // <= 26.3 here, 34.2 on a denser sweep
          EXPECT_LE(ulps, 40.0);
          worst_regrouping = std::max(worst_regrouping, ulps);
        }
        ++compared;
      }
    }
  EXPECT_GT(compared, 400);
  std::printf("lune sweep area: %d heights, worst %.2f ulps (polynomial), %.2f ulps (series' "
              "polynomial), %.2f ulps (series), %.2f ulps (closed form), %.2f ulps (regrouping)\n",
              compared, worst_poly, worst_series_poly, worst_series, worst_closed,
              worst_regrouping);
}

// The circular segment on a chord 2q (radial_map.h's lune sector area, every radial lune
// step): the series below q = 1/4 and the angle form above, against (phi - sin phi)/2 in 113
// bits (phi = 2 asin q). That difference cancels by 6 / phi^2 ~ 1.5 / q^2: from q = 1e-5 on
// the reference keeps more than 75 bits.
TEST(LuneArea, CircularSegmentIsExactOnBothSidesOfTheSeriesSwitch) {
  double worst_series = 0, worst_angle = 0;
  std::vector<double> qs;
  for (double e = 1e-5; e < 1; e *= 1.0137) qs.push_back(e);
  for (double x : {0.25, 1.0}) {
    double a = x, b = x;
    for (int k = 0; k < 32; ++k, a = std::nextafter(a, 0.0), b = std::nextafter(b, 2.0))
      for (double v : {a, b})
        if (v <= 1) qs.push_back(v);
  }
  for (double qd : qs) {
    const q phi = 2 * asinq(q(qd)), ref = (phi - sinq(phi)) / 2;
    const double got = detail::circular_segment_area(qd);
    const double ulps = double(fabsq(q(got) - ref) / ref) / 2.220446049250313e-16;
    SCOPED_TRACE(testing::Message() << "q " << qd);
    if (qd <= 0.25) {
      EXPECT_LE(ulps, 2.5); // measured 2.22 (the arcsine form it replaces: 4.65)
      worst_series = std::max(worst_series, ulps);
    } else {
      EXPECT_LE(ulps, 8.0); // measured 5.44
      worst_angle = std::max(worst_angle, ulps);
    }
  }
  std::printf("circular segment: %zu chords, worst %.2f ulps (q <= 1/4), %.2f ulps (q > 1/4)\n",
              qs.size(), worst_series, worst_angle);
}

// Gauss-Legendre quadrature in 113 bits (16 nodes, by Newton on P_16) of f over
// [end - delta, end] in 4 panels: the references of the two cusp tests below.
struct GaussLegendre {
  static constexpr int n = 16, panels = 4;
  q node[n], weight[n];
  GaussLegendre() {
    for (int i = 0; i < n; ++i) {
      q x = cosq(acosq(q(-1)) * (i + q(0.75)) / (n + q(0.5))), dp = 0;
      for (int it = 0; it < 100; ++it) {
        q p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const q p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const q dx = p1 / dp;
        x -= dx;
        if (fabsq(dx) < q(1e-32)) break;
      }
      node[i] = x, weight[i] = 2 / ((1 - x * x) * dp * dp);
    }
  }
  template <class F>
  q integral_to(const F& f, q end, q delta) const {
    q a = 0;
    const q w = delta / panels;
    for (int k = 0; k < panels; ++k)
      for (int i = 0; i < n; ++i) a += weight[i] * f(end - w * (k + (1 + node[i]) / 2));
    return a * w / 2;
  }
};

// The distance below `end` where the integral of f up to end is target (bisection).
template <class F>
q distance_to(const GaussLegendre& gl, const F& f, q end, q range, q target) {
  q lo = 0, hi = range;
  for (int it = 0; it < 64; ++it) {
    const q mid = (lo + hi) / 2;
    (gl.integral_to(f, end, mid) < target ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// The t of the cusp tests: 1 - e down to 1e-15, then its mirror t = e down to 1e-40, where
// the cusp's law is the root (kCuspLawExact); u_comp = 2 e, exactly in both.
std::vector<double> cusp_ts(double step) {
  std::vector<double> ts;
  for (double e = 1e-2; e > 1e-40; e /= step) ts.push_back(e < 1e-15 ? e : 1 - e);
  return ts;
}
double u_comp_of(double t) {
  return t < 0.5 ? 2 * t : 2 * (1 - t);
}

// The cusp tests' lunes (alpha, beta = ratio alpha): the core's geometry and the exact
// angles' quantities in 113 bits, for f(alpha, ratio, g, lune).
struct LuneQ {
  q sa, ca, sb, cb, ax, ay, xe, d, yl, dxl; // d = alpha - |beta|, sb = |sin beta|
};

template <class F>
void for_each_cusp_lune(const F& f) {
  for (double alpha : {0.00465, 0.05, 0.3, 0.62, 0.86, 1.08, 1.23, 1.35, 1.5})
    for (double ratio : {-0.999, -0.95, -0.8, -0.5, -0.2, -0.01}) {
      const double beta = alpha * ratio;
      const CapGeometry g = make_cap_geometry(alpha, beta);
      ASSERT_EQ(g.config, Configuration::lune);
      LuneQ l;
      l.sa = sinq(alpha), l.ca = cosq(alpha), l.sb = fabsq(sinq(beta)), l.cb = cosq(beta);
      l.ax = l.sa * l.sb, l.ay = l.sa, l.xe = l.ca * l.cb, l.d = q(alpha) - q(std::fabs(beta));
      l.yl = sqrtq(sinq(l.d) * (l.sa * l.cb + l.ca * l.sb)) / l.cb;
      l.dxl = l.ca * l.sb * l.sb / l.cb;
      f(alpha, ratio, g, l);
    }
}

// Near the cusp (t -> 1, and its mirror t -> 0) the parallel lune's height is exact, not
// only a root of the sweep area to that area's rounding: against the 113-bit root of
// u_comp L = the area still to sweep, L - A(y) for the exact angles, and below 1 - t =
// 1e-15 (t = e) a quadrature of the lune's width w(y) = sqrt(1 - y^2) - xe - ax sqrt(1 -
// y^2 / ay^2) over [y, yl] (w keeps ~60 of 113 bits at those distances; L the set-up's),
// in ulps of 1. The sweep from the bottom, L - A(y), keeps ~30 ulps of L there: before
// lune_sweep_to_cusp this test measured up to 2.2e9 ulps (579 of its 594 heights to 1e-14
// beyond the bound).
TEST(LuneArea, ParallelLuneHeightIsExactNearTheCusp) {
  const GaussLegendre gl;
  double worst = 0;
  for_each_cusp_lune([&](double alpha, double ratio, const CapGeometry& g, const LuneQ& l) {
    const q ax = l.ax, ay = l.ay, xe = l.xe, yl = l.yl;
    const q kappa = 2 * sinq(l.d / 2) * sinq(l.d / 2);
    // A(y) = kappa y - G(y) + ax ay G(y / ay), the area below y, for t = 1 - e
    const auto area = [&](q y) {
      return kappa * y - circle_gap_area_q(y) + ax * ay * circle_gap_area_q(y / ay);
    };
    const q L = area(yl);
    const auto width = [&](q y) {
      return sqrtq(1 - y * y) - xe - ax * sqrtq(1 - (y / ay) * (y / ay));
    };
    for (double t : cusp_ts(10)) {
      q sigma = 0;
      if (t > 0.5) { // L - A keeps ~80 of 113 bits down to 1 - t = 1e-14
        q lo = 0, hi = yl;
        for (int it = 0; it < 100; ++it) {
          const q mid = (lo + hi) / 2;
          (L - area(yl - mid) < u_comp_of(t) * L ? lo : hi) = mid;
        }
        sigma = (lo + hi) / 2;
      } else { // far below: the width's quadrature over a distance tiny against ay - yl
        sigma = distance_to(gl, width, yl, yl * 1e-3, u_comp_of(t) * q(g.half_lune));
      }
      const q y_ref = yl - sigma;
      const double err = double(fabsq(fabsq(q(parallel_map(g, 0.5, t).y)) - y_ref)) / 0x1p-52;
      worst = std::max(worst, err);
      // measured 27.7 (alpha 1.08, beta / alpha = -0.8, t = 1 - 1e-2), above 4 only for
      // alpha >= 1.08 and t - 1 >= -1e-2 or the thinnest lunes (-0.999): there both sweeps
      // lose digits (L - A(y) ~30 ulps of L, lune_sweep_to_cusp the ratio S_c / (S_e - S_c))
      EXPECT_LE(err, 40.0) << "alpha " << alpha << " beta/alpha " << ratio << " t " << t;
    }
  });
  std::printf("parallel lune near the cusp: worst %.2f ulps of 1\n", worst);
}

// The same near the radial lune's cusp ray: the ray's angle about the ellipse centre against
// the 113-bit root of u_comp L = the sector area still to sweep, a quadrature of the angular
// density (r_c^2 - r_e^2)/2 over [theta, phi_l], in ulps of 1. The sweep from the
// horizontal ray, L - A(theta), kept ~30 ulps of L: before lune_sector_to_cusp the angles
// down to 1 - t = 1e-14 were up to 2.3e9 ulps off (319 of 378 beyond 4).
TEST(LuneArea, RadialLuneRayIsExactNearTheCusp) {
  const GaussLegendre gl;
  double worst = 0;
  for_each_cusp_lune([&](double alpha, double ratio, const CapGeometry& g, const LuneQ& l) {
    const q ax = l.ax, ay = l.ay, xe = l.xe, yl = l.yl, dxl = l.dxl;
    const q phi_l = atan2q(yl, dxl);
    const auto density = [&](q th) {
      const q c = cosq(th), s = sinq(th);
      const q rc = sqrtq(1 - xe * xe * s * s) - xe * c;
      return (rc * rc - ax * ax * ay * ay / (ay * ay * c * c + ax * ax * s * s)) / 2;
    };
    for (double t : cusp_ts(1000)) {
      const q delta = distance_to(gl, density, phi_l, phi_l, u_comp_of(t) * q(g.half_lune));
      const PlanePoint p = radial_map(g, 0.5, t);
      const q theta = atan2q(fabsq(q(p.y)), q(p.dx));
      const double err = double(fabsq(theta - (phi_l - delta))) / 0x1p-52;
      worst = std::max(worst, err);
      // measured 42.6 (alpha 1.08, beta / alpha = -0.8, t = 1 - 1e-2; as the parallel map's
      // worst, where neither sweep keeps more); off this grid, 106 on the thinnest lunes
      // (-0.999) at t = 1e-37 (the cusp's law turned into an angle there)
      EXPECT_LE(err, 64.0) << "alpha " << alpha << " beta/alpha " << ratio << " t " << t;
    }
  });
  std::printf("radial lune near the cusp: worst %.2f ulps of 1\n", worst);
}

} // namespace
#else
TEST(LuneArea, SweepAreaIsExactOnBothSidesOfTheSeriesSwitch) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(LuneArea, CircularSegmentIsExactOnBothSidesOfTheSeriesSwitch) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(LuneArea, ParallelLuneHeightIsExactNearTheCusp) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(LuneArea, RadialLuneRayIsExactNearTheCusp) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
#endif
