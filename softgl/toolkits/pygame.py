"""pygame programs on softgl: the real pygame, with its OpenGL display served by softgl.

``pygame.display.set_mode(size, OPENGL | ...)`` asks real pygame for a plain (non-GL) display
of that size -- on SDL's dummy video driver when headless, a real window under ``--window`` --
and makes a softgl context for the program's GL calls.  ``pygame.display.flip()`` is a frame.
Headless, the event functions also deliver ``--keys`` (KEYDOWN then KEYUP, before frames 2, 3,
...) and a QUIT once the requested frames are done, and ``pygame.time`` runs on the virtual
clock.  Everything else is pygame's own.  Without OPENGL in the flags, pygame is left alone.
"""
import os
import types

import numpy as np

from . import SHIFTED, FramesDone, key_name, make_context

# pygame's key codes for --keys names that are not a printable character
_NAMED = {"ESCAPE": "K_ESCAPE", "ENTER": "K_RETURN", "TAB": "K_TAB",
          "BACKSPACE": "K_BACKSPACE", "DELETE": "K_DELETE", "LEFT": "K_LEFT",
          "RIGHT": "K_RIGHT", "UP": "K_UP", "DOWN": "K_DOWN", "PAGE_UP": "K_PAGEUP",
          "PAGE_DOWN": "K_PAGEDOWN", "HOME": "K_HOME", "END": "K_END", "INSERT": "K_INSERT",
          **{f"F{i}": f"K_F{i}" for i in range(1, 13)}}
_UNICODE = {"ESCAPE": "\x1b", "ENTER": "\r", "TAB": "\t", "BACKSPACE": "\x08",
            "DELETE": "\x7f"}


def key_event_fields(pygame, key):
    """The KEYDOWN fields (key, mod, unicode, scancode) of a --keys key, as pygame reports a
    US keyboard: "A" is K_a with KMOD_SHIFT, "+" is K_EQUALS with KMOD_SHIFT."""
    name, ch = key_name(key)
    mod = pygame.KMOD_NONE
    if ch is None:
        return dict(key=getattr(pygame, _NAMED[name]), mod=mod,
                    unicode=_UNICODE.get(name, ""), scancode=0)
    base = ch
    if ch.isalpha() and ch.isupper():
        base, mod = ch.lower(), pygame.KMOD_LSHIFT
    elif ch in SHIFTED:
        base, mod = SHIFTED[ch], pygame.KMOD_LSHIFT
    return dict(key=ord(base), mod=mod, unicode=ch, scancode=0)


class SoftglDisplay:
    """The GL side of a pygame OPENGL display: a softgl context; under --window the frames are
    blitted to the real (non-GL) pygame window."""

    def __init__(self, server, surface, width, height, depth, stencil):
        self.server = server
        self.surface = surface
        self.context = make_context(width, height, depth, stencil)

    def resize(self, surface, width, height):
        self.surface = surface
        if (width, height) != (self.context.width, self.context.height):
            self.context.resize(width, height)
        self.context.make_current()

    def make_current(self):
        self.context.make_current()

    def image(self):
        return self.context.image()

    def present(self, image):
        if self.server.session.window:
            pygame = self.server.pygame
            h, w = image.shape[:2]
            frame = pygame.image.frombuffer(np.ascontiguousarray(image).tobytes(), (w, h),
                                            "RGBA")
            self.surface.blit(frame, (0, 0))
            self.server.real.flip()

    def bits(self, which):
        from .. import gl
        self.context.make_current()
        return int(gl.glGetIntegerv(which))


class VirtualClock:
    """pygame.time.Clock on the run's clock: tick() returns the (virtual) ms since the last
    tick and never sleeps."""

    def __init__(self, session):
        self._session = session
        self._last = None
        self._time = 0

    def tick(self, framerate=0):
        now = self._session.now_ms()
        self._time = 0 if self._last is None else int(round(now - self._last))
        self._last = now
        return self._time

    tick_busy_loop = tick

    def get_time(self):
        return self._time

    def get_rawtime(self):
        return self._time

    def get_fps(self):
        return 1000.0 / self._time if self._time else 0.0


