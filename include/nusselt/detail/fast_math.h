// Inline elementary functions for the hot path, on the reduced ranges the geometry
// guarantees: no errno, no out-of-line calls, the same code on host and device. Each is
// accurate to about 1 ulp of double (tests/test_geometry.cpp, FastMath.*, measures the
// maximum error densely against long double), so the core's double results stay at the
// precision of the correctly rounded library functions they replace (docs/numerics.md);
// cube_root, for first guesses only, to 1e-14 relative.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#include "../config.h"

namespace nusselt {
namespace detail {

// fmin / fmax semantics (a NaN argument yields the other one), inlined: GCC keeps
// ::fmin and ::fmax as library calls on x86-64. CUDA has them as intrinsics.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double min_of(double a, double b) {
#if defined(__CUDA_ARCH__)
  return ::fmin(a, b);
#else
  return (b < a || a != a) ? b : a;
#endif
}
NUSSELT_HOST_DEVICE NUSSELT_INLINE double max_of(double a, double b) {
#if defined(__CUDA_ARCH__)
  return ::fmax(a, b);
#else
  return (b > a || a != a) ? b : a;
#endif
}

// -y where c holds, else y: the sign bit flipped by an exclusive or (GCC compiles the
// conditional negation to a branch, which random sample coordinates mispredict half the time).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double negate_if(bool c, double y) {
#if defined(__CUDA_ARCH__)
  return c ? -y : y;
#else
  std::uint64_t i;
  std::memcpy(&i, &y, sizeof i);
  i ^= std::uint64_t(c) << 63;
  std::memcpy(&y, &i, sizeof y);
  return y;
#endif
}

// sin(x) for |x| <= pi/4 (and a little beyond) as x + x w p(w), w = x^2: p is the Taylor
// series of (sin x - x) / (x w) economised to degree 5 by Chebyshev truncation on
// w in [0, 0.617] (tools/trig_polynomial.py, in exact rationals; it changes sin by at most
// 2^-56 relative, the degree-7 Taylor polynomial it replaces took one more multiply-add in
// the chain). The correction x w p is at most x/6: the result is within about 0.6 ulp.
// p's first two terms by Horner's rule (they carry the result's rounding), the rest in
// pairs (p_k + p_(k+1) w) joined by w^2 (Estrin's scheme): a chain of 5 multiply-adds (the
// sine is on the path of every radial sample and every step of the Kepler solve).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double sin_kernel(double x) {
  const double w = x * x, w2 = w * w;
  const double a1 = -0x1.a01a019e83622p-13 + w * 0x1.71de37962729bp-19; // p2, p3
  const double a2 = -0x1.ae600a97f7e83p-26 + w * 0x1.5e0af2759efd2p-33; // p4, p5
  const double q = a1 + w2 * a2;
  const double p = -0x1.5555555555555p-3 + w * (0x1.1111111110bb1p-7 + w * q); // p0, p1
  return x + x * w * p;
}

// 1 - cos(x) for |x| <= pi/2 without cancellation: x^2 (1/2! - x^2/4! + ...) through x^22
// (remainder x^24/24! < 1e-19 relative; the terms fall by at least x^2/12 < 0.21). As in
// sin_kernel: two Horner steps, then Estrin's scheme (7 multiply-adds in a chain, not 11).
NUSSELT_HOST_DEVICE NUSSELT_INLINE double one_minus_cos_kernel(double x) {
  const double w = x * x, w2 = w * w, w4 = w2 * w2;
  const double a1 = 1.0 / 720.0 + w * (-1.0 / 40320.0);                            // 1/6!, 1/8!
  const double a2 = 1.0 / 3628800.0 + w * (-1.0 / 479001600.0);                    // 1/10!, 1/12!
  const double a3 = 1.0 / 87178291200.0 + w * (-1.0 / 20922789888000.0);           // 1/14!, 1/16!
  const double a4 = 1.0 / 6402373705728000.0 + w * (-1.0 / 2432902008176640000.0); // 1/18!, 1/20!
  const double q = (a1 + w2 * a2) + w4 * ((a3 + w2 * a4) + w4 * (1.0 / 1124000727777607680000.0));
  return w * (0.5 + w * (-1.0 / 24.0 + w * q)); // 1/2!, 1/4!, 1/22! above
}

