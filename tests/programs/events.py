"""Prints every GLUT input event it receives; 'q' quits.  For the --window tests."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClearColor(0.2, 0.3, 0.4, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


def log(*what):
    print(*what, flush=True)


def keyboard(key, x, y):
    log("key", key.decode())
    if key == b"q":
        sys.exit(0)


glutInit(sys.argv)
glutInitWindowSize(200, 150)
glutCreateWindow(b"events")
glutDisplayFunc(display)
glutReshapeFunc(lambda w, h: log("reshape", w, h))
glutKeyboardFunc(keyboard)
glutSpecialFunc(lambda key, x, y: log("special", key))
glutMouseFunc(lambda button, state, x, y: log("mouse", button, state, x, y))
glutMotionFunc(lambda x, y: log("motion", x, y))
glutMainLoop()
