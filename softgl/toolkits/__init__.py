"""The window toolkits ``softgl run`` serves besides GLUT: pygame, glfw and Tk.

Each toolkit stays the real package; only its GL-facing part is served by softgl, by patching
the real module right after the program imports it (an import hook, so that a GLUT program
never pays for importing pygame):

- ``pygame``: ``display.set_mode(..., OPENGL)`` makes a softgl context, ``display.flip`` is a
  frame, the event queue gets the ``--keys`` and a QUIT, ``time`` runs on the virtual clock
  (softgl.toolkits.pygame);
- ``glfw``: windows, contexts, input and time (softgl.toolkits.glfw);
- Tk: ``OpenGL.Tk``'s widgets and ``pyopengltk.OpenGLFrame`` draw into softgl contexts, and
  ``mainloop`` and ``after`` run on the virtual clock (softgl.toolkits.tk).

A :class:`Session` holds what a run asked for (frames, keys, size, fps, the frame sink, window
or not) and the virtual clock they all share.
"""
import importlib.abc
import importlib.machinery
import importlib.util
import inspect
import sys
import time

from ..context import Context
from ..glut import constants as G


class FramesDone(BaseException):
    """Raised at a frame past the requested ones (a program that ignores QUIT or
    window_should_close): ``softgl run`` ends the program cleanly, its last frame kept.
    A BaseException, so that a program's ``except Exception`` does not swallow it."""


class Session:
    """What a ``softgl run`` of a toolkit program asked for, and its virtual clock.

    Headless, a frame is a buffer swap (``pygame.display.flip``, ``glfw.swap_buffers``; for
    Tk a step of its main loop); the clock reads ``frames swapped * 1000 / fps`` ms, so a run is
    reproducible.  Under ``--window`` the clock is real time and the frames go on until the
    window is closed.
    """

    def __init__(self, frames=1, keys=(), size=None, fps=30.0, on_frame=None, window=False):
        self.keys = list(keys)
        self.frames = max(frames, len(self.keys) + 1)
        self.size = size
        self.fps = float(fps)
        self.on_frame = on_frame
        self.window = window
        self.swaps = 0
        self.delivered = -1            # index of the last key handed out
        self.error = None              # an exception a toolkit caught on the program's behalf
        self._start = time.perf_counter()

    @property
    def step_ms(self):
        return 1000.0 / self.fps

    def now_ms(self):
        """The clock: virtual (frames * step) headless, real under --window."""
        if self.window:
            return (time.perf_counter() - self._start) * 1000.0
        return self.swaps * self.step_ms

    @property
    def finished(self):
        """All requested frames are done (never, under --window)."""
        return not self.window and self.swaps >= self.frames

    def swap(self, image):
        """One frame: hand ``image`` ((H, W, 4) uint8, top row first) to the sink.  Past the
        requested frames, end the run instead (FramesDone)."""
        if self.finished:
            raise FramesDone()
        if self.on_frame is not None:
            self.on_frame(self.swaps, image)
        self.swaps += 1

    def pending_key(self):
        """The key due before the frame about to be drawn (key i before frame i + 2), handed
        out once; None when there is none (always None under --window)."""
        index = self.swaps - 1
        if self.window or index < 0 or index >= len(self.keys) or index <= self.delivered:
            return None
        self.delivered = index
        return self.keys[index]


def make_context(width, height, depth=24, stencil=8):
    """A softgl context; ``depth`` / ``stencil`` bits are passed when softgl.Context takes them
    (0 asks for no such buffer)."""
    params = inspect.signature(Context).parameters
    kw = {name: bits for name, bits in (("depth", depth), ("stencil", stencil))
          if name in params}
    return Context(int(width), int(height), **kw)


