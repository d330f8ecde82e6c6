// The parallel map's ellipse band equation 2 phi + sin 2 phi = c (parallel_map.h,
// solve_ellipse_band): its guesses are within the bounds that make one Halley step enough,
// and that step gives sin phi and cos phi to the rounding of the residual, against 113-bit
// roots, on both sides of the switch at phi = pi/4 and up to both ends of the band.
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

constexpr double kSwitch = kHalfPi + 1; // c at phi = pi/4

// The root in 113 bits: phi for c <= pi/2 + 1, else psi = pi/2 - phi from m = pi - c
// (2 psi - sin 2 psi keeps more than 60 bits for every psi of the grids below).
q band_root(double c, double m, bool top) {
  q x = top ? cbrtq(q(0.75) * m) : q(c) / 4;
  for (int i = 0; i < 80; ++i) {
    const q r = top ? 2 * x - sinq(2 * x) - m : 2 * x + sinq(2 * x) - c;
    const q d = top ? 2 - 2 * cosq(2 * x) : 2 + 2 * cosq(2 * x);
    x -= r / d;
  }
  return x;
}

// u = c / pi: uniform, geometric towards 0 and towards 1 (c -> pi), and around the switch.
std::vector<double> band_grid() {
  std::vector<double> us;
  for (int i = 1; i < 20000; ++i) us.push_back(i / 20000.0);
  for (int k = 1; k <= 52; ++k)
    for (double f : {1.0, 1.37, 1.81}) {
      us.push_back(std::ldexp(f, -k));
      us.push_back(1 - std::ldexp(f, -k - 1));
    }
  const double us_switch = kSwitch / kPi;
  for (int k = 3; k < 40; ++k) {
    us.push_back(us_switch * (1 + std::ldexp(1.0, -k)));
    us.push_back(us_switch * (1 - std::ldexp(1.0, -k)));
  }
  return us; // all in (0, 1)
}

double rel_ulps(double got, q ref) {
  return double(fabsq(q(got) - ref) / fabsq(ref)) / 2.220446049250313e-16;
}

// The bounds the one-step proof takes (parallel_map.h): relative error below 3e-7 below the
// switch and 3.6e-8 above (tools/band_guess.py measured 2.90e-7 and 3.52e-8 on 4000 points).
TEST(Band, GuessesAreWithinTheOneStepBounds) {
  double worst = 0, worst_top = 0;
  for (double u : band_grid()) {
    const double c = kPi * u, m = kPi * (1 - u);
    if (c <= kSwitch)
      worst =
          std::max(worst, double(fabsq(detail::band_angle_guess(c) / band_root(c, m, false) - 1)));
    else
      worst_top = std::max(
          worst_top, double(fabsq(detail::band_angle_guess_top(m) / band_root(c, m, true) - 1)));
  }
  EXPECT_LE(worst, 3e-7);
  EXPECT_LE(worst_top, 3.6e-8);
  std::printf("band guesses: relative error %.3g below the switch, %.3g above\n", worst, worst_top);
}

// One Halley step: sin phi and cos phi within 2 ulps (relative, 2^-52) of the 113-bit root for
// the same c and m; measured 1.27 (1.25 before round 14's sine kernel; the solve looped before: 2-3
// Halley steps on w = 2 phi and a last sin_cos of w / 2, 1.49 ulps on this grid).
TEST(Band, OneHalleyStepGivesTheRootToRounding) {
  double worst = 0, worst_u = 0, worst_omc = 0;
  for (double u : band_grid()) {
    const double c = kPi * u, m = kPi * (1 - u);
    const bool top = c > kSwitch;
    const q x = band_root(c, m, top);
    const q sin_phi = top ? cosq(x) : sinq(x), cos_phi = top ? sinq(x) : cosq(x);
    const detail::BandAngle b = detail::solve_ellipse_band(c, m);
    const double e = std::max(rel_ulps(b.sin_phi, sin_phi), rel_ulps(b.cos_phi, cos_phi));
    EXPECT_LE(e, 2.0) << "u " << u;
    EXPECT_EQ(b.iterations, 1);
    if (e > worst) worst = e, worst_u = u;
    // 1 - cos phi, relative (the whole ellipse's height takes it): 2 sin^2(phi/2), or
    // 1 - sin psi above the switch
    const q omc = top ? 1 - sinq(x) : 2 * sinq(x / 2) * sinq(x / 2);
    const double eo = rel_ulps(b.one_minus_cos_phi, omc);
    EXPECT_LE(eo, 3.0) << "u " << u;
    worst_omc = std::max(worst_omc, eo);
  }
  std::printf("band angle: worst %.2f ulps (at u = %.17g), 1 - cos %.2f ulps\n", worst, worst_u,
              worst_omc);
}

} // namespace
#else
TEST(Band, GuessesAreWithinTheOneStepBounds) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
TEST(Band, OneHalleyStepGivesTheRootToRounding) {
  GTEST_SKIP() << "needs GCC's libquadmath for the 113-bit reference";
}
#endif
