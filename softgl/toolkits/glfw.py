"""glfw programs (the ``glfw`` package) on softgl.

The real module is kept -- its constants, its error class, everything that needs no window --
and its window, context, input and time functions are replaced: ``create_window`` makes a
softgl context (``window_hint`` DEPTH_BITS / STENCIL_BITS decide its buffers),
``swap_buffers`` is a frame, ``poll_events`` / ``wait_events`` deliver ``--keys`` through the key
and char callbacks and ``get_key`` (a key is pressed before frame i + 2 and released before the
next), ``window_should_close`` turns true once the requested frames are done, and ``get_time``
reads the virtual clock.  Under ``--window`` the frames are shown in a Tk window
(softgl.viewer.LiveWindow) whose keyboard, mouse, scroll, resize and close events reach the
callbacks, on real time.  C-style names (``glfw.GLFW.glfwCreateWindow``) are served as well.
"""
import collections

from . import SHIFTED, TK_KEYSYMS, FramesDone, key_name, make_context

_NAMED = {"ESCAPE": "KEY_ESCAPE", "ENTER": "KEY_ENTER", "TAB": "KEY_TAB",
          "BACKSPACE": "KEY_BACKSPACE", "DELETE": "KEY_DELETE", "LEFT": "KEY_LEFT",
          "RIGHT": "KEY_RIGHT", "UP": "KEY_UP", "DOWN": "KEY_DOWN", "PAGE_UP": "KEY_PAGE_UP",
          "PAGE_DOWN": "KEY_PAGE_DOWN", "HOME": "KEY_HOME", "END": "KEY_END",
          "INSERT": "KEY_INSERT", **{f"F{i}": f"KEY_F{i}" for i in range(1, 13)}}

# the functions served, by the real module's names (the C-style module aliases them)
SERVED = (
    "init", "terminate", "window_hint", "default_window_hints", "window_hint_string",
    "create_window", "destroy_window", "make_context_current", "get_current_context",
    "swap_buffers", "swap_interval", "poll_events", "wait_events", "wait_events_timeout",
    "post_empty_event", "window_should_close", "set_window_should_close", "get_time", "set_time",
    "get_framebuffer_size", "get_window_size", "set_window_size", "set_window_title",
    "get_window_pos", "set_window_pos", "show_window", "hide_window", "focus_window",
    "iconify_window", "restore_window", "maximize_window", "get_window_attrib",
    "set_window_user_pointer", "get_window_user_pointer", "get_key", "get_mouse_button",
    "get_cursor_pos", "set_cursor_pos", "get_input_mode", "set_input_mode",
    "get_primary_monitor", "get_monitors", "get_video_mode", "get_video_modes",
    "get_monitor_pos", "get_window_content_scale", "get_window_frame_size",
    "set_window_aspect_ratio", "set_window_size_limits", "extension_supported",
    "get_proc_address", "set_error_callback",
    "set_key_callback", "set_char_callback", "set_char_mods_callback",
    "set_mouse_button_callback", "set_cursor_pos_callback", "set_cursor_enter_callback",
    "set_scroll_callback", "set_framebuffer_size_callback", "set_window_size_callback",
    "set_window_close_callback", "set_window_refresh_callback", "set_window_focus_callback",
    "set_window_iconify_callback", "set_window_pos_callback", "set_drop_callback",
    "set_window_maximize_callback", "set_window_content_scale_callback",
)
_CALLBACKS = [n for n in SERVED if n.startswith("set_") and n.endswith("_callback")
              and n != "set_error_callback"]
SCREEN = (1920, 1080)


class Monitor:
    """The one monitor a run has."""

    name = "softgl"

    def __bool__(self):
        return True


