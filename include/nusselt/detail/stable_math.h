// Cancellation-free building blocks of the sweep areas (docs/numerics.md, docs/math.md §8).
// All in double: the core computes in double whatever the API type (config.h).
#pragma once
#include <cmath>

#include "../config.h"
#include "fast_math.h"

namespace nusselt {
namespace detail {

NUSSELT_HOST_DEVICE constexpr double sqr(double x) {
  return x * x;
}

// 1 - cos(x) = 2 sin^2(x/2), exact for tiny x (pbrt's small-angle trap).
NUSSELT_HOST_DEVICE inline double one_minus_cos(double x) {
  return sin_cos(x).one_minus_cos;
}

// x - sin(x), given sin(x) where the caller knows it. Below |x| = 1 the Taylor series  x^3/3! -
// x^5/5! + ... - x^19/19! (truncation < 1e-17 relative); above it the direct difference loses < 3
// bits. The first two terms by Horner's rule, which carry the rounding of the result (the rest
// adds at most 1/840 of it), the tail by Estrin's scheme: the lune's sweep areas wait on this
// (twice per G(y)), and Horner's rule through all nine was a chain of 9 multiply-adds.
NUSSELT_HOST_DEVICE inline double x_minus_sin(double x, double sin_x) {
  const double a = ::fabs(x);
  if (a >= 1) return x - sin_x;
  const double w = x * x, w2 = w * w, w4 = w2 * w2;
  // 1/(2k+1)! for k = 3..9 with alternating signs, in powers of w = x^2
  const double e0 = 1.0 / 5040.0 - w * (1.0 / 362880.0);                           // 1/7!, 1/9!
  const double e1 = 1.0 / 39916800.0 - w * (1.0 / 6227020800.0);                   // 1/11!, 1/13!
  const double e2 = 1.0 / 1307674368000.0 - w * (1.0 / 355687428096000.0);         // 1/15!, 1/17!
  const double q = (e0 + w2 * e1) + w4 * (e2 + w2 * (1.0 / 121645100408832000.0)); // 1/19!
  return x * w * (1.0 / 6.0 - w * (1.0 / 120.0 - w * q));                          // 1/3!, 1/5!
}

NUSSELT_HOST_DEVICE inline double x_minus_sin(double x) {
  return ::fabs(x) >= 1 ? x - sin_cos(x).sin : x_minus_sin(x, 0.0);
}

// g(y) = 1 - sqrt(1 - y^2): gap between x = 1 and the unit circle at height y.
NUSSELT_HOST_DEVICE inline double circle_gap(double y) {
  return y * y / (1 + ::sqrt((1 - y) * (1 + y)));
}

// G(y) = \int_0^y (1 - sqrt(1 - t^2)) dt, the area between x = 1 and the unit circle.
// With y = sin(phi): G = (2 phi - sin 2phi)/4 - (phi - sin phi); both terms ~ phi^3, no
// catastrophic cancellation (the closed form y - (y sqrt(1-y^2) + asin y)/2 has it).
// G(y) with the cosine c = sqrt(1 - y^2) and the angle phi = asin(y) it is computed from
// (callers that need them too take them from here, bit for bit the same values).
struct CircleGapArea {
  double c, phi, area;
};

NUSSELT_HOST_DEVICE inline CircleGapArea circle_gap_area_parts(double y) {
  const double c = ::sqrt((1 - y) * (1 + y)), phi = arctan2(y, c); // y = sin(phi)
  return {c, phi, x_minus_sin(2 * phi, 2 * y * c) / 4 - x_minus_sin(phi, y)};
}

// b_k / (2k + 3), with 1 / sqrt(1 - x) = sum b_k x^k: b_0 = 1, b_k = b_{k-1} (2k - 1) / (2k).
NUSSELT_HOST_DEVICE constexpr double segment_series_coefficient(int k) {
  double b = 1;
  for (int j = 1; j <= k; ++j) b = b * (2 * j - 1) / (2 * j);
  return b / (2 * k + 3);
}

// sum b_k q^(2k+3) / (2k+3) from k = K, given p = q^(2K+3): unrolled with literal
// coefficients, stopping when a term adds less than 1e-17 of the sum (at q = 1/4 after 14
// terms; every term is below 1/16 of the one before it).
template <int K>
NUSSELT_HOST_DEVICE NUSSELT_INLINE double segment_series(double p, double q2, double sum) {
  const double term = segment_series_coefficient(K) * p;
  sum += term;
  if constexpr (K == 20) {
    return sum;
  } else {
    if (term <= 1e-17 * sum) return sum;
    return segment_series<K + 1>(p * q2, q2, sum);
  }
}

// Area of the unit circle's segment on a chord of length 2q, (phi - sin phi) / 2 with
// phi = 2 asin(q). Its derivative in q is 2 q^2 / sqrt(1 - q^2), so below q = 1/4 it is the
// positive series 2 sum b_k q^(2k+3) / (2k+3) (no arcsine, no square root, no cancellation);
// above, from the angle.
NUSSELT_HOST_DEVICE inline double circular_segment_area(double q) {
  if (q <= 0.25) return 2 * segment_series<0>(q * q * q, q * q, 0.0);
  const double sin_phi = 2 * q * ::sqrt((1 - q) * (1 + q));
  return x_minus_sin(2 * arcsin(q), sin_phi) / 2;
}

// C_k / (2k + 1), with 1 - sqrt(1 - x) = sum C_k x^k: C_1 = 1/2, C_{k+1} = C_k (2k - 1) / (2k + 2).
// Evaluated at compile time (a literal in the unrolled series below).
NUSSELT_HOST_DEVICE constexpr double gap_series_coefficient(int k) {
  double c = 0.5;
  for (int j = 1; j < k; ++j) c = c * (2 * j - 1) / (2 * j + 2);
  return c / (2 * k + 1);
}

// The two positive series below v = 1/2 (v^2 = 1/2 for a -> 1), summed together from k = K:
//   d = sum C_k v^(2k+1) S_k / (2k + 1)   (D(y, a) / ((1 - a^2) a^3), from k = 2)
//   g = sum C_k v^(2k+1) / (2k + 1)       (G(v) less its first term v^3 / 6)
// given p = v^(2K+1), sk = S_K (S_{k+1} = 1 + a^2 S_k) and the next term's p1 = p v^2,
// sk1 = S_{K+1}, unrolled with the coefficients as literals: no division in the loop (two
// per term had made it throughput-bound). The even and the odd terms are two independent
// chains, each stepping by two terms (p v^4 and S_{k+2} = (1 + a^2) + a^4 S_k), with sums of
// their own: the solves' evaluations wait on this loop, and one chain of S_{k+1} = 1 + a^2 S_k
// took a multiply and an add per term.
// Stops when an odd term adds less than 1e-17 of the even terms' d (at most half of d, so
// at most one pair more than a test against the whole sum); g's terms, relative to
// g >= v^3 / 6, are then smaller still (by S_k 40 / (6 v^2) >= 13). v <= 1/2 needs at most
// 29 terms, v^2 <= 1/2 (lune_sweep, a -> 1) 53; k = 63 is never reached.
struct GapSeries {
  double d, g;
};

// The step of both chains by two terms.
struct GapSeriesStep {
  double v4, b, a4; // v^4, 1 + a^2, a^4
};

template <int K>
NUSSELT_HOST_DEVICE NUSSELT_INLINE GapSeries gap_series(double p, double sk, double p1, double sk1,
                                                        const GapSeriesStep& st, GapSeries even,
                                                        GapSeries odd) {
  constexpr double c = gap_series_coefficient(K), c1 = gap_series_coefficient(K + 1);
  const double term = c * p, term1 = c1 * p1, dterm1 = term1 * sk1;
  even.d += term * sk;
  even.g += term;
  odd.d += dterm1;
  odd.g += term1;
  if constexpr (K + 1 >= 63) {
    return {even.d + odd.d, even.g + odd.g};
  } else {
    if (dterm1 <= 1e-17 * even.d) return {even.d + odd.d, even.g + odd.g};
    return gap_series<K + 2>(p * st.v4, st.b + st.a4 * sk, p1 * st.v4, st.b + st.a4 * sk1, st, even,
                             odd);
  }
}

// Both series from k = 2 for v <= 1/2 and a2 = a^2. One out-of-line copy: the unrolled loop
// inlined into every sweep area grew the unit past GCC's inlining limits (sample() and the
// normal's set-up went out of line, +18 % instructions on the whole ellipse).
NUSSELT_HOST_DEVICE NUSSELT_NOINLINE inline GapSeries gap_series_sums(double v, double a2) {
  const double v2 = v * v, p = v2 * v2 * v; // v^5: k = 2, S_2 = 1
  return gap_series<2>(p, 1, p * v2, 1 + a2, {v2 * v2, 1 + a2, a2 * a2}, {0, 0}, {0, 0});
}

// h(w) = (G(v) - v^3/6) / v^5 at w = v^2 in [0, 1/4] (the series g above divided by v^5):
// the degree-12 polynomial of its Taylor series economised on that interval by Chebyshev
// truncation (tools/gap_polynomial.py, in exact rationals: truncation error below 2^-55.8 of
// h). The first two terms by Horner's rule, which carry the rounding of the result (the
// first is h(0) = 1/40, the rest add at most 10 %: h(1/4) = 0.02755), the rest by Estrin's
// scheme: a chain of 7 multiply-adds.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double gap_polynomial(double w) {
  const double w2 = w * w, w4 = w2 * w2;
  const double e1 = 0x1.1c71c71c8ee88p-8 + w * 0x1.45d174494fa39p-9;    // p2, p3
  const double e2 = 0x1.9d89df9378cfdp-10 + w * 0x1.1998df9e30efap-10;  // p4, p5
  const double e3 = 0x1.93dc92d8dd78fp-11 + w * 0x1.2bf360df7b017p-11;  // p6, p7
  const double e4 = 0x1.e00bb2753710dp-12 + w * 0x1.146064e3c4221p-12;  // p8, p9
  const double e5 = 0x1.2bb49856787a5p-11 + w * -0x1.96403b2f612cep-12; // p10, p11
  const double q = (e1 + w2 * e2) + w4 * ((e3 + w2 * e4) + w4 * (e5 + w2 * 0x1.c5113255843acp-11));
  return 0x1.999999999999ap-6 + w * (0x1.2492492492385p-7 + w * q); // p0, p1
}

// h(w) for w in [1/4, 1/2] (v up to 1/sqrt(2)), in powers of u = w - 1/4: degree 14
// (tools/gap_polynomial.py 14 1/4 1/2; truncation below 2^-57.2 of h), evaluated as above
// (the first term is h(1/4), the rest add at most 13 %: h(1/2) = 0.03101).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double gap_polynomial_upper(double w) {
  const double u = w - 0.25, u2 = u * u, u4 = u2 * u2;                // u exact (Sterbenz)
  const double e1 = 0x1.cc63a8b5c34ebp-8 + u * 0x1.4d72c111d6d7bp-8;  // p2, p3
  const double e2 = 0x1.0f61d9996d955p-8 + u * 0x1.de5cc76fa07bdp-9;  // p4, p5
  const double e3 = 0x1.bebe1591fcd92p-9 + u * 0x1.b2ce462e0eb7ep-9;  // p6, p7
  const double e4 = 0x1.c2cda00d08de6p-9 + u * 0x1.70d34aebad46ap-9;  // p8, p9
  const double e5 = 0x1.ee3a44be5c9f5p-8 + u * -0x1.775355e252a0ap-7; // p10, p11
  const double e6 = 0x1.7ad032a6b38bap-5 + u * -0x1.0b3439c6e0ddcp-4; // p12, p13
  const double q =
      (e1 + u2 * e2) + u4 * ((e3 + u2 * e4) + u4 * ((e5 + u2 * e6) + u4 * 0x1.0718624a7ba2ap-4));
  return 0x1.c35fca221dfd9p-6 + u * (0x1.7f10092f52ee1p-7 + u * q); // p0, p1
}

