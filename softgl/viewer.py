"""``softgl run --window``: a GLUT program's frames shown live in a Tk window.

The driver of glutMainLoop for a desktop: GLUT's clock is real time, idle and timer callbacks
run from Tk's event loop, keyboard, mouse, motion and resize events go to the program's
callbacks, and each redisplay is shown.  No GL driver is involved: softgl renders, Tk shows.
"""
import time

import numpy as np

from .glut import constants as G
from .glut.window import LeaveMainLoop, config

# Tk key names -> GLUT special keys; other keys go to the keyboard callback as their character
_SPECIAL = {"Left": G.GLUT_KEY_LEFT, "Right": G.GLUT_KEY_RIGHT, "Up": G.GLUT_KEY_UP,
            "Down": G.GLUT_KEY_DOWN, "Prior": G.GLUT_KEY_PAGE_UP, "Next": G.GLUT_KEY_PAGE_DOWN,
            "Home": G.GLUT_KEY_HOME, "End": G.GLUT_KEY_END, "Insert": G.GLUT_KEY_INSERT,
            **{f"F{i}": getattr(G, f"GLUT_KEY_F{i}") for i in range(1, 13)}}
_CHARS = {"Escape": b"\x1b", "Return": b"\r", "Tab": b"\t", "BackSpace": b"\x08",
          "Delete": b"\x7f", "space": b" "}
_BUTTONS = {1: G.GLUT_LEFT_BUTTON, 2: G.GLUT_MIDDLE_BUTTON, 3: G.GLUT_RIGHT_BUTTON,
            4: 3, 5: 4}                      # freeglut reports the wheel as buttons 3 and 4


def _present(view, holder, image, bottom_up=False):
    """Show ``image`` ((H, W, 3 or 4) uint8, top row first; with ``bottom_up`` bottom row
    first, as a colour buffer) in the Tk label ``view``: pasted into the PhotoImage
    ``holder["photo"]`` shows already (a fifth of the cost of a new PhotoImage per frame: 0.7
    against 3.7 ms at 300x300), a new one only when the size changes."""
    from PIL import Image, ImageTk
    h, w = image.shape[:2]
    if image.ndim == 3 and image.shape[2] == 4 and image.flags.c_contiguous:
        # RGBA8 pixels seen as RGBX where they are (no copy), rows in either order: the paste
        # converts them to the photo's RGB in one pass
        frame = Image.frombuffer("RGBX", (w, h), image, "raw", "RGBX", 0, -1 if bottom_up else 1)
    else:
        rows = image[::-1] if bottom_up else image
        frame = Image.fromarray(np.ascontiguousarray(rows[..., :3]))
    photo = holder.get("photo")
    if photo is not None and (photo.width(), photo.height()) == frame.size:
        photo.paste(frame)
        return
    holder["photo"] = ImageTk.PhotoImage("RGB", frame.size)
    holder["photo"].paste(frame)
    view.configure(image=holder["photo"], width=frame.size[0], height=frame.size[1])


def run_window(state):
    """Run the main loop of GLUT ``state`` in a Tk window until it is closed or the program
    leaves (glutLeaveMainLoop, sys.exit); an exception in a callback ends it and propagates."""
    try:
        import _tkinter
        import tkinter as tk
        from PIL import ImageTk  # noqa: F401 - _present needs it: fail here, with the message
    except ImportError as e:                 # Python without Tk
        raise RuntimeError(f"softgl run --window needs Tk (tkinter): {e}") from None
    try:
        root = tk.Tk()
    except tk.TclError as e:
        raise RuntimeError(f"softgl run --window cannot open a window: {e} (is DISPLAY set?)") \
            from None
    win = state.windows[min(state.windows)]
    root.title(win.title or "softgl")
    view = tk.Label(root, bd=0, highlightthickness=0, width=win.width, height=win.height)
    view.pack(fill=tk.BOTH, expand=True)
    outcome = {}
    shown = {"photo": None, "index": 0}
    state.real_start = time.perf_counter()

    def guarded(f):
        def call(*args):
            if outcome:
                return None
            try:
                return f(*args)
            except (SystemExit, LeaveMainLoop, Exception) as e:   # noqa: B902 - ends the loop
                outcome["exit"] = e
                root.quit()
        return call

    # each frame is shown as it is made (glutSwapBuffers, or glFlush in a single-buffered
    # window), from the colour buffer itself (bottom row first): no copy of the frame is taken
    # for the screen
    config.on_present = lambda w: _present(view, shown, w.context.framebuffer.color, True)

    def show():
        state.render_frame(shown["index"])
        shown["index"] += 1

    @guarded
    def tick():
        # the window's own events first (keys, mouse, resizing) and Tk's idle work (mapping,
        # geometry, redrawing): a redraw scheduled without a timer's delay would otherwise
        # keep Tk from doing either
        while root.tk.dooneevent(_tkinter.WINDOW_EVENTS | _tkinter.DONT_WAIT):
            if outcome:
                return
        root.update_idletasks()
        state.run_idle()
        state.fire_timers(state.elapsed_ms())
        if state.any_redisplay():
            show()
        # with an idle callback, redraw at once (a 1 ms timer made gears run at 134 fps)
        root.after(0 if state.idle is not None else 8, tick)

    def modifiers(event):
        state.modifiers = (G.GLUT_ACTIVE_SHIFT if event.state & 0x1 else 0) | \
            (G.GLUT_ACTIVE_CTRL if event.state & 0x4 else 0) | \
            (G.GLUT_ACTIVE_ALT if event.state & 0x8 else 0)

    def key(up):
        @guarded
        def on_key(event):
            modifiers(event)
            suffix = "_up" if up else ""
            if event.keysym in _SPECIAL:
                state.call(win, "special" + suffix, _SPECIAL[event.keysym], event.x, event.y)
            else:
                ch = _CHARS.get(event.keysym)
                if ch is None and event.char:
                    ch = event.char.encode("latin-1", "replace")
                if ch:
                    state.call(win, "keyboard" + suffix, ch, event.x, event.y)
        return on_key

    def button(down):
        @guarded
        def on_button(event):
            modifiers(event)
            b = _BUTTONS.get(event.num)
            if b is not None:
                state.call(win, "mouse", b, G.GLUT_DOWN if down else G.GLUT_UP, event.x, event.y)
        return on_button

    @guarded
    def on_motion(event):
        pressed = event.state & (0x100 | 0x200 | 0x400)
        state.call(win, "motion" if pressed else "passive_motion", event.x, event.y)

    @guarded
    def on_resize(event):
        if (event.width, event.height) != (win.width, win.height) and event.width > 1 and \
                event.height > 1:
            win.resize(event.width, event.height)

    root.bind("<KeyPress>", key(False))
    root.bind("<KeyRelease>", key(True))
    view.bind("<ButtonPress>", button(True))
    view.bind("<ButtonRelease>", button(False))
    view.bind("<Motion>", on_motion)
    view.bind("<Configure>", on_resize)
    root.protocol("WM_DELETE_WINDOW", lambda: (outcome.setdefault("exit", None), root.quit()))
    root.after(0, guarded(show))
    root.after(1, tick)
    try:
        root.mainloop()
    finally:
        state.real_start = None
        config.on_present = None
        try:
            root.destroy()
        except tk.TclError:
            pass
    e = outcome.get("exit")
    if e is not None and not isinstance(e, LeaveMainLoop):
        raise e
    config.frames = shown["index"]


