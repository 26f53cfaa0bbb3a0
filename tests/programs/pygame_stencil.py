"""A pygame program that asks for its buffers with gl_set_attribute (24-bit depth, 8-bit
stencil) and draws a mirrored teapot-free scene: a floor marked in the stencil buffer, the
scene reflected in it, then the scene itself.  It polls events one at a time with
pygame.event.poll(), reads the buffer sizes back with gl_get_attribute, and counts frames with
Clock.tick() like a game loop; q quits."""
import pygame
from pygame.locals import *

from OpenGL.GL import *
from OpenGL.GLU import *


def pyramid():
    glBegin(GL_TRIANGLES)
    apex = (0.0, 1.0, 0.0)
    base = ((-0.6, 0.0, -0.6), (0.6, 0.0, -0.6), (0.6, 0.0, 0.6), (-0.6, 0.0, 0.6))
    colors = ((1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.2, 1), (1, 1, 0.2))
    for i in range(4):
        glColor3fv(colors[i])
        glVertex3fv(apex)
        glVertex3fv(base[i])
        glVertex3fv(base[(i + 1) % 4])
    glEnd()


def floor():
    glBegin(GL_QUADS)
    glVertex3f(-2, 0, -2)
    glVertex3f(-2, 0, 2)
    glVertex3f(2, 0, 2)
    glVertex3f(2, 0, -2)
    glEnd()


pygame.init()
pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
pygame.display.gl_set_attribute(pygame.GL_STENCIL_SIZE, 8)
pygame.display.set_mode((256, 256), OPENGL | DOUBLEBUF)
print("depth", pygame.display.gl_get_attribute(pygame.GL_DEPTH_SIZE),
      "stencil", pygame.display.gl_get_attribute(pygame.GL_STENCIL_SIZE))
glMatrixMode(GL_PROJECTION)
gluPerspective(50, 1.0, 0.5, 20)
glMatrixMode(GL_MODELVIEW)
glEnable(GL_DEPTH_TEST)
clock = pygame.time.Clock()
angle = 0.0
frames = 0
done = False
while not done:
    event = pygame.event.poll()
    while event.type != NOEVENT:
        if event.type == QUIT or (event.type == KEYDOWN and event.key == K_q):
            done = True
        event = pygame.event.poll()
    if done:
        break
    glClearColor(0.05, 0.05, 0.1, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 2.2, 4.5, 0, 0, 0, 0, 1, 0)
    glRotatef(angle, 0, 1, 0)

    glEnable(GL_STENCIL_TEST)                    # the floor marks its pixels with 1
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    floor()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)

    glStencilFunc(GL_EQUAL, 1, 0xFF)             # the reflection, only on the floor
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glPushMatrix()
    glScalef(1, -1, 1)
    glFrontFace(GL_CW)
    pyramid()
    glFrontFace(GL_CCW)
    glPopMatrix()
    glDisable(GL_STENCIL_TEST)

    glEnable(GL_BLEND)                           # the floor, over its reflection
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(0.6, 0.6, 0.7, 0.6)
    floor()
    glDisable(GL_BLEND)
    pyramid()

    pygame.display.flip()
    clock.tick(60)
    frames += 1
    angle += 360.0 * clock.get_time() / 4000.0  # a turn every four seconds
print("frames", frames)
pygame.quit()