// A polynomial's values at x and y and its divided difference d = (p(x) - p(y)) / (x - y),
// carried together through Estrin's scheme (x, y >= 0 and coefficients of one sign: every
// operation adds positive terms, so d is computed without the difference it stands for).
struct DividedValues {
  double x, y, d;
};

// a + t^m b, given t^m as {x^m, y^m, (x^m - y^m) / (x - y)}: the product rule
// (t^m b)[x, y] = x^m b[x, y] + (t^m)[x, y] b(y).
NUSSELT_HOST_DEVICE NUSSELT_INLINE DividedValues estrin_step(const DividedValues& a,
                                                             const DividedValues& b,
                                                             const DividedValues& m) {
  return {a.x + m.x * b.x, a.y + m.y * b.y, a.d + m.x * b.d + m.d * b.y};
}

// c0 + c1 t at x and y, with its divided difference c1.
NUSSELT_HOST_DEVICE NUSSELT_INLINE DividedValues linear_pair(double c0, double c1, double x,
                                                             double y) {
  return {c0 + c1 * x, c0 + c1 * y, c1};
}

// (t^m)^2 from t^m: (x^2m - y^2m) / (x - y) = (t^m)[x, y] (x^m + y^m).
NUSSELT_HOST_DEVICE NUSSELT_INLINE DividedValues square_power(const DividedValues& m) {
  return {m.x * m.x, m.y * m.y, m.d * (m.x + m.y)};
}

