"""The span sampler the rasterizers use (softgl.fragment._texture.texture_span, then
texture_pixel) against the plain per-pixel form (apply_textures, fed as a rasterizer fed it
before: the coordinates of each pixel and of its quad's top-left, top-right and bottom-left
pixels from the planes), bit for bit, on random perspective planes over every filter, wrap,
base format, environment, 1D and 2D, non-power-of-two sizes, LOD bias and clamps, and two
units.  (The per-pixel form itself is checked against hand-worked texels in
test_texture_sampling.py, and both against Mesa in test_texture_scenes.py.)"""
import itertools

import numpy as np
import pytest

from softgl import gl
from softgl._jit import kernel
from softgl.fragment import _spans
from softgl.fragment import _texture as K
from softgl.fragment import _texture_spans as T
from softgl.fragment.texture import pack_units


@kernel
def _per_pixel(pl, tex_row, ntex, tu, tf, texels, xs, xe, py, height, color, out):
    """out[px - xs] = apply_textures of pixel (px, py), its quad's coordinates as
    texture_span's docstring says (llvmpipe's y-down quads)."""
    tc = np.zeros((4, 4, 4), np.float32)
    yd = height - 1 - py
    ytl = height - 1 - (yd - (yd & 1))
    for px in range(xs, xe):
        qx = px - (px & 1)
        for j in range(4):
            wx = (px + 0.5, qx + 0.5, qx + 1.5, qx + 0.5)[j]
            wy = (py + 0.5, ytl + 0.5, ytl + 0.5, ytl - 0.5)[j]
            oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
            inv = 1.0 / oow if oow != 0.0 else 0.0
            for k in range(ntex):
                for c in range(4):
                    row = tex_row + 4 * k + c
                    tc[k, j, c] = np.float32((pl[row, 0] + pl[row, 1] * wx + pl[row, 2] * wy)
                                             * inv)
        r, g, b, a = K.apply_textures(ntex, tu, tf, texels, tc, color[0], color[1], color[2],
                                      color[3])
        out[px - xs, 0], out[px - xs, 1], out[px - xs, 2], out[px - xs, 3] = r, g, b, a


@kernel
def _by_span(pl, tex_row, ntex, tu, tf, texels, xs, xe, py, height, color, out):
    buf = K.span_buffer(ntex, xe - xs)
    K.texture_span(pl, tex_row, ntex, True, tu, tf, texels, buf, xs, xe, py, height,
                   K.SPEC_NONE, 0)
    rgba = np.empty(4)
    for px in range(xs, xe):
        for c in range(4):
            rgba[c] = color[c]
        K.texture_pixel(buf, px - xs, K.SPEC_NONE, rgba)
        for c in range(4):
            out[px - xs, c] = np.float32(rgba[c])


def _random_planes(rng, ntex, scale):
    """Planes of 1/w (positive over the window, varying up to 1:8 across it: a receding
    plane) and of (s, t, r, q)/w per unit, ``scale`` texels per pixel or so."""
    pl = np.zeros((2 + 4 * ntex, 3))
    w0 = rng.uniform(0.05, 1.0)
    pl[0] = (w0, rng.uniform(-1, 1) * w0 / 300, rng.uniform(-1, 1) * w0 / 300)
    for k in range(ntex):
        for c in range(4):
            row = pl[2 + 4 * k + c]
            if c == 3:
                # q: most often 1 (the plane of 1/w itself), else projective
                row[:] = pl[0] if rng.random() < 0.6 else pl[0] * rng.uniform(0.5, 2.0) + \
                    rng.uniform(-1, 1, 3) * (0.2 * w0, w0 / 2000, w0 / 2000)
            else:
                row[:] = rng.uniform(-4, 4, 3) * (w0, w0 * scale / 16, w0 * scale / 16)
    return pl


