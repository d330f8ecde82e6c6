// Geometry of a spherical cap projected onto the tangent plane (docs/math.md §2-4): the
// configurations, the fields everything the per-sample path reads is stored in, and the
// region's measures (widths, gaps, sweep and sector areas) computed from them. The set-up
// that fills the fields and decides the configuration, once per (shading point, light), is
// cap_setup.h.
#pragma once
#include <cmath>

#include "config.h"
#include "detail/stable_math.h"

namespace nusselt {

// What the visible part of the cap projects to.
enum class Configuration : unsigned char {
  invalid,      // bad input: see Status
  invisible,    // beta <= -alpha (or alpha = 0): nothing above the horizon
  ellipse,      // beta >= alpha: the whole ellipse
  ellipse_lune, // 0 <= beta < alpha: ellipse plus lune
  lune,         // -alpha < beta < 0: lune minus ellipse
  inside,       // shading point inside or on the sphere: the whole hemisphere (unit disk)
};

NUSSELT_HOST_DEVICE inline const char* configuration_name(Configuration c) {
  switch (c) {
  case Configuration::invalid:
    return "invalid";
  case Configuration::invisible:
    return "invisible";
  case Configuration::ellipse:
    return "ellipse";
  case Configuration::ellipse_lune:
    return "ellipse_lune";
  case Configuration::lune:
    return "lune";
  case Configuration::inside:
    return "inside";
  }
  return "invalid";
}

// Why a set-up was refused (Configuration::invalid). The sampling path never fails.
enum class Status : unsigned char {
  ok,
  not_finite,          // a NaN or infinite input
  alpha_out_of_range,  // alpha outside [0, pi/2]
  beta_out_of_range,   // beta outside [-pi/2, pi/2]
  nonpositive_radius,  // sphere radius <= 0 or angular radius <= 0
  degenerate_normal,   // zero-length normal
  degenerate_direction // zero-length direction to a distant light
};

NUSSELT_HOST_DEVICE inline const char* status_message(Status s) {
  switch (s) {
  case Status::ok:
    return "ok";
  case Status::not_finite:
    return "input is NaN or infinite";
  case Status::alpha_out_of_range:
    return "alpha (cap half-angle) must be in [0, pi/2]";
  case Status::beta_out_of_range:
    return "beta (elevation of the cap centre) must be in [-pi/2, pi/2]";
  case Status::nonpositive_radius:
    return "radius must be positive";
  case Status::degenerate_normal:
    return "normal has zero length";
  case Status::degenerate_direction:
    return "light direction has zero length";
  }
  return "unknown error";
}

// Plane quantities (docs/math.md §3-4), with the offsets that keep small caps exact:
// eps = 1 - xe and kappa = eps - ax never come from a subtraction of nearly equal numbers.
// No default member initialisers, so that a set-up writes each field once: CapGeometry{} is
// the invalid geometry (every field zero), and build_cap_geometry writes every field of a
// default-initialised one (a zero fill of its 256 bytes first cost ~10 % of a fully visible
// set-up and sample; tests/test_geometry.cpp checks that no field is left unwritten). The
// doubles come first and the three one-byte fields last, with no padding between doubles.
struct CapGeometry {
  // the angles (every configuration)
  double sin_alpha, cos_alpha, sin_beta, cos_beta, abs_sin_beta;
  double one_minus_cos_alpha; // 2 sin^2(alpha/2)
  double solid_angle;         // 2 pi (1 - cos alpha)
  // the visible cap's ellipse (zero where invisible)
  double xe;                       // ellipse centre x = cos(alpha) cos(beta)
  double eps;                      // 1 - xe
  double one_minus_xe2;            // 1 - xe^2
  double ax, ay;                   // semi-axes
  double cos2_alpha;               // 1 - ay^2
  double sin_alpha_minus_abs_beta; // sin(alpha - |beta|)
  double half_ellipse;             // E: half the (visible) ellipse area
  double projected_solid_angle;    // F = 2 (E + L)
  // partial visibility only (zero otherwise: clear_partial)
  double kappa;               // eps - ax = 1 - cos(alpha - |beta|): lune width at y = 0
  double ay2_minus_ax;        // ay^2 - ax = sin(alpha) (sin(alpha) - |sin(beta)|)
  double xl, yl;              // tangency point of ellipse and unit circle
  double ay2_minus_yl2;       // ay^2 - yl^2 = (sin(beta) cos(alpha) / cos(beta))^2
  double dxl;                 // xl - xe = cos(alpha) sin^2(beta) / cos(beta)
  double phi_l;               // lune: its polar angle about the ellipse centre (radial)
  double phi_l_top;           // lune: pi/2 - phi_l = atan2(dxl, yl), exact when small (radial)
  double psi_l;               // ellipse+lune: its polar angle about the origin (radial)
  double half_lune;           // L: half the lune area
  double parallel_switch;     // ellipse+lune: area of the band 0 <= y <= yl (upper half)
  double radial_switch;       // ellipse+lune: sector area up to the ray through (xl, yl)
  double radial_switch_angle; // ellipse+lune: scaled ellipse angle theta'_l of (xl, yl)
  double radial_switch_rest;  // ellipse+lune: (pi - theta'_l) ax ay / 2 beyond it
  bool lune_rays_from_top;    // lune: rays named by their angle from the vertical (radial)
  Configuration config;
  // The radial map's own fields (those marked (radial) and the radial_switch ones, which
  // only a partial configuration has: two arctangents of an ellipse+lune set-up, one of a
  // lune's) were left out, zero: a set-up for the parallel map or the cone alone. The
  // radial map then computes them for each call (cap_setup.h, set_radial_fields).
  bool radial_left_out;

