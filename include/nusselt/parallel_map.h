// The parallel map (docs/math.md §5): a horizontal line sweeps the region upward; t picks the
// height that splits off the right area, s the position along the chord.
#pragma once
#include <cmath>

#include "plane_point.h"

namespace nusselt {
namespace detail {

// sin and cos of phi, the solution of 2 phi + sin 2 phi = c in [0, pi/2]; c_comp = pi - c,
// passed separately so that c -> pi loses nothing. This is the ellipse band equation:
// 2 ApE(ay sin phi) = (ax ay / 2)(2 phi + sin 2 phi).
struct BandAngle {
  double sin_phi, cos_phi, one_minus_cos_phi;
  int iterations;
};

// The guesses (tools/band_guess.py: interpolants at Chebyshev points, Estrin's scheme; their
// accuracy only decides that one Halley step suffices). Below c = pi/2 + 1 (phi <= pi/4),
// phi = c P(c^2), relative error below 3e-7 (measured 2.90e-7).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double band_angle_guess(double c) {
  const double x = c * c, x2 = x * x, x4 = x2 * x2;
  const double e0 = 0.25000003390921527 + x * 0.005207505287846202;
  const double e1 = 0.00026369376742237425 + x * 1.1757036133683959e-05;
  const double e2 = 4.8003225952976367e-06 + x * -1.3464008363944671e-06;
  const double e3 = 3.2947001896061971e-07 + x * -3.7723544122098834e-08;
  return c * ((e0 + x2 * e1) + x4 * ((e2 + x2 * e3) + x4 * 2.0106214323342079e-09));
}

// Above, psi = pi/2 - phi solves 2 psi - sin 2 psi = m = pi - c (m <= pi/2 - 1), a cube root
// at m = 0: psi = q Q(q^2), q = (3m/4)^(1/3), relative error below 3.6e-8 (measured 3.52e-8).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double band_angle_guess_top(double m) {
  const double q = cube_root(0.75 * m), x = q * q, x2 = x * x;
  const double e0 = 1.0000000306939372 + x * 0.066663973636401669;
  const double e1 = 0.011465850855152353 + x * 0.0023628062426728148;
  return q * ((e0 + x2 * e1) + x2 * x2 * 0.00096490815529395055);
}

// One Halley step from a0 (sines sc) for f(a) = target, residual r = f(a0) - target, f' = d,
// half_ratio = f'' / (2 f'): a1 = a0 - h, h = step / (1 - e), step = r / d, e = step half_ratio.
// |e| is at most the guess's relative error times a0 |f''/(2f')| (below 3e-7, see
// solve_ellipse_band), so 1 / (1 - e) = 1 + e + e^2 leaves e^3 < 3e-20 of h: one division on
// the sample's path instead of three in a row (half_ratio's division runs beside the
// residual's). sin and cos of a1 by the addition formulas with 1 - cos h = h^2/2,
// sin h = h - h^3/6 (|h| <= 3e-7 a0: the next terms are below 4e-28 relative), each a
// correction added to sin a0 or cos a0 (one rounding).
struct RotatedAngle {
  double sin, cos, one_minus_cos; // 1 - cos from the guess's, by the same correction
};

NUSSELT_HOST_DEVICE NUSSELT_INLINE RotatedAngle halley_rotate(SinCos sc, double r, double d,
                                                              double half_ratio) {
  const double step = r / d, e = step * half_ratio, h = step + step * (e + e * e);
  const double omc = h * h / 2, sh = h - h * omc / 3;
  const double dc = sc.sin * sh - sc.cos * omc; // cos(a0 - h) - cos(a0)
  return {sc.sin - (sc.cos * sh + sc.sin * omc), sc.cos + dc, sc.one_minus_cos - dc};
}

