"""The fragment stage over a span: the covered pixels [x0, x0 + n) of one row of a triangle,
as loops the compiler vectorises (8 pixels per instruction with AVX2, 16 with AVX-512).

Each stage is its own loop over the span, with no call, no early exit and no branch that
varies per pixel: coverage and the tests are a mask (``mk``), the values arrays of the span
(``zs`` the 24-bit depths, ``cs`` the colour rows r, g, b, a and 1/(1/w)), and every write is a
select between the new and the old value.  A state code (compare function, stencil op, blend
factor) is the same for the whole span: it selects among values computed for every pixel, or
picks one of several loops, never a branch per pixel.

The arithmetic is the per-fragment arithmetic of softgl.fragment._kernels, operation for
operation (same expressions, same order, same roundings), so a span gives the bytes the
per-fragment functions give.  Framebuffer pixels are addressed with unsigned indices
(x0 + i): a signed index carries Numba's negative-index wraparound, which stops LLVM from
vectorising.  Callers keep 0 <= x0 and x0 + n <= the row length, and n <= the scratch length.
"""
import numpy as np

from .. import constants as C
from .._jit import helper, span_call, span_helper
from ..framebuffer import DEPTH_MAX
from ..state.layout import FS, FSF
from ..state.enums import BLEND_FACTORS
from ._kernels import _logic, unorm8

_DEPTH_MAX_F = float(DEPTH_MAX)
_ROUND32 = np.float32(12582912.0)    # 1.5 * 2**23: adding then subtracting it rounds half to even
_F0 = np.float32(0.0)
_F1 = np.float32(1.0)

_SATURATE = BLEND_FACTORS.index(C.GL_SRC_ALPHA_SATURATE)

# the rows of a span's colour scratch ``cs``
R, G, B, A, INV = 0, 1, 2, 3, 4
CS_ROWS = 5


@helper
def _u(i):
    return np.uint64(i)


@helper
def test(func, a, b):
    """compare(func, a, b) (softgl.fragment._kernels.compare) without a branch: the GL compare
    functions GL_NEVER + i have bit 0 = less, bit 1 = equal, bit 2 = greater (NOTEQUAL and
    ALWAYS are also true for NaN, as compare's != and True are)."""
    lt = ((func & 1) != 0) & (a < b)
    eq = ((func & 2) != 0) & (a == b)
    gt = ((func & 4) != 0) & (a > b)
    ne = (func == 5) & (not (a == b))
    return lt | eq | gt | ne | (func == 7)


@helper
def _to8(c):
    """unorm8(min(max(c, 0), 1)) as an int32, branch-free and in float32 (8 or 16 lanes): the
    clamp commutes with the rounding to float32 (0 and 1 are exact), and t * 256 of a float32 t
    is exact, so rounding it half to even with 1.5 * 2**23 gives unorm8's value."""
    x = np.float32(c)
    x = min(max(x, _F0), _F1)
    t = x * np.float32(0.99609375)
    v = (t * np.float32(256.0) + _ROUND32) - _ROUND32
    v = v if x > _F0 else _F0
    return np.int32(v)


@helper
def _clamp01(c):
    return min(max(c, 0.0), 1.0)


@span_helper
def coverage(mk, x0, n, py, fs):
    """mk[0:n] = the span's pixels that polygon stipple (3.6.2) keeps (all of them when off)."""
    if fs[FS.STIPPLE] != 0:
        bits = fs[FS.STIPPLE_ROWS + (py & 31)]
        for i in range(n):
            mk[i] = ((bits >> (31 - ((x0 + i) & 31))) & 1) != 0
    else:
        for i in range(n):
            mk[i] = True


@span_helper
def depths(pl, x0, n, wy, zs):
    """zs[0:n] = the 24-bit window depth of each pixel from the depth plane pl[1] (as _z24:
    0 for z <= 0 or NaN, DEPTH_MAX for z >= 1, else rounded)."""
    a = pl[1, 0]
    b = pl[1, 1]
    c = pl[1, 2]
    for i in range(n):
        wx = (x0 + i) + 0.5
        z = a + b * wx + c * wy
        t = z * _DEPTH_MAX_F + 0.5
        t = t if z < 1.0 else _DEPTH_MAX_F
        t = t if z > 0.0 else 0.0
        zs[i] = np.int32(t)


@span_helper
def depth_test(func, zs, depth, py, x0, n, mk):
    """mk &= the depth test of each pixel against the buffer."""
    for i in range(n):
        d = np.int32(depth[py, _u(x0 + i)])
        mk[i] = mk[i] & test(func, zs[i], d)


