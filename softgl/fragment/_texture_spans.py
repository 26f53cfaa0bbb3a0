"""Texturing of a long span as stages the compiler vectorises (softgl.fragment._spans' style),
for the common case: one unit on llvmpipe's 8-bit fixed-point path (softgl.fragment._texture),
a 2D texture whose wraps are GL_REPEAT (power-of-two levels) or GL_CLAMP_TO_EDGE, no LOD bias
or clamps, min and mag filters both nearest or both linear, the primary colour interpolated or
flat (no lighting per fragment, no colour sum, no fog).  ``span_unit_ok`` says, once per draw,
whether a draw is that case: raster._kernels then launches draw_triangles_staged, whose spans
take their texels from here only (texture_colors for a long span; for a short one
texture_texels, or texel_at per fragment when the unit needs no level of detail, then
texel_environment per fragment); every other draw textures per fragment as
before (texture_span, texture_pixel).

The stages over the span [x0, x0 + n) of row py, after _spans.prepare filled the colour rows
and 1/(1/w) of the span (cs):

1. ``_levels``, per 2x2 quad the span crosses (llvmpipe's y-down quads, helper pixels
   included): the projected (s, t) of the quad's top-left, top-right and bottom-left pixels
   from the planes, rho^2, the level and the weight of the next level, as the levels' texel
   offsets and sizes (from lt, the level table in 32 bits) per quad (lv);
2. ``_sample``, per quad, its two pixels in this row: (s, t) from the planes, the taps, the
   gathers of the texels and the 8-bit lerps (two channels per 32-bit word), for one level or
   two, as one RGBA8 word per pixel (pk): one loop for each of nearest / linear and one / two
   levels, one wrap expression for GL_REPEAT and GL_CLAMP_TO_EDGE;
3. ``environment``, per channel: the texture environment of the unit (its mode and base
   format fixed for the span) applied to cs in place.

The integer arithmetic is 32-bit, so that the loops run 8 pixels per instruction (AVX2 width;
the IR has <8 x i32>, <8 x float>, <8 x double> and llvm.masked.gather.v8i32).

Operation for operation the arithmetic of texture_span / sample_selected / texture_pixel (same
expressions, same order, same roundings: the bytes are the same), with the branches made
selects.  Every texel index stays in its level whatever s and t are (NaN, inf, huge: clamped
as _texture._safe before the conversion to integers, then wrapped or clamped), and
span_unit_ok checks the unit's level table against its texel array once per draw.
"""
import numpy as np
from .._jit import helper, kernel, noalias_span_call, span_helper
from ._spans import INV, _u
from ._texture import (_BIG, _CHANNEL_SHIFT, _HALF, _INV255, _LANES, _ONE, BASE_ALPHA,
                       BASE_INTENSITY, BASE_LUMINANCE_ALPHA, BASE_RGB, BASE_RGBA, ENV_BLEND,
                       ENV_DECAL, ENV_MODULATE, ENV_REPLACE, MIN_LINEAR,
                       MIN_LINEAR_MIPMAP_LINEAR, MIN_LINEAR_MIPMAP_NEAREST,
                       MIN_NEAREST_MIPMAP_LINEAR, TF_ENV_COLOR, TU_BASE, TU_DIMS, TU_ENV,
                       TU_FIXED, TU_LAST, TU_LEVELS, TU_LOD_ADJUST, TU_MAG, TU_MIN, TU_NEED_LOD,
                       TU_WRAP_S, TU_WRAP_T, WRAP_CLAMP_TO_EDGE, WRAP_REPEAT, _lerp_lanes, f32)

# The entry points' array arguments never overlap (the raster kernel passes its own scratch and
# the draw's tables): declared noalias (softgl._jit), LLVM vectorises the loops that gather
# texels and store the result - it cannot bound an indirect load to check it against the stores
# at run time.
span_call = noalias_span_call

_I = np.int32                # integer arithmetic in 32 bits (8 lanes where 64 bits give 4)
LV_ROWS = 7                  # the level scratch lv (_levels), int32
LT_SIZE = 48                 # the level table scratch lt (3 per level), int32
LK_SIZE = 16                 # the key of the levels in lv (texture_texels), float64
_MAX_SIZE = 1 << 16


