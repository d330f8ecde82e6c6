#include "reference_integral.h"

#include <cmath>
#include <vector>

namespace reference {
namespace {

const Real kPi = 3.141592653589793238462643383279502884L;

// 16-point Gauss-Legendre nodes/weights on [-1, 1], computed once by Newton on P_16.
struct GaussLegendre {
  Real x[16], w[16];
  GaussLegendre() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      Real z = std::cos(kPi * (i + 0.75L) / (n + 0.5L)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        Real p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const Real p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const Real dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-21L) break;
      }
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};

const GaussLegendre& gl() {
  static const GaussLegendre g;
  return g;
}

// sin(p) - p cos(p), exact for small p.
Real sin_minus_pcos(Real p) {
  if (std::fabs(p) > 0.25L) return std::sin(p) - p * std::cos(p);
  // p^3/3 - p^5/30 + p^7/840 - p^9/45360 + ...: sum (-1)^k p^(2k+3) 2(k+1)/(2k+3)!
  Real term = p * p * p / 3, sum = 0;
  const Real p2 = p * p;
  for (int k = 0; k < 30; ++k) {
    sum += term;
    // ratio of consecutive terms: -p^2 (k+2) / ((k+1)(2k+4)(2k+5))
    term *= -p2 * (k + 2) / ((k + 1) * Real(2 * k + 4) * Real(2 * k + 5));
  }
  return sum;
}

// \int_{p0}^{p1} max(0, a + b cos p) dp for p0 <= p1 in [-pi, pi], b >= 0, with
// the visible half-width h = acos(-a/b) given stably by the caller.
Real ring_integral(Real a, Real b, Real h, Real p0, Real p1) {
  const Real lo = std::fmax(p0, -h), hi = std::fmin(p1, h);
  if (!(hi > lo)) return 0;
  return a * (hi - lo) + b * (std::sin(hi) - std::sin(lo));
}

// Visible half-width of the ring at polar angle g: cos(p) >= -a/b.
Real half_width(Real beta, Real g) {
  const Real ab = std::fabs(beta);
  if (beta >= 0 && g <= ab) return kPi;
  if (beta < 0 && g <= ab) return 0;
  const Real root = std::sqrt(std::sin(g - ab) * std::sin(g + ab)); // sqrt(b^2 - a^2)
  const Real a = std::cos(g) * std::sin(beta);
  return beta >= 0 ? kPi - std::atan2(root, a) : std::atan2(root, -a);
}

} // namespace

Real integrate(const std::function<Real(Real)>& f, Real a, Real b, int panels) {
  const GaussLegendre& q = gl();
  Real sum = 0;
  const Real hw = (b - a) / panels / 2;
  for (int k = 0; k < panels; ++k) {
    const Real mid = a + (2 * k + 1) * hw;
    for (int i = 0; i < 16; ++i) sum += q.w[i] * f(mid + hw * q.x[i]);
  }
  return sum * hw;
}

// The g-integral with the substitution g = k + (g1 - k) v^2 on the part past the kink k.
static Real integrate_rings(Real alpha, Real beta, Real g0, Real g1,
                            const std::function<Real(Real)>& ring) {
  const Real k = std::fabs(beta);
  Real total = 0;
  if (g0 < k) total += integrate(ring, g0, std::fmin(g1, k), 8);
  const Real s = std::fmax(g0, k);
  if (g1 > s) {
    // g = k + (g1 - k) v^2, v in [sqrt((s-k)/(g1-k)), 1]
    const Real span = g1 - k;
    const Real v0 = std::sqrt((s - k) / span);
    total += integrate([&](Real v) { return ring(k + span * v * v) * 2 * span * v; }, v0, 1, 24);
  }
  (void)alpha;
  return total;
}

Real cell_projected_mass(Real alpha, Real beta, Real g0, Real g1, Real p0, Real p1) {
  const Real sb = std::sin(beta), cb = std::cos(beta);
  auto ring = [&](Real g) {
    const Real h = half_width(beta, g);
    return ring_integral(std::cos(g) * sb, std::sin(g) * cb, h, p0, p1) * std::sin(g);
  };
  return integrate_rings(alpha, beta, g0, std::fmin(g1, alpha), ring);
}

Real projected_solid_angle(Real alpha, Real beta) {
  const Real sb = std::sin(beta), cb = std::cos(beta);
  auto ring = [&](Real g) {
    const Real h = half_width(beta, g);
    if (h <= 0) return Real(0);
    const Real a = std::cos(g) * sb, b = std::sin(g) * cb;
    Real full;
    if (h >= kPi)
      full = 2 * kPi * a;
    else if (a < 0)
      full = 2 * b * sin_minus_pcos(h); // a = -b cos h: 2(a h + b sin h)
    else
      full = 2 * (a * h + b * std::sin(h));
    return full * std::sin(g);
  };
  return integrate_rings(alpha, beta, 0, alpha, ring);
}

void cap_polar(Real beta, Real x, Real y, Real z, Real* g, Real* p) {
  if (x > 0.9) x = std::sqrt((1 - y * y) - z * z); // only where it adds precision
  const Real sb = std::sin(beta), cb = std::cos(beta);
  // w - c, c = (cb, 0, sb): |w - c| = 2 sin(g/2)
  const Real dx = x - cb, dz = z - sb;
  const Real chord = std::sqrt(dx * dx + y * y + dz * dz);
  *g = 2 * std::asin(std::fmin(Real(1), chord / 2));
  const Real wu = -sb * x + cb * z; // u = (-sb, 0, cb)
  *p = std::atan2(y, wu);
}

} // namespace reference
