// A point of the projected region, kept as offsets so that small caps stay exact.
#pragma once
#include <cmath>

#include "cap_geometry.h"
#include "vec.h"

namespace nusselt {

// (xe + dx, y) in the tangent plane, with z2 = 1 - x^2 - y^2, the squared height of the
// direction above the horizon. Each map computes z2 as a product of gaps that never cancel
// (docs/math.md §8: z = sqrt(1 - x^2 - y^2) would lose everything near the horizon).
struct PlanePoint {
  double dx, y, z2;
};

namespace detail {

// Horizontal gap from the ellipse's left arc to the unit circle's left side:
// (c + xe)^2 - x_ell^2 = (cos(beta) c + cos(alpha))^2, c = sqrt(1 - y^2), so
// c + xe - x_ell = (cos(beta) c + cos(alpha))^2 / (c + xe + x_ell)  (no cancellation).
NUSSELT_HOST_DEVICE inline double left_gap(const CapGeometry& g, double c, double half) {
  const double n = g.cos_beta * c + g.cos_alpha;
  return n * n / (c + g.xe + half);
}

// Horizontal gap from a point back to the circle's right side, sqrt(1 - y^2) - x, from the
// height: z^2 / (sqrt(1 - y^2) + x), exact near the right horizon and wherever the sum does
// not cancel (x >= 0: also near the top of the circle, where c - x would carry the
// rounding of y magnified |y| / c times).
NUSSELT_HOST_DEVICE inline double right_gap(const CapGeometry& g, const PlanePoint& p) {
  const double c = ::sqrt((1 - p.y) * (1 + p.y)), x = g.xe + p.dx;
  return (x >= 0 || c + x > 0.25) && c + x > 0 ? p.z2 / (c + x) : c - x;
}

// Height of a point of the ellipse (beta >= 0) at scaled radius rho and scaled angle tp about
// its centre: z^2 = 1 - x^2 - y^2 = sin^2(a) (1 - rho^2) + k^2, k = cos(a) sin(b) -
// rho sin(a) cos(b) cos tp (the height of the rim plane's point; docs/math.md §5-6). Two
// squares, so z^2 is as exact as 1 - rho^2 and k are. The whole ellipse (beta >= alpha) gets
// k = sin(b - a) + sin(a) cos(b) (1 - rho cos tp), every term >= 0 given 1 - rho^2 and
// 1 - rho cos tp without cancellation: exact to a few ulps up to the rim and the horizon.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double ellipse_height2(const CapGeometry& g,
                                                          double one_minus_rho2, double k) {
  return g.sin_alpha * g.sin_alpha * one_minus_rho2 + k * k;
}

NUSSELT_HOST_DEVICE NUSSELT_INLINE double whole_ellipse_rim_height(const CapGeometry& g,
                                                                   double one_minus_rho_cos) {
  return g.sin_alpha * g.cos_beta * one_minus_rho_cos - g.sin_alpha_minus_abs_beta;
}

NUSSELT_HOST_DEVICE NUSSELT_INLINE double
whole_ellipse_height2(const CapGeometry& g, double one_minus_rho2, double one_minus_rho_cos) {
  return ellipse_height2(g, one_minus_rho2, whole_ellipse_rim_height(g, one_minus_rho_cos));
}

// Both maps sweep the upper half (y >= 0) and mirror it for t < 1/2: u = |2t - 1| picks
// the swept area u F/2, and 1 - u = 2 min(t, 1 - t) is kept without cancellation.
struct SweepTarget {
  double area, u, u_comp;
};

NUSSELT_HOST_DEVICE inline SweepTarget sweep_target(const CapGeometry& g, double t) {
  const double u = ::fabs(2 * t - 1);
  // min(t, 1 - t) as one minsd: t and 1 - t are NaN together, so min_of's NaN test (a
  // branch, which random t mispredicts half the time) has nothing to choose here
  const double nearer_end = 1 - t < t ? 1 - t : t;
  return {u * (g.projected_solid_angle / 2), u, 2 * nearer_end};
}

// The skeleton of both forward maps: the sweep target from t, the configuration switch,
// the mirror for t < 1/2. M supplies the per-configuration halves (static functions
// whole, ellipse_lune, lune: (g, s, target, &iterations) -> upper-half point).
template <class M>
NUSSELT_HOST_DEVICE NUSSELT_INLINE PlanePoint sweep_map(const CapGeometry& g, double s, double t,
                                                        int* iterations) {
  const SweepTarget target = sweep_target(g, t);
  int it = 0;
  PlanePoint p{0, 0, 0};
  switch (g.config) {
  case Configuration::ellipse:
  case Configuration::inside:
    p = M::whole(g, s, target, &it);
    break;
  case Configuration::ellipse_lune:
    p = M::ellipse_lune(g, s, target, &it);
    break;
  case Configuration::lune:
    p = M::lune(g, s, target, &it);
    break;
  default:
    break;
  }
  if (iterations) *iterations = it;
  p.y = negate_if(t < 0.5, p.y);
  return p;
}

// The tail of both inverses: the swept area of the upper half gives u = |2t - 1|, the sign
// of y the half; both coordinates clamped to [0, 1] (a point on the rim may overshoot by
// rounding).
NUSSELT_HOST_DEVICE inline Vec2<double> sweep_inverse(const CapGeometry& g, double area, double s,
                                                      double y) {
  const double u = min_of(1.0, max_of(0.0, area / (g.projected_solid_angle / 2)));
  s = min_of(1.0, max_of(0.0, s));
  return {s, y < 0 ? (1 - u) / 2 : (1 + u) / 2};
}

} // namespace detail

// Plane point -> unit direction in the local frame (z = normal, x towards the cap). The
// final normalisation removes the few-ulp length error of heights evaluated at rounded
// coordinates (it changes no component by more than an ulp of the largest one).
NUSSELT_HOST_DEVICE inline Vec3<double> plane_to_direction(const CapGeometry& g, PlanePoint p) {
  const double x = g.xe + p.dx;
  const double z2 = detail::max_of(0.0, p.z2); // z2 >= 0 up to rounding
  // the length from z2, not z: the correction is computed beside the square root
  const double z = ::sqrt(z2), inv = detail::near_unit_inverse_length(x * x + p.y * p.y + z2);
  return {x * inv, p.y * inv, z * inv};
}

// Local unit direction -> plane offsets. Where |y| < x, dx = (eps - g(y)) - gap with the gap
// to the circle from the height, z^2 / (sqrt(1 - y^2) + x): exact however thin the region
// near the right horizon. Elsewhere dx = x - xe: there sqrt(1 - y^2) would carry |y| / c
// times the rounding of y (near the top of the circle, where cusps of big lunes lie), while
// x itself is good to an ulp.
NUSSELT_HOST_DEVICE inline PlanePoint direction_to_plane(const CapGeometry& g, Vec3<double> w) {
  const double z2 = w.z * w.z;
  if (!(w.x > ::fabs(w.y))) return {w.x - g.xe, w.y, z2};
  const double c = ::sqrt((1 - w.y) * (1 + w.y));
  return {(g.eps - detail::circle_gap(w.y)) - z2 / (c + w.x), w.y, z2};
}

} // namespace nusselt
