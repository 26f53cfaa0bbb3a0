"""Pixel rectangles through the fragment operations: glDrawPixels and glCopyPixels of depth and
colour under the depth test, as Mesa draws them (each fragment tested, the raster colour
written where a depth image passes)."""
import struct

from . import scene


def _ortho(gl, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)               # window depth = (1 - z) / 2 ... z = 1 - 2 d
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _quad(gl, x0, y0, x1, y1, depth, rgb):
    """A rectangle at window depth ``depth`` (under _ortho)."""
    z = 1.0 - 2.0 * depth
    gl.glColor3f(*rgb)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _ramp(w, h):
    """A w x h depth image ramping from 0 at the left to 1 at the right, as float32 bytes."""
    return b"".join(struct.pack(f"{w}f", *[x / (w - 1) for x in range(w)]) for _ in range(h))


@scene("pixel_rects_depth_ramp_under_less", 96, 64)
def depth_ramp_under_less(gl, glu, w, h):
    """A depth ramp drawn with glDrawPixels under GL_LESS over a rectangle at depth 0.5: the
    raster colour is written where the ramp is nearer; then a rectangle at depth 0.3 shows
    which depths the ramp left."""
    _ortho(gl, w, h)
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    _quad(gl, 0, 0, w, h, 0.5, (0.2, 0.6, 0.2))
    gl.glColor3f(0.9, 0.3, 0.1)                 # the raster colour
    gl.glRasterPos2f(8, 8)
    gl.glDrawPixels(80, 48, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, _ramp(80, 48))
    _quad(gl, 0, 20, w, 44, 0.3, (0.2, 0.3, 0.9))


@scene("pixel_rects_copy_depth_under_less", 96, 64)
def copy_depth_under_less(gl, glu, w, h):
    """glCopyPixels of GL_DEPTH under GL_LESS: far depth (0.9) copied over near depth (0.25)
    fails the test and leaves it; near over far passes and writes the raster colour."""
    _ortho(gl, w, h)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    _quad(gl, 0, 0, 48, h, 0.25, (0.8, 0.2, 0.2))
    _quad(gl, 48, 0, w, h, 0.9, (0.2, 0.2, 0.8))
    gl.glColor3f(1.0, 1.0, 0.2)
    gl.glRasterPos2f(4, 4)                      # far (right) over near (left): fails
    gl.glCopyPixels(52, 4, 40, 24, gl.GL_DEPTH)
    gl.glRasterPos2f(52, 36)                    # near (left) over far (right): passes
    gl.glCopyPixels(4, 36, 40, 24, gl.GL_DEPTH)
    # what the depth buffer holds now: a rectangle at 0.5 shows where it is farther
    _quad(gl, 0, 28, w, 34, 0.5, (0.3, 0.9, 0.3))


@scene("pixel_rects_rgba_behind_a_quad", 96, 64)
def rgba_behind_a_quad(gl, glu, w, h):
    """An RGBA image at the raster position's depth 0.6, drawn after a rectangle at depth 0.3:
    hidden where the rectangle is, blended where it is not."""
    _ortho(gl, w, h)
    gl.glClearColor(0.05, 0.05, 0.05, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _quad(gl, 30, 10, 70, 50, 0.3, (0.9, 0.9, 0.9))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    iw, ih = 64, 40
    rgba = bytes(v for y in range(ih) for x in range(iw)
                 for v in (x * 4 % 256, y * 6 % 256, 200, 64 + (x + y) % 192))
    gl.glRasterPos3f(12, 8, 1.0 - 2.0 * 0.6)
    gl.glDrawPixels(iw, ih, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba)
