"""A glfw program in the C style (``from glfw.GLFW import *``) drawing a NumPy mesh with vertex
arrays (glVertexPointer / glColorPointer / glDrawElements), with 8 stencil bits asked for by
window hint and used to cut a hole; a char callback switches between fill and lines (w) and
pauses the wave (p)."""
import numpy as np
from glfw.GLFW import *
from OpenGL.GL import *
from OpenGL.GLU import *

N = 24
mode = {"wire": False, "paused": False, "t": 0.0}


def grid():
    u, v = np.meshgrid(np.linspace(-1, 1, N), np.linspace(-1, 1, N))
    idx = []
    for j in range(N - 1):
        for i in range(N - 1):
            a = j * N + i
            idx += [a, a + 1, a + N + 1, a, a + N + 1, a + N]
    return u.ravel(), v.ravel(), np.array(idx, dtype=np.uint32)


def on_char(window, codepoint):
    ch = chr(codepoint)
    if ch == "w":
        mode["wire"] = not mode["wire"]
    elif ch == "p":
        mode["paused"] = not mode["paused"]


def main():
    glfwInit()
    glfwWindowHint(GLFW_STENCIL_BITS, 8)
    glfwWindowHint(GLFW_DEPTH_BITS, 24)
    window = glfwCreateWindow(280, 280, "arrays", None, None)
    glfwMakeContextCurrent(window)
    glfwSetCharCallback(window, on_char)
    u, v, indices = grid()
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(50, 1.0, 0.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    last = glfwGetTime()
    while not glfwWindowShouldClose(window):
        now = glfwGetTime()
        if not mode["paused"]:
            mode["t"] += now - last
        last = now
        t = mode["t"]
        z = 0.25 * np.sin(3.0 * u + 2.0 * t) * np.cos(2.0 * v + t)
        vertices = np.stack([u, v, z], axis=1).astype(np.float32)
        colors = np.stack([0.5 + u / 2, 0.5 + v / 2, 0.5 + 2 * z], axis=1).clip(0, 1)
        colors = colors.astype(np.float32)

        glClearColor(0.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        glLoadIdentity()
        glEnable(GL_STENCIL_TEST)                # a diamond-shaped hole, marked in the stencil
        glStencilFunc(GL_ALWAYS, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glDepthMask(GL_FALSE)
        glBegin(GL_QUADS)
        glVertex3f(0.0, -0.3, -2.0)
        glVertex3f(0.3, 0.0, -2.0)
        glVertex3f(0.0, 0.3, -2.0)
        glVertex3f(-0.3, 0.0, -2.0)
        glEnd()
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glDepthMask(GL_TRUE)
        glStencilFunc(GL_NOTEQUAL, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

        gluLookAt(0, -2.2, 1.6, 0, 0, 0, 0, 0, 1)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if mode["wire"] else GL_FILL)
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, vertices)
        glColorPointer(3, GL_FLOAT, 0, colors)
        glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_INT, indices)
        glDisableClientState(GL_COLOR_ARRAY)
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisable(GL_STENCIL_TEST)

        glfwSwapBuffers(window)
        glfwPollEvents()
    glfwTerminate()


if __name__ == "__main__":
    main()