// One Halley step, not a loop: from an error e0, Halley's step leaves K e0^3 with
// K = (f''/(2f'))^2 - f'''/(6f'). For f = 2 phi + sin 2 phi on [0, pi/4], K = (2 tan^2 phi + 1)/3
// <= 1, so the error after the step is below (3e-7)^3 phi = 2.7e-20 phi; for
// g = 2 psi - sin 2 psi, K psi^2 = (2 psi^2 cot^2 psi + psi^2)/3 <= 0.87: relative error below
// 0.87 (3.6e-8)^3. What is left is the rounding of the residual: measured 1.27 ulps in sin
// and cos of phi (relative, 2^-52) against a 113-bit root (tests/test_band.cpp).
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline BandAngle solve_ellipse_band(double c, double c_comp) {
  if (!(c > 0)) return {0, 1, 0, 0};      // bottom of the band
  if (!(c_comp > 0)) return {1, 0, 1, 0}; // top of the ellipse
  if (c <= kHalfPi + 1) {
    // f = 2 phi + sin 2 phi, f' = 4 cos^2 phi, f'' = -4 sin 2 phi: f''/(2f') = -tan phi
    const double p0 = band_angle_guess(c); // <= pi/4 (1 + 3e-7)
    const SinCos sc = sin_cos_to_quarter_pi(p0);
    const double s2 = 2 * sc.sin * sc.cos;
    const RotatedAngle p =
        halley_rotate(sc, (2 * p0 - c) + s2, 4 * sc.cos * sc.cos, -sc.sin / sc.cos);
    return {p.sin, p.cos, p.one_minus_cos, 1};
  }
  // g = 2 psi - sin 2 psi = 2 (psi - sin psi) + 2 sin psi (1 - cos psi): two terms >= 0, no
  // cancellation; g' = 4 sin^2 psi, g'' = 4 sin 2 psi: g''/(2g') = cot psi
  const double p0 = band_angle_guess_top(c_comp); // <= pi/4 (1 + 3.6e-8)
  const SinCos sc = sin_cos_to_quarter_pi(p0);
  const double r = 2 * (x_minus_sin(p0, sc.sin) + sc.sin * sc.one_minus_cos) - c_comp;
  const RotatedAngle p = halley_rotate(sc, r, 4 * sc.sin * sc.sin, sc.cos / sc.sin);
  return {p.cos, p.sin, 1 - p.sin, 1}; // phi = pi/2 - psi; sin psi <= 0.71: no cancellation
}

// The band angle of the sweep area `area` (u_comp = 1 - area / (F/2)): 2 phi + sin 2 phi =
// 2 (area - L) / (ax ay), its complement pi - c from u_comp (L = 0 for a whole ellipse).
NUSSELT_HOST_DEVICE inline BandAngle band_angle(const CapGeometry& g, double area, double u_comp,
                                                int* it) {
  const double c2 = 2 * (area - g.half_lune) / (g.ax * g.ay);
  const double c_comp = g.projected_solid_angle * u_comp / (g.ax * g.ay); // pi - c2
  const BandAngle b = solve_ellipse_band(c2, c_comp);
  *it = b.iterations;
  return b;
}

// The point of a chord across the whole ellipse at band angle phi and position w = 2s - 1:
// dx = w ax cos(phi), y = ay sin(phi), at scaled radius rho and angle tp about the centre
// with rho cos tp = w cos(phi) and 1 - rho^2 = 4 s (1 - s) cos^2(phi); its height is the sum
// of two squares (ellipse_height2) given k, the height of the rim plane's point, which each
// configuration writes in its own cancellation-free form.
NUSSELT_HOST_DEVICE inline PlanePoint band_point(const CapGeometry& g, double s, const BandAngle& b,
                                                 double k) {
  const double one_minus_rho2 = 4 * (s * (1 - s)) * (b.cos_phi * b.cos_phi);
  return {(2 * s - 1) * (g.ax * b.cos_phi), g.ay * b.sin_phi,
          ellipse_height2(g, one_minus_rho2, k)};
}

// The whole ellipse (a fully visible cap; the hemisphere seen from inside): k as
// sin(b - a) + sin(a) cos(b) (1 - w cos(phi)) with 1 - w cos(phi) = (1 - cos(phi)) +
// 2 (1 - s) cos(phi), every term >= 0 (whole_ellipse_rim_height): no square root or division
// after the band angle (the chord's gaps to the circle need three).
NUSSELT_HOST_DEVICE inline PlanePoint parallel_whole_ellipse(const CapGeometry& g, double s,
                                                             double area, double u_comp, int* it) {
  const BandAngle b = band_angle(g, area, u_comp, it);
  return band_point(g, s, b,
                    whole_ellipse_rim_height(g, b.one_minus_cos_phi + 2 * (1 - s) * b.cos_phi));
}