class LiveEvent:
    """One input event of a LiveWindow: ``kind`` is "key", "button", "motion", "resize" or
    "close"; the other fields are those the kind has."""

    def __init__(self, kind, **fields):
        self.kind = kind
        self.keysym = self.char = None
        self.down = False
        self.button = 0
        self.x = self.y = 0
        self.width = self.height = 0
        self.shift = self.ctrl = self.alt = False
        self.__dict__.update(fields)

    def __repr__(self):
        return f"LiveEvent({self.kind}, {self.__dict__})"


class LiveWindow:
    """A Tk window for a program that runs its own loop (glfw's): each frame is pushed with
    ``show``, and ``events()`` returns the keyboard, mouse, resize and close events since the
    last call.  No GL driver is involved: softgl renders, Tk shows."""

    def __init__(self, title, width, height):
        try:
            import tkinter as tk
        except ImportError as e:                 # Python without Tk
            raise RuntimeError(f"softgl run --window needs Tk (tkinter): {e}") from None
        try:
            self.root = tk.Tk()
        except tk.TclError as e:
            raise RuntimeError(f"softgl run --window cannot open a window: {e} (is DISPLAY"
                               " set?)") from None
        self.root.title(title or "softgl")
        self.view = tk.Label(self.root, bd=0, highlightthickness=0, width=width, height=height)
        self.view.pack(fill=tk.BOTH, expand=True)
        self.size = (width, height)
        self.queue = []
        self.closed = False
        self.shown = {}

        def mods(event):
            return dict(shift=bool(event.state & 0x1), ctrl=bool(event.state & 0x4),
                        alt=bool(event.state & 0x8))

        def key(down):
            return lambda e: self.queue.append(LiveEvent("key", keysym=e.keysym, char=e.char,
                                                         down=down, x=e.x, y=e.y, **mods(e)))

        def button(down):
            return lambda e: self.queue.append(LiveEvent("button", button=e.num, down=down,
                                                         x=e.x, y=e.y, **mods(e)))

        def resize(e):
            if (e.width, e.height) != self.size and e.width > 1 and e.height > 1:
                self.size = (e.width, e.height)
                self.queue.append(LiveEvent("resize", width=e.width, height=e.height))

        def close():
            self.closed = True
            self.queue.append(LiveEvent("close"))

        self.root.bind("<KeyPress>", key(True))
        self.root.bind("<KeyRelease>", key(False))
        self.view.bind("<ButtonPress>", button(True))
        self.view.bind("<ButtonRelease>", button(False))
        self.view.bind("<Motion>", lambda e: self.queue.append(LiveEvent("motion", x=e.x,
                                                                         y=e.y)))
        self.view.bind("<Configure>", resize)
        self.root.protocol("WM_DELETE_WINDOW", close)
        self.root.update()

    def show(self, image):
        """Show ``image`` ((H, W, 3 or 4) uint8, top row first)."""
        if self.closed:
            return
        _present(self.view, self.shown, image)
        self.root.update()

    def events(self):
        if not self.closed:
            self.root.update()
        queue, self.queue = self.queue, []
        return queue

    def set_title(self, title):
        if not self.closed:
            self.root.title(title)

    def close(self):
        if not self.closed:
            self.closed = True
            try:
                self.root.destroy()
            except Exception:                    # noqa: BLE001 - already gone
                pass