// h(w) and q = (h(w) - s h(s w)) / (1 - s) = h(w) + s w h[w, s w] for w in [0, 1/4] and s in
// [0, 1], with h of degree 14 (tools/gap_polynomial.py 14: truncation below 2^-63.9 of h, so
// that its divided difference, which Chebyshev truncation makes ~2^8 times less accurate
// than its values, stays at q's rounding: tools/gap_difference_check.py). q is D(y, a) /
// ((1 - a^2) a^3 v^5) with s = a^2: the series sum C_k v^(2k+1) S_k / (2k+1) of
// gap_series_sums in 15 fixed terms (up to 29 there) and without its 1 - a^2 cancelling,
// unlike h(w) - a^2 h(a^2 w) (gap_polynomial).
struct GapDifference {
  double h, q;
};

NUSSELT_HOST_DEVICE NUSSELT_INLINE GapDifference gap_polynomial_difference(double w, double s) {
  const double x = w, y = s * w;
  const DividedValues t2{x * x, y * y, x + y}, t4 = square_power(t2), t8 = square_power(t4);
  const DividedValues e0 = linear_pair(0x1.999999999999ap-6, 0x1.2492492492491p-7, x, y);
  const DividedValues e1 = linear_pair(0x1.1c71c71c71f8dp-8, 0x1.45d1745ce9fb5p-9, x, y);
  const DividedValues e2 = linear_pair(0x1.9d89d8b31cd8ap-10, 0x1.1999968343580p-10, x, y);
  const DividedValues e3 = linear_pair(0x1.93c456f4e03abp-11, 0x1.2d041cb1c919ep-11, x, y);
  const DividedValues e4 = linear_pair(0x1.cfe274cdb44cfp-12, 0x1.664dbb4e645d8p-12, x, y);
  const DividedValues e5 = linear_pair(0x1.4da5567afd6f4p-12, 0x1.392bdcb5a3013p-14, x, y);
  const DividedValues e6 = linear_pair(0x1.456d8ec1d1f31p-11, -0x1.3419f88454317p-11, x, y);
  const DividedValues e7{0x1.a984a22510feap-11, 0x1.a984a22510feap-11, 0};
  const DividedValues f0 = estrin_step(e0, e1, t2), f1 = estrin_step(e2, e3, t2);
  const DividedValues f2 = estrin_step(e4, e5, t2), f3 = estrin_step(e6, e7, t2);
  const DividedValues p = estrin_step(estrin_step(f0, f1, t4), estrin_step(f2, f3, t4), t8);
  return {p.x, p.x + y * p.d};
}

