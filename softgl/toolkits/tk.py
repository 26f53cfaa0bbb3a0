"""Tk programs on softgl: ``OpenGL.Tk``'s widgets and ``pyopengltk.OpenGLFrame``.

Tk and both widget packages stay the real ones; what is served is the GL context under them:

- ``OpenGL.Tk`` is PyOpenGL's own package (its ``GLFrame``, ``RawOpengl`` and Togl-style
  ``Opengl`` widget, from the PyOpenGL installed beside softgl), with its window-system module
  ``OpenGL.Tk.context`` replaced by a softgl context;
- ``pyopengltk`` is the real package with ``OpenGLFrame``'s three platform methods
  (tkCreateContext, tkMakeCurrent, tkSwapBuffers) on a softgl context.

Headless, Tk still needs an X server: ``softgl run`` starts a private Xvfb for the program
(none is shown), or uses DISPLAY when Xvfb is not installed.  ``mainloop`` then runs on the
virtual clock: before each frame a ``--keys`` key is generated as a KeyPress/KeyRelease on the
focus widget and the ``after`` timers that fell due fire; a frame is the image the first GL
widget last swapped.  A program with its own loop (``render()`` and ``update()``) has a frame
per swap instead.  Under ``--window`` Tk runs as usual on the real display and each swap is
shown in the widget (and is a frame).  An exception in a Tk callback ends the run with its
traceback, exit status 1.
"""
import atexit
import heapq
import importlib.machinery
import os
import shutil
import subprocess
import time

from . import FramesDone, key_name, make_context

_TK_NAMED = {"ESCAPE": "Escape", "ENTER": "Return", "TAB": "Tab", "BACKSPACE": "BackSpace",
             "DELETE": "Delete", "LEFT": "Left", "RIGHT": "Right", "UP": "Up", "DOWN": "Down",
             "PAGE_UP": "Prior", "PAGE_DOWN": "Next", "HOME": "Home", "END": "End",
             "INSERT": "Insert", **{f"F{i}": f"F{i}" for i in range(1, 13)}}
_TK_PUNCT = {" ": "space", ",": "comma", ".": "period", "-": "minus", "+": "plus",
             "=": "equal", "/": "slash", ";": "semicolon", ":": "colon", "'": "apostrophe",
             '"': "quotedbl", "[": "bracketleft", "]": "bracketright", "\\": "backslash",
             "`": "grave", "~": "asciitilde", "!": "exclam", "@": "at", "#": "numbersign",
             "$": "dollar", "%": "percent", "^": "asciicircum", "&": "ampersand",
             "*": "asterisk", "(": "parenleft", ")": "parenright", "_": "underscore",
             "<": "less", ">": "greater", "?": "question", "{": "braceleft", "}": "braceright",
             "|": "bar"}
MAP_TIMEOUT = 10.0                # seconds to wait for the first GL widget to be mapped


def alive(root):
    """Whether the Tk application of ``root`` still exists (not destroyed)."""
    import tkinter
    try:
        return bool(root.winfo_exists())
    except tkinter.TclError:
        return False


def tk_keysym(key):
    name, ch = key_name(key)
    if ch is None:
        return _TK_NAMED[name]
    return _TK_PUNCT.get(ch, ch)


