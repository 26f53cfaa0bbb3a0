"""Texture sampling arithmetic (softgl.fragment._texture) on 2x2 and 4x4 textures, through a
small test kernel that does what a rasterizer does: per pixel, the unit's (s, t, r, q) at the
pixel and at its 2x2 quad's top-left, top-right and bottom-left pixels (row 0 is the top row,
llvmpipe's y-down space), then apply_textures.  Expected values are worked out by hand from
llvmpipe's rules (shared/texture-rules.md); the mipmap blends at rho 1.1 / 1.25 / 1.5 are the
values measured on Mesa 22.3.6 llvmpipe, quoted there."""
import numpy as np
import pytest

from softgl import gl
from softgl._jit import kernel
from softgl.fragment import _texture as K
from softgl.fragment.texture import pack_units


@kernel
def _shade(n, tu, tf, texels, coords, color, out):
    """coords: (units, H, W, 4) float32, row 0 the top row; out: (H, W, 4) float32."""
    h, w = coords.shape[1], coords.shape[2]
    tc = np.zeros((4, 4, 4), np.float32)
    for y in range(h):
        for x in range(w):
            qx, qy = x - (x & 1), y - (y & 1)
            for k in range(n):
                for c in range(4):
                    tc[k, 0, c] = coords[k, y, x, c]
                    tc[k, 1, c] = coords[k, qy, qx, c]
                    tc[k, 2, c] = coords[k, qy, min(qx + 1, w - 1), c]
                    tc[k, 3, c] = coords[k, min(qy + 1, h - 1), qx, c]
            r, g, b, a = K.apply_textures(n, tu, tf, texels, tc, color[0], color[1], color[2],
                                          color[3])
            out[y, x, 0], out[y, x, 1], out[y, x, 2], out[y, x, 3] = r, g, b, a


def shade(st, coords, color=(1.0, 1.0, 1.0, 1.0)):
    """Texture a grid: coords (units, H, W, 4) or (H, W, 4) for one unit -> float32 RGBA."""
    packed = pack_units(st)
    assert packed is not None, "no texture unit is on"
    coords = np.asarray(coords, np.float32)
    if coords.ndim == 3:
        coords = coords[None]
    out = np.zeros(coords.shape[1:3] + (4,), np.float32)
    _shade(packed.n, packed.tu, packed.tf, packed.texels, coords,
           np.asarray(color, np.float32), out)
    return out


def to8(x):
    """llvmpipe's final conversion: round half to even of clamp(x, 0, 1) * 255."""
    return np.rint(np.clip(np.asarray(x, np.float32), 0, 1) * np.float32(255)).astype(int)


def points(s, t=None):
    """A (2, 2N) grid: each coordinate pair fills a whole 2x2 quad (no minification)."""
    s = np.asarray(s, np.float32)
    t = np.full_like(s, 0.25) if t is None else np.asarray(t, np.float32)
    c = np.zeros((2, 2 * len(s), 4), np.float32)
    for dx in (0, 1):
        c[:, dx::2, 0], c[:, dx::2, 1], c[:, dx::2, 3] = s, t, 1.0
    return c


def shade_points(st, s, t=None, color=(1.0, 1.0, 1.0, 1.0)):
    """(N, 4) float32 colours at the (s, t) pairs."""
    return shade(st, points(s, t), color)[0, ::2]


def sample(st, s, t=None):
    """R channel (8-bit) at each (s, t)."""
    return to8(shade_points(st, s, t)[:, 0]).tolist()