// h(w) for w in [0, 1/2], from the polynomial of its half.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double gap_polynomial_to_half(double w) {
  return w <= 0.25 ? gap_polynomial(w) : gap_polynomial_upper(w);
}

// G(y) alone: y^3/6 + y^5 h(y^2) up to y^2 = 1/2 (positive terms, no arctan), above it the
// closed form of circle_gap_area_parts.
NUSSELT_HOST_DEVICE inline double circle_gap_area(double y) {
  const double w = y * y;
  if (w <= 0.5) return y * w / 6 + w * w * y * gap_polynomial_to_half(w);
  return circle_gap_area_parts(y).area;
}

// D(y, a) = a^3 G(y/a) - G(y), 0 <= y <= a <= 1, is the difference of two nearly equal areas
// when y << a or a -> 1. Its Taylor series
//   D = (1 - a^2) a^3 sum_{k>=2} C_k v^(2k+1) S_k / (2k+1),  v = y/a,
// with 1 - sqrt(1 - x) = sum C_k x^k and S_k = 1 + a^2 + ... + a^(2k-4), has only positive
// terms (gap_series_sums); lune_sweep (cap_geometry.h) takes it, or the polynomial form of the
// same sum, where it can, and the closed form a^3 G(v) - G(y) elsewhere. Here, for a -> 1
// (1 - a^2 <= 1/4) above v = 1/2: a regrouping in which every term carries the factor
// 1 - a^2, given gv = G(v) with its cosine and angle (circle_gap_area_parts(v)), which the
// lune's sweep area needs as well: one arctan for both.
NUSSELT_HOST_DEVICE inline double
scaled_circle_gap_area_difference_near_one(double a, double one_minus_a2, double v,
                                           const CircleGapArea& gv) {
  if (!(one_minus_a2 > 0)) return 0; // a = 1: the two areas coincide
  // with G(u) = sin p - sin(2p)/4 - p/2 (u = sin p), every difference below is O(1 - a^2):
  // a^2 c_v - c_y = -(1-a^2)(1 + a^2 - a^2 v^2)/(a^2 c_v + c_y), 1 - a^3 =
  // (1-a^2)(1+a+a^2)/(1+a), asin(v) - asin(a v) = asin(v (1 - a^2) / (c_y + a c_v)).
  const double e = one_minus_a2, a2 = a * a;
  // c_y = sqrt(1 - a^2 v^2) = sqrt(c_v^2 + v^2 (1 - a^2)): consistent with c_v even when a
  // rounds to 1 while 1 - a^2 does not.
  const double cv = gv.c, cy = ::sqrt(cv * cv + v * v * e);
  return e * (-a * v + a * v * (1 + a2 - a2 * v * v) / (2 * (a2 * cv + cy)) +
              (1 + a + a2) / (2 * (1 + a)) * gv.phi) -
         arcsin(v * e / (cy + a * cv)) / 2;
}

