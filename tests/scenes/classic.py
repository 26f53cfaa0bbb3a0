"""Scenes of the classic calls beyond triangles: polygon modes, fog, user clip planes, line
stipple, display lists, glRect, the raster position with glBitmap and glDrawPixels."""
import math

from . import scene
from .core import _clear, perspective
from .lighting import sphere as _sphere


def _light(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))


@scene("polygon_modes_two_sided")
def polygon_modes_two_sided(gl, glu, w, h):
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    _light(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 1.0, 1.0))
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glTranslatef(-1.3, 0, -5)
    gl.glRotatef(70, 1, 0, 0)
    _sphere(gl, 1.0, 12, 8)                           # open at the back: the inside shows
    gl.glLoadIdentity()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(2)
    gl.glTranslatef(1.3, 0.4, -5)
    _sphere(gl, 0.9, 10, 6)
    gl.glLoadIdentity()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(2)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1, 1, 0)
    gl.glBegin(gl.GL_TRIANGLE_FAN)                   # crosses the near plane: clipped edges
    gl.glVertex3f(0.0, -1.2, -0.5)
    for i in range(6):
        gl.glVertex3f(-1.5 + 0.6 * i, -1.0 - 0.1 * i, -4.0)
    gl.glEnd()


@scene("fog_modes")
def fog_modes(gl, glu, w, h):
    _clear(gl, (0.5, 0.55, 0.6, 1))
    perspective(gl, glu, w, h, 50, 1, 40)
    _light(gl)
    gl.glEnable(gl.GL_FOG)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.55, 0.6, 1))
    for k, mode in enumerate((gl.GL_LINEAR, gl.GL_EXP, gl.GL_EXP2)):
        gl.glFogi(gl.GL_FOG_MODE, mode)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
        gl.glFogf(gl.GL_FOG_START, 2.0)
        gl.glFogf(gl.GL_FOG_END, 14.0)
        for d in range(4):
            gl.glLoadIdentity()
            gl.glTranslatef(-2.0 + 2.0 * k, 1.0 - 0.6 * d, -3.0 - 3.0 * d)
            _sphere(gl, 0.5, 12, 8)
    gl.glLoadIdentity()                              # flat-shaded lines and points fogged too
    gl.glDisable(gl.GL_LIGHTING)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_LINES)
    for i in range(6):
        gl.glColor3f(1, 0.2 * i, 0)
        gl.glVertex3f(-3, -1.8, -2 - 2 * i)
        gl.glVertex3f(3, -1.8, -2 - 2 * i)
    gl.glEnd()
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)
    for i in range(10):
        gl.glVertex3f(-2 + 0.4 * i, 1.8, -2 - 1.5 * i)
    gl.glEnd()


@scene("user_clip_planes")
def user_clip_planes(gl, glu, w, h):
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    _light(gl)
    gl.glTranslatef(0, 0, -5)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0.5, 0, 0.3))
    gl.glRotatef(40, 0, 1, 0)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (0, -1, 0.2, 0.6))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE3)
    _sphere(gl, 1.5, 20, 14)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_QUADS)                          # quads cut by a plane
    for i in range(4):
        gl.glColor3f(0.2 * i, 1, 0.5)
        x = -2 + i
        gl.glVertex3f(x, -2, 1)
        gl.glVertex3f(x + 0.8, -2, 1)
        gl.glColor3f(1, 0.2 * i, 0.5)
        gl.glVertex3f(x + 0.8, 2, 1)
        gl.glVertex3f(x, 2, 1)
    gl.glEnd()


@scene("line_stipple_patterns")
def line_stipple_patterns(gl, glu, w, h):
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for k, (factor, pattern, width) in enumerate(((1, 0x3333, 1), (2, 0x0F0F, 1),
                                                  (1, 0xFF00, 2), (4, 0x5555, 3))):
        gl.glLineStipple(factor, pattern)
        gl.glLineWidth(width)
        gl.glColor3f(1, 0.25 * k, 1 - 0.25 * k)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(9):
            gl.glVertex3f(-2.5 + 0.6 * i, 1.5 - 0.9 * k + 0.25 * math.sin(i), -5 - 0.3 * i)
        gl.glEnd()
    gl.glLineStipple(3, 0x1C47)
    gl.glLineWidth(1)
    gl.glBegin(gl.GL_LINE_LOOP)
    for i in range(7):
        a = 2 * math.pi * i / 7
        gl.glVertex3f(1.6 * math.cos(a), 1.2 * math.sin(a) - 0.4, -5)
    gl.glEnd()