@span_call
def visibility(pl, x0, n, py, wy, depth, ids, fs, t, mk, zs):
    """The visibility pass over the span: coverage, the depth test, then depth and the triangle
    ``t`` written where it passes.  A call, as ``prepare``."""
    coverage(mk, x0, n, py, fs)
    depths(pl, x0, n, wy, zs)
    func = fs[FS.DEPTH_FUNC]
    for i in range(n):
        j = _u(x0 + i)
        d = depth[py, j]
        ok = mk[i] & test(func, zs[i], np.int32(d))
        depth[py, j] = np.uint32(zs[i]) if ok else d
        ids[py, j] = np.int32(t) if ok else ids[py, j]


@span_helper
def colors(pl, row, x0, n, wy, flat, use_flat, need_inv, cs):
    """cs[R:A+1, 0:n] = the primary colour (flat, or the colour planes from ``row`` times 1/(1/w),
    perspective-correct); cs[INV] = 1/(1/w) when ``need_inv`` (else 0).  (One loop writes all
    five rows: a loop reading a row of cs that another writes is not vectorised.)"""
    o0 = pl[0, 0]
    o1 = pl[0, 1]
    o2 = pl[0, 2]
    if use_flat:
        fr = flat[0]
        fg = flat[1]
        fb = flat[2]
        fa = flat[3]
        for i in range(n):
            wx = (x0 + i) + 0.5
            oow = o0 + o1 * wx + o2 * wy
            inv = 1.0 / oow if oow != 0.0 else 0.0
            cs[INV, i] = inv if need_inv else 0.0
            cs[R, i] = fr
            cs[G, i] = fg
            cs[B, i] = fb
            cs[A, i] = fa
        return
    r0, r1, r2 = pl[row, 0], pl[row, 1], pl[row, 2]
    g0, g1, g2 = pl[row + 1, 0], pl[row + 1, 1], pl[row + 1, 2]
    b0, b1, b2 = pl[row + 2, 0], pl[row + 2, 1], pl[row + 2, 2]
    a0, a1, a2 = pl[row + 3, 0], pl[row + 3, 1], pl[row + 3, 2]
    for i in range(n):
        wx = (x0 + i) + 0.5
        oow = o0 + o1 * wx + o2 * wy
        inv = 1.0 / oow if oow != 0.0 else 0.0
        cs[INV, i] = inv
        cs[R, i] = (r0 + r1 * wx + r2 * wy) * inv
        cs[G, i] = (g0 + g1 * wx + g2 * wy) * inv
        cs[B, i] = (b0 + b1 * wx + b2 * wy) * inv
        cs[A, i] = (a0 + a1 * wx + a2 * wy) * inv


@span_call
def prepare(pl, row, x0, n, py, wy, flat, use_flat, need_inv, depth, fs, mk, zs, cs):
    """The stages before the fragment's colour is final: coverage (stipple), the depths, the
    depth test when no stencil test follows it (then it decides as well before the colour, and
    the alpha test: a fragment is kept when both pass, in either order), the primary colour
    (``colors``).  A call, not inlined: one compiled copy serves every raster kernel (seconds
    of the first run)."""
    coverage(mk, x0, n, py, fs)
    depths(pl, x0, n, wy, zs)
    if fs[FS.DEPTH_TEST] != 0 and fs[FS.STENCIL_TEST] == 0:
        depth_test(fs[FS.DEPTH_FUNC], zs, depth, py, x0, n, mk)
    colors(pl, row, x0, n, wy, flat, use_flat, need_inv, cs)


@helper
def _stencil_affine(op, ref):
    """Stencil op ``op`` (an index into STENCIL_OPS) as (a, b, m): the new value is
    (a s + b) & m clamped to [0, 255] - KEEP 1, 0; ZERO 0, 0; REPLACE 0, ref; INCR 1, 1 and DECR
    1, -1 (clamped); INVERT -1, 255; INCR_WRAP 1, 1 and DECR_WRAP 1, -1 with m = 0xFF."""
    a = 1
    b = 0
    m = -1
    if op == 1:
        a = 0
    elif op == 2:
        a = 0
        b = ref
    elif op == 3:
        b = 1
    elif op == 4:
        b = -1
    elif op == 5:
        a = -1
        b = 255
    elif op == 6:
        b = 1
        m = 0xFF
    elif op == 7:
        b = -1
        m = 0xFF
    return np.int32(a), np.int32(b), np.int32(m)