class SoftglTkContext:
    """A GL widget's context: a softgl context the size of the widget.  The methods are
    those of OpenGL.Tk.context's context objects."""

    def __init__(self, server, widget, depth=24, stencil=8):
        self.server = server
        self.widget = widget
        w, h = self._widget_size()
        self.context = make_context(w, h, 24 if depth else 0, 8 if stencil else 0)
        self.handle = self.context
        self.front = None                     # the image last swapped
        self.label = None                     # under --window: the Label showing it
        self.photo = None
        server.contexts.append(self)

    def _widget_size(self):
        w, h = self.widget.winfo_width(), self.widget.winfo_height()
        if w <= 1 or h <= 1:                  # not laid out yet: the requested size
            w = max(w, self.widget.winfo_reqwidth(), 1)
            h = max(h, self.widget.winfo_reqheight(), 1)
        return w, h

    def makeCurrent(self):
        if self.context is None:
            return False
        w, h = self._widget_size()
        if (w, h) != (self.context.width, self.context.height):
            self.context.resize(w, h)         # a GL window's buffers follow its size
        self.context.make_current()
        return True

    def releaseCurrent(self):
        pass

    def swapBuffers(self):
        if self.context is None:
            return
        self.front = self.context.image()
        self.server.swapped(self)

    def setSwapInterval(self, interval):
        return False

    def destroy(self):
        if self in self.server.contexts:
            self.server.contexts.remove(self)
        self.context = None

    def describe(self):
        return f"softgl context {self.context.width}x{self.context.height}" if self.context \
            else "softgl context (destroyed)"

    def show(self):
        """Under --window: the image in the widget (a Label over it, passing its events on to
        the widget's bindings)."""
        import tkinter as tk
        from PIL import Image, ImageTk
        if self.label is None:
            self.label = tk.Label(self.widget, bd=0, highlightthickness=0, padx=0, pady=0)
            self.label.place(x=0, y=0, relwidth=1, relheight=1)
            self.label.bindtags((str(self.label),) + self.widget.bindtags())
        self.photo = ImageTk.PhotoImage(Image.fromarray(self.front[..., :3]))
        self.label.configure(image=self.photo)


def start_xvfb(exe, screen="1920x1080x24"):
    """Start Xvfb (the executable ``exe``) on a free display: (process, ":N"), or (None, None)
    when it did not start."""
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", screen, "-nolisten",
                             "tcp"], pass_fds=(w,), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number:
        proc.kill()
        return None, None
    return proc, f":{number}"


