// Sampling the microfacet normals visible from a direction: GGX by Heitz's (2018)
// hemisphere section, Beckmann by inverting its visible-slope CDF (Heitz and d'Eon 2014;
// the initial guess and the erf-domain search as Jakob's).
#include <algorithm>
#include <cmath>

#include <boost/math/special_functions/erf.hpp>

#include "microfacet.h"

namespace nusselt::render {
namespace {

// Visible slopes of the unit-roughness Beckmann distribution seen at cos(theta) = c, along
// the incident azimuth (x) and across it (y).
void beckmann_visible_slopes(double c, double u1, double u2, double* sx, double* sy) {
  using boost::math::erf_inv;
  u1 = std::clamp(u1, 1e-9, 1 - 1e-9), u2 = std::clamp(u2, 1e-9, 1 - 1e-9);
  if (c > 0.99999) { // normal incidence: the plain distribution
    const double r = std::sqrt(-std::log1p(-u1)), phi = 2 * kPi * u2;
    *sx = r * std::cos(phi), *sy = r * std::sin(phi);
    return;
  }
  const double s = std::sqrt(std::max(0.0, 1 - c * c)), tan_t = s / c, cot_t = c / s;
  const double theta = std::acos(c), inv_sqrt_pi = 1 / std::sqrt(kPi);
  double lo = -1, hi = std::erf(cot_t);
  const double fit = 1 + theta * (-0.876 + theta * (0.4265 - 0.0594 * theta));
  double b = hi - (1 + hi) * std::pow(1 - u1, fit);
  const double norm = 1 / (1 + hi + inv_sqrt_pi * tan_t * std::exp(-cot_t * cot_t));
  for (int it = 0; it < 60; ++it) {
    if (!(b >= lo && b <= hi)) b = 0.5 * (lo + hi);
    const double x = erf_inv(std::clamp(b, -1 + 1e-16, 1 - 1e-16));
    const double value = norm * (1 + b + inv_sqrt_pi * tan_t * std::exp(-x * x)) - u1;
    const double deriv = norm * (1 - x * tan_t);
    if (std::abs(value) < 1e-13) break;
    (value > 0 ? hi : lo) = b;
    b -= value / deriv;
  }
  *sx = erf_inv(std::clamp(b, -1 + 1e-16, 1 - 1e-16));
  *sy = erf_inv(2 * u2 - 1);
}

} // namespace

V3 md_sample_visible(bool ggx, double a, V3 v, double u1, double u2) {
  const V3 vs = normalize(V3(a * v.x, a * v.y, v.z)); // the unit-roughness configuration
  if (ggx) {
    const double l2 = vs.x * vs.x + vs.y * vs.y;
    const V3 t1 = l2 > 0 ? V3(-vs.y, vs.x, 0) / std::sqrt(l2) : V3(1, 0, 0);
    const V3 t2 = cross(vs, t1);
    const double r = std::sqrt(u1), phi = 2 * kPi * u2, h = 0.5 * (1 + vs.z);
    const double p1 = r * std::cos(phi);
    const double p2 = (1 - h) * std::sqrt(std::max(0.0, 1 - p1 * p1)) + h * r * std::sin(phi);
    const V3 n = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1 - p1 * p1 - p2 * p2)) * vs;
    return normalize(V3(a * n.x, a * n.y, std::max(0.0, n.z)));
  }
  double sx, sy;
  beckmann_visible_slopes(vs.z, u1, u2, &sx, &sy);
  const double l = std::sqrt(vs.x * vs.x + vs.y * vs.y);
  const double cp = l > 0 ? vs.x / l : 1, sp = l > 0 ? vs.y / l : 0;
  const double x = cp * sx - sp * sy, y = sp * sx + cp * sy; // rotated to v's azimuth
  return normalize(V3(-a * x, -a * y, 1));
}

// The sampler's own density: for Beckmann with Smith's exact G1 (md_G1's rational fit is
// off by up to ~0.4 %, which a chi-square test of many samples sees).
double md_pdf_visible(bool ggx, double a, V3 v, V3 m) {
  if (!(v.z > 0) || dot(v, m) <= 0) return 0;
  double g1 = md_G1(ggx, a, v, m);
  if (!ggx && v.z < 1) {
    const double x = v.z / (a * std::sqrt(std::max(0.0, 1 - v.z * v.z)));
    const double lambda = 0.5 * (std::erf(x) - 1) + std::exp(-x * x) / (2 * x * std::sqrt(kPi));
    g1 = 1 / (1 + lambda);
  }
  return g1 * dot(v, m) * md_D(ggx, a, m) / v.z;
}

} // namespace nusselt::render
