"""pyopengltk's example, made a lit, animated scene with keyboard control: an OpenGLFrame
subclass with initgl / redraw, animate = 1, and key bindings on the root window (arrows turn
the view, l toggles the light, ESC quits)."""
import math
import tkinter as tk

from OpenGL import GL, GLU
from pyopengltk import OpenGLFrame


class AppOgl(OpenGLFrame):
    yaw = 0.0
    lit = True

    def initgl(self):
        GL.glViewport(0, 0, self.width, self.height)
        GL.glClearColor(0.1, 0.12, 0.18, 1.0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GLU.gluPerspective(40.0, self.width / float(self.height), 1.0, 30.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        self.quadric = GLU.gluNewQuadric()
        self.nframes = 0

    def redraw(self):
        self.nframes += 1
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        (GL.glEnable if self.lit else GL.glDisable)(GL.GL_LIGHTING)
        GL.glLoadIdentity()
        GLU.gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0)
        GL.glRotatef(self.yaw, 0, 1, 0)
        GL.glPushMatrix()
        GL.glRotatef(self.nframes * 6.0, 0, 1, 0)
        GL.glTranslatef(1.4, 0, 0)
        GL.glColor3f(0.9, 0.4, 0.2)
        GLU.gluSphere(self.quadric, 0.6, 20, 14)
        GL.glPopMatrix()
        GL.glColor3f(0.3, 0.7, 0.9)
        GL.glPushMatrix()
        GL.glRotatef(-90, 1, 0, 0)
        GLU.gluCylinder(self.quadric, 0.5, 0.0, 1.5 + 0.3 * math.sin(self.nframes / 3.0), 18, 3)
        GL.glPopMatrix()


def on_key(event):
    if event.keysym == "Left":
        app.yaw -= 20
    elif event.keysym == "Right":
        app.yaw += 20
    elif event.keysym == "l":
        app.lit = not app.lit
    elif event.keysym == "Escape":
        root.destroy()


if __name__ == "__main__":
    root = tk.Tk()
    root.title("pyopengltk")
    app = AppOgl(root, width=320, height=240)
    app.pack(fill=tk.BOTH, expand=tk.YES)
    root.bind("<Key>", on_key)
    app.animate = 1
    app.mainloop()
