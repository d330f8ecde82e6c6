#!/usr/bin/env python3
"""Coefficients of the lune's height-guess correction (lune_height_guess, cap_geometry.h).

Above the middle of the lune's area (u_comp = 1 - area / L <= 1/2) the height guess is a
distance z below the cusp, z0 = max(triangle law, cusp law) (lune_cusp_distance_guess), which
is 2-3 % of yl off mid-range: the lune's shape lies between a triangle and the cusp's z^3,
and which one it follows depends on the lune. The correction

    z = z0 (1 + q Q(q, m)),   q = sqrt(2 u_comp) in [0, 1],  m = (2 - k) / (3/4),
    k = kappa yl / L (the width at the bottom over the mean width: 2 for a triangle)

is fitted here by weighted least squares (the error in z, not in z / z0) on lunes with alpha
log-uniform in (1e-3, pi/2) and uniform in (0.05, 1.5) (a smaller lune's shape is a larger
one's scaled; below 1e-3 the closed form below cancels too much in double to serve as the
reference), beta uniform in (-alpha, 0), and u_comp on a grid in [1/128, 1/2]. Q has degree
4 in (q, m) jointly: 15 coefficients, printed as C++ rows by the power of q. The true heights
come from bisection on the lune's area in closed form, A(y) = S(y) - xe y - ax ay S(y / ay),
S(v) = (v sqrt(1 - v^2) + asin v) / 2, in double (a guess needs far less). It prints the
guess's error, in units of yl, before and after, per range of alpha.

    /usr/bin/python3 tools/lune_guess.py          # needs python3-numpy
"""
import numpy as np

DEG = 4


def lunes(rng, n):
    alpha = np.concatenate([np.exp(rng.uniform(np.log(1e-3), np.log(np.pi / 2), n)),
                            rng.uniform(0.05, 1.5, n)])
    beta = -alpha * rng.uniform(0.001, 0.999, alpha.size)
    return alpha, beta


def geometry(alpha, beta):
    sa, ca, sb, cb = np.sin(alpha), np.cos(alpha), np.abs(np.sin(beta)), np.cos(beta)
    g = dict(ax=sa * sb, ay=sa, xe=ca * cb, kappa=1 - np.cos(alpha - np.abs(beta)))
    g['xl'] = ca / cb
    g['yl'] = np.sqrt(np.sin(alpha - np.abs(beta)) * np.sin(alpha + np.abs(beta))) / cb
    g['ay2_minus_yl2'] = (sb * ca / cb)**2
    g['cos2_alpha'] = ca * ca
    g['L'] = area(g, g['yl'])
    return g


def area(g, y):
    def s(v):
        v = np.minimum(v, 1.0)
        return (v * np.sqrt(1 - v * v) + np.arcsin(v)) / 2
    return s(y) - g['xe'] * y - g['ax'] * g['ay'] * s(y / g['ay'])


def old_guess(g, u_comp):  # lune_cusp_distance_guess, in units of yl
    tri = np.sqrt(u_comp)
    cusp = 6 * u_comp * g['L'] * g['ay2_minus_yl2'] * g['xl']**3 / (g['yl']**2 * g['cos2_alpha'])
    return np.maximum(tri, np.cbrt(cusp) / g['yl'])


def true_distance(g, u_comp):  # zeta = z / yl with L - A(yl - z) = u_comp L, by bisection
    lo, hi = np.zeros_like(u_comp), np.ones_like(u_comp)
    for _ in range(60):
        mid = (lo + hi) / 2
        above = g['L'] - area(g, g['yl'] * (1 - mid)) > u_comp * g['L']
        hi, lo = np.where(above, mid, hi), np.where(above, lo, mid)
    return (lo + hi) / 2


def samples(seed, n):
    rng = np.random.default_rng(seed)
    alpha, beta = lunes(rng, n)
    u = np.arange(1, 65) / 128.0
    alpha, beta = np.repeat(alpha, u.size), np.repeat(beta, u.size)
    u_comp = np.tile(u, alpha.size // u.size)
    g = geometry(alpha, beta)
    ok = (g['yl'] > 0) & (g['L'] > 0) & np.isfinite(g['L'])
    g = {k: v[ok] for k, v in g.items()}
    return alpha[ok], u_comp[ok], g


def features(u_comp, g):
    q = np.sqrt(2 * u_comp)
    m = (2 - g['kappa'] * g['yl'] / g['L']) / 0.75
    cols, names = [], []
    for i in range(DEG + 1):
        for j in range(DEG + 1 - i):
            cols.append(q * q**i * m**j)
            names.append((i, j))
    return np.column_stack(cols), names


def main():
    alpha, u_comp, g = samples(1, 3000)
    z0, z = old_guess(g, u_comp), true_distance(g, u_comp)
    x, names = features(u_comp, g)
    coef, *_ = np.linalg.lstsq(x * z0[:, None], z - z0, rcond=None)

    alpha_t, u_t, g_t = samples(2, 1500)  # a second set to report on
    z0_t, z_t = old_guess(g_t, u_t), true_distance(g_t, u_t)
    x_t, _ = features(u_t, g_t)
    z1_t = z0_t * (1 + x_t @ coef)
    for lo, hi in [(0, 1e-2), (1e-2, 0.5), (0.5, 1.2), (1.2, 1.6)]:
        sel = (alpha_t >= lo) & (alpha_t < hi)
        e0, e1 = np.abs(z0_t - z_t)[sel], np.abs(z1_t - z_t)[sel]
        print(f"alpha in [{lo:g}, {hi:g}): before median {np.median(e0):.4f} max {e0.max():.4f}"
              f", after median {np.median(e1):.4f} p90 {np.percentile(e1, 90):.4f}"
              f" max {e1.max():.4f}")
    print("m range", (2 - g['kappa'] * g['yl'] / g['L']).min() / 0.75,
          (2 - g['kappa'] * g['yl'] / g['L']).max() / 0.75)
    for i in range(DEG + 1):
        row = [f"{coef[k]:.17g}" for k, (a, _) in enumerate(names) if a == i]
        print(f"  // q^{i}: " + ", ".join(row))


if __name__ == "__main__":
    main()
