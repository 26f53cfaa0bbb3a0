"""A lit, animated glfw scene with keyboard control: window hints for the depth buffer, a key
callback (ESC closes, l toggles the light, f the shade model, +/- zoom) and get_key polling of
the arrow keys, a framebuffer-size callback, and time from glfw.get_time()."""
import math

import glfw
from OpenGL.GL import *
from OpenGL.GLU import *

state = {"yaw": 30.0, "pitch": 20.0, "distance": 7.0, "light": True, "smooth": True}


def on_key(window, key, scancode, action, mods):
    if action != glfw.PRESS:
        return
    if key == glfw.KEY_ESCAPE:
        glfw.set_window_should_close(window, True)
    elif key == glfw.KEY_L:
        state["light"] = not state["light"]
    elif key == glfw.KEY_F:
        state["smooth"] = not state["smooth"]
    elif key == glfw.KEY_EQUAL and mods & glfw.MOD_SHIFT:
        state["distance"] -= 1.0
    elif key == glfw.KEY_MINUS:
        state["distance"] += 1.0


def on_resize(window, width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / float(max(height, 1)), 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def setup():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 0.9, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.25, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0)
    glClearColor(0.15, 0.15, 0.2, 1.0)


def torus(r_major, r_minor, rings, sides):
    for i in range(rings):
        a0, a1 = 2 * math.pi * i / rings, 2 * math.pi * (i + 1) / rings
        glBegin(GL_QUAD_STRIP)
        for j in range(sides + 1):
            b = 2 * math.pi * j / sides
            for a in (a1, a0):
                nx, ny, nz = math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), math.sin(b)
                glNormal3f(nx, ny, nz)
                glVertex3f((r_major + r_minor * math.cos(b)) * math.cos(a),
                           (r_major + r_minor * math.cos(b)) * math.sin(a), r_minor * math.sin(b))
        glEnd()


def draw(window, quadric):
    t = glfw.get_time()
    if glfw.get_key(window, glfw.KEY_LEFT) == glfw.PRESS:
        state["yaw"] -= 20.0
    if glfw.get_key(window, glfw.KEY_RIGHT) == glfw.PRESS:
        state["yaw"] += 20.0
    if glfw.get_key(window, glfw.KEY_UP) == glfw.PRESS:
        state["pitch"] += 15.0
    (glEnable if state["light"] else glDisable)(GL_LIGHT0)
    glShadeModel(GL_SMOOTH if state["smooth"] else GL_FLAT)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0, state["distance"], 0, 0, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    glRotatef(state["pitch"], 1, 0, 0)
    glRotatef(state["yaw"], 0, 1, 0)

    glPushMatrix()
    glRotatef(t * 90.0, 0, 1, 0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.4, 0.1, 1.0))
    torus(1.2, 0.35, 24, 12)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
    gluSphere(quadric, 0.6 + 0.1 * math.sin(t * 3.0), 20, 14)
    glPopMatrix()


def main():
    if not glfw.init():
        raise SystemExit("glfw.init failed")
    glfw.window_hint(glfw.DEPTH_BITS, 24)
    glfw.window_hint(glfw.RESIZABLE, glfw.TRUE)
    window = glfw.create_window(300, 240, "lit torus", None, None)
    if not window:
        glfw.terminate()
        raise SystemExit("no window")
    glfw.make_context_current(window)
    glfw.swap_interval(1)
    glfw.set_key_callback(window, on_key)
    glfw.set_framebuffer_size_callback(window, on_resize)
    setup()
    on_resize(window, *glfw.get_framebuffer_size(window))
    quadric = gluNewQuadric()
    while not glfw.window_should_close(window):
        draw(window, quadric)
        glfw.swap_buffers(window)
        glfw.poll_events()
    glfw.destroy_window(window)
    glfw.terminate()


main()
