"""Scenes of the core pipeline: projections, matrices, primitive modes, clipping, culling,
depth, polygon offset, stencil, blending, points, lines, client arrays, scissor and masks."""
import math

import numpy as np

from . import scene


def _clear(gl, color=(0.1, 0.1, 0.15, 1.0)):
    gl.glClearColor(*color)
    gl.glClearDepth(1.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def perspective(gl, glu, w, h, fovy, near, far):
    """Full-window viewport, depth test on, gluPerspective, identity modelview."""
    gl.glViewport(0, 0, w, h)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, w / h, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _ortho2d(gl, glu, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(0, w, 0, h)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _cube(gl, s=1.0):
    """A unit cube of quads, each vertex coloured by its position."""
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    corners = [((i >> 2) & 1, (i >> 1) & 1, i & 1) for i in range(8)]
    gl.glBegin(gl.GL_QUADS)
    for f in faces:
        for i in f:
            x, y, z = corners[i]
            gl.glColor3f(0.2 + 0.8 * x, 0.2 + 0.8 * y, 0.2 + 0.8 * z)
            gl.glVertex3f((x - 0.5) * s, (y - 0.5) * s, (z - 0.5) * s)
    gl.glEnd()


@scene("perspective_cubes")
def perspective_cubes(gl, glu, w, h):
    perspective(gl, glu, w, h, 50, 0.5, 30)
    glu.gluLookAt(2.5, 2.0, 4.0, 0, 0, 0, 0, 1, 0)
    _clear(gl)
    for i, (x, z, a) in enumerate([(0, 0, 20), (-1.6, -1.5, 50), (1.5, -2.5, 75), (0.4, 1.6, 10)]):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, z)
        gl.glRotatef(a, 0.3, 1, 0.2)
        _cube(gl, 1.0 + 0.2 * i)
        gl.glPopMatrix()


@scene("asymmetric_frustum")
def asymmetric_frustum(gl, glu, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.3, 0.7, -0.25, 0.45, 1.0, 12.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslated(-0.5, -0.3, -5.0)
    _clear(gl)
    # a triangle fan disc and a strip ribbon
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1, 1, 1)
    gl.glVertex3f(0, 0, 0)
    for k in range(13):
        a = 2 * math.pi * k / 12
        gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.3)
        gl.glVertex3f(1.5 * math.cos(a), 1.5 * math.sin(a), 0.3 * math.sin(3 * a))
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(16):
        x = -3 + k * 0.45
        gl.glColor3f(k / 15, 0.2, 1 - k / 15)
        gl.glVertex3f(x, -1.2 + 0.4 * (k % 2), -1.0 - 0.2 * k)
    gl.glEnd()


