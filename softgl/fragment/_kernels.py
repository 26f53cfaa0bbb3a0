"""The fragment stage in Numba, as one set of functions every raster kernel inlines:

1. the fragment's colour (3.8-3.10, then GL 1.2's colour sum): from the primary colour
   (interpolated, flat, or lit per fragment: lit_call), texturing, then fog;
2. the fragment operations (4.1) in spec order: alpha test -> stencil test -> depth test ->
   blending or logic op -> colour mask -> write.

(The scissor test and the viewport bound are applied by the rasterizers, which never produce a
fragment outside the clip rectangle.)  ``fs`` / ``fsf`` hold the fragment state packed once per
draw (softgl.fragment.ops.pack), in the layouts FS / FSF of softgl.state.layout; a triangle's
varyings are plane equations ``pl`` whose rows the layout VARY names.
"""
import numpy as np

from .._jit import _cached, helper, span_helper
from ..lighting._equation import shade, unit_normal
from ..state.layout import FOG_EXP, FOG_LINEAR, FS, FSF, VARY
from ._texture import (SPEC_LIT, SPEC_NONE, SPEC_PLANE, TU_NEED_LOD, texture_pixel,  # noqa: F401
                       texture_span)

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
    c = FSF.BLEND_COLOR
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
        f = (fsf[FSF.FOG_END] - c) * fsf[FSF.FOG_SCALE]
    elif mode == FOG_EXP:
        f = np.exp(-fsf[FSF.FOG_DENSITY] * c)
    else:
        d = fsf[FSF.FOG_DENSITY] * c
        f = np.exp(-d * d)
    if not (f > 0.0):                 # also NaN
        return 0.0
    return min(f, 1.0)


@helper
def apply_fog(rgba, c, mode, fsf):
    """Blend rgba's colour toward the fog colour by the factor of fog ``mode`` for fog
    coordinate |c|."""
    f = fog_factor(mode, abs(c), fsf)
    for i in range(3):
        rgba[i] = f * rgba[i] + (1.0 - f) * fsf[FSF.FOG_COLOR + i]


@helper
def at(pl, row, wx, wy):
    """The plane ``pl[row]`` at window position (wx, wy)."""
    return pl[row, 0] + pl[row, 1] * wx + pl[row, 2] * wy


@helper
def _lit(pl, vl, wx, wy, inv, back, lights, nlights, material, model, out):
    """Per-fragment lighting: eye position, normal and colour interpolated perspective-correctly
    (1/w plane ``inv``), then the lighting equation."""
    e = 2 + vl[VARY.EYE]
    n = 2 + vl[VARY.NORMAL]
    c = 2 + vl[VARY.COLOR]
    nx, ny, nz = unit_normal(at(pl, n, wx, wy) * inv, at(pl, n + 1, wx, wy) * inv,
                             at(pl, n + 2, wx, wy) * inv)
    shade(at(pl, e, wx, wy) * inv, at(pl, e + 1, wx, wy) * inv, at(pl, e + 2, wx, wy) * inv,
          nx, ny, nz, at(pl, c, wx, wy) * inv, at(pl, c + 1, wx, wy) * inv,
          at(pl, c + 2, wx, wy) * inv, at(pl, c + 3, wx, wy) * inv, back, lights, nlights,
          material, model, out)


@span_helper
def lit_triangle(planes, t, vl, wx, wy, inv, back, lights, nlights, material, model, out):
    """_lit with the planes of triangle ``t`` of ``planes`` (T, rows, 3), read in place: a row
    view per fragment costs a reference count update, contended between the threads."""
    e = 2 + vl[VARY.EYE]
    n = 2 + vl[VARY.NORMAL]
    c = 2 + vl[VARY.COLOR]
    nx, ny, nz = unit_normal(_at3(planes, t, n, wx, wy) * inv,
                             _at3(planes, t, n + 1, wx, wy) * inv,
                             _at3(planes, t, n + 2, wx, wy) * inv)
    shade(_at3(planes, t, e, wx, wy) * inv, _at3(planes, t, e + 1, wx, wy) * inv,
          _at3(planes, t, e + 2, wx, wy) * inv, nx, ny, nz,
          _at3(planes, t, c, wx, wy) * inv, _at3(planes, t, c + 1, wx, wy) * inv,
          _at3(planes, t, c + 2, wx, wy) * inv, _at3(planes, t, c + 3, wx, wy) * inv, back,
          lights, nlights, material, model, out)


@helper
def _at3(planes, t, row, wx, wy):
    """The plane ``planes[t, row]`` at window position (wx, wy) (as ``at``)."""
    return planes[t, row, 0] + planes[t, row, 1] * wx + planes[t, row, 2] * wy


# A kernel without Numba's reference counting: it allocates nothing, and the many array
# arguments of the sampling helpers it inlines otherwise cost an atomic increment and
# decrement each, several times per fragment (measured: a nearest sample took 150 ns, 26 without).
plain_kernel = _cached(_nrt=False)


@plain_kernel
def lit_call(pl, vl, wx, wy, inv, back, lights, nlights, material, model, out):
    """_lit as a call, for the rasterizers: inlined there, the lighting equation added a third
    copy of itself to every kernel's compile time, for no measurable speed."""
    _lit(pl, vl, wx, wy, inv, back, lights, nlights, material, model, out)


def needs_lod(ntex, tu):
    """Does some packed unit compute a level of detail (and so need the fragment's 2x2 quad)?"""
    return any(tu[k, TU_NEED_LOD] == 1 for k in range(ntex))


