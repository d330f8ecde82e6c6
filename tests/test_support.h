// Shared fixtures of the core tests: the configuration classes every property is checked
// in, the float/double type list, and long-double checks of a sampled direction.
#pragma once
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nusselt/nusselt.h>

#include "reference_integral.h"

namespace testing_support {

struct CapCase {
  const char* name;
  double alpha, beta;
};

// One representative of every configuration class (math.md §3, DEVELOPERS standards).
inline const std::vector<CapCase>& cap_cases() {
  static const std::vector<CapCase> cases = {
      {"ellipse", 0.5, 1.0},
      {"ellipse_lune", 0.5, 0.2},
      {"lune", 0.5, -0.2},
      {"thin_lune", 0.5, -0.49},
      {"sun_full", 0.00465, 0.8},
      {"sun_horizon", 0.00465, 0.001},
      {"sun_tiny_beta", 0.00465, 3e-7},
      {"sun_lune", 0.00465, -0.002},
      {"sun_sliver", 0.00465, -0.00465 * (1 - 1e-4)},
      {"large_ellipse_lune", 1.3, 0.4},
      {"large_lune", 1.4, -0.5},
      {"near_hemisphere", 1.5697963, 0.3},
      {"hemisphere_zenith", 1.5707963267948966, 1.5707963267948966},
  };
  return cases;
}

constexpr nusselt::Map kAllMaps[] = {nusselt::Map::cone, nusselt::Map::parallel,
                                     nusselt::Map::radial, nusselt::Map::hybrid};
// The paper's two maps, whose plane maps (parallel_map, radial_map) the tests of the maps'
// definitions check (Jacobian, continuity, heights); Map::hybrid is one of them in each
// configuration, bit for bit (Maps.HybridIsRadialOrParallelBitForBit).
constexpr nusselt::Map kPlaneMaps[] = {nusselt::Map::parallel, nusselt::Map::radial};

// Bitwise equality of two results (NaN-safe: the bits, not ==).
template <class X>
bool same_bits(const X& a, const X& b) {
  return std::memcmp(&a, &b, sizeof(X)) == 0;
}

template <class T>
constexpr const char* type_name() {
  return sizeof(T) == 4 ? "float" : "double";
}

template <class T>
constexpr double eps() {
  return double(std::numeric_limits<T>::epsilon());
}

using reference::Real;

// Excess of the angular chord |w - c| over the cap's 2 sin(alpha/2), for a local sampled
// direction; x is rebuilt from (y, z) near x = 1, so float directions keep their precision.
template <class T>
Real cap_excess(double beta, double alpha, nusselt::Vec3<T> w) {
  Real x = w.x, y = w.y, z = w.z;
  if (x > 0.9) x = std::sqrt((1 - y * y) - z * z);
  const Real dx = x - std::cos(Real(beta)), dz = z - std::sin(Real(beta));
  return std::sqrt(dx * dx + y * y + dz * dz) - 2 * std::sin(Real(alpha) / 2);
}

// The tolerance on cap_excess: 32 ulps (a few ulps each of several rounded steps) of the components
// that carry the direction (y and z, and x when the cap is away from the x axis; x is rebuilt from
// them near 1).
template <class T>
double cap_tolerance(double alpha, double beta) {
  return 32 * eps<T>() * (2 * std::sin(alpha / 2) + std::fabs(std::sin(beta))) + 1e-300;
}

inline std::string case_label(const CapCase& c, nusselt::Map m, const char* type) {
  return std::string(c.name) + "/" + nusselt::map_name(m) + "/" + type;
}

} // namespace testing_support
