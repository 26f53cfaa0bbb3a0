"""A display callback that never returns: it animates in its own loop, calling
glutSwapBuffers (or glFlush, single-buffered: ``endless.py single``) for every picture."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

single = "single" in sys.argv[1:]


def display():
    angle = 0.0
    while True:
        glClear(GL_COLOR_BUFFER_BIT)
        glPushMatrix()
        glRotatef(angle, 0, 0, 1)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0.3, 0.2)
        glVertex2f(0.0, 0.8)
        glColor3f(0.2, 1, 0.3)
        glVertex2f(-0.7, -0.5)
        glColor3f(0.2, 0.3, 1)
        glVertex2f(0.7, -0.5)
        glEnd()
        glPopMatrix()
        print("frame at angle", angle, flush=True)
        if single:
            glFlush()
        else:
            glutSwapBuffers()
        angle += 15.0


glutInit(sys.argv)
glutInitDisplayMode((GLUT_SINGLE if single else GLUT_DOUBLE) | GLUT_RGB)
glutInitWindowSize(140, 140)
glutCreateWindow(b"endless")
glutDisplayFunc(display)
glutMainLoop()
