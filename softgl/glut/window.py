"""GLUT's windows, callbacks and main loop, offscreen.

Each GLUT window owns a softgl.Context.  ``glutMainLoop`` is driven by a *driver*: the headless
one here (frames on a virtual clock, keys fed from a list), or the Tk viewer of ``softgl run
--window`` (softgl.viewer).  ``config`` says which, how many frames and what to do with each.
"""
import heapq
import time

from ..context import Context
from . import constants as G

DEFAULT_SIZE = (300, 300)          # GLUT's initial window size
SCREEN_SIZE = (1920, 1080)         # what glutGet(GLUT_SCREEN_WIDTH/HEIGHT) reports


class LeaveMainLoop(Exception):
    """Raised by glutLeaveMainLoop (and on closing the last window) to end the main loop."""


class Config:
    """How glutMainLoop runs.  ``softgl run`` sets it; a plain script gets one frame."""

    def __init__(self):
        self.frames = 1
        self.keys = []             # key events (see parse_keys) delivered before frames 2, 3, ...
        self.size = None           # (w, h) overriding every window's size
        self.fps = 30.0            # virtual clock: each frame advances it by 1000 / fps ms
        self.on_frame = None       # f(index, (H, W, 4) uint8 image), after each displayed frame
        self.driver = None         # None: headless; else a callable(glut_state) that runs the loop
        self.managed = False       # run by softgl run: a program's own loop ends after the frames


config = Config()


class Window:
    def __init__(self, wid, title, size, position, mode):
        self.id = wid
        self.title = title
        self.width, self.height = size
        self.position = position
        self.mode = mode
        self.context = Context(*size)
        self.callbacks = {}
        self.redisplay = True
        self.needs_reshape = True
        self.shown = False
        self.menus = {}

    def resize(self, width, height):
        if (width, height) != (self.width, self.height):
            self.width, self.height = width, height
            self.context.resize(width, height)
        self.needs_reshape = True


class GlutState:
    """Everything GLUT keeps between calls: init values, windows, timers and the clock."""

    def __init__(self):
        self.reset()

    def reset(self):
        self.initialized = False
        self.init_size = DEFAULT_SIZE
        self.init_position = (-1, -1)
        self.display_mode = G.GLUT_RGB | G.GLUT_SINGLE
        self.windows = {}
        self.current = None
        self.next_id = 1
        self.idle = None
        self.timers = []           # heap of (due ms, sequence, func, value)
        self.timer_seq = 0
        self.clock_ms = 0.0        # the virtual clock of the headless driver
        self.real_start = None     # set when a driver runs on real time
        self.menus = {}
        self.next_menu = 1
        self.current_menu = None
        self.modifiers = 0
        self.options = {}
        self.in_main_loop = False
        self.event_frames = 0      # frames rendered by glutMainLoopEvent

    # --- the clock ---------------------------------------------------------------------
    def elapsed_ms(self):
        if self.real_start is not None:
            return (time.perf_counter() - self.real_start) * 1000.0
        return self.clock_ms

    # --- windows -----------------------------------------------------------------------
    def window(self, what="this GLUT call"):
        w = self.windows.get(self.current)
        if w is None:
            raise RuntimeError(f"{what} needs a current window: call glutCreateWindow first")
        return w

    def create_window(self, title):
        size = config.size or self.init_size
        w = Window(self.next_id, title, size, self.init_position, self.display_mode)
        self.windows[w.id] = w
        self.next_id += 1
        self.make_current(w.id)
        return w.id

    def make_current(self, wid):
        w = self.windows.get(wid)
        if w is None:
            raise ValueError(f"there is no GLUT window {wid}")
        self.current = wid
        w.context.make_current()

    def destroy(self, wid):
        w = self.windows.pop(wid, None)
        if w is None:
            return
        if self.current == wid:
            self.current = next(iter(self.windows), None)
            if self.current is not None:
                self.windows[self.current].context.make_current()
        if not self.windows and self.in_main_loop:
            raise LeaveMainLoop()

    # --- callbacks ---------------------------------------------------------------------
    def call(self, w, name, *args):
        """Run window ``w``'s callback ``name`` with ``w`` current; False when there is none."""
        f = w.callbacks.get(name)
        if f is None:
            return False
        self.make_current(w.id)
        f(*args)
        return True

    def reshape(self, w):
        first = not w.shown
        w.needs_reshape = False
        w.shown = True
        if not self.call(w, "reshape", w.width, w.height):
            self.make_current(w.id)
            from ..gl import glViewport
            glViewport(0, 0, w.width, w.height)        # GLUT's default reshape
        if first:                                      # the window has just been mapped
            self.call(w, "visibility", G.GLUT_VISIBLE)
            self.call(w, "window_status", G.GLUT_FULLY_RETAINED)

    def display(self, w):
        w.redisplay = False
        if "display" not in w.callbacks:
            raise RuntimeError(f"no display callback registered for GLUT window {w.id}"
                               " (glutDisplayFunc)")
        self.call(w, "display")

    def fire_timers(self, until_ms):
        """Call every timer due by ``until_ms`` in order of due time; the number fired."""
        fired = 0
        while self.timers and self.timers[0][0] <= until_ms:
            due, _, func, value = heapq.heappop(self.timers)
            self.clock_ms = max(self.clock_ms, due) if self.real_start is None else self.clock_ms
            func(value)
            fired += 1
        return fired

    def add_timer(self, msecs, func, value):
        self.timer_seq += 1
        heapq.heappush(self.timers, (self.elapsed_ms() + max(msecs, 0), self.timer_seq, func, value))

    def run_idle(self):
        if self.idle is not None:
            if self.current not in self.windows and self.windows:
                self.make_current(next(iter(self.windows)))
            self.idle()
            return True
        return False

    # --- the headless main loop ---------------------------------------------------------
    def main_loop(self):
        if not self.windows:
            raise RuntimeError("glutMainLoop needs a window: call glutCreateWindow first")
        self.in_main_loop = True
        try:
            if config.driver is not None:
                config.driver(self)
            else:
                self._headless()
        except LeaveMainLoop:
            pass
        finally:
            self.in_main_loop = False

    def _headless(self):
        keys = list(config.keys)
        frames = max(config.frames, len(keys) + 1)
        step_ms = 1000.0 / config.fps
        for index in range(frames):
            if index > 0:
                if index - 1 < len(keys):
                    self.deliver_key(keys[index - 1])
                self.advance(step_ms)
            self.render_frame(index)

    def advance(self, step_ms):
        """One step of the virtual clock: idle once, then the timers that fell due."""
        target = self.clock_ms + step_ms
        idled = self.run_idle()
        fired = self.fire_timers(target)
        self.clock_ms = target
        if not (idled or fired or self.timers == [] or self.any_redisplay()):
            # Nothing happened in this step but a timer waits: jump to it, so that a
            # program animated by a slow timer still changes from frame to frame.
            self.fire_timers(self.timers[0][0])
            self.clock_ms = max(self.clock_ms, target)

    def any_redisplay(self):
        return any(w.redisplay or w.needs_reshape for w in self.windows.values())

    def render_frame(self, index):
        """Reshape and display the windows that need it; hand the first window's image on."""
        for w in list(self.windows.values()):
            if w.needs_reshape:
                self.reshape(w)
                w.redisplay = True
            if w.redisplay:
                self.display(w)
        if config.on_frame is not None and self.windows:
            first = self.windows[min(self.windows)]
            config.on_frame(index, first.context.image())

    def deliver_key(self, key):
        """Send one key event (bytes for an ASCII key, int for a GLUT_KEY_* special key)."""
        w = self.windows.get(self.current) or self.windows[min(self.windows)]
        x, y = w.width // 2, w.height // 2
        if isinstance(key, bytes):
            self.call(w, "keyboard", key, x, y)
            self.call(w, "keyboard_up", key, x, y)
        else:
            self.call(w, "special", key, x, y)
            self.call(w, "special_up", key, x, y)


