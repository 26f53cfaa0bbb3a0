"""A 0 ms timer set before glutMainLoop picks the colour of the first frame: freeglut fires the
timers that are due before it first displays a window.  The program logs its callbacks in the
order they run (reshape, visibility, timers, display, idle)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

colour = [0.8, 0.1, 0.1]          # red until the timer runs
frames = 0
idles = 0


def log(*what):
    print(*what, flush=True)


def reshape(w, h):
    log("reshape", w, h)
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)


def visible(state):
    log("visibility", state)


def display():
    global frames
    frames += 1
    log("display", frames)
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(*colour)
    glRectf(-0.6 + 0.2 * frames, -0.5, 0.2 * frames, 0.5)
    glutSwapBuffers()


def timer(value):
    log("timer", value)
    if value == 1:
        colour[:] = [0.1, 0.8, 0.2]   # green: the first frame shows it on freeglut


def idle():
    global idles
    idles += 1
    log("idle", idles)
    if idles <= 3:
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(120, 90)
glutCreateWindow(b"first timer")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutVisibilityFunc(visible)
glutIdleFunc(idle)
glutTimerFunc(0, timer, 1)
glutTimerFunc(0, timer, 2)
glutMainLoop()