@scene("ortho_all_modes", 200, 150)
def ortho_all_modes(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    modes = [gl.GL_POINTS, gl.GL_LINES, gl.GL_LINE_STRIP, gl.GL_LINE_LOOP, gl.GL_TRIANGLES,
             gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS, gl.GL_QUAD_STRIP, gl.GL_POLYGON]
    gl.glPointSize(3)
    for i, mode in enumerate(modes):
        cx, cy = 20 + (i % 5) * 40, 40 + (i // 5) * 70
        gl.glBegin(mode)
        n = 8
        for k in range(n):
            a = 2 * math.pi * k / n + 0.3
            if mode in (gl.GL_TRIANGLE_STRIP, gl.GL_QUAD_STRIP):
                x, y = cx - 14 + 28 * (k // 2) / 3, cy - 12 + 24 * (k % 2)
            elif mode in (gl.GL_POLYGON, gl.GL_TRIANGLE_FAN, gl.GL_LINE_LOOP):
                x, y = cx + 16 * math.cos(a), cy + 16 * math.sin(a)
            else:
                x, y = cx + 16 * math.cos(a * 1.7 + k), cy + 18 * math.sin(a * 2.3)
            gl.glColor3f(0.3 + 0.7 * (k % 3 == 0), 0.3 + 0.7 * (k % 3 == 1), 0.3 + 0.7 * (k % 3 == 2))
            gl.glVertex2f(x + 0.37, y + 0.21)
        gl.glEnd()


@scene("push_pop_hierarchy")
def push_pop_hierarchy(gl, glu, w, h):
    perspective(gl, glu, w, h, 60, 1, 50)
    gl.glTranslatef(0, 0, -9)
    gl.glRotatef(25, 1, 0, 0)
    _clear(gl)
    _cube(gl, 1.4)                                   # the sun
    for i in range(3):
        gl.glPushMatrix()
        gl.glRotatef(40 + 110 * i, 0, 1, 0)
        gl.glTranslatef(2.2 + i * 0.9, 0, 0)
        gl.glPushMatrix()
        gl.glScalef(0.6, 0.6, 0.6)
        gl.glRotated(30 * i, 1, 1, 0)
        _cube(gl)
        gl.glPopMatrix()
        for j in range(2):                           # moons
            gl.glPushMatrix()
            gl.glRotatef(90 * j + 20, 0, 0, 1)
            gl.glTranslatef(0.8, 0, 0)
            gl.glScalef(0.25, 0.25, 0.25)
            _cube(gl)
            gl.glPopMatrix()
        gl.glPopMatrix()
    # the projection stack too
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 1, 0)
    gl.glVertex2f(-0.95, -0.95)
    gl.glVertex2f(-0.6, -0.95)
    gl.glVertex2f(-0.95, -0.6)
    gl.glEnd()
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)


@scene("clip_large_geometry")
def clip_large_geometry(gl, glu, w, h):
    perspective(gl, glu, w, h, 70, 1.0, 8.0)
    _clear(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    # a floor running from behind the eye far past the far plane (crosses near, far, w = 0)
    gl.glColor3f(1, 0, 0); gl.glVertex3f(-40, -1.5, 20)
    gl.glColor3f(0, 1, 0); gl.glVertex3f(40, -1.5, 20)
    gl.glColor3f(0, 0, 1); gl.glVertex3f(0, -1.5, -60)
    # a wall crossing the side planes
    gl.glColor3f(1, 1, 0); gl.glVertex3f(-30, -5, -5)
    gl.glColor3f(0, 1, 1); gl.glVertex3f(30, -3, -4)
    gl.glColor3f(1, 0, 1); gl.glVertex3f(0, 25, -6)
    # a triangle cut by the near plane only
    gl.glColor3f(1, 1, 1); gl.glVertex3f(-0.5, 0.2, -0.2)
    gl.glColor3f(0.2, 0.5, 1); gl.glVertex3f(0.8, 0.4, -3.0)
    gl.glColor3f(1, 0.5, 0.2); gl.glVertex3f(-0.3, 0.9, -2.5)
    gl.glEnd()
    # a quad beyond the far plane (invisible) and one partly beyond it
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 1, 1)
    for z in (-9.0,):
        gl.glVertex3f(-1, -1, z); gl.glVertex3f(1, -1, z); gl.glVertex3f(1, 1, z); gl.glVertex3f(-1, 1, z)
    gl.glColor3f(0.6, 0.9, 0.3)
    gl.glVertex3f(1.0, 0.5, -4); gl.glVertex3f(3.0, 0.5, -12); gl.glVertex3f(3.0, 2.0, -12); gl.glVertex3f(1.0, 2.0, -4)
    gl.glEnd()


def _tri_pair(gl, x, y, s):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.3, 0.3)                        # counter-clockwise
    gl.glVertex2f(x, y); gl.glVertex2f(x + s, y); gl.glVertex2f(x, y + s)
    gl.glColor3f(0.3, 0.3, 1)                        # clockwise
    gl.glVertex2f(x + s + 2, y + s); gl.glVertex2f(x + s + 2, y + 2); gl.glVertex2f(x + 2, y + s)
    gl.glEnd()


