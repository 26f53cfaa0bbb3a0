"""The lighting equation over a span (softgl.lighting._spans.shade_span, the per-fragment
shading pass's) gives the bits ``shade`` gives each fragment, on random lights and materials:
positional, directional and spot lights (with and without an exponent), local viewer or not,
Phong or Blinn highlights, colour material, both faces, zero and fractional shininess, and
GL_SEPARATE_SPECULAR_COLOR's specular sum."""
import numba
import numpy as np
import pytest

from softgl import constants as C
from softgl.lighting import _equation, _spans
from softgl.lighting import pack as lighting_pack

from .test_phong import random_lighting


@numba.njit(cache=False)
def _both(inp, n, lights, nlights, material, model, separate):
    m = inp.shape[1]
    mat = np.empty((_spans.MAT_ROWS, m))
    geo = np.empty((_spans.GEO_ROWS, m))
    hil = np.empty((_spans.HIL_ROWS, m))
    acc0 = np.empty((_spans.ACC_ROWS, m))
    acc1 = np.empty((_spans.ACC_ROWS, m))
    which = _spans.shade_span(inp, mat, geo, hil, acc0, acc1, n, lights, nlights, material,
                              model, separate)
    acc = acc1 if which == 1 else acc0
    span = np.empty((n, 7))
    one = np.empty((n, 7))
    out = np.empty(7 if separate else 4)
    for i in range(n):
        _equation.shade(inp[0, i], inp[1, i], inp[2, i], inp[3, i], inp[4, i], inp[5, i],
                        inp[6, i], inp[7, i], inp[8, i], inp[9, i], inp[10, i] != 0.0, lights,
                        nlights, material, model, out)
        for c in range(7):
            one[i, c] = out[c] if c < out.shape[0] else 0.0
        for c in range(3):
            span[i, c] = min(max(acc[c, i], 0.0), 1.0)
            span[i, 4 + c] = min(max(acc[3 + c, i], 0.0), 1.0) if separate else 0.0
        span[i, 3] = min(max(mat[_spans.MAT_ALPHA, i], 0.0), 1.0)
    return span, one


CM_MODES = [None, C.GL_AMBIENT_AND_DIFFUSE, C.GL_DIFFUSE, C.GL_AMBIENT, C.GL_SPECULAR,
            C.GL_EMISSION]


@pytest.mark.parametrize("seed", range(24))
def test_a_span_is_lit_as_each_fragment(seed):
    rng = np.random.default_rng(100 + seed)
    lm, enabled = random_lighting(rng, two_side=seed % 2 == 0, local=seed % 3 == 0,
                                  phong=seed % 4 < 2, cm_mode=CM_MODES[seed % len(CM_MODES)])
    if seed % 5 == 0:
        for lt in lm.lights:
            lt.spot_exponent = 0.0
    packed, count, model = lighting_pack.pack(lighting_pack.PackedLights(lm, enabled))
    material = lighting_pack.packed_materials(lm.front, lm.back)
    if CM_MODES[seed % len(CM_MODES)] is not None:
        model = lighting_pack.with_color_material(model, lm)
    n = 61 + seed % 7                            # not a multiple of the vector width
    inp = np.empty((_spans.INP_ROWS, n + 3))
    inp[0:3] = rng.normal(0, 2, (3, n + 3))
    nrm = rng.normal(0, 1, (3, n + 3))
    inp[3:6] = nrm / np.linalg.norm(nrm, axis=0)
    inp[6:10] = rng.random((4, n + 3))
    inp[10] = rng.random(n + 3) < 0.5
    inp[0:3, ::13] = 0.0                         # at the eye (local viewer: no direction)
    for separate in (False, True):
        span, one = _both(inp, n, packed, count, material, model, separate)
        assert np.array_equal(span, one), np.argwhere(span != one)[:5]
    assert np.ptp(one[:, :3]) > 0.05             # lit, not a constant


@pytest.mark.parametrize("seed", range(12))
def test_hostile_points_and_black_lights_are_lit_as_each_fragment(seed):
    """The same on points of hostile values (zero, huge, NaN, inf and denormal coordinates,
    unnormalised and zero normals; the vertex kernel lights normals as they come) and with
    black lights, whose highlight loops are left out."""
    rng = np.random.default_rng(300 + seed)
    lm, enabled = random_lighting(rng, two_side=seed % 2 == 0, local=seed % 3 == 0,
                                  phong=seed % 4 < 2, cm_mode=CM_MODES[seed % len(CM_MODES)])
    for lt in lm.lights[seed % 2::2]:
        lt.specular = (0.0, 0.0, 0.0, 1.0)
    packed, count, model = lighting_pack.pack(lighting_pack.PackedLights(lm, enabled))
    material = lighting_pack.packed_materials(lm.front, lm.back)
    if CM_MODES[seed % len(CM_MODES)] is not None:
        model = lighting_pack.with_color_material(model, lm)
    n = 203
    inp = np.empty((_spans.INP_ROWS, n))
    inp[0:3] = rng.normal(0, 3, (3, n))
    inp[3:6] = rng.normal(0, 1, (3, n))
    inp[6:10] = rng.random((4, n))
    inp[10] = rng.random(n) < 0.5
    hostile = (0.0, -0.0, 1e300, -1e300, np.inf, -np.inf, np.nan, 1e-320)
    for i in range(0, n, 7):                     # a hostile value in one row every 7 points
        inp[rng.integers(0, 10), i] = hostile[(i // 7) % len(hostile)]
    inp[3:6, 3] = 0.0                            # a zero normal
    for separate in (False, True):
        span, one = _both(inp, n, packed, count, material, model, separate)
        assert np.array_equal(span, one, equal_nan=True), \
            np.argwhere((span != one) & ~(np.isnan(span) & np.isnan(one)))[:5]
    assert np.ptp(np.nan_to_num(one[:, :3])) > 0.05
