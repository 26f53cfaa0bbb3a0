"""Brian Paul's gears demo (public domain), in PyOpenGL + GLUT as classic courses port it.

Keys: z/Z rotate about z, arrows rotate the view, ESC quits.  An idle callback turns the gears.
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

view_rotx, view_roty, view_rotz = 20.0, 30.0, 0.0
angle = 0.0
gear1 = gear2 = gear3 = 0


def gear(inner_radius, outer_radius, width, teeth, tooth_depth):
    r0 = inner_radius
    r1 = outer_radius - tooth_depth / 2.0
    r2 = outer_radius + tooth_depth / 2.0
    da = 2.0 * math.pi / teeth / 4.0

    glShadeModel(GL_FLAT)
    glNormal3f(0.0, 0.0, 1.0)

    # front face
    glBegin(GL_QUAD_STRIP)
    for i in range(teeth + 1):
        a = i * 2.0 * math.pi / teeth
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), width * 0.5)
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), width * 0.5)
        if i < teeth:
            glVertex3f(r0 * math.cos(a), r0 * math.sin(a), width * 0.5)
            glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), width * 0.5)
    glEnd()

    # front sides of teeth
    glBegin(GL_QUADS)
    for i in range(teeth):
        a = i * 2.0 * math.pi / teeth
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), width * 0.5)
        glVertex3f(r2 * math.cos(a + da), r2 * math.sin(a + da), width * 0.5)
        glVertex3f(r2 * math.cos(a + 2 * da), r2 * math.sin(a + 2 * da), width * 0.5)
        glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), width * 0.5)
    glEnd()

    glNormal3f(0.0, 0.0, -1.0)

    # back face
    glBegin(GL_QUAD_STRIP)
    for i in range(teeth + 1):
        a = i * 2.0 * math.pi / teeth
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), -width * 0.5)
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), -width * 0.5)
        if i < teeth:
            glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), -width * 0.5)
            glVertex3f(r0 * math.cos(a), r0 * math.sin(a), -width * 0.5)
    glEnd()

    # back sides of teeth
    glBegin(GL_QUADS)
    for i in range(teeth):
        a = i * 2.0 * math.pi / teeth
        glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), -width * 0.5)
        glVertex3f(r2 * math.cos(a + 2 * da), r2 * math.sin(a + 2 * da), -width * 0.5)
        glVertex3f(r2 * math.cos(a + da), r2 * math.sin(a + da), -width * 0.5)
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), -width * 0.5)
    glEnd()

    # outward faces of teeth
    glBegin(GL_QUAD_STRIP)
    for i in range(teeth):
        a = i * 2.0 * math.pi / teeth
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), width * 0.5)
        glVertex3f(r1 * math.cos(a), r1 * math.sin(a), -width * 0.5)
        u = r2 * math.cos(a + da) - r1 * math.cos(a)
        v = r2 * math.sin(a + da) - r1 * math.sin(a)
        length = math.sqrt(u * u + v * v)
        u /= length
        v /= length
        glNormal3f(v, -u, 0.0)
        glVertex3f(r2 * math.cos(a + da), r2 * math.sin(a + da), width * 0.5)
        glVertex3f(r2 * math.cos(a + da), r2 * math.sin(a + da), -width * 0.5)
        glNormal3f(math.cos(a), math.sin(a), 0.0)
        glVertex3f(r2 * math.cos(a + 2 * da), r2 * math.sin(a + 2 * da), width * 0.5)
        glVertex3f(r2 * math.cos(a + 2 * da), r2 * math.sin(a + 2 * da), -width * 0.5)
        u = r1 * math.cos(a + 3 * da) - r2 * math.cos(a + 2 * da)
        v = r1 * math.sin(a + 3 * da) - r2 * math.sin(a + 2 * da)
        glNormal3f(v, -u, 0.0)
        glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), width * 0.5)
        glVertex3f(r1 * math.cos(a + 3 * da), r1 * math.sin(a + 3 * da), -width * 0.5)
        glNormal3f(math.cos(a), math.sin(a), 0.0)
    glVertex3f(r1 * math.cos(0), r1 * math.sin(0), width * 0.5)
    glVertex3f(r1 * math.cos(0), r1 * math.sin(0), -width * 0.5)
    glEnd()

    glShadeModel(GL_SMOOTH)

    # inside radius cylinder
    glBegin(GL_QUAD_STRIP)
    for i in range(teeth + 1):
        a = i * 2.0 * math.pi / teeth
        glNormal3f(-math.cos(a), -math.sin(a), 0.0)
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), -width * 0.5)
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), width * 0.5)
    glEnd()


def draw():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(view_rotx, 1.0, 0.0, 0.0)
    glRotatef(view_roty, 0.0, 1.0, 0.0)
    glRotatef(view_rotz, 0.0, 0.0, 1.0)

    glPushMatrix()
    glTranslatef(-3.0, -2.0, 0.0)
    glRotatef(angle, 0.0, 0.0, 1.0)
    glCallList(gear1)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(3.1, -2.0, 0.0)
    glRotatef(-2.0 * angle - 9.0, 0.0, 0.0, 1.0)
    glCallList(gear2)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-3.1, 4.2, 0.0)
    glRotatef(-2.0 * angle - 25.0, 0.0, 0.0, 1.0)
    glCallList(gear3)
    glPopMatrix()

    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 2.0) % 360.0
    glutPostRedisplay()


def key(k, x, y):
    global view_rotz
    if k == b"z":
        view_rotz += 5.0
    elif k == b"Z":
        view_rotz -= 5.0
    elif k == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def special(k, x, y):
    global view_rotx, view_roty
    if k == GLUT_KEY_UP:
        view_rotx += 5.0
    elif k == GLUT_KEY_DOWN:
        view_rotx -= 5.0
    elif k == GLUT_KEY_LEFT:
        view_roty += 5.0
    elif k == GLUT_KEY_RIGHT:
        view_roty -= 5.0
    glutPostRedisplay()


def reshape(width, height):
    h = float(height) / float(width)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -40.0)


def init():
    global gear1, gear2, gear3
    pos = (5.0, 5.0, 10.0, 0.0)
    red = (0.8, 0.1, 0.0, 1.0)
    green = (0.0, 0.8, 0.2, 1.0)
    blue = (0.2, 0.2, 1.0, 1.0)

    glLightfv(GL_LIGHT0, GL_POSITION, pos)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)

    gear1 = glGenLists(1)
    glNewList(gear1, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red)
    gear(1.0, 4.0, 1.0, 20, 0.7)
    glEndList()

    gear2 = glGenLists(1)
    glNewList(gear2, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green)
    gear(0.5, 2.0, 2.0, 10, 0.7)
    glEndList()

    gear3 = glGenLists(1)
    glNewList(gear3, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue)
    gear(1.3, 2.0, 0.5, 10, 0.7)
    glEndList()

    glEnable(GL_NORMALIZE)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE)
    glutInitWindowPosition(0, 0)
    glutInitWindowSize(300, 300)
    glutCreateWindow(b"Gears")
    init()
    glutDisplayFunc(draw)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(key)
    glutSpecialFunc(special)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