// Upper band of the ellipse+lune, above y = yl, where the sweep area is 2 ApE(y) + L and the
// chord spans the whole ellipse: k = cos(a) sin(b) - w sin(a) cos(b) cos(phi) as a
// difference. sin(b - a) < 0 here would make the whole ellipse's form cancel wherever
// sin(a) cos(b) (1 - w cos(phi)) is near sin(a - b) (at small beta, the whole band), while
// this difference cancels only where k itself vanishes, at the tangency point (xl, yl), an
// inherent zero of z^2. The product of the chord's gaps to the circle it replaces lost up to
// 3.4e5 ulps there beyond what the cap's angles determine (tests/test_heights.cpp,
// ParallelUpperBandHeightIsBackwardExact).
NUSSELT_HOST_DEVICE inline PlanePoint parallel_ellipse_band(const CapGeometry& g, double s,
                                                            double area, double u_comp, int* it) {
  const BandAngle b = band_angle(g, area, u_comp, it);
  return band_point(
      g, s, b, g.cos_alpha * g.sin_beta - (2 * s - 1) * (g.sin_alpha * g.cos_beta) * b.cos_phi);
}

// Ellipse+lune below y = yl: chord from the ellipse's left arc to the circle.
NUSSELT_HOST_DEVICE inline double lower_band_width(const CapGeometry& g, double y) {
  return circle_at(g, y).to_circle + ellipse_half_width(g, y);
}

// ApC(y) + ApE(y), written as lune + whole ellipse chord so that at y = yl it equals the
// switch area 2 ApE(yl) + L bit for bit (the map is continuous across the switch).
NUSSELT_HOST_DEVICE inline double lower_band_area(const CapGeometry& g, double y) {
  const LuneSweep s = lune_sweep(g, y); // the ellipse's part from the same G(v)
  return s.area + 2 * ellipse_sweep_area(g, s);
}

// The lower band's height guess: the root of the cubic Hermite model of its area, A(0) = 0,
// A'(0) = w0 = 1 - xe + ax = eps + ax (the chord at y = 0), A(yl) = P (parallel_switch) and
// A'(yl) = w1 = dxl + x_ell(yl) = 2 dxl (x_ell(yl) = |sin b| sqrt(ay^2 - yl^2) = dxl), by two
// Newton steps on the model from the linear guess yl area / P. The linear guess alone
// (the band's width taken as constant) left 54 % of the dense sweep's samples a third
// step: mean 2.40 -> 1.87. Only a guess: one outside (0, yl) starts the solve at the midpoint.
NUSSELT_HOST_DEVICE inline double lower_band_guess(const CapGeometry& g, double area) {
  const double yl = g.yl, w0 = g.eps + g.ax, p = g.parallel_switch;
  const double excess = p - w0 * yl, dw = 2 * g.dxl - w0; // beyond the constant width w0
  const double c = (dw - 2 * excess / yl) / (yl * yl),
               b = (excess - c * (yl * yl * yl)) / (yl * yl);
  double y = yl * area / p;
  for (int i = 0; i < 2; ++i)
    y -= (y * (w0 + y * (b + y * c)) - area) / (w0 + y * (2 * b + 3 * c * y));
  return y;
}

