"""The raster position, glBitmap and glDrawPixels on tiny buffers, against exact arrays."""
import numpy as np
import pytest

import softgl
from softgl.gl import *


def pixel_space(w, h):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, w, 0, h, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def red(ctx):
    """The red channel, bottom row first (GL's window order), as 0/1."""
    return (ctx.framebuffer.color[..., 0] > 0).astype(int)


def test_raster_position_transforms_and_validates():
    softgl.Context(8, 6)
    pixel_space(8, 6)
    glRasterPos2f(2.25, 3.5)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_POSITION), [2.25, 3.5, 0.5, 1])
    assert glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)
    glRasterPos2f(20, 3)                                   # outside the view volume
    assert not glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)
    glWindowPos2f(30, 40)                                  # window coordinates: always valid
    assert glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2], [30, 40])


def test_raster_colour_is_the_lit_colour_at_glrasterpos():
    softgl.Context(4, 4)
    glColor3f(0, 0, 1)
    glRasterPos2f(0, 0)
    glColor3f(1, 0, 0)                                     # later colours do not matter
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0, 0, 1, 1])
    glEnable(GL_LIGHTING)
    glRasterPos2f(0, 0)                                    # lit: 0.2 * 0.2 global ambient
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0.04, 0.04, 0.04, 1],
                               atol=1e-6)


def test_raster_texture_coordinates_are_taken_through_the_texture_matrix():
    import warnings
    softgl.Context(4, 4)
    glTexCoord4f(0.25, 0.5, 0, 1)
    glRasterPos2f(0, 0)
    glTexCoord2f(0.75, 0.75)                               # later coordinates do not matter
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS), [0.25, 0.5, 0, 1])
    glMatrixMode(GL_TEXTURE)
    glScalef(2, 4, 1)
    glRasterPos2f(0, 0)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS), [1.5, 3, 0, 1])
    glTexCoord4f(float("nan"), float("inf"), 1e30, 1)     # hostile: no NumPy warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        glRasterPos2f(0, 0)
    assert np.isnan(glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS)[0])


def test_bitmap_bits_msb_first_rows_bottom_up_and_the_move():
    ctx = softgl.Context(8, 5)
    pixel_space(8, 5)
    glColor3f(1, 0, 0)
    glRasterPos2f(1.7, 1.2)                                # floor(1.7 - 1) = 0, floor(1.2) = 1
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glBitmap(6, 3, 1.0, 0.0, 2.5, 1.0, bytes([0b10000100, 0b01001000, 0b00110000]))
    expected = np.zeros((5, 8), int)
    expected[1, [0, 5]] = 1                                # first byte: the bottom row
    expected[2, [1, 4]] = 1
    expected[3, [2, 3]] = 1
    np.testing.assert_array_equal(red(ctx), expected)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2], [4.2, 2.2])


def test_bitmap_rows_honour_the_unpack_alignment():
    ctx = softgl.Context(4, 2)
    pixel_space(4, 2)
    glRasterPos2f(0, 0)
    glBitmap(2, 2, 0, 0, 0, 0, bytes([0b10000000, 0, 0, 0, 0b01000000]))   # rows of 4 bytes
    np.testing.assert_array_equal(red(ctx) | (ctx.framebuffer.color[..., 1] > 0),
                                  [[1, 0, 0, 0], [0, 1, 0, 0]])


def test_invalid_raster_position_draws_nothing_and_does_not_move():
    ctx = softgl.Context(4, 4)
    pixel_space(4, 4)
    glRasterPos2f(-5, 1)
    glBitmap(8, 1, 0, 0, 3, 0, bytes([0xFF]))
    assert not ctx.image().any()
    assert not glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)


def test_draw_pixels_rgb_and_luminance_exact():
    ctx = softgl.Context(5, 3)
    pixel_space(5, 3)
    glRasterPos2f(1, 1)
    rgb = np.array([[[10, 20, 30], [40, 50, 60]], [[70, 80, 90], [100, 110, 120]]], np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb.tobytes())
    fb = ctx.framebuffer.color
    np.testing.assert_array_equal(fb[1:3, 1:3, :3], rgb)   # first row is the bottom one
    assert (fb[1:3, 1:3, 3] == 255).all()
    glRasterPos2f(4, 0)
    glDrawPixels(1, 1, GL_LUMINANCE, GL_FLOAT, np.array([0.5], np.float32))
    np.testing.assert_array_equal(fb[0, 4], [128, 128, 128, 255])


def test_draw_pixels_zoom_and_depth_test():
    ctx = softgl.Context(6, 4)
    pixel_space(6, 4)
    glEnable(GL_DEPTH_TEST)
    glClear(GL_DEPTH_BUFFER_BIT)
    glPixelZoom(2, 2)
    glRasterPos3f(0, 0, 0.5)                               # window depth 0.25
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes([255, 0, 0, 255, 0, 255, 0, 255]))
    fb = ctx.framebuffer.color
    assert (fb[0:2, 0:2, 0] == 255).all() and (fb[0:2, 2:4, 1] == 255).all()
    assert not fb[2:, :].any() and not fb[:, 4:].any()
    glPixelZoom(1, 1)
    glRasterPos3f(0, 0, -0.9)                              # window depth 0.95: hidden
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes([0, 0, 255, 255]))
    assert fb[0, 0, 2] == 0


@pytest.mark.parametrize("call, error", [
    (lambda: glBitmap(-1, 1, 0, 0, 0, 0, b"\0"), GL_INVALID_VALUE),
    (lambda: glDrawPixels(1, 1, GL_RGB, 0x1234, b"\0" * 12),
     GL_INVALID_ENUM),
    (lambda: glDrawPixels(-1, 1, GL_RGB, GL_UNSIGNED_BYTE, b""), GL_INVALID_VALUE),
    (lambda: glPixelStorei(GL_UNPACK_ALIGNMENT, 3), GL_INVALID_VALUE),
    (lambda: glPixelStorei(0x1234, 1), GL_INVALID_ENUM),
])
def test_misuse(call, error):
    softgl.Context(2, 2)
    softgl.ERROR_CHECKING = False
    try:
        call()
        assert glGetError() == error
    finally:
        softgl.ERROR_CHECKING = True


def test_short_pixel_data_is_a_clear_error():
    softgl.Context(2, 2)
    glRasterPos2f(0, 0)
    with pytest.raises(ValueError, match="need"):
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, b"\0" * 10)
