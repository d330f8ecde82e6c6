// Set-up: configuration classification and areas against the independent long-double
// integral over the sphere (reference_integral.h), on a grid of > 2000 (alpha, beta).
#include <cmath>
#include <cstdio>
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