@helper
def span_unit_ok(ntex, tu, tex):
    """Is packed unit 0 of a draw with ``ntex`` units the case the span stages sample (the
    module docstring), its levels 0 .. last inside ``tex``?"""
    if ntex != 1 or tu.shape[0] < 1:
        return False
    if tu[0, TU_FIXED] != 1 or tu[0, TU_DIMS] != 2 or tu[0, TU_LOD_ADJUST] != 0:
        return False
    ws = tu[0, TU_WRAP_S]
    wt = tu[0, TU_WRAP_T]
    if not ((ws == WRAP_REPEAT or ws == WRAP_CLAMP_TO_EDGE) and
            (wt == WRAP_REPEAT or wt == WRAP_CLAMP_TO_EDGE)):
        return False
    minf = tu[0, TU_MIN]
    min_linear = minf == MIN_LINEAR or minf == MIN_LINEAR_MIPMAP_NEAREST or \
        minf == MIN_LINEAR_MIPMAP_LINEAR
    if min_linear != (tu[0, TU_MAG] == 1):
        return False
    last = tu[0, TU_LAST]
    if last < 0 or TU_LEVELS + 3 * last + 2 >= tu.shape[1]:
        return False
    for lvl in range(last + 1):
        off = tu[0, TU_LEVELS + 3 * lvl]
        w = tu[0, TU_LEVELS + 3 * lvl + 1]
        h = tu[0, TU_LEVELS + 3 * lvl + 2]
        if off < 0 or w < 1 or h < 1 or w > _MAX_SIZE or h > _MAX_SIZE or \
                off + w * h > tex.shape[0] or off + w * h >= (1 << 31):
            return False
        if (ws == WRAP_REPEAT and (w & (w - 1)) != 0) or \
                (wt == WRAP_REPEAT and (h & (h - 1)) != 0):
            return False
    return True


@helper
def _safe(x):
    """_texture._safe as selects: NaN -> -2^30, clamped to +-2^30."""
    x = x if x > -_BIG else -_BIG
    return _BIG if x > _BIG else x


@helper
def _coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, wx, wy, inv, affine=False):
    """_texture._coords_at given 1/(1/w): the projected float32 (s, t), 1/q as a select;
    ``affine`` (a constant): q is 1 there (_q_is_one), nothing to divide."""
    s = np.float32((s0 + s1 * wx + s2 * wy) * inv)
    t = np.float32((t0 + t1 * wx + t2 * wy) * inv)
    if affine:
        return s, t
    q = np.float32((q0 + q1 * wx + q2 * wy) * inv)
    iq = f32(_ONE / q)
    sq = f32(s * iq)
    tq = f32(t * iq)
    return (s if q == _ONE else sq), (t if q == _ONE else tq)


coords = _coords     # (raster._kernels' shade_visible_texels: a run's planes read once)


@helper
def _inv(o0, o1, o2, wx, wy):
    oow = o0 + o1 * wx + o2 * wy
    return 1.0 / oow if oow != 0.0 else 0.0


_TINY, _HUGE, _ROUNDING = 2.0 ** -1000, 2.0 ** 1000, 2.0 ** -40


@helper
def _q_is_one(pl, row, xa, xb, ya, yb):
    """Is q exactly 1 at every pixel centre of the rectangle [xa, xb] x [ya, yb] (window
    coordinates), so that _coords has nothing to divide?  When the q/w plane is the 1/w plane
    (q = 1 at the vertices: the same values, set up the same way), q there is f32(1/w *
    (1 / (1/w))), which is 1 wherever 1/w and its reciprocal are normal doubles: 1/w at the
    corners of the same sign, between 2^-1000 and 2^1000 and far above the rounding of its
    terms (2^-40 of their size: 1/w is affine, so the pixels between lie between the corners
    but for that rounding)."""
    o0, o1, o2 = pl[0, 0], pl[0, 1], pl[0, 2]
    if not (pl[row + 3, 0] == o0 and pl[row + 3, 1] == o1 and pl[row + 3, 2] == o2):
        return False
    size = abs(o0) + abs(o1) * max(abs(xa), abs(xb)) + abs(o2) * max(abs(ya), abs(yb))
    low = max(_ROUNDING * size, _TINY)
    sign = 0
    for wx in (xa, xb):
        for wy in (ya, yb):
            v = o0 + o1 * wx + o2 * wy
            if not (abs(v) >= low and abs(v) <= _HUGE):      # (also NaN)
                return False
            k = 1 if v > 0.0 else -1
            if sign != 0 and k != sign:
                return False
            sign = k
    return True