// Result of a one-dimensional inversion, with the work it took (tests bound it).
struct Solve {
  double x;
  int iterations;
};

constexpr int kMaxSolveIterations = 100;
// Both solves stop when the step (or the bracket) is below 8 ulp of double.
constexpr double kSolveStop = 8 * 2.220446049250313e-16;
// ... or when a step leaves the bracket from an f(x) within 64 ulps of the target (f's own
// rounding: the sweep areas measured within 36 ulps, docs/numerics.md).
constexpr double kResidualStop = 64 * 2.220446049250313e-16;

// Converged without one more evaluation: steps at least quadratically convergent (each
// at most 2^-10 of the one before) predict the error left after the step h_n as
// C h_n^2 with C = h_n / h_(n-1)^2 (Newton's model; taylor_step's higher orders converge
// faster still, but a wrong f'' makes them quadratic again: Newton's model is the safe one).
// When that is below 1/16 ulp of x there is nothing left to compute: the evaluation that
// would only confirm a sub-ulp step is skipped. prev is the previous step (0: none, or a
// fallback).
NUSSELT_HOST_DEVICE inline bool converged_by_prediction(double step, double prev, double x) {
  const double r = step / prev;
  return prev > 0 && r <= 0x1p-10 && step * r * r <= 0x1p-56 * ::fabs(x);
}

// The bracket of a solve, with f - target at its ends (r_lo < 0 < r_hi; r_hi may be
// infinite where f(hi) is not known).
struct Bracket {
  double lo, hi, r_lo, r_hi;
};

// Where a step left the bracket: false position, the secant through the bracket's ends,
// whose residuals are known (a root within rounding of an end, where every Newton step
// overshoots that end, is then one step away, not the ~20 bisections that would close the
// bracket on it); after a false position whose Newton step left the bracket again, or
// where f(hi) is not known, the midpoint (false position alone can stall at one end).
NUSSELT_HOST_DEVICE inline double fallback_point(const Bracket& b, bool bisect) {
  const double mid = b.lo + (b.hi - b.lo) / 2;
  if (bisect) return mid;
  const double xs = b.lo - b.r_lo * ((b.hi - b.lo) / (b.r_hi - b.r_lo));
  return xs >= b.lo && xs <= b.hi ? xs : mid; // also catches r_hi = inf and NaN
}

