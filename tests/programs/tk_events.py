"""OpenGL.Tk's GLFrame with Tk bindings for keys and the mouse: prints what it gets and draws a
square where the mouse was last pressed; q quits.  For the event tests of softgl run."""
import tkinter

from OpenGL.GL import *
from OpenGL.Tk import GLFrame


class Board(GLFrame):
    spot = (100, 75)

    def redraw(self):
        width, height = self.winfo_width(), self.winfo_height()
        glViewport(0, 0, width, height)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(0, width, height, 0, -1, 1)
        glMatrixMode(GL_MODELVIEW)
        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(1, 0, 1)
        x, y = self.spot
        glRectf(x - 10, y - 10, x + 10, y + 10)


def on_key(event):
    print("key", event.keysym, repr(event.char), flush=True)
    if event.keysym == "q":
        root.destroy()


def on_press(event):
    print("press", event.num, event.x, event.y, flush=True)
    board.spot = (event.x, event.y)
    board.render()


def on_drag(event):
    if not getattr(board, "dragged", False):
        board.dragged = True
        print("drag", event.x, event.y, flush=True)


root = tkinter.Tk()
root.title("tk events")
board = Board(root, width=200, height=150)
board.pack(fill="both", expand=True)
root.bind("<Key>", on_key)
board.bind("<ButtonPress>", on_press)
board.bind("<B1-Motion>", on_drag)
root.mainloop()
print("after mainloop", flush=True)