// f' = w(y) = (c - xe) + x_ell, f'' = w'(y) = -y (1 / c + sin^2(beta) / x_ell) and
// f''' = w''(y) = -(1 / c^3 + sin^2(beta) ax^2 / x_ell^3) (x_ell^2 + sin^2(beta) y^2 = ax^2):
// taylor_step's fourth-order step; as in the lune, the derivatives only shape the step.
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
parallel_lower_band(const CapGeometry& g, double s, double area, int* it) {
  const Solve r = solve_increasing_curved(
      [&g](double y, double* d, double* dd, double* ddd) {
        const CircleAt ca = circle_at(g, y);
        const double half = ellipse_half_width(g, y);
        *d = ca.to_circle + half;
        const double ic = 1 / ca.c, ie = g.abs_sin_beta * g.abs_sin_beta / half;
        const double curv = -y * (ic + ie), third = -(ic * ic * ic + ie * sqr(g.ax / half));
        *dd = curv, *ddd = third;
        return lower_band_area(g, y);
      },
      area, 0.0, g.yl, lower_band_guess(g, area), 0.0, g.parallel_switch);
  *it = r.iterations;
  const double y = r.x, half = ellipse_half_width(g, y);
  const CircleAt ca = circle_at(g, y);
  const double width = ca.to_circle + half;
  return {-half + s * width, y, (1 - s) * width * (s * width + left_gap(g, ca.c, half))};
}

// Lune: chord from the ellipse's right arc to the circle, width w(y) -> 0 at the cusp yl.
// f' = w(y) = c - xe - x_ell, f'' = w' = y (sin^2(beta) / x_ell - 1 / c), f''' = w'' =
// sin^2(beta) ax^2 / x_ell^3 - 1 / c^3 (taylor_step: only their shape, cancellation near the
// cusp costs at most a step), from the half-width x_ell and the circle's c at y.
NUSSELT_HOST_DEVICE NUSSELT_INLINE void lune_width_derivatives(const CapGeometry& g, double y,
                                                               double half, double c, double* dd,
                                                               double* ddd) {
  const double ic = 1 / c, ie = g.abs_sin_beta * g.abs_sin_beta / half;
  *dd = y * (ie - ic), *ddd = ie * sqr(g.ax / half) - ic * ic * ic;
}

// Near the cusp (parallel_lune) the height as the distance sigma below it, for the area
// still to sweep: u_comp L = lune_sweep_to_cusp(sigma), from the guess z (in sigma, f''
// changes sign). Out of line: the rare path keeps the common one's code as it was.
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline double
parallel_lune_height_below_cusp(const CapGeometry& g, double area, double u_comp, double z,
                                int* it) {
  const Solve r = solve_increasing_curved(
      [&g](double sigma, double* d, double* dd, double* ddd) {
        const CuspSweep cs = lune_sweep_to_cusp(g, sigma);
        const double y = g.yl - sigma;
        *d = cs.width;
        lune_width_derivatives(g, y, ellipse_half_width(g, y), circle_at(g, y).c, dd, ddd);
        *dd = -*dd;
        return cs.area;
      },
      u_comp * g.half_lune, 0.0, g.yl, min_of(z, g.yl - area / g.kappa), 0.0, g.half_lune);
  *it = r.iterations;
  return g.yl - r.x;
}

// The lune's height for `area`, started from lune_height_guess (its distance below the cusp
// z = lune_cusp_distance_guess); near the cusp solved below it where that loses less
// (sweep_to_cusp_loses_less), and the cusp's law itself where that is the root.
NUSSELT_HOST_DEVICE inline double parallel_lune_height(const CapGeometry& g, double area,
                                                       double u_comp, int* it) {
  const double z = lune_cusp_distance_guess(g, u_comp);
  if (cusp_law_is_exact(g, z)) { // the cusp's law to rounding
    *it = 0;
    return g.yl - z;
  }
  if (sweep_to_cusp_loses_less(g, u_comp, z))
    return parallel_lune_height_below_cusp(g, area, u_comp, z, it);
  const Solve r = solve_increasing_curved(
      [&g](double y, double* d, double* dd, double* ddd) {
        const double half = ellipse_half_width(g, y), c = circle_at(g, y).c;
        *d = ellipse_circle_gap(g, y, half, c);
        lune_width_derivatives(g, y, half, c, dd, ddd);
        return lune_sweep_area(g, y);
      },
      area, 0.0, g.yl, lune_height_guess(g, area, u_comp, z), 0.0, g.half_lune);
  *it = r.iterations;
  return r.x;
}

NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
parallel_lune(const CapGeometry& g, double s, double area, double u_comp, int* it) {
  const double y = parallel_lune_height(g, area, u_comp, it);
  const double half = ellipse_half_width(g, y), c = circle_at(g, y).c;
  const double width = ellipse_circle_gap(g, y, half, c);
  return {half + s * width, y, (1 - s) * width * (c + g.xe + half + s * width)};
}

