"""Texture sampling and the texture environment (3.8.8-3.8.13) as llvmpipe computes them
(Mesa 22.3, gallivm lp_bld_sample*.c; the rules and their checks: shared/texture-rules.md).

The rasterizers call ``apply_textures`` per fragment with, for each packed unit, the
interpolated (s, t, r, q) at the fragment and at the top-left, top-right and bottom-left pixels
of its 2x2 quad (llvmpipe's y-down quads, helper pixels included, all from the plane
equations); it projects, picks the level of detail per quad, samples and applies each unit's
environment in unit order, and returns the new colour.  Points and lines call it the same way
(a point's coordinates are the same at every pixel: no minification).  ``add_secondary`` is the
colour sum of GL_SEPARATE_SPECULAR_COLOR, after texturing and before fog.

Everything is float32, as llvmpipe's shader, except the 8-bit fixed-point ("AoS") filtering
llvmpipe uses for 8-bit textures whose wraps are all GL_REPEAT / GL_CLAMP_TO_EDGE: coordinates
quantized to 1/256 texel (round half to even), lerps ``a + ((w (b - a) + 128) >> 8)``, x then y.
Everything else (GL_CLAMP, GL_MIRRORED_REPEAT, border colours, channels wider than 8 bits) is the
float ("SoA") path with fused multiply-adds.
"""
import math
import sys

import numpy as np

from .._jit import allocating_helper, helper, span_call

f32 = np.float32

# tu (int64, one row per packed unit) layout
TU_DIMS = 0                # 1 or 2
TU_BASE = 1                # BASE_* below
TU_ENV = 2                 # ENV_* below
TU_MIN = 3                 # MIN_* below
TU_MAG = 4                 # 0 nearest, 1 linear
TU_WRAP_S, TU_WRAP_T = 5, 6   # WRAP_* below
TU_FIXED = 7               # 1: the 8-bit fixed-point path
TU_LAST = 8                # last mipmap level, relative to the base level (0: no mipmaps)
TU_NEED_LOD = 9            # a level of detail is computed (min != mag filter, or mipmaps)
TU_LOD_ADJUST = 10         # LOD bias or LOD clamps in effect
TU_LEVELS = 11             # 11 + 3 i: offset (in texels), width, height of level i (from the base)
TU_SIZE = TU_LEVELS + 3 * 15
# tf (float32) layout
TF_BORDER = 0              # 0..3: the border colour as a texel of the base format
TF_ENV_COLOR = 4           # 4..7: GL_TEXTURE_ENV_COLOR
TF_LOD_BIAS, TF_MIN_LOD, TF_MAX_LOD = 8, 9, 10
TF_SIZE = 11

BASE_ALPHA, BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY, BASE_RGB, BASE_RGBA = range(6)
ENV_MODULATE, ENV_DECAL, ENV_BLEND, ENV_REPLACE, ENV_ADD = range(5)
(MIN_NEAREST, MIN_LINEAR, MIN_NEAREST_MIPMAP_NEAREST, MIN_LINEAR_MIPMAP_NEAREST,
 MIN_NEAREST_MIPMAP_LINEAR, MIN_LINEAR_MIPMAP_LINEAR) = range(6)
WRAP_REPEAT, WRAP_CLAMP, WRAP_CLAMP_TO_EDGE, WRAP_MIRRORED_REPEAT, WRAP_CLAMP_TO_BORDER = range(5)

_INV255 = f32(1.0 / 255.0)
_ONE = f32(1.0)
_HALF = f32(0.5)
_ALMOST_ONE = f32(0.99999994)     # 0x1.fffffep-1
_BIG = f32(1 << 30)               # coordinates are clamped here before int conversion


@helper
def fma32(a, b, c):
    """float32 fused multiply-add (llvm.fmuladd fuses on the machines llvmpipe targets): the
    product of two float32 is exact in float64, so one rounding to float32 remains (a double
    rounding only in cases far below a texel's resolution)."""
    return f32(np.float64(a) * np.float64(b) + np.float64(c))


@helper
def _safe(x):
    """A float32 coordinate ready for int conversion: NaN -> -2^30, clamped to +-2^30."""
    if not (x > -_BIG):
        return -_BIG
    if x > _BIG:
        return _BIG
    return x


@helper
def _floor_int(x):
    return np.int64(np.floor(_safe(x)))


@helper
def lerp8(w, a, b):
    """llvmpipe's 8-bit lerp (pmulhrsw with weights 0..255 and deltas << 7)."""
    return a + ((w * (b - a) + 128) >> 8)


@helper
def _mirror(s):
    """lp_build_coord_mirror(posOnly): |2 (s/2 - round(s/2))| in [0, 1]."""
    h = f32(s * _HALF)
    m = f32(h - f32(np.rint(h)))
    m = f32(abs(f32(m + m)))
    return m if m > f32(0.0) else f32(0.0)


@helper
def _fract(s):
    return f32(s - f32(np.floor(s)))


# --- texel fetch ---------------------------------------------------------------------------

# The texels of a level: uint32 words, one per texel, the channels r, g, b, a in memory order
# (a view of the object's flat uint8 levels: softgl.fragment.texture); channel c's bits:
_CHANNEL_SHIFT = (0, 8, 16, 24) if sys.byteorder == "little" else (24, 16, 8, 0)


@helper
def _texel8(tex, off, w, x, y, c):
    return (np.int64(tex[off + y * w + x]) >> _CHANNEL_SHIFT[c]) & 255