// 1 - cos(x) for |x| <= pi/4 (and a little beyond) as w (1/2 + w r(w)): r is the Taylor
// series of (1 - cos x - w/2) / w^2 economised to degree 5 on w in [0, 0.617]
// (tools/trig_polynomial.py: at most 2^-59 relative; the Taylor polynomial of degree 6 it
// replaces, one multiply-add more), evaluated as one_minus_cos_kernel.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double one_minus_cos_quarter_kernel(double x) {
  const double w = x * x, w2 = w * w;
  const double a1 = 0x1.6c16c16c16966p-10 + w * -0x1.a01a019f4e8a1p-16; // r1, r2
  const double a2 = 0x1.27e4fa17a6c44p-22 + w * -0x1.1eeb68b22a59fp-29; // r3, r4
  const double q = a1 + w2 * (a2 + w2 * 0x1.907d7aca02977p-37);         // r5
  return w * (0.5 + w * (-0x1.5555555555555p-5 + w * q));               // r0
}

// sin, cos and 1 - cos of one angle.
struct SinCos {
  double sin, cos, one_minus_cos;
};

// sin_cos for 0 <= x <= pi/4 (and a little beyond, where the kernels are as accurate), with
// no range test or reduction: for the guesses that lie there by construction.
NUSSELT_HOST_DEVICE NUSSELT_INLINE SinCos sin_cos_to_quarter_pi(double x) {
  const double omc = one_minus_cos_quarter_kernel(x);
  return {sin_kernel(x), 1 - omc, omc};
}

// sin, cos and 1 - cos of pi u for u in [0, 1], given u and u_comp = 1 - u, one of them
// exact and the other the rounded complement (the sweep target's u and u_comp: the radial
// map's whole-ellipse angle). The reduction is exact, by the turn's symmetries rather than
// Cody-Waite: v = min(u, 1 - u) from whichever is exact (pi u rounded near pi would leave
// sin with an absolute error of an ulp of pi), w = min(v, 1/2 - v) (1/2 - v exact for
// v >= 1/4, Sterbenz), and one kernel evaluation at pi w <= pi/4, then selects (GCC
// compiles them to jumps on u, which resolve early, a few cycles after t is loaded: bitwise
// selects without a jump measured 7-17 % slower, docs/performance.md round 14).
// sin(pi v) = sin w' or cos w' (v > 1/4), cos(pi u) = +-cos(pi v) (minus for u > 1/2), and
// 1 - cos(pi u) = the kernel's 1 - cos, 1 - sin w' (no cancellation: sin w' <= 0.71) or
// 1 + cos(pi v).
NUSSELT_HOST_DEVICE NUSSELT_INLINE SinCos sin_cos_pi(double u, double u_comp) {
  // minima as single minsd (u and u_comp are NaN together: min_of's NaN test is not needed)
  const double v = u_comp < u ? u_comp : u, w = 0.5 - v < v ? 0.5 - v : v;
  const SinCos k = sin_cos_to_quarter_pi(kPi * w);
  const bool swap = v > 0.25, back = u_comp < u;
  const double s = swap ? k.cos : k.sin, c = swap ? k.sin : k.cos; // of pi v
  const double omc = swap ? 1 - k.sin : k.one_minus_cos;           // 1 - cos(pi v)
  return {s, negate_if(back, c), back ? 1 + c : omc};
}

// For |x| <= 3.5 (every angle of the maps lies in [-pi, pi]). x is reduced by n quarter
// turns, n in {0, 1, 2}, with pi/2 split in three parts (Cody & Waite): the first two have
// 33 significant bits, so n times them and x - n P1 are exact and the reduced argument
// carries one rounding of itself, however close x lies to a multiple of pi/2. 1 - cos is
// taken from the kernel where cos x > 0.7 and as 1 + |cos x| (no cancellation) elsewhere.
NUSSELT_HOST_DEVICE NUSSELT_INLINE SinCos sin_cos(double x) {
  constexpr double P1 = 0x1.921fb544p+0, P2 = 0x1.0b4611a6p-34, P3 = 0x1.3198a2e037073p-69;
  const double a = ::fabs(x);
  if (!(a <= 3.5)) return {::sin(x), ::cos(x), 1 - ::cos(x)}; // outside the contract
  const double sign = x < 0 ? -1.0 : 1.0;
  if (a <= 0.78539816339744828) { // pi/4
    const SinCos k = sin_cos_to_quarter_pi(a);
    return {sign * k.sin, k.cos, k.one_minus_cos};
  }
  const int n = a < 2.3561944901923448 ? 1 : 2; // 3 pi/4
  const double r = ((a - n * P1) - n * P2) - n * P3;
  const double sr = sin_kernel(r), omcr = one_minus_cos_quarter_kernel(r); // |r| <= pi/4
  // x = pi/2 + r; below 1.2, 1 + sin r would lose a bit: the kernel covers it
  if (n == 1) return {sign * (1 - omcr), -sr, a <= 1.2 ? one_minus_cos_kernel(a) : 1 + sr};
  return {-sign * sr, omcr - 1, 2 - omcr}; // x = pi + r
}

