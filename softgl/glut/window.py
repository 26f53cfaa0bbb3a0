"""GLUT's windows, callbacks and main loop, offscreen.

Each GLUT window owns a softgl.Context.  ``glutMainLoop`` is driven by a *driver*: the headless
one here (frames on a virtual clock, keys fed from a list), or the Tk viewer of ``softgl run
--window`` (softgl.viewer).  ``config`` says which, how many frames and what to do with each.
"""
import heapq
import time

from ..context import Context
from ..gl import glFlush, glViewport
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
        self.on_present = None     # f(window): show its colour buffer as it is at each frame
        self.driver = None         # None: headless; else a callable(glut_state) that runs the loop
        self.managed = False       # run by softgl run: a program's own loop ends after the frames


config = Config()


def buffers_for(mode):
    """The softgl.Context buffers a GLUT display mode asks for, as Mesa's GLX (llvmpipe under
    Xvfb) grants them: GLUT_DEPTH a depth buffer, GLUT_STENCIL a stencil buffer *with* a 24-bit
    depth buffer (Mesa has no stencil-only configuration), GLUT_ALPHA an alpha buffer,
    GLUT_ACCUM a 16-bit accumulation buffer (alpha included).  Mesa gives GLUT_DEPTH alone 32
    bits; softgl's depth buffer is 24-bit either way.  Mesa's GLX colour buffers are sRGB-encoded,
    which only glAccum notices (see softgl.Context)."""
    return dict(depth=24 if mode & (G.GLUT_DEPTH | G.GLUT_STENCIL) else 0,
                stencil=8 if mode & G.GLUT_STENCIL else 0,
                accum=16 if mode & G.GLUT_ACCUM else 0,
                alpha=bool(mode & G.GLUT_ALPHA), srgb=True)


class Window:
    def __init__(self, wid, title, size, position, mode):
        self.id = wid
        self.title = title
        self.width, self.height = size
        self.position = position
        self.mode = mode
        self.context = Context(*size, **buffers_for(mode))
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

    def buffer_bits(self):
        """What glutGet(GLUT_WINDOW_*_SIZE) reports: bits per buffer."""
        fb = self.context.framebuffer
        return {"red": 8, "green": 8, "blue": 8, "alpha": fb.alpha_bits, "depth": fb.depth_bits,
                "stencil": fb.stencil_bits, "accum": fb.accum_bits}