class TkServer:
    """Patches tkinter (display, main loop, timers, callback errors) and serves the GL
    widgets' contexts for one run's ``session``."""

    def __init__(self, session):
        self.session = session
        self.contexts = []
        self.tkinter = None
        self.real = {}
        self.timers = []                      # heap of (due ms, seq, id)
        self.timer_calls = {}                 # id -> (func, args)
        self.seq = 0
        self.in_loop = False
        self.xvfb = None

    # --- tkinter -------------------------------------------------------------------------------
    def patch_tkinter(self, tkinter):
        if self.tkinter is not None:
            return
        self.tkinter = tkinter
        server = self
        real_init = tkinter.Tk.__init__
        real_mainloop = tkinter.Misc.mainloop
        self.real = {"after": tkinter.Misc.after, "after_cancel": tkinter.Misc.after_cancel,
                     "mainloop": real_mainloop}

        def tk_init(root, *args, **kw):
            server.ensure_display()
            real_init(root, *args, **kw)
        tkinter.Tk.__init__ = tk_init

        def report_callback_exception(root, exc, value, tb):
            if server.session.error is None:
                server.session.error = value
            if server.session.window:
                root.quit()
        tkinter.Tk.report_callback_exception = report_callback_exception

        def mainloop(widget, n=0):
            if server.session.window:
                real_mainloop(widget, n)
                server.raise_error()
            else:
                server.run_frames(widget._root())

        def module_mainloop(n=0):
            root = tkinter._get_default_root("run the main loop")
            mainloop(root, n)
        tkinter.Misc.mainloop = mainloop
        tkinter.mainloop = module_mainloop
        if not self.session.window:
            tkinter.Misc.after = lambda w, ms, func=None, *args: server.after(w, ms, func, *args)
            tkinter.Misc.after_cancel = lambda w, job: server.after_cancel(w, job)

    def ensure_display(self):
        """Headless: a private Xvfb for Tk (or DISPLAY when there is no Xvfb)."""
        if self.session.window or self.xvfb is not None:
            return
        exe = shutil.which("Xvfb")
        if exe is None:
            if os.environ.get("DISPLAY"):
                return
            raise RuntimeError("softgl run: Tk needs an X server even to render offscreen;"
                               " install Xvfb (Debian package xvfb) or set DISPLAY")
        proc, display = start_xvfb(exe)
        if proc is None:
            raise RuntimeError("softgl run: the private Xvfb for Tk did not start")
        self.xvfb = proc
        os.environ["DISPLAY"] = display
        atexit.register(self.stop_display)

    def stop_display(self):
        if self.xvfb is not None:
            self.xvfb.terminate()
            try:
                self.xvfb.wait(5)
            except subprocess.TimeoutExpired:
                self.xvfb.kill()
            self.xvfb = None

    # --- the virtual clock's timers ------------------------------------------------------------
    def after(self, widget, ms, func=None, *args):
        if func is None:                      # after(ms): a sleep, which takes no virtual time
            return None
        self.seq += 1
        job = f"after#softgl{self.seq}"
        due = self.session.now_ms() + max(int(ms), 0)
        heapq.heappush(self.timers, (due, self.seq, job))
        self.timer_calls[job] = (func, args)
        return job

    def after_cancel(self, widget, job):
        self.timer_calls.pop(job, None)

    def fire_timers(self):
        """Fire the timers due by now, in order; those armed meanwhile wait for the next
        frame."""
        now, last = self.session.now_ms(), self.seq
        while self.timers and self.timers[0][0] <= now and self.timers[0][1] <= last:
            _, _, job = heapq.heappop(self.timers)
            call = self.timer_calls.pop(job, None)
            if call is not None:
                call[0](*call[1])

    # --- frames --------------------------------------------------------------------------------
    def swapped(self, ctx):
        if not self.contexts or ctx is not self.contexts[0]:
            return
        if self.session.window:
            ctx.show()
            self.session.swap(ctx.front)
        elif not self.in_loop:                # the program's own loop: a swap is a frame
            self.session.swap(ctx.front)

    def raise_error(self):
        error, self.session.error = self.session.error, None
        if error is not None:
            raise error

    def run_frames(self, root):
        """The headless main loop: ``session.frames`` frames on the virtual clock, then
        return (as mainloop does when its window is closed)."""
        self.in_loop = True
        try:
            for index in range(self.session.swaps, self.session.frames):
                if index > 0:
                    key = self.session.keys[index - 1] if index - 1 < len(self.session.keys) \
                        else None
                    if key is not None:
                        self.send_key(root, key)
                        self.raise_error()
                if not alive(root):
                    return                    # the program destroyed its window: loop over
                self.fire_timers()
                if not alive(root):
                    return
                root.update()
                self.raise_error()
                if not alive(root):
                    return
                if index == 0:
                    self.wait_for_first_frame(root)
                self.session.swap(self.contexts[0].front)
        finally:
            self.in_loop = False

    def wait_for_first_frame(self, root):
        end = time.monotonic() + MAP_TIMEOUT
        while not (self.contexts and self.contexts[0].front is not None):
            if time.monotonic() > end:
                raise RuntimeError("softgl run: the Tk program showed no OpenGL widget within"
                                   f" {MAP_TIMEOUT:.0f} s (OpenGL.Tk or pyopengltk)")
            time.sleep(0.005)
            self.fire_timers()
            root.update()
            self.raise_error()

    def send_key(self, root, key):
        target = root.focus_get()
        if target is None:                    # Tk drops key events while it has no focus
            target = root.focus_lastfor() or root
            target.focus_force()
            root.update()
        keysym = tk_keysym(key)
        x, y = target.winfo_width() // 2, target.winfo_height() // 2
        target.event_generate("<KeyPress>", keysym=keysym, x=x, y=y)
        if alive(root):
            target.event_generate("<KeyRelease>", keysym=keysym, x=x, y=y)

    # --- OpenGL.Tk -----------------------------------------------------------------------------
    def build_tk_context_module(self, module):
        """softgl's OpenGL.Tk.context: createContext on a softgl context."""
        server = self

        def createContext(widget, attributes=None):
            depth = getattr(attributes, "depthSize", 24) if attributes is not None else 24
            stencil = getattr(attributes, "stencilSize", 0) if attributes is not None else 0
            return SoftglTkContext(server, widget, depth, stencil)

        def windowingSystem(widget):
            return str(widget.tk.call("tk", "windowingsystem"))

        module.createContext = createContext
        module.windowingSystem = windowingSystem
        module.nowCurrent = module.gone = lambda handle: None
        module.__all__ = ["createContext", "gone", "nowCurrent", "windowingSystem"]

    # --- pyopengltk ----------------------------------------------------------------------------
    def build_pyopengltk(self, module, real_dir):
        """softgl's pyopengltk: the real package's modules with OpenGLFrame on softgl."""
        import importlib
        module.__path__ = [real_dir]
        module.__version__ = "softgl"
        base = importlib.import_module("pyopengltk.base")
        server = self

        class OpenGLFrame(base.BaseOpenGLFrame):
            """pyopengltk's OpenGLFrame, drawing into a softgl context."""

            def tkCreateContext(self):
                self._softgl = SoftglTkContext(server, self)

            def tkMakeCurrent(self):
                ctx = getattr(self, "_softgl", None)
                return ctx.makeCurrent() if ctx is not None else False

            def tkSwapBuffers(self):
                ctx = getattr(self, "_softgl", None)
                if ctx is not None:
                    ctx.swapBuffers()

        OpenGLFrame.__module__ = "pyopengltk"
        module.OpenGLFrame = OpenGLFrame
        module.BaseOpenGLFrame = base.BaseOpenGLFrame
        opengl = importlib.import_module("pyopengltk.opengl")
        for name in ("RawOpengl", "Opengl", "glTranslateScene", "glRotateScene", "v3distsq"):
            setattr(module, name, getattr(opengl, name))

    def build_platform_module(self, module):
        """pyopengltk.linux / .win32: the same OpenGLFrame."""
        import pyopengltk
        module.OpenGLFrame = pyopengltk.OpenGLFrame