class PygameServer:
    """Patches the real pygame module in place (``patch``), for one run's ``session``."""

    display_class = SoftglDisplay

    def __init__(self, session):
        self.session = session
        self.pygame = None
        self.real = None
        self.display = None            # the current OPENGL display, or None
        self.attributes = {}           # gl_set_attribute's requests
        self.quit_posted = False

    # --- installing ----------------------------------------------------------------------------
    def prepare_environment(self):
        """Before pygame is imported: SDL's dummy video (and audio) driver when headless."""
        if not self.session.window:
            os.environ["SDL_VIDEODRIVER"] = "dummy"
            os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

    def patch(self, pygame):
        self.pygame = pygame
        d, ev, t = pygame.display, pygame.event, pygame.time
        self.real = types.SimpleNamespace(
            set_mode=d.set_mode, flip=d.flip, update=d.update, quit=d.quit,
            gl_set_attribute=d.gl_set_attribute, gl_get_attribute=d.gl_get_attribute,
            get=ev.get, poll=ev.poll, wait=ev.wait, peek=ev.peek, post=ev.post,
            get_ticks=t.get_ticks, Clock=t.Clock, wait_ms=t.wait, delay=t.delay,
            pygame_quit=pygame.quit)
        d.set_mode = self.set_mode
        d.flip = self.flip
        d.update = self.update
        d.quit = self.display_quit
        d.gl_set_attribute = self.gl_set_attribute
        d.gl_get_attribute = self.gl_get_attribute
        pygame.quit = self.pygame_quit
        ev.get, ev.poll, ev.wait = self.get, self.poll, self.wait
        if not self.session.window:
            t.get_ticks = self.get_ticks
            t.Clock = lambda: VirtualClock(self.session)
            t.wait = t.delay = self.no_wait

    # --- the display ---------------------------------------------------------------------------
    def set_mode(self, size=(0, 0), flags=0, depth=0, display=0, vsync=0):
        pygame = self.pygame
        if not flags & pygame.OPENGL:
            self.display = None
            return self.real.set_mode(size, flags, depth, display, vsync)
        size = tuple(self.session.size or size)
        surface = self.open_surface(size, flags, depth, display, vsync)
        w, h = surface.get_size()
        if self.display is None:
            depth_bits = self.attributes.get(pygame.GL_DEPTH_SIZE, 16)
            stencil_bits = self.attributes.get(pygame.GL_STENCIL_SIZE, 0)
            self.display = self.display_class(self, surface, w, h,
                                              24 if depth_bits > 0 else 0,
                                              8 if stencil_bits > 0 else 0)
        else:
            self.display.resize(surface, w, h)
        self.display.make_current()
        return surface

    def open_surface(self, size, flags, depth, display, vsync):
        """The real pygame display under the GL one: same size, no OPENGL (and, headless, no
        FULLSCREEN)."""
        pygame = self.pygame
        plain = flags & ~(pygame.OPENGL | pygame.DOUBLEBUF)
        if not self.session.window:
            plain &= ~pygame.FULLSCREEN
        return self.real.set_mode(size, plain, depth, display, vsync)

    def flip(self):
        if self.display is None:
            return self.real.flip()
        image = self.display.image()
        self.session.swap(image)              # FramesDone past the requested frames
        self.display.present(image)
        return None

    def update(self, *args):
        if self.display is None:
            return self.real.update(*args)
        return self.flip()                   # on an OPENGL display, pygame's update is a flip

    def display_quit(self):
        self.display = None
        return self.real.quit()

    def pygame_quit(self):
        self.display = None
        return self.real.pygame_quit()

    def gl_set_attribute(self, flag, value):
        self.attributes[flag] = value
        return self.real.gl_set_attribute(flag, value)

    def gl_get_attribute(self, flag):
        pygame, disp = self.pygame, self.display
        if disp is None or not isinstance(disp, SoftglDisplay):
            return self.real.gl_get_attribute(flag)
        from .. import gl
        bits = {pygame.GL_DEPTH_SIZE: gl.GL_DEPTH_BITS, pygame.GL_STENCIL_SIZE: gl.GL_STENCIL_BITS,
                pygame.GL_RED_SIZE: gl.GL_RED_BITS, pygame.GL_GREEN_SIZE: gl.GL_GREEN_BITS,
                pygame.GL_BLUE_SIZE: gl.GL_BLUE_BITS, pygame.GL_ALPHA_SIZE: gl.GL_ALPHA_BITS}
        if flag in bits:
            return disp.bits(bits[flag])
        if flag == pygame.GL_DOUBLEBUFFER:
            return 1
        return self.attributes.get(flag, 0)

    # --- events --------------------------------------------------------------------------------
    def deliver(self):
        """Put the due --keys key (KEYDOWN, KEYUP) and, once the frames are done, a QUIT on the
        real event queue."""
        if self.display is None and self.session.swaps == 0:
            return
        pygame = self.pygame
        key = self.session.pending_key()
        if key is not None:
            fields = key_event_fields(pygame, key)
            self.real.post(pygame.event.Event(pygame.KEYDOWN, **fields))
            up = {k: v for k, v in fields.items() if k != "unicode"}
            self.real.post(pygame.event.Event(pygame.KEYUP, **up))
        if self.session.finished and not self.quit_posted:
            self.quit_posted = True
            self.real.post(pygame.event.Event(pygame.QUIT))

    def get(self, *args, **kw):
        self.deliver()
        return self.real.get(*args, **kw)

    def poll(self):
        self.deliver()
        return self.real.poll()

    def wait(self, *args, **kw):
        self.deliver()
        if not self.session.window and not self.real.peek():
            # headless, nothing else will ever arrive: a wait with a timeout times out, one
            # without would block for good, so the program is asked to quit
            timeout = args[0] if args else kw.get("timeout", 0)
            if timeout:
                return self.pygame.event.Event(self.pygame.NOEVENT)
            if self.quit_posted:
                raise FramesDone()
            self.quit_posted = True
            self.real.post(self.pygame.event.Event(self.pygame.QUIT))
        return self.real.wait(*args, **kw)

    # --- time ----------------------------------------------------------------------------------
    def get_ticks(self):
        return int(self.session.now_ms())

    def no_wait(self, milliseconds):
        return int(milliseconds)


def hook_entries(session, server_class=PygameServer):
    """The import-hook entries that serve pygame for ``session``."""
    server = server_class(session)
    server.prepare_environment()
    return server, {"pygame": server.patch}
