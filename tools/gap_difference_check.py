#!/usr/bin/env python3
"""Dense check of gap_polynomial_difference (include/nusselt/detail/stable_math.h) against mpmath.

q(w, s) = (h(w) - s h(s w)) / (1 - s) = sum_k c_(k+2) w^k (1 + s + ... + s^k), h(w) = (G(v) -
v^3/6) / v^5 at w = v^2, is D(y, a) / ((1 - a^2) a^3 v^5) with s = a^2 (docs/numerics.md). The
core evaluates h and q from the degree-14 polynomial of tools/gap_polynomial.py by Estrin's
scheme carried through divided differences; this script runs the same operations in Python's
IEEE double arithmetic (no fused multiply-adds, as the core compiles on x86-64) and compares
them with q and h summed from their Taylor series in 50-digit arithmetic, on a grid of w in
(0, 1/4] and s in [0, 1] dense near both ends, and prints the largest errors in ulps of the
result (and checks the reference against the closed form of G at a few points).

    /usr/bin/python3 tools/gap_difference_check.py [N]    # N x N grid (default 120)
"""
import math
import sys

import mpmath as mp

mp.mp.dps = 50

# the core's coefficients (gap_polynomial_difference), degree 14 on [0, 1/4]
P = [float.fromhex(x) for x in (
    "0x1.999999999999ap-6", "0x1.2492492492491p-7", "0x1.1c71c71c71f8dp-8",
    "0x1.45d1745ce9fb5p-9", "0x1.9d89d8b31cd8ap-10", "0x1.1999968343580p-10",
    "0x1.93c456f4e03abp-11", "0x1.2d041cb1c919ep-11", "0x1.cfe274cdb44cfp-12",
    "0x1.664dbb4e645d8p-12", "0x1.4da5567afd6f4p-12", "0x1.392bdcb5a3013p-14",
    "0x1.456d8ec1d1f31p-11", "-0x1.3419f88454317p-11", "0x1.a984a22510feap-11")]


def step(a, b, m):
    return (a[0] + m[0] * b[0], a[1] + m[1] * b[1], a[2] + m[0] * b[2] + m[2] * b[1])


def square(m):
    return (m[0] * m[0], m[1] * m[1], m[2] * (m[0] + m[1]))


def core(w, s):
    """The core's operations, in the same order, in double."""
    x, y = w, s * w
    t2 = (x * x, y * y, x + y)
    t4 = square(t2)
    t8 = square(t4)
    e = [(P[2 * j] + P[2 * j + 1] * x, P[2 * j] + P[2 * j + 1] * y, P[2 * j + 1]) for j in range(7)]
    e.append((P[14], P[14], 0.0))
    f = [step(e[2 * j], e[2 * j + 1], t2) for j in range(4)]
    p = step(step(f[0], f[1], t4), step(f[2], f[3], t4), t8)
    return p[0], p[0] + y * p[2]


C = []
_c = mp.mpf(1) / 2
for _k in range(1, 260):
    if _k >= 2:
        C.append(_c / (2 * _k + 1))
    _c = _c * (2 * _k - 1) / (2 * _k + 2)


def reference(w, s):
    h = q = mp.mpf(0)
    sk, wk = mp.mpf(0), mp.mpf(1)
    for c in C:
        sk = sk * s + 1
        h += c * wk
        q += c * wk * sk
        wk *= w
        if wk < mp.mpf(10) ** -48:
            break
    return h, q


def closed_h(w):
    v = mp.sqrt(w)
    g = v - (mp.asin(v) + v * mp.sqrt(1 - w)) / 2
    return (g - v ** 3 / 6) / v ** 5


def ulps(got, ref):
    return float(abs(mp.mpf(got) - ref) / (mp.mpf(2) ** (math.frexp(float(ref))[1] - 53)))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 120
    for w in (0.01, 0.1, 0.25):  # the series against the closed form
        wm = mp.mpf(w)
        for s in (0.5, 0.9):
            sm = mp.mpf(s)
            q_closed = (closed_h(wm) - sm * closed_h(sm * wm)) / (1 - sm)
            assert abs(reference(wm, sm)[1] / q_closed - 1) < mp.mpf(10) ** -30
    ws = sorted({0.25 * (i / n) ** 2 for i in range(1, n + 1)} | {0.25 * i / n for i in range(1, n + 1)}
                | {2.0 ** -e for e in range(2, 60, 3)} | {math.nextafter(0.25, 0)})
    ss = sorted({i / n for i in range(n + 1)} | {1 - 2.0 ** -e for e in range(1, 53, 2)}
                | {2.0 ** -e for e in range(1, 40, 3)} | {math.nextafter(1, 0), 0.5, 0.75})
    worst_h = worst_q = (0.0, None)
    for w in ws:
        for s in ss:
            h, q = core(w, s)
            rh, rq = reference(mp.mpf(w), mp.mpf(s))
            eh, eq = ulps(h, rh), ulps(q, rq)
            if eh > worst_h[0]:
                worst_h = (eh, (w, s))
            if eq > worst_q[0]:
                worst_q = (eq, (w, s))
    print(f"{len(ws)} x {len(ss)} points: h within {worst_h[0]:.3f} ulp (at w, s = {worst_h[1]}), "
          f"q within {worst_q[0]:.3f} ulp (at {worst_q[1]})")


if __name__ == "__main__":
    main()
