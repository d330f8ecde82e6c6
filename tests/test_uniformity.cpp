// Chi-square uniformity of every strategy in every configuration class, float and double
// (Mitsuba 3's warp test): samples binned in polar coordinates about the cap centre, the
// expected count of each cell integrated independently on the sphere (reference_integral),
// cells with expected count < 5 pooled, and a Sidak correction over all tests, alpha = 0.01.
#include <cmath>
#include <cstdio>
#include <vector>

#include <boost/math/distributions/chi_squared.hpp>

#include "common/rng.h"
#include "test_support.h"

namespace {

using namespace nusselt;
using namespace testing_support;

constexpr int kRings = 10, kSectors = 24;
constexpr int kSamples = 120000;
// Šidák's per-test level for a 1 % family-wise level over the 80 chi-square tests this
// file had before the hybrid map (13 cases x 3 maps x 2 types + the inside policy's 2). It
// runs 110 now (4 maps; the inside policy for 3 projected maps): the level is kept, which
// is stricter per test than the 9.1e-5 the correction for 110 would give (family-wise
// 1.4 % instead of 1 %).
constexpr int kTests = 13 * 3 * 2 + 2;
const double kSidak = 1 - std::pow(1 - 0.01, 1.0 / kTests);

const Real kPiL = 3.141592653589793238462643383279502884L;

// Ring k spans equal solid angle: 1 - cos(g_k) = k/K (1 - cos alpha).
Real ring_edge(Real alpha, int k) {
  const Real h = std::sin(alpha / 2);
  return 2 * std::asin(std::sqrt(Real(k) / kRings) * h);
}

struct ChiSquare {
  double statistic, p_value;
  int dof;
};

ChiSquare chi_square(const std::vector<double>& observed, const std::vector<double>& expected) {
  // pool cells with expected < 5 into one
  double stat = 0, pool_o = 0, pool_e = 0;
  int cells = 0;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5) {
      pool_o += observed[i];
      pool_e += expected[i];
      continue;
    }
    stat += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++cells;
  }
  if (pool_e > 0) {
    stat += (pool_o - pool_e) * (pool_o - pool_e) / std::fmax(pool_e, 1e-3);
    ++cells;
  }
  const int dof = cells - 1;
  const boost::math::chi_squared dist(dof);
  return {stat, double(boost::math::cdf(boost::math::complement(dist, stat))), dof};
}

template <class T>
class Uniformity : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Uniformity, Types);

TYPED_TEST(Uniformity, ChiSquareInEveryConfiguration) {
  using T = TypeParam;
  for (const CapCase& c : cap_cases()) {
    const auto cap = ProjectedCap<T>::local(T(c.alpha), T(c.beta));
    const Real alpha = cap.geometry().alpha(), beta = cap.geometry().beta();
    for (Map m : kAllMaps) {
      // expected probabilities: projected maps cos/F per cell, cone solid angle / sigma
      std::vector<double> expected(kRings * kSectors), observed(kRings * kSectors, 0);
      const Real F = reference::projected_solid_angle(alpha, beta);
      for (int k = 0; k < kRings; ++k)
        for (int j = 0; j < kSectors; ++j) {
          const Real p0 = -kPiL + 2 * kPiL * j / kSectors,
                     p1 = -kPiL + 2 * kPiL * (j + 1) / kSectors;
          const Real prob = m == Map::cone
                                ? Real(1) / (kRings * kSectors)
                                : reference::cell_projected_mass(alpha, beta, ring_edge(alpha, k),
                                                                 ring_edge(alpha, k + 1), p0, p1) /
                                      F;
          expected[k * kSectors + j] = double(prob * kSamples);
        }
      nusselt::Pcg32 rng(2018, uint64_t(m) * 100 + (&c - &cap_cases()[0]));
      for (int i = 0; i < kSamples; ++i) {
        const DirectionSample<T> ds = cap.sample(m, {T(rng.next_double()), T(rng.next_double())});
        Real g, p;
        reference::cap_polar(beta, ds.local.x, ds.local.y, ds.local.z, &g, &p);
        int k = 0;
        while (k < kRings - 1 && g > ring_edge(alpha, k + 1)) ++k;
        const int j = std::min(kSectors - 1,
                               std::max(0, int(std::floor((p + kPiL) / (2 * kPiL) * kSectors))));
        observed[k * kSectors + j] += 1;
      }
      const ChiSquare r = chi_square(observed, expected);
      std::printf("[ %-40s ] chi2 = %8.1f  dof = %3d  p = %.4f\n",
                  case_label(c, m, type_name<T>()).c_str(), r.statistic, r.dof, r.p_value);
      EXPECT_GT(r.p_value, kSidak) << case_label(c, m, type_name<T>());
    }
  }
}