@span_helper
def _stencil_depth(zs, depth, stencil, py, x0, n, mk, fs):
    """The stencil test and the depth test (4.1.5-4.1.6) with the stencil updates: mk keeps the
    pixels that pass both; depth is written where they pass (when the depth test is on and
    writes)."""
    ref = fs[FS.STENCIL_REF]
    m = np.int32(fs[FS.STENCIL_MASK])
    wm = np.int32(fs[FS.STENCIL_WRITEMASK])
    keep = np.int32(~fs[FS.STENCIL_WRITEMASK])
    sfunc = fs[FS.STENCIL_FUNC]
    fa, fb, fm = _stencil_affine(fs[FS.STENCIL_SFAIL], ref)
    za, zb, zm = _stencil_affine(fs[FS.STENCIL_DPFAIL], ref)
    pa, pb, pm = _stencil_affine(fs[FS.STENCIL_DPPASS], ref)
    dtest = fs[FS.DEPTH_TEST] != 0
    dfunc = fs[FS.DEPTH_FUNC]
    dwrite = dtest and fs[FS.DEPTH_MASK] != 0
    refm = np.int32(ref) & m
    zero = np.int32(0)
    full = np.int32(255)
    for i in range(n):
        j = _u(x0 + i)
        s = np.int32(stencil[py, j])
        d = depth[py, j]
        spass = test(sfunc, refm, s & m)
        zpass = test(dfunc, zs[i], np.int32(d)) | (not dtest)
        a = pa if zpass else za
        b = pb if zpass else zb
        k = pm if zpass else zm
        a = a if spass else fa
        b = b if spass else fb
        k = k if spass else fm
        ns = min(max((a * s + b) & k, zero), full)
        covered = mk[i]
        stencil[py, j] = np.uint8((s & keep) | (ns & wm)) if covered else np.uint8(s)
        ok = covered & spass & zpass
        mk[i] = ok
        if dwrite:
            depth[py, j] = np.uint32(zs[i]) if ok else d


@span_helper
def _depth_write(zs, depth, py, x0, n, mk):
    for i in range(n):
        j = _u(x0 + i)
        d = depth[py, j]
        depth[py, j] = np.uint32(zs[i]) if mk[i] else d


@span_helper
def _alpha_test(func, ref, cs, n, mk):
    for i in range(n):
        mk[i] = mk[i] & test(func, cs[A, i], ref)


@span_helper
def _color_mask(fs):
    """The colour write mask as the bits of an RGBA8 pixel (little-endian uint32)."""
    cm = np.uint32(0)
    for c in range(4):
        if fs[FS.MASK + c] != 0:
            cm |= np.uint32(0xFF) << np.uint32(8 * c)
    return cm


@helper
def _packed(cs, i):
    """The colour cs[:, i] clamped and converted as unorm8, as one RGBA8 pixel (uint32)."""
    return np.uint32(_to8(cs[R, i])) | (np.uint32(_to8(cs[G, i])) << np.uint32(8)) | \
        (np.uint32(_to8(cs[B, i])) << np.uint32(16)) | \
        (np.uint32(_to8(cs[A, i])) << np.uint32(24))


@span_helper
def _write(cs, color32, py, x0, n, mk, cm):
    """Colours clamped, converted as unorm8 and written through the mask (no blending)."""
    keep = ~cm
    for i in range(n):
        j = _u(x0 + i)
        old = color32[py, j]
        p = _packed(cs, i)
        color32[py, j] = ((p & cm) | (old & keep)) if mk[i] else old


@span_helper
def write_points(cs, color32, py, xs, n):
    """The colours cs[:, 0:n] clamped, converted as unorm8 and written at the pixels xs[0:n] of
    row py, all channels (no blending or mask: a shading pass of fragments that are only
    written, raster._kernels.shade_visible_texels)."""
    for i in range(n):
        color32[py, _u(xs[i])] = _packed(cs, i)


@span_helper
def write_row(cs, color32, py, x0, n):
    """write_points for the pixels x0 .. x0 + n - 1 of row py: contiguous stores, where
    write_points stores pixel by pixel at its indices."""
    for i in range(n):
        color32[py, _u(x0 + i)] = _packed(cs, i)


@helper
def _term(k, x):
    """k x for a coefficient k of 0, 1 or -1, and exactly 0 for k = 0 (whatever x is)."""
    return k * x if k != 0.0 else 0.0


