"""Scenes of the lighting equation (2.14.1): every light, light-model and material parameter."""
import math

import numpy as np

from . import scene
from .core import perspective


def _view(gl, glu, w, h, eye=(0, 1.5, 5), fovy=40):
    perspective(gl, glu, w, h, fovy, 0.5, 30)
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)
    gl.glClearColor(0.05, 0.05, 0.08, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def sphere(gl, r=1.0, slices=20, stacks=14, normal_sign=1.0):
    for j in range(stacks):
        t0, t1 = math.pi * j / stacks, math.pi * (j + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                gl.glNormal3f(normal_sign * x, normal_sign * y, normal_sign * z)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


def floor(gl, size=4.0, n=24, y=-1.0):
    """A finely tessellated floor facing up."""
    gl.glNormal3f(0, 1, 0)
    step = 2 * size / n
    for j in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(n + 1):
            x = -size + i * step
            gl.glVertex3f(x, y, -size + (j + 1) * step)
            gl.glVertex3f(x, y, -size + j * step)
        gl.glEnd()


def _material(gl, diffuse, specular=(0, 0, 0, 1), shininess=0, ambient=None, emission=None,
              face=None):
    face = gl.GL_FRONT_AND_BACK if face is None else face
    gl.glMaterialfv(face, gl.GL_DIFFUSE, diffuse)
    gl.glMaterialfv(face, gl.GL_SPECULAR, specular)
    gl.glMaterialf(face, gl.GL_SHININESS, shininess)
    if ambient is not None:
        gl.glMaterialfv(face, gl.GL_AMBIENT, ambient)
    if emission is not None:
        gl.glMaterialfv(face, gl.GL_EMISSION, emission)


@scene("lit_lights_under_modelviews")
def lit_lights_under_modelviews(gl, glu, w, h):
    perspective(gl, glu, w, h, 40, 0.5, 30)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(3):
        gl.glEnable(gl.GL_LIGHT0 + i)
    # LIGHT0 in eye space (a headlight), set before the view transform
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glu.gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)
    # LIGHT1 in world space
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-3, 2, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.9, 0.3, 0.2, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (1, 1, 1, 1))
    # LIGHT2 attached to a rotated, translated frame
    gl.glPushMatrix()
    gl.glRotatef(120, 0, 1, 0)
    gl.glTranslatef(0, 1, 2.5)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, (0.2, 0.4, 1.0, 1))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPECULAR, (0.5, 0.5, 1.0, 1))
    gl.glPopMatrix()
    _material(gl, (0.8, 0.8, 0.8, 1), (0.8, 0.8, 0.8, 1), 40)
    sphere(gl)
    gl.glPushMatrix()
    gl.glTranslatef(1.6, -0.4, -0.5)
    sphere(gl, 0.5, 14, 10)
    gl.glPopMatrix()
    floor(gl, 3.0, 12)


@scene("lit_directional_and_positional")
def lit_directional_and_positional(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 2, 5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 0.5, 0))          # directional
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.6, 0.6, 0.5, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1.5, 0.5, 1.5, 1))     # positional, close
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.2, 0.8, 0.3, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1.5, 0.5, 1.5, 2))     # w = 2: the same point / 2
    for k, x in enumerate((-1.3, 0.0, 1.3)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, 0)
        _material(gl, (0.7, 0.5, 0.4, 1), (0.9, 0.9, 0.9, 1), (5, 30, 100)[k])
        sphere(gl, 0.6)
        gl.glPopMatrix()
    _material(gl, (0.5, 0.5, 0.6, 1))
    floor(gl, 3, 16, -0.6)


@scene("lit_eight_lights")
def lit_eight_lights(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 3, 4.5))
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(8):
        a = 2 * math.pi * i / 8
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        c = (0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.cos(a + 2.1), 0.5 + 0.5 * math.cos(a + 4.2), 1)
        gl.glLightfv(light, gl.GL_POSITION, (2.2 * math.cos(a), 0.8, 2.2 * math.sin(a), 1))
        gl.glLightfv(light, gl.GL_DIFFUSE, [0.35 * v for v in c[:3]] + [1])
        gl.glLightfv(light, gl.GL_SPECULAR, [0.5 * v for v in c[:3]] + [1])
        gl.glLightfv(light, gl.GL_AMBIENT, (0.02, 0.02, 0.02, 1))
    _material(gl, (0.8, 0.8, 0.8, 1), (0.7, 0.7, 0.7, 1), 25)
    sphere(gl, 1.0, 24, 16)
    floor(gl, 3, 20)