@span_helper
def _levels(pl, row, qa, nq, wtl, w, h, last, mip_linear, lt, lv, affine):
    """lv[:, J] = the level of the quad J = qa / 2 + q of the row (q < nq; its left pixel at x
    = qa + 2 q, qa even) as texel offset, width, height (rows 0-2), the same of the next level
    (3-5: the level itself when it has weight 0) and the 8-bit weight of the next level (6), as
    texture_span's _rho and select_level give them (no LOD bias or clamps; the min/mag switch
    at rho^2 = 1)."""
    o0, o1, o2 = pl[0, 0], pl[0, 1], pl[0, 2]
    s0, s1, s2 = pl[row, 0], pl[row, 1], pl[row, 2]
    t0, t1, t2 = pl[row + 1, 0], pl[row + 1, 1], pl[row + 1, 2]
    q0, q1, q2 = pl[row + 3, 0], pl[row + 3, 1], pl[row + 3, 2]
    wb = wtl - 1.0                              # the quad's bottom row (its centre)
    for q in range(nq):
        xl = (qa + 2 * q) + 0.5
        xr = (qa + 2 * q) + 1.5
        inv = _inv(o0, o1, o2, xl, wtl)
        sl, tl = _coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, xl, wtl, inv, affine)
        inv = _inv(o0, o1, o2, xr, wtl)
        sr, tr = _coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, xr, wtl, inv, affine)
        inv = _inv(o0, o1, o2, xl, wb)
        sb, tb = _coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, xl, wb, inv, affine)
        # _rho
        dsdx = f32(sr - sl)
        dsdy = f32(sb - sl)
        dtdx = f32(tr - tl)
        dtdy = f32(tb - tl)
        ax = f32(dsdx * w)
        ay = f32(dtdx * h)
        bx = f32(dsdy * w)
        by = f32(dtdy * h)
        a = f32(f32(ax * ax) + f32(ay * ay))
        b = f32(f32(bx * bx) + f32(by * by))
        rho = a if a > b else b
        # select_level: minified when rho^2 > 1 (NaN: magnified, level 0); the exponent and
        # mantissa of rho^2 (normal or inf when minified) give both mip filters' levels
        minify = rho > _ONE
        bits = np.float32(rho).view(np.int32)
        e = _I(_I(bits >> _I(23)) & _I(255))
        near = _I(_I(e - _I(126)) >> _I(1))           # round(log2 rho), exactly
        near = _I(0) if near < _I(0) else (last if near > last else near)
        m = np.int32(_I(bits & _I(0x7FFFFF)) | _I(0x3F800000)).view(np.float32)    # in [1, 2)
        lod = f32(f32(f32(_I(e - _I(128))) + m) * _HALF)        # _fast_log2(rho^2) / 2
        fl = f32(np.floor(lod))
        l0 = _I(fl)                                    # (|lod| <= 64)
        frac = f32(lod - fl)
        out = (l0 < _I(0)) | (l0 >= last)
        frac = f32(0.0) if out else frac
        l0 = _I(0) if l0 < _I(0) else (last if l0 >= last else l0)
        level = l0 if mip_linear else near
        level = level if minify else _I(0)
        frac = frac if minify & mip_linear else f32(0.0)
        w8 = _I(f32(frac * f32(256.0)))               # truncated 8-bit weight
        l1 = _I(level + _I(1)) if frac > f32(0.0) else level
        c0 = _u(3 * level)
        c1 = _u(3 * l1)
        j = _u((qa >> 1) + q)    # (per quad: storing each value twice, interleaved, cost 4x)
        for r in range(3):
            lv[r, j] = lt[c0 + _u(r)]
            lv[3 + r, j] = lt[c1 + _u(r)]
        lv[6, j] = w8


