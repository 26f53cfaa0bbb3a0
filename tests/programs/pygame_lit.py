"""A lit, animated pygame scene with keyboard control, as pygame + PyOpenGL tutorials write it:
a sphere, a cylinder and a flat-shaded box under two lights, turning with pygame's clock
(Clock.tick, get_ticks); arrows turn the view, +/- zoom, l toggles the second light, s the
shade model, ESC quits."""
import math
import sys

import pygame
from pygame.locals import *

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 320, 240


def init_gl():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.9, 0.8, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.3, 0.9, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.15, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)


def box(s):
    faces = (((0, 0, 1), ((-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s))),
             ((0, 0, -1), ((-s, -s, -s), (-s, s, -s), (s, s, -s), (s, -s, -s))),
             ((1, 0, 0), ((s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s))),
             ((-1, 0, 0), ((-s, -s, -s), (-s, -s, s), (-s, s, s), (-s, s, -s))),
             ((0, 1, 0), ((-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s))),
             ((0, -1, 0), ((-s, -s, -s), (s, -s, -s), (s, -s, s), (-s, -s, s))))
    glBegin(GL_QUADS)
    for normal, quad in faces:
        glNormal3fv(normal)
        for v in quad:
            glVertex3fv(v)
    glEnd()


def draw(quadric, t, yaw, pitch, distance, shade):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0, distance, 0, 0, 0, 0, 1, 0)
    glRotatef(pitch, 1, 0, 0)
    glRotatef(yaw, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (4.0 * math.cos(t), 3.0, 4.0 * math.sin(t), 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-1.0, -0.5, 1.0, 0.0))
    glShadeModel(shade)

    glPushMatrix()
    glTranslatef(-1.3, 0.0, 0.0)
    glColor3f(0.9, 0.3, 0.2)
    gluSphere(quadric, 0.8, 24, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.3, -0.6, 0.0)
    glRotatef(-90, 1, 0, 0)
    glRotatef(math.degrees(t), 0, 0, 1)
    glColor3f(0.2, 0.8, 0.3)
    gluCylinder(quadric, 0.5, 0.3, 1.2, 20, 4)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.0, 1.1, -0.5)
    glRotatef(math.degrees(t) * 2.0, 1, 1, 0)
    glColor3f(0.8, 0.8, 0.2)
    box(0.45)
    glPopMatrix()


def main():
    pygame.init()
    pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
    screen = pygame.display.set_mode((WIDTH, HEIGHT), OPENGL | DOUBLEBUF)
    pygame.display.set_caption("lit scene")
    clock = pygame.time.Clock()
    init_gl()
    reshape(*screen.get_size())
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)

    yaw, pitch, distance = 20.0, 15.0, 8.0
    light1 = True
    shade = GL_SMOOTH
    running = True
    while running:
        for event in pygame.event.get():
            if event.type == QUIT:
                running = False
            elif event.type == KEYDOWN:
                if event.key == K_ESCAPE:
                    running = False
                elif event.key == K_LEFT:
                    yaw -= 15
                elif event.key == K_RIGHT:
                    yaw += 15
                elif event.key == K_UP:
                    pitch -= 10
                elif event.key == K_DOWN:
                    pitch += 10
                elif event.unicode == "+":
                    distance -= 1.0
                elif event.unicode == "-":
                    distance += 1.0
                elif event.key == K_l:
                    light1 = not light1
                    (glEnable if light1 else glDisable)(GL_LIGHT1)
                elif event.key == K_s:
                    shade = GL_FLAT if shade == GL_SMOOTH else GL_SMOOTH
        t = pygame.time.get_ticks() / 1000.0
        draw(quadric, t, yaw, pitch, distance, shade)
        pygame.display.flip()
        clock.tick(30)
    pygame.quit()
    sys.exit()


if __name__ == "__main__":
    main()
