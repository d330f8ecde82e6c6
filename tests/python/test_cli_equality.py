"""The module equals the C++ CLI bit for bit: same u (the CLI's s, t columns), same
directions, pdf and inverse. `nusselt sample -o x.npy` writes float64 columns
s, t, x|wx, y|wy, z|wz, pdf, s_inv, t_inv; float results are exact in float64."""
import subprocess

import numpy as np
import pytest

import nusselt

LOCAL = [(0.3, 0.9), (0.4, 0.2), (0.6, -0.3), (0.00465, 0.001), (0.00465, -0.002),
         (1.5, 0.1), (1.2, 1.5707963267948966)]
MAPS = ["radial", "parallel", "cone", "hybrid"]
TYPES = {"float": np.float32, "double": np.float64}


def run_cli(cli, tmp_path, args):
    out = tmp_path / "x.npy"
    subprocess.run([cli, "sample", *args, "--inverse", "-o", str(out)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return np.load(out)


def cli_u(t, dt):
    """The u the CLI sampled with: its s, t columns in the API type. In float they must be
    float values. GCC 12 folds double(float(x)) back to x when its SLP vectoriser pairs two
    such conversions, so the project builds with -fno-tree-slp-vectorize (CMakeLists.txt);
    this checks that the workaround is in force."""
    u = t[:, 0:2].astype(dt)
    assert np.array_equal(u.astype(np.float64), t[:, 0:2]), \
        "the CLI's float s,t columns are not float values (double(float(x)) folded to x)"
    return u


def exact(a, b):
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    assert a.shape == b.shape
    # Bitwise (NaN-free) equality; -0.0 == 0.0 is accepted only where both are zero.
    bad = ~(a == b)
    assert not bad.any(), f"{bad.sum()} values differ, first at {np.argwhere(bad)[0]}: " \
                          f"{a[bad][0]!r} vs {b[bad][0]!r}"


@pytest.mark.parametrize("alpha,beta", LOCAL)
@pytest.mark.parametrize("mapname", MAPS)
@pytest.mark.parametrize("typ", list(TYPES))
def test_local(cli, tmp_path, alpha, beta, mapname, typ):
    dt = TYPES[typ]
    t = run_cli(cli, tmp_path, ["--alpha", repr(alpha), "--beta", repr(beta), "--map", mapname,
                                "--type", typ, "--count", "257", "--pattern", "sobol",
                                "--seed", "7"])
    u = cli_u(t, dt)
    d, p = nusselt.sample(alpha, beta, u, map=mapname, dtype=dt)
    assert d.dtype == dt and p.dtype == dt
    exact(d, t[:, 2:5])
    exact(p, t[:, 5])
    exact(nusselt.invert(alpha, beta, d, map=mapname, dtype=dt), t[:, 6:8])


@pytest.mark.parametrize("mapname", MAPS)
@pytest.mark.parametrize("typ", list(TYPES))
def test_sphere(cli, tmp_path, mapname, typ):
    dt = TYPES[typ]
    sphere, point, normal = (1.0, 2.0, 0.5, 0.8), (0.1, -0.2, 0.3), (0.2, 0.3, 1.0)
    t = run_cli(cli, tmp_path, ["--sphere", ",".join(map(repr, sphere)),
                                "--point", ",".join(map(repr, point)),
                                "--normal", ",".join(map(repr, normal)), "--map", mapname,
                                "--type", typ, "--count", "300", "--pattern", "stratified",
                                "--seed", "3"])
    u = cli_u(t, dt)
    d, p = nusselt.sample_sphere(sphere[:3], sphere[3], point, normal, u, map=mapname, dtype=dt)
    exact(d, t[:, 2:5])
    exact(p, t[:, 5])
    inv = nusselt.invert_sphere(sphere[:3], sphere[3], point, normal, d, map=mapname, dtype=dt)
    exact(inv, t[:, 6:8])


@pytest.mark.parametrize("mapname", MAPS)
@pytest.mark.parametrize("typ", list(TYPES))
def test_sun(cli, tmp_path, mapname, typ):
    dt = TYPES[typ]
    sun, normal = (0.3, -0.1, 0.02, 0.00465), (0.0, 0.0, 1.0)
    t = run_cli(cli, tmp_path, ["--sun", ",".join(map(repr, sun)),
                                "--normal", ",".join(map(repr, normal)), "--map", mapname,
                                "--type", typ, "--count", "200", "--seed", "11"])
    u = cli_u(t, dt)
    d, p = nusselt.sample_sun(sun[:3], sun[3], normal, u, map=mapname, dtype=dt)
    exact(d, t[:, 2:5])
    exact(p, t[:, 5])
    exact(nusselt.invert_sun(sun[:3], sun[3], normal, d, map=mapname, dtype=dt), t[:, 6:8])
