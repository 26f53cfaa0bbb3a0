"""Which buffers a window has comes from glutInitDisplayMode: ``buffers.py depth stencil alpha
accum`` (any of them) asks for those.  The program prints what GL and GLUT report, then draws
three panels whose pixels tell whether each buffer is there:

  left   depth test on: a near red quad, then a far blue one over it (blue wins without depth)
  middle stencil test GL_EQUAL 1 against a stencil cleared to 0 (drawn only without stencil)
  right  glBlendFunc(GL_DST_ALPHA, GL_ZERO) over alpha cleared to 0 (top) and drawn as 0.2
         (bottom): black and dim with an alpha buffer, plain yellow without one
"""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

words = sys.argv[1:]
mode = GLUT_RGB | GLUT_DOUBLE
for word, bit in (("depth", GLUT_DEPTH), ("stencil", GLUT_STENCIL), ("alpha", GLUT_ALPHA),
                  ("accum", GLUT_ACCUM)):
    if word in words:
        mode |= bit


def report():
    gl = [int(glGetIntegerv(p)) for p in (GL_DEPTH_BITS, GL_STENCIL_BITS, GL_ALPHA_BITS,
                                           GL_ACCUM_RED_BITS, GL_ACCUM_ALPHA_BITS)]
    glut = [glutGet(q) for q in (GLUT_WINDOW_DEPTH_SIZE, GLUT_WINDOW_STENCIL_SIZE,
                                 GLUT_WINDOW_ALPHA_SIZE, GLUT_WINDOW_ACCUM_RED_SIZE,
                                 GLUT_WINDOW_ACCUM_ALPHA_SIZE)]
    print("GL depth stencil alpha accum-red accum-alpha:", *gl, flush=True)
    print("GLUT depth stencil alpha accum-red accum-alpha:", *glut, flush=True)
    print("GLUT buffer size:", glutGet(GLUT_WINDOW_BUFFER_SIZE), flush=True)


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x1, y0, z)
    glVertex3f(x1, y1, z)
    glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0.3, 0.3, 0.3, 0.0)
    glClearDepth(1.0)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(1, 0, 0)
    quad(-0.95, -0.8, -0.4, 0.8, -0.5)             # near
    glColor3f(0, 0, 1)
    quad(-0.85, -0.6, -0.3, 0.6, 0.5)              # far, drawn second
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glColor3f(0, 1, 0)
    quad(-0.25, -0.8, 0.25, 0.8, 0)
    glDisable(GL_STENCIL_TEST)
    glColor4f(0.3, 0.3, 0.3, 0.2)                  # writes alpha 0.2, where there is alpha
    quad(0.35, -0.8, 0.95, 0.0, 0)
    glEnable(GL_BLEND)
    glBlendFunc(GL_DST_ALPHA, GL_ZERO)
    glColor3f(1, 1, 0)
    quad(0.35, -0.8, 0.95, 0.8, 0)
    glDisable(GL_BLEND)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(mode)
glutInitWindowSize(150, 60)
glutCreateWindow(b"buffers")
report()
glutDisplayFunc(display)
glutMainLoop()
