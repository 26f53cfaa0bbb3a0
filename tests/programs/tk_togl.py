"""The Togl-style widget of OpenGL.Tk, as PyOpenGL's old Tk demos use it: ``Opengl(width=...,
height=..., double=1, depth=1)`` with a ``redraw`` function, the widget's own camera (set_eyepoint,
set_background) and basic_lighting; a button row of plain Tk widgets beside it.  The keys r, g
and b set the background; z zooms in."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.Tk import *


def redraw(o):
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.6, 0.9, 1.0))
    gluSphere(quadric, 1.0, 24, 16)
    glPushMatrix()
    glTranslatef(1.6, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.7, 0.2, 1.0))
    gluCylinder(quadric, 0.3, 0.3, 1.0, 16, 2)
    glPopMatrix()


def on_key(event):
    if event.char == "r":
        o.set_background(0.6, 0.1, 0.1)
    elif event.char == "g":
        o.set_background(0.1, 0.5, 0.1)
    elif event.char == "b":
        o.set_background(0.1, 0.1, 0.5)
    elif event.char == "z":
        o.set_eyepoint(o.distance * 0.8)


frame = Frame()
frame.pack(side="top")
Button(frame, text="Quit", command=frame.quit).pack(side="left")
o = Opengl(width=300, height=240, double=1, depth=1)
o.redraw = redraw
quadric = gluNewQuadric()
o.set_eyepoint(12.0)
o.set_background(0.0, 0.0, 0.0)
o.pack(side="top", expand=1, fill="both")
o.bind_all("<Key>", on_key)
o.mainloop()
