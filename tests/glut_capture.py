"""The Mesa side of the GLUT differential tests: run a PyOpenGL + GLUT program on real freeglut
and Mesa (GLX, llvmpipe, under Xvfb), driven frame by frame exactly as ``softgl run`` drives it.

    python -m tests.glut_capture --frames N --keys KEYS --output last.png PROGRAM.py

The program's windows, shapes and fonts are freeglut's; its main loop is softgl.glut's
(callbacks kept by softgl, the same virtual clock, keys and frame order), so both sides render
the same frames.  Needs DISPLAY (an X server: Xvfb) and LIBGL_ALWAYS_SOFTWARE=1.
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
    p.add_argument("program")
    p.add_argument("args", nargs=argparse.REMAINDER)
    a = p.parse_args(argv)
    os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")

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

    class MesaGlut(W.GlutState):
        def create_window(self, title):
            if not self.initialized:
                real.glutInit([a.program])
                self.initialized = True
            w = MesaWindow(title, self.init_size, self.display_mode | real.GLUT_DEPTH)
            self.windows[w.id] = w
            self.make_current(w.id)
            return w.id

        def reshape(self, w):
            w.needs_reshape = False
            if not self.call(w, "reshape", w.width, w.height):
                self.make_current(w.id)
                GL.glViewport(0, 0, w.width, w.height)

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
    GLUT.glutSwapBuffers = lambda: GL.glFlush()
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


if __name__ == "__main__":
    main()
