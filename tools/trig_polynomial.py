#!/usr/bin/env python3
"""Coefficients of sin_kernel and one_minus_cos_quarter_kernel
(include/nusselt/detail/fast_math.h), in exact arithmetic.

For |x| <= pi/4 (and a little beyond: the band solver's guesses reach pi/4 (1 + 3e-7)), with
w = x^2:
  sin x     = x + x w p(w),         p(w) = sum_{k>=1} (-1)^k w^(k-1) / (2k+1)!
  1 - cos x = w (1/2 + w r(w)),     r(w) = sum_{k>=2} (-1)^(k+1) w^(k-2) / (2k)!
Each Taylor series (40 terms: the rest is below 2^-400) is economised on [0, W] by Chebyshev
truncation, as tools/gap_polynomial.py does for the sweep area (whose helpers this uses): the
sum of the dropped Chebyshev coefficients' magnitudes bounds the change of p or r, and W
times it (sin: x w dp against sin x >= 0.9 x; 1 - cos: w^2 dr against 1 - cos x >= 0.47 w)
bounds the relative change of the result, printed beside the coefficients rounded to double.

    /usr/bin/python3 tools/trig_polynomial.py          # degrees 5 (p) and 5 (r): the kernels'
    /usr/bin/python3 tools/trig_polynomial.py 6 4      # other degrees (r of degree 4: 2^-48)
"""
import math
import os
import sys
from fractions import Fraction as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gap_polynomial import to_chebyshev, to_powers  # noqa: E402

TERMS = 40
W = F(617, 1000)  # (pi/4 (1 + 1.5e-4))^2 > 0.61685 = (pi/4)^2


def p_taylor():
    return [F((-1) ** k, math.factorial(2 * k + 1)) for k in range(1, TERMS + 1)]


def r_taylor():
    return [F((-1) ** (k + 1), math.factorial(2 * k)) for k in range(2, TERMS + 2)]


def economise(name, taylor, degree, scale):
    a = to_chebyshev(taylor, W)
    bound = float(sum(abs(x) for x in a[degree + 1 :]) * W / scale)
    print(f"{name}(w) on [0, {float(W)}], degree {degree}: result changed by <= {bound:.3g} "
          f"relative (2^{math.log2(bound):.1f})")
    for j, c in enumerate(to_powers(a[: degree + 1], W)):
        print(f"  {name}{j} = {float(c).hex()}  // {float(c):.17g}")


def main():
    dp = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    dr = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    economise("p", p_taylor(), dp, F(9, 10))
    economise("r", r_taylor(), dr, F(47, 100))


if __name__ == "__main__":
    main()