def _texture(rng, target, w, h, internal, min_filter, mag_filter, wrap):
    name = gl.glGenTextures(1)
    gl.glBindTexture(target, name)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, wrap[0])
    gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, wrap[1])
    gl.glTexParameterfv(target, gl.GL_TEXTURE_BORDER_COLOR, tuple(rng.uniform(0, 1, 4)))
    level = 0
    while True:
        img = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
        if target == gl.GL_TEXTURE_1D:
            gl.glTexImage1D(target, level, internal, w, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        else:
            gl.glTexImage2D(target, level, internal, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            img)
        if w == 1 and h == 1:
            break
        w, h, level = max(1, w // 2), max(1, h // 2), level + 1
    gl.glEnable(target)


MIN_FILTERS = (gl.GL_NEAREST, gl.GL_LINEAR, gl.GL_NEAREST_MIPMAP_NEAREST,
               gl.GL_LINEAR_MIPMAP_NEAREST, gl.GL_NEAREST_MIPMAP_LINEAR,
               gl.GL_LINEAR_MIPMAP_LINEAR)
WRAPS = (gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP, gl.GL_MIRRORED_REPEAT)
CASES = list(itertools.product(MIN_FILTERS, (gl.GL_NEAREST, gl.GL_LINEAR), WRAPS))


def _compare(ctx, rng, spans=12):
    packed = pack_units(ctx.state)
    assert packed is not None
    n = 0
    for _ in range(spans):
        pl = _random_planes(rng, packed.n, scale=float(np.exp(rng.uniform(-2.5, 3.5))))
        height = int(rng.integers(5, 400))
        py = int(rng.integers(0, height))
        xs = int(rng.integers(0, 40))
        xe = xs + int(rng.integers(1, 60))
        color = rng.uniform(0, 1, 4).astype(np.float32)
        want = np.zeros((xe - xs, 4), np.float32)
        got = np.ones((xe - xs, 4), np.float32)
        args = (pl, 2, packed.n, packed.tu, packed.tf, packed.texels, xs, xe, py, height, color)
        _per_pixel(*args, want)
        _by_span(*args, got)
        assert np.array_equal(want.view(np.uint32), got.view(np.uint32)), (pl, py, height, xs)
        n += xe - xs
    return n


@pytest.mark.parametrize("min_filter, mag_filter, wrap", CASES)
def test_span_matches_per_pixel_2d(ctx, min_filter, mag_filter, wrap):
    rng = np.random.default_rng(min_filter * 7 + mag_filter * 3 + wrap)
    for w, h in ((8, 8), (6, 5), (16, 4)):
        _texture(rng, gl.GL_TEXTURE_2D, w, h, gl.GL_RGBA, min_filter, mag_filter,
                 (wrap, rng.choice(WRAPS)))
        assert _compare(ctx, rng) > 0


@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_span_matches_per_pixel_1d_formats_and_lod_adjust(ctx, min_filter):
    rng = np.random.default_rng(min_filter)
    _texture(rng, gl.GL_TEXTURE_1D, 16, 1, gl.GL_RGBA, min_filter, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    _compare(ctx, rng)
    gl.glDisable(gl.GL_TEXTURE_1D)
    for internal, env in ((gl.GL_RGB, gl.GL_DECAL), (gl.GL_LUMINANCE, gl.GL_BLEND),
                          (gl.GL_ALPHA, gl.GL_REPLACE), (gl.GL_INTENSITY, gl.GL_ADD),
                          (gl.GL_LUMINANCE_ALPHA, gl.GL_MODULATE), (gl.GL_RGBA, gl.GL_DECAL),
                          (gl.GL_RGB10, gl.GL_MODULATE)):
        _texture(rng, gl.GL_TEXTURE_2D, 8, 8, internal, min_filter, gl.GL_NEAREST,
                 (gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, tuple(rng.uniform(0, 1, 4)))
        _compare(ctx, rng, spans=4)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 0.75)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_LOD, 0.5)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, 2.25)
    _compare(ctx, rng)


def test_span_matches_per_pixel_two_units(ctx):
    rng = np.random.default_rng(2)
    _texture(rng, gl.GL_TEXTURE_2D, 8, 8, gl.GL_RGB, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    gl.glActiveTexture(gl.GL_TEXTURE1)
    _texture(rng, gl.GL_TEXTURE_2D, 4, 8, gl.GL_LUMINANCE, gl.GL_NEAREST_MIPMAP_NEAREST,
             gl.GL_NEAREST, (gl.GL_CLAMP, gl.GL_MIRRORED_REPEAT))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert pack_units(ctx.state).n == 2
    _compare(ctx, rng, spans=40)


def test_span_buffer_bounds_are_kept():
    """A span longer than the buffer, or more units than it has, writes nothing."""
    buf = np.zeros((2, 4 + 2, 4), np.float32)
    tu = np.zeros((4, K.TU_SIZE), np.int64)
    tf = np.zeros((4, K.TF_SIZE), np.float32)
    texels = (np.zeros(1, np.uint32),) * 4
    pl = np.ones((6, 3))
    K.texture_span(pl, 2, 1, True, tu, tf, texels, buf, 0, 5, 0, 10, K.SPEC_NONE, 0)
    K.texture_span(pl, 2, 2, True, tu, tf, texels, buf, 0, 2, 0, 10, K.SPEC_NONE, 0)
    assert not buf.any()
    rgba = np.full(4, 0.5)
    K.texture_pixel(buf, 4, K.SPEC_NONE, rgba)          # past the span: unchanged
    assert (rgba == 0.5).all()


NASTY = (0.0, -0.0, 1e-30, -1e30, 1e30, 3.4e38, float("inf"), float("-inf"), float("nan"), 0.5,
         -7.25, 2.0 ** 40)


@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_textured_draws_with_bad_coordinates_stay_in_bounds(min_filter):
    """NaN, infinite, huge and zero s, t, q (and w near 0) on every filter and wrap: the
    kernels address no texel outside the levels (a stray read would crash or show garbage
    here), and the frame is drawn."""
    import softgl
    ctx = softgl.Context(17, 9)
    rng = np.random.default_rng(min_filter)
    drawn = 0
    for wrap in WRAPS:
        _texture(rng, gl.GL_TEXTURE_2D, 8, 4, gl.GL_RGBA, min_filter, gl.GL_LINEAR,
                 (wrap, wrap))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        for i in range(0, 3 * len(NASTY), 1):
            s, t, q = NASTY[i % len(NASTY)], NASTY[(i * 5 + 1) % len(NASTY)], \
                NASTY[(i * 7 + 3) % len(NASTY)]
            gl.glTexCoord4f(s, t, 0.0, q)
            w = (1.0, 1e-20, -1.0, 3.0)[i % 4]
            gl.glVertex4f(((i * 37) % 23 - 11) / 10 * w, ((i * 53) % 19 - 9) / 9 * w, 0.0, w)
        gl.glEnd()
        gl.glFinish()
        assert gl.glGetError() == gl.GL_NO_ERROR
        pixels = np.frombuffer(gl.glReadPixels(0, 0, 17, 9, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                               np.uint8).reshape(9, 17, 4)
        drawn += int((pixels[..., 3] > 0).sum())      # (the clear colour's alpha is 0)
    assert drawn > 17 * 9, "the triangles drew almost nothing: the test would test nothing"
    del ctx


# --- the span stages (softgl.fragment._texture_spans) against the per-fragment path ------------

@kernel
def _by_stages(pl, tex_row, ntex, tu, tf, texels, xs, xe, py, height, color, out):
    """texture_colors over the span, its colour rows and 1/(1/w) filled as _spans.prepare
    fills them (a flat colour)."""
    n = xe - xs
    cs = np.empty((_spans.CS_ROWS, n))
    wy = py + 0.5
    for i in range(n):
        wx = (xs + i) + 0.5
        oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
        cs[_spans.INV, i] = 1.0 / oow if oow != 0.0 else 0.0
        for c in range(4):
            cs[c, i] = color[c]
    lv = np.empty((T.LV_ROWS, ((xs + n + 1) >> 1) + 1), np.int32)
    pk = np.empty(n + 2, np.uint32)
    T.texture_colors(pl, tex_row, xs, n, py, height, tu, tf, texels[0], cs, lv,
                     np.empty(T.LT_SIZE, np.int32), np.zeros(T.LK_SIZE), pk)
    for i in range(n):
        for c in range(4):
            out[i, c] = np.float32(cs[c, i])


@kernel
def _by_texels(pl, tex_row, ntex, tu, tf, texels, xs, xe, py, height, color, out):
    """texture_texels over the span (texel_at per fragment for a unit without a level of
    detail), then texel_environment per fragment (draw_triangles_staged's short spans)."""
    n = xe - xs
    lv = np.empty((T.LV_ROWS, ((xs + n + 1) >> 1) + 1), np.int32)
    pk = np.empty(n + 2, np.uint32)
    T.texture_texels(pl, tex_row, xs, n, py, height, tu, lv, np.empty(T.LT_SIZE, np.int32),
                     np.zeros(T.LK_SIZE), pk, texels[0])
    rgba = np.empty(4)
    for i in range(n):
        for c in range(4):
            rgba[c] = color[c]
        p = pk[i + (xs & 1)]
        if tu[0, K.TU_NEED_LOD] == 0:     # (the route of draw_triangles_staged then)
            wx = (xs + i) + 0.5
            wy = py + 0.5
            oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
            p = T.texel_at(pl, tex_row, wx, wy, 1.0 / oow if oow != 0.0 else 0.0, tu, texels[0])
        T.texel_environment(tu, tf, p, rgba)
        for c in range(4):
            out[i, c] = np.float32(rgba[c])


@kernel
def _unit_ok(ntex, tu, texels):
    return T.span_unit_ok(ntex, tu, texels[0])


def _compare_stages(ctx, rng, spans=12, planes=None):
    packed = pack_units(ctx.state)
    assert _unit_ok(packed.n, packed.tu, packed.texels), "not a case of the span stages"
    assert packed.staged()
    n = 0
    for _ in range(spans):
        pl = planes(rng) if planes else \
            _random_planes(rng, 1, scale=float(np.exp(rng.uniform(-2.5, 3.5))))
        height = int(rng.integers(5, 400))
        py = int(rng.integers(0, height))
        xs = int(rng.integers(0, 40))
        xe = xs + int(rng.integers(1, 70))
        color = rng.uniform(0, 1, 4).astype(np.float32)
        want = np.zeros((xe - xs, 4), np.float32)
        got = np.ones((xe - xs, 4), np.float32)
        args = (pl, 2, packed.n, packed.tu, packed.tf, packed.texels, xs, xe, py, height, color)
        _by_span(*args, want)
        _by_stages(*args, got)
        assert np.array_equal(want.view(np.uint32), got.view(np.uint32)), (pl, py, height, xs)
        got[:] = 1.0
        _by_texels(*args, got)
        assert np.array_equal(want.view(np.uint32), got.view(np.uint32)), (pl, py, height, xs)
        n += xe - xs
    return n


STAGE_WRAPS = (gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE)
STAGE_CASES = [(mn, mg, ws, wt) for mn in MIN_FILTERS for mg in (gl.GL_NEAREST, gl.GL_LINEAR)
               for ws in STAGE_WRAPS for wt in STAGE_WRAPS
               if (mn in (gl.GL_LINEAR, gl.GL_LINEAR_MIPMAP_NEAREST, gl.GL_LINEAR_MIPMAP_LINEAR))
               == (mg == gl.GL_LINEAR)]


@pytest.mark.parametrize("min_filter, mag_filter, wrap_s, wrap_t", STAGE_CASES)
def test_stages_match_per_fragment(ctx, min_filter, mag_filter, wrap_s, wrap_t):
    """Every filter pair the stages take, both wraps on each axis, square and oblong levels
    (non-power-of-two ones under GL_CLAMP_TO_EDGE), random perspective planes and projective
    q: the bytes of texture_span + texture_pixel."""
    rng = np.random.default_rng(min_filter * 11 + mag_filter * 5 + wrap_s * 3 + wrap_t)
    sizes = [(8, 8), (16, 4), (1, 32), (256, 256)]
    if wrap_s == wrap_t == gl.GL_CLAMP_TO_EDGE:
        sizes += [(6, 5), (7, 3)]
    for w, h in sizes:
        _texture(rng, gl.GL_TEXTURE_2D, w, h, gl.GL_RGBA, min_filter, mag_filter,
                 (wrap_s, wrap_t))
        assert _compare_stages(ctx, rng) > 0


@pytest.mark.parametrize("internal", (gl.GL_RGB, gl.GL_RGBA, gl.GL_LUMINANCE,
                                      gl.GL_LUMINANCE_ALPHA, gl.GL_ALPHA, gl.GL_INTENSITY))
def test_stages_match_per_fragment_environments(ctx, internal):
    """Every environment mode on every base format, GL_TEXTURE_ENV_COLOR random."""
    rng = np.random.default_rng(internal)
    _texture(rng, gl.GL_TEXTURE_2D, 16, 8, internal, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    for env in (gl.GL_MODULATE, gl.GL_DECAL, gl.GL_BLEND, gl.GL_REPLACE, gl.GL_ADD):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, tuple(rng.uniform(0, 1, 4)))
        _compare_stages(ctx, rng, spans=6)


def test_stages_with_bad_coordinates(ctx):
    """Planes with NaN, infinite, huge and zero coefficients (and 1/w through 0): the stages
    stay inside the levels (a stray gather would crash or differ) and still give the
    per-fragment bytes."""
    def planes(rng):
        pl = _random_planes(rng, 1, scale=4.0)
        for _ in range(int(rng.integers(1, 4))):
            pl[int(rng.integers(0, pl.shape[0])), int(rng.integers(0, 3))] = \
                NASTY[int(rng.integers(0, len(NASTY)))]
        return pl

    rng = np.random.default_rng(13)
    for min_filter, mag_filter in ((gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR),
                                   (gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST),
                                   (gl.GL_LINEAR, gl.GL_LINEAR)):
        for wrap in STAGE_WRAPS:
            _texture(rng, gl.GL_TEXTURE_2D, 16, 8, gl.GL_RGB, min_filter, mag_filter,
                     (wrap, wrap))
            _compare_stages(ctx, rng, spans=30, planes=planes)


def test_stages_take_only_their_case(ctx):
    """GL_CLAMP, a non-power-of-two GL_REPEAT level, a LOD bias, a mixed filter pair, 1D, wide
    channels and two units go the per-fragment way."""
    rng = np.random.default_rng(5)

    def ok():
        p = pack_units(ctx.state)
        return bool(_unit_ok(p.n, p.tu, p.texels))

    _texture(rng, gl.GL_TEXTURE_2D, 8, 8, gl.GL_RGB, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE))
    assert ok()
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
    assert not ok()
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    assert not ok()
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 0.5)
    assert not ok()
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 0.0)
    assert ok()
    _texture(rng, gl.GL_TEXTURE_2D, 6, 4, gl.GL_RGB, gl.GL_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    assert not ok()
    _texture(rng, gl.GL_TEXTURE_2D, 8, 4, gl.GL_RGB10, gl.GL_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    assert not ok()
    _texture(rng, gl.GL_TEXTURE_2D, 8, 4, gl.GL_RGB, gl.GL_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    assert ok()
    gl.glActiveTexture(gl.GL_TEXTURE1)
    _texture(rng, gl.GL_TEXTURE_2D, 8, 4, gl.GL_RGB, gl.GL_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    assert not ok()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert ok()
    gl.glDisable(gl.GL_TEXTURE_2D)
    _texture(rng, gl.GL_TEXTURE_1D, 8, 1, gl.GL_RGB, gl.GL_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    assert not ok()


@kernel
def _texels_of_rows(pl, tex_row, tu, texels, spans, height, keep, out):
    """out[k, :n] = texture_texels of span k (py, x0, n, plane set) of ``spans``, one lv and
    lk kept from span to span when ``keep`` (the levels of a quad row reused), else fresh."""
    lv = np.zeros((T.LV_ROWS, 64), np.int32)
    lt = np.empty(T.LT_SIZE, np.int32)
    lk = np.zeros(T.LK_SIZE)
    pk = np.empty(64, np.uint32)
    for k in range(spans.shape[0]):
        py, x0, n, which = spans[k, 0], spans[k, 1], spans[k, 2], spans[k, 3]
        if not keep:
            lk[:] = 0.0
            lv[:] = 0
        T.texture_texels(pl[which], tex_row, x0, n, py, height, tu, lv, lt, lk, pk, texels[0])
        for j in range(n + (x0 & 1)):
            out[k, j] = pk[j]


@pytest.mark.parametrize("height", [40, 41])
def test_levels_kept_for_the_other_row_of_a_quad(ctx, height):
    """texture_texels keeps the levels of a quad row for the next span of the same planes
    (its other row, wider, narrower, to the left or right, disjoint) and recomputes them for
    other planes or another quad row: the texels of calls that keep nothing."""
    rng = np.random.default_rng(17)
    _texture(rng, gl.GL_TEXTURE_2D, 64, 64, gl.GL_RGB, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR,
             (gl.GL_REPEAT, gl.GL_REPEAT))
    packed = pack_units(ctx.state)
    assert _unit_ok(packed.n, packed.tu, packed.texels)
    pl = np.stack([_random_planes(rng, 1, scale=3.0) for _ in range(2)])
    spans = np.array([(20, 10, 20, 0), (21, 10, 20, 0), (20, 4, 8, 0), (21, 27, 10, 0),
                      (20, 40, 5, 0), (21, 1, 50, 0), (20, 11, 7, 1), (21, 11, 7, 0),
                      (22, 11, 7, 0), (23, 3, 30, 0), (19, 5, 9, 0), (18, 6, 9, 0)], np.int64)
    want = np.zeros((len(spans), 64), np.uint32)
    got = np.zeros((len(spans), 64), np.uint32)
    _texels_of_rows(pl, 2, packed.tu, packed.texels, spans, height, False, want)
    _texels_of_rows(pl, 2, packed.tu, packed.texels, spans, height, True, got)
    assert (want != 0).sum() > 100
    np.testing.assert_array_equal(got, want)


def test_stages_with_q_one_and_bad_one_over_w(ctx):
    """q = 1 at the vertices (the q/w plane is the 1/w plane, where the stages skip the
    division when they can prove q is exactly 1) with 1/w through zero, tiny, huge or not a
    number across the span: the per-fragment bytes."""
    def planes(rng):
        pl = _random_planes(rng, 1, scale=3.0)
        kind = int(rng.integers(0, 5))
        if kind == 0:                          # through zero inside the span
            pl[0] = (rng.uniform(-0.5, 0.5), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05))
        elif kind == 1:                        # tiny
            pl[0] *= 2.0 ** -1010
        elif kind == 2:                        # huge
            pl[0] *= 2.0 ** 1015
        elif kind == 3:                        # a zero coefficient and a NaN one
            pl[0, 1] = 0.0
            pl[0, 2] = NASTY[int(rng.integers(0, len(NASTY)))]
        pl[5] = pl[0]                          # q/w == 1/w
        return pl

    rng = np.random.default_rng(23)
    for min_filter, mag_filter in ((gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR),
                                   (gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST),
                                   (gl.GL_LINEAR, gl.GL_LINEAR)):
        _texture(rng, gl.GL_TEXTURE_2D, 16, 8, gl.GL_RGB, min_filter, mag_filter,
                 (gl.GL_REPEAT, gl.GL_REPEAT))
        _compare_stages(ctx, rng, spans=40, planes=planes)
