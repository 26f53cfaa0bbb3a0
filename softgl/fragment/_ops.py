"""The per-fragment operations (4.1) in spec order, as one Numba function every raster kernel
inlines: alpha test -> stencil test -> depth test -> blending -> colour mask -> write.

(The scissor test and the viewport bound are applied by the rasterizers, which never produce a
fragment outside the clip rectangle.)  ``fs``/``fsf`` hold the state packed by
``softgl.fragment.ops.pack``; their layout is given by the FS_* indices below.
"""
import numpy as np

from .._jit import helper, kernel

# fs (int64) layout
FS_DEPTH_TEST, FS_DEPTH_FUNC, FS_DEPTH_MASK = 0, 1, 2
FS_STENCIL_TEST, FS_STENCIL_FUNC, FS_STENCIL_REF, FS_STENCIL_MASK = 3, 4, 5, 6
FS_STENCIL_SFAIL, FS_STENCIL_DPFAIL, FS_STENCIL_DPPASS, FS_STENCIL_WRITEMASK = 7, 8, 9, 10
FS_BLEND, FS_BLEND_SRC, FS_BLEND_DST = 11, 12, 13
FS_MASK_R = 14                    # 14..17: colour mask r, g, b, a
FS_ALPHA_TEST, FS_ALPHA_FUNC = 18, 19
FS_FOG = 20                       # 0 off, else FOG_LINEAR / FOG_EXP / FOG_EXP2
FS_FOG_COLUMN = 21                # the varying (column of vary) that holds the fog coordinate
FS_STIPPLE = 22                   # polygon stipple on (filled polygons only)
FS_STIPPLE_ROWS = 23              # 23..54: the 32 rows of the pattern, bit 31 = x 0, from y 0
FS_BLEND_EQUATION = 55            # 0 add, 1 subtract, 2 reverse subtract, 3 min, 4 max
FS_LOGIC_OP = 56                  # -1 off, else 0..15 as GL_CLEAR + i (replaces blending)
FS_SIZE = 57
# fsf (float64) layout
FSF_BLEND_COLOR = 0               # 0..3
FSF_ALPHA_REF = 4
FSF_FOG_COLOR = 5                 # 5..8
FSF_FOG_DENSITY, FSF_FOG_END, FSF_FOG_SCALE = 9, 10, 11
FSF_SIZE = 12
FOG_LINEAR, FOG_EXP, FOG_EXP2 = 1, 2, 3

# Compare functions are GL_NEVER + i; stencil ops and blend factors are indices into the tuples
# of softgl.state.enums (STENCIL_OPS, BLEND_FACTORS).


@helper
def compare(func, a, b):
    """GL compare function ``func`` (0 = NEVER .. 7 = ALWAYS) applied as ``a func b``."""
    if func == 0:
        return False
    if func == 1:
        return a < b
    if func == 2:
        return a == b
    if func == 3:
        return a <= b
    if func == 4:
        return a > b
    if func == 5:
        return a != b
    if func == 6:
        return a >= b
    return True


@helper
def _stencil_op(op, s, ref):
    if op == 0:
        return s
    if op == 1:
        return 0
    if op == 2:
        return ref
    if op == 3:
        return s + 1 if s < 255 else 255
    if op == 4:
        return s - 1 if s > 0 else 0
    if op == 5:
        return (~s) & 0xFF
    if op == 6:
        return (s + 1) & 0xFF
    return (s - 1) & 0xFF


@helper
def _factor4(f, sr, sg, sb, sa, dr, dg, db, da, fsf):
    """Blend factor ``f`` (index into BLEND_FACTORS) for the four channels."""
    if f == 0:
        return 0.0, 0.0, 0.0, 0.0
    if f == 1:
        return 1.0, 1.0, 1.0, 1.0
    if f == 2:
        return sr, sg, sb, sa
    if f == 3:
        return 1.0 - sr, 1.0 - sg, 1.0 - sb, 1.0 - sa
    if f == 4:
        return dr, dg, db, da
    if f == 5:
        return 1.0 - dr, 1.0 - dg, 1.0 - db, 1.0 - da
    if f == 6:
        return sa, sa, sa, sa
    if f == 7:
        return 1.0 - sa, 1.0 - sa, 1.0 - sa, 1.0 - sa
    if f == 8:
        return da, da, da, da
    if f == 9:
        return 1.0 - da, 1.0 - da, 1.0 - da, 1.0 - da
    c = FSF_BLEND_COLOR
    if f == 10:
        return fsf[c], fsf[c + 1], fsf[c + 2], fsf[c + 3]
    if f == 11:
        return 1.0 - fsf[c], 1.0 - fsf[c + 1], 1.0 - fsf[c + 2], 1.0 - fsf[c + 3]
    if f == 12:
        return fsf[c + 3], fsf[c + 3], fsf[c + 3], fsf[c + 3]
    if f == 13:
        k = 1.0 - fsf[c + 3]
        return k, k, k, k
    k = min(sa, 1.0 - da)                  # GL_SRC_ALPHA_SATURATE: (f, f, f, 1)
    return k, k, k, 1.0