# --- nearest ------------------------------------------------------------------------------

@helper
def _nearest_index(s, n, wrap):
    """Texel index of coordinate s over n texels; -1 for a border texel (CLAMP_TO_BORDER)."""
    if wrap == WRAP_REPEAT:
        if (n & (n - 1)) == 0:
            return _floor_int(f32(s * f32(n))) & (n - 1)
        fr = _fract(s)
        if not (fr < _ALMOST_ONE):
            fr = _ALMOST_ONE                           # also NaN
        return np.int64(f32(fr * f32(n)))           # trunc
    if wrap == WRAP_MIRRORED_REPEAT:
        i = np.int64(f32(_mirror(s) * f32(n)))
        return i if i < n - 1 else n - 1
    if wrap == WRAP_CLAMP_TO_BORDER:
        i = _floor_int(f32(s * f32(n)))
        return i if 0 <= i < n else -1
    i = _floor_int(f32(s * f32(n)))                # CLAMP, CLAMP_TO_EDGE
    if i < 0:
        return 0
    return i if i < n else n - 1


@helper
def _nearest(tu, tf, tex, k, level, s, t, fixed):
    """(r, g, b, a): 8-bit ints when ``fixed``, else float32 (border colour included)."""
    off = tu[k, TU_LEVELS + 3 * level]
    w = tu[k, TU_LEVELS + 3 * level + 1]
    h = tu[k, TU_LEVELS + 3 * level + 2]
    i = _nearest_index(s, w, tu[k, TU_WRAP_S])
    j = _nearest_index(t, h, tu[k, TU_WRAP_T]) if tu[k, TU_DIMS] == 2 else np.int64(0)
    if i < 0 or j < 0:
        return (tf[k, TF_BORDER], tf[k, TF_BORDER + 1], tf[k, TF_BORDER + 2],
                tf[k, TF_BORDER + 3])
    if fixed:
        return (f32(_texel8(tex, off, w, i, j, 0)), f32(_texel8(tex, off, w, i, j, 1)),
                f32(_texel8(tex, off, w, i, j, 2)), f32(_texel8(tex, off, w, i, j, 3)))
    return (f32(_texel8(tex, off, w, i, j, 0)) * _INV255,
            f32(_texel8(tex, off, w, i, j, 1)) * _INV255,
            f32(_texel8(tex, off, w, i, j, 2)) * _INV255,
            f32(_texel8(tex, off, w, i, j, 3)) * _INV255)


# --- 8-bit fixed-point bilinear (lp_bld_sample_aos.c) ---------------------------------------

@helper
def _fixed_taps(s, n, wrap):
    """(i0, i1, weight 0..255) for the fixed-point path (REPEAT or CLAMP_TO_EDGE)."""
    pot = (n & (n - 1)) == 0
    if wrap == WRAP_REPEAT and not pot:
        ci = np.int64(np.rint(_safe(f32(_fract(s) * f32(n * 256))))) - 128
        i0 = ci >> 8
        wgt = ci & 255
        if i0 < 0:
            i0 = n - 1
        if i0 > n - 1:
            i0 = n - 1
        return i0, (0 if i0 == n - 1 else i0 + 1), wgt
    ci = np.int64(np.rint(_safe(f32(s * f32(n * 256))))) - 128
    i0 = ci >> 8
    wgt = ci & 255
    if wrap == WRAP_REPEAT:
        i0 = i0 & (n - 1)
        return i0, (0 if i0 == n - 1 else i0 + 1), wgt
    i1 = i0 + 1                                   # CLAMP_TO_EDGE: both indices clamped
    i0 = 0 if i0 < 0 else (n - 1 if i0 > n - 1 else i0)
    i1 = 0 if i1 < 0 else (n - 1 if i1 > n - 1 else i1)
    return i0, i1, wgt


@helper
def _fixed_linear(tu, tex, k, level, s, t):
    off = tu[k, TU_LEVELS + 3 * level]
    w = tu[k, TU_LEVELS + 3 * level + 1]
    h = tu[k, TU_LEVELS + 3 * level + 2]
    i0, i1, ws = _fixed_taps(s, w, tu[k, TU_WRAP_S])
    if tu[k, TU_DIMS] == 2:
        j0, j1, wt = _fixed_taps(t, h, tu[k, TU_WRAP_T])
    else:
        j0, j1, wt = np.int64(0), np.int64(0), np.int64(0)
    r = lerp8(wt, lerp8(ws, _texel8(tex, off, w, i0, j0, 0), _texel8(tex, off, w, i1, j0, 0)),
              lerp8(ws, _texel8(tex, off, w, i0, j1, 0), _texel8(tex, off, w, i1, j1, 0)))
    g = lerp8(wt, lerp8(ws, _texel8(tex, off, w, i0, j0, 1), _texel8(tex, off, w, i1, j0, 1)),
              lerp8(ws, _texel8(tex, off, w, i0, j1, 1), _texel8(tex, off, w, i1, j1, 1)))
    b = lerp8(wt, lerp8(ws, _texel8(tex, off, w, i0, j0, 2), _texel8(tex, off, w, i1, j0, 2)),
              lerp8(ws, _texel8(tex, off, w, i0, j1, 2), _texel8(tex, off, w, i1, j1, 2)))
    a = lerp8(wt, lerp8(ws, _texel8(tex, off, w, i0, j0, 3), _texel8(tex, off, w, i1, j0, 3)),
              lerp8(ws, _texel8(tex, off, w, i0, j1, 3), _texel8(tex, off, w, i1, j1, 3)))
    return f32(r), f32(g), f32(b), f32(a)


