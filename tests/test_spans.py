"""The span stages (softgl.fragment._spans) give the bytes the per-fragment functions give.

The triangle kernel shades a span of up to PIXEL_SPAN pixels one fragment at a time
(fragment._kernels.fragment) and a longer one stage by stage over the whole span; the two must
agree to the bit on every state.  Here both run on the same random fragments and buffers - for
every depth and stencil function, every stencil op, every blend factor and equation, logic ops,
colour masks and the alpha test - and the buffers must come out identical.
"""
import itertools

import numba
import numpy as np
import pytest

import softgl
from softgl import gl
from softgl.fragment import _spans, ops
from softgl.fragment._kernels import fragment
from softgl.framebuffer import DEPTH_MAX
from softgl.raster._kernels import _z24
from softgl.state.layout import FS

W = 67                                     # not a multiple of any vector width
ROWS = 3


@numba.njit(cache=False)
def _per_fragment(x0, py, n, mk, zs, cs, color, depth, stencil, fs, fsf):
    for i in range(n):
        if mk[i]:
            fragment(x0 + i, py, np.int64(zs[i]), cs[0, i], cs[1, i], cs[2, i], cs[3, i],
                     color, depth, stencil, fs, fsf)


@numba.njit(cache=False)
def _per_span(x0, py, n, mk, zs, cs, color, depth, stencil, fs, fsf):
    h, w = depth.shape
    color32 = color.view(np.uint32).reshape(h, w)
    if fs[FS.DEPTH_TEST] != 0 and fs[FS.STENCIL_TEST] == 0:        # as prepare() does
        _spans.depth_test(fs[FS.DEPTH_FUNC], zs, depth, py, x0, n, mk)
    _spans.operations(zs, cs, color, color32, depth, stencil, py, x0, n, mk, fs, fsf)


@numba.njit(cache=False)
def _colors_both(pl, x0, n, wy, flat, use_flat, cs):
    _spans.colors(pl, 2, x0, n, wy, flat, use_flat, True, cs)
    out = np.empty((5, n))
    for i in range(n):
        wx = (x0 + i) + 0.5
        oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
        inv = 1.0 / oow if oow != 0.0 else 0.0
        out[4, i] = inv
        for c in range(4):
            row = 2 + c
            out[c, i] = flat[c] if use_flat else (pl[row, 0] + pl[row, 1] * wx +
                                                  pl[row, 2] * wy) * inv
    return out


@numba.njit(cache=False)
def _z_both(pl, x0, n, wy, zs):
    _spans.depths(pl, x0, n, wy, zs)
    out = np.empty(n, np.int64)
    for i in range(n):
        out[i] = _z24(pl[1, 0] + pl[1, 1] * ((x0 + i) + 0.5) + pl[1, 2] * wy)
    return out


def _inputs(rng):
    color = rng.integers(0, 256, (ROWS, W, 4), dtype=np.uint8)
    depth = rng.integers(0, DEPTH_MAX + 1, (ROWS, W), dtype=np.uint32)
    stencil = rng.integers(0, 256, (ROWS, W), dtype=np.uint8)
    x0, n = 2, W - 5
    zs = rng.integers(0, DEPTH_MAX + 1, W).astype(np.int32)
    zs[0:n:5] = depth[1, x0:x0 + n:5].astype(np.int32)                    # ties
    cs = rng.uniform(-0.2, 1.2, (_spans.CS_ROWS, W))
    cs[:, ::11] = rng.choice([0.0, 1.0, 0.5, 1 / 255, np.nan], (_spans.CS_ROWS, len(cs[0, ::11])))
    mk = rng.random(W) < 0.8
    return x0, n, mk, zs, cs, color, depth, stencil


def _check(rng, fs, fsf):
    x0, n, mk, zs, cs, color, depth, stencil = _inputs(rng)
    a = (color.copy(), depth.copy(), stencil.copy())
    b = (color.copy(), depth.copy(), stencil.copy())
    _per_fragment(x0, 1, n, mk.copy(), zs, cs, *a, fs, fsf)
    _per_span(x0, 1, n, mk.copy(), zs, cs, *b, fs, fsf)
    for name, u, v in zip(("colour", "depth", "stencil"), a, b):
        assert np.array_equal(u, v), f"{name} differs at {np.argwhere(u != v)[:5].tolist()}"
    return a, color


@pytest.fixture
def ctx():
    return softgl.Context(8, 8)


FACTORS = [gl.GL_ZERO, gl.GL_ONE, gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_DST_COLOR,
           gl.GL_ONE_MINUS_DST_COLOR, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_ALPHA,
           gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_COLOR,
           gl.GL_CONSTANT_ALPHA, gl.GL_ONE_MINUS_CONSTANT_ALPHA, gl.GL_SRC_ALPHA_SATURATE]