_ROUND = 6755399441055744.0      # 1.5 * 2**52: adding then subtracting it rounds half to even


@helper
def unorm8(c):
    """[0, 1] -> 8-bit unorm exactly as llvmpipe converts it: c * (255/256) rounded to float32,
    then rounded half-to-even to a multiple of 1/256 (its float-to-unorm "mantissa" trick).
    (The rounding is done by adding and subtracting _ROUND: np.rint is a library call, which
    cost more than the rest of a fragment.)"""
    if not (c > 0.0):                # also NaN
        return np.uint8(0)
    t = np.float32(np.float32(c) * np.float32(0.99609375))
    return np.uint8((np.float64(t) * 256.0 + _ROUND) - _ROUND)


@helper
def fog_factor(mode, c, fsf):
    """The fog factor f (3.10) for fog coordinate c: how much of the fragment's colour stays."""
    if mode == FOG_LINEAR:
        f = (fsf[FSF_FOG_END] - c) * fsf[FSF_FOG_SCALE]
    elif mode == FOG_EXP:
        f = np.exp(-fsf[FSF_FOG_DENSITY] * c)
    else:
        d = fsf[FSF_FOG_DENSITY] * c
        f = np.exp(-d * d)
    if not (f > 0.0):                 # also NaN
        return 0.0
    return min(f, 1.0)


@helper
def apply_fog(rgba, c, fs, fsf):
    """Blend rgba's colour toward the fog colour by the factor for fog coordinate |c|."""
    f = fog_factor(fs[FS_FOG], abs(c), fsf)
    for i in range(3):
        rgba[i] = f * rgba[i] + (1.0 - f) * fsf[FSF_FOG_COLOR + i]


@helper
def _equation(eq, s, d, fs_, fd):
    """The blend equation (GL 1.4 / ARB_imaging) on one channel, clamped to [0, 1]."""
    if eq == 0:
        v = s * fs_ + d * fd
    elif eq == 1:
        v = s * fs_ - d * fd
    elif eq == 2:
        v = d * fd - s * fs_
    elif eq == 3:
        v = min(s, d)                      # MIN and MAX take no factors
    else:
        v = max(s, d)
    return min(max(v, 0.0), 1.0)


@helper
def _logic(op, s, d):
    """Logic op ``op`` (GL_CLEAR + op) on two 8-bit values."""
    if op == 0:
        v = 0
    elif op == 1:
        v = s & d
    elif op == 2:
        v = s & ~d
    elif op == 3:
        v = s
    elif op == 4:
        v = ~s & d
    elif op == 5:
        v = d
    elif op == 6:
        v = s ^ d
    elif op == 7:
        v = s | d
    elif op == 8:
        v = ~(s | d)
    elif op == 9:
        v = ~(s ^ d)
    elif op == 10:
        v = ~d
    elif op == 11:
        v = s | ~d
    elif op == 12:
        v = ~s
    elif op == 13:
        v = ~s | d
    elif op == 14:
        v = ~(s & d)
    else:
        v = 255
    return np.uint8(v & 0xFF)


@helper
def early_depth(fs):
    """Can the depth test run before a fragment's colour is known?  Yes when it is on and
    nothing before it (alpha test, stencil test) could act on a fragment that fails it."""
    return fs[FS_DEPTH_TEST] != 0 and fs[FS_ALPHA_TEST] == 0 and fs[FS_STENCIL_TEST] == 0


