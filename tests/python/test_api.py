"""Shapes, broadcasting, dtype, consistency of pdf/invert/projected_solid_angle, errors."""
import math

import numpy as np
import pytest

import nusselt

RNG = np.random.default_rng(2018)


def test_shapes_and_dtypes():
    u = RNG.random((10, 2))
    d, p = nusselt.sample(0.3, 0.2, u, dtype=np.float32)
    assert d.shape == (10, 3) and p.shape == (10,) and d.dtype == np.float32
    d, p = nusselt.sample(0.3, 0.2, u, dtype=np.float64)
    assert d.dtype == np.float64 and p.dtype == np.float64
    d, p = nusselt.sample(0.3, 0.2, [0.5, 0.5])
    assert d.shape == (3,) and p.shape == ()
    assert nusselt.invert(0.3, 0.2, d).shape == (2,)
    d, p = nusselt.sample(0.3, 0.2, np.zeros((0, 2)))
    assert d.shape == (0, 3) and p.shape == (0,)


def test_broadcasting():
    alpha = np.array([0.1, 0.5, 1.0])[:, None]        # (3, 1)
    beta = np.array([-0.05, 0.2, 0.7, 1.2])[None, :]  # (1, 4)
    u = RNG.random((3, 4, 2))
    d, p = nusselt.sample(alpha, beta, u, dtype=np.float64)
    assert d.shape == (3, 4, 3) and p.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            dij, pij = nusselt.sample(alpha[i, 0], beta[0, j], u[i, j], dtype=np.float64)
            assert np.array_equal(dij, d[i, j]) and pij == p[i, j]
    assert nusselt.projected_solid_angle(alpha, beta).shape == (3, 4)


def test_unit_directions_pdf_and_inverse():
    u = RNG.random((2000, 2))
    for m in ("radial", "parallel", "cone", "hybrid"):
        for a, b in [(0.4, 0.9), (0.5, 0.2), (0.5, -0.3), (0.00465, 0.0)]:
            d, p = nusselt.sample(a, b, u, map=m, dtype=np.float64)
            assert np.allclose(np.linalg.norm(d, axis=1), 1, atol=1e-12)
            assert np.allclose(nusselt.pdf(a, b, d, map=m, dtype=np.float64), p, rtol=1e-9)
            assert np.allclose(nusselt.invert(a, b, d, map=m, dtype=np.float64), u, atol=1e-7)
            if m != "cone":
                F = nusselt.projected_solid_angle(a, b, dtype=np.float64)
                assert np.allclose(p, d[:, 2] / F, rtol=1e-12)


def test_projected_solid_angle_closed_form():
    # Fully visible cap: F = pi sin^2(alpha) sin(beta).
    a, b = 0.3, 1.0
    F = nusselt.projected_solid_angle(a, b, dtype=np.float64)
    assert math.isclose(F, math.pi * math.sin(a) ** 2 * math.sin(b), rel_tol=1e-14)
    assert nusselt.projected_solid_angle(0.2, -0.3, dtype=np.float64) == 0  # below the horizon


def test_world_matches_local_frame():
    # A sphere straight above a point with normal +z: F equals the local one.
    r, dist = 0.5, 2.0
    a = math.asin(r / dist)
    F = nusselt.projected_solid_angle_sphere([0, 0, dist], r, [0, 0, 0], [0, 0, 1],
                                             dtype=np.float64)
    assert math.isclose(F, nusselt.projected_solid_angle(a, math.pi / 2, dtype=np.float64),
                        rel_tol=1e-12)
    pts = RNG.normal(size=(50, 3))
    nrm = RNG.normal(size=(50, 3))
    u = RNG.random((50, 2))
    d, p = nusselt.sample_sphere([0, 0, 5], 1.0, pts, nrm, u, dtype=np.float64)
    assert d.shape == (50, 3) and p.shape == (50,)
    vis = p > 0
    assert np.allclose(nusselt.pdf_sphere([0, 0, 5], 1.0, pts, nrm, d, dtype=np.float64)[vis],
                       p[vis], rtol=1e-9)
    d, p = nusselt.sample_sun([0, 1, 1], 0.00465, nrm.astype(np.float32), u.astype(np.float32),
                              map="parallel", dtype=np.float32)
    assert d.shape == (50, 3) and d.dtype == np.float32


@pytest.mark.parametrize("call,message", [
    (lambda: nusselt.sample(0.3, 0.1, np.zeros((5, 3))), r"u must have shape \(\.\.\., 2\)"),
    (lambda: nusselt.sample(np.nan, 0.1, np.zeros((5, 2))), "alpha contains NaN"),
    (lambda: nusselt.sample(0.3, 0.1, [[0.5, np.nan]]), "u contains NaN"),
    (lambda: nusselt.sample([0.3, 0.2], 0.1, np.zeros((5, 2))), "cannot be broadcast"),
    (lambda: nusselt.sample(2.0, 0.1, [0.5, 0.5]), r"alpha \(cap half-angle\)"),
    (lambda: nusselt.sample(0.3, 0.1, [0.5, 1.5]), r"u must lie in \[0, 1\]"),
    (lambda: nusselt.sample(0.3, 0.1, [0.5, 0.5], map="polar"), "map must be"),
    (lambda: nusselt.sample(0.3, 0.1, [0.5, 0.5], dtype=np.int32), "dtype must be"),
    (lambda: nusselt.sample(0.3, 0.1, "abc"), "must be a number"),
    (lambda: nusselt.pdf(0.3, 0.1, [1.0, 0.0]), r"directions must have shape \(\.\.\., 3\)"),
    (lambda: nusselt.sample_sphere([0, 0, 1], -1.0, [0, 0, 0], [0, 0, 1], [0.5, 0.5]),
     "radius must be positive"),
    (lambda: nusselt.sample_sphere([0, 0, 1], 0.5, [0, 0, 0], [0, 0, 0], [0.5, 0.5]),
     "normal has zero length"),
    (lambda: nusselt.sample_sun([0, 0, 1], 0.1, [[0, 0, 1], [0, np.nan, 1]], [0.5, 0.5]),
     "normals contains NaN"),
])
def test_value_errors(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_float_rounds_u_first():
    # dtype=float32 means the C++ float API: u is rounded to float before sampling, so
    # float64 and float32 inputs of the same float values give the same result (guards the
    # GCC 12 -O3 fold of double(float(x)) -> x; python/CMakeLists.txt works around it).
    u = RNG.random((1000, 2))
    for m in ("radial", "parallel", "cone", "hybrid"):
        d1, p1 = nusselt.sample(0.4, 0.2, u, map=m, dtype=np.float32)
        d2, p2 = nusselt.sample(0.4, 0.2, u.astype(np.float32), map=m)  # float32 from u
        assert np.array_equal(d1, d2) and np.array_equal(p1, p2)
