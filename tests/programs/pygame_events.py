"""Prints the pygame events it gets (keys, mouse buttons, motion, QUIT) and draws a square
where the mouse last was pressed; q quits.  For the event tests of softgl run."""
import pygame
from OpenGL.GL import *

pygame.init()
pygame.display.set_mode((200, 150), pygame.OPENGL | pygame.DOUBLEBUF)
pygame.display.set_caption("pygame events")
glMatrixMode(GL_PROJECTION)
glOrtho(0, 200, 150, 0, -1, 1)
spot = (100, 75)
moved = False
while True:
    for event in pygame.event.get():
        if event.type == pygame.QUIT:
            print("quit", flush=True)
            raise SystemExit(0)
        if event.type == pygame.KEYDOWN:
            print("keydown", event.key, repr(event.unicode), event.mod & pygame.KMOD_SHIFT != 0,
                  flush=True)
            if event.key == pygame.K_q:
                raise SystemExit(0)
        elif event.type == pygame.KEYUP:
            print("keyup", event.key, flush=True)
        elif event.type == pygame.MOUSEBUTTONDOWN:
            print("mousedown", event.button, *event.pos, flush=True)
            spot = event.pos
        elif event.type == pygame.MOUSEBUTTONUP:
            print("mouseup", event.button, *event.pos, flush=True)
        elif event.type == pygame.MOUSEMOTION and event.buttons[0] and not moved:
            print("drag", *event.pos, flush=True)
            moved = True
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 1, 0)
    glRectf(spot[0] - 10, spot[1] - 10, spot[0] + 10, spot[1] + 10)
    pygame.display.flip()
    pygame.time.Clock().tick(60)
