"""The glfw package's first example, with the triangle of every legacy-GL tutorial: a window, a
current context, and a loop of clear / draw / swap_buffers / poll_events until the window
should close; the triangle turns with glfw.get_time()."""
import glfw
from OpenGL.GL import *


def main():
    if not glfw.init():
        return
    window = glfw.create_window(320, 240, "Hello World", None, None)
    if not window:
        glfw.terminate()
        return
    glfw.make_context_current(window)

    while not glfw.window_should_close(window):
        width, height = glfw.get_framebuffer_size(window)
        ratio = width / float(height)
        glViewport(0, 0, width, height)
        glClear(GL_COLOR_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-ratio, ratio, -1, 1, 1, -1)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glRotatef(glfw.get_time() * 50, 0, 0, 1)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0)
        glVertex3f(-0.6, -0.4, 0)
        glColor3f(0, 1, 0)
        glVertex3f(0.6, -0.4, 0)
        glColor3f(0, 0, 1)
        glVertex3f(0, 0.6, 0)
        glEnd()
        glfw.swap_buffers(window)
        glfw.poll_events()

    glfw.terminate()


if __name__ == "__main__":
    main()