@scene("lit_attenuation_floor")
def lit_attenuation_floor(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 4, 5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1))
    specs = [((-2, -0.5, 0, 1), (1, 0.2, 0.2, 1), (1.0, 0.0, 0.0)),
             ((0, -0.5, -1.5, 1), (0.2, 1, 0.2, 1), (0.2, 0.6, 0.0)),
             ((2, -0.5, 0, 1), (0.3, 0.3, 1, 1), (0.1, 0.0, 0.8)),
             ((0, -0.2, 1.5, 1), (1, 1, 0.6, 1), (0.5, 0.3, 0.4))]
    for i, (pos, col, (kc, kl, kq)) in enumerate(specs):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_DIFFUSE, col)
        gl.glLightfv(light, gl.GL_SPECULAR, col)
        gl.glLightf(light, gl.GL_CONSTANT_ATTENUATION, kc)
        gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, kl)
        gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, kq)
    _material(gl, (0.8, 0.8, 0.8, 1), (0.4, 0.4, 0.4, 1), 10)
    floor(gl, 4, 40)


@scene("lit_spot_cones")
def lit_spot_cones(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 5, 4))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.02, 0.02, 0.02, 1))
    spots = [((-2, 2, 0, 1), (0.3, -1, 0), 20, 0, (1, 0.3, 0.3, 1)),
             ((0, 2.5, -1, 1), (0, -1, 0.2), 35, 8, (0.3, 1, 0.3, 1)),
             ((2, 2, 0.5, 1), (-0.4, -1, -0.2), 45, 30, (0.4, 0.5, 1, 1)),
             ((0, 1.5, 2, 1), (0, -1, -0.6), 90, 2, (0.6, 0.6, 0.3, 1))]
    for i, (pos, d, cutoff, exponent, col) in enumerate(spots):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_SPOT_DIRECTION, d)
        gl.glLightf(light, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(light, gl.GL_SPOT_EXPONENT, exponent)
        gl.glLightfv(light, gl.GL_DIFFUSE, col)
        gl.glLightfv(light, gl.GL_AMBIENT, (0.1, 0.1, 0.1, 1))      # scaled by the spot factor too
        gl.glLightfv(light, gl.GL_SPECULAR, col)
    _material(gl, (0.9, 0.9, 0.9, 1), (0.3, 0.3, 0.3, 1), 20)
    floor(gl, 4, 48)
    gl.glPushMatrix()
    gl.glTranslatef(0, -0.4, 0)
    sphere(gl, 0.6)
    gl.glPopMatrix()


@scene("lit_emission_and_ambient")
def lit_emission_and_ambient(gl, glu, w, h):
    _view(gl, glu, w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.1, 0.3, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 0))
    mats = [dict(diffuse=(0.2, 0.2, 0.2, 1), emission=(0.6, 0.1, 0.1, 1), ambient=(1, 1, 1, 1)),
            dict(diffuse=(0.1, 0.5, 0.1, 1), ambient=(0.8, 0.8, 0.2, 1)),
            dict(diffuse=(0.0, 0.0, 0.0, 1), emission=(0.2, 0.3, 0.9, 1), ambient=(0, 0, 0, 1))]
    for k, m in enumerate(mats):
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + 1.5 * k, 0, 0)
        _material(gl, **m)
        sphere(gl, 0.65)
        gl.glPopMatrix()


@scene("lit_two_sided_inside")
def lit_two_sided_inside(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0.3, 0.4, 0.2), fovy=80)               # the eye inside a sphere
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.5, 0.3, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.9, 0.2, 0.2, 1), (1, 1, 1, 1), 20, face=gl.GL_FRONT)
    _material(gl, (0.2, 0.4, 0.9, 1), (0.5, 1, 0.5, 1), 8, face=gl.GL_BACK)
    # an open hemisphere: outside faces front, inside back-facing from here
    for j in range(7, 14):
        t0, t1 = math.pi * j / 14, math.pi * (j + 1) / 14
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(21):
            p = 2 * math.pi * i / 20
            for t in (t1, t0):
                x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(2 * x, 2 * y, 2 * z)
        gl.glEnd()
    gl.glFrontFace(gl.GL_CW)                                       # the front face flips
    gl.glPushMatrix()
    gl.glTranslatef(0.2, -0.2, -1.2)
    sphere(gl, 0.3, 12, 8)
    gl.glPopMatrix()
    gl.glFrontFace(gl.GL_CCW)


@scene("lit_color_material")
def lit_color_material(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 1.5, 6))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.5, 0.5, 0.5, 1), (0.3, 0.3, 0.3, 1), 30)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    modes = [gl.GL_AMBIENT_AND_DIFFUSE, gl.GL_DIFFUSE, gl.GL_AMBIENT, gl.GL_SPECULAR, gl.GL_EMISSION]
    for k, mode in enumerate(modes):
        gl.glColorMaterial(gl.GL_FRONT, mode)
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 1.2 * k, 0.6 * (k % 2), 0)
        # per-vertex colours through glColor
        for j in range(8):
            t0, t1 = math.pi * j / 8, math.pi * (j + 1) / 8
            gl.glBegin(gl.GL_QUAD_STRIP)
            for i in range(13):
                p = 2 * math.pi * i / 12
                for t in (t1, t0):
                    x, y, z = math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)
                    gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.3)
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(0.5 * x, 0.5 * y, 0.5 * z)
            gl.glEnd()
        gl.glPopMatrix()
    # colour arrays feed it too
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
    n = 10
    u, v = np.meshgrid(np.linspace(-3, 3, n), np.linspace(-2, 1, n))
    pos = np.stack([u, np.full_like(u, -1.0), v], -1).reshape(-1, 3).astype(np.float32)
    col = np.stack([(u + 3) / 6, 0.4 + 0 * u, (v + 2) / 3], -1).reshape(-1, 3).astype(np.float32)
    nrm = np.tile(np.array([0, 1, 0], np.float32), (n * n, 1))
    idx = [j * n + i + d for j in range(n - 1) for i in range(n - 1) for d in (0, n, n + 1, 1)]
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glDrawElements(gl.GL_QUADS, len(idx), gl.GL_UNSIGNED_INT, np.array(idx, np.uint32))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisable(gl.GL_COLOR_MATERIAL)