# --- float bilinear (lp_bld_sample_soa.c lp_build_sample_wrap_linear) ------------------------

@helper
def _float_taps(s, n, wrap):
    """(i0, i1, weight) for the float path; an index of -1 is a border texel."""
    nf = f32(n)
    if wrap == WRAP_REPEAT:
        if (n & (n - 1)) == 0:
            u = f32(f32(s * nf) - _HALF)
            fl = f32(np.floor(_safe(u)))
            i0 = np.int64(fl)
            return i0 & (n - 1), (i0 + 1) & (n - 1), f32(u - fl)
        u = f32(f32(_fract(s) * nf) - _HALF)
        fl = f32(np.floor(_safe(u)))
        i0 = np.int64(fl)
        if u < f32(0.0):
            i0 = n - 1
        return i0, (0 if i0 == n - 1 else i0 + 1), f32(u - fl)
    if wrap == WRAP_CLAMP:
        u = f32(s * nf)
        u = f32(0.0) if not (u > f32(0.0)) else (nf if u > nf else u)
        u = f32(u - _HALF)
        fl = f32(np.floor(u))
        i0 = np.int64(fl)
        return (i0 if 0 <= i0 < n else -1), (i0 + 1 if i0 + 1 < n else -1), f32(u - fl)
    if wrap == WRAP_CLAMP_TO_EDGE:
        u = f32(s * nf)
        u = nf if not (u < nf) else u
        u = f32(u - _HALF)
        u = f32(0.0) if not (u > f32(0.0)) else u
        fl = f32(np.floor(u))
        i0 = np.int64(fl)
        return i0, (i0 + 1 if i0 + 1 < n else n - 1), f32(u - fl)
    if wrap == WRAP_MIRRORED_REPEAT:
        u = f32(f32(_mirror(s) * nf) - _HALF)
        fl = f32(np.floor(u))
        i0 = np.int64(fl)
        i1 = i0 + 1
        return (i0 if i0 > 0 else 0), (i1 if i1 < n else n - 1), f32(u - fl)
    u = f32(_safe(f32(s * nf)) - _HALF)             # CLAMP_TO_BORDER
    fl = f32(np.floor(u))
    i0 = np.int64(fl)
    return (i0 if 0 <= i0 < n else -1), (i0 + 1 if 0 <= i0 + 1 < n else -1), f32(u - fl)


@helper
def _texelf(tf, tex, k, off, w, i, j, c):
    if i < 0 or j < 0:
        return tf[k, TF_BORDER + c]
    return f32(_texel8(tex, off, w, i, j, c)) * _INV255


@helper
def _float_channel(tf, tex, k, off, w, i0, i1, j0, j1, ws, wt, c):
    a = _texelf(tf, tex, k, off, w, i0, j0, c)
    b = _texelf(tf, tex, k, off, w, i1, j0, c)
    top = fma32(ws, f32(b - a), a)
    a = _texelf(tf, tex, k, off, w, i0, j1, c)
    b = _texelf(tf, tex, k, off, w, i1, j1, c)
    bottom = fma32(ws, f32(b - a), a)
    return fma32(wt, f32(bottom - top), top)


@helper
def _float_linear(tu, tf, tex, k, level, s, t):
    off = tu[k, TU_LEVELS + 3 * level]
    w = tu[k, TU_LEVELS + 3 * level + 1]
    h = tu[k, TU_LEVELS + 3 * level + 2]
    i0, i1, ws = _float_taps(s, w, tu[k, TU_WRAP_S])
    if tu[k, TU_DIMS] == 2:
        j0, j1, wt = _float_taps(t, h, tu[k, TU_WRAP_T])
    else:
        j0, j1, wt = np.int64(0), np.int64(0), f32(0.0)
    return (_float_channel(tf, tex, k, off, w, i0, i1, j0, j1, ws, wt, 0),
            _float_channel(tf, tex, k, off, w, i0, i1, j0, j1, ws, wt, 1),
            _float_channel(tf, tex, k, off, w, i0, i1, j0, j1, ws, wt, 2),
            _float_channel(tf, tex, k, off, w, i0, i1, j0, j1, ws, wt, 3))


@helper
def _sample_level(tu, tf, tex, k, level, s, t, linear, fixed):
    if linear:
        if fixed:
            return _fixed_linear(tu, tex, k, level, s, t)
        return _float_linear(tu, tf, tex, k, level, s, t)
    return _nearest(tu, tf, tex, k, level, s, t, fixed)


# --- level of detail (lp_bld_sample.c lp_build_rho, lp_build_lod_selector) -------------------

@helper
def _exponent_bits(x):
    """The biased exponent field of a positive float32 x (0 for zero)."""
    if not (x > f32(0.0)):
        return np.int64(0)
    e = np.int64((f32(x).view(np.int32) >> 23) & 255)    # (255 for inf)
    if e == 0:                                            # subnormal: as frexp counts it
        return np.int64(math.frexp(np.float64(x))[1] + 126)
    return e


