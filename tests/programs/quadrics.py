"""GLU quadrics in every draw style: spheres, cylinders, cones, disks and partial disks, smooth
and flat normals, inside and outside; 'n' cycles the normals, 's' the draw style."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

styles = [GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT]
normals = [GLU_SMOOTH, GLU_FLAT]
style = 0
normal = 0
quad = None


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gluQuadricDrawStyle(quad, styles[style])
    gluQuadricNormals(quad, normals[normal])
    items = [
        lambda: gluSphere(quad, 0.9, 20, 14),
        lambda: gluCylinder(quad, 0.6, 0.6, 1.5, 16, 3),
        lambda: gluCylinder(quad, 0.8, 0.0, 1.5, 18, 2),
        lambda: gluDisk(quad, 0.3, 0.9, 20, 3),
        lambda: gluPartialDisk(quad, 0.0, 0.9, 16, 2, 30.0, 250.0),
        lambda: gluSphere(quad, 0.9, 9, 6),
    ]
    for i, item in enumerate(items):
        glPushMatrix()
        glTranslatef(-2.2 + 2.2 * (i % 3), 1.2 - 2.4 * (i // 3), 0.0)
        glRotatef(-60.0, 1.0, 0.0, 0.0)
        glRotatef(20.0 * i, 0.0, 0.0, 1.0)
        if i == 5:
            gluQuadricOrientation(quad, GLU_INSIDE)
        item()
        gluQuadricOrientation(quad, GLU_OUTSIDE)
        glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.4, 3.4, -2.6, 2.6, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global style, normal
    if key == b"s":
        style = (style + 1) % len(styles)
    elif key == b"n":
        normal = (normal + 1) % len(normals)
    glutPostRedisplay()


def main():
    global quad
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(340, 260)
    glutCreateWindow(b"quadrics")
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    glPointSize(2.0)
    quad = gluNewQuadric()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