@scene("display_lists_and_rects")
def display_lists_and_rects(gl, glu, w, h):
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    _light(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    base = gl.glGenLists(2)
    gl.glNewList(base, gl.GL_COMPILE)
    _sphere(gl, 0.45, 12, 8)
    gl.glEndList()
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_POLYGON_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
    gl.glPopAttrib()
    gl.glCallList(base)
    gl.glEndList()
    for i in range(4):
        gl.glLoadIdentity()
        gl.glTranslatef(-1.8 + 1.2 * i, 0.6 * (i % 2), -5)
        gl.glColor3f(0.25 * i, 1 - 0.25 * i, 0.5)
        gl.glCallList(base + (i % 2))
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.3, 0.3, 0.8)
    gl.glRecti(-3, -3, 3, -1)
    gl.glDeleteLists(base, 2)


@scene("bitmaps_and_pixels", 96, 64)
def bitmaps_and_pixels(gl, glu, w, h):
    _clear(gl)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.5, 0.5, 0.5)
    gl.glRectf(30, 10, 60, 50)                       # at depth 0.5: in front of half below
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(1, 1, 0)
    gl.glRasterPos3f(4.5, 40.25, 0.2)
    for i in range(4):
        gl.glBitmap(12, 10, 0.5, 1.0, 14.0, -3.0, bytes((17 * (r + 3 * c)) % 256
                                                         for r in range(10) for c in range(2)))
    rgba = bytes((x * 16) % 256 if c == 0 else (y * 32) % 256 if c == 1 else
                 128 if c == 2 else 255 for y in range(8) for x in range(16) for c in range(4))
    gl.glRasterPos3f(8.3, 4.6, -0.5)                  # behind the rectangle where they overlap
    gl.glPixelZoom(3.0, 2.0)
    gl.glDrawPixels(16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba)
    gl.glPixelZoom(1.0, 1.0)


@scene("polygon_stipple")
def polygon_stipple(gl, glu, w, h):
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    # a 32x32 pattern: diagonal stripes with a notch, rows from the bottom, MSB = x 0
    pattern = bytes(((0xF0F0F0F0 >> (y % 8) | (0x80000000 >> y)) >> (24 - 8 * b)) & 0xFF
                    for y in range(32) for b in range(4))
    gl.glPolygonStipple(pattern)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex3f(-2.5, -1.5, -6)
    gl.glVertex3f(-0.2, -1.5, -6)
    gl.glColor3f(0, 0.5, 1)
    gl.glVertex3f(-0.2, 1.5, -6)
    gl.glVertex3f(-2.5, 1.5, -6)
    gl.glEnd()
    gl.glTranslatef(1.3, 0, -5)
    gl.glRotatef(30, 1, 1, 0)
    _light(gl)
    _sphere(gl, 0.9, 16, 10)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glLoadIdentity()
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_LINES)                        # lines are not polygon-stippled
    gl.glVertex3f(-2.5, -1.8, -6)
    gl.glVertex3f(2.5, -1.8, -6)
    gl.glEnd()


@scene("logic_ops_blend_equations_copy_pixels")
def logic_ops_blend_equations_copy_pixels(gl, glu, w, h):
    import numpy as np
    _clear(gl, (0.2, 0.4, 0.6, 1.0))
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    # interleaved colour + vertex arrays: a fan of coloured triangles
    verts = []
    for i in range(8):
        a = 2 * math.pi * i / 7
        verts += [1.0 - i / 8, 0.3 + i / 12, i / 8, 40 + 30 * math.cos(a), 60 + 30 * math.sin(a), 0]
    data = np.array([[0.9, 0.9, 0.9, 40, 60, 0]] + [verts[k:k + 6] for k in range(0, 48, 6)],
                    np.float32)
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, data)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, len(data))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)                 # XOR rubber band, as drawing programs do
    for k, op in enumerate((gl.GL_XOR, gl.GL_INVERT, gl.GL_AND_REVERSE, gl.GL_OR)):
        gl.glLogicOp(op)
        gl.glColor3f(1.0, 0.5 + 0.1 * k, 0.25)
        gl.glRectf(10 + 20 * k, 20 + 10 * k, 60 + 20 * k, 50 + 10 * k)
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    for k, eq in enumerate((gl.GL_FUNC_SUBTRACT, gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MIN,
                            gl.GL_MAX)):
        gl.glBlendEquation(eq)
        gl.glColor4f(0.3 + 0.15 * k, 0.6, 0.2, 1.0)
        gl.glRectf(100 + 14 * k, 10, 112 + 14 * k, 100)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glDisable(gl.GL_BLEND)
    gl.glRasterPos2f(100.3, 104.0)                    # a copy of the fan, twice as wide
    gl.glPixelZoom(2.0, 1.0)
    gl.glCopyPixels(8, 28, 28, 14, gl.GL_COLOR)
    gl.glPixelZoom(1.0, 1.0)
