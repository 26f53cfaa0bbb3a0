"""A square that a GLUT timer moves across the window; glutLeaveMainLoop after six ticks.
Draws the elapsed GLUT time as text, and prints each frame's time (the virtual clock)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

x = -0.9
ticks = 0


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 0.5, 0.0)
    glRectf(x, -0.2, x + 0.4, 0.2)
    glColor3f(1.0, 1.0, 1.0)
    glRasterPos2f(-0.95, 0.8)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, f"t = {glutGet(GLUT_ELAPSED_TIME)} ms".encode())
    print("frame at", glutGet(GLUT_ELAPSED_TIME), flush=True)
    glutSwapBuffers()


def tick(value):
    global x, ticks
    x += 0.25
    ticks += 1
    if ticks == 6:
        glutLeaveMainLoop()
        return
    glutPostRedisplay()
    glutTimerFunc(100, tick, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"timer")
glutDisplayFunc(display)
glutTimerFunc(100, tick, 0)
glutMainLoop()
print("after the main loop", flush=True)
