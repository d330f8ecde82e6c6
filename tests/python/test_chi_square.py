"""A small chi-square test from Python. The projected maps are uniform in the projected
region of the tangent plane, whose area is F (the projected solid angle). So the plane
points (x, y) of the sampled directions fall into a grid cell lying wholly inside the
region with probability exactly cell_area / F; the cells cut by the boundary are pooled
into one remaining bin."""
import math

import numpy as np
import pytest

import nusselt

N = 200_000
CELLS = 40  # per axis over [-1, 1]^2


def chi2_sf(x, k):
    """Upper tail of chi-square with k degrees of freedom (Wilson-Hilferty, k large)."""
    z = ((x / k) ** (1 / 3) - (1 - 2 / (9 * k))) / math.sqrt(2 / (9 * k))
    return 0.5 * math.erfc(z / math.sqrt(2))


def full_cells(alpha, beta, mapname):
    """Cells whose 9 x 9 test points (edges included) all lie in the visible cap."""
    edges = np.linspace(-1, 1, CELLS + 1)
    t = np.linspace(0, 1, 9)
    x0, y0 = np.meshgrid(edges[:-1], edges[:-1], indexing="ij")
    h = edges[1] - edges[0]
    px = x0[:, :, None, None] + h * t[None, None, :, None]
    py = y0[:, :, None, None] + h * t[None, None, None, :]
    px, py = np.broadcast_arrays(px, py)
    r2 = px ** 2 + py ** 2
    z = np.sqrt(np.clip(1 - r2, 0, None))
    w = np.stack([px, py, z], axis=-1)
    p = nusselt.pdf(alpha, beta, w, map=mapname, dtype=np.float64)
    return ((p > 0) & (r2 < 1)).all(axis=(2, 3)), h * h


@pytest.mark.parametrize("alpha,beta", [(0.5, 0.9), (0.6, 0.3), (0.9, -0.25)])
@pytest.mark.parametrize("mapname", ["radial", "parallel"])
def test_projected_uniformity(alpha, beta, mapname):
    rng = np.random.default_rng(12345)
    d, p = nusselt.sample(alpha, beta, rng.random((N, 2)), map=mapname, dtype=np.float64)
    assert (p > 0).all()
    F = float(nusselt.projected_solid_angle(alpha, beta, dtype=np.float64))
    full, area = full_cells(alpha, beta, mapname)
    assert full.sum() >= 20
    obs, _, _ = np.histogram2d(d[:, 0], d[:, 1], bins=[np.linspace(-1, 1, CELLS + 1)] * 2)
    e = N * area / F
    o_full = obs[full]
    rest_o = N - o_full.sum()
    rest_e = N - e * full.sum()
    stat = ((o_full - e) ** 2 / e).sum() + (rest_o - rest_e) ** 2 / rest_e
    k = int(full.sum())  # bins - 1
    assert chi2_sf(stat, k) > 1e-4, (stat, k)