// The parallel map's upper halves, per configuration (sweep_map's M).
struct ParallelHalves {
  NUSSELT_HOST_DEVICE static PlanePoint whole(const CapGeometry& g, double s, SweepTarget t,
                                              int* it) {
    return parallel_whole_ellipse(g, s, t.area, t.u_comp, it);
  }
  NUSSELT_HOST_DEVICE static PlanePoint ellipse_lune(const CapGeometry& g, double s, SweepTarget t,
                                                     int* it) {
    return t.area > g.parallel_switch && g.half_ellipse > 0
               ? parallel_ellipse_band(g, s, t.area, t.u_comp, it)
               : parallel_lower_band(g, s, t.area, it);
  }
  NUSSELT_HOST_DEVICE static PlanePoint lune(const CapGeometry& g, double s, SweepTarget t,
                                             int* it) {
    return parallel_lune(g, s, t.area, t.u_comp, it);
  }
};

} // namespace detail

// (s, t) in [0,1]^2 -> point of the projected region, uniformly (Jacobian F).
// t < 1/2 maps to y < 0; u = |2t - 1| sweeps the upper half. iterations, if given,
// receives the steps the one-dimensional inversion took.
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline PlanePoint
parallel_map(const CapGeometry& g, double s, double t, int* iterations = nullptr) {
  return detail::sweep_map<detail::ParallelHalves>(g, s, t, iterations);
}

namespace detail {
// s of a point on the ellipse chord at height y >= 0 (half-width half), by whichever of two
// forms rounds less:
//   (dx + half) / (2 half): half carries (ax/ay)^2 y / half times the rounding of y (large
//     near the bottom or top of the chord), dx an ulp of itself;
//   from the nearer chord end, (distance to the circle) - (gap between chord end and
//     circle): both exact, z^2 / (c -+ x) and the perfect squares of left_gap and
//     ellipse_circle_gap, so it rounds like the distance to the circle.
NUSSELT_HOST_DEVICE inline double band_position(const CapGeometry& g, const PlanePoint& p, double y,
                                                double half) {
  const double x = g.xe + p.dx, c = circle_at(g, y).c;
  const double k = g.abs_sin_beta; // ax / ay
  const double centre_error = ::fabs(p.dx) + k * k * y * y / half;
  const double to_circle = x < 0 ? c + x : c - x;
  if (!(to_circle < centre_error)) return (p.dx + half) / (2 * half);
  if (x < 0) return (p.z2 / (c - x) - left_gap(g, c, half)) / (2 * half); // z^2/(c-x) = c + x
  return 1 - (right_gap(g, p) - ellipse_circle_gap(g, y, half, c)) / (2 * half);
}
} // namespace detail

// Inverse of parallel_map for a point of the region: (s, t) in [0, 1]^2.
NUSSELT_HOST_DEVICE inline Vec2<double> parallel_map_inverse(const CapGeometry& g, PlanePoint p) {
  using namespace detail;
  const double y = ::fabs(p.y);
  double area = 0, s = 0.5;
  const bool band = g.config == Configuration::ellipse || g.config == Configuration::inside ||
                    (g.config == Configuration::ellipse_lune && y > g.yl && g.half_ellipse > 0);
  if (band) {
    const double half = ellipse_half_width(g, y);
    area = 2 * ellipse_sweep_area(g, y) + g.half_lune;
    if (half > 0) s = band_position(g, p, y, half);
  } else if (g.config == Configuration::ellipse_lune || g.config == Configuration::lune) {
    // The chord ends on the circle: s = 1 - gap / width, the gap from the height.
    const bool lune = g.config == Configuration::lune;
    area = lune ? lune_sweep_area(g, y) : lower_band_area(g, y);
    const double width = lune ? ellipse_circle_gap(g, y) : lower_band_width(g, y);
    if (width > 0) s = 1 - right_gap(g, p) / width;
  } else {
    return {0.5, 0.5};
  }
  return sweep_inverse(g, area, s, p.y);
}

} // namespace nusselt