@plain_kernel
def texture_call(pl, tex_row, ntex, need_lod, tu, tf, texels, tc, px, py, height, spec, spec_row,
                 inv, rgba):
    """Texturing (3.8.13) and the colour sum (3.9) of the one fragment at pixel (px, py), whose
    primary colour is in rgba[0:4], for the rasterizers that shade pixel by pixel (points, and
    shade_visible, whose neighbours may come from other triangles): softgl.fragment._texture's
    texture_span of that pixel into the span buffer ``tc`` (span_buffer(ntex, 1)), then its
    texture_pixel.  (``inv``, 1/(1/w) at the pixel, is recomputed there from the plane.)

    Triangles call texture_span once per span of a row instead, then texture_pixel per
    fragment: calls, not inlined, so that the untextured pixel loop stays as it was (its only
    trace of this is one test of a value fixed per kernel call)."""
    texture_span(pl, tex_row, ntex, need_lod, tu, tf, texels, tc, px, px + 1, py, height, spec,
                 spec_row)
    texture_pixel(tc, 0, spec, rgba)


@helper
def fragment_color(pl, fog_row, fog, wx, wy, inv, fsf, rgba):
    """The fragment's colour from its primary colour in rgba (interpolated, flat, or lit per
    fragment), after texturing and the colour sum (texture_call, when the draw has them):
    fog (3.10: ``fog`` the mode, the coordinate from the plane ``fog_row``, ``inv`` = 1/(1/w)
    at the fragment).  The rows and modes come from the draw's layout, read once per kernel
    call by the caller: per fragment they would be loads the compiler cannot hoist past the
    framebuffer writes."""
    if fog != 0:
        apply_fog(rgba, at(pl, fog_row, wx, wy) * inv, fog, fsf)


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
def write_plain(x, y, z24, r, g, b, a, color, depth):
    """What fragment() does when fs[FS.PLAIN], for a fragment that passed the early depth test
    (colours clamped to [0, 1]: unorm8 gives 0 below)."""
    depth[y, x] = np.uint32(z24)
    color[y, x, 0] = unorm8(min(r, 1.0))
    color[y, x, 1] = unorm8(min(g, 1.0))
    color[y, x, 2] = unorm8(min(b, 1.0))
    color[y, x, 3] = unorm8(min(a, 1.0))


@helper
def fragment(x, y, z24, r, g, b, a, color, depth, stencil, fs, fsf):
    """Run one fragment at pixel (x, y) (inside the buffers) through the fragment operations."""
    if fs[FS.ALPHA_TEST] != 0:
        if not compare(fs[FS.ALPHA_FUNC], a, fsf[FSF.ALPHA_REF]):
            return
    if fs[FS.STENCIL_TEST] != 0:
        s = np.int64(stencil[y, x])
        ref = fs[FS.STENCIL_REF]
        m = fs[FS.STENCIL_MASK]
        wm = fs[FS.STENCIL_WRITEMASK]
        if not compare(fs[FS.STENCIL_FUNC], ref & m, s & m):
            ns = _stencil_op(fs[FS.STENCIL_SFAIL], s, ref)
            stencil[y, x] = np.uint8((s & ~wm) | (ns & wm))
            return
        if fs[FS.DEPTH_TEST] != 0:
            passed = compare(fs[FS.DEPTH_FUNC], z24, np.int64(depth[y, x]))
        else:
            passed = True
        ns = _stencil_op(fs[FS.STENCIL_DPPASS] if passed else fs[FS.STENCIL_DPFAIL], s, ref)
        stencil[y, x] = np.uint8((s & ~wm) | (ns & wm))
        if not passed:
            return
        if fs[FS.DEPTH_TEST] != 0 and fs[FS.DEPTH_MASK] != 0:
            depth[y, x] = np.uint32(z24)
    elif fs[FS.DEPTH_TEST] != 0:
        if not compare(fs[FS.DEPTH_FUNC], z24, np.int64(depth[y, x])):
            return
        if fs[FS.DEPTH_MASK] != 0:
            depth[y, x] = np.uint32(z24)
    r = min(max(r, 0.0), 1.0)
    g = min(max(g, 0.0), 1.0)
    b = min(max(b, 0.0), 1.0)
    a = min(max(a, 0.0), 1.0)
    op = fs[FS.LOGIC_OP]
    if op >= 0:                                      # logic op (4.1.10): instead of blending
        rgba8 = (unorm8(r), unorm8(g), unorm8(b), unorm8(a))
        for c in range(4):
            if fs[FS.MASK + c] != 0:
                color[y, x, c] = _logic(op, np.int64(rgba8[c]), np.int64(color[y, x, c]))
        return
    if fs[FS.BLEND] != 0:
        dr = color[y, x, 0] / 255.0
        dg = color[y, x, 1] / 255.0
        db = color[y, x, 2] / 255.0
        da = color[y, x, 3] / 255.0
        s0, s1, s2, s3 = _factor4(fs[FS.BLEND_SRC], r, g, b, a, dr, dg, db, da, fsf)
        d0, d1, d2, d3 = _factor4(fs[FS.BLEND_DST], r, g, b, a, dr, dg, db, da, fsf)
        eq = fs[FS.BLEND_EQUATION]
        r = _equation(eq, r, dr, s0, d0)
        g = _equation(eq, g, dg, s1, d1)
        b = _equation(eq, b, db, s2, d2)
        a = _equation(eq, a, da, s3, d3)
    if fs[FS.MASK] != 0:
        color[y, x, 0] = unorm8(r)
    if fs[FS.MASK + 1] != 0:
        color[y, x, 1] = unorm8(g)
    if fs[FS.MASK + 2] != 0:
        color[y, x, 2] = unorm8(b)
    if fs[FS.MASK + 3] != 0:
        color[y, x, 3] = unorm8(a)
