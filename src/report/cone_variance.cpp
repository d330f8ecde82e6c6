#include "report/cone_variance.h"

#include <algorithm>
#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace nusselt::report {
namespace {

constexpr double kPi = 3.14159265358979323846;

// With u = cos of the angle from the cap's axis, n.w = a + b cos(phi) (a = u sin(beta),
// b = sqrt(1 - u^2) cos(beta)). Integrals over phi in [0, 2 pi) of max(0, a + b cos phi)
// and of its square: over |phi| < phi0 where a + b cos(phi0) = 0.
struct PhiIntegrals {
  double first = 0, second = 0;
};

PhiIntegrals phi_integrals(double a, double b) {
  const double phi0 = b > 0 ? std::acos(std::clamp(-a / b, -1.0, 1.0)) : (a > 0 ? kPi : 0.0);
  const double s = std::sin(phi0), s2 = std::sin(2 * phi0);
  PhiIntegrals r;
  r.first = 2 * (a * phi0 + b * s);
  r.second = 2 * (a * a * phi0 + 2 * a * b * s + b * b * (phi0 / 2 + s2 / 4));
  return r;
}

} // namespace

ConeMoments cone_moments(double alpha, double beta) {
  const double ca = std::cos(alpha), sb = std::sin(beta), cb = std::cos(beta);
  // Uniform in solid angle: u uniform in [cos(alpha), 1], phi uniform: the density is
  // 1 / (2 pi (1 - cos alpha)) du dphi. 1 - cos(alpha) as 2 sin^2(alpha / 2): exact for
  // small alpha.
  const double sh = std::sin(alpha / 2), omega = 2 * kPi * 2 * sh * sh;
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  // The integrand has kinks where the horizon starts or stops cutting the ring u: split
  // the u interval there (|u sin(beta)| = sqrt(1 - u^2) cos(beta), u = |cos(beta)|).
  std::vector<double> cuts{ca, 1.0};
  const double uk = std::fabs(cb);
  if (uk > ca && uk < 1) cuts.insert(cuts.begin() + 1, uk);
  ConeMoments m;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    auto first = [&](double u) {
      return phi_integrals(u * sb, std::sqrt(std::max(0.0, 1 - u * u)) * cb).first;
    };
    auto second = [&](double u) {
      return phi_integrals(u * sb, std::sqrt(std::max(0.0, 1 - u * u)) * cb).second;
    };
    m.mean += GK::integrate(first, cuts[k], cuts[k + 1], 10, 1e-12);
    m.mean_square += GK::integrate(second, cuts[k], cuts[k + 1], 10, 1e-12);
  }
  m.mean /= omega;
  m.mean_square /= omega;
  return m;
}

double cone_relative_variance(double alpha, double beta) {
  if (!(alpha > 0 && alpha <= kPi / 2 && std::fabs(beta) <= kPi / 2)) return -1;
  if (beta <= -alpha) return -1;
  const ConeMoments m = cone_moments(alpha, beta);
  if (!(m.mean > 0)) return -1;
  return std::max(0.0, m.mean_square / (m.mean * m.mean) - 1);
}

std::vector<double> cone_relative_variance_grid(const std::vector<double>& alphas,
                                                const std::vector<double>& betas) {
  std::vector<double> v;
  v.reserve(alphas.size() * betas.size());
  for (double a : alphas)
    for (double b : betas) v.push_back(cone_relative_variance(a, b));
  return v;
}

} // namespace nusselt::report
