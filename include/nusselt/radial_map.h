// The radial map (math.md §6): a ray from the ellipse centre sweeps the region; t picks the
// angle that splits off the right area, s the radius with r^2 linear in s.
#pragma once
#include <cmath>

#include "plane_point.h"

namespace nusselt {
namespace detail {

// Ellipse sectors in scaled coordinates, where the sector area (ax ay / 2) theta' is linear
// in the angle theta': closed form. Used by the ellipse and inside cases and above the
// switch angle of ellipse+lune.
NUSSELT_HOST_DEVICE inline PlanePoint radial_ellipse_sector(const CapGeometry& g, double s,
                                                            double area) {
  const double theta = 2 * (area - g.half_lune) / (g.ax * g.ay);
  const double r = ::sqrt(s);
  const double dx = g.ax * r * ::cos(theta);
  const double y = g.ay * r * ::sin(theta);
  return {dx, y, gap_to_circle(g, dx, y)};
}

// Ellipse+lune below the switch angle: the sector reaches the circle. With psi the polar
// angle about the origin of the circle point, its area is Kepler's equation
// (psi - xe sin psi)/2 = area, solved with a cubic guess (psi^3/6 + eps psi = 2 area).
NUSSELT_HOST_DEVICE inline PlanePoint radial_circle_sector(const CapGeometry& g, double s,
                                                           double area, int* it) {
  const double guess = monotone_cubic_root(6 * g.eps, -12 * area);
  const Solve r = solve_increasing(
      [&g](double psi, double* d) {
        const double sp = ::sin(psi);
        *d = (g.eps * ::cos(psi) + one_minus_cos(psi)) / 2;
        return circle_sector_area_psi(g, psi, sp);
      },
      area, 0.0, g.psi_l, guess);
  *it = r.iterations;
  const double lambda = ::sqrt(s);                          // r / r_c
  const double qx = g.eps - one_minus_cos(r.x);             // cos psi - xe
  const double qy = ::sin(r.x);
  const double dx = lambda * qx, y = lambda * qy;
  return {dx, y, gap_to_circle(g, dx, y)};
}

// Lune: between the ellipse (r_e) and the circle (r_c), angles 0..phi_l; the angular
// density (r_c^2 - r_e^2)/2 vanishes at the cusp phi_l.
NUSSELT_HOST_DEVICE inline PlanePoint radial_lune(const CapGeometry& g, double s, double area,
                                                  double u_comp, int* it) {
  const Solve r = solve_increasing(
      [&g](double theta, double* d) {
        const double st = ::sin(theta), ct = ::cos(theta);
        const double rc = circle_radius(g, ct), re = ellipse_radius(g, st, ct);
        *d = (rc - re) * (rc + re) / 2;
        return circle_sector_area(g, st, ct) - ellipse_sector_area(g, st, ct);
      },
      area, 0.0, g.phi_l, g.phi_l * (1 - ::sqrt(u_comp)));
  *it = r.iterations;
  const double st = ::sin(r.x), ct = ::cos(r.x);
  const double rc = circle_radius(g, ct), re = ellipse_radius(g, st, ct);
  const double rad = ::sqrt(s * rc * rc + (1 - s) * re * re);
  const double dx = rad * ct, y = rad * st;
  // gap along the ray is r_c - r; horizontally the circle is at least as far.
  return {dx, y, ::fmax(gap_to_circle(g, dx, y), 0.0)};
}

} // namespace detail

// (s, t) in [0,1]^2 -> point of the projected region, uniformly (Jacobian F).
NUSSELT_HOST_DEVICE inline PlanePoint radial_map(const CapGeometry& g, double s, double t,
                                                 int* iterations = nullptr) {
  using namespace detail;
  const double u = ::fabs(2 * t - 1);
  const double u_comp = 2 * ::fmin(t, 1 - t);
  const double area = u * (g.projected_solid_angle / 2);
  int it = 0;
  PlanePoint p{0, 0, 0};
  switch (g.config) {
  case Configuration::ellipse:
  case Configuration::inside: p = radial_ellipse_sector(g, s, area); break;
  case Configuration::ellipse_lune:
    p = area > g.radial_switch && g.half_ellipse > 0 ? radial_ellipse_sector(g, s, area)
                                                     : radial_circle_sector(g, s, area, &it);
    break;
  case Configuration::lune: p = radial_lune(g, s, area, u_comp, &it); break;
  default: break;
  }
  if (iterations) *iterations = it;
  if (t < 0.5) p.y = -p.y;
  return p;
}

// Inverse of radial_map for a point of the region: (s, t) in [0, 1]^2.
NUSSELT_HOST_DEVICE inline Vec2<double> radial_map_inverse(const CapGeometry& g, PlanePoint p) {
  using namespace detail;
  const double y = ::fabs(p.y);
  double area = 0, s = 0;
  const double theta = ::atan2(y, p.dx);
  const bool sector = g.config == Configuration::ellipse || g.config == Configuration::inside ||
                      (g.config == Configuration::ellipse_lune && theta > g.phi_l &&
                       g.half_ellipse > 0);
  if (sector) {
    const double ex = p.dx / g.ax, ey = y / g.ay;
    area = g.half_lune + g.ax * g.ay / 2 * ::atan2(ey, ex);
    s = ex * ex + ey * ey;
  } else if (g.config == Configuration::ellipse_lune || g.config == Configuration::lune) {
    const double r2 = p.dx * p.dx + y * y;
    const double rr = ::sqrt(r2);
    const double st = rr > 0 ? y / rr : 0, ct = rr > 0 ? p.dx / rr : 1;
    const double rc = circle_radius(g, ct);
    area = circle_sector_area(g, st, ct);
    if (g.config == Configuration::lune) {
      const double re = ellipse_radius(g, st, ct);
      area -= ellipse_sector_area(g, st, ct);
      s = (rr - re) * (rr + re) / ((rc - re) * (rc + re));
    } else {
      s = r2 / (rc * rc);
    }
  } else {
    return {0.5, 0.5};
  }
  const double u = ::fmin(1.0, ::fmax(0.0, area / (g.projected_solid_angle / 2)));
  s = ::fmin(1.0, ::fmax(0.0, s));
  return {s, p.y < 0 ? (1 - u) / 2 : (1 + u) / 2};
}

} // namespace nusselt
