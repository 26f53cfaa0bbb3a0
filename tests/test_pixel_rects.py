"""Pixel rectangles go through the fragment operations: exact small cases, and the depth a
glDrawPixels / glCopyPixels of GL_DEPTH leaves, read back, against Mesa."""
import struct

import numpy as np

from tests import reference
from tests.scenes.pixel_rects import _ortho, _quad, _ramp


def _depth_scene(gl, glu, w, h):
    _ortho(gl, w, h)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    _quad(gl, 0, 0, w, h, 0.5, (0.5, 0.5, 0.5))
    gl.glRasterPos2f(2, 2)
    gl.glDrawPixels(28, 12, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, _ramp(28, 12))
    gl.glRasterPos2f(2, 14)
    gl.glCopyPixels(2, 2, 28, 6, gl.GL_DEPTH)


def _read_depth(gl, w, h):
    d = gl.glReadPixels(0, 0, w, h, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    return np.asarray(d, np.float64).reshape(h, w)


def test_drawn_and_copied_depth_reads_back_as_on_mesa(mesa):
    w, h = 32, 24
    GL, GLU, osmesa = mesa
    from OpenGL import arrays
    c = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((h, w, 4))
    try:
        assert osmesa.OSMesaMakeCurrent(c, buf, GL.GL_UNSIGNED_BYTE, w, h)
        _depth_scene(GL, GLU, w, h)
        ref = _read_depth(GL, w, h)
    finally:
        osmesa.OSMesaDestroyContext(c)
    import softgl
    from softgl import gl, glu
    softgl.Context(w, h)
    _depth_scene(gl, glu, w, h)
    out = _read_depth(gl, w, h)
    assert (ref < 0.5 - 1e-6).sum() > 100, "the reference kept none of the ramp"
    assert np.abs(out - ref).max() <= 1.0 / (1 << 24) * 2, np.abs(out - ref).max()


def test_a_depth_image_is_depth_tested_and_writes_the_raster_colour(ctx):
    from softgl import gl
    gl.glViewport(0, 0, 8, 6)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glClearDepth(0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glWindowPos2i(0, 0)
    gl.glDrawPixels(4, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                    struct.pack("4f", 0.2, 0.4, 0.6, 0.8))
    rgb = np.frombuffer(gl.glReadPixels(0, 0, 4, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert rgb.reshape(4, 3).tolist() == [[255, 0, 0], [255, 0, 0], [0, 0, 0], [0, 0, 0]]
    z = np.asarray(gl.glReadPixels(0, 0, 4, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)).reshape(-1)
    assert np.allclose(z, [0.2, 0.4, 0.5, 0.5], atol=1e-6)


def test_a_copied_depth_fails_the_depth_test_where_it_is_farther(ctx):
    from softgl import gl
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glClearDepth(0.25)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glWindowPos2i(4, 0)
    gl.glDrawPixels(4, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, struct.pack("24f", *[0.1] * 24))
    gl.glClearDepth(0.9)
    gl.glScissor(4, 0, 4, 6)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)                 # right half at 0.9, left at 0.25
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glWindowPos2i(0, 0)
    gl.glCopyPixels(4, 0, 4, 6, gl.GL_DEPTH)           # 0.9 over 0.25 under GL_LESS: fails
    z = np.asarray(gl.glReadPixels(0, 0, 8, 6, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)).reshape(6, 8)
    assert np.allclose(z[:, :4], 0.25, atol=1e-6) and np.allclose(z[:, 4:], 0.9, atol=1e-6)