TYPED_TEST(Uniformity, InsidePolicyIsCosineWeighted) {
  using T = TypeParam;
  const auto cap = ProjectedCap<T>::sphere({0, 0, 0}, T(1), {T(0.2), 0, 0}, {0, 0, 1});
  ASSERT_EQ(cap.configuration(), Configuration::inside);
  for (Map m : kProjectedMaps) {
    // cells in (theta, phi): mass of cos over the cell / pi = (sin^2 t1 - sin^2 t0) dphi / (2 pi)
    std::vector<double> expected(kRings * kSectors), observed(kRings * kSectors, 0);
    for (int k = 0; k < kRings; ++k)
      for (int j = 0; j < kSectors; ++j)
        expected[k * kSectors + j] = double(kSamples) / (kRings * kSectors);
    nusselt::Pcg32 rng(5, uint64_t(m));
    for (int i = 0; i < kSamples; ++i) {
      const auto ds = cap.sample(m, {T(rng.next_double()), T(rng.next_double())});
      const double sin2 = 1 - double(ds.local.z) * double(ds.local.z); // uniform in [0,1]
      const int k = std::min(kRings - 1, int(sin2 * kRings));
      const double phi = std::atan2(double(ds.local.y), double(ds.local.x));
      const int j = std::min(kSectors - 1, int((phi + kPi) / (2 * kPi) * kSectors));
      observed[k * kSectors + j] += 1;
    }
    const ChiSquare r = chi_square(observed, expected);
    std::printf("[ inside/%s/%s ] chi2 = %.1f dof = %d p = %.4f\n", map_name(m), type_name<T>(),
                r.statistic, r.dof, r.p_value);
    EXPECT_GT(r.p_value, kSidak);
  }
}

// The chi-square machinery must be able to fail: a deliberately wrong density (samples of
// the cone strategy tested against the projected expectation) is rejected.
TEST(Uniformity, DetectsAWrongDensity) {
  const auto cap = ProjectedCap<double>::local(0.5, 0.2);
  const Real alpha = 0.5, beta = 0.2, F = reference::projected_solid_angle(alpha, beta);
  std::vector<double> expected(kRings * kSectors), observed(kRings * kSectors, 0);
  for (int k = 0; k < kRings; ++k)
    for (int j = 0; j < kSectors; ++j) {
      const Real p0 = -kPiL + 2 * kPiL * j / kSectors, p1 = p0 + 2 * kPiL / kSectors;
      expected[k * kSectors + j] =
          double(reference::cell_projected_mass(alpha, beta, ring_edge(alpha, k),
                                                ring_edge(alpha, k + 1), p0, p1) /
                 F * kSamples);
    }
  nusselt::Pcg32 rng(1);
  for (int i = 0; i < kSamples; ++i) {
    // radial samples with t slightly biased: a 5% distortion of the area parametrisation
    const double t = rng.next_double();
    const auto ds = cap.sample(Map::radial, {rng.next_double(), t * (1 + 0.05 * (1 - t))});
    Real g, p;
    reference::cap_polar(beta, ds.local.x, ds.local.y, ds.local.z, &g, &p);
    int k = 0;
    while (k < kRings - 1 && g > ring_edge(alpha, k + 1)) ++k;
    const int j =
        std::min(kSectors - 1, std::max(0, int(std::floor((p + kPiL) / (2 * kPiL) * kSectors))));
    observed[k * kSectors + j] += 1;
  }
  EXPECT_LT(chi_square(observed, expected).p_value, 1e-6);
}

} // namespace