@helper
def _wrap(i, n, cm):
    """Texel index i wrapped into n texels: ``cm`` 0 for GL_REPEAT (n a power of two: i & (n -
    1)), -1 for GL_CLAMP_TO_EDGE (clamped to [0, n - 1]); one expression for both, the mask
    making the clamp a no-op under GL_REPEAT.  (int32 throughout.)"""
    top = _I(n - _I(1))
    i = _I(i & _I(top | cm))
    return _I(0) if i < _I(0) else (top if i > top else i)


@helper
def _taps(s, n, cm):
    """_texture._fixed_taps for GL_REPEAT (power-of-two n) or GL_CLAMP_TO_EDGE (``cm``, as
    _wrap): (i0, i1, weight 0..255), int32 (|ci| <= 2^30 + 128 after _safe)."""
    ci = _I(_I(np.rint(_safe(f32(s * f32(n * 256))))) - _I(128))
    i0 = _I(ci >> _I(8))
    return _wrap(i0, n, cm), _wrap(_I(i0 + _I(1)), n, cm), _I(ci & _I(255))


@helper
def _nearest(s, n, cm):
    """_texture._nearest_index for GL_REPEAT (power-of-two n) or GL_CLAMP_TO_EDGE (``cm``)."""
    return _wrap(_I(np.floor(_safe(f32(s * f32(n))))), n, cm)


@helper
def _at(off, w, i, j):
    """The index of texel (i, j) of the level at ``off``, w texels wide (int32: span_unit_ok
    keeps the levels below 2^31 texels)."""
    return _u(_I(off + _I(_I(j * w) + i)))


_LANES32 = np.uint32(_LANES)
_HALF32 = np.uint32(0x00800080)


@helper
def _lerp32(w, a, b):
    """_texture._lerp_lanes in 32 bits: both lanes' terms stay below 2^16 (a, b <= 255, w <=
    255), so the word never exceeds 2^32 and nothing carries from one lane into the other.
    Every step is truncated back to 32 bits: Numba widens unsigned 32-bit arithmetic to 64, and
    the sampling loops then ran 8 lanes wide with emulated 64-bit multiplies (16 lanes now)."""
    u = np.uint32
    t = u(u(u(a * u(u(256) - w)) + u(b * w)) + _HALF32)
    return u(u(t >> u(8)) & _LANES32)


@helper
def _fetch(tex, off, w, h, cs_, ct, linear, s, t):
    """The 8-bit texel at (s, t) of the level at ``off``, w x h, as uint32 lanes (lo, hi):
    _texture._fixed_level.  (``linear`` is a constant where the sample loops inline it.)"""
    if linear:
        i0, i1, ws = _taps(s, w, cs_)
        j0, j1, wt = _taps(t, h, ct)
        ws = np.uint32(ws)
        wt = np.uint32(wt)
        x00 = tex[_at(off, w, i0, j0)]
        x01 = tex[_at(off, w, i1, j0)]
        x10 = tex[_at(off, w, i0, j1)]
        x11 = tex[_at(off, w, i1, j1)]
        e = np.uint32(8)
        lo = _lerp32(wt, _lerp32(ws, x00 & _LANES32, x01 & _LANES32),
                     _lerp32(ws, x10 & _LANES32, x11 & _LANES32))
        hi = _lerp32(wt, _lerp32(ws, (x00 >> e) & _LANES32, (x01 >> e) & _LANES32),
                     _lerp32(ws, (x10 >> e) & _LANES32, (x11 >> e) & _LANES32))
        return lo, hi
    x = tex[_at(off, w, _nearest(s, w, cs_), _nearest(t, h, ct))]
    return x & _LANES32, (x >> np.uint32(8)) & _LANES32


