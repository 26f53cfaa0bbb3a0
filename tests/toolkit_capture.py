"""Frame-by-frame capture of a pygame or glfw program, on softgl or on the real toolkit + Mesa.

    python -m tests.toolkit_capture --side softgl --frames N --keys KEYS --output f.npz PROG.py
    python -m tests.toolkit_capture --side mesa   --frames N --keys KEYS --output f.npz PROG.py

``softgl``: the program runs through softgl.run.run (what ``softgl run`` runs), every frame
kept.  ``mesa``: the same program on real pygame (SDL's X11 driver, an OPENGL display) or real
glfw, with PyOpenGL on Mesa's GLX (llvmpipe) under Xvfb; only the session logic of
softgl.toolkits is reused -- the same virtual clock, the same --keys before frames 2, 3, ...,
the same QUIT / window_should_close after the last frame -- and each frame is read back from
the back buffer at its flip / swap_buffers, before the real swap.  Both sides write an .npz of
(N, H, W, 3) uint8 frames, top row first.  The Mesa side needs DISPLAY, LIBGL_ALWAYS_SOFTWARE=1
and PYOPENGL_PLATFORM=glx.
"""
import argparse
import os
import runpy
import sys

import numpy as np


def read_back_buffer(GL, width, height, double=True):
    GL.glFinish()
    GL.glReadBuffer(GL.GL_BACK if double else GL.GL_FRONT)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()


def mesa_servers(session):
    """The pygame and glfw servers of softgl.toolkits with Mesa's contexts under them."""
    from OpenGL import GL
    from softgl.toolkits import glfw as tk_glfw, pygame as tk_pygame

    class MesaPygameDisplay:
        def __init__(self, server, surface, width, height, depth, stencil):
            self.server, self.surface = server, surface

        def resize(self, surface, width, height):
            self.surface = surface

        def make_current(self):
            pass

        def image(self):
            w, h = self.surface.get_size()
            return read_back_buffer(GL, w, h)

        def present(self, image):
            self.server.real.flip()

    class MesaPygameServer(tk_pygame.PygameServer):
        display_class = MesaPygameDisplay

        def prepare_environment(self):
            pass

        def open_surface(self, size, flags, depth, display, vsync):
            return self.real.set_mode(size, flags, depth, display, vsync)

        def gl_get_attribute(self, flag):
            return self.real.gl_get_attribute(flag)

    class MesaGlfwContext:
        def __init__(self, server, handle, width, height):
            self.server, self.handle = server, handle
            self.width, self.height = width, height

        def make_current(self):
            self.server.originals["make_context_current"](self.handle)

        def image(self):
            return read_back_buffer(GL, self.width, self.height)

        def present(self, image):
            self.server.originals["swap_buffers"](self.handle)

        def resize(self, width, height):
            self.width, self.height = width, height

    class MesaGlfwServer(tk_glfw.GlfwServer):
        def terminate(self):
            super().terminate()
            self.originals["terminate"]()

        def window_hint(self, hint, value):
            super().window_hint(hint, value)
            self.originals["window_hint"](hint, value)

        initialized = False

        def init(self):
            self.initialized = bool(self.originals["init"]())
            return self.initialized

        def default_window_hints(self):
            super().default_window_hints()
            if self.initialized:                 # before glfw.init it is a GLFW error
                self.originals["default_window_hints"]()

        def new_context(self, width, height, title, hints):
            handle = self.originals["create_window"](width, height, title, None, None)
            if not handle:
                raise RuntimeError("glfw could not create a Mesa window")
            return MesaGlfwContext(self, handle, width, height)

        def destroy_window(self, window):
            super().destroy_window(window)
            self.originals["destroy_window"](window.context.handle)

        def make_context_current(self, window):
            self.current = window
            if window is not None:
                window.context.make_current()

    return (tk_pygame.hook_entries(session, MesaPygameServer),
            tk_glfw.hook_entries(session, MesaGlfwServer))


def run_mesa(program, args, frames, keys, fps, collect):
    from softgl import toolkits
    from softgl.toolkits import FramesDone, Session
    session = Session(frames, keys, None, fps, collect, False)
    (_, pygame_patches), (_, glfw_patches) = mesa_servers(session)
    toolkits.install_hook(toolkits.ImportHook({**pygame_patches, **glfw_patches}))
    sys.argv = [program, *args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(program)))
    try:
        runpy.run_path(program, run_name="__main__")
    except (SystemExit, FramesDone):
        pass


def run_softgl(program, args, frames, keys, fps, collect):
    from softgl.run import run
    status, _ = run(program, args, frames=frames, keys=keys, fps=fps, progress=False,
                    on_frame=collect)
    if status:
        sys.exit(status)


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--side", choices=("softgl", "mesa"), required=True)
    p.add_argument("--frames", type=int, default=1)
    p.add_argument("--keys", default="")
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--output", required=True)
    p.add_argument("program")
    p.add_argument("args", nargs=argparse.REMAINDER)
    a = p.parse_args(argv)
    from softgl.glut.window import parse_keys
    frames = []
    collect = lambda index, image: frames.append(np.ascontiguousarray(image[..., :3]))  # noqa: E731
    if a.side == "mesa":
        os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
        run_mesa(a.program, a.args, a.frames, parse_keys(a.keys), a.fps, collect)
    else:
        run_softgl(a.program, a.args, a.frames, parse_keys(a.keys), a.fps, collect)
    np.savez_compressed(a.output, frames=np.stack(frames) if frames else
                        np.zeros((0, 1, 1, 3), np.uint8))


if __name__ == "__main__":
    main()
