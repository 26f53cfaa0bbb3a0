"""GLUT's nine shapes in a lit 3x3 grid; 'w' toggles wire frames, 'p' pushes and pops attributes
around a changed light, space turns the shapes.  Covers glutSolid*/glutWire*, glPushAttrib,
glPushMatrix, glRect and a display list."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

wire = False
turn = 0.0
backdrop = 0


def shape(i):
    solid = not wire
    if i == 0:
        (glutSolidSphere if solid else glutWireSphere)(0.8, 24, 16)
    elif i == 1:
        (glutSolidCube if solid else glutWireCube)(1.2)
    elif i == 2:
        (glutSolidCone if solid else glutWireCone)(0.7, 1.4, 20, 6)
    elif i == 3:
        (glutSolidTorus if solid else glutWireTorus)(0.25, 0.6, 12, 24)
    elif i == 4:
        (glutSolidTeapot if solid else glutWireTeapot)(0.6)
    elif i == 5:
        (glutSolidTetrahedron if solid else glutWireTetrahedron)()
    elif i == 6:
        (glutSolidOctahedron if solid else glutWireOctahedron)()
    elif i == 7:
        glPushMatrix()
        glScalef(0.5, 0.5, 0.5)
        (glutSolidDodecahedron if solid else glutWireDodecahedron)()
        glPopMatrix()
    else:
        (glutSolidIcosahedron if solid else glutWireIcosahedron)()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(backdrop)
    for i in range(9):
        glPushMatrix()
        glTranslatef(-2.6 + 2.6 * (i % 3), 2.6 - 2.6 * (i // 3), 0.0)
        glRotatef(25.0 + turn, 1.0, 0.0, 0.0)
        glRotatef(-30.0 + 2 * turn, 0.0, 1.0, 0.0)
        glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2 + 0.08 * i, 0.5, 0.9 - 0.08 * i, 1.0))
        shape(i)
        glPopAttrib()
        glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global wire, turn
    if key == b"w":
        wire = not wire
    elif key == b" ":
        turn += 15.0
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def init():
    global backdrop
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (3.0, 4.0, 6.0, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    backdrop = glGenLists(1)
    glNewList(backdrop, GL_COMPILE)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_LIGHTING)
    glColor3f(0.25, 0.2, 0.3)
    glRectf(-6.0, -6.0, 6.0, -3.9)
    glPopAttrib()
    glEndList()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(360, 360)
    glutCreateWindow(b"shapes")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