@scene("culling_front_faces")
def culling_front_faces(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    gl.glEnable(gl.GL_CULL_FACE)
    configs = [(gl.GL_CCW, gl.GL_BACK), (gl.GL_CCW, gl.GL_FRONT), (gl.GL_CW, gl.GL_BACK),
               (gl.GL_CW, gl.GL_FRONT), (gl.GL_CCW, gl.GL_FRONT_AND_BACK)]
    for i, (ff, cf) in enumerate(configs):
        gl.glFrontFace(ff)
        gl.glCullFace(cf)
        _tri_pair(gl, 4 + 31 * i, 10, 26)
    gl.glDisable(gl.GL_CULL_FACE)
    _tri_pair(gl, 4, 70, 40)
    # culling also applies to strips and quads
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glFrontFace(gl.GL_CCW)
    gl.glCullFace(gl.GL_BACK)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(8):
        gl.glColor3f(0.2, 0.9 * (k % 2), 0.6)
        gl.glVertex2f(80 + 10 * k, 60 + 30 * (k % 2) + (k % 3) * 8)
    gl.glEnd()


@scene("depth_funcs_and_mask")
def depth_funcs_and_mask(gl, glu, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _clear(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    funcs = [gl.GL_LESS, gl.GL_LEQUAL, gl.GL_GREATER, gl.GL_GEQUAL, gl.GL_EQUAL, gl.GL_NOTEQUAL,
             gl.GL_ALWAYS, gl.GL_NEVER]
    for i, f in enumerate(funcs):
        x0 = 4 + (i % 4) * 39
        y0 = 6 + (i // 4) * 58
        # a sloped base quad writes depth
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.3, 0.3, 0.8)
        gl.glVertex3f(x0, y0, -5); gl.glVertex3f(x0 + 34, y0, 5)
        gl.glVertex3f(x0 + 34, y0 + 50, 5); gl.glVertex3f(x0, y0 + 50, -5)
        gl.glEnd()
        gl.glDepthFunc(f)
        gl.glBegin(gl.GL_TRIANGLES)                  # a flat triangle tested against it
        gl.glColor3f(1, 0.8, 0.2)
        gl.glVertex3f(x0 + 2, y0 + 4, 0); gl.glVertex3f(x0 + 32, y0 + 10, 0)
        gl.glVertex3f(x0 + 17, y0 + 46, 0)
        gl.glEnd()
    # depth mask off: a quad drawn without writing depth, then one behind it must show through
    gl.glDepthFunc(gl.GL_LESS)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.9, 0.2, 0.2)
    gl.glVertex3f(60, 50, -9); gl.glVertex3f(100, 50, -9); gl.glVertex3f(100, 70, -9); gl.glVertex3f(60, 70, -9)
    gl.glEnd()
    gl.glDepthMask(gl.GL_TRUE)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.2, 0.9, 0.2)
    gl.glVertex3f(70, 55, -8); gl.glVertex3f(110, 55, -8); gl.glVertex3f(110, 65, -8); gl.glVertex3f(70, 65, -8)
    gl.glEnd()


@scene("polygon_offset_coplanar")
def polygon_offset_coplanar(gl, glu, w, h):
    perspective(gl, glu, w, h, 45, 1, 20)
    glu.gluLookAt(0, 3, 5, 0, 0, 0, 0, 1, 0)
    _clear(gl)

    def quad(x0, z0, x1, z1, c):
        gl.glColor3f(*c)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex3f(x0, 0, z0); gl.glVertex3f(x1, 0, z0); gl.glVertex3f(x1, 0, z1); gl.glVertex3f(x0, 0, z1)
        gl.glEnd()
    quad(-3, -3, 3, 3, (0.4, 0.4, 0.4))              # the ground
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(-1.0, -1.0)                   # decals pulled towards the eye
    quad(-1.5, -1.0, 0.0, 1.0, (0.9, 0.2, 0.2))
    gl.glPolygonOffset(-2.0, -2.0)
    quad(-0.8, -0.5, 1.2, 0.4, (0.2, 0.9, 0.2))
    gl.glPolygonOffset(1.0, 1.0)                     # pushed away: hidden by the ground
    quad(0.5, 0.5, 2.5, 2.5, (0.2, 0.2, 0.9))
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    # a wall seen at a grazing angle with a decal
    gl.glPushMatrix()
    gl.glTranslatef(0, 0, -1.5)
    gl.glRotatef(80, 1, 0, 0)
    quad(-2, -0.5, 2, 0.5, (0.7, 0.6, 0.2))
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(-1.0, -1.0)
    quad(-1, -0.3, 1, 0.3, (0.2, 0.6, 0.9))
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPopMatrix()


@scene("stencil_ops")
def stencil_ops(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    # write 1 inside a disc, without colour
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glBegin(gl.GL_POLYGON)
    for k in range(24):
        a = 2 * math.pi * k / 24
        gl.glVertex2f(80 + 45 * math.cos(a), 60 + 45 * math.sin(a))
    gl.glEnd()
    # increment where two bars cross it
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(20, 50); gl.glVertex2f(140, 50); gl.glVertex2f(140, 70); gl.glVertex2f(20, 70)
    gl.glVertex2f(70, 5); gl.glVertex2f(90, 5); gl.glVertex2f(90, 115); gl.glVertex2f(70, 115)
    gl.glEnd()
    # invert a corner with a write mask
    gl.glStencilMask(0x0F)
    gl.glStencilOp(gl.GL_INVERT, gl.GL_INVERT, gl.GL_INVERT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(100, 80); gl.glVertex2f(158, 80); gl.glVertex2f(158, 118)
    gl.glEnd()
    gl.glStencilMask(0xFF)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    # show each stencil value in its own colour
    for value, color, func in [(1, (0.9, 0.3, 0.2), gl.GL_EQUAL), (2, (0.2, 0.9, 0.3), gl.GL_EQUAL),
                               (3, (1, 1, 1), gl.GL_LEQUAL), (0x0E, (0.3, 0.3, 1), gl.GL_EQUAL),
                               (0x0F, (1, 0, 1), gl.GL_EQUAL)]:
        gl.glStencilFunc(func, value, 0xFF)
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex2f(0, 0); gl.glVertex2f(w, 0); gl.glVertex2f(w, h); gl.glVertex2f(0, h)
        gl.glEnd()
    gl.glDisable(gl.GL_STENCIL_TEST)


@scene("blend_funcs")
def blend_funcs(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl, (0.2, 0.3, 0.4, 0.5))
    gl.glEnable(gl.GL_BLEND)
    pairs = [(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA), (gl.GL_ONE, gl.GL_ONE),
             (gl.GL_DST_COLOR, gl.GL_ZERO), (gl.GL_ONE_MINUS_DST_COLOR, gl.GL_ONE),
             (gl.GL_SRC_ALPHA, gl.GL_ONE), (gl.GL_ZERO, gl.GL_SRC_COLOR),
             (gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE), (gl.GL_DST_ALPHA, gl.GL_ONE_MINUS_DST_ALPHA),
             (gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_SRC_ALPHA), (gl.GL_ONE, gl.GL_ONE_MINUS_SRC_COLOR)]
    for i, (s, d) in enumerate(pairs):
        x0, y0 = 4 + (i % 5) * 31, 8 + (i // 5) * 56
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ZERO)
        gl.glBegin(gl.GL_QUADS)                      # an opaque base with a gradient
        gl.glColor4f(0.9, 0.5, 0.1, 0.8); gl.glVertex2f(x0, y0)
        gl.glColor4f(0.1, 0.6, 0.9, 0.3); gl.glVertex2f(x0 + 20, y0)
        gl.glColor4f(0.1, 0.6, 0.9, 0.3); gl.glVertex2f(x0 + 20, y0 + 30)
        gl.glColor4f(0.9, 0.5, 0.1, 0.8); gl.glVertex2f(x0, y0 + 30)
        gl.glEnd()
        gl.glBlendFunc(s, d)
        for k in range(2):                           # two overlapping translucent triangles
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor4f(0.2 + 0.6 * k, 0.8, 0.3, 0.6 - 0.3 * k)
            gl.glVertex2f(x0 + 6 + 4 * k, y0 + 10)
            gl.glVertex2f(x0 + 28, y0 + 16 + 10 * k)
            gl.glColor4f(0.9, 0.1, 0.6, 0.4)
            gl.glVertex2f(x0 + 12, y0 + 48)
            gl.glEnd()
    gl.glDisable(gl.GL_BLEND)


@scene("points_sizes")
def points_sizes(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    rng = np.random.default_rng(7)
    for size in (1, 2, 3, 4, 5, 7.5, 10):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for _ in range(12):
            x, y = rng.uniform(-4, w + 4), rng.uniform(-4, h + 4)
            gl.glColor3f(*rng.uniform(0.2, 1, 3))
            gl.glVertex2f(x, y)
        gl.glEnd()
    # points in perspective with depth
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(60, w / h, 0.5, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPointSize(4)
    gl.glBegin(gl.GL_POINTS)
    for k in range(40):
        gl.glColor3f(k / 40, 1 - k / 40, 0.5)
        gl.glVertex3f(math.cos(k * 0.7) * 2, math.sin(k * 0.5) * 1.5, -1 - k * 0.2)
    gl.glEnd()


@scene("lines_widths")
def lines_widths(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    rng = np.random.default_rng(3)
    for width in (1, 2, 3, 5):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for _ in range(6):
            gl.glColor3f(*rng.uniform(0.2, 1, 3))
            gl.glVertex2f(*rng.uniform(-10, 170, 2))
            gl.glColor3f(*rng.uniform(0.2, 1, 3))
            gl.glVertex2f(*rng.uniform(-10, 130, 2))
        gl.glEnd()
    gl.glLineWidth(1)
    gl.glBegin(gl.GL_LINE_STRIP)
    for k in range(30):
        gl.glColor3f(1, k / 30, 0.2)
        gl.glVertex2f(5 + k * 5, 60 + 40 * math.sin(k * 0.4))
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_LINE_LOOP)
    for k in range(7):
        gl.glColor3f(k / 7, 0.5, 1 - k / 7)
        a = 2 * math.pi * k / 7
        gl.glVertex2f(120 + 30 * math.cos(a), 80 + 30 * math.sin(a))
    gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)
    # lines in perspective, clipped by the near plane
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(60, w / h, 0.5, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_LINES)
    for k in range(10):
        gl.glColor3f(0.2, 1, 0.5)
        gl.glVertex3f(-1 + 0.2 * k, -0.8, 2.0)
        gl.glColor3f(1, 0.2, 0.5)
        gl.glVertex3f(-0.5 + 0.1 * k, 0.3, -6.0)
    gl.glEnd()


@scene("client_arrays")
def client_arrays(gl, glu, w, h):
    perspective(gl, glu, w, h, 50, 0.5, 20)
    glu.gluLookAt(0, 1.5, 4, 0, 0, 0, 0, 1, 0)
    _clear(gl)
    # a height-field grid: float32 positions, ubyte colours
    n = 12
    u, v = np.meshgrid(np.linspace(-2, 2, n), np.linspace(-2, 2, n))
    pos = np.stack([u, 0.3 * np.sin(2 * u) * np.cos(2 * v), v], -1).reshape(-1, 3).astype(np.float32)
    col = (np.stack([(u + 2) / 4, (v + 2) / 4, 0.5 + 0 * u, 1 + 0 * u], -1).reshape(-1, 4) * 255).astype(np.uint8)
    quads = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            quads += [a, a + 1, a + n + 1, a + n]
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, col)
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, np.array(quads, np.uint16))
    # interleaved doubles with a stride: x y z r g b
    inter = np.array([[-1.8, 0.6, 0.5, 1, 0, 0], [-0.8, 0.6, 0.5, 0, 1, 0], [-1.3, 1.4, 0.5, 0, 0, 1],
                      [0.8, 0.6, 0.8, 1, 1, 0], [1.8, 0.6, 0.8, 0, 1, 1], [1.3, 1.4, 0.8, 1, 0, 1]],
                     np.float64)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 48, inter)
    gl.glColorPointer(3, gl.GL_DOUBLE, 48, inter[:, 3:].copy() if False else inter.reshape(-1)[3:])
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    # 8- and 32-bit indices, and glArrayElement
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(1, 1, 1)
    fan = np.array([[0, 1.0, -1.0], [-0.4, 1.6, -1.0], [0.4, 1.6, -1.0], [0.6, 1.0, -1.0]], np.float32)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, fan)
    gl.glDrawElements(gl.GL_LINE_LOOP, 4, gl.GL_UNSIGNED_BYTE, np.array([0, 1, 2, 3], np.uint8))
    gl.glDrawElements(gl.GL_POINTS, 4, gl.GL_UNSIGNED_INT, np.array([0, 1, 2, 3], np.uint32))
    gl.glColor3f(0.9, 0.5, 0.2)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 2, 3):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene("flat_provoking_vertex")
