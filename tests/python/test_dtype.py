"""dtype=None (the default): the API type comes from the array arguments, as in numpy.

float32 arrays (and numpy float32 scalars) stay float32; anything else — float64 or integer
arrays, lists, Python numbers alone — computes in float64. Python numbers are weak: they
take the type of the arrays they come with. An explicit dtype always wins.
"""
import re

import numpy as np
import pytest

import nusselt

RNG = np.random.default_rng(7)
U64 = RNG.random((16, 2))
U32 = U64.astype(np.float32)


def types(result):
    return tuple(a.dtype for a in (result if isinstance(result, tuple) else (result,)))


def test_float32_arrays_stay_float32():
    assert types(nusselt.sample(0.3, 0.2, U32)) == (np.float32, np.float32)
    assert types(nusselt.sample(np.float32(0.3), np.float32(0.2), U32)) == (np.float32,) * 2
    a = np.full(16, 0.3, np.float32)
    assert types(nusselt.projected_solid_angle(a, np.float32(0.2))) == (np.float32,)
    d, _ = nusselt.sample(a, 0.2, U32)
    assert types(nusselt.pdf(a, 0.2, d)) == (np.float32,)
    assert types(nusselt.invert(a, 0.2, d)) == (np.float32,)
    n32 = np.array([0, 0, 1], np.float32)
    c32 = np.array([0, 0, 3], np.float32)
    assert types(nusselt.sample_sphere(c32, np.float32(1), np.zeros(3, np.float32), n32,
                                       U32)) == (np.float32,) * 2
    assert types(nusselt.sample_sun(np.array([1, 0, 1], np.float32), np.float32(0.00465),
                                    n32, U32)) == (np.float32,) * 2


def test_anything_else_is_float64():
    assert types(nusselt.sample(0.3, 0.2, U64)) == (np.float64, np.float64)
    assert types(nusselt.sample(0.3, 0.2, [0.5, 0.5])) == (np.float64, np.float64)  # list
    assert types(nusselt.projected_solid_angle(0.3, 0.2)) == (np.float64,)  # numbers only
    assert types(nusselt.projected_solid_angle(np.array([0, 1]), 0.2)) == (np.float64,)  # int
    # one float64 array among float32 ones promotes, as numpy does
    assert types(nusselt.sample(np.float32(0.3), np.float64(0.2), U32)) == (np.float64,) * 2
    assert types(nusselt.sample(0.3, 0.2, U32.astype(np.float16))) == (np.float64,) * 2


def test_default_equals_the_explicit_dtype():
    for m in nusselt.MAPS:
        for u, dt in ((U32, np.float32), (U64, np.float64)):
            d0, p0 = nusselt.sample(0.4, 0.1, u, map=m)
            d1, p1 = nusselt.sample(0.4, 0.1, u, map=m, dtype=dt)
            assert d0.dtype == dt and np.array_equal(d0, d1) and np.array_equal(p0, p1)


def test_explicit_dtype_wins():
    assert types(nusselt.sample(0.3, 0.2, U32, dtype=np.float64)) == (np.float64,) * 2
    assert types(nusselt.sample(0.3, 0.2, U64, dtype=np.float32)) == (np.float32,) * 2
    assert types(nusselt.sample(0.3, 0.2, U64, dtype="float32")) == (np.float32,) * 2


def test_maps_are_the_core_vocabulary():
    assert nusselt.MAPS == ("cone", "parallel", "radial", "hybrid")
    with pytest.raises(ValueError, match=re.escape("map must be one of cone|parallel|radial|hybrid")):
        nusselt.sample(0.3, 0.2, U64, map="polar")