@helper
def _fast_log2(x):
    """lp_build_fast_log2 of a float32 x = m 2^e (m in [1, 2)): (e - 1) + m, piecewise linear
    in the mantissa (exact at powers of two, up to 0.086 below log2 in between).  From the
    float's bits (a library frexp cost as much as the rest of a quad's level of detail)."""
    if not (x > f32(0.0)):
        return f32(-127.0)
    if not (x < np.inf):
        return f32(128.0)
    bits = f32(x).view(np.int32)
    e = (bits >> 23) & 255
    if e == 0:                                # subnormal: frexp normalises it
        m, e2 = math.frexp(np.float64(x))     # x = m 2^e2, m in [0.5, 1)
        return f32(f32(e2 - 2) + f32(m + m))
    m = np.int32((bits & 0x7FFFFF) | 0x3F800000).view(np.float32)     # in [1, 2)
    return f32(f32(e - 128) + m)


@helper
def _rho(tu, k, s0, t0, s1, t1, s2, t2):
    """rho^2 (2D) or rho (1D) of a quad from its top-left (s0, t0), top-right (s1, t1) and
    bottom-left (s2, t2) projected coordinates, in texels of the base level."""
    w = f32(tu[k, TU_LEVELS + 1])
    dsdx, dsdy = f32(s1 - s0), f32(s2 - s0)
    if tu[k, TU_DIMS] == 1:
        return f32(w * max(abs(dsdx), abs(dsdy)))
    h = f32(tu[k, TU_LEVELS + 2])
    dtdx, dtdy = f32(t1 - t0), f32(t2 - t0)
    ax, ay = f32(dsdx * w), f32(dtdx * h)
    bx, by = f32(dsdy * w), f32(dtdy * h)
    a = f32(f32(ax * ax) + f32(ay * ay))
    b = f32(f32(bx * bx) + f32(by * by))
    return a if a > b else b


@helper
def select_level(tu, tf, k, rho):
    """What packed unit k samples for a quad whose rho (``_rho``) is given (ignored when the
    unit needs no level of detail): (level, frac, linear): the level, the weight of level + 1
    (0: that level alone) and whether the filter is linear.  A function of the quad alone, so
    the span sampler takes it once per 2x2 quad."""
    last = tu[k, TU_LAST]
    minf = tu[k, TU_MIN]
    minify = False
    lod = f32(0.0)
    if tu[k, TU_NEED_LOD] == 1:
        rho2 = rho if tu[k, TU_DIMS] == 2 else f32(rho * rho)
        if tu[k, TU_LOD_ADJUST] == 1:
            lod = f32(f32(_fast_log2(rho2) * _HALF) + tf[k, TF_LOD_BIAS])
            if lod < tf[k, TF_MIN_LOD]:
                lod = tf[k, TF_MIN_LOD]
            if lod > tf[k, TF_MAX_LOD]:
                lod = tf[k, TF_MAX_LOD]
            minify = lod > f32(0.0)
        else:
            # the switch point is c = 0 for every filter pair (texture-rules 4, 9)
            minify = (rho2 > _ONE) if tu[k, TU_DIMS] == 2 else (rho > _ONE)
    if not minify:
        return np.int64(0), f32(0.0), tu[k, TU_MAG] == 1
    linear = minf == MIN_LINEAR or minf == MIN_LINEAR_MIPMAP_NEAREST or \
        minf == MIN_LINEAR_MIPMAP_LINEAR
    if minf == MIN_NEAREST or minf == MIN_LINEAR:
        return np.int64(0), f32(0.0), linear
    if minf == MIN_NEAREST_MIPMAP_NEAREST or minf == MIN_LINEAR_MIPMAP_NEAREST:
        if tu[k, TU_LOD_ADJUST] == 1:
            level = np.int64(np.floor(f32(lod + _HALF)))
        elif tu[k, TU_DIMS] == 2:
            level = (_exponent_bits(rho) - 126) >> 1       # round(log2 rho), exactly
        else:
            level = _exponent_bits(f32(rho * f32(1.4142135))) - 127
        level = 0 if level < 0 else (last if level > last else level)
        return np.int64(level), f32(0.0), linear
    if tu[k, TU_LOD_ADJUST] == 0:
        rho2 = rho if tu[k, TU_DIMS] == 2 else f32(rho * rho)
        lod = f32(_fast_log2(rho2) * _HALF)
    fl = f32(np.floor(lod))
    l0 = np.int64(fl)
    frac = f32(lod - fl)
    if l0 < 0:
        l0, frac = 0, f32(0.0)
    elif l0 >= last:
        l0, frac = last, f32(0.0)
    return np.int64(l0), frac, linear


# The 8-bit path filters two channels per integer: a texel's bytes 0 and 2 in one ("lo"),
# bytes 1 and 3 in the other ("hi"), each in a 16-bit lane.  lerp8(w, a, b) = a + ((w (b - a) +
# 128) >> 8) is (a (256 - w) + b w + 128) >> 8 (a is an integer), whose terms are never negative
# and stay below 2^16 for w in 0..255: no lane carries into the next.
_LANES = 0x00FF00FF
_LANES_HALF = 0x00800080


@helper
def _lerp_lanes(w, a, b):
    """lerp8 on both lanes of a and b."""
    return ((a * (256 - w) + b * w + _LANES_HALF) >> 8) & _LANES


@helper
def _lanes_channel(lo, hi, c):
    """Channel c (8-bit int) of a texel split into lanes."""
    sh = _CHANNEL_SHIFT[c]
    return ((hi if sh & 8 else lo) >> (sh & 16)) & 255