@helper
def _factor(k0, k1, k2, k3, k4, s, d, sa, da):
    """A blend factor from its affine coefficients (layout FSF.BLEND_SRC_K): k0 plus its one
    other term, as _factor4 computes it."""
    return k0 + _term(k1, s) + _term(k2, d) + _term(k3, sa) + _term(k4, da)


_INV255 = 1.0 / 255.0


@helper
def _unit(k):
    """k / 255.0 of a byte k, without a division: the quotient rounded towards k/255 and
    corrected once by its remainder gives the same double as the division for every k in
    0..255 (checked for all 256 in tests/test_spans.py)."""
    x = np.float64(k)
    q = x * _INV255
    return q + (x - q * 255.0) * _INV255


@span_helper
def _blend_inputs(cs, i, old):
    """The source colour of pixel i, clamped, and the destination's, from its RGBA8 word."""
    return (_clamp01(cs[R, i]), _clamp01(cs[G, i]), _clamp01(cs[B, i]), _clamp01(cs[A, i]),
            _unit(old & np.uint32(0xFF)), _unit((old >> np.uint32(8)) & np.uint32(0xFF)),
            _unit((old >> np.uint32(16)) & np.uint32(0xFF)), _unit(old >> np.uint32(24)))


@span_helper
def _blend_alpha_write(cs, color32, py, x0, n, mk, cm, fsf):
    """_blend_write when both factors depend on the source alpha alone (GL_ZERO, GL_ONE,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, the constant ones) and the equation is GL_FUNC_ADD:
    each factor k0 + k3 a (the other terms, exactly 0, left out: the sums are the same but for
    the sign of a zero, which no byte shows), about a third of the general loop's work."""
    keep = ~cm
    S = FSF.BLEND_SRC_K
    D = FSF.BLEND_DST_K
    s0r, s0g, s0b, s0a, s3 = fsf[S], fsf[S + 1], fsf[S + 2], fsf[S + 3], fsf[S + 6]
    d0r, d0g, d0b, d0a, d3 = fsf[D], fsf[D + 1], fsf[D + 2], fsf[D + 3], fsf[D + 6]
    for i in range(n):
        j = _u(x0 + i)
        old = color32[py, j]
        r, g, b, a, dr, dg, db, da = _blend_inputs(cs, i, old)
        ts = _term(s3, a)
        td = _term(d3, a)
        r = _clamp01(r * (s0r + ts) + dr * (d0r + td))
        g = _clamp01(g * (s0g + ts) + dg * (d0g + td))
        b = _clamp01(b * (s0b + ts) + db * (d0b + td))
        a = _clamp01(a * (s0a + ts) + da * (d0a + td))
        p = np.uint32(_to8(r)) | (np.uint32(_to8(g)) << np.uint32(8)) | \
            (np.uint32(_to8(b)) << np.uint32(16)) | (np.uint32(_to8(a)) << np.uint32(24))
        color32[py, j] = ((p & cm) | (old & keep)) if mk[i] else old


@span_helper
def _blend_write(cs, color32, py, x0, n, mk, cm, src, dst, eq, fsf):
    """Blending (4.1.8: the factors and equation of the draw, with the colour read back from
    the pixel as /255.0), then the write through the mask.  The factors are affine in the
    colours (FSF.BLEND_SRC_K / BLEND_DST_K), GL_SRC_ALPHA_SATURATE's rgb aside."""
    keep = ~cm
    S = FSF.BLEND_SRC_K
    D = FSF.BLEND_DST_K
    s0r, s0g, s0b, s0a = fsf[S], fsf[S + 1], fsf[S + 2], fsf[S + 3]
    s1, s2, s3, s4 = fsf[S + 4], fsf[S + 5], fsf[S + 6], fsf[S + 7]
    d0r, d0g, d0b, d0a = fsf[D], fsf[D + 1], fsf[D + 2], fsf[D + 3]
    d1, d2, d3, d4 = fsf[D + 4], fsf[D + 5], fsf[D + 6], fsf[D + 7]
    src_sat = src == _SATURATE
    dst_sat = dst == _SATURATE
    for i in range(n):
        j = _u(x0 + i)
        old = color32[py, j]
        r, g, b, a, dr, dg, db, da = _blend_inputs(cs, i, old)
        sat = min(a, 1.0 - da)
        fr = _factor(s0r, s1, s2, s3, s4, r, dr, a, da)
        fg = _factor(s0g, s1, s2, s3, s4, g, dg, a, da)
        fb = _factor(s0b, s1, s2, s3, s4, b, db, a, da)
        fa = _factor(s0a, s1, s2, s3, s4, a, da, a, da)
        fr = sat if src_sat else fr
        fg = sat if src_sat else fg
        fb = sat if src_sat else fb
        er = _factor(d0r, d1, d2, d3, d4, r, dr, a, da)
        eg = _factor(d0g, d1, d2, d3, d4, g, dg, a, da)
        eb = _factor(d0b, d1, d2, d3, d4, b, db, a, da)
        ea = _factor(d0a, d1, d2, d3, d4, a, da, a, da)
        er = sat if dst_sat else er
        eg = sat if dst_sat else eg
        eb = sat if dst_sat else eb
        r = _equation(eq, r, dr, fr, er)
        g = _equation(eq, g, dg, fg, eg)
        b = _equation(eq, b, db, fb, eb)
        a = _equation(eq, a, da, fa, ea)
        p = np.uint32(_to8(r)) | (np.uint32(_to8(g)) << np.uint32(8)) | \
            (np.uint32(_to8(b)) << np.uint32(16)) | (np.uint32(_to8(a)) << np.uint32(24))
        color32[py, j] = ((p & cm) | (old & keep)) if mk[i] else old


