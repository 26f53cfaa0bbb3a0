"""The classic fixed-function calls beyond triangles, one scene per key press ('n' for the next):
0 linear fog, 1 exp and exp2 fog, 2 user clip planes, 3 glPolygonMode, 4 line stipple,
5 glRasterPos / glBitmap / glDrawPixels, 6 nested display lists, glCallLists and glPushAttrib."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

scene = 0
lists = 0
quad = None

CHECKER = bytes([0xAA, 0xAA, 0x55, 0x55] * 8)   # a 16x16 one-bit checkerboard, rows of 2 bytes
ARROW = bytes([0x18, 0x3C, 0x7E, 0xFF, 0x18, 0x18, 0x18, 0x18])


def lit_spheres():
    for i in range(5):
        glPushMatrix()
        glTranslatef(-3.0 + 1.5 * i, 0.0, -2.0 - 3.0 * i)
        glutSolidSphere(0.7, 24, 16)
        glPopMatrix()


def floor():
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    glColor3f(0.3, 0.6, 0.3)
    glVertex3f(-8, -1, 4)
    glVertex3f(8, -1, 4)
    glColor3f(0.6, 0.6, 0.2)
    glVertex3f(8, -1, -30)
    glVertex3f(-8, -1, -30)
    glEnd()
    glEnable(GL_LIGHTING)


def fog_scene(modes):
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.55, 1.0))
    for k, mode in enumerate(modes):
        glPushAttrib(GL_VIEWPORT_BIT | GL_FOG_BIT)
        w = glutGet(GLUT_WINDOW_WIDTH) // len(modes)
        glViewport(k * w, 0, w, glutGet(GLUT_WINDOW_HEIGHT))
        glFogi(GL_FOG_MODE, mode)
        glFogf(GL_FOG_START, 3.0)
        glFogf(GL_FOG_END, 18.0)
        glFogf(GL_FOG_DENSITY, 0.12 if mode == GL_EXP else 0.09)
        floor()
        lit_spheres()
        glPopAttrib()
    glDisable(GL_FOG)


def clip_scene():
    glPushMatrix()
    glTranslatef(-1.6, 0.0, -5.0)
    glClipPlane(GL_CLIP_PLANE0, (1.0, 1.0, 0.0, 0.2))
    glEnable(GL_CLIP_PLANE0)
    glRotatef(30, 1, 0, 0)
    glClipPlane(GL_CLIP_PLANE1, (0.0, -1.0, 0.3, 0.5))
    glEnable(GL_CLIP_PLANE1)
    glutSolidSphere(1.2, 32, 24)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.7, 0.0, -5.0)
    glRotatef(20, 0, 1, 0)
    glutSolidTeapot(0.9)
    glPopMatrix()
    glDisable(GL_CLIP_PLANE0)
    glDisable(GL_CLIP_PLANE1)
    # clipped lines and points too
    glClipPlane(GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0))
    glEnable(GL_CLIP_PLANE2)
    glDisable(GL_LIGHTING)
    glColor3f(1, 1, 0)
    glBegin(GL_LINES)
    for i in range(8):
        glVertex3f(-3.0, -2.0 + 0.3 * i, -6.0)
        glVertex3f(3.0, -1.0 + 0.3 * i, -6.0)
    glEnd()
    glPointSize(3)
    glBegin(GL_POINTS)
    for i in range(12):
        glVertex3f(-2.5 + 0.45 * i, 1.8, -6.0)
    glEnd()
    glDisable(GL_CLIP_PLANE2)
    glEnable(GL_LIGHTING)


def polygon_mode_scene():
    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)
    glPolygonMode(GL_FRONT, GL_LINE)
    glLineWidth(2.0)
    glPushMatrix()
    glTranslatef(-2.0, 0.8, -6.0)
    glRotatef(25, 1, 1, 0)
    glutSolidCube(1.6)
    glPopMatrix()
    glDisable(GL_CULL_FACE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glPointSize(3.0)
    glPushMatrix()
    glTranslatef(2.0, 0.8, -6.0)
    glutSolidSphere(1.0, 12, 8)
    glPopMatrix()
    glPolygonMode(GL_FRONT, GL_FILL)
    glPolygonMode(GL_BACK, GL_LINE)
    glLineWidth(1.0)
    glDisable(GL_LIGHTING)
    glShadeModel(GL_FLAT)
    glBegin(GL_QUAD_STRIP)
    for i in range(6):
        glColor3f(i / 5.0, 0.5, 1 - i / 5.0)
        glVertex3f(-3 + 1.2 * i, -1.0, -6.0)
        glVertex3f(-3 + 1.2 * i, -2.2, -6.0 + (0.8 if i % 2 else -0.8))
    glEnd()
    glShadeModel(GL_SMOOTH)
    glBegin(GL_POLYGON)
    glColor3f(1, 0, 0)
    for i in range(7):
        a = 2 * math.pi * i / 7
        glVertex3f(0.6 * math.cos(a), 0.6 * math.sin(a) - 1.6, -5.0)
    glEnd()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glEnable(GL_LIGHTING)


def stipple_scene():
    glDisable(GL_LIGHTING)
    glEnable(GL_LINE_STIPPLE)
    patterns = [(1, 0x0101), (1, 0x00FF), (2, 0x1C47), (3, 0xAAAA), (1, 0xF0F0)]
    for k, (factor, pattern) in enumerate(patterns):
        glLineStipple(factor, pattern)
        glColor3f(1.0, 0.3 + 0.15 * k, 0.2)
        glBegin(GL_LINE_STRIP)
        for i in range(7):
            glVertex3f(-3.2 + i, 2.0 - k * 0.8 + (0.3 if i % 2 else 0.0), -6.0)
        glEnd()
    glLineStipple(2, 0x0F0F)
    glLineWidth(3.0)
    glColor3f(0.4, 0.8, 1.0)
    glBegin(GL_LINE_LOOP)
    for i in range(5):
        a = 2 * math.pi * i / 5 + 0.3
        glVertex3f(2.6 + 0.8 * math.cos(a), -1.6 + 0.8 * math.sin(a), -6.0)
    glEnd()
    glBegin(GL_LINES)
    glVertex3f(-3.0, -2.4, -6.0)
    glVertex3f(1.0, -1.9, -6.0)
    glVertex3f(-3.0, -1.4, -6.0)
    glVertex3f(1.0, -1.4, -6.0)
    glEnd()
    glLineWidth(1.0)
    glDisable(GL_LINE_STIPPLE)
    glEnable(GL_LIGHTING)


def pixels_scene():
    glDisable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -6.0)
    glutSolidCube(2.0)                          # something for the depth test to hide behind
    glPopMatrix()
    glColor3f(1.0, 0.9, 0.2)
    glRasterPos3f(-2.5, 1.5, -6.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for i in range(6):
        glBitmap(16, 16, 0.0, 0.0, 20.0, 0.0, CHECKER)
    glColor3f(0.2, 1.0, 0.4)
    glRasterPos3f(-1.9, -1.2, -4.0)
    for i in range(5):
        glBitmap(8, 8, 4.0, 0.0, 12.0, 3.0, ARROW)
    w, h = 24, 16
    rgb = bytes((x * 10) % 256 if c == 0 else (y * 16) % 256 if c == 1 else 128
                for y in range(h) for x in range(w) for c in range(3))
    glRasterPos3f(0.8, -1.8, -5.0)
    glDrawPixels(w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glPixelZoom(2.0, 1.5)
    glRasterPos3f(1.2, 0.4, -5.0)
    glDrawPixels(w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glPixelZoom(1.0, 1.0)
    lum = bytes((x * 37 + y * 11) % 256 for y in range(10) for x in range(30))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    lum2 = b"".join(lum[r * 30:(r + 1) * 30] for r in range(10))
    glRasterPos3f(-2.6, -0.2, -5.0)
    glDrawPixels(30, 10, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum2)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    glRasterPos3f(50.0, 0.0, -5.0)              # outside the view: the raster position is invalid
    glDrawPixels(w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glEnable(GL_LIGHTING)


def lists_scene():
    base = glGenLists(3)
    glNewList(base, GL_COMPILE)                  # a sphere in the current colour material
    glutSolidSphere(0.5, 16, 12)
    glEndList()
    glNewList(base + 1, GL_COMPILE)              # nested call, attribute push and a glColor
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glColor3f(0.9, 0.3, 0.1)
    glTranslatef(0.0, 0.0, 0.0)
    glCallList(base)
    glPopAttrib()
    glEndList()
    glEnable(GL_COLOR_MATERIAL)
    glColor3f(0.2, 0.4, 0.9)
    glPushMatrix()
    glTranslatef(-2.4, 1.0, -6.0)
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE)  # drawn now and again below
    glCallList(base)
    glTranslatef(1.2, 0.0, 0.0)
    glCallList(base + 1)
    glTranslatef(1.2, 0.0, 0.0)
    glCallList(base)
    glEndList()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-2.4, -1.0, -6.0)
    glListBase(base)
    glCallLists([0, 1, 0])                       # offsets from the list base
    glTranslatef(1.2, 0.0, 0.0)
    glCallList(base + 2)
    glPopMatrix()
    glDisable(GL_COLOR_MATERIAL)
    glDeleteLists(base, 3)


SCENES = [lambda: fog_scene([GL_LINEAR]), lambda: fog_scene([GL_EXP, GL_EXP2]), clip_scene,
          polygon_mode_scene, stipple_scene, pixels_scene, lists_scene]


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    SCENES[scene]()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global scene
    if key == b"n":
        scene = (scene + 1) % len(SCENES)
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"features")
    glClearColor(0.1, 0.1, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.5, 0.3, 1.0))
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
