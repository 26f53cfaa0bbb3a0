"""glReadPixels returns what PyOpenGL returns, and image()/save() agree with it."""
import numpy as np
import pytest
from PIL import Image

import softgl
from softgl.gl import *


@pytest.fixture
def painted():
    ctx = softgl.Context(5, 3)
    glClearColor(0.5, 0.25, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 1, 1)                             # the bottom-left pixel: red
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    return ctx


def test_rgba_unsigned_byte_is_bytes_bottom_row_first(painted):
    data = glReadPixels(0, 0, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE)
    assert isinstance(data, bytes) and len(data) == 5 * 3 * 4
    assert data[:4] == bytes([255, 0, 0, 255])
    assert data[4:8] == bytes([128, 64, 255, 255])     # 0.5 -> 128, 0.25 -> 64 as Mesa rounds


def test_rgb_is_tightly_packed(painted):
    assert len(glReadPixels(0, 0, 5, 3, GL_RGB, GL_UNSIGNED_BYTE)) == 45


def test_float_reads_are_width_by_height_arrays(painted):
    a = glReadPixels(0, 0, 5, 3, GL_RGBA, GL_FLOAT)
    assert a.shape == (5, 3, 4) and a.dtype == np.float32
    np.testing.assert_allclose(a.reshape(-1, 4)[0], [1, 0, 0, 1])
    d = glReadPixels(0, 0, 5, 3, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert d.shape == (5, 3) and (d == 1.0).all()
    s = glReadPixels(0, 0, 5, 3, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)
    assert s == bytes(15)


def test_reads_outside_the_window_are_zero(painted):
    data = np.frombuffer(glReadPixels(-1, -1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(2, 2, 4)
    assert data[0].tolist() == [[0] * 4, [0] * 4] and data[1, 1].tolist() == [255, 0, 0, 255]


def test_image_is_top_row_first_and_save_writes_it(painted, tmp_path):
    img = painted.image()
    assert img.shape == (3, 5, 4) and img.dtype == np.uint8
    assert img[2, 0].tolist() == [255, 0, 0, 255]
    path = tmp_path / "out.png"
    painted.save(str(path))
    np.testing.assert_array_equal(np.asarray(Image.open(path)), img)


def test_bad_formats_are_errors(painted):
    with pytest.raises(softgl.GLError) as e:
        glReadPixels(0, 0, 1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE)
    assert e.value.err == GL_INVALID_ENUM
    with pytest.raises(softgl.GLError) as e:
        glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE)
    assert e.value.err == GL_INVALID_VALUE


def test_pyopengls_typed_read_pixels_return_what_pyopengl_returns():
    # PyOpenGL 3.1 on OSMesa, for a 5x3 window cleared to (1, 0.5, 0, 1), GL_RGB:
    # glReadPixelsf -> float32 (5, 3, 3), glReadPixelsub -> bytes, ui / us -> (5, 3, 3) arrays
    softgl.Context(5, 3)
    glClearColor(1, 0.5, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    f = glReadPixelsf(0, 0, 5, 3, GL_RGB)
    assert f.shape == (5, 3, 3) and f.dtype == np.float32
    np.testing.assert_allclose(f.reshape(-1)[:3], [1.0, 128 / 255, 0.0], rtol=1e-6)
    assert glReadPixelsub(0, 0, 5, 3, GL_RGB)[:6] == b"\xff\x80\x00\xff\x80\x00"
    ui = glReadPixelsui(0, 0, 5, 3, GL_RGB)
    assert ui.dtype == np.uint32 and ui.reshape(-1)[:3].tolist() == [4294967295, 2155905152, 0]
    us = glReadPixelsus(0, 0, 5, 3, GL_RGB)
    assert us.dtype == np.uint16 and us.reshape(-1)[:3].tolist() == [65535, 32896, 0]