@helper
def _fixed_level(tex, off, w, h, wrap_s, wrap_t, two, linear, s, t):
    """The 8-bit texel at (s, t) of the level at texel offset ``off``, w x h texels, on the
    fixed-point path (8-bit texture, wraps GL_REPEAT / GL_CLAMP_TO_EDGE: no border texels),
    nearest or bilinear, as lanes (lo, hi): what _nearest and _fixed_linear give, channel for
    channel."""
    if not linear:
        i = _nearest_index(s, w, wrap_s)
        j = _nearest_index(t, h, wrap_t) if two else np.int64(0)
        if i < 0 or j < 0:                      # (no border on this path; kept in bounds)
            i, j = np.int64(0), np.int64(0)
        x = np.int64(tex[off + j * w + i])
        return x & _LANES, (x >> 8) & _LANES
    i0, i1, ws = _fixed_taps(s, w, wrap_s)
    if two:
        j0, j1, wt = _fixed_taps(t, h, wrap_t)
    else:
        j0, j1, wt = np.int64(0), np.int64(0), np.int64(0)
    x00 = np.int64(tex[off + j0 * w + i0])
    x01 = np.int64(tex[off + j0 * w + i1])
    x10 = np.int64(tex[off + j1 * w + i0])
    x11 = np.int64(tex[off + j1 * w + i1])
    lo = _lerp_lanes(wt, _lerp_lanes(ws, x00 & _LANES, x01 & _LANES),
                     _lerp_lanes(ws, x10 & _LANES, x11 & _LANES))
    hi = _lerp_lanes(wt, _lerp_lanes(ws, (x00 >> 8) & _LANES, (x01 >> 8) & _LANES),
                     _lerp_lanes(ws, (x10 >> 8) & _LANES, (x11 >> 8) & _LANES))
    return lo, hi


@helper
def _level_at(tu, k, level):
    """(texel offset, width, height) of packed unit k's level ``level``."""
    return (tu[k, TU_LEVELS + 3 * level], tu[k, TU_LEVELS + 3 * level + 1],
            tu[k, TU_LEVELS + 3 * level + 2])


@helper
def sample_selected(tu, tf, tex, k, level, frac, linear, s, t, off0, w0, h0, off1, w1, h1):
    """The texel (float32 r, g, b, a, swizzled by base format) packed unit k gives at the
    projected (s, t) on ``level`` (at texel offset off0, w0 x h0), blended with level + 1
    (off1, w1, h1) by ``frac`` (select_level): what sample_unit gives, the 8-bit path kept in
    integers until the end."""
    if tu[k, TU_FIXED] == 1:
        ws, wt, two = tu[k, TU_WRAP_S], tu[k, TU_WRAP_T], tu[k, TU_DIMS] == 2
        lo, hi = _fixed_level(tex, off0, w0, h0, ws, wt, two, linear, s, t)
        if frac > f32(0.0):
            lo1, hi1 = _fixed_level(tex, off1, w1, h1, ws, wt, two, linear, s, t)
            w8 = np.int64(f32(frac * f32(256.0)))      # truncated 8-bit weight
            lo = _lerp_lanes(w8, lo, lo1)
            hi = _lerp_lanes(w8, hi, hi1)
        return (f32(_lanes_channel(lo, hi, 0)) * _INV255, f32(_lanes_channel(lo, hi, 1)) * _INV255,
                f32(_lanes_channel(lo, hi, 2)) * _INV255, f32(_lanes_channel(lo, hi, 3)) * _INV255)
    r, g, b, a = _sample_level(tu, tf, tex, k, level, s, t, linear, False)
    if frac > f32(0.0):
        r1, g1, b1, a1 = _sample_level(tu, tf, tex, k, level + 1, s, t, linear, False)
        r = fma32(frac, f32(r1 - r), r)
        g = fma32(frac, f32(g1 - g), g)
        b = fma32(frac, f32(b1 - b), b)
        a = fma32(frac, f32(a1 - a), a)
    return r, g, b, a


