"""Prints the glfw callbacks it gets (key, char, mouse button, cursor, scroll) and draws a square
where the mouse was last pressed; q closes the window.  For the event tests of softgl run."""
import glfw
from OpenGL.GL import *

glfw.init()
window = glfw.create_window(200, 150, "glfw events", None, None)
glfw.make_context_current(window)
spot = [100.0, 75.0]
seen = set()


def on_key(win, key, scancode, action, mods):
    print("key", key, action, mods, flush=True)
    if key == glfw.KEY_Q and action == glfw.PRESS:
        glfw.set_window_should_close(win, True)


def on_button(win, button, action, mods):
    x, y = glfw.get_cursor_pos(win)
    print("button", button, action, int(x), int(y), flush=True)
    if action == glfw.PRESS:
        spot[:] = [x, y]


def on_cursor(win, x, y):
    if glfw.get_mouse_button(win, glfw.MOUSE_BUTTON_LEFT) == glfw.PRESS and "drag" not in seen:
        seen.add("drag")
        print("drag", int(x), int(y), flush=True)


glfw.set_key_callback(window, on_key)
glfw.set_char_callback(window, lambda win, c: print("char", chr(c), flush=True))
glfw.set_mouse_button_callback(window, on_button)
glfw.set_cursor_pos_callback(window, on_cursor)
glfw.set_scroll_callback(window, lambda win, dx, dy: print("scroll", dx, dy, flush=True))
glMatrixMode(GL_PROJECTION)
glOrtho(0, 200, 150, 0, -1, 1)
while not glfw.window_should_close(window):
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0, 1, 1)
    glRectf(spot[0] - 10, spot[1] - 10, spot[0] + 10, spot[1] + 10)
    glfw.swap_buffers(window)
    glfw.poll_events()
print("closed", flush=True)
glfw.terminate()