EQUATIONS = [gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT, gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MIN,
             gl.GL_MAX]
FUNCS = [gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL, gl.GL_GREATER, gl.GL_NOTEQUAL,
         gl.GL_GEQUAL, gl.GL_ALWAYS]
STENCIL_OPS = [gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
               gl.GL_INCR_WRAP, gl.GL_DECR_WRAP]


def test_blending_every_factor_and_equation(ctx):
    rng = np.random.default_rng(1)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendColor(0.25, 0.6, 0.9, 0.35)
    changed = 0
    for src, dst, eq in itertools.product(FACTORS, FACTORS, EQUATIONS):
        if eq in (gl.GL_MIN, gl.GL_MAX) and (src, dst) != (gl.GL_ONE, gl.GL_ONE):
            continue                                  # (MIN and MAX take no factors)
        if dst == gl.GL_SRC_ALPHA_SATURATE:
            continue                                  # (a source factor only, in GL 1.x)
        gl.glBlendFunc(src, dst)
        gl.glBlendEquation(eq)
        out, before = _check(rng, *ops.pack(ctx.state, ctx.framebuffer))
        changed += not np.array_equal(out[0], before)
    assert changed > 200                              # the writes happened


def test_depth_functions_and_masks(ctx):
    rng = np.random.default_rng(2)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for func, mask, cmask in itertools.product(FUNCS, (True, False),
                                               ((1, 1, 1, 1), (1, 0, 1, 0), (0, 0, 0, 0))):
        gl.glDepthFunc(func)
        gl.glDepthMask(mask)
        gl.glColorMask(*cmask)
        _check(rng, *ops.pack(ctx.state, ctx.framebuffer))


def test_stencil_functions_and_ops(ctx):
    rng = np.random.default_rng(3)
    gl.glEnable(gl.GL_STENCIL_TEST)
    for depth_on in (False, True):
        (gl.glEnable if depth_on else gl.glDisable)(gl.GL_DEPTH_TEST)
        for func in FUNCS:
            gl.glStencilFunc(func, int(rng.integers(0, 256)), int(rng.integers(0, 256)))
            for sfail, zfail, zpass in zip(STENCIL_OPS, STENCIL_OPS[3:] + STENCIL_OPS[:3],
                                           STENCIL_OPS[5:] + STENCIL_OPS[:5]):
                gl.glStencilOp(sfail, zfail, zpass)
                gl.glStencilMask(int(rng.choice([0xFF, 0x0F, 0x00])))
                gl.glDepthFunc(int(rng.choice(FUNCS)))
                _check(rng, *ops.pack(ctx.state, ctx.framebuffer))


def test_alpha_test_logic_op_and_blend_with_stencil(ctx):
    rng = np.random.default_rng(4)
    gl.glEnable(gl.GL_ALPHA_TEST)
    for func in FUNCS:
        gl.glAlphaFunc(func, 0.5)
        _check(rng, *ops.pack(ctx.state, ctx.framebuffer))
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    for op in range(gl.GL_CLEAR, gl.GL_SET + 1):
        gl.glLogicOp(op)
        _check(rng, *ops.pack(ctx.state, ctx.framebuffer))
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    _check(rng, *ops.pack(ctx.state, ctx.framebuffer))


def test_span_depths_are_z24():
    rng = np.random.default_rng(5)
    for _ in range(50):
        pl = np.zeros((3, 3))
        pl[1] = rng.normal(0.5, 0.6, 3) * [1, 0.01, 0.01]
        zs = np.empty(W, np.int32)
        expect = _z_both(pl, 3, W - 4, 7.5, zs)
        assert np.array_equal(zs[:W - 4].astype(np.int64), expect)
    pl[1] = (np.nan, 0, 0)
    assert not _z_both(pl, 0, 4, 0.5, zs).any() and not zs[:4].any()


def test_span_colours_are_the_per_fragment_colours():
    rng = np.random.default_rng(6)
    for use_flat in (False, True):
        for _ in range(20):
            pl = rng.normal(0, 1, (6, 3)) * [1, 0.02, 0.02]
            pl[0, 0] = rng.choice([1.0, 0.0, 2.5])
            cs = np.empty((_spans.CS_ROWS, W))
            flat = rng.random(4)
            expect = _colors_both(pl, 5, W - 6, 3.5, flat, use_flat, cs)
            assert np.array_equal(cs[:, :W - 6], expect, equal_nan=True)


@numba.njit(cache=False)
def _units():
    out = np.empty(256)
    for k in range(256):
        out[k] = _spans._unit(np.uint32(k))
    return out


def test_a_byte_as_a_unit_value_is_the_division_for_every_byte():
    # the blend reads the framebuffer's bytes as k / 255.0 without dividing (_spans._unit)
    assert np.array_equal(_units(), np.arange(256) / 255.0)