// The cube root for the solvers' first guesses, to 1e-14 relative (not a correctly rounded
// cbrt, which costs glibc ~130 instructions): the exponent divided by three in the bits
// (fdlibm's constant, 5 correct bits), then two Halley steps y (y^3 + 2x) / (2y^3 + x), each
// tripling the correct bits. Arguments outside [2^-900, 2^900] (and 0, inf, NaN) take cbrt.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double cube_root(double x) {
#if defined(__CUDA_ARCH__)
  return ::cbrt(x);
#else
  if (!(x >= 0x1p-900 && x <= 0x1p900)) return ::cbrt(x);
  std::uint64_t i;
  std::memcpy(&i, &x, sizeof i);
  i = i / 3 + (std::uint64_t(715094163) << 32);
  double y;
  std::memcpy(&y, &i, sizeof y);
  for (int k = 0; k < 2; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2 * x) / (2 * y3 + x);
  }
  return y;
#endif
}

// sin_cos for |x| <= 1/16 (a sun's angular radius): the series stop at x^9 and x^10, whose
// next terms are below 2.3e-20 and 3.8e-21 relative there. Not folded into sin_cos: every
// inlined copy there would grow by it, and GCC would stop inlining elsewhere.
NUSSELT_HOST_DEVICE NUSSELT_INLINE SinCos small_angle_sin_cos(double x) {
  const double x2 = x * x;
  const double sp = -1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)));
  const double cp =
      0.5 + x2 * (-1.0 / 24 + x2 * (1.0 / 720 + x2 * (-1.0 / 40320 + x2 * (1.0 / 3628800))));
  const double omc = x2 * cp;
  return {x + x * x2 * sp, 1 - omc, omc};
}

// atan(x) for 0 <= x <= 1. Below 1/8 the odd series itself (through x^25: remainder
// x^27/27 < 1e-25 relative); above it x is reduced against c = i/8 (the nearest, or the
// one below: the reduced argument is then non-negative, no cancellation at small x) by
// atan x = atan c + atan((x - c)/(1 + x c)), |reduced| <= 1/16, with atan(c) in two parts
// (hi: the nearest double, lo: the rest). Both series' tails by Estrin's scheme (pairs of
// terms, then powers w^2, w^4, w^8 of w = x^2): the solves' evaluations wait on their
// arctangents, and Horner's rule was a chain of 12 (7) multiply-adds. The tail is scaled by
// x^3 (t^3) before it meets x, so its evaluation order moves the result by far less than
// an ulp.
NUSSELT_HOST_DEVICE inline double atan_unit(double x) {
  if (x < 0.125) {
    const double w = x * x, w2 = w * w, w4 = w2 * w2;
    const double e0 = -1.0 / 3 + w * (1.0 / 5), e1 = -1.0 / 7 + w * (1.0 / 9);
    const double e2 = -1.0 / 11 + w * (1.0 / 13), e3 = -1.0 / 15 + w * (1.0 / 17);
    const double e4 = -1.0 / 19 + w * (1.0 / 21), e5 = -1.0 / 23 + w * (1.0 / 25);
    const double p = (e0 + w2 * e1) + w4 * ((e2 + w2 * e3) + w4 * (e4 + w2 * e5));
    return x + x * w * p;
  }
  const int i = x < 0.1875 ? 1 : int(x * 8 + 0.5);
  const double c = i * 0.125;
  const double t = (x - c) / (1 + x * c); // x - c is exact (x in [c/2, 2c])
  const double t2 = t * t, t4 = t2 * t2;
  const double e0 = -1.0 / 3 + t2 * (1.0 / 5), e1 = -1.0 / 7 + t2 * (1.0 / 9);
  const double e2 = -1.0 / 11 + t2 * (1.0 / 13);
  const double p = (e0 + t4 * e1) + (t4 * t4) * (e2 + t4 * (-1.0 / 15));
  // atan(i/8) = hi + lo; a switch of constants (a read-only table once compiled, and
  // valid device code, unlike a local array, which is rebuilt on the stack at every call)
  double hi = 0, lo = 0;
  switch (i) {
  case 1:
    hi = 0x1.fd5ba9aac2f6ep-4, lo = -0x1.cd37686760c17p-59;
    break;
  case 2:
    hi = 0x1.f5b75f92c80ddp-3, lo = 0x1.8ab6e3cf7afbdp-57;
    break;
  case 3:
    hi = 0x1.6f61941e4def1p-2, lo = -0x1.c63aae6f6e918p-56;
    break;
  case 4:
    hi = 0x1.dac670561bb4fp-2, lo = 0x1.a2b7f222f65e2p-56;
    break;
  case 5:
    hi = 0x1.1e00babdefeb4p-1, lo = -0x1.928df287a668fp-58;
    break;
  case 6:
    hi = 0x1.4978fa3269ee1p-1, lo = 0x1.2419a87f2a458p-56;
    break;
  case 7:
    hi = 0x1.700a7c5784634p-1, lo = -0x1.8c34d25aadef6p-56;
    break;
  case 8:
    hi = 0x1.921fb54442d18p-1, lo = 0x1.1a62633145c07p-55;
    break;
  default:
    break;
  }
  return hi + (lo + (t + t * t2 * p));
}