@helper
def _pixel(s0, s1, s2, t0, t1, t2, q0, q1, q2, o0, o1, o2, wx, wy, tex, lv, j, rs, rt, linear,
           two, affine):
    """The RGBA8 texel of the pixel at (wx, wy) on its quad's level(s) lv[:, j]."""
    s, t = _coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, wx, wy, _inv(o0, o1, o2, wx, wy), affine)
    lo, hi = _fetch(tex, lv[0, j], lv[1, j], lv[2, j], rs, rt, linear, s, t)
    if two:
        lo1, hi1 = _fetch(tex, lv[3, j], lv[4, j], lv[5, j], rs, rt, linear, s, t)
        w8 = np.uint32(lv[6, j])
        lo = _lerp32(w8, lo, lo1)
        hi = _lerp32(w8, hi, hi1)
    return lo | np.uint32(hi << np.uint32(8))


@span_helper
def _sample(pl, row, qa, nq, wy, lv, tex, rs, rt, linear, two, affine, pk):
    """pk[2 q], pk[2 q + 1] = the RGBA8 texels of the two pixels of quad q in this row (x = qa
    + 2 q and qa + 2 q + 1) on the quad's level(s) lv[:, qa / 2 + q], as sample_selected gives them
    (``two``: blended with the next level by the weight lv[6]).  A quad per iteration: its
    level is read once (read per pixel, lv[:, i // 2] was a gather of each row)."""
    o0, o1, o2 = pl[0, 0], pl[0, 1], pl[0, 2]
    s0, s1, s2 = pl[row, 0], pl[row, 1], pl[row, 2]
    t0, t1, t2 = pl[row + 1, 0], pl[row + 1, 1], pl[row + 1, 2]
    q0, q1, q2 = pl[row + 3, 0], pl[row + 3, 1], pl[row + 3, 2]
    for q in range(nq):
        j = _u((qa >> 1) + q)
        x = qa + 2 * q
        pk[_u(2 * q)] = _pixel(s0, s1, s2, t0, t1, t2, q0, q1, q2, o0, o1, o2, x + 0.5, wy, tex,
                               lv, j, rs, rt, linear, two, affine)
        pk[_u(2 * q + 1)] = _pixel(s0, s1, s2, t0, t1, t2, q0, q1, q2, o0, o1, o2, x + 1.5, wy,
                                   tex, lv, j, rs, rt, linear, two, affine)


@helper
def _env_channel(mode, base, c, cc, f, tc, ta):
    """Channel c of _texture.tex_env: the fragment's channel f, the texel's channel tc and alpha
    ta, GL_TEXTURE_ENV_COLOR's channel cc (float32)."""
    if base == BASE_ALPHA:                     # the texture has no colour: Cf passes
        if c < 3 or mode == ENV_DECAL:
            return f
        if mode == ENV_REPLACE:
            return ta
        return f32(f * ta)
    if base == BASE_INTENSITY:
        if mode == ENV_REPLACE:
            return tc
        if mode == ENV_MODULATE:
            return f32(f * tc)
        if mode == ENV_DECAL:
            return f
        if mode == ENV_BLEND:
            return f32(f32(cc * tc) + f32(f * f32(_ONE - tc)))
        return min(f32(f + tc), _ONE)          # ADD
    has_alpha = base == BASE_RGBA or base == BASE_LUMINANCE_ALPHA
    if c == 3:
        if mode == ENV_REPLACE:
            return ta if has_alpha else f
        if mode == ENV_DECAL:
            return f
        return f32(f * ta) if has_alpha else f
    if mode == ENV_REPLACE:
        return tc
    if mode == ENV_MODULATE:
        return f32(f * tc)
    if mode == ENV_DECAL:
        if base == BASE_RGB:
            return tc
        if base == BASE_RGBA:
            return f32(f32(tc * ta) + f32(f * f32(_ONE - ta)))
        return f                               # L, LA: the fragment colour (NV_texture_shader)
    if mode == ENV_BLEND:
        return f32(f32(cc * tc) + f32(f * f32(_ONE - tc)))
    return min(f32(f + tc), _ONE)              # ADD


@span_helper
def _channel_times(cs, pk, j0, n, c, sc, modulate):
    """cs[c, 0:n] = _env_channel's f * tc (``modulate``) or tc for the byte at shift sc of the
    texels pk[j0:j0 + n]."""
    for i in range(n):
        tc = f32((np.int64(pk[_u(i + j0)]) >> sc) & 255) * _INV255
        cs[c, i] = f32(f32(cs[c, i]) * tc) if modulate else tc