state = GlutState()

_NAMED_KEYS = {"ESC": b"\x1b", "ESCAPE": b"\x1b", "ENTER": b"\r", "RETURN": b"\r", "TAB": b"\t",
               "SPACE": b" ", "BACKSPACE": b"\x08", "DELETE": b"\x7f", "DEL": b"\x7f",
               "COMMA": b","}
_SPECIAL_KEYS = {"LEFT": G.GLUT_KEY_LEFT, "RIGHT": G.GLUT_KEY_RIGHT, "UP": G.GLUT_KEY_UP,
                 "DOWN": G.GLUT_KEY_DOWN, "PAGE_UP": G.GLUT_KEY_PAGE_UP,
                 "PAGE_DOWN": G.GLUT_KEY_PAGE_DOWN, "HOME": G.GLUT_KEY_HOME,
                 "END": G.GLUT_KEY_END, "INSERT": G.GLUT_KEY_INSERT,
                 **{f"F{i}": getattr(G, f"GLUT_KEY_F{i}") for i in range(1, 13)}}


def parse_keys(text):
    """``"a,b,ESC,LEFT"`` -> [b"a", b"b", b"\\x1b", GLUT_KEY_LEFT].  A single character is that
    key; names (ESC, ENTER, TAB, SPACE, BACKSPACE, DELETE, COMMA, arrows, F1-F12, PAGE_UP, ...)
    are case-insensitive."""
    keys = []
    for item in text.split(","):
        name = item.strip()
        if not name:
            continue
        if len(name) == 1:
            keys.append(name.encode("latin-1"))
        elif name.upper() in _NAMED_KEYS:
            keys.append(_NAMED_KEYS[name.upper()])
        elif name.upper() in _SPECIAL_KEYS:
            keys.append(_SPECIAL_KEYS[name.upper()])
        else:
            known = ", ".join(sorted(_NAMED_KEYS) + sorted(_SPECIAL_KEYS))
            raise ValueError(f"unknown key {name!r}: use a single character or one of {known}")
    return keys
