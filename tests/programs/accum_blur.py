"""Motion blur with the accumulation buffer (GLUT_ACCUM), as the Red Book's examples use it:
each frame a spinning bar is drawn, the accumulation buffer keeps a fading trail
(glAccum(GL_MULT), GL_ACCUM, GL_RETURN).  ``accum_blur.py alpha`` adds GLUT_ALPHA."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0
alpha = "alpha" in sys.argv[1:]


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glRotatef(angle, 0, 0, 1)
    glColor4f(1.0, 0.8, 0.3, 0.6)
    glRectf(-0.8, -0.1, 0.8, 0.1)
    glPopMatrix()
    glAccum(GL_MULT, 0.7)
    glAccum(GL_ACCUM, 0.3)
    glAccum(GL_RETURN, 1.0)
    glutSwapBuffers()


def idle():
    global angle
    angle += 9.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM | (GLUT_ALPHA if alpha else 0))
glutInitWindowSize(120, 120)
glutCreateWindow(b"accum blur")
init()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