@pytest.fixture
def tex(ctx):
    """A bound 2D texture, enabled on unit 0, returned with a function to fill it."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)

    def image(red_rows, filt=gl.GL_NEAREST, wrap=gl.GL_REPEAT, level=0):
        """red_rows: rows of red values (row 0 = t near 0); other channels 0, alpha 255."""
        red = np.asarray(red_rows, np.uint8)
        h, w = red.shape
        data = np.zeros((h, w, 4), np.uint8)
        data[..., 0], data[..., 3] = red, 255
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, w, h, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, data)
        if level == 0:
            for p, v in ((gl.GL_TEXTURE_MIN_FILTER, filt), (gl.GL_TEXTURE_MAG_FILTER, filt),
                         (gl.GL_TEXTURE_WRAP_S, wrap), (gl.GL_TEXTURE_WRAP_T, wrap)):
                gl.glTexParameteri(gl.GL_TEXTURE_2D, p, v)
    return ctx, image


# --- nearest --------------------------------------------------------------------------------

def test_nearest_is_floor_and_repeat_wraps_negative_coordinates(tex):
    ctx, image = tex
    image([[10, 200], [30, 40]])
    # floor(s * 2) & 1: s = -0.25 -> -1 -> texel 1; s = 0.4999 -> 0; 0.5 -> 1; 1.75 -> 1
    assert sample(ctx.state, [-0.25, 0.0, 0.4999, 0.5, 1.75]) == [200, 10, 10, 200, 200]
    # t selects the row: row 1 for t in [0.5, 1)
    assert sample(ctx.state, [0.1, 0.6], [0.75, 0.75]) == [30, 40]


def test_nearest_clamp_to_edge_and_gl_clamp_clamp_the_index(tex):
    ctx, image = tex
    image([[10, 200], [30, 40]], wrap=gl.GL_CLAMP_TO_EDGE)
    assert sample(ctx.state, [-3.0, 0.2, 0.9, 7.0]) == [10, 10, 200, 200]
    # GL_CLAMP with NEAREST / NEAREST: no border colour (llvmpipe: edge clamp)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1, 1, 1, 1))
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_CLAMP)
    assert sample(ctx.state, [-3.0, 0.2, 0.9, 7.0]) == [10, 10, 200, 200]


def test_nearest_repeat_of_a_non_power_of_two_width(tex):
    ctx, image = tex
    image([[10, 20, 30], [10, 20, 30]])
    # trunc(fract(s) * 3): s = -0.25 -> fract 0.75 -> 2.25 -> 2; 1.4 -> 0.4 -> 1.2 -> 1
    assert sample(ctx.state, [-0.25, 1.4, 0.999, 2.0]) == [30, 20, 30, 10]


def test_mirrored_repeat_nearest(tex):
    ctx, image = tex
    image([[10, 20, 30, 40]] * 2, wrap=gl.GL_MIRRORED_REPEAT)
    # mirror(s) = |2 (s/2 - round(s/2))|: 1.1 -> 0.9 -> texel 3; 1.6 -> 0.4 -> 1; -0.3 -> 0.3
    assert sample(ctx.state, [0.1, 1.1, 1.6, -0.3, 2.1]) == [10, 40, 20, 20, 10]


# --- the 8-bit fixed-point bilinear filter -----------------------------------------------------

def test_fixed_point_bilinear_weights_round_half_to_even(tex):
    ctx, image = tex
    image([[0, 200], [0, 200]], filt=gl.GL_LINEAR)
    # ci = rint(s * 512) - 128; weight ci & 255; lerp8(w, 0, 200) = (200 w + 128) >> 8
    #   s = 0.25 -> ci 0 -> 0;  s = 0.375 -> w 64 -> 50;  s = 0.5 -> w 128 -> 100
    #   s = 0.5009765625 -> s * 512 = 256.5 -> rint (half to even) 256 -> w 128 -> 100
    #   (half up would give w 129 -> 101);  s = 0.505859375 -> 259 -> w 131 -> 102
    assert sample(ctx.state, [0.25, 0.375, 0.5, 0.5009765625, 0.505859375],
                  [0.25] * 5) == [0, 50, 100, 100, 102]


def test_fixed_point_repeat_and_clamp_to_edge_at_the_edges(tex):
    ctx, image = tex
    image([[0, 200], [0, 200]], filt=gl.GL_LINEAR)
    # s = 0: ci = -128 -> i0 = -1 & 1 = 1, i1 = 0, w = 128: 200 + ((128 * -200 + 128) >> 8) = 100
    assert sample(ctx.state, [0.0, 1.0], [0.25, 0.25]) == [100, 100]
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_CLAMP_TO_EDGE)
    assert sample(ctx.state, [0.0, 1.0, -5.0], [0.25] * 3) == [0, 200, 0]


def test_fixed_point_bilinear_lerps_x_first_then_y(tex):
    ctx, image = tex
    image([[0, 255], [255, 0]], filt=gl.GL_LINEAR)
    # s = t = 0.5: ci = 128 both ways: top = lerp8(128, 0, 255) = 128, bottom =
    # lerp8(128, 255, 0) = 128, result 128
    assert sample(ctx.state, [0.5], [0.5]) == [128]
    # s = 0.625 (ws 192), t = 0.75: ci_t = 256 -> j0 = 1, j1 = 0 (repeat), wt = 0: row 1 only,
    # lerp8(192, 255, 0) = 255 + ((192 * -255 + 128) >> 8) = 64
    assert sample(ctx.state, [0.625], [0.75]) == [64]
    image([[10, 250], [90, 30]], filt=gl.GL_LINEAR)
    # s = 0.375 (ws 64), t = 0.265625 (wt 8).  x first: top = lerp8(64, 10, 250) = 70,
    # bottom = lerp8(64, 90, 30) = 75, lerp8(8, 70, 75) = 70.  (y first would give
    # lerp8(64, lerp8(8, 10, 90), lerp8(8, 250, 30)) = lerp8(64, 13, 243) = 71.)
    assert sample(ctx.state, [0.375], [0.265625]) == [70]


def test_fixed_point_repeat_of_a_non_power_of_two_width(tex):
    ctx, image = tex
    image([[10, 100, 250], [10, 100, 250]], filt=gl.GL_LINEAR)
    # ci = rint(fract(s) * 768) - 128: s = 0 -> -128 -> i0 = W-1 = 2, i1 = 0, w = 128:
    # lerp8(128, 250, 10) = 250 + ((128 * -240 + 128) >> 8) = 250 - 120 = 130
    # s = 0.5 -> 256 -> i0 = 1, w = 0 -> 100
    assert sample(ctx.state, [0.0, 0.5, 1.5], [0.25] * 3) == [130, 100, 100]


# --- the float path: GL_CLAMP blends with the border colour ------------------------------------

def test_gl_clamp_linear_blends_with_the_border_colour(tex):
    ctx, image = tex
    image([[0, 200], [0, 200]], filt=gl.GL_LINEAR, wrap=gl.GL_CLAMP)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.25, 1.0))
    out = shade_points(ctx.state, [0.0, 0.25, 1.0], [0.25] * 3)[None]
    # s = 0: u = clamp(0, 0, 2) - 0.5 = -0.5 -> border (i0 = -1) and texel 0, w = 0.5:
    # red fma(0.5, 0 - 1, 1) = 0.5; green: texel 0 vs border 0.5 -> 0.25
    assert out[0, 0, 0] == np.float32(0.5) and out[0, 0, 1] == np.float32(0.25)
    # s = 0.25: u = 0, both texels inside: texel 0 exactly
    assert out[0, 1, 0] == 0.0
    # s = 1: u = 1.5 -> texel 1 and border, w = 0.5: fma(0.5, 1 - 200/255, 200/255)
    t1 = np.float32(200) * np.float32(1 / 255)
    assert out[0, 2, 0] == np.float32(np.float64(0.5) * np.float64(np.float32(1 - t1)) + t1)
    # the texture's RGB base format gives the border alpha 1; an L texture takes R for all
    assert out[0, 0, 3] == 1.0


def test_gl_clamp_border_converted_by_base_format(tex):
    ctx, _ = tex
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 2, 2, 0, gl.GL_LUMINANCE,
                    gl.GL_UNSIGNED_BYTE, bytes([0, 0, 0, 0]))
    for p, v in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                 (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, v)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.8, 0.1, 0.1, 0.0))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    out = shade_points(ctx.state, [-1.0], [0.25])[None]
    # GL_CLAMP clamps s * W to [0, W] first: at s <= 0 half edge texel (0), half border,
    # the border as L: (0.8, 0.8, 0.8); REPLACE on L keeps the fragment's alpha 1
    np.testing.assert_array_equal(out[0, 0], np.float32([0.4, 0.4, 0.4, 1.0]))


# --- level of detail ----------------------------------------------------------------------------

def mip_texture(levels, min_filter, wrap=gl.GL_REPEAT):
    """A 4x4 texture with solid levels of the given red values (4x4, 2x2, 1x1)."""
    for i, red in enumerate(levels):
        n = 4 >> i
        data = np.zeros((n, n, 4), np.uint8)
        data[..., 0], data[..., 3] = red, 255
        gl.glTexImage2D(gl.GL_TEXTURE_2D, i, gl.GL_RGBA, n, n, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, data)
    for p, v in ((gl.GL_TEXTURE_MIN_FILTER, min_filter), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                 (gl.GL_TEXTURE_WRAP_S, wrap), (gl.GL_TEXTURE_WRAP_T, wrap)):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, v)


def stretched(rho, offset=0.125, size=4):
    """A 2x2 grid (one quad) with s = offset + x rho / 4, t = offset: rho texels of the 4x4
    base level per pixel."""
    c = np.zeros((2, 2, 4), np.float32)
    c[..., 0] = np.arange(2, dtype=np.float32)[None, :] * np.float32(rho / size) + \
        np.float32(offset)
    c[..., 1], c[..., 3] = offset, 1.0
    return c


def test_nearest_mipmap_level_switches_at_rho_sqrt2(tex):
    ctx, _ = tex
    mip_texture([0, 128, 255], gl.GL_NEAREST_MIPMAP_NEAREST)
    # level = round(log2 rho) from the exponent of rho^2: 1.41 -> 0, 1.415 -> 1, 2.82 -> 1,
    # 2.83 -> 2 (texture-rules 4, measured on llvmpipe)
    got = [to8(shade(ctx.state, stretched(rho))[0, 0, 0]) for rho in (1.41, 1.415, 2.82, 2.83)]
    assert got == [0, 128, 128, 255]


def test_linear_mipmap_blend_uses_fast_log2_and_a_truncated_weight(tex):
    ctx, _ = tex
    mip_texture([0, 255, 255], gl.GL_LINEAR_MIPMAP_LINEAR)
    # Mesa 22.3.6 llvmpipe, measured: rho 1.1 / 1.25 / 1.5 -> 26 / 72 / 143 (true log2: 35/82/148)
    got = [to8(shade(ctx.state, stretched(rho))[0, 0, 0]) for rho in (1.1, 1.25, 1.5)]
    assert got == [26, 72, 143]


def test_float_path_mipmap_blend_is_not_truncated(tex):
    ctx, _ = tex
    mip_texture([0, 255, 255], gl.GL_LINEAR_MIPMAP_LINEAR, wrap=gl.GL_CLAMP)
    # measured on llvmpipe: rho 1.1 -> AoS 26, SoA 27 (at the texture's centre: no border)
    assert to8(shade(ctx.state, stretched(1.1, offset=0.5))[0, 0, 0]) == 27


def test_min_mag_switch_is_at_rho_one(tex):
    ctx, _ = tex
    mip_texture([0, 255, 255], gl.GL_NEAREST_MIPMAP_NEAREST)
    data = np.zeros((4, 4, 4), np.uint8)
    data[:, 1::2, 0], data[..., 3] = 200, 255             # columns 0, 200, 0, 200
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    data)
    # at s = t = 0 (the top-left pixel): linear from level 0 wraps between texels 3 and 0
    # (ci = -128 -> w = 128): lerp8(128, 200, 0) = 100; nearest takes texel 0 = 0.
    # rho 1.0 is magnification (rho^2 > 1 is minification): GL_LINEAR -> 100
    assert to8(shade(ctx.state, stretched(1.0, offset=0.0))[0, 0, 0]) == 100
    # rho 1.05 minifies (the switch is at c = 0, not the spec's 0.5 for this pair):
    # NEAREST_MIPMAP_NEAREST, level round(log2 1.05) = 0 -> 0
    assert to8(shade(ctx.state, stretched(1.05, offset=0.0))[0, 0, 0]) == 0


def test_incomplete_texture_disables_the_unit(tex):
    ctx, image = tex
    image([[10, 200], [30, 40]])
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_LINEAR)
    assert pack_units(ctx.state) is None          # the default min filter needs mipmaps
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    assert pack_units(ctx.state) is not None
    gl.glDisable(gl.GL_TEXTURE_2D)
    assert pack_units(ctx.state) is None


# --- the texture environment -----------------------------------------------------------------------

ENV_CASES = [
    # (internal format, texel RGBA8, mode, expected (Cf = (64, 128, 255, 200), Cc = (10, 20, 30, 40)))
    (gl.GL_RGBA, (200, 100, 50, 128), gl.GL_MODULATE, lambda cf, ct, cc: (cf * ct)),
    (gl.GL_RGBA, (200, 100, 50, 128), gl.GL_REPLACE, lambda cf, ct, cc: ct),
    (gl.GL_RGB, (200, 100, 50, 255), gl.GL_REPLACE,
     lambda cf, ct, cc: np.r_[ct[:3], cf[3]]),
    (gl.GL_RGBA, (200, 100, 50, 128), gl.GL_DECAL,
     lambda cf, ct, cc: np.r_[ct[:3] * ct[3] + cf[:3] * (np.float32(1) - ct[3]), cf[3]]),
    (gl.GL_LUMINANCE, (200, 200, 200, 255), gl.GL_DECAL, lambda cf, ct, cc: cf),
    (gl.GL_RGB, (200, 100, 50, 255), gl.GL_BLEND,
     lambda cf, ct, cc: np.r_[cc[:3] * ct[:3] + cf[:3] * (np.float32(1) - ct[:3]), cf[3]]),
    (gl.GL_INTENSITY, (200, 200, 200, 200), gl.GL_BLEND,
     lambda cf, ct, cc: cc * ct + cf * (np.float32(1) - ct)),
    (gl.GL_ALPHA, (0, 0, 0, 128), gl.GL_MODULATE, lambda cf, ct, cc: np.r_[cf[:3], cf[3] * ct[3]]),
    (gl.GL_ALPHA, (0, 0, 0, 128), gl.GL_REPLACE, lambda cf, ct, cc: np.r_[cf[:3], ct[3]]),
    (gl.GL_RGBA, (200, 100, 50, 128), gl.GL_ADD,
     lambda cf, ct, cc: np.r_[np.minimum(cf[:3] + ct[:3], 1), cf[3] * ct[3]]),
    (gl.GL_INTENSITY, (200, 200, 200, 200), gl.GL_ADD,
     lambda cf, ct, cc: np.minimum(cf + ct, 1)),
    (gl.GL_LUMINANCE_ALPHA, (200, 200, 200, 128), gl.GL_MODULATE,
     lambda cf, ct, cc: cf * ct),
]


@pytest.mark.parametrize("internal, texel, mode, formula", ENV_CASES)
def test_texture_environment_table(tex, internal, texel, mode, formula):
    ctx, _ = tex
    fmt_data = bytes(texel)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    fmt_data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    cc = np.float32([10, 20, 30, 40]) * np.float32(1 / 255)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, cc)
    cf = np.float32([64, 128, 255, 200]) * np.float32(1 / 255)
    out = shade_points(ctx.state, [0.5], [0.5], tuple(cf))[None]
    ct = np.float32(texel) * np.float32(1 / 255)
    expected = to8(np.asarray(formula(cf, ct, np.float32(cc)), np.float32))
    assert to8(out[0, 0]).tolist() == expected.tolist()


def test_modulate_literal_values(tex):
    ctx, _ = tex
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes([200, 100, 50, 128]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    cf = np.float32([64, 128, 255, 200]) * np.float32(1 / 255)
    out = shade_points(ctx.state, [0.5], [0.5], tuple(cf))[None]
    # 64*200/255 = 50.196 -> 50; 128*100/255 = 50.196 -> 50; 50; 200*128/255 = 100.39 -> 100
    assert to8(out[0, 0]).tolist() == [50, 50, 50, 100]


def test_two_units_apply_in_order(tex):
    ctx, image = tex
    image([[200]])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    second = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, second)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 1, 1, 0, gl.GL_LUMINANCE,
                    gl.GL_UNSIGNED_BYTE, bytes([128]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    packed = pack_units(ctx.state)
    assert packed.units == [0, 1]
    c = points([0.5], [0.5])
    out = shade(ctx.state, np.stack([c, c]))[:, ::2]
    # unit 0 replaces with (200, 0, 0), unit 1 modulates by 128/255: 200*128/255 = 100.39 -> 100
    assert to8(out[0, 0, :3]).tolist() == [100, 0, 0]


def test_projector_divides_s_and_t_by_q(tex):
    ctx, image = tex
    image([[10, 200], [30, 40]])
    c = points([0.3], [0.3])
    c[..., :2] *= 4.0
    c[..., 3] = 4.0               # (1.2, 1.2, 0, 4) -> (0.3, 0.3): texel (0, 0)
    assert to8(shade(ctx.state, c)[0, 0, 0]) == 10
    c[..., 0] = 3.2               # (3.2, 1.2, 0, 4) -> (0.8, 0.3): texel (1, 0)
    assert to8(shade(ctx.state, c)[0, 0, 0]) == 200


@kernel
def _colour_sum(out):
    out[0], out[1], out[2] = K.add_secondary(np.float32(0.5), np.float32(0.25), np.float32(0.9),
                                             0.25, 0.5, 0.5)


def test_add_secondary_is_the_colour_sum():
    out = np.zeros(3, np.float32)
    _colour_sum(out)
    assert out.tolist() == [0.75, 0.75, np.float32(np.float32(0.9) + np.float32(0.5))]