@scene("lit_scaled_normals")
def lit_scaled_normals(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 1, 7))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.7, 0.6, 0.3, 1), (0.8, 0.8, 0.8, 1), 20)
    configs = [(None, (0.5, 0.5, 0.5)), (gl.GL_NORMALIZE, (0.5, 0.5, 0.5)),
               (gl.GL_RESCALE_NORMAL, (0.5, 0.5, 0.5)), (None, (1.6, 1.6, 1.6)),
               (None, (0.4, 1.2, 0.6)), (gl.GL_NORMALIZE, (0.4, 1.2, 0.6)),
               (gl.GL_RESCALE_NORMAL, (0.4, 1.2, 0.6)), (gl.GL_RESCALE_NORMAL, (1.5, 1.5, 1.5))]
    for k, (cap, s) in enumerate(configs):
        if cap is not None:
            gl.glEnable(cap)
        gl.glPushMatrix()
        gl.glTranslatef(-3 + 2 * (k % 4), 1.1 - 2.2 * (k // 4), 0)
        gl.glScalef(*s)
        sphere(gl, 0.8 / max(s), 16, 10)
        gl.glPopMatrix()
        if cap is not None:
            gl.glDisable(cap)


@scene("lit_flat_spheres")
def lit_flat_spheres(gl, glu, w, h):
    _view(gl, glu, w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 2, 2, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-2, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.3, 0.8, 1))
    gl.glShadeModel(gl.GL_FLAT)
    _material(gl, (0.8, 0.5, 0.3, 1), (0.6, 0.6, 0.6, 1), 15)
    gl.glPushMatrix()
    gl.glTranslatef(-1.1, 0, 0)
    sphere(gl, 0.9, 12, 8)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.1, 0, 0)
    sphere(gl, 0.9, 24, 16)
    gl.glPopMatrix()
    gl.glShadeModel(gl.GL_SMOOTH)


@scene("lit_local_viewer")
def lit_local_viewer(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 1, 3), fovy=60)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 3, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.3, 0.3, 0.4, 1), (1, 1, 1, 1), 12)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    floor(gl, 3, 30, -0.5)
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0.1, -0.8)
    sphere(gl, 0.5)
    gl.glPopMatrix()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_FALSE)
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0.1, -0.8)
    sphere(gl, 0.5)
    gl.glPopMatrix()


@scene("lit_material_between_begin_end")
def lit_material_between_begin_end(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 2, 4))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 2, 2, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glNormal3f(0, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    for k in range(6):
        a = k / 5
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (a, 0.5, 1 - a, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (a, a, a, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5 + 20 * k)
        x0 = -3 + k
        gl.glVertex3f(x0, -0.5, 1); gl.glVertex3f(x0 + 0.9, -0.5, 1)
        gl.glVertex3f(x0 + 0.9, -0.5, -1)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.3 * a, 1))   # from vertex 4 on
        gl.glVertex3f(x0, -0.5, -1)
    gl.glEnd()


@scene("shadow_directional_overlapping_casters")
def shadow_directional_overlapping_casters(gl, glu, w, h):
    """Two casters whose shadows overlap: the stencil keeps the overlap from darkening twice."""
    import softgl
    _view(gl, glu, w, h, eye=(0, 4, 5))
    light = (1.0, 2.0, 0.5, 0.0)                                    # directional
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _material(gl, (0.7, 0.7, 0.7, 1))
    floor(gl, 3, 6, 0.0)

    def casters():
        for x, y in ((-0.4, 1.0), (0.3, 1.6)):
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0)
            sphere(gl, 0.5, 12, 8)
            gl.glPopMatrix()
    _material(gl, (0.8, 0.3, 0.2, 1))
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    casters()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glDisable(gl.GL_DEPTH_TEST)                                  # the other way off the plane
    gl.glColor4f(0, 0, 0.1, 0.6)
    gl.glPushMatrix()
    gl.glMultMatrixf(softgl.shadow_matrix(softgl.plane_from_point_normal((0, 0, 0), (0, 1, 0)), light))
    casters()
    gl.glPopMatrix()
