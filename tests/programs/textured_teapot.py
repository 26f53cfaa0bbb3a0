"""A lit teapot with a mipmapped checker texture (glutSolidTeapot's own texture coordinates,
GL_MODULATE, gluBuild2DMipmaps, trilinear), a wire teapot drawn with texturing still on (it has
no texture coordinates: the current one, set by glTexCoord2f, is used for all its vertices),
and a textured quad in immediate mode after them (freeglut leaves the texture-coordinate array
disabled).  'd' switches GL_DECAL, space turns the teapots."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

turn = 0.0
env = GL_MODULATE
SIZE = 64


def checker():
    rows = []
    for y in range(SIZE):
        for x in range(SIZE):
            on = ((x // 16) + (y // 16)) % 2
            rows.append(bytes((230, 200, 60) if on else (40, 90, 200)) if (x + y) % 16 else
                        bytes((250, 250, 250)))
    return b"".join(rows)


def init():
    glClearColor(0.08, 0.08, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 4.0, 5.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, SIZE, SIZE, GL_RGB, GL_UNSIGNED_BYTE, checker())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
    glPushMatrix()
    glTranslatef(-0.6, 0.3, 0.0)
    glRotatef(20.0 + turn, 1.0, 0.0, 0.0)
    glRotatef(-35.0 + 2 * turn, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.3)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.3, -1.4, 0.0)
    glRotatef(30.0 + turn, 0.0, 1.0, 0.0)
    glTexCoord2f(0.3, 0.6)               # the wire teapot's colour: this one texel's
    glutWireTeapot(0.7)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, -3.4, -2.9), (2, 0, -1.0, -2.9), (2, 1, -1.0, -1.9), (0, 1, -3.4, -1.9)):
        glTexCoord2f(s, t)
        glVertex3f(x, y, 0.5)
    glEnd()
    glEnable(GL_LIGHTING)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global turn, env
    if key == b" ":
        turn += 20.0
    elif key == b"d":
        env = GL_DECAL if env == GL_MODULATE else GL_MODULATE
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"textured teapot")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
