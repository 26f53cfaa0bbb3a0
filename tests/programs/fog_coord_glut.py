"""NeHe lesson 41's volumetric fog as a GLUT program (untextured): OpenGL.GL.EXT.fog_coord's
names, fog by glFogCoordfEXT per vertex in a room whose walls recede, and by a fog coordinate
array (glFogCoordPointerEXT) on a floor strip; the room turns a little each frame."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.GL.EXT.fog_coord import *
import numpy as np

angle = 0.0
WALLS = [((-2.5, -2.5, -15), (2.5, -2.5, -15), (2.5, 2.5, -15), (-2.5, 2.5, -15), (1, 1, 1, 1)),
         ((-2.5, 2.5, -15), (2.5, 2.5, -15), (2.5, 2.5, 15), (-2.5, 2.5, 15), (1, 1, 0, 0)),
         ((2.5, -2.5, 15), (2.5, 2.5, 15), (2.5, 2.5, -15), (2.5, -2.5, -15), (0, 0, 1, 1)),
         ((-2.5, -2.5, 15), (-2.5, 2.5, 15), (-2.5, 2.5, -15), (-2.5, -2.5, -15), (0, 0, 1, 1))]
FLOOR = np.array([(x, -2.5, z) for z in np.linspace(15, -15, 8) for x in (-2.5, 2.5)], np.float32)
FLOOR_FOG = np.repeat(np.linspace(0.0, 1.0, 8), 2).astype(np.float32)


def init():
    assert glInitFogCoordEXT()
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogfv(GL_FOG_COLOR, (0.6, 0.3, 0.0, 1.0))
    glFogf(GL_FOG_START, 0.0)
    glFogf(GL_FOG_END, 1.0)
    glHint(GL_FOG_HINT, GL_NICEST)
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -19.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    for k, (a, b, c, d, fog) in enumerate(WALLS):
        glBegin(GL_QUADS)
        for v, f, shade in zip((a, b, c, d), fog, (0.9, 0.7, 0.5, 0.8)):
            glColor3f(shade, 0.4 + 0.1 * k, 1.0 - shade)
            glFogCoordfEXT(f)
            glVertex3f(*v)
        glEnd()
    glColor3f(0.3, 0.8, 0.9)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_FOG_COORDINATE_ARRAY_EXT)
    glVertexPointer(3, GL_FLOAT, 0, FLOOR)
    glFogCoordPointerEXT(GL_FLOAT, 0, FLOOR_FOG)
    glDrawArrays(GL_QUAD_STRIP, 0, len(FLOOR))
    glDisableClientState(GL_FOG_COORDINATE_ARRAY_EXT)
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def idle():
    global angle
    angle += 2.0
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(200, 150)
glutCreateWindow(b"fog coordinates")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