// atan2(y, x) for finite arguments not both zero (anything else goes to ::atan2): the
// ratio of the smaller to the larger magnitude (at most 1), then the quadrant, with pi/2
// and pi in two parts so that results near them keep their low bits.
NUSSELT_HOST_DEVICE inline double arctan2(double y, double x) {
  constexpr double half_pi_lo = 0x1.1a62633145c07p-54, pi_lo = 0x1.1a62633145c07p-53;
  const double ax = ::fabs(x), ay = ::fabs(y);
  if (!(ax > 0 || ay > 0) || !(ax + ay <= 1.7976931348623157e308)) return ::atan2(y, x);
  double r;
  if (ay <= ax)
    r = atan_unit(ay / ax);
  else
    r = (kHalfPi - atan_unit(ax / ay)) + half_pi_lo;
  if (x < 0) r = (kPi - r) + pi_lo;
  return y < 0 ? -r : r;
}

// 1 / sqrt(l2). Within 2^-20 of 1 (the squared length of a vector that is unit up to the
// rounding of float or double) by the series 1 - d/2 + 3 d^2/8, d = l2 - 1 exact: the
// remainder 5 |d|^3 / 16 is below 2^-61 and the result within 0.5 ulp, with no square
// root or division (one correctly rounded sqrt and a division: 1 ulp). Elsewhere 1 / sqrt.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double inverse_length(double l2) {
  const double d = l2 - 1;
  return ::fabs(d) <= 0x1p-20 ? 1 + d * (-0.5 + 0.375 * d) : 1 / ::sqrt(l2);
}

// 1 / sqrt(l2) for l2 = 1 + d known to lie within 2^-30 of 1: the pairs (sin, cos) and the
// lifted plane points, whose squared lengths are 1 up to a few ulps of their own roundings
// (docs/math.md §2). 1 - d/2 = 1.5 - l2/2 (l2/2 exact, one rounding); the series' next
// term 3 d^2/8 is below 2^-61: within 0.5 ulp with no test, no branch and two operations.
NUSSELT_HOST_DEVICE NUSSELT_INLINE double near_unit_inverse_length(double l2) {
  return 1.5 - 0.5 * l2;
}

// asin(x) for |x| <= 1 (NaN otherwise) as atan2(x, sqrt((1 - x)(1 + x))): 1 - x is exact
// where x -> 1.
NUSSELT_HOST_DEVICE inline double arcsin(double x) {
  const double c = ::sqrt((1 - x) * (1 + x));
  return c == c ? arctan2(x, c) : c;
}

} // namespace detail
} // namespace nusselt
