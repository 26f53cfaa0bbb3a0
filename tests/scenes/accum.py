"""Scenes of the accumulation buffer (rendered with a 16-bit accumulation buffer on both sides:
``accum_bits``): the Red Book's jittered antialiasing (accanti.c: the scene drawn eight times,
the projection shifted by sub-pixel jitter, each pass added with glAccum(GL_ACCUM, 1/8)), and a
motion trail built with GL_LOAD, GL_MULT, GL_ADD under a scissor box and a colour mask."""
from . import scene
from .core import _clear
from .lighting import sphere as _sphere

# jitter.h's eight sub-pixel offsets (j8)
JITTER_8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
            (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
            (0.102254, 0.299133), (0.164216, -0.054399))


def _accum_scene(name, width=160, height=120):
    def register(fn):
        fn.accum_bits = 16
        return scene(name, width, height)(fn)
    return register


def _jittered_ortho(gl, w, h, dx, dy):
    """glOrtho(-2.25, 2.25, -1.7, 1.7) moved by (dx, dy) pixels, as accanti.c moves it."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glTranslatef(dx * 2.0 / w, dy * 2.0 / h, 0.0)
    gl.glOrtho(-2.25, 2.25, -1.7, 1.7, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _objects(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 10.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)
    for (x, y, z), colour, r in (((-0.9, 0.5, 0.0), (0.8, 0.3, 0.1, 1.0), 0.7),
                                 ((0.8, 0.4, -1.0), (0.2, 0.6, 0.9, 1.0), 0.9),
                                 ((0.1, -0.7, 0.5), (0.9, 0.9, 0.2, 1.0), 0.6)):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, z)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, colour)
        _sphere(gl, r, 16, 10)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glBegin(gl.GL_LINES)                          # thin lines show the antialiasing most
    for i in range(7):
        gl.glVertex3f(-2.1 + 0.1 * i, -1.6, 2.0)
        gl.glVertex3f(-1.2 + 0.5 * i, 1.6, 2.0)
    gl.glEnd()


@_accum_scene("accum_jittered_antialiasing")
def accum_jittered_antialiasing(gl, glu, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for dx, dy in JITTER_8:
        _jittered_ortho(gl, w, h, dx, dy)
        gl.glLoadIdentity()
        _clear(gl, (0.0, 0.0, 0.0, 0.0))
        _objects(gl)
        gl.glAccum(gl.GL_ACCUM, 1.0 / len(JITTER_8))
    gl.glAccum(gl.GL_RETURN, 1.0)


@_accum_scene("accum_trail_scissor_mask")
def accum_trail_scissor_mask(gl, glu, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glClearAccum(0.1, 0.0, 0.2, 1.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for i in range(6):                              # a fading trail of smooth triangles
        _clear(gl, (0.0, 0.0, 0.0, 0.0))
        gl.glLoadIdentity()
        gl.glTranslatef(-0.7 + 0.28 * i, 0.0, 0.0)
        gl.glRotatef(20.0 * i, 0, 0, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.2, 0.1)
        gl.glVertex2f(0.0, 0.6)
        gl.glColor3f(0.1, 1.0, 0.3)
        gl.glVertex2f(-0.4, -0.4)
        gl.glColor3f(0.2, 0.3, 1.0)
        gl.glVertex2f(0.4, -0.4)
        gl.glEnd()
        gl.glAccum(gl.GL_MULT, 0.6)
        gl.glAccum(gl.GL_ACCUM, 0.5)
    gl.glEnable(gl.GL_SCISSOR_TEST)                 # brighten a band, then load one corner
    gl.glScissor(0, h // 3, w, h // 3)
    gl.glAccum(gl.GL_ADD, 0.15)
    gl.glScissor(0, 0, w // 4, h // 4)
    gl.glAccum(gl.GL_LOAD, 0.8)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _clear(gl, (0.3, 0.3, 0.3, 1.0))
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE)   # blue keeps the grey
    gl.glAccum(gl.GL_RETURN, 1.2)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