def flat_provoking_vertex(gl, glu, w, h):
    _ortho2d(gl, glu, w, h)
    _clear(gl)
    gl.glShadeModel(gl.GL_FLAT)
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.5, 0.5)]
    modes = [gl.GL_TRIANGLES, gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS,
             gl.GL_QUAD_STRIP, gl.GL_POLYGON]
    for i, mode in enumerate(modes):
        x0, y0 = 5 + (i % 3) * 52, 8 + (i // 3) * 58
        gl.glBegin(mode)
        for k in range(8):
            gl.glColor3f(*colors[k])
            if mode == gl.GL_TRIANGLE_FAN or mode == gl.GL_POLYGON:
                a = 2 * math.pi * k / 8
                gl.glVertex2f(x0 + 24 + 22 * math.cos(a), y0 + 24 + 22 * math.sin(a))
            elif mode in (gl.GL_TRIANGLE_STRIP, gl.GL_QUAD_STRIP):
                gl.glVertex2f(x0 + 15 * (k // 2), y0 + 45 * (k % 2))
            elif mode == gl.GL_QUADS:
                q, c = divmod(k, 4)
                gl.glVertex2f(x0 + 24 * q + [0, 22, 22, 0][c], y0 + [0, 0, 45, 45][c])
            else:
                t, c = divmod(k, 3)
                gl.glVertex2f(x0 + 20 * t + [0, 18, 9][c], y0 + 10 * t + [0, 0, 35][c])
        gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)


@scene("scissor_masks_viewports")
def scissor_masks_viewports(gl, glu, w, h):
    _clear(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for i in range(4):
        vx, vy = (i % 2) * (w // 2), (i // 2) * (h // 2)
        gl.glViewport(vx + 3, vy + 2, w // 2 - 6, h // 2 - 4)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50, (w / 2) / (h / 2), 0.5, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(1.5, 1.5, 2.5, 0, 0, 0, 0, 1, 0)
        if i == 1:
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(vx + 20, vy + 10, 30, 35)
        if i == 2:
            gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
        if i == 3:
            gl.glDepthRange(0.2, 0.6)
        gl.glRotatef(30 * i, 0, 1, 0)
        _cube(gl, 1.6)                               # larger than the viewport: clipped at its edges
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
        gl.glDepthRange(0, 1)
    # a scissored clear
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(70, 50, 20, 20)
    gl.glClearColor(1, 1, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)


@scene("smooth_sphere_perspective")
def smooth_sphere_perspective(gl, glu, w, h):
    perspective(gl, glu, w, h, 40, 1, 10)
    glu.gluLookAt(0, 0.5, 3.5, 0, 0, 0, 0, 1, 0)
    _clear(gl)
    slices, stacks = 24, 12
    for j in range(stacks):
        t0, t1 = math.pi * j / stacks, math.pi * (j + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()
    # a long checkered floor: perspective-correct colour interpolation shows in its gradients
    gl.glBegin(gl.GL_QUADS)
    for k in range(6):
        z0, z1 = 1.5 - k * 1.5, -k * 1.5
        gl.glColor3f(1, k % 2, 0); gl.glVertex3f(-2, -1.2, z0)
        gl.glColor3f(0, k % 2, 1); gl.glVertex3f(2, -1.2, z0)
        gl.glColor3f(0, 1, k % 2); gl.glVertex3f(2, -1.2, z1)
        gl.glColor3f(1, 1, 1); gl.glVertex3f(-2, -1.2, z1)
    gl.glEnd()


def _lecture_per_fragment(gl):
    """The lecture's per-fragment hook: GL_PHONG_WIN on softgl; on Mesa the tests' Phong
    program, with the texture multiplied in while GL_TEXTURE_2D is on (the textured ground)."""
    from tests.reference import _is_softgl, per_fragment, use_program
    from tests.scenes.texture import TEXTURED_PHONG_FRAGMENT, TEXTURED_PHONG_VERTEX
    if not _is_softgl(gl):
        gl.glUseProgram(0)
        if gl.glIsEnabled(gl.GL_TEXTURE_2D):
            prog = use_program(gl, TEXTURED_PHONG_VERTEX, TEXTURED_PHONG_FRAGMENT)
            gl.glUniform1i(gl.glGetUniformLocation(prog, "u_texture"), 0)
    per_fragment(gl)


def _lecture(shading, specular="blinn", **texture):
    def render(gl, glu, w, h):
        from softgl.demo import lecture_scene
        from tests.reference import fixed_function, specular_model
        lecture_scene(gl, glu, w, h, shading=shading, specular=specular, **texture,
                      per_fragment=_lecture_per_fragment, specular_model=specular_model,
                      fixed_function=fixed_function)
    return render


for _shading in ("flat", "gouraud", "phong"):
    scene(f"lecture_{_shading}", 320, 180)(_lecture(_shading))
scene("lecture_phong_specular_phong", 320, 180)(_lecture("phong", "phong"))
# the ground's other filters and environment modes (the comparison sheet's texture row)
scene("lecture_gouraud_nearest_decal", 320, 180)(
    _lecture("gouraud", texture_filter="nearest", texture_env="decal"))
scene("lecture_phong_linear", 320, 180)(_lecture("phong", texture_filter="linear"))
scene("lecture_flat_replace", 320, 180)(_lecture("flat", texture_env="replace"))
