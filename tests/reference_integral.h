// Independent references for the tests, in long double, computed on the sphere (no plane
// geometry, no sweep areas): the cap is parametrised by polar angles about its centre,
//   w = cos(g) c + sin(g) (cos(p) u + sin(p) v),  u towards the normal, v = local +y,
// so cos(theta) = n.w = cos(g) sin(beta) + sin(g) cos(p) cos(beta). The p-integral of
// max(0, cos theta) is closed-form; the g-integral is Gauss-Legendre after a substitution
// that removes the square-root kink where a ring first touches the horizon.
#pragma once
#include <functional>

namespace reference {

using Real = long double;

// Projected solid angle F = \int_cap max(0, cos theta) dsigma.
Real projected_solid_angle(Real alpha, Real beta);

// \int over the cell g in [g0, g1], p in [p0, p1] (p in [-pi, pi]) of max(0, cos theta)
// sin(g) dg dp: the expected mass of a chi-square cell, times F.
Real cell_projected_mass(Real alpha, Real beta, Real g0, Real g1, Real p0, Real p1);

// Composite Gauss-Legendre of f over [a, b]: `panels` panels of 16 points.
Real integrate(const std::function<Real(Real)>& f, Real a, Real b, int panels);

// Polar angles (g, p) about the cap centre of a local unit direction (x, y, z); x is
// rebuilt from (y, z) when x > 0.9 so that float directions near x = 1 keep their precision.
void cap_polar(Real beta, Real x, Real y, Real z, Real* g, Real* p);

} // namespace reference
