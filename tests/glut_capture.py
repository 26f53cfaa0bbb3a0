"""The Mesa side of the GLUT differential tests: run a PyOpenGL + GLUT program on real freeglut
and Mesa (GLX, llvmpipe, under Xvfb), driven frame by frame exactly as ``softgl run`` drives it.

    python -m tests.glut_capture --frames N --keys KEYS --output last.png PROGRAM.py

The program's windows, buffers (its display mode), shapes and fonts are freeglut's; its main
loop is softgl.glut's (callbacks kept by softgl, the same virtual clock, keys and frame order:
a frame at each glutSwapBuffers, or glFlush in a single-buffered window), so both sides render
the same frames.  With ``--freeglut-loop`` the program runs on freeglut's own glutMainLoop
instead (real time, no keys): the Nth frame it presents is saved and the process ends there.
Needs DISPLAY (an X server: Xvfb) and LIBGL_ALWAYS_SOFTWARE=1.
"""
import argparse
import os
import runpy
import sys
import types

import numpy as np


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--frames", type=int, default=1)
    p.add_argument("--keys", default="")
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--output", required=True)
    p.add_argument("--freeglut-loop", action="store_true")
    p.add_argument("program")
    p.add_argument("args", nargs=argparse.REMAINDER)
    a = p.parse_args(argv)
    os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
    if a.freeglut_loop:
        return freeglut_loop(a)

    from OpenGL import GL, GLUT
    from softgl.glut import api, window as W
    # freeglut's own functions, before the loop's are swapped in below
    real = types.SimpleNamespace(**{n: getattr(GLUT, n) for n in dir(GLUT)
                                    if n.startswith(("glut", "GLUT_"))})

    class MesaContext:
        def __init__(self, win):
            self.win = win

        def make_current(self):
            real.glutSetWindow(self.win.id)

        def image(self):
            w, h = self.win.width, self.win.height
            GL.glFinish()
            GL.glReadBuffer(GL.GL_BACK if self.win.mode & real.GLUT_DOUBLE else GL.GL_FRONT)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            return np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()

    class MesaWindow(W.Window):
        def __init__(self, title, size, mode):
            self.width, self.height = size
            self.title, self.mode, self.position = title, mode, (0, 0)
            real.glutInitDisplayMode(mode)
            real.glutInitWindowSize(*size)
            real.glutInitWindowPosition(0, 0)
            self.id = real.glutCreateWindow(title.encode())
            self.context = MesaContext(self)
            self.callbacks, self.menus = {}, {}
            self.redisplay = self.needs_reshape = True
            self.shown = False

    class MesaGlut(W.GlutState):
        def create_window(self, title):
            if not self.initialized:
                real.glutInit([a.program])
                self.initialized = True
            w = MesaWindow(title, self.init_size, self.display_mode)
            self.windows[w.id] = w
            self.make_current(w.id)
            return w.id

        def reshape(self, w):
            first = not w.shown
            w.needs_reshape, w.redisplay, w.shown = False, True, True
            if not self.call(w, "reshape", w.width, w.height):
                self.make_current(w.id)
                GL.glViewport(0, 0, w.width, w.height)
            if first:
                self.call(w, "visibility", int(real.GLUT_VISIBLE))
                self.call(w, "window_status", int(real.GLUT_FULLY_RETAINED))

        def gl_flush(self):
            GL.glFlush()                    # the wrapper below: presents a single-buffered window

        def buffer_bits(self, w):
            real.glutSetWindow(w.id)
            names = {"red": real.GLUT_WINDOW_RED_SIZE, "green": real.GLUT_WINDOW_GREEN_SIZE,
                     "blue": real.GLUT_WINDOW_BLUE_SIZE, "alpha": real.GLUT_WINDOW_ALPHA_SIZE,
                     "depth": real.GLUT_WINDOW_DEPTH_SIZE,
                     "stencil": real.GLUT_WINDOW_STENCIL_SIZE,
                     "accum": real.GLUT_WINDOW_ACCUM_RED_SIZE}
            return {k: real.glutGet(v) for k, v in names.items()}

    state = MesaGlut()
    api.state = state                       # softgl's glut* functions now drive freeglut windows
    frames = {}
    W.config.frames = a.frames
    W.config.keys = W.parse_keys(a.keys)
    W.config.fps = a.fps
    W.config.on_frame = lambda i, img: frames.__setitem__("last", img)
    for name in vars(api):
        if name.startswith("glut") and callable(getattr(api, name)):
            setattr(GLUT, name, getattr(api, name))
    GLUT.glutInit = lambda *args: [a.program, *a.args]
    real_flush = GL.glFlush

    def flush():                            # glFlush: a frame of a single-buffered window
        real_flush()
        w = state.windows.get(state.current)
        if w is not None and not w.mode & real.GLUT_DOUBLE:
            state.present(w)
    GL.glFlush = flush
    sys.argv = [a.program, *a.args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(a.program)))
    try:
        runpy.run_path(a.program, run_name="__main__")
    except (SystemExit, W.LeaveMainLoop):
        pass
    if "last" not in frames and state.windows:
        frames["last"] = state.windows[min(state.windows)].context.image()
    from PIL import Image
    Image.fromarray(np.ascontiguousarray(frames["last"][..., :3])).save(a.output)


def _read_frame(GL, GLUT):
    double = GLUT.glutGet(GLUT.GLUT_WINDOW_DOUBLEBUFFER)
    w, h = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
    GL.glFinish()
    GL.glReadBuffer(GL.GL_BACK if double else GL.GL_FRONT)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(h, w, 3)[::-1].copy()


def freeglut_loop(a):
    """Run the program on freeglut's own main loop; save its a.frames-th frame (or its last, if
    it leaves the loop first) and end the process there."""
    from OpenGL import GL, GLUT
    from PIL import Image
    count = [0]
    real_swap, real_flush = GLUT.glutSwapBuffers, GL.glFlush

    def grab():
        if GLUT.glutGetWindow() != 1:           # frames are the first window's
            return
        count[0] += 1
        Image.fromarray(_read_frame(GL, GLUT)).save(a.output)
        sys.stdout.flush()                       # freeglut may exit() at C level later
        if count[0] >= a.frames:
            os._exit(0)

    def swap():
        if GLUT.glutGet(GLUT.GLUT_WINDOW_DOUBLEBUFFER):
            grab()                               # the back buffer, before it is swapped
            real_swap()
        else:
            real_swap()
            grab()

    def flush():
        real_flush()
        if not GLUT.glutGet(GLUT.GLUT_WINDOW_DOUBLEBUFFER):
            grab()
    GLUT.glutSwapBuffers, GL.glFlush = swap, flush
    sys.argv = [a.program, *a.args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(a.program)))
    try:
        runpy.run_path(a.program, run_name="__main__")
    except SystemExit:
        pass
    if not count[0]:
        raise SystemExit("the program presented no frame")


if __name__ == "__main__":
    main()