@helper
def plain(fs):
    """Is the rest of the fragment operations, for a fragment that passed an early depth test,
    only "write its depth and its colour"?  (No blending, logic op or colour mask.)"""
    return early_depth(fs) and fs[FS_DEPTH_MASK] != 0 and fs[FS_BLEND] == 0 and \
        fs[FS_LOGIC_OP] < 0 and fs[FS_MASK_R] != 0 and fs[FS_MASK_R + 1] != 0 and \
        fs[FS_MASK_R + 2] != 0 and fs[FS_MASK_R + 3] != 0


@helper
def write_plain(x, y, z24, r, g, b, a, color, depth):
    """What fragment() does when ``plain``, for a fragment that passed the depth test (colours
    clamped to [0, 1]: unorm8 gives 0 below)."""
    depth[y, x] = np.uint32(z24)
    color[y, x, 0] = unorm8(min(r, 1.0))
    color[y, x, 1] = unorm8(min(g, 1.0))
    color[y, x, 2] = unorm8(min(b, 1.0))
    color[y, x, 3] = unorm8(min(a, 1.0))


@helper
def fragment(x, y, z24, r, g, b, a, color, depth, stencil, fs, fsf):
    """Run one fragment at pixel (x, y) (inside the buffers) through the fragment operations."""
    if fs[FS_ALPHA_TEST] != 0:
        if not compare(fs[FS_ALPHA_FUNC], a, fsf[FSF_ALPHA_REF]):
            return
    if fs[FS_STENCIL_TEST] != 0:
        s = np.int64(stencil[y, x])
        ref = fs[FS_STENCIL_REF]
        m = fs[FS_STENCIL_MASK]
        wm = fs[FS_STENCIL_WRITEMASK]
        if not compare(fs[FS_STENCIL_FUNC], ref & m, s & m):
            ns = _stencil_op(fs[FS_STENCIL_SFAIL], s, ref)
            stencil[y, x] = np.uint8((s & ~wm) | (ns & wm))
            return
        if fs[FS_DEPTH_TEST] != 0:
            passed = compare(fs[FS_DEPTH_FUNC], z24, np.int64(depth[y, x]))
        else:
            passed = True
        ns = _stencil_op(fs[FS_STENCIL_DPPASS] if passed else fs[FS_STENCIL_DPFAIL], s, ref)
        stencil[y, x] = np.uint8((s & ~wm) | (ns & wm))
        if not passed:
            return
        if fs[FS_DEPTH_TEST] != 0 and fs[FS_DEPTH_MASK] != 0:
            depth[y, x] = np.uint32(z24)
    elif fs[FS_DEPTH_TEST] != 0:
        if not compare(fs[FS_DEPTH_FUNC], z24, np.int64(depth[y, x])):
            return
        if fs[FS_DEPTH_MASK] != 0:
            depth[y, x] = np.uint32(z24)
    r = min(max(r, 0.0), 1.0)
    g = min(max(g, 0.0), 1.0)
    b = min(max(b, 0.0), 1.0)
    a = min(max(a, 0.0), 1.0)
    op = fs[FS_LOGIC_OP]
    if op >= 0:                                      # logic op (4.1.10): instead of blending
        rgba8 = (unorm8(r), unorm8(g), unorm8(b), unorm8(a))
        for c in range(4):
            if fs[FS_MASK_R + c] != 0:
                color[y, x, c] = _logic(op, np.int64(rgba8[c]), np.int64(color[y, x, c]))
        return
    if fs[FS_BLEND] != 0:
        dr = color[y, x, 0] / 255.0
        dg = color[y, x, 1] / 255.0
        db = color[y, x, 2] / 255.0
        da = color[y, x, 3] / 255.0
        s0, s1, s2, s3 = _factor4(fs[FS_BLEND_SRC], r, g, b, a, dr, dg, db, da, fsf)
        d0, d1, d2, d3 = _factor4(fs[FS_BLEND_DST], r, g, b, a, dr, dg, db, da, fsf)
        eq = fs[FS_BLEND_EQUATION]
        r = _equation(eq, r, dr, s0, d0)
        g = _equation(eq, g, dg, s1, d1)
        b = _equation(eq, b, db, s2, d2)
        a = _equation(eq, a, da, s3, d3)
    if fs[FS_MASK_R] != 0:
        color[y, x, 0] = unorm8(r)
    if fs[FS_MASK_R + 1] != 0:
        color[y, x, 1] = unorm8(g)
    if fs[FS_MASK_R + 2] != 0:
        color[y, x, 2] = unorm8(b)
    if fs[FS_MASK_R + 3] != 0:
        color[y, x, 3] = unorm8(a)