class Window:
    """A glfw window: its context, hints, callbacks and input state."""

    def __init__(self, width, height, title, context, hints):
        self.width, self.height = width, height
        self.title = title
        self.context = context
        self.hints = hints
        self.callbacks = {}
        self.should_close = False
        self.keys = {}
        self.buttons = {}
        self.cursor = (0.0, 0.0)
        self.user_pointer = None
        self.input_modes = {}
        self.pos = (0, 0)
        self.live = None            # the Tk window under --window

    def __bool__(self):
        return True

    def __repr__(self):
        return f"<softgl glfw window {self.title!r} {self.width}x{self.height}>"


class GlfwServer:
    """Patches the real glfw module (and glfw.GLFW) for one run's ``session``."""

    def __init__(self, session):
        self.session = session
        self.glfw = None
        self.hints = {}
        self.windows = []
        self.current = None
        self.pressed = []            # (window, key, mods) pressed by --keys, released next poll
        self.error_callback = None
        self.time_offset = 0.0
        self.originals = {}

    # --- installing ----------------------------------------------------------------------------
    def patch(self, glfw):
        self.glfw = glfw
        for name in SERVED:
            if hasattr(glfw, name):
                self.originals[name] = getattr(glfw, name)
            setattr(glfw, name, getattr(self, name) if hasattr(self, name) else
                    self._callback_setter(name))
        self.default_window_hints()

    def patch_c_names(self, module):
        """glfw.GLFW aliases the functions as glfwCreateWindow & co.: point them at ours."""
        served = {id(f): name for name, f in self.originals.items()}
        for attr, value in list(vars(module).items()):
            name = served.get(id(value))
            if name is not None:
                setattr(module, attr, getattr(self.glfw, name))

    # --- init, hints, windows ------------------------------------------------------------------
    def init(self):
        return True

    def terminate(self):
        for w in list(self.windows):
            self.destroy_window(w)

    def default_window_hints(self):
        g = self.glfw
        self.hints = {g.DEPTH_BITS: 24, g.STENCIL_BITS: 8}

    def window_hint(self, hint, value):
        self.hints[hint] = value

    def window_hint_string(self, hint, value):
        self.hints[hint] = value

    def create_window(self, width, height, title, monitor, share):
        if isinstance(title, bytes):
            title = title.decode("utf-8", "replace")
        width, height = self.session.size or (int(width), int(height))
        g = self.glfw
        context = self.new_context(width, height, title, dict(self.hints))
        w = Window(width, height, title, context, dict(self.hints))
        w.cursor = (width / 2.0, height / 2.0)
        self.windows.append(w)
        if self.current is not None:            # creating a context does not make it current
            self.current.context.make_current()
        if self.session.window and len(self.windows) == 1:
            from .. import viewer
            w.live = viewer.LiveWindow(title, width, height)
        del g
        return w

    def new_context(self, width, height, title, hints):
        g = self.glfw
        depth = hints.get(g.DEPTH_BITS, 24)
        stencil = hints.get(g.STENCIL_BITS, 8)
        return SoftglGlfwContext(make_context(width, height, 24 if depth else 0,
                                              8 if stencil else 0))

    def destroy_window(self, window):
        if window in self.windows:
            self.windows.remove(window)
        if window.live is not None:
            window.live.close()
            window.live = None
        if self.current is window:
            self.current = None

    def make_context_current(self, window):
        self.current = window
        if window is not None:
            window.context.make_current()

    def get_current_context(self):
        return self.current

    def swap_interval(self, interval):
        return None

    def swap_buffers(self, window):
        if not self.windows or window is not self.windows[0]:
            return                                   # the first window's frames are kept
        image = window.context.image()
        self.session.swap(image)                     # FramesDone past the requested frames
        window.context.present(image)
        if window.live is not None:
            window.live.show(image)
        if self.session.finished:
            for w in self.windows:
                w.should_close = True

    def window_should_close(self, window):
        return int(window.should_close)

    def set_window_should_close(self, window, value):
        window.should_close = bool(value)

    def set_window_title(self, window, title):
        window.title = title.decode() if isinstance(title, bytes) else title
        if window.live is not None:
            window.live.set_title(window.title)

    def get_framebuffer_size(self, window):
        return window.width, window.height

    get_window_size = get_framebuffer_size

    def set_window_size(self, window, width, height):
        self._resized(window, int(width), int(height))

    def get_window_pos(self, window):
        return window.pos

    def set_window_pos(self, window, x, y):
        window.pos = (x, y)

    def show_window(self, window):
        pass

    hide_window = focus_window = iconify_window = restore_window = maximize_window = show_window

    def get_window_attrib(self, window, attrib):
        g = self.glfw
        if attrib in (g.FOCUSED, g.VISIBLE, g.RESIZABLE, g.DECORATED, g.HOVERED):
            return 1
        return int(window.hints.get(attrib, 0) or 0)

    def set_window_user_pointer(self, window, pointer):
        window.user_pointer = pointer

    def get_window_user_pointer(self, window):
        return window.user_pointer

    def get_window_content_scale(self, window):
        return 1.0, 1.0

    def get_window_frame_size(self, window):
        return 0, 0, 0, 0

    def set_window_aspect_ratio(self, window, numer, denom):
        pass

    def set_window_size_limits(self, window, *limits):
        pass

    # --- monitors ------------------------------------------------------------------------------
    _monitor = Monitor()

    def get_primary_monitor(self):
        return self._monitor

    def get_monitors(self):
        return [self._monitor]

    def get_video_mode(self, monitor):
        mode = collections.namedtuple("GLFWvidmode", ["size", "bits", "refresh_rate"])
        size = collections.namedtuple("Size", ["width", "height"])
        bits = collections.namedtuple("Bits", ["red", "green", "blue"])
        return mode(size(*SCREEN), bits(8, 8, 8), 60)

    def get_video_modes(self, monitor):
        return [self.get_video_mode(monitor)]

    def get_monitor_pos(self, monitor):
        return 0, 0

    def extension_supported(self, name):
        return 0

    def get_proc_address(self, name):
        return None

    def set_error_callback(self, cbfun):
        previous, self.error_callback = self.error_callback, cbfun
        return previous

    # --- callbacks and input -------------------------------------------------------------------
    def _callback_setter(self, name):
        kind = name[len("set_"):-len("_callback")]

        def set_callback(window, cbfun):
            previous = window.callbacks.get(kind)
            window.callbacks[kind] = cbfun
            return previous
        set_callback.__name__ = name
        return set_callback

    def call(self, window, kind, *args):
        f = window.callbacks.get(kind)
        if f:
            f(window, *args)

    def glfw_key(self, key):
        """(key, mods, char) of a --keys key, as glfw reports a US keyboard."""
        g = self.glfw
        name, ch = key_name(key)
        if ch is None:
            return getattr(g, _NAMED[name]), 0, None
        base, mods = ch, 0
        if ch.isalpha() and ch.isupper():
            mods = g.MOD_SHIFT
        elif ch in SHIFTED:
            base, mods = SHIFTED[ch], g.MOD_SHIFT
        return (ord(base.upper()) if ord(base.upper()) < 128 else g.KEY_UNKNOWN), mods, ch

    def key_event(self, window, key, action, mods, char=None):
        if key != self.glfw.KEY_UNKNOWN:
            window.keys[key] = action
        self.call(window, "key", key, 0, action, mods)
        if char is not None and action == self.glfw.PRESS:
            self.call(window, "char", ord(char))
            self.call(window, "char_mods", ord(char), mods)

    def poll_events(self):
        g = self.glfw
        for window, key, mods in self.pressed:        # last poll's --keys key comes up
            self.key_event(window, key, g.RELEASE, mods)
        self.pressed = []
        delivered = False
        if self.windows:
            window = self.windows[0]
            key = self.session.pending_key()
            if key is not None:
                code, mods, ch = self.glfw_key(key)
                self.key_event(window, code, g.PRESS, mods, ch)
                self.pressed.append((window, code, mods))
                delivered = True
            if window.live is not None:
                delivered = self.pump(window) or delivered
        return delivered

    def wait_events(self):
        if not self.poll_events() and not self.session.window:
            # headless, nothing else will ever arrive: a program that waits for events is done
            if all(w.should_close for w in self.windows):
                raise FramesDone()
            for w in self.windows:
                w.should_close = True

    def wait_events_timeout(self, timeout):
        self.poll_events()

    def post_empty_event(self):
        pass

    def get_key(self, window, key):
        return window.keys.get(key, self.glfw.RELEASE)

    def get_mouse_button(self, window, button):
        return window.buttons.get(button, self.glfw.RELEASE)

    def get_cursor_pos(self, window):
        return window.cursor

    def set_cursor_pos(self, window, x, y):
        window.cursor = (float(x), float(y))

    def get_input_mode(self, window, mode):
        return window.input_modes.get(mode, 0)

    def set_input_mode(self, window, mode, value):
        window.input_modes[mode] = value

    def get_time(self):
        return self.session.now_ms() / 1000.0 + self.time_offset

    def set_time(self, t):
        self.time_offset = t - self.session.now_ms() / 1000.0

    # --- --window: the Tk window's events ------------------------------------------------------
    def pump(self, window):
        """Deliver the Tk window's events to ``window``'s callbacks; True if there were any."""
        g = self.glfw
        events = window.live.events()
        for e in events:
            if e.kind == "close":
                window.should_close = True
                self.call(window, "window_close")
            elif e.kind == "key":
                mods = (g.MOD_SHIFT if e.shift else 0) | (g.MOD_CONTROL if e.ctrl else 0) | \
                       (g.MOD_ALT if e.alt else 0)
                name = TK_KEYSYMS.get(e.keysym, e.char or "")
                if name in _NAMED:
                    code, ch = getattr(g, _NAMED[name]), None
                elif len(name) == 1:
                    base = SHIFTED.get(name, name)
                    code = ord(base.upper()) if ord(base.upper()) < 128 else g.KEY_UNKNOWN
                    ch = name
                else:
                    continue
                self.key_event(window, code, g.PRESS if e.down else g.RELEASE, mods, ch)
            elif e.kind == "button":
                if e.button in (4, 5):                # X11's wheel
                    if e.down:
                        self.call(window, "scroll", 0.0, 1.0 if e.button == 4 else -1.0)
                    continue
                button = {1: g.MOUSE_BUTTON_LEFT, 2: g.MOUSE_BUTTON_MIDDLE,
                          3: g.MOUSE_BUTTON_RIGHT}.get(e.button)
                if button is None:
                    continue
                action = g.PRESS if e.down else g.RELEASE
                window.buttons[button] = action
                window.cursor = (float(e.x), float(e.y))
                mods = (g.MOD_SHIFT if e.shift else 0) | (g.MOD_CONTROL if e.ctrl else 0)
                self.call(window, "mouse_button", button, action, mods)
            elif e.kind == "motion":
                window.cursor = (float(e.x), float(e.y))
                self.call(window, "cursor_pos", float(e.x), float(e.y))
            elif e.kind == "resize":
                self._resized(window, e.width, e.height)
        return bool(events)

    def _resized(self, window, width, height):
        if (width, height) == (window.width, window.height):
            return
        window.width, window.height = width, height
        window.context.resize(width, height)
        self.call(window, "window_size", width, height)
        self.call(window, "framebuffer_size", width, height)


class SoftglGlfwContext:
    def __init__(self, context):
        self.context = context

    def make_current(self):
        self.context.make_current()

    def image(self):
        return self.context.image()

    def present(self, image):
        pass

    def resize(self, width, height):
        self.context.resize(width, height)


def hook_entries(session, server_class=GlfwServer):
    """The import-hook entries that serve glfw for ``session``."""
    server = server_class(session)
    return server, {"glfw": server.patch, "glfw.GLFW": server.patch_c_names}