@span_helper
def environment(cs, pk, j0, n, mode, base, tf):
    """cs[c, 0:n] = the texture environment of the texels pk[j0:j0 + n] applied to the colour,
    channel by channel (each loop reads and writes one row of cs).  GL_MODULATE and GL_REPLACE
    of an RGB or RGBA texture, the common cases, take loops without _env_channel's branches
    (the same operations)."""
    sa = _CHANNEL_SHIFT[3]
    if (mode == ENV_MODULATE or mode == ENV_REPLACE) and (base == BASE_RGB or base == BASE_RGBA):
        modulate = mode == ENV_MODULATE
        for c in range(3):
            _channel_times(cs, pk, j0, n, c, _CHANNEL_SHIFT[c], modulate)
        if base == BASE_RGBA:
            _channel_times(cs, pk, j0, n, 3, sa, modulate)
        else:
            for i in range(n):                   # (the fragment's alpha, as a float32)
                cs[3, i] = f32(cs[3, i])
        return
    for c in range(4):
        cc = tf[0, TF_ENV_COLOR + c]
        sc = _CHANNEL_SHIFT[c]
        for i in range(n):
            p = np.int64(pk[_u(i + j0)])
            tc = f32((p >> sc) & 255) * _INV255
            ta = f32((p >> sa) & 255) * _INV255
            cs[c, i] = _env_channel(mode, base, c, cc, f32(cs[c, i]), tc, ta)


@span_helper
def _blended(lv, j0, j1):
    """Does any quad j0 .. j1 - 1 of lv blend in its next level (a weight above 0)?  Where none
    does (magnified rows), one level is sampled: _lerp32 of weight 0 returns its first texel."""
    k = _I(0)
    for j in range(j0, j1):
        k = k | lv[6, _u(j)]
    return k != _I(0)


@helper
def _same_planes(pl, row, lk):
    """Are the planes the levels read (1/w, s, t, q) those of the key lk[0:12]?"""
    same = True
    for i, r in enumerate((0, row, row + 1, row + 3)):
        for j in range(3):
            same = same and lk[3 * i + j] == pl[r, j]
    return same