@helper
def sample_unit(tu, tf, tex, k, s, t, rho):
    """The texel (float32 r, g, b, a, swizzled by base format) packed unit k gives at the
    projected (s, t), for a quad whose rho (``_rho``) is given (ignored when the unit needs no
    level of detail).  The plain per-pixel form (apply_textures, the tests' oracle); the
    rasterizers use texture_span, which gives the same bits."""
    last = tu[k, TU_LAST]
    fixed = tu[k, TU_FIXED] == 1
    minf = tu[k, TU_MIN]
    minify = False
    lod = f32(0.0)
    if tu[k, TU_NEED_LOD] == 1:
        rho2 = rho if tu[k, TU_DIMS] == 2 else f32(rho * rho)
        if tu[k, TU_LOD_ADJUST] == 1:
            lod = f32(f32(_fast_log2(rho2) * _HALF) + tf[k, TF_LOD_BIAS])
            if lod < tf[k, TF_MIN_LOD]:
                lod = tf[k, TF_MIN_LOD]
            if lod > tf[k, TF_MAX_LOD]:
                lod = tf[k, TF_MAX_LOD]
            minify = lod > f32(0.0)
        else:
            # the switch point is c = 0 for every filter pair (texture-rules 4, 9)
            minify = (rho2 > _ONE) if tu[k, TU_DIMS] == 2 else (rho > _ONE)
    if not minify:
        r, g, b, a = _sample_level(tu, tf, tex, k, 0, s, t, tu[k, TU_MAG] == 1, fixed)
    else:
        linear = minf == MIN_LINEAR or minf == MIN_LINEAR_MIPMAP_NEAREST or \
            minf == MIN_LINEAR_MIPMAP_LINEAR
        if minf == MIN_NEAREST or minf == MIN_LINEAR:
            r, g, b, a = _sample_level(tu, tf, tex, k, 0, s, t, linear, fixed)
        elif minf == MIN_NEAREST_MIPMAP_NEAREST or minf == MIN_LINEAR_MIPMAP_NEAREST:
            if tu[k, TU_LOD_ADJUST] == 1:
                level = np.int64(np.floor(f32(lod + _HALF)))
            elif tu[k, TU_DIMS] == 2:
                level = (_exponent_bits(rho) - 126) >> 1       # round(log2 rho), exactly
            else:
                level = _exponent_bits(f32(rho * f32(1.4142135))) - 127
            level = 0 if level < 0 else (last if level > last else level)
            r, g, b, a = _sample_level(tu, tf, tex, k, level, s, t, linear, fixed)
        else:
            if tu[k, TU_LOD_ADJUST] == 0:
                rho2 = rho if tu[k, TU_DIMS] == 2 else f32(rho * rho)
                lod = f32(_fast_log2(rho2) * _HALF)
            fl = f32(np.floor(lod))
            l0 = np.int64(fl)
            frac = f32(lod - fl)
            if l0 < 0:
                l0, frac = 0, f32(0.0)
            elif l0 >= last:
                l0, frac = last, f32(0.0)
            r, g, b, a = _sample_level(tu, tf, tex, k, l0, s, t, linear, fixed)
            if frac > f32(0.0):
                r1, g1, b1, a1 = _sample_level(tu, tf, tex, k, l0 + 1, s, t, linear, fixed)
                if fixed:
                    w8 = np.int64(f32(frac * f32(256.0)))      # truncated 8-bit weight
                    r = f32(lerp8(w8, np.int64(r), np.int64(r1)))
                    g = f32(lerp8(w8, np.int64(g), np.int64(g1)))
                    b = f32(lerp8(w8, np.int64(b), np.int64(b1)))
                    a = f32(lerp8(w8, np.int64(a), np.int64(a1)))
                else:
                    r = fma32(frac, f32(r1 - r), r)
                    g = fma32(frac, f32(g1 - g), g)
                    b = fma32(frac, f32(b1 - b), b)
                    a = fma32(frac, f32(a1 - a), a)
    if fixed:
        return r * _INV255, g * _INV255, b * _INV255, a * _INV255
    return r, g, b, a


# --- the texture environment (3.8.13; Mesa's per-base-format table, texture-rules 5) -----------

@helper
def tex_env(mode, base, cr, cg, cb, ca, r, g, b, a, tr, tg, tb, ta):
    """Environment ``mode`` (ENV_*) of a texture of base format ``base`` (BASE_*) with
    GL_TEXTURE_ENV_COLOR (cr, cg, cb, ca): fragment colour (r, g, b, a) and texel (tr, tg, tb,
    ta), float32 -> the new colour."""
    if base == BASE_ALPHA:                     # the texture has no colour: Cf passes
        if mode == ENV_REPLACE:
            return r, g, b, ta
        if mode == ENV_DECAL:
            return r, g, b, a
        return r, g, b, f32(a * ta)            # MODULATE, BLEND, ADD
    has_alpha = base == BASE_RGBA or base == BASE_LUMINANCE_ALPHA
    if base == BASE_INTENSITY:
        if mode == ENV_REPLACE:
            return tr, tg, tb, ta
        if mode == ENV_MODULATE:
            return f32(r * tr), f32(g * tg), f32(b * tb), f32(a * ta)
        if mode == ENV_DECAL:
            return r, g, b, a
        if mode == ENV_BLEND:
            return (f32(f32(cr * tr) + f32(r * f32(_ONE - tr))),
                    f32(f32(cg * tg) + f32(g * f32(_ONE - tg))),
                    f32(f32(cb * tb) + f32(b * f32(_ONE - tb))),
                    f32(f32(ca * ta) + f32(a * f32(_ONE - ta))))
        return (min(f32(r + tr), _ONE), min(f32(g + tg), _ONE), min(f32(b + tb), _ONE),
                min(f32(a + ta), _ONE))         # ADD
    out_a = f32(a * ta) if has_alpha else a
    if mode == ENV_REPLACE:
        return tr, tg, tb, (ta if has_alpha else a)
    if mode == ENV_MODULATE:
        return f32(r * tr), f32(g * tg), f32(b * tb), out_a
    if mode == ENV_DECAL:
        if base == BASE_RGB:
            return tr, tg, tb, a
        if base == BASE_RGBA:
            inv = f32(_ONE - ta)
            return (f32(f32(tr * ta) + f32(r * inv)), f32(f32(tg * ta) + f32(g * inv)),
                    f32(f32(tb * ta) + f32(b * inv)), a)
        return r, g, b, a                      # L, LA: the fragment colour (NV_texture_shader)
    if mode == ENV_BLEND:
        return (f32(f32(cr * tr) + f32(r * f32(_ONE - tr))),
                f32(f32(cg * tg) + f32(g * f32(_ONE - tg))),
                f32(f32(cb * tb) + f32(b * f32(_ONE - tb))), out_a)
    return min(f32(r + tr), _ONE), min(f32(g + tg), _ONE), min(f32(b + tb), _ONE), out_a