def real_package_dir(name):
    """Where the real package ``name`` is installed (not importing it), or None."""
    spec = importlib.machinery.PathFinder.find_spec(name)
    if spec is None or not spec.submodule_search_locations:
        return None
    return list(spec.submodule_search_locations)[0]


def hook_entries(session, server_class=TkServer):
    """The import-hook entries (patches, served, paths) that serve Tk for ``session``."""
    server = server_class(session)
    patches = {"tkinter": server.patch_tkinter}
    served = {"OpenGL.Tk.context": server.build_tk_context_module}
    paths = {}
    opengl_dir = real_package_dir("OpenGL")
    tk_dir = os.path.join(opengl_dir, "Tk") if opengl_dir else None
    if tk_dir and os.path.exists(os.path.join(tk_dir, "widget.py")):
        patches["OpenGL.Tk"] = lambda m: None
        paths["OpenGL.Tk"] = [opengl_dir]
        for sub in ("attributes", "errors", "togl", "widget"):
            patches[f"OpenGL.Tk.{sub}"] = lambda m: None
            paths[f"OpenGL.Tk.{sub}"] = [tk_dir]
    else:
        def missing(module):
            raise ImportError("softgl run serves OpenGL.Tk with PyOpenGL's own widget code"
                              " (OpenGL.Tk.widget and .togl, PyOpenGL 3.1.10 or later), which"
                              " is not installed", name="OpenGL.Tk")
        served["OpenGL.Tk"] = missing
    tk_real = real_package_dir("pyopengltk")
    if tk_real is not None:
        served["pyopengltk"] = lambda m: server.build_pyopengltk(m, tk_real)
        served["pyopengltk.linux"] = served["pyopengltk.win32"] = server.build_platform_module
    return server, patches, served, paths