class GlutState:
    """Everything GLUT keeps between calls: init values, windows, timers and the clock.

    The headless main loop runs freeglut 3.4's passes (fg_main.c: glutMainLoop calls
    glutMainLoopEvent, then the idle callback), one pass per frame on a virtual clock:

      1. events: the next --keys key; the window system's notices (the first reshape, then
         visibility / window status, when a window is first shown or resized);
      2. the timers due at the pass's time, in order of due time (timers armed while they fire
         wait for the next pass; see fire_timers);
      3. the windows' work: reshape, then display for those that asked (glutPostRedisplay);
      4. the idle callback.

    A frame is the first window's picture each time it is presented: glutSwapBuffers in a
    double-buffered window, glFlush (or glutSwapBuffers) in a single-buffered one; a pass in
    which the program presents nothing still yields one frame (what its window shows).  When the
    pass leaves nothing to do but a timer, the clock moves on to that timer (freeglut sleeps
    until it).  Once the frames asked for are made the loop ends; a display callback that never
    returns (it loops, swapping) is ended by its next swap, as glutLeaveMainLoop would.
    """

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
        self.frame_count = 0       # frames handed to config.on_frame
        self.frame_limit = None    # frames the headless loop makes (None: no limit)
        self.pass_frames = 0       # frames presented in the current pass
        self.passes = 0            # passes run (glutMainLoop or glutMainLoopEvent)
        self.keys_sent = 0
        self.last_frame_ms = 0.0   # the clock at the last frame
        self.in_display = False
        self.after_present = False  # a display callback goes on after presenting a frame

    # --- the clock ---------------------------------------------------------------------
    def elapsed_ms(self):
        if self.real_start is not None:
            return (time.perf_counter() - self.real_start) * 1000.0
        self.catch_up()
        return self.clock_ms

    def catch_up(self):
        """A display callback that goes on after presenting a frame draws the next one: one
        frame later on the clock."""
        if self.after_present:
            self.after_present = False
            self.clock_ms += self.step_ms()

    @staticmethod
    def step_ms():
        return 1000.0 / config.fps

    # --- windows -----------------------------------------------------------------------
    def window(self, what="this GLUT call"):
        w = self.windows.get(self.current)
        if w is None:
            raise RuntimeError(f"{what} needs a current window: call glutCreateWindow first")
        return w

    def create_window(self, title):
        size = config.size or self.init_size
        w = Window(self.next_id, title, size, self.init_position, self.display_mode)
        if not w.mode & G.GLUT_DOUBLE:
            w.context.on_flush = lambda: self.present(w)   # single-buffered: glFlush shows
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

    def buffer_bits(self, w):
        return w.buffer_bits()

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
            glViewport(0, 0, w.width, w.height)        # GLUT's default reshape
        w.redisplay = True                             # freeglut: a reshape asks for display
        if first:                                      # the window has just been mapped
            self.call(w, "visibility", G.GLUT_VISIBLE)
            self.call(w, "window_status", G.GLUT_FULLY_RETAINED)

    def display(self, w):
        w.redisplay = False
        if "display" not in w.callbacks:
            raise RuntimeError(f"no display callback registered for GLUT window {w.id}"
                               " (glutDisplayFunc)")
        self.in_display = True
        try:
            self.call(w, "display")
        finally:
            self.in_display = self.after_present = False

    def fire_timers(self, until_ms):
        """Call the timers due by ``until_ms`` that were armed before this call, in order of due
        time (ties in the order they were armed); the number fired.

        freeglut (fghCheckTimers) also fires a timer armed by a callback of this same check if
        it is due at the check's millisecond: a self-re-arming 0 ms timer runs again until the
        real clock ticks over.  The virtual clock does not move during callbacks, so that would
        never end: here such a timer waits for the next pass, as on freeglut once the clock has
        moved on."""
        armed_before = self.timer_seq
        fired = 0
        while self.timers and self.timers[0][0] <= until_ms and self.timers[0][1] <= armed_before:
            _, _, func, value = heapq.heappop(self.timers)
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

    # --- frames ------------------------------------------------------------------------
    def frames_done(self):
        return self.frame_limit is not None and self.frame_count >= self.frame_limit

    def gl_flush(self):
        glFlush()

    def swap_buffers(self):
        """glutSwapBuffers: glFlush (which presents a single-buffered window), then present a
        double-buffered one, as freeglut's fg_display.c does."""
        w = self.window("glutSwapBuffers")
        self.gl_flush()
        if w.mode & G.GLUT_DOUBLE:
            self.present(w)

    def present(self, w):
        """Window ``w`` shows a finished picture: a frame, if ``w`` is the first window."""
        if not self.windows or w.id != min(self.windows):
            return
        if self.frames_done():
            raise LeaveMainLoop()          # drawing on past the frames asked for: the end
        if self.real_start is None:
            self.catch_up()
        self.emit(w)
        self.after_present = self.in_display

    def emit(self, w):
        if config.on_present is not None:      # softgl run --window: on the screen
            config.on_present(w)
        if config.on_frame is not None:
            config.on_frame(self.frame_count, w.context.image())
        self.frame_count += 1
        self.pass_frames += 1
        self.last_frame_ms = self.clock_ms

    def render_frame(self, index=None):
        """The windows' work (freeglut's fgProcessWork): reshape and display those that need
        it.  If nothing presented a frame since the last call, the first window's picture is
        the frame (a display callback that neither swaps nor flushes, or no display at all)."""
        for w in list(self.windows.values()):
            if w.needs_reshape:
                self.reshape(w)
            if w.redisplay:
                self.display(w)
        if self.pass_frames == 0 and self.windows and not self.frames_done():
            self.emit(self.windows[min(self.windows)])
        self.pass_frames = 0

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

    def wanted_frames(self):
        return max(config.frames, len(config.keys) + 1)

    def _headless(self):
        self.frame_limit = self.frame_count + self.wanted_frames()
        while not self.frames_done():
            if self.passes:
                self.next_pass_time(sleep=True)
            self.run_pass(idle=True)

    def main_loop_event(self):
        """glutMainLoopEvent: one pass without the idle callback (freeglut's).  Under ``softgl
        run`` the program's loop ends, as if by glutLeaveMainLoop, once its frames are made."""
        if config.managed and self.frame_limit is None:
            self.frame_limit = self.wanted_frames()
        if self.passes:
            self.next_pass_time(sleep=False)
        self.run_pass(idle=False)
        if config.managed and self.frames_done():
            raise LeaveMainLoop()

    def next_pass_time(self, sleep):
        """Move the virtual clock one frame on; with ``sleep`` (glutMainLoop), when there is no
        idle callback and no window to display, on to the next timer if that is later."""
        if self.real_start is not None:
            return
        t = max(self.clock_ms, self.last_frame_ms + self.step_ms())
        if sleep and self.idle is None and not self.any_redisplay() and self.timers:
            t = max(t, self.timers[0][0])
        self.clock_ms = t

    def run_pass(self, idle):
        """One pass of freeglut's loop (see the class docstring)."""
        self.passes += 1
        self.pass_frames = 0
        if self.frame_count > 0 and self.keys_sent < len(config.keys):
            self.keys_sent += 1
            self.deliver_key(config.keys[self.keys_sent - 1])
        for w in list(self.windows.values()):
            if w.needs_reshape:
                self.reshape(w)
        self.fire_timers(self.elapsed_ms())
        self.render_frame()
        if idle and not self.frames_done():
            self.run_idle()

    def any_redisplay(self):
        return any(w.redisplay or w.needs_reshape for w in self.windows.values())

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
