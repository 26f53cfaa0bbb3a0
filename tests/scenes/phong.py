"""Per-fragment (Phong) shading scenes: GL_PHONG_WIN on softgl, a GLSL program on Mesa."""
import math

from tests.reference import per_fragment, specular_model

from . import scene
from .lighting import _material, _view, floor, sphere


@scene("phong_spot_edges_coarse_floor")
def phong_spot_edges_coarse_floor(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 5, 4))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.03, 0.03, 0.03, 1))
    for i, (pos, d, cutoff, exponent, col) in enumerate([
            ((-1.5, 2, 0, 1), (0.2, -1, 0), 25, 0, (1, 0.4, 0.3, 1)),
            ((1.2, 2.5, -0.5, 1), (-0.2, -1, 0.1), 35, 10, (0.3, 1, 0.4, 1)),
            ((0, 2, 1.5, 1), (0, -1, -0.3), 15, 2, (0.4, 0.5, 1, 1))]):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_SPOT_DIRECTION, d)
        gl.glLightf(light, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(light, gl.GL_SPOT_EXPONENT, exponent)
        gl.glLightfv(light, gl.GL_DIFFUSE, col)
        gl.glLightfv(light, gl.GL_SPECULAR, col)
    _material(gl, (0.9, 0.9, 0.9, 1), (0.5, 0.5, 0.5, 1), 30)
    per_fragment(gl)
    floor(gl, 4, 4)                                     # 4x4 quads: Gouraud would miss the cones


@scene("phong_highlights_coarse_sphere")
def phong_highlights_coarse_sphere(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 0.5, 4))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 2, 3, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    per_fragment(gl)
    for k, (x, shin) in enumerate(((-1.1, 10), (1.1, 80))):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, 0)
        _material(gl, (0.6, 0.2, 0.2 + 0.5 * k, 1), (1, 1, 1, 1), shin)
        sphere(gl, 0.9, 8, 6)                           # coarse: per-fragment shading shows
        gl.glPopMatrix()


@scene("phong_attenuation")
def phong_attenuation(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 4, 5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.02, 0.02, 0.02, 1))
    for i, (pos, col, k) in enumerate([((-1.8, -0.6, 0, 1), (1, 0.3, 0.2, 1), (0.2, 0.6, 0.4)),
                                       ((1.5, -0.5, -1, 1), (0.3, 0.6, 1, 1), (0.0, 0.2, 1.2))]):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_DIFFUSE, col)
        gl.glLightfv(light, gl.GL_SPECULAR, col)
        gl.glLightf(light, gl.GL_CONSTANT_ATTENUATION, k[0])
        gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, k[1])
        gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, k[2])
    _material(gl, (0.8, 0.8, 0.8, 1), (0.5, 0.5, 0.5, 1), 15)
    per_fragment(gl)
    floor(gl, 4, 6)


@scene("phong_several_lights")
def phong_several_lights(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 2.5, 4.5))
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(6):
        a = 2 * math.pi * i / 6
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        c = (0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.cos(a + 2.1), 0.5 + 0.5 * math.cos(a + 4.2), 1)
        gl.glLightfv(light, gl.GL_POSITION, (2 * math.cos(a), 1.0, 2 * math.sin(a), 1 if i % 2 else 0))
        gl.glLightfv(light, gl.GL_DIFFUSE, [0.4 * v for v in c[:3]] + [1])
        gl.glLightfv(light, gl.GL_SPECULAR, [0.6 * v for v in c[:3]] + [1])
    _material(gl, (0.8, 0.8, 0.8, 1), (0.8, 0.8, 0.8, 1), 40)
    per_fragment(gl)
    sphere(gl, 1.0, 12, 8)
    floor(gl, 3, 3)


@scene("phong_specular_models_side_by_side")
def phong_specular_models_side_by_side(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0, 0.5, 5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    for row, shin in enumerate((8, 60)):
        for col, phong in enumerate((False, True)):
            specular_model(gl, phong)
            per_fragment(gl)
            gl.glPushMatrix()
            gl.glTranslatef(-1.1 + 2.2 * col, 0.9 - 1.8 * row, 0)
            _material(gl, (0.3, 0.3, 0.5, 1), (1, 1, 1, 1), shin)
            sphere(gl, 0.8, 10, 8)
            gl.glPopMatrix()


@scene("phong_local_viewer_two_sided_color_material")
def phong_local_viewer_two_sided_color_material(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0.5, 1.2, 2.5), fovy=60)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 1.5, 0.5, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.3, 0.3, 0.4, 1), (1, 1, 1, 1), 20, face=gl.GL_FRONT)
    _material(gl, (0.7, 0.5, 0.1, 1), (0.4, 0.4, 0.4, 1), 5, face=gl.GL_BACK)
    per_fragment(gl)
    gl.glFrontFace(gl.GL_CW)                            # floor() winds clockwise seen from above
    floor(gl, 3, 3, -0.5)
    gl.glFrontFace(gl.GL_CCW)
    # an open half-cylinder: its inside faces the viewer as back faces
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(9):
        a = math.pi * i / 8
        gl.glNormal3f(math.cos(a), 0, -math.sin(a))
        gl.glVertex3f(0.8 * math.cos(a), 0.6, -0.8 * math.sin(a) - 0.5)
        gl.glVertex3f(0.8 * math.cos(a), -0.5, -0.8 * math.sin(a) - 0.5)
    gl.glEnd()
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    per_fragment(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0, 0.3, 1)
    gl.glColor3f(1, 0, 0); gl.glVertex3f(-1.2, -0.4, 0.3)
    gl.glColor3f(0, 1, 0); gl.glVertex3f(-0.4, -0.4, 0.4)
    gl.glColor3f(0, 0, 1); gl.glVertex3f(-0.8, 0.5, 0.1)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
