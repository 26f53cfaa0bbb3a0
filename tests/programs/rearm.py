"""The common animation idiom: a timer that re-registers itself with 0 ms.  Each tick moves
the square; after eight ticks it stops re-arming and turns the square yellow."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

ticks = 0


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    if ticks >= 8:
        glColor3f(1.0, 0.9, 0.1)
    else:
        glColor3f(0.2, 0.5, 1.0)
    x = -0.9 + 0.2 * ticks
    glRectf(x, -0.3, x + 0.3, 0.3)
    print("display after", ticks, "ticks", flush=True)
    glutSwapBuffers()


def update(value):
    global ticks
    ticks += 1
    glutPostRedisplay()
    if ticks < 8:
        glutTimerFunc(0, update, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 100)
glutCreateWindow(b"rearm")
glutDisplayFunc(display)
glutTimerFunc(0, update, 0)
glutMainLoop()