@span_call
def texture_texels(pl, row, x0, n, py, height, tu, lv, lt, lk, pk, tex):
    """pk[j] = the RGBA8 texel of packed unit 0 (tu, its texels ``tex``) at pixel x0 - (x0 & 1)
    + j of row py (a framebuffer ``height`` high), for the whole quads of the pixels [x0, x0 +
    n) (pk: >= n + 2); its (s, t, r, q)/w planes are the rows row .. row + 3 of ``pl``; lv
    (LV_ROWS, > (x0 + n + 1) / 2) and lt (>= 3 * (last level + 1)) int32 are scratch.  For a
    draw span_unit_ok accepts; the texels texture_span gives.

    The levels of a quad are the same for both its rows: lv keeps those of the quads
    lk[13] .. lk[14] of quad row lk[12] for the planes lk[0:12] (when lk[15] is 1; float64
    scratch, lk[15] = 0 before the first call of a draw), and only the other quads of the
    span get theirs computed."""
    if x0 < 0 or n < 1 or ((x0 + n + 1) >> 1) + 1 > lv.shape[1] or lv.shape[0] < LV_ROWS or \
            n + 2 > pk.shape[0] or row < 1 or row + 4 > pl.shape[0] or \
            3 * tu[0, TU_LAST] + 3 > lt.shape[0] or lk.shape[0] < LK_SIZE:
        return
    wy = py + 0.5
    rs = _I(0 if tu[0, TU_WRAP_S] == WRAP_REPEAT else -1)       # (_wrap)
    rt = _I(0 if tu[0, TU_WRAP_T] == WRAP_REPEAT else -1)
    linear = tu[0, TU_MAG] == 1
    last = tu[0, TU_LAST]
    minf = tu[0, TU_MIN]
    mip_linear = minf == MIN_NEAREST_MIPMAP_LINEAR or minf == MIN_LINEAR_MIPMAP_LINEAR
    two = mip_linear and last > 0 and tu[0, TU_NEED_LOD] == 1
    qa = x0 - (x0 & 1)
    nq = (x0 + n - qa + 1) >> 1
    j0 = qa >> 1                                     # the quads j0 .. j1 - 1 of the row
    j1 = j0 + nq
    yd = height - 1 - py                             # the row, counted from the top
    wtl = height - 1 - (yd - (yd & 1)) + 0.5         # the quad's top row (window y of its centre)
    affine = _q_is_one(pl, row, qa + 0.5, qa + 2 * nq - 0.5, wtl, wtl - 1.0)
    if tu[0, TU_NEED_LOD] == 1:
        for i in range(3 * last + 3):      # the levels' offsets and sizes in 32 bits
            lt[_u(i)] = tu[0, _u(TU_LEVELS + i)]
        w0 = f32(tu[0, TU_LEVELS + 1])
        h0 = f32(tu[0, TU_LEVELS + 2])
        qrow = yd >> 1
        if lk[15] == 1.0 and lk[12] == qrow and _same_planes(pl, row, lk):
            lo = np.int64(lk[13])
            hi = np.int64(lk[14])
            if j0 < lo:                        # (the quads before those in lv, to them)
                _levels_for(pl, row, 2 * j0, lo - j0, wtl, w0, h0, _I(last), mip_linear, lt,
                            lv, affine)
                lo = j0
            if j1 > hi:                        # (those after, from them)
                _levels_for(pl, row, 2 * hi, j1 - hi, wtl, w0, h0, _I(last), mip_linear, lt,
                            lv, affine)
                hi = j1
        else:
            _levels_for(pl, row, qa, nq, wtl, w0, h0, _I(last), mip_linear, lt, lv, affine)
            lo = j0
            hi = j1
            for i, r in enumerate((0, row, row + 1, row + 3)):
                for j in range(3):
                    lk[3 * i + j] = pl[r, j]
            lk[12] = qrow
            lk[15] = 1.0
        lk[13] = lo
        lk[14] = hi
    else:
        off = tu[0, TU_LEVELS]
        w = tu[0, TU_LEVELS + 1]
        h = tu[0, TU_LEVELS + 2]
        for j in range(j0, j1):
            lv[0, _u(j)] = off
            lv[1, _u(j)] = w
            lv[2, _u(j)] = h
    if two and not _blended(lv, j0, j1):
        two = False                  # (a weight of 0 gives the first level's texel exactly)
    if affine:
        _samples(pl, row, qa, nq, wy, lv, tex, rs, rt, linear, two, True, pk)
    else:
        _samples(pl, row, qa, nq, wy, lv, tex, rs, rt, linear, two, False, pk)


@span_helper
def _levels_for(pl, row, qa, nq, wtl, w, h, last, mip_linear, lt, lv, affine):
    """_levels with ``affine`` made a constant of its loop."""
    if affine:
        _levels(pl, row, qa, nq, wtl, w, h, last, mip_linear, lt, lv, True)
    else:
        _levels(pl, row, qa, nq, wtl, w, h, last, mip_linear, lt, lv, False)


@span_helper
def _samples(pl, row, qa, nq, wy, lv, tex, rs, rt, linear, two, affine, pk):
    """_sample with ``linear`` and ``two`` made constants of its loop (``affine`` is one
    already)."""
    if linear:                       # (a loop for each: the flags are constants in it)
        if two:
            _sample(pl, row, qa, nq, wy, lv, tex, rs, rt, True, True, affine, pk)
        else:
            _sample(pl, row, qa, nq, wy, lv, tex, rs, rt, True, False, affine, pk)
    elif two:
        _sample(pl, row, qa, nq, wy, lv, tex, rs, rt, False, True, affine, pk)
    else:
        _sample(pl, row, qa, nq, wy, lv, tex, rs, rt, False, False, affine, pk)


@span_call
def texture_colors(pl, row, x0, n, py, height, tu, tf, tex, cs, lv, lt, lk, pk):
    """Texture the span [x0, x0 + n) of row py in cs (the colour rows and 1/(1/w) of
    _spans.prepare): texture_texels, then the unit's environment (tf: its GL_TEXTURE_ENV_COLOR),
    channel by channel.  The bytes texture_span + texture_pixel give."""
    if x0 < 0 or n < 1 or n + 2 > pk.shape[0] or n > cs.shape[1] or cs.shape[0] <= INV or \
            tu.shape[0] < 1 or tf.shape[0] < 1:
        return
    texture_texels(pl, row, x0, n, py, height, tu, lv, lt, lk, pk, tex)
    environment(cs, pk, x0 & 1, n, tu[0, TU_ENV], tu[0, TU_BASE], tf)


