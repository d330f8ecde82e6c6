// The set-up of a CapGeometry: from the sines and cosines of the cap's angles (world space)
// or from the angles themselves (local frame), once per (shading point, light). It decides
// the configuration and computes everything the per-sample path reads (cap_geometry.h: the
// fields and the region's measures, which the set-up uses too).
#pragma once
#include <cmath>

#include "cap_geometry.h"
#include "map.h"

namespace nusselt {

// The map that samples and inverts a cap of configuration c for `map`: Map::hybrid is the
// radial map where the region holds the ellipse's centre (ellipse, ellipse+lune, inside)
// and the parallel map on a lune, where each is the cheaper (hybrid_map.h); every other
// map is itself. A set-up computes the radial map's own fields where this is Map::radial.
NUSSELT_HOST_DEVICE inline Map sampling_map(Map map, Configuration c) {
  if (map != Map::hybrid) return map;
  return c == Configuration::lune ? Map::parallel : Map::radial;
}

namespace detail {

// sin(alpha - |beta|) from sines and cosines: the sign decides the configuration (the
// local-frame set-up takes it from the exact difference of its angles instead: exact when
// small). Every other difference of nearly equal angles follows from it with no cancellation
// (build_partial_geometry).
NUSSELT_HOST_DEVICE inline double sin_difference(double sa, double ca, double sb, double cb) {
  return sa * cb - ca * ::fabs(sb);
}

// The set-up proper, in place, from the sines and cosines of valid angles (sa, ca >= 0,
// cb >= 0) and sin(alpha - |beta|), whose sign decides the configuration (one consistent
// description). A fully visible cap needs no transcendental function;
// the partial configurations compute their tangency point and areas here, once, and the
// radial map's own fields only where `map` samples them with the radial map (sampling_map;
// elsewhere CapGeometry::radial_left_out).
NUSSELT_HOST_DEVICE inline void build_partial_geometry(CapGeometry& g, Map map, double kappa);

// The radial map's own fields, zero. left_out: a partial configuration's, not computed (the
// radial map then computes them for each call); false where zero is their value.
NUSSELT_HOST_DEVICE NUSSELT_INLINE void clear_radial_fields(CapGeometry& g, bool left_out) {
  g.phi_l = g.phi_l_top = g.psi_l = 0;
  g.radial_switch = g.radial_switch_angle = g.radial_switch_rest = 0;
  g.lune_rays_from_top = false;
  g.radial_left_out = left_out;
}

// The fields of partial visibility, zero (a fully visible or invisible cap).
NUSSELT_HOST_DEVICE NUSSELT_INLINE void clear_partial(CapGeometry& g) {
  g.kappa = g.ay2_minus_ax = g.xl = g.yl = g.ay2_minus_yl2 = g.dxl = 0;
  g.half_lune = g.parallel_switch = 0;
  clear_radial_fields(g, false);
}

// Writes every field of g (which may be default-initialised: see CapGeometry), for the map
// that will sample it (the radial map's own fields only where that map reads them).
// kappa = 1 - cos(alpha - |beta|) where the caller knows it more exactly than sin_d gives it
// (the local set-up, from the exact half difference of its angles); negative: from sin_d.
NUSSELT_HOST_DEVICE NUSSELT_INLINE void build_cap_geometry(CapGeometry& g, double sa, double ca,
                                                           double sb, double cb, double sin_d,
                                                           Map map = Map::radial,
                                                           double kappa = -1) {
  g.sin_alpha = sa;
  g.cos_alpha = ca;
  g.sin_beta = sb;
  g.cos_beta = cb;
  g.abs_sin_beta = ::fabs(sb);
  g.one_minus_cos_alpha = sa * sa / (1 + ca); // 2 sin^2(alpha/2), ca >= 0
  g.solid_angle = kTwoPi * g.one_minus_cos_alpha;
  if (!(sa > 0) || (sb < 0 && !(sin_d > 0))) { // alpha = 0 or beta <= -alpha
    g.config = Configuration::invisible;
    g.xe = g.eps = g.one_minus_xe2 = g.ax = g.ay = g.cos2_alpha = 0;
    g.sin_alpha_minus_abs_beta = 0;
    g.half_ellipse = g.projected_solid_angle = 0;
    clear_partial(g);
    return;
  }
  g.xe = ca * cb;
  g.eps = g.one_minus_cos_alpha + ca * (sb * sb / (1 + cb)); // (1 - cos a) + cos a (1 - cos b)
  g.one_minus_xe2 = g.eps * (2 - g.eps);
  g.ax = sa * g.abs_sin_beta;
  g.ay = sa;
  g.cos2_alpha = ca * ca;
  g.sin_alpha_minus_abs_beta = sin_d;
  if (!(sin_d > 0)) { // beta >= alpha
    g.config = Configuration::ellipse;
    g.half_ellipse = kPi * g.ax * g.ay / 2;
    g.projected_solid_angle = 2 * g.half_ellipse;
    clear_partial(g);
    return;
  }
  build_partial_geometry(g, map, kappa);
}

// The radial map's own fields of a partial configuration, from the shared ones: the angles
// of the rays that bound its sectors. Ellipse+lune: the tangency ray's polar angle psi_l
// about the origin, the circle sector's area up to it, and its scaled ellipse angle
// theta'_l with the ellipse sector's area beyond it. Lune: the cusp ray's angle phi_l about
// the ellipse centre; the smaller of phi_l and pi/2 - phi_l from its own arctan, the larger
// as the complement (within an ulp of it, the angle being above pi/4).
NUSSELT_HOST_DEVICE inline void set_radial_fields(CapGeometry& g) {
  clear_radial_fields(g, false); // those of the other partial configuration stay zero
  if (g.config == Configuration::ellipse_lune) {
    g.psi_l = arctan2(g.yl, g.xl);
    g.radial_switch = circle_sector_area_psi(g, g.psi_l, g.yl);
    // tan(theta'_l) = (yl / ay) / (dxl / ax), dxl / ax = xl |sin b| / sin a: no division by ax
    g.radial_switch_angle = arctan2(g.yl, g.xl * g.abs_sin_beta);
    g.radial_switch_rest = (kPi - g.radial_switch_angle) * (g.ax * g.ay / 2);
  } else if (g.config == Configuration::lune) {
    g.lune_rays_from_top = g.dxl < g.yl; // phi_l > pi/4 (radial_map.h, lune_ray_at)
    if (g.lune_rays_from_top) {
      g.phi_l_top = arctan2(g.dxl, g.yl);
      g.phi_l = kHalfPi - g.phi_l_top;
    } else {
      g.phi_l = arctan2(g.yl, g.dxl);
      g.phi_l_top = kHalfPi - g.phi_l;
    }
  }
}

// Partial visibility: the ellipse touches the unit circle at (xl, +-yl). Out of line: the
// fully visible set-up stays small enough to inline.
NUSSELT_HOST_DEVICE inline void build_partial_geometry(CapGeometry& g, Map map, double kappa) {
  const double sa = g.sin_alpha, ca = g.cos_alpha, sb = g.sin_beta, cb = g.cos_beta;
  const double sin_d = g.sin_alpha_minus_abs_beta;
  g.config = sb >= 0 ? Configuration::ellipse_lune : Configuration::lune;
  // the sine and cosine of alpha + |beta| and the cosine of alpha - |beta| are sums of
  // non-negative terms (alpha + |beta| may approach pi, where the sine of a rounded sum would
  // lose digits), so every difference below is a product of accurate factors and sin_d:
  const double sin_alpha_plus_abs_beta = sa * cb + ca * g.abs_sin_beta;
  const double cos_d = ca * cb + sa * g.abs_sin_beta;
  // 1 - cos(alpha - |beta|) = sin^2 d / (1 + cos d)
  g.kappa = kappa >= 0 ? kappa : sin_d * sin_d / (1 + cos_d);
  // ay^2 - ax = sin(a) (sin(a) - |sin(b)|), sin^2 a - sin^2 b = sin(a - |b|) sin(a + |b|)
  g.ay2_minus_ax = sa * (sin_d * sin_alpha_plus_abs_beta) / (sa + g.abs_sin_beta);
  g.xl = ca / cb;
  // yl = sqrt(sin(alpha - beta) sin(alpha + beta)) / cos(beta)
  g.yl = min_of(g.ay, ::sqrt(sin_d * sin_alpha_plus_abs_beta) / cb);
  g.ay2_minus_yl2 = sqr(sb * ca / cb);
  g.dxl = ca * sb * sb / cb;
  const LuneSweep at_yl = lune_sweep(g, g.yl);
  g.half_lune = at_yl.area;
  if (g.config == Configuration::ellipse_lune) {
    g.half_ellipse = kPi * g.ax * g.ay / 2;
    // as parallel_map.h's lower_band_area at yl, bit for bit
    g.parallel_switch = g.half_lune + 2 * ellipse_sweep_area(g, at_yl);
  } else { // the lune: the ellipse below the horizon is not part of the region
    g.half_ellipse = g.parallel_switch = 0;
  }
  g.projected_solid_angle = 2 * (g.half_ellipse + g.half_lune);
  if (sampling_map(map, g.config) == Map::radial)
    set_radial_fields(g);
  else
    clear_radial_fields(g, true);
}

// Checks the angles: finite, alpha in [0, pi/2], beta in [-pi/2, pi/2]. float(pi/2) lies
// 4.4e-8 above pi/2: angles within 1e-7 of +-pi/2 are taken as +-pi/2.
NUSSELT_HOST_DEVICE inline Status check_angles(double* alpha, double* beta) {
  const double limit = kHalfPi + 1e-7;
  if (!is_finite(*alpha) || !is_finite(*beta)) return Status::not_finite;
  if (!(*alpha >= 0 && *alpha <= limit)) return Status::alpha_out_of_range;
  if (!(*beta >= -limit && *beta <= limit)) return Status::beta_out_of_range;
  *alpha = min_of(*alpha, kHalfPi);
  *beta = max_of(-kHalfPi, min_of(*beta, kHalfPi));
  return Status::ok;
}

// Local-frame set-up into g (may be default-initialised: on success every field is written;
// a refusal writes nothing): exact angles give the differences.
NUSSELT_HOST_DEVICE inline Status set_up_local(CapGeometry& g, double alpha, double beta,
                                               Map map = Map::radial) {
  const Status st = check_angles(&alpha, &beta);
  if (st != Status::ok) return st;
  const SinCos a = sin_cos(alpha), b = sin_cos(beta);
  const double d = alpha - ::fabs(beta); // exact where small
  const double h = sin_cos(d / 2).sin;   // 1 - cos d = 2 sin^2(d/2): one rounding less
  build_cap_geometry(g, a.sin, a.cos, b.sin, b.cos, sin_cos(d).sin, map, 2 * h * h);
  return st;
}

} // namespace detail

// Set-up from the local angles: alpha = cap half-angle, beta = elevation of the cap centre
// above the tangent plane. Invalid input gives Configuration::invalid and a Status.
NUSSELT_HOST_DEVICE inline CapGeometry make_cap_geometry(double alpha, double beta,
                                                         Status* status = nullptr) {
  CapGeometry g;
  const Status st = detail::set_up_local(g, alpha, beta);
  if (status) *status = st;
  if (st != Status::ok) g = CapGeometry{};
  return g;
}

// The policy for a point inside (or on) the sphere: every direction sees the light, so the
// projected maps sample the whole unit disk (the cosine-weighted hemisphere, F = pi) - the
// projection of the hemispherical cap about the normal - and the cone strategy samples the
// whole sphere of directions uniformly (solid angle 4 pi).
namespace detail {
NUSSELT_HOST_DEVICE inline void set_up_inside(CapGeometry& g) {
  build_cap_geometry(g, 1, 0, 1, 0, 0); // alpha = beta = pi/2, exactly
  g.config = Configuration::inside;
  g.one_minus_cos_alpha = 2;
  g.solid_angle = 4 * kPi;
}
} // namespace detail

NUSSELT_HOST_DEVICE inline CapGeometry make_inside_geometry() {
  CapGeometry g;
  detail::set_up_inside(g);
  return g;
}

} // namespace nusselt