# --- the per-fragment entry points -------------------------------------------------------------

@helper
def _project(c):
    """(s, t) * (1 / q) in float32 (texture2DProj lowered as coord * rcp(q))."""
    inv = f32(_ONE / f32(c[3]))
    return f32(f32(c[0]) * inv), f32(f32(c[1]) * inv)


@helper
def apply_textures(n, tu, tf, texels, tc, r, g, b, a):
    """Texture the fragment colour (r, g, b, a) with the n packed units, in unit order.

    ``tc``: float32 (MAX_TEXTURE_UNITS, 4, 4): for packed unit k, the interpolated (s, t, r,
    q) at [k, 0] this fragment, [k, 1] the top-left, [k, 2] the top-right and [k, 3] the
    bottom-left pixel of its 2x2 quad in llvmpipe's y-down space.  ``texels``: the tuple of
    PackedTextures.texels.  Returns the float32 colour."""
    r, g, b, a = f32(r), f32(g), f32(b), f32(a)
    for k in range(n):
        s, t = _project(tc[k, 0])
        rho = f32(0.0)
        if tu[k, TU_NEED_LOD] == 1:
            s0, t0 = _project(tc[k, 1])
            s1, t1 = _project(tc[k, 2])
            s2, t2 = _project(tc[k, 3])
            rho = _rho(tu, k, s0, t0, s1, t1, s2, t2)
        tr, tg, tb, ta = sample_unit(tu, tf, texels[k], k, s, t, rho)
        r, g, b, a = tex_env(tu[k, TU_ENV], tu[k, TU_BASE], tf[k, TF_ENV_COLOR],
                             tf[k, TF_ENV_COLOR + 1], tf[k, TF_ENV_COLOR + 2],
                             tf[k, TF_ENV_COLOR + 3], r, g, b, a, tr, tg, tb, ta)
    return r, g, b, a


@helper
def add_secondary(r, g, b, sr, sg, sb):
    """GL_SEPARATE_SPECULAR_COLOR's colour sum (3.9): the secondary colour's rgb added after
    texturing, before fog, unclamped here (the final conversion clamps)."""
    return f32(r + f32(sr)), f32(g + f32(sg)), f32(b + f32(sb))


# --- sampling a span of a row (llvmpipe: whole 2x2 quads, the level chosen per quad) ----------
#
# The rasterizers sample a span of a row at once (texture_span), then finish each fragment with a
# call that takes two arrays (softgl.fragment._kernels.texture_pixel): each array a kernel call
# passes costs Numba an atomic increment and decrement of its reference count, about 5 ns, so
# what the fragment needs besides its texels travels in the span buffer too.  Its layout, for a
# draw of ntex packed units and spans up to n pixels (span_buffer): float32 (ntex + 1, n + 2, 4),
#   [k, i]      unit k's texel at pixel i of the span (r, g, b, a, swizzled by base format);
#   [ntex, i]   the secondary colour of GL_SEPARATE_SPECULAR_COLOR at pixel i (SPEC_PLANE);
#   [k, n]      unit k's environment: (ENV_*, BASE_*, 0, 0);
#   [k, n + 1]  unit k's GL_TEXTURE_ENV_COLOR.
SPEC_NONE, SPEC_PLANE, SPEC_LIT = 0, 1, 2       # where the secondary colour comes from


@allocating_helper
def span_buffer(ntex, n):
    """A span buffer for ``ntex`` packed units and spans of up to ``n`` pixels."""
    return np.zeros((max(ntex, 0) + 1, max(n, 1) + 2, 4), np.float32)


@helper
def _coords_at(pl, row, wx, wy):
    """The projected (s, t) float32 of the unit whose (s, t, r, q)/w planes are pl[row .. row
    + 3], at window (wx, wy): each attribute/w plane times 1/(1/w) (float64, rounded to
    float32), then times 1/q in float32 (as apply_textures: _quad_coords and _project)."""
    oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
    inv = 1.0 / oow if oow != 0.0 else 0.0
    s = f32((pl[row, 0] + pl[row, 1] * wx + pl[row, 2] * wy) * inv)
    t = f32((pl[row + 1, 0] + pl[row + 1, 1] * wx + pl[row + 1, 2] * wy) * inv)
    q = f32((pl[row + 3, 0] + pl[row + 3, 1] * wx + pl[row + 3, 2] * wy) * inv)
    if q == _ONE:                   # (the usual q: 1/q and the products are exact, and skipped)
        return s, t
    iq = f32(_ONE / q)
    return f32(s * iq), f32(t * iq)