  NUSSELT_HOST_DEVICE bool visible() const {
    return config != Configuration::invalid && config != Configuration::invisible;
  }
  // The angles themselves, on demand: no sampling path needs them, and the world-space
  // set-ups never compute them (their sines and cosines are the master copy).
  NUSSELT_HOST_DEVICE double alpha() const { return detail::arctan2(sin_alpha, cos_alpha); }
  NUSSELT_HOST_DEVICE double beta() const { return detail::arctan2(sin_beta, cos_beta); }
};

namespace detail {

// The unit circle at height y: c = sqrt(1 - y^2) and its offset c - xe from the ellipse
// centre. Below the tangency height of a partial configuration both come from the
// tangency point (xl^2 + yl^2 = 1): c^2 = xl^2 + (yl^2 - y^2), c - xe = (xl - xe) +
// (yl^2 - y^2)/(c + xl), exact where y -> yl -> 1 (a rounded y says little about 1 - y^2).
struct CircleAt {
  double c, to_circle;
};

NUSSELT_HOST_DEVICE NUSSELT_INLINE CircleAt circle_at(const CapGeometry& g, double y) {
  const bool partial = g.config == Configuration::ellipse_lune || g.config == Configuration::lune;
  if (partial && y <= g.yl) {
    const double d = (g.yl - y) * (g.yl + y);
    const double c = ::sqrt(g.xl * g.xl + d);
    return {c, g.dxl + d / (c + g.xl)};
  }
  const double c = ::sqrt((1 - y) * (1 + y));
  return {c, g.eps - y * y / (1 + c)};
}

// Horizontal half-width of the ellipse at height |y| <= ay.
// x_ell = (ax/ay) sqrt(ay^2 - y^2) = |sin(beta)| sqrt((ay - y)(ay + y)): ay - y is exact
// where y approaches ay, unlike 1 - (y/ay)^2.
// For large caps (ay^2 > 1/2) ay^2 - y^2 = (1 - y^2) - cos^2(alpha) instead: the rounding of
// ay = sin(alpha) near 1 would otherwise dominate ay - y. With a tangency point (partial
// visibility) ay^2 - y^2 = (ay^2 - yl^2) + (yl - y)(yl + y), exact up to the cusp y = yl,
// where x_ell(yl) = xl - xe.
NUSSELT_HOST_DEVICE inline double ellipse_half_width(const CapGeometry& g, double y) {
  const bool partial = g.config == Configuration::ellipse_lune || g.config == Configuration::lune;
  const double d2 = partial              ? g.ay2_minus_yl2 + (g.yl - y) * (g.yl + y)
                    : g.cos2_alpha < 0.5 ? (1 - y) * (1 + y) - g.cos2_alpha
                                         : (g.ay - y) * (g.ay + y);
  return g.abs_sin_beta * ::sqrt(detail::max_of(0.0, d2));
}

// cos(alpha) - cos(beta) >= 0 of a whole ellipse (beta >= alpha), without cancellation:
// (cos^2 a - cos^2 b) / (cos a + cos b) = sin(b - a) sin(b + a) / (cos a + cos b), every
// factor from the set-up's sines and cosines (sin(a - b) = 0: cos a = cos b, also where
// both cosines vanish). Only the parallel map's inverse reads it: computed there, not in
// every set-up.
NUSSELT_HOST_DEVICE inline double cos_alpha_minus_cos_beta(const CapGeometry& g) {
  const double sin_d = g.sin_alpha_minus_abs_beta;
  return sin_d < 0 ? -sin_d * (g.sin_alpha * g.cos_beta + g.cos_alpha * g.abs_sin_beta) /
                         (g.cos_alpha + g.cos_beta)
                   : 0;
}

// Gap between the ellipse's right arc and the unit circle at height y (the lune width when
// y <= yl). (sqrt(1-y^2) - xe)^2 - x_ell(y)^2 is the perfect square (cos(beta) c - cos(alpha))^2,
// c = sqrt(1 - y^2), zero at the tangency height yl; with cos(b) c - cos(a) =
// cos(b) (yl^2 - y^2) / (c + xl):
//   w = cos^2(beta) (yl - y)^2 (yl + y)^2 / ((c + xl)^2 (c - xe + x_ell(y)))
// Every factor is positive: exact up to the cusp, where the difference of the two curves
// would leave only rounding noise (and a height z = sqrt(2 w) of sqrt(noise)).
// Ellipse case (beta >= alpha, c < xl): the same square, with cos(a) - cos(b) c written as
// a sum of non-negative terms.
// half = x_ell(y) and c = sqrt(1 - y^2) are passed by callers that know them more exactly
// than a rounded y tells (near the top of a large ellipse, y -> 1).
// yl2_minus_y2 = yl^2 - y^2, passed where the caller has it without cancellation.
NUSSELT_HOST_DEVICE inline double ellipse_circle_gap(const CapGeometry& g, double y, double half,
                                                     double c, double yl2_minus_y2) {
  const double to_circle = g.eps - y * y / (1 + c); // c - xe
  // |cos(b) c - cos(a)|: ellipse case (c < xl): (cos a - cos b) + cos(b) y^2 / (1 + c), both >= 0
  const bool whole = g.config == Configuration::ellipse || g.config == Configuration::inside;
  const double num = whole ? cos_alpha_minus_cos_beta(g) + g.cos_beta * y * y / (1 + c)
                           : g.cos_beta * ::fabs(yl2_minus_y2) / (c + g.xl);
  // gap = (c - xe - x_ell) = num^2 / (c - xe + x_ell) <= c - xe + x_ell; where the ellipse
  // touches the circle (the top of a hemispherical cap) both may round to 0
  const double den = to_circle + half;
  return num > 0 && den > 0 ? detail::min_of(num * num / den, den) : 0;
}

NUSSELT_HOST_DEVICE inline double ellipse_circle_gap(const CapGeometry& g, double y, double half,
                                                     double c) {
  return ellipse_circle_gap(g, y, half, c, (g.yl - y) * (g.yl + y));
}

NUSSELT_HOST_DEVICE inline double ellipse_circle_gap(const CapGeometry& g, double y) {
  return ellipse_circle_gap(g, y, ellipse_half_width(g, y), circle_at(g, y).c);
}

// ApE(y) = ax ay I(y/ay, 1): area between x = xe and the ellipse's right arc, heights 0..y.
NUSSELT_HOST_DEVICE inline double ellipse_sweep_area(const CapGeometry& g, double y) {
  const double v = detail::min_of(1.0, y / g.ay), c = ::sqrt((1 - v) * (1 + v));
  return g.ax * g.ay * (detail::arctan2(v, c) + v * c) / 2; // (2 phi + sin 2 phi)/4, v = sin phi
}

// A(y) with v = min(1, y / ay) and G(v), which every branch computes on the way: the ellipse's
// sweep area at the same height follows from it (ellipse_sweep_area below).
struct LuneSweep {
  double area, v, gap_area; // A(y), v, G(v)
};

// ApC(y) - ApE(y): area between the ellipse's right arc and the circle, heights 0..y. As
// the integral of ellipse_circle_gap: kappa y + D(y, ay) - (ay^2 - ax) ay G(y/ay), with
// D = ay^3 G(y/ay) - G(y) (stable_math.h). The v^3 terms of the two G cancel exactly, so D is
// taken where possible from forms that never contain them (a = ay, v = y/ay, w = v^2):
// - v <= 1/2, a^2 > 1/2: D's positive series with the Taylor coefficients of h replaced by
//   those of its degree-14 polynomial, fifteen fixed terms by Estrin's scheme carried through
//   divided differences (gap_polynomial_difference), G(v) = v^3/6 + v^5 h(v^2) from the same
//   evaluation;
// - 1/2 < v, v^2 <= 1/2 where cos^2(alpha) = 1 - a^2 < 1/64: D's positive series itself,
//   G(v) = v^3/6 + sum C_k v^(2k+1)/(2k+1) from the same loop (no arctan; up to 53 terms);
// - v^2 <= 1/2 elsewhere: G(v) - v^3/6 = v^5 h(v^2) (gap_polynomial), and the series of D
//   summed in closed form: S_k = (1 - a^(2k-2)) / (1 - a^2) gives
//   D = a^3 v^5 (h(v^2) - a^2 h(a^2 v^2)); h grows with w, so the difference keeps at least
//   1 - a^2 of h(v^2): one bit for a^2 <= 1/2, two up to 3/4, six at 1 - a^2 = 1/64 (kept
//   within 6.5 ulps of A; the regrouping below, which served 1/2 < v <= 1/sqrt(2) for
//   a^2 > 3/4, cancels its O(v) terms to D's O(v^5): 145 ulps of A near a lune's cusp);
// - above, a^2 <= 3/4: the closed form a^3 G(v) - G(y), which loses up to ~7 bits
//   (tests/test_lune_area.cpp; G(y) from the polynomial where y^2 <= 1/2);
// - above, a^2 > 3/4: the regrouping of scaled_circle_gap_area_difference_near_one (up to
//   ~35 ulps of A near the cusp of a thin lune: docs/numerics.md).
constexpr double kPolynomialMinCos2 = 1.0 / 64;

NUSSELT_HOST_DEVICE inline LuneSweep lune_sweep(const CapGeometry& g, double y) {
  const double v = detail::min_of(1.0, y / g.ay);
  const double a2 = g.ay * g.ay, w = v * v, a3 = a2 * g.ay;
  if (w <= 0.5) { // a^2 w <= 1/2 too
    // D's positive sum above a^2 = 1/2 below v = 1/2, and up to w = 1/2 where the polynomial's
    // difference would lose more than six bits (a -> 1)
    if (!(a2 > 0.5 && (v <= 0.5 || g.cos2_alpha < kPolynomialMinCos2))) {
      const double v5 = w * w * v, hv = gap_polynomial_to_half(w), gv = v * w / 6 + v5 * hv;
      const double d = a3 * v5 * (hv - a2 * gap_polynomial_to_half(a2 * w));
      return {g.kappa * y + d - g.ay2_minus_ax * g.ay * gv, v, gv};
    }
    if (v <= 0.5) { // D's series as a polynomial with the same positive terms
      const GapDifference p = gap_polynomial_difference(w, a2);
      const double v5 = w * w * v, gv = v * w / 6 + v5 * p.h;
      return {g.kappa * y + g.cos2_alpha * a3 * v5 * p.q - g.ay2_minus_ax * g.ay * gv, v, gv};
    }
    if (g.cos2_alpha > 0) { // a = 1: D = 0, from the regrouping below
      const GapSeries sum = gap_series_sums(v, a2);
      const double gv = v * w / 6 + sum.g;
      return {g.kappa * y + g.cos2_alpha * a3 * sum.d - g.ay2_minus_ax * g.ay * gv, v, gv};
    }
  }
  if (g.cos2_alpha > 0.25) {
    const double gv = circle_gap_area(v);
    return {g.kappa * y + (a3 * gv - circle_gap_area(y)) - g.ay2_minus_ax * g.ay * gv, v, gv};
  }
  const CircleGapArea gv = circle_gap_area_parts(v); // one arctan for D and for the last term
  return {g.kappa * y + scaled_circle_gap_area_difference_near_one(g.ay, g.cos2_alpha, v, gv) -
              g.ay2_minus_ax * g.ay * gv.area,
          v, gv.area};
}

NUSSELT_HOST_DEVICE inline double lune_sweep_area(const CapGeometry& g, double y) {
  return lune_sweep(g, y).area;
}

// The lune's area above the height yl - sigma, up to the cusp, with relative precision as
// sigma -> 0 (where lune_sweep's L - A(y) keeps only rounding), and the width there. The
// width is (l - x_e) - (l - x_c) with l the common tangent at the cusp, so the area is
// S_e - S_c, each the area between the tangent and an arc over the heights [yl - sigma, yl]:
// for the unit circle, the triangle under the tangent (base: the gap to the tangent,
// sigma sin(D) / (x_l (c + x_l))) less the arc's segment (D - sin D) / 2, D the arc's
// angle with sin D = yl (c - x_l) + x_l sigma (no difference of nearly equal terms); for
// the ellipse the same in its unit-circle coordinates (y / ay, (x - xe) / ax), times ax ay
// (the gap times ax). S_e / S_c -> 1 + yl^2 cos^2(beta) / sin^2(beta) at the cusp: thin
// lunes (beta -> -alpha) lose the digits of that ratio, far fewer than L - A.
struct TangentArc {
  double area, gap;
};

NUSSELT_HOST_DEVICE inline TangentArc tangent_arc(double sigma, double yl, double xl) {
  const double y = yl - sigma, c = ::sqrt(xl * xl + sigma * (yl + y));
  const double dc = sigma * (yl + y) / (c + xl); // c - xl
  const double sin_d = yl * dc + xl * sigma, cos_d = c * xl + y * yl;
  const double gap = sigma * sin_d / (xl * (c + xl));
  const double d = detail::arctan2(sin_d, cos_d);
  return {(sigma * gap - detail::x_minus_sin(d, sin_d)) / 2, gap};
}

struct CuspSweep {
  double area, width;
};

NUSSELT_HOST_DEVICE inline CuspSweep lune_sweep_to_cusp(const CapGeometry& g, double sigma) {
  const TangentArc e = tangent_arc(sigma / g.ay, g.yl / g.ay, g.dxl / g.ax);
  const TangentArc c = tangent_arc(sigma, g.yl, g.xl);
  return {g.ax * g.ay * e.area - c.area, g.ax * e.gap - c.gap};
}

// ApE(y) at the height of a lune_sweep: (asin v + v sqrt(1 - v^2)) / 2 = v - G(v), with no
// arctan of its own (G <= 0.22 v: the difference keeps 78 % of v).
NUSSELT_HOST_DEVICE inline double ellipse_sweep_area(const CapGeometry& g, const LuneSweep& s) {
  return g.ax * g.ay * (s.v - s.gap_area);
}

// First guess of the height that splits off the lune area `area` (u_comp = 1 - area / L),
// as a distance z below the cusp yl (lune_cusp_distance_guess): the triangle of base yl,
// z = yl sqrt(u_comp), or, near the cusp, the cusp's own law. There ellipse and circle share
// their tangent, so the width is C z^2 with C = w''(yl) / 2 = (ax ay / (ay^2 - yl^2)^(3/2) -
// 1 / xl^3) / 2 = yl^2 cos^2(alpha) / (2 (ay^2 - yl^2) xl^3), and the area above y is
// u_comp L = C z^3 / 3: z = (3 u_comp L / C)^(1/3), taken where it lies further below the
// cusp than the triangle's (tested without the cube root; the triangle's sqrt(u_comp) law
// put the guess too close to the cusp, where f' -> 0 and Newton crawls: up to 27 steps).
// Then area / kappa where that is larger (the width is at most kappa, its value at y = 0,
// so A(y) <= kappa y: a lower bound of the root). The parallel lune starts there; the
// radial lune starts from the ray through its chord.
NUSSELT_HOST_DEVICE inline double lune_cusp_distance_guess(const CapGeometry& g, double u_comp) {
  const double z = g.yl * ::sqrt(u_comp);
  const double cusp = 6 * u_comp * g.half_lune * g.ay2_minus_yl2 * (g.xl * g.xl * g.xl);
  const double scale = g.yl * g.yl * g.cos2_alpha; // z^3 = cusp / scale on the cusp's law
  return z * z * z * scale < cusp ? cube_root(cusp / scale) : z;
}

// Whether the cusp's law is the root to rounding: its relative error is O(z / R), R the
// distance from the cusp to the nearest singularity of the width, the ellipse's top
// ay - yl (<= 1 - yl, the circle's), so the height (or the radial lune's angle) it gives
// is off by O(z^2 / R), below 2^-54 where z <= 2^-27 R; and the sweeps' own roundings
// there (the area to sweep may be subnormal, the radial lune's width keeps ~ulp / Delta^2
// of itself) would only stall the solve. (Against yl instead of R, the lunes with their
// cusp near the ellipse's top, beta -> 0, were 360 ulps off at t = 1e-21.)
NUSSELT_HOST_DEVICE inline bool cusp_law_is_exact(const CapGeometry& g, double z) {
  return !(z * (g.ay + g.yl) > 0x1p-27 * g.ay2_minus_yl2);
}

// Whether, within u_comp of the cusp (z its distance by the cusp's law), the lune's sweep
// to the cusp (lune_sweep_to_cusp, radial_map.h's lune_sector_to_cusp) loses less than the
// sweep from the bottom: within the top eighth of the area (u_comp < 1/8) L - A(y) keeps
// ~30 ulps of L, 30 / u_comp ulps of the area still to sweep (its root was 1e-6 off at
// u_comp = 1e-15, docs/numerics.md), and the sweep to the cusp loses the ratio 1 + R, R =
// sin^2(beta) / (yl^2 cos^2(beta)) = (ay^2 - yl^2) / (yl^2 cos^2(alpha)): taken where
// u_comp R < 4 (not on the thinnest lunes, whose cusp is nearly vertical: beta -> -alpha,
// yl -> 0); where z lies below x_l / 8 (with the cusp near the top of the circle, alpha ->
// pi/2, the tangent turns horizontal and S_c / (S_e - S_c) grows like sqrt(z / x_l): 15
// at z = 0.007 x_l, 150 at 0.7 x_l for alpha = 1.5707); and where the cusp's offset from
// the ellipse centre dx_l = cos(a) sin^2(b) / cos(b) is a normal number (beta ~ 1e-161
// makes it subnormal, its digits gone: the fuzzer's find).
NUSSELT_HOST_DEVICE inline bool sweep_to_cusp_loses_less(const CapGeometry& g, double u_comp,
                                                         double z) {
  return u_comp < 0.125 && u_comp * g.ay2_minus_yl2 < 4 * g.cos2_alpha * (g.yl * g.yl) &&
         8 * z <= g.xl && g.dxl > 0x1p-900;
}

// The lune's shape between the two laws, above the middle of its area (u_comp <= 1/2): z
// (1 + q Q(q, m)), q = sqrt(2 u_comp), m = (2 - k) / (3/4) with k = kappa yl / L, the width at
// the bottom over the mean width (2 for a triangle; smaller the more the lune's area lies
// near its cusp). Q, of degree 4 in (q, m), is a least-squares fit of the distance's error
// over lunes of every size (tools/lune_guess.py: median error 2-7 % of yl -> 0.15 %, which
// the fourth-order step then takes to 1e-10 or below, so that the second step's prediction
// stops the solve). Only a guess: a poor one costs steps, never accuracy, and one outside
// (0, yl) is not taken.
NUSSELT_HOST_DEVICE inline double lune_shape_distance(const CapGeometry& g, double u_comp,
                                                      double z) {
  const double q = ::sqrt(2 * u_comp), m = (2 - g.kappa * g.yl / g.half_lune) * (4.0 / 3);
  const double p0 =
      0.74529054421197738 +
      m * (3.7580929303085342 +
           m * (-10.349333686611072 + m * (3.1988720414167946 + m * -0.44328272727828866)));
  const double p1 = -1.9505429080435168 +
                    m * (-6.9555674331027459 + m * (18.131244218448209 + m * -2.5622784178720757));
  const double p2 = 1.8838195900027899 + m * (1.6058178974819906 + m * -8.2154288891839595);
  const double p3 = -0.34319147942899386 + m * 1.5843676607200226;
  const double shaped =
      z * (1 + q * (p0 + q * (p1 + q * (p2 + q * (p3 + q * -0.31249700912366196)))));
  return shaped > 0 && shaped < g.yl ? shaped : z;
}

// The height guess from z = lune_cusp_distance_guess (the maps need z for their choices
// too: one cube root per sample), shaped above the middle of the area.
NUSSELT_HOST_DEVICE inline double lune_height_guess(const CapGeometry& g, double area,
                                                    double u_comp, double z) {
  const double zs = u_comp <= 0.5 ? lune_shape_distance(g, u_comp, z) : z;
  return max_of(g.yl - zs, area / g.kappa);
}

// ArC expressed through psi, the polar angle about the origin of the circle point:
// ArC = (psi - xe sin psi)/2 = ((psi - sin psi) + eps sin psi)/2 (Kepler's equation).
NUSSELT_HOST_DEVICE inline double circle_sector_area_psi(const CapGeometry& g, double psi,
                                                         double sin_psi) {
  return (x_minus_sin(psi, sin_psi) + g.eps * sin_psi) / 2;
}

// The distances from the ellipse centre to the unit circle forwards (along angle theta) and
// backwards along one line: r_c = (1 - xe^2) / (sqrt(1 - xe^2 sin^2) + xe cos), and their
// product is 1 - xe^2 (the power of the centre), so one square root and one division give
// both, the division on the side where the sum root + xe |cos| does not cancel (xe -> 1).
struct CircleRadii {
  double forwards, backwards;
};

NUSSELT_HOST_DEVICE inline CircleRadii circle_radii(const CapGeometry& g, double cos_t) {
  const double root = ::sqrt(g.one_minus_xe2 + g.xe * g.xe * cos_t * cos_t);
  const double far = root + g.xe * ::fabs(cos_t), near = g.one_minus_xe2 / far;
  return cos_t >= 0 ? CircleRadii{near, far} : CircleRadii{far, near};
}

// Distance from the ellipse centre to the ellipse along angle theta:
// r_e = ax / sqrt(cos^2 + sin^2(beta) sin^2).
// Scaled by the larger of |cos| and |sin(beta) sin| where both are tiny (a ray near the
// vertical of an ellipse thinner than 1e-150, or one whose ax underflowed to 0: the ray
// along its vertical still meets it at ay): the squares would underflow.
NUSSELT_HOST_DEVICE inline double ellipse_radius(const CapGeometry& g, double sin_t, double cos_t) {
  // beta = 0: the ellipse is the segment |y| <= ay, met by the vertical ray only
  if (g.abs_sin_beta == 0) return cos_t == 0 ? g.ay : 0;
  const double c = ::fabs(cos_t), b = g.abs_sin_beta * ::fabs(sin_t);
  const double m = max_of(c, b);
  if (m >= 0x1p-500) return g.ax / ::sqrt(c * c + b * b);
  // ax = sin(alpha) |sin(beta)| may have lost its digits to underflow: from the factors
  return g.ay * (g.abs_sin_beta / m) / ::sqrt((c / m) * (c / m) + (b / m) * (b / m));
}

// ArC(theta): sector area from the ellipse centre to the circle, angles 0..theta, given
// r_c along theta (circle_radii).
NUSSELT_HOST_DEVICE inline double circle_sector_area(const CapGeometry& g, double sin_t,
                                                     double cos_t, double rc) {
  const double sin_psi = rc * sin_t;
  const double psi = arctan2(sin_psi, g.xe + rc * cos_t);
  return circle_sector_area_psi(g, psi, sin_psi);
}

// ArE(theta) = (ax ay / 2) atan(|sin beta| tan theta), for theta in [0, pi/2].
NUSSELT_HOST_DEVICE inline double ellipse_sector_area(const CapGeometry& g, double sin_t,
                                                      double cos_t) {
  return g.ax * g.ay / 2 * arctan2(g.abs_sin_beta * sin_t, cos_t);
}

} // namespace detail

} // namespace nusselt
