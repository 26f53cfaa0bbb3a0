"""OpenGL.Tk's GLFrame, as its documentation writes it: a subclass with initgl / reshape / redraw,
animated with startAnimation and an ``after`` timer that changes the colour every 100 ms, and
a label under it.  Space pauses the animation."""
import tkinter

from OpenGL.GL import *
from OpenGL.Tk import GLFrame


class Spinner(GLFrame):
    angle = 0.0
    hue = 0

    def initgl(self):
        glClearColor(0.2, 0.3, 0.3, 1.0)
        glShadeModel(GL_SMOOTH)

    def reshape(self, width, height):
        glViewport(0, 0, width, height)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-width / float(height), width / float(height), -1, 1, -1, 1)
        glMatrixMode(GL_MODELVIEW)

    def redraw(self):
        self.angle += 9.0
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glRotatef(self.angle, 0, 0, 1)
        c = [(1, 0.3, 0.3), (0.3, 1, 0.3), (0.3, 0.3, 1)][self.hue % 3]
        glBegin(GL_QUADS)
        glColor3f(*c)
        glVertex2f(-0.5, -0.5)
        glColor3f(1, 1, 1)
        glVertex2f(0.5, -0.5)
        glColor3f(*c)
        glVertex2f(0.5, 0.5)
        glColor3f(0, 0, 0)
        glVertex2f(-0.5, 0.5)
        glEnd()


def next_hue():
    spinner.hue += 1
    root.after(100, next_hue)


def toggle(event):
    if spinner.animate:
        spinner.stopAnimation()
        spinner.animate = 0
    else:
        spinner.startAnimation(30)


root = tkinter.Tk()
root.title("GLFrame")
spinner = Spinner(root, width=240, height=200)
spinner.pack(fill="both", expand=True)
tkinter.Label(root, text="space pauses").pack()
root.bind("<space>", toggle)
spinner.startAnimation(30)
root.after(100, next_hue)
root.mainloop()
