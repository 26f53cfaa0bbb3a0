"""gluBuild2DMipmaps, gluBuild1DMipmaps and gluScaleImage against Mesa's GLU (SGI's libutil
mipmap.c) through PyOpenGL on OSMesa: every level read back with glGetTexImage must be the same
bytes.  The sizes are the cases shared/texture-rules.md 7 lists (power-of-two, 2:1, up- and
downscaled non-power-of-two, 1-high, luminance, 640x480)."""
import numpy as np
import pytest

import softgl
from softgl import gl as sgl
from softgl import glu as sglu
from softgl.glu.mipmap import halve_ubyte, nearest_power

CASES_2D = [(8, 4, "RGBA"), (5, 3, "RGB"), (6, 6, "RGBA"), (7, 5, "RGB"), (13, 10, "RGBA"),
            (100, 60, "RGB"), (3, 1, "RGBA"), (12, 12, "LUMINANCE"), (640, 480, "RGB")]
COMPONENTS = {"RGBA": 4, "RGB": 3, "LUMINANCE": 1}


def image(w, h, fmt, seed):
    """Random 8-bit pixels with rows padded to the default unpack alignment (4)."""
    n = COMPONENTS[fmt]
    stride = -(-w * n // 4) * 4
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, size=h * stride, dtype=np.uint8)


def levels(GL, target, fmt, count):
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    out = []
    for lv in range(count):
        data = GL.glGetTexImage(target, lv, fmt, GL.GL_UNSIGNED_BYTE)
        out.append(bytes(data))
    return out


def on_mesa(fn):
    GL, GLU, osmesa = softgl_mesa()
    from OpenGL import arrays
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((4, 4, 4))
    try:
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 4, 4)
        return fn(GL, GLU)
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def softgl_mesa():
    from tests import reference
    return reference.mesa()


def build_2d(GL, GLU, w, h, fmt, data):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    f = getattr(GL, f"GL_{fmt}")
    assert GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, COMPONENTS[fmt], w, h, f,
                                 GL.GL_UNSIGNED_BYTE, data) == 0
    count = max(nearest_power(w), nearest_power(h)).bit_length()
    sizes = [(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, lv, GL.GL_TEXTURE_WIDTH)),
              int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, lv, GL.GL_TEXTURE_HEIGHT)))
             for lv in range(count + 1)]
    return sizes, levels(GL, GL.GL_TEXTURE_2D, f, count)


@pytest.mark.parametrize("w, h, fmt", CASES_2D)
def test_build_2d_mipmaps_matches_mesa_glu(mesa, w, h, fmt):
    data = image(w, h, fmt, seed=w * 1000 + h)
    ref = on_mesa(lambda GL, GLU: build_2d(GL, GLU, w, h, fmt, data))
    softgl.Context(4, 4)
    out = build_2d(sgl, sglu, w, h, fmt, data)
    assert out[0] == ref[0]                                   # the sizes, level by level
    for lv, (a, b) in enumerate(zip(ref[1], out[1])):
        assert a == b, f"level {lv} of {w}x{h} {fmt} differs"


def build_1d(GL, GLU, w, data):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, tex)
    assert GLU.gluBuild1DMipmaps(GL.GL_TEXTURE_1D, 4, w, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                                 data) == 0
    return levels(GL, GL.GL_TEXTURE_1D, GL.GL_RGBA, nearest_power(w).bit_length())


@pytest.mark.parametrize("w", [8, 5, 7, 12, 100])
def test_build_1d_mipmaps_matches_mesa_glu(mesa, w):
    data = np.random.default_rng(w).integers(0, 256, size=w * 4, dtype=np.uint8)
    ref = on_mesa(lambda GL, GLU: build_1d(GL, GLU, w, data))
    softgl.Context(4, 4)
    assert build_1d(sgl, sglu, w, data) == ref


def scale(GL, GLU, win, hin, wout, hout, data):
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    out = np.zeros(wout * hout * 3, np.uint8)
    assert GLU.gluScaleImage(GL.GL_RGB, win, hin, GL.GL_UNSIGNED_BYTE, data, wout, hout,
                             GL.GL_UNSIGNED_BYTE, out) == 0
    return out.tobytes()


@pytest.mark.parametrize("win, hin, wout, hout", [(5, 3, 4, 4), (8, 8, 3, 5), (4, 4, 2, 2),
                                                  (7, 5, 16, 9)])
def test_scale_image_matches_mesa_glu(mesa, win, hin, wout, hout):
    data = image(win, hin, "RGB", seed=win + hin)
    ref = on_mesa(lambda GL, GLU: scale(GL, GLU, win, hin, wout, hout, data))
    softgl.Context(4, 4)
    assert scale(sgl, sglu, win, hin, wout, hout, data) == ref


def test_sizes_and_halving_rules():
    assert [nearest_power(v) for v in (1, 2, 3, 5, 6, 7, 11, 12, 640, 480)] == \
        [1, 2, 4, 4, 8, 8, 8, 16, 512, 512]
    img = np.array([[[1], [2]], [[4], [7]]], np.uint8)
    assert halve_ubyte(img).tolist() == [[[4]]]          # (1 + 2 + 4 + 7 + 2) / 4 = 4
    row = np.array([[[1], [2], [9], [10]]], np.uint8)
    assert halve_ubyte(row).reshape(-1).tolist() == [1, 9]   # (a + b) / 2 truncated


def test_errors_are_glu_codes(ctx):
    assert sglu.gluBuild2DMipmaps(sgl.GL_TEXTURE_2D, 3, 0, 4, sgl.GL_RGB, sgl.GL_UNSIGNED_BYTE,
                                  bytes(48)) == sglu.GLU_INVALID_VALUE
    assert sglu.gluBuild2DMipmaps(sgl.GL_TEXTURE_2D, 3, 4, 4, 0x1234, sgl.GL_UNSIGNED_BYTE,
                                  bytes(48)) == sglu.GLU_INVALID_ENUM
    with pytest.raises(ValueError, match="gluBuild2DMipmaps data"):
        sglu.gluBuild2DMipmaps(sgl.GL_TEXTURE_2D, 3, 4, 4, sgl.GL_RGB, sgl.GL_UNSIGNED_BYTE,
                               bytes(10))
