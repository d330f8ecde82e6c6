#!/usr/bin/env python3
"""Coefficients of the ellipse band's initial guesses (include/nusselt/parallel_map.h).

The parallel map's ellipse band solves 2 phi + sin 2 phi = c for phi in [0, pi/2]:
  * below c = pi/2 + 1 (phi <= pi/4): phi = c P(c^2), P of degree 8;
  * above, psi = pi/2 - phi solves 2 psi - sin 2 psi = m = pi - c, a cube root at m = 0:
    psi = q Q(q^2) with q = (3m/4)^(1/3), Q of degree 4.
P and Q interpolate phi / c and psi / q at the Chebyshev points of their interval of c^2 and
q^2 (50-digit arithmetic); the script prints them rounded to double and the largest relative
error of the guess over a dense grid (which the one Halley step then cubes).

    /usr/bin/python3 tools/band_guess.py          # needs python3-mpmath
"""
import mpmath as mp

mp.mp.dps = 50
SWITCH = mp.pi / 2 + 1  # c at phi = pi/4
M_TOP = mp.pi - SWITCH  # m at psi = pi/4


def phi_of_c(c):
    return mp.findroot(lambda p: 2 * p + mp.sin(2 * p) - c, c / 4)


def psi_of_m(m):
    return mp.findroot(lambda p: 2 * p - mp.sin(2 * p) - m, mp.cbrt(3 * m / 4))


def interpolate(f, b, n):
    """Monomial coefficients of the degree-n interpolant of f at the Chebyshev points of [0, b]."""
    xs = [b / 2 + b / 2 * mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
    a = mp.matrix([[x**j for j in range(n + 1)] for x in xs])
    return [float(c) for c in mp.lu_solve(a, mp.matrix([f(x) for x in xs]))]


def horner(co, x):
    r = mp.mpf(0)
    for c in reversed(co):
        r = r * x + c
    return r


def main(points=4000):
    low = interpolate(lambda x: phi_of_c(mp.sqrt(x)) / mp.sqrt(x), SWITCH**2, 8)
    worst = max(
        abs(c * horner(low, c * c) / phi_of_c(c) - 1)
        for c in (SWITCH * (i + 1) / points for i in range(points))
    )
    print("P (phi = c P(c^2), c <= pi/2 + 1): max relative error %.3g" % worst)
    for c in low:
        print("  %.17g," % c)
    q_top2 = mp.cbrt(3 * M_TOP / 4) ** 2
    top = interpolate(lambda x: psi_of_m(4 * mp.sqrt(x) ** 3 / 3) / mp.sqrt(x), q_top2, 4)
    worst = 0
    for i in range(points):
        m = M_TOP * (i + 1) / points
        q = mp.cbrt(3 * m / 4)
        worst = max(worst, abs(q * horner(top, q * q) / psi_of_m(m) - 1))
    print("Q (psi = q Q(q^2), m <= pi/2 - 1): max relative error %.3g" % worst)
    for c in top:
        print("  %.17g," % c)


if __name__ == "__main__":
    main()