@span_helper
def texel_environment(tu, tf, p, rgba):
    """rgba[0:4] = the environment of packed unit 0 applied to the fragment colour rgba and
    the RGBA8 texel p (a texel of texture_texels): texture_pixel's result, per fragment."""
    mode = tu[0, TU_ENV]
    base = tu[0, TU_BASE]
    x = np.int64(p)
    ta = f32((x >> _CHANNEL_SHIFT[3]) & 255) * _INV255
    for c in range(4):
        tc = f32((x >> _CHANNEL_SHIFT[c]) & 255) * _INV255
        rgba[c] = _env_channel(mode, base, c, tf[0, TF_ENV_COLOR + c], f32(rgba[c]), tc, ta)


@span_helper
def level0_texels(ss, tt, n, tu, tex, pk):
    """pk[0:n] = the RGBA8 texels of packed unit 0 (its texels ``tex``) at the projected
    coordinates (ss[i], tt[i]) on level 0 with the mag filter: texel_at's, for a unit that
    computes no level of detail, over points of any triangles (raster._kernels'
    shade_visible_texels).  The filter is a constant in each loop."""
    rs = _I(0 if tu[0, TU_WRAP_S] == WRAP_REPEAT else -1)
    rt = _I(0 if tu[0, TU_WRAP_T] == WRAP_REPEAT else -1)
    off = _I(tu[0, TU_LEVELS])
    w = _I(tu[0, TU_LEVELS + 1])
    h = _I(tu[0, TU_LEVELS + 2])
    e = np.uint32(8)
    if tu[0, TU_MAG] == 1:
        for i in range(n):
            lo, hi = _fetch(tex, off, w, h, rs, rt, True, ss[i], tt[i])
            pk[i] = lo | np.uint32(hi << e)
    else:
        for i in range(n):
            lo, hi = _fetch(tex, off, w, h, rs, rt, False, ss[i], tt[i])
            pk[i] = lo | np.uint32(hi << e)


@span_helper
def covered(mk, n):
    """Does the span's mask mk[0:n] (after the early depth test) keep any pixel?"""
    k = 0
    for i in range(n):
        k += np.int32(mk[i])
    return k > 0


@span_call
def texel_at(pl, row, wx, wy, inv, tu, tex):
    """The RGBA8 texel of packed unit 0 at the pixel (wx, wy), 1/(1/w) = inv there, for a unit
    that computes no level of detail (level 0, the mag filter): a fragment of a short span
    needs no quad then, and this costs less than texture_texels' setup."""
    if row < 1 or row + 4 > pl.shape[0] or tu.shape[0] < 1:
        return np.uint32(0)
    s, t = _coords(pl[row, 0], pl[row, 1], pl[row, 2], pl[row + 1, 0], pl[row + 1, 1],
                   pl[row + 1, 2], pl[row + 3, 0], pl[row + 3, 1], pl[row + 3, 2], wx, wy, inv)
    rs = _I(0 if tu[0, TU_WRAP_S] == WRAP_REPEAT else -1)
    rt = _I(0 if tu[0, TU_WRAP_T] == WRAP_REPEAT else -1)
    off = _I(tu[0, TU_LEVELS])
    w = _I(tu[0, TU_LEVELS + 1])
    h = _I(tu[0, TU_LEVELS + 2])
    if tu[0, TU_MAG] == 1:
        lo, hi = _fetch(tex, off, w, h, rs, rt, True, s, t)
    else:
        lo, hi = _fetch(tex, off, w, h, rs, rt, False, s, t)
    return lo | np.uint32(hi << np.uint32(8))


@kernel
def stages_ok(ntex, tu, texels):
    """span_unit_ok from Python (once per packed texture state)."""
    return span_unit_ok(ntex, tu, texels[0])