# The raster kernels call texture_span and texture_pixel (not inlined) as span stages: without
# Numba's reference counting, since they allocate nothing, and the many array arguments of the
# helpers they inline otherwise cost an atomic increment and decrement each, several times per
# fragment.
@span_call
def texture_span(pl, tex_row, ntex, need_lod, tu, tf, texels, out, xs, xe, py, height, spec,
                 spec_row):
    """Fill the span buffer ``out`` (layout above) for the pixels xs .. xe - 1 of row py of a
    triangle whose planes are ``pl``: the texels of the ``ntex`` packed units (tu, tf, texels:
    softgl.fragment.texture.PackedTextures; unit k's (s, t, r, q)/w in the rows tex_row + 4 k +
    c), their environments, and with spec == SPEC_PLANE the secondary colour from the rows
    spec_row + c (times 1/(1/w)).  Bit for bit what apply_textures gives each pixel.

    llvmpipe shades whole 2x2 quads of its y-down framebuffer (rows counted from the top of a
    framebuffer ``height`` high): the level of detail comes from the quad's top-left, top-right
    and bottom-left pixels, helper pixels included, all taken from the plane equations; it is
    the same for the pixels of a quad, so it is computed once per quad of the span, from the
    coordinates of the quad's pixels in row py (which the span samples) and of its corners in
    the other row.  Without ``need_lod`` no level of detail is computed (points: their
    coordinates have no slope)."""
    n = out.shape[1] - 2
    if xe - xs > n or ntex + 1 > out.shape[0] or ntex > tu.shape[0] or ntex > tf.shape[0] or \
            ntex > len(texels) or (ntex > 0 and (tex_row < 1 or tex_row + 4 * ntex > pl.shape[0])):
        return
    wy = py + 0.5
    yd = height - 1 - py                         # the row, counted from the top
    wtl = height - 1 - (yd - (yd & 1)) + 0.5     # the quad's top row (window y of its centre)
    top = (yd & 1) == 0                          # is row py that top row (wy == wtl)?
    for k in range(ntex):
        out[k, n, 0] = f32(tu[k, TU_ENV])
        out[k, n, 1] = f32(tu[k, TU_BASE])
        for c in range(4):
            out[k, n + 1, c] = tf[k, TF_ENV_COLOR + c]
        tex = texels[k]
        row = tex_row + 4 * k
        lod = need_lod and tu[k, TU_NEED_LOD] == 1
        level, frac, linear = select_level(tu, tf, k, f32(0.0))
        off0, w0, h0 = _level_at(tu, k, level)
        off1, w1, h1 = off0, w0, h0
        for qx in range(xs - (xs & 1), xe, 2):       # the quads the span crosses
            # the quad's two pixels in this row (one may be a helper pixel, outside the span)
            sl, tl = _coords_at(pl, row, qx + 0.5, wy)
            sr, tr = _coords_at(pl, row, qx + 1.5, wy)
            if lod:                                  # and the corner(s) in its other row
                if top:
                    s2, t2 = _coords_at(pl, row, qx + 0.5, wtl - 1.0)
                    rho = _rho(tu, k, sl, tl, sr, tr, s2, t2)
                else:
                    s0, t0 = _coords_at(pl, row, qx + 0.5, wtl)
                    s1, t1 = _coords_at(pl, row, qx + 1.5, wtl)
                    rho = _rho(tu, k, s0, t0, s1, t1, sl, tl)
                level, frac, linear = select_level(tu, tf, k, rho)
                off0, w0, h0 = _level_at(tu, k, level)
                if frac > f32(0.0):                  # (then level + 1 is a level of the unit)
                    off1, w1, h1 = _level_at(tu, k, level + 1)
            for px in range(max(qx, xs), min(qx + 2, xe)):
                s, t = (sl, tl) if px == qx else (sr, tr)
                r, g, b, a = sample_selected(tu, tf, tex, k, level, frac, linear, s, t, off0, w0,
                                             h0, off1, w1, h1)
                i = px - xs
                out[k, i, 0] = r
                out[k, i, 1] = g
                out[k, i, 2] = b
                out[k, i, 3] = a
    if spec == SPEC_PLANE and 1 <= spec_row and spec_row + 3 <= pl.shape[0]:
        for px in range(xs, xe):
            wx = px + 0.5
            oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
            inv = 1.0 / oow if oow != 0.0 else 0.0
            for c in range(3):
                out[ntex, px - xs, c] = f32((pl[spec_row + c, 0] + pl[spec_row + c, 1] * wx +
                                             pl[spec_row + c, 2] * wy) * inv)


@span_call
def texture_pixel(out, i, spec, rgba):
    """Texturing (3.8.13) and the colour sum (3.9) of the fragment at pixel i of the span that
    texture_span put in ``out``, whose primary colour is in rgba[0:4]: each unit's
    environment in order, then by ``spec`` the secondary colour (from the buffer, or from
    rgba[4:7] when lit per fragment: SPEC_LIT), added after texturing and before fog."""
    n = out.shape[1] - 2
    ntex = out.shape[0] - 1
    if i < 0 or i >= n:
        return
    r, g, b, a = f32(rgba[0]), f32(rgba[1]), f32(rgba[2]), f32(rgba[3])
    for k in range(ntex):
        r, g, b, a = tex_env(np.int64(out[k, n, 0]), np.int64(out[k, n, 1]), out[k, n + 1, 0],
                             out[k, n + 1, 1], out[k, n + 1, 2], out[k, n + 1, 3], r, g, b, a,
                             out[k, i, 0], out[k, i, 1], out[k, i, 2], out[k, i, 3])
    if spec == SPEC_PLANE:
        r, g, b = add_secondary(r, g, b, out[ntex, i, 0], out[ntex, i, 1], out[ntex, i, 2])
    elif spec == SPEC_LIT and rgba.shape[0] >= 7:
        r, g, b = add_secondary(r, g, b, rgba[4], rgba[5], rgba[6])
    rgba[0] = r
    rgba[1] = g
    rgba[2] = b
    rgba[3] = a
