"""A program whose display callback fails on its second frame."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

frames = 0


def broken_helper():
    return {}["no such key"]


def display():
    global frames
    frames += 1
    glClear(GL_COLOR_BUFFER_BIT)
    if frames == 2:
        broken_helper()


def idle():
    glutPostRedisplay()


glutInit(sys.argv)
glutCreateWindow(b"raises")
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
