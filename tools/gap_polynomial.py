#!/usr/bin/env python3
"""Coefficients of gap_polynomial (include/nusselt/detail/stable_math.h), in exact arithmetic.

h(w) = sum_{k>=2} c_k w^(k-2), c_k = C_k / (2k + 1), 1 - sqrt(1 - x) = sum_k C_k x^k, so that
G(v) - v^3/6 = v^5 h(v^2) (G: the area between x = 1 and the unit circle). The Taylor series
(400 terms: the remainder is below 2^-400 on the intervals) is economised on an interval of w
by Chebyshev truncation: expanded in the Chebyshev polynomials of the interval, the terms
past the degree dropped, and converted back to powers of w - w0, all in rationals. The sum of
the dropped coefficients' magnitudes bounds the truncation error; relative to h >= h(w0) it
is printed with the coefficients rounded to double.

    /usr/bin/python3 tools/gap_polynomial.py                 # [0, 1/4], degree 12
    /usr/bin/python3 tools/gap_polynomial.py 16 1/4 1/2      # [1/4, 1/2], degree 16
"""
import math
import sys
from fractions import Fraction as F

TERMS = 400


def taylor():
    c, out = F(1, 2), []  # C_1
    for k in range(1, TERMS + 2):
        if k >= 2:
            out.append(c / (2 * k + 1))
        c = c * (2 * k - 1) / (2 * k + 2)
    return out[:TERMS]


def chebyshev_monomials(n):
    t = [[F(1)], [F(0), F(1)]]
    for m in range(2, n + 1):
        a = [F(0)] + [2 * x for x in t[m - 1]]
        b = t[m - 2] + [F(0)] * (len(a) - len(t[m - 2]))
        t.append([x - y for x, y in zip(a, b)])
    return t[: n + 1]


def shifted(p, w0):
    """Coefficients in u = w - w0 of p(w)."""
    q = [F(0)] * len(p)
    for j, c in enumerate(p):
        for i in range(j + 1):
            q[i] += c * math.comb(j, i) * w0 ** (j - i)
    return q


def to_chebyshev(p, width):
    """Chebyshev coefficients in t of p(u), u = width (1 + t) / 2."""
    n = len(p) - 1
    q = [F(0)] * (n + 1)
    for j, c in enumerate(p):
        s = c * (width / 2) ** j
        for i in range(j + 1):
            q[i] += s * math.comb(j, i)
    a = [F(0)] * (n + 1)
    for i, c in enumerate(q):  # t^i = 2^(1-i) sum_k binom(i, k) T_(i-2k), T_0 with half weight
        for k in range(i // 2 + 1):
            m = i - 2 * k
            a[m] += c * F(math.comb(i, k), 2**i) * (1 if m == 0 else 2)
    return a


def to_powers(a, width):
    t = chebyshev_monomials(len(a) - 1)
    q = [F(0)] * len(a)
    for m, c in enumerate(a):
        for i, x in enumerate(t[m]):
            q[i] += c * x
    p = [F(0)] * len(a)
    for i, c in enumerate(q):  # t = 2 u / width - 1
        for j in range(i + 1):
            p[j] += c * math.comb(i, j) * (2 / width) ** j * (-1) ** (i - j)
    return p


def main():
    degree = int(sys.argv[1]) if len(sys.argv) > 1 else 12
    w0 = F(sys.argv[2]) if len(sys.argv) > 2 else F(0)
    w1 = F(sys.argv[3]) if len(sys.argv) > 3 else F(1, 4)
    h = shifted(taylor(), w0)
    a = to_chebyshev(h, w1 - w0)
    bound = sum(abs(x) for x in a[degree + 1 :]) / h[0]  # h[0] = h(w0), h increasing
    print(f"[{w0}, {w1}], powers of w - {w0}, degree {degree}: truncation <= {float(bound):.3g} "
          f"of h (2^{math.log2(float(bound)):.1f})")
    for j, c in enumerate(to_powers(a[: degree + 1], w1 - w0)):
        print(f"  p{j} = {float(c).hex()}  // {float(c):.17g}")


if __name__ == "__main__":
    main()
