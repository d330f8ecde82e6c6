// The radial map (docs/math.md §6): a ray from the ellipse centre sweeps the region; t picks the
// angle that splits off the right area, s the radius with r^2 linear in s.
#pragma once
#include <cmath>

#include "cap_setup.h"
#include "plane_point.h"

namespace nusselt {
namespace detail {

// Squared height at distance r along a ray from the ellipse centre: 1 - |P + r e|^2 has the
// roots r_c (forwards) and -r_b (r_b: distance to the circle backwards), so
// z^2 = (r_c - r)(r + r_b) = (r_c^2 - r^2) / (r_c + r) (r + r_b).
NUSSELT_HOST_DEVICE inline double ray_height2(double r, double rc, double rb, double rc2_minus_r2) {
  return rc2_minus_r2 / (rc + r) * (r + rb);
}

// Height of the cap's rim above the point of the ellipse at scaled angle theta':
// |z_E| = |sin(alpha - |beta|) - sin(alpha) cos(beta) (1 - cos theta')|.
NUSSELT_HOST_DEVICE inline double rim_height(const CapGeometry& g, double one_minus_cos_tp) {
  return g.sin_alpha_minus_abs_beta - g.sin_alpha * g.cos_beta * one_minus_cos_tp;
}

// dx / ax; an ellipse of zero width (ax underflows) gives +-inf, never NaN.
NUSSELT_HOST_DEVICE inline double scaled_dx(const CapGeometry& g, double dx) {
  return g.ax > 0 ? dx / g.ax : ::copysign(HUGE_VAL, dx);
}

// A point (ex, ey) = (dx / ax, y / ay), ey in [0, 1], just off the ellipse's rim (rounding:
// the cap accepts it), moved onto the rim along the coordinate whose rounding weighs more
// in ex^2 + ey^2: dx and y carry errors of an ulp, so ex carries ulp / ax and ey ulp / ay.
// Blaming the other coordinate is ill-conditioned: keeping y on a thin ellipse's rim is
// exact, keeping it near the top of a round one moves the angle by 1e4 ulps. right_rim:
// the point must land on the rim's right half (the lune's inner boundary).
NUSSELT_HOST_DEVICE inline void onto_rim(const CapGeometry& g, bool right_rim, double* ex,
                                         double* ey) {
  if ((right_rim && *ex < 0) || ::fabs(*ex) * g.ay > *ey * g.ax)
    *ex = ::copysign(::sqrt((1 - *ey) * (1 + *ey)), right_rim ? 1.0 : *ex);
  else
    *ey = ::sqrt((1 - ::fabs(*ex)) * (1 + ::fabs(*ex))); // |ex| <= ey ax / ay <= 1
}

// Ellipse sectors in scaled coordinates, where the sector area (ax ay / 2) theta' is linear
// in the angle theta': closed form (the caller turns the area into tp). Used above the
// switch angle of ellipse+lune, where the ellipse crosses the horizon circle's side (the
// whole ellipse has radial_whole_ellipse below). Height: r_c^2 - r^2 =
// (r_c^2 - r_e^2) + (1 - s) r_e^2, with r_c - r_e = z_E^2 / (r_e + r_b).
NUSSELT_HOST_DEVICE inline PlanePoint radial_ellipse_sector(const CapGeometry& g, double s,
                                                            double tp) {
  const double rs = ::sqrt(s);
  const SinCos sc = sin_cos(tp);                            // tp in [0, pi]
  const double ex = g.ax * sc.cos, ey = g.ay * sc.sin;      // the ellipse point
  const double re = ::sqrt(ex * ex + ey * ey), r = rs * re; // (no underflow for tiny s)
  const double dx = rs * ex, y = rs * ey;
  if (!(re > 0)) return {dx, y, g.one_minus_xe2};
  const double ct = ex / re;
  const CircleRadii radii = circle_radii(g, ct);
  const double rc = radii.forwards, rb = radii.backwards;
  const double ze = rim_height(g, sc.one_minus_cos);
  const double width2 = ze * ze / (re + rb) * (rc + re);
  return {dx, y, ray_height2(r, rc, rb, width2 + (1 - s) * re * re)};
}

// The whole ellipse (a fully visible cap; the hemisphere seen from inside): the point
// x = xe + rho ax cos tp, y = rho ay sin tp (rho = sqrt(s)), its height a sum of squares
// (whole_ellipse_height2) with 1 - rho^2 = 1 - s and
// 1 - rho cos tp = (1 - s)/(1 + rho) + rho (1 - cos tp), both without cancellation.
NUSSELT_HOST_DEVICE NUSSELT_INLINE PlanePoint radial_whole_ellipse(const CapGeometry& g, double s,
                                                                   SweepTarget t) {
  const double rho = ::sqrt(s), one_minus_s = 1 - s;
  const SinCos sc = sin_cos_pi(t.u, t.u_comp); // tp = pi u
  return {rho * g.ax * sc.cos, rho * g.ay * sc.sin,
          whole_ellipse_height2(g, one_minus_s, one_minus_s / (1 + rho) + rho * sc.one_minus_cos)};
}

// The root of t^3 + p t = q (p, q >= 0): from the smaller of its two upper bounds q / p and
// q^(1/3), two Halley steps on the cubic (f' = 3t^2 + p, f'' = 6t; the denominator
// 6t^4 + 3pt^2 + p^2 + 3tq stays positive), with no transcendental function (the hyperbolic
// form sinh(asinh(.) / 3) cost glibc ~300 instructions; this guess only starts the solve).
NUSSELT_HOST_DEVICE inline double kepler_cubic_guess(double p, double q) {
  double t = min_of(q / p, cube_root(q));
  for (int k = 0; k < 2; ++k) {
    const double f = t * (t * t + p) - q, d = 3 * t * t + p;
    t -= f * d / (d * d - 3 * t * f);
  }
  return t;
}

// Ellipse+lune below the switch angle: the sector reaches the circle. With psi the polar
// angle about the origin of the circle point, its area is Kepler's equation
// (psi - xe sin psi)/2 = area, solved from the root of its cubic model psi^3/6 + eps psi =
// 2 area. With lambda = sqrt(s) = r / r_c: z^2 = (1 - lambda)((1 - xe^2) + lambda r_c^2).
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
radial_circle_sector(const CapGeometry& g, double s, double area, int* it) {
  const double guess = kepler_cubic_guess(6 * g.eps, 12 * area);
  // f' = (1 - xe cos psi)/2, f'' = xe sin(psi)/2, f''' = xe cos(psi)/2: taylor_step's
  // fourth-order step for free
  const Solve r = solve_increasing_curved(
      [&g](double psi, double* d, double* dd, double* ddd) {
        const SinCos sc = sin_cos(psi);
        const double sp = sc.sin;
        *d = (g.eps * sc.cos + sc.one_minus_cos) / 2;
        *dd = g.xe * sp / 2;
        *ddd = g.xe * sc.cos / 2;
        return circle_sector_area_psi(g, psi, sp);
      },
      area, 0.0, g.psi_l, guess, 0.0, g.radial_switch);
  *it = r.iterations;
  const double lambda = ::sqrt(s);
  const SinCos sc = sin_cos(r.x);
  const double qx = g.eps - sc.one_minus_cos; // cos psi - xe
  const double qy = sc.sin;
  const double rc2 = qx * qx + qy * qy;
  return {lambda * qx, lambda * qy, (1 - lambda) * (g.one_minus_xe2 + lambda * rc2)};
}

// Radii along angle theta of the lune, with r_c^2 - r_e^2 free of cancellation: the rim
// point on the ellipse lifts to the rim height z_E (rim_height), so r_c - r_e =
// z_E^2 / (r_e + r_b) (ray_height2 at r = r_e).
struct LuneRay {
  double sin_t, cos_t, rc, rb, re, width2; // width2 = r_c^2 - r_e^2; rb = backwards to circle
};

// The ray of direction (cos_t, sin_t).
NUSSELT_HOST_DEVICE NUSSELT_INLINE LuneRay lune_ray_sc(const CapGeometry& g, double sin_t,
                                                       double cos_t) {
  LuneRay l;
  l.sin_t = sin_t;
  l.cos_t = cos_t;
  const CircleRadii radii = circle_radii(g, l.cos_t);
  l.rc = radii.forwards;
  l.rb = radii.backwards;
  l.re = ellipse_radius(g, l.sin_t, l.cos_t);
  // sin, cos of theta' (tan theta' = |sin beta| tan theta), without dividing by ax
  // (scaled where both parts are tiny; a vertical ray on a segment ellipse, sin(beta) = 0,
  // meets its top: theta' = pi/2)
  double cm = l.cos_t, bm = g.abs_sin_beta * l.sin_t;
  const double m = max_of(::fabs(cm), bm);
  if (!(m >= 0x1p-500)) {
    if (m > 0)
      cm /= m, bm /= m;
    else
      bm = 1;
  }
  const double q = 1 / ::sqrt(cm * cm + bm * bm);
  const double sp = bm * q, cp = cm * q;
  const double ze = rim_height(g, sp * sp / (1 + cp));
  l.width2 = ze * ze / (l.re + l.rb) * (l.rc + l.re);
  return l;
}

// The lune's rays by one coordinate x, increasing from the horizontal ray to the cusp ray:
// x = theta, the angle from the x axis, or, where the cusp lies nearer the vertical than
// the horizontal (phi_l > pi/4), x = theta - pi/2 = -(angle from the vertical). Near a
// vertical cusp (|beta| << alpha) consecutive doubles near pi/2 are 2.2e-16 apart, which at
// the lune's radius can be wider than the ellipse (ax = sin(alpha) |sin(beta)|): the rays
// between them would not exist (docs/numerics.md). libm's correctly rounded sin, cos (and
// atan2 in the inverse): near such a cusp s depends on the ray with a large gain, and
// x -> (dx, y) -> x must return x to the ulp.
struct LuneRange {
  double lo, hi; // the horizontal ray and the cusp ray
};

NUSSELT_HOST_DEVICE inline LuneRange lune_range(const CapGeometry& g) {
  return g.lune_rays_from_top ? LuneRange{-kHalfPi, -g.phi_l_top} : LuneRange{0, g.phi_l};
}

// The ray at coordinate x: one sincos, and the naming picks which is which.
NUSSELT_HOST_DEVICE inline LuneRay lune_ray_at(const CapGeometry& g, double x) {
  const double sx = ::sin(x), cx = ::cos(x);
  const bool top = g.lune_rays_from_top;
  return lune_ray_sc(g, top ? cx : sx, top ? -sx : cx);
}

// The ray coordinate of the point (dx, y), y >= 0 (atan2 with relative precision near the
// end where the coordinate is small).
NUSSELT_HOST_DEVICE inline double lune_ray_coordinate(const CapGeometry& g, double dx, double y) {
  return g.lune_rays_from_top ? -::atan2(dx, y) : ::atan2(y, dx);
}

// Area of the lune between angles 0 and theta, as a sum of positive parts (the closed form
// ArC - ArE cancels for thin lunes): the lune below the height y_e of the ellipse point
// Q_e (every such point lies right of the ray), plus the piece between the ray, the
// horizontal through Q_e and the circle = the triangle Q_e Q_c C_e (legs w_e and dy) plus
// the circular segment on the chord Q_c C_e: (phi - sin phi)/2, phi = 2 asin(chord/2)
// (circular_segment_area).
// At theta = phi_l it is exactly L, the area the parallel map uses.
NUSSELT_HOST_DEVICE inline double lune_sector_area(const CapGeometry& g, const LuneRay& l) {
  const double ye = l.re * l.sin_t;
  const double we = ellipse_circle_gap(g, ye);            // Q_e to the circle, horizontally
  const double dr = l.width2 / (l.rc + l.re);             // r_c - r_e
  const double cx = dr * l.cos_t - we, cy = dr * l.sin_t; // chord C_e -> Q_c
  const double chord = ::sqrt(cx * cx + cy * cy);
  const double q = detail::min_of(1.0, chord / 2); // sin(phi / 2)
  return lune_sweep_area(g, ye) + we * cy / 2 + circular_segment_area(q);
}

// Guess for the radial lune's ray: the ray through the middle of the parallel map's chord at
// the parallel map's guess of the height that splits off the same area (lune_height_guess). The
// two sweeps differ, but both follow the lune's shape: for a sun-sized lune at the horizon
// the area lies within ~alpha of the vertical ray, where a guess linear in the angle
// (phi_l (1 - sqrt(1 - u))) took 7 or more steps for 40 % of the samples.
NUSSELT_HOST_DEVICE inline double radial_lune_guess(const CapGeometry& g, double area,
                                                    double u_comp, double z) {
  const double y = min_of(g.yl, lune_height_guess(g, area, u_comp, z));
  const double half = ellipse_half_width(g, y);
  const double dx = half + ellipse_circle_gap(g, y, half, circle_at(g, y).c) / 2;
  return g.lune_rays_from_top ? -arctan2(dx, y) : arctan2(y, dx);
}

// Lune: between the ellipse (r_e) and the circle (r_c), angles 0..phi_l; the angular
// density (r_c^2 - r_e^2)/2 vanishes at the cusp phi_l.
// f' = (r_c^2 - r_e^2)/2, f'' = r_c r_c' - r_e r_e', f''' = r_c'^2 + r_c r_c'' - r_e'^2 -
// r_e r_e'' (taylor_step), with k = xe cos / sqrt(1 - xe^2 sin^2) and q = cos^2 +
// sin^2(beta) sin^2: r_c' = xe sin (1 - k), r_c'' = xe cos (1 - k) + xe^2 sin^2 (1 - xe^2) /
// (1 - xe^2 sin^2)^(3/2), r_e' = r_e sin cos cos^2(beta) / q and r_e'' = r_e cos^2(beta)
// (3 cos^2(beta) (sin cos / q)^2 + (cos^2 - sin^2) / q); f' from the ray.
NUSSELT_HOST_DEVICE NUSSELT_INLINE void lune_ray_derivatives(const CapGeometry& g, const LuneRay& l,
                                                             double* dd, double* ddd) {
  const double st = l.sin_t, ct = l.cos_t, cb2 = g.cos_beta * g.cos_beta;
  const double ir = 1 / (l.rc + g.xe * ct), k = g.xe * ct * ir;
  const double iq = 1 / (ct * ct + g.abs_sin_beta * g.abs_sin_beta * st * st);
  const double sc = st * ct * iq;
  const double drc = g.xe * st * (1 - k), dre = l.re * sc * cb2;
  const double d2rc = g.xe * ct * (1 - k) + sqr(g.xe * st) * g.one_minus_xe2 * (ir * ir * ir);
  const double d2re = l.re * cb2 * (3 * cb2 * sc * sc + (ct - st) * (ct + st) * iq);
  *dd = l.rc * drc - l.re * dre;
  *ddd = (drc - dre) * (drc + dre) + l.rc * d2rc - l.re * d2re;
}

// The lune's sector area between the ray Delta before the cusp ray and the cusp ray, with
// relative precision as Delta -> 0 (where lune_sector_area's L - A keeps only rounding),
// and that ray. Seen from the ellipse centre E, the region is the triangle E Q_c P less
// E Q_e P (Q_c, Q_e the ray's circle and ellipse points, P the cusp at distance r_l:
// r_l sin(Delta) (r_c - r_e) / 2) plus the circle's segment on the chord Q_c P less the
// ellipse's on Q_e P (in its unit-circle coordinates, times ax ay). The chords come from
// Delta. The circle's: Q_c - P = (r_c - r_l) u + r_l (u - u_l), u - u_l = 2 sin(Delta/2)
// (sin m, -cos m) with m = phi_l - Delta/2, and r_c - r_l in one term (no difference of
// nearly equal radii): r_c = (1 - xe^2) / (root + xe cos) and sin^2 - sin_l^2 =
// -sin(Delta) sin(2m) give r_c - r_l = -2 r_c r_l sin m (xe^2 sin(Delta) cos m / (root +
// root_l) + xe sin(Delta/2)) / (1 - xe^2). The ellipse's, in its unit circle, from the angle
// between the points (their directions there are (cos, |sin beta| sin)): a thin ellipse
// (ax -> 0) would leave (Q_e - P).x / ax all rounding. The ray's direction is the cusp's
// turned by -Delta.
struct CuspSector {
  double area;
  LuneRay ray;
};

NUSSELT_HOST_DEVICE inline CuspSector lune_sector_to_cusp(const CapGeometry& g, double delta) {
  const double rl = ::sqrt(g.dxl * g.dxl + g.yl * g.yl), cl = g.dxl / rl, sl = g.yl / rl;
  const SinCos d = sin_cos(delta), h = sin_cos(delta / 2);
  const double sm = sl * h.cos - cl * h.sin, cm = cl * h.cos + sl * h.sin;
  const LuneRay l = lune_ray_sc(g, sl * d.cos - cl * d.sin, cl * d.cos + sl * d.sin);
  const double root = l.rc + g.xe * l.cos_t, root_l = rl + g.xe * cl;
  const double drc = -2 * l.rc * rl * sm *
                     (g.xe * g.xe * d.sin * cm / (root + root_l) + g.xe * h.sin) / g.one_minus_xe2;
  const double vx = 2 * h.sin * sm * rl, vy = -2 * h.sin * cm * rl;
  const double cx = drc * l.cos_t + vx, cy = drc * l.sin_t + vy;
  const double tri = rl * d.sin * (l.width2 / (l.rc + l.re)) / 2;
  const double seg_c = circular_segment_area(::sqrt(cx * cx + cy * cy) / 2);
  // the ellipse's chord in its unit circle: the angle between the points, tan = |sin b|
  // sin(Delta) / (cos cos_l + sin^2(b) sin sin_l), half its sine N / sqrt(2 H (H + M))
  const double n = g.abs_sin_beta * d.sin;
  const double m = cl * l.cos_t + g.abs_sin_beta * g.abs_sin_beta * sl * l.sin_t;
  const double hy = ::sqrt(n * n + m * m);
  const double seg_e = g.ax * g.ay * circular_segment_area(n / ::sqrt(2 * hy * (hy + m)));
  return {tri + seg_c - seg_e, l};
}

// Near the cusp (radial_lune) the ray as its angle Delta before the cusp ray, for the area
// still to sweep: u_comp L = lune_sector_to_cusp(Delta) (in Delta, f'' changes sign). Out
// of line, as the parallel map's.
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline LuneRay
radial_lune_ray_before_cusp(const CapGeometry& g, double u_comp, double guess, int* it) {
  const Solve r = solve_increasing_curved(
      [&g](double delta, double* d, double* dd, double* ddd) {
        const CuspSector cs = lune_sector_to_cusp(g, delta);
        *d = cs.ray.width2 / 2;
        lune_ray_derivatives(g, cs.ray, dd, ddd);
        *dd = -*dd;
        return cs.area;
      },
      u_comp * g.half_lune, 0.0, g.phi_l, guess, 0.0, g.half_lune); // phi_l either naming
  *it = r.iterations;
  return lune_sector_to_cusp(g, r.x).ray;
}

NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
radial_lune(const CapGeometry& g, double s, double area, double u_comp, int* it) {
  const LuneRange range = lune_range(g);
  const double z = lune_cusp_distance_guess(g, u_comp); // as parallel_lune_height's choice
  // the angle that the distance z down the cusp's tangent (dx = z yl / xl) subtends at the
  // ellipse centre: the cusp's law in the angle before the cusp ray
  const double cusp_law = z * (g.dxl + g.yl * g.yl / g.xl) / (g.dxl * g.dxl + g.yl * g.yl);
  LuneRay l;
  if (cusp_law_is_exact(g, z)) { // the law to rounding (parallel_lune_height)
    *it = 0;
    l = lune_sector_to_cusp(g, cusp_law).ray;
  } else if (sweep_to_cusp_loses_less(g, u_comp, z)) {
    const double before = range.hi - radial_lune_guess(g, area, u_comp, z); // rounded away: the law
    l = radial_lune_ray_before_cusp(g, u_comp, before > 0 ? before : cusp_law, it);
  } else {
    const Solve r = solve_increasing_curved(
        [&g](double x, double* d, double* dd, double* ddd) {
          const LuneRay ray = lune_ray_at(g, x);
          *d = ray.width2 / 2;
          lune_ray_derivatives(g, ray, dd, ddd);
          return lune_sector_area(g, ray);
        },
        area, range.lo, range.hi, radial_lune_guess(g, area, u_comp, z), 0.0, g.half_lune);
    *it = r.iterations;
    l = lune_ray_at(g, r.x);
  }
  const double rad = ::sqrt(l.re * l.re + s * l.width2);
  return {rad * l.cos_t, rad * l.sin_t, ray_height2(rad, l.rc, l.rb, (1 - s) * l.width2)};
}

// A geometry set up without the radial map's own fields (CapGeometry::radial_left_out),
// completed in a copy: each call pays the set-up's arctangents that it left out.
NUSSELT_HOST_DEVICE inline CapGeometry with_radial_fields(const CapGeometry& g) {
  CapGeometry c = g;
  set_radial_fields(c);
  return c;
}

// Beyond the switch, the area still to sweep decides and gives the angle, counted back
// from pi: a thin ellipse (ax -> 0) makes (area - switch) / (ax ay) all rounding error.
NUSSELT_HOST_DEVICE inline PlanePoint radial_ellipse_lune(const CapGeometry& g, double s,
                                                          SweepTarget t, int* it) {
  const double rest = t.u_comp * (g.projected_solid_angle / 2);
  return rest < g.radial_switch_rest ? radial_ellipse_sector(g, s, kPi - 2 * rest / (g.ax * g.ay))
                                     : radial_circle_sector(g, s, t.area, it);
}

// The two partial configurations on a geometry whose radial fields were left out.
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
radial_partial_completed(const CapGeometry& g, double s, SweepTarget t, int* it) {
  const CapGeometry c = with_radial_fields(g);
  return c.config == Configuration::lune ? radial_lune(c, s, t.area, t.u_comp, it)
                                         : radial_ellipse_lune(c, s, t, it);
}

// The radial map's upper halves, per configuration (sweep_map's M). Only the partial
// configurations read the radial map's own fields (and complete them where the set-up
// left them out).
struct RadialHalves {
  // the sector area is linear in the scaled angle: tp = pi u
  NUSSELT_HOST_DEVICE NUSSELT_INLINE static PlanePoint whole(const CapGeometry& g, double s,
                                                             SweepTarget t, int*) {
    return radial_whole_ellipse(g, s, t);
  }
  NUSSELT_HOST_DEVICE static PlanePoint ellipse_lune(const CapGeometry& g, double s, SweepTarget t,
                                                     int* it) {
    if (g.radial_left_out) return radial_partial_completed(g, s, t, it);
    return radial_ellipse_lune(g, s, t, it);
  }
  NUSSELT_HOST_DEVICE static PlanePoint lune(const CapGeometry& g, double s, SweepTarget t,
                                             int* it) {
    if (g.radial_left_out) return radial_partial_completed(g, s, t, it);
    return radial_lune(g, s, t.area, t.u_comp, it);
  }
};

// The inverse on a geometry with the radial map's fields.
NUSSELT_HOST_DEVICE inline Vec2<double> radial_map_inverse_of(const CapGeometry& g, PlanePoint p) {
  const double y = ::fabs(p.y);
  double area = 0, s = 0;
  // ellipse+lune: beyond the ray through the tangency point (dxl, yl), the ellipse sector
  // (the point's angle about the ellipse centre above that ray's: a cross product)
  const bool sector = g.config == Configuration::ellipse || g.config == Configuration::inside ||
                      (g.config == Configuration::ellipse_lune && g.dxl * y > g.yl * p.dx &&
                       g.radial_switch_rest > 0);
  if (sector) {
    double ex = scaled_dx(g, p.dx), ey = detail::min_of(1.0, y / g.ay);
    if (ex * ex + ey * ey > 1) onto_rim(g, false, &ex, &ey); // outside by rounding
    area = g.half_lune + g.ax * g.ay / 2 * arctan2(ey, ex);
    s = ex * ex + ey * ey;
  } else if (g.config == Configuration::ellipse_lune) {
    const double r2 = p.dx * p.dx + y * y, rr = ::sqrt(r2);
    const double st = rr > 0 ? y / rr : 0, ct = rr > 0 ? p.dx / rr : 1;
    const double rc = circle_radii(g, ct).forwards;
    area = circle_sector_area(g, st, ct, rc);
    s = r2 / (rc * rc);
  } else if (g.config == Configuration::lune) {
    // s = 1 - (r_c^2 - r^2) / (r_c^2 - r_e^2), r_c - r = z^2 / (r + r_b) from the height.
    // A point the cap accepts may lie outside the lune by rounding (pdf's chord slack):
    // left of the ellipse's right rim (on a thin ellipse, x - xe is all rounding error),
    // it belongs to the rim (onto_rim); beyond the cusp (angles past phi_l), to the cusp ray.
    double ex = scaled_dx(g, p.dx), ey = detail::min_of(1.0, y / g.ay);
    double ray = lune_ray_coordinate(g, p.dx, y);
    if (ey < 1 && !(ex >= ::sqrt((1 - ey) * (1 + ey)))) {
      onto_rim(g, true, &ex, &ey);
      ray = lune_ray_coordinate(g, g.ax * ex, g.ay * ey);
    }
    const LuneRay l = lune_ray_at(g, detail::min_of(ray, lune_range(g).hi));
    const double rr = ::sqrt(p.dx * p.dx + y * y);
    area = lune_sector_area(g, l);
    s = l.width2 > 0 ? 1 - p.z2 / (rr + l.rb) * (l.rc + rr) / l.width2 : 0.5;
  } else {
    return {0.5, 0.5};
  }
  return sweep_inverse(g, area, s, p.y);
}

} // namespace detail

// (s, t) in [0,1]^2 -> point of the projected region, uniformly (Jacobian F).
NUSSELT_HOST_DEVICE NUSSELT_INLINE PlanePoint radial_map(const CapGeometry& g, double s, double t,
                                                         int* iterations = nullptr) {
  return detail::sweep_map<detail::RadialHalves>(g, s, t, iterations);
}

namespace detail {
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline Vec2<double>
radial_map_inverse_completed(const CapGeometry& g, PlanePoint p) {
  return radial_map_inverse_of(with_radial_fields(g), p);
}
} // namespace detail

// Inverse of radial_map for a point of the region: (s, t) in [0, 1]^2.
NUSSELT_HOST_DEVICE inline Vec2<double> radial_map_inverse(const CapGeometry& g, PlanePoint p) {
  if (g.radial_left_out) return detail::radial_map_inverse_completed(g, p);
  return detail::radial_map_inverse_of(g, p);
}

} // namespace nusselt