// The end of a step of both solves, from x to the proposed xn inside the bracket b already
// shrunk by f(x): done (result x) when the step is below 8 ulp (the result is then at
// rounding level), when the steps so far predict an error below 1/16 ulp after this one, or
// when the bracket has closed, or when xn left the bracket from an f(x) within f's own
// rounding of the target (at_rounding: f is too flat there, f' -> 0 at a cusp, for its
// rounding to tell x apart to 8 ulps; its noise drove the step, and the steps that
// followed would only chase it until the bracket closed, up to ~50 evaluations near a
// lune's cusp: x is a root to the precision of f); else the next point (xn, or
// fallback_point where xn left the bracket) and the step length for the next prediction
// (0 after a fallback).
struct StepEnd {
  bool done;
  double x;
};

// The last step's length (0: none yet, or a fallback) and whether the last point was a
// fallback_point.
struct LastStep {
  double length;
  bool fell_back;
};

NUSSELT_HOST_DEVICE NUSSELT_INLINE StepEnd end_of_step(double x, double xn, const Bracket& b,
                                                       bool at_rounding, LastStep* prev) {
  const double h = ::fabs(xn - x);
  if (h <= kSolveStop * ::fabs(x)) return {true, min_of(b.hi, max_of(b.lo, xn))};
  const bool left = !(xn > b.lo && xn < b.hi);
  if (left) {
    xn = fallback_point(b, prev->fell_back); // also catches d == 0 and NaN
    *prev = {0, true};
  } else if (converged_by_prediction(h, prev->length, xn)) {
    return {true, xn};
  } else {
    *prev = {h, false};
  }
  if (!(b.hi - b.lo > kSolveStop * ::fabs(xn))) return {true, xn}; // bracket closed
  if (left && at_rounding) return {true, x};
  return {false, xn};
}

// The step from x to the root of the cubic Taylor model of f - target at x, r + f' d +
// f'' d^2 / 2 + f''' d^3 / 6 = 0, by series reversion in the Newton step h = -r / f':
// d = h (1 - a h + (2 a^2 - b) h^2), a = f'' / (2 f'), b = f''' / (6 f'): fourth-order
// convergence (third with f''' = 0; Newton's with f'' = f''' = 0), one division. The
// derivatives only shape the step (poor ones cost steps, never accuracy): a correction
// factor outside (1/2, 3/2), or not finite, is not trusted, and the step is Newton's.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double taylor_step(double r, double d1, double d2, double d3) {
  const double inv = 1 / d1, h = -r * inv;
  const double a = d2 * inv * 0.5, b = d3 * inv * (1.0 / 6);
  const double corr = (1 - a * h) + (2 * a * a - b) * (h * h);
  return corr > 0.5 && corr < 1.5 ? h * corr : h;
}

// Solve f(x) = target for an increasing f on [lo, hi] with Newton's method (or its
// higher-order forms, taylor_step) inside a bracket that shrinks at every step; a step
// leaving the bracket is replaced by false position or bisection (fallback_point), so it
// cannot cycle. Stops when the step is below 8 ulp of x: the result is at double precision,
// not at a tolerance. fn(x, &f', &f'', &f''') returns f(x), the higher derivatives left 0
// where not known.
// f_lo = f(lo) and f_hi = f(hi) when known: targets at or beyond them return the end
// point at once (where f' vanishes, e.g. at a cusp, Newton would only crawl there).
template <class Fn>
NUSSELT_HOST_DEVICE inline Solve solve_increasing_curved(const Fn& fn, double target, double lo,
                                                         double hi, double x, double f_lo = 0,
                                                         double f_hi = 1.0 / 0.0) {
  if (!(target > f_lo)) return {lo, 0};
  if (!(target < f_hi)) return {hi, 0};
  if (!(x > lo && x < hi)) x = lo + (hi - lo) / 2;
  Bracket b{lo, hi, f_lo - target, f_hi - target};
  LastStep prev{0, false};
  const double residual_stop = kResidualStop * target; // target > f_lo >= 0
  for (int i = 1; i <= kMaxSolveIterations; ++i) {
    double d1 = 0, d2 = 0, d3 = 0;
    const double r = fn(x, &d1, &d2, &d3) - target;
    if (r == 0) return {x, i};
    if (r < 0)
      b.lo = x, b.r_lo = r;
    else
      b.hi = x, b.r_hi = r;
    const double xn = x + taylor_step(r, d1, d2, d3);
    const StepEnd e = end_of_step(x, xn, b, ::fabs(r) <= residual_stop, &prev);
    if (e.done) return {e.x, i};
    x = e.x;
  }
  return {x, kMaxSolveIterations};
}

} // namespace detail
} // namespace nusselt