# --- keys: softgl run's --keys (as softgl.glut.window.parse_keys gives them) ---------------------
# as characters for bytes keys, and names for GLUT's special keys, which each toolkit maps
SPECIAL_NAMES = {G.GLUT_KEY_LEFT: "LEFT", G.GLUT_KEY_RIGHT: "RIGHT", G.GLUT_KEY_UP: "UP",
                 G.GLUT_KEY_DOWN: "DOWN", G.GLUT_KEY_PAGE_UP: "PAGE_UP",
                 G.GLUT_KEY_PAGE_DOWN: "PAGE_DOWN", G.GLUT_KEY_HOME: "HOME",
                 G.GLUT_KEY_END: "END", G.GLUT_KEY_INSERT: "INSERT",
                 **{getattr(G, f"GLUT_KEY_F{i}"): f"F{i}" for i in range(1, 13)}}
CONTROL_NAMES = {b"\x1b": "ESCAPE", b"\r": "ENTER", b"\t": "TAB", b"\x08": "BACKSPACE",
                 b"\x7f": "DELETE"}


# US-keyboard shifted characters and the key they are typed with
SHIFTED = {"!": "1", "@": "2", "#": "3", "$": "4", "%": "5", "^": "6", "&": "7", "*": "8",
           "(": "9", ")": "0", "_": "-", "+": "=", "{": "[", "}": "]", "|": "\\", ":": ";",
           '"': "'", "<": ",", ">": ".", "?": "/", "~": "`"}
# Tk's keysyms of the keys --keys names (under --window, the Tk viewer reports keysyms)
TK_KEYSYMS = {"Escape": "ESCAPE", "Return": "ENTER", "KP_Enter": "ENTER", "Tab": "TAB",
              "BackSpace": "BACKSPACE", "Delete": "DELETE", "Left": "LEFT", "Right": "RIGHT",
              "Up": "UP", "Down": "DOWN", "Prior": "PAGE_UP", "Next": "PAGE_DOWN",
              "Home": "HOME", "End": "END", "Insert": "INSERT", "space": " ",
              **{f"F{i}": f"F{i}" for i in range(1, 13)}}


def key_name(key):
    """``(name, char)``: ("a", "a"), ("A", "A"), ("ESCAPE", None), ("LEFT", None), ...  A
    printable key's name is its character."""
    if isinstance(key, bytes):
        if key in CONTROL_NAMES:
            return CONTROL_NAMES[key], None
        ch = key.decode("latin-1")
        return ch, ch
    return SPECIAL_NAMES[key], None


# --- the import hook ----------------------------------------------------------------------------
class _Loader(importlib.abc.Loader):
    """Runs the real module's loader, then patches the module."""

    def __init__(self, real, patch):
        self.real, self.patch = real, patch

    def create_module(self, spec):
        return self.real.create_module(spec)

    def exec_module(self, module):
        self.real.exec_module(module)
        self.patch(module)


class _ServedLoader(importlib.abc.Loader):
    """Builds a module softgl serves in place of a real one."""

    def __init__(self, build):
        self.build = build

    def create_module(self, spec):
        return None

    def exec_module(self, module):
        self.build(module)


class ImportHook(importlib.abc.MetaPathFinder):
    """``patches``: module name -> f(module) run after the real module is imported;
    ``served``: module name -> f(module) that fills a module softgl provides instead;
    ``paths``: module name -> where to look for the real one (instead of its parent's path)."""

    def __init__(self, patches=None, served=None, paths=None):
        self.patches = dict(patches or {})
        self.served = dict(served or {})
        self.paths = dict(paths or {})

    def find_spec(self, name, path=None, target=None):
        if name in self.served:
            return importlib.util.spec_from_loader(name, _ServedLoader(self.served[name]),
                                                   is_package=True)
        if name not in self.patches:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, self.paths.get(name, path))
        if spec is None or spec.loader is None:
            return None
        spec.loader = _Loader(spec.loader, self.patches[name])
        return spec


def install_hook(hook):
    """Put ``hook`` first on sys.meta_path; modules it patches that are already imported are
    patched now."""
    sys.meta_path.insert(0, hook)
    for name, patch in hook.patches.items():
        if name in sys.modules:
            patch(sys.modules[name])


def remove_hook(hook):
    if hook in sys.meta_path:
        sys.meta_path.remove(hook)