@helper
def _equation(eq, s, d, fs_, fd):
    """softgl.fragment._kernels._equation as selects."""
    v = s * fs_ + d * fd
    v = s * fs_ - d * fd if eq == 1 else v
    v = d * fd - s * fs_ if eq == 2 else v
    v = min(s, d) if eq == 3 else v
    v = max(s, d) if eq == 4 else v
    return min(max(v, 0.0), 1.0)


@span_helper
def _logic_write(cs, color, py, x0, n, mk, fs):
    """The logic op (4.1.10), instead of blending: per pixel (rare; not vectorised)."""
    op = fs[FS.LOGIC_OP]
    for i in range(n):
        if not mk[i]:
            continue
        x = x0 + i
        for c in range(4):
            if fs[FS.MASK + c] != 0:
                s8 = np.int64(unorm8(_clamp01(cs[c, i])))
                color[py, x, c] = _logic(op, s8, np.int64(color[py, x, c]))


@span_call
def operations(zs, cs, color, color32, depth, stencil, py, x0, n, mk, fs, fsf):
    """The fragment operations (4.1) over the span, in spec order, as fragment() runs them per
    fragment: alpha test -> stencil test -> depth test -> blending or logic op -> colour mask ->
    write.  Without a stencil test the depth test already ran (``prepare``): mk holds its
    result.  A call, not inlined, as ``prepare``."""
    if fs[FS.ALPHA_TEST] != 0:
        _alpha_test(fs[FS.ALPHA_FUNC], fsf[FSF.ALPHA_REF], cs, n, mk)
    if fs[FS.STENCIL_TEST] != 0:
        _stencil_depth(zs, depth, stencil, py, x0, n, mk, fs)
    elif fs[FS.DEPTH_TEST] != 0 and fs[FS.DEPTH_MASK] != 0:
        _depth_write(zs, depth, py, x0, n, mk)
    if fs[FS.LOGIC_OP] >= 0:
        _logic_write(cs, color, py, x0, n, mk, fs)
        return
    cm = _color_mask(fs)
    if fs[FS.BLEND] != 0 and fs[FS.BLEND_EQUATION] == 0 and fsf[FSF.BLEND_SRC_K + 4] == 0.0 and \
            fsf[FSF.BLEND_SRC_K + 5] == 0.0 and fsf[FSF.BLEND_SRC_K + 7] == 0.0 and \
            fsf[FSF.BLEND_DST_K + 4] == 0.0 and fsf[FSF.BLEND_DST_K + 5] == 0.0 and \
            fsf[FSF.BLEND_DST_K + 7] == 0.0 and fs[FS.BLEND_SRC] != _SATURATE and \
            fs[FS.BLEND_DST] != _SATURATE:
        _blend_alpha_write(cs, color32, py, x0, n, mk, cm, fsf)
    elif fs[FS.BLEND] != 0:
        _blend_write(cs, color32, py, x0, n, mk, cm, fs[FS.BLEND_SRC], fs[FS.BLEND_DST],
                     fs[FS.BLEND_EQUATION], fsf)
    else:
        _write(cs, color32, py, x0, n, mk, cm)
