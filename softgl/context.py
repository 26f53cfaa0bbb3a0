"""softgl.Context: an offscreen GL context, current per thread as in GL."""
import threading

import numpy as np

from . import _warm, errors
from .framebuffer import ACCUM_CHOICES, DEPTH_CHOICES, STENCIL_CHOICES, Framebuffer
from .state import MAX_VIEWPORT_DIM, State

_tls = threading.local()


def current():
    """The context current in this thread; a clear error when there is none."""
    ctx = getattr(_tls, "context", None)
    if ctx is None:
        raise errors.NoContextError(
            "no current softgl context in this thread: create one with softgl.Context(width, height)"
            " or call ctx.make_current()")
    return ctx


def current_or_none():
    return getattr(_tls, "context", None)


class Context:
    """An offscreen OpenGL 1.x context: RGBA8 colour, and by default a 24-bit depth and an 8-bit
    stencil buffer.

    ``depth`` (0 or 24), ``stencil`` (0 or 8), ``accum`` (0 or 16: signed 16-bit RGBA, as
    Mesa's) and ``alpha`` (False: RGB, alpha reads as 1) choose the buffers, as a GLUT display
    mode or an OSMesa context does.  ``srgb=True`` makes the colour buffer sRGB-encoded as Mesa's
    GLX visuals are (GLUT windows ask for it): only glAccum notices, as in Mesa, whose
    accumulation code decodes and encodes the buffer's format even with GL_FRAMEBUFFER_SRGB off;
    drawing, blending and pixel transfers are unchanged.  Creating it makes it current in the
    calling thread.
    Several contexts may exist; each thread has its own current one (``make_current``).
    ``record=True`` keeps a log of the frame's draws for ``explain(x, y)`` and ``terms()``
    (softgl.explain); without it nothing is kept and drawing pays nothing.
    """

    recorder_factory = None
    """Builds ``ctx.recorder`` for ``record=True``: softgl.explain.Recorder (set when
    softgl.explain is imported, as ``import softgl`` does)."""
    record_default = False
    """What ``record`` is when not given (``softgl explain PROGRAM.py`` sets it for the run)."""

    def __init__(self, width, height, *, depth=24, stencil=8, accum=0, alpha=True, srgb=False,
                 record=None):
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"Context {name} must be an int, got {type(v).__name__}")
            if not 1 <= v <= MAX_VIEWPORT_DIM:
                raise ValueError(f"Context size {width}x{height} is outside 1..{MAX_VIEWPORT_DIM}"
                                 f" (GL_MAX_VIEWPORT_DIMS) in each dimension")
        bits = {}
        for name, v, choices, what in (
                ("depth", depth, DEPTH_CHOICES, "a 24-bit depth buffer"),
                ("stencil", stencil, STENCIL_CHOICES, "an 8-bit stencil buffer"),
                ("accum", accum, ACCUM_CHOICES, "a 16-bit (per channel) accumulation buffer")):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"Context {name} must be a number of bits (int), got "
                                f"{type(v).__name__} {v!r}")
            if int(v) not in choices:
                raise ValueError(f"Context {name}={v}: softgl has {what} or none, so {name} must"
                                 f" be {' or '.join(map(str, choices))}")
            bits[name] = int(v)
        record = Context.record_default if record is None else record
        for name, v in (("alpha", alpha), ("srgb", srgb), ("record", record)):
            if not isinstance(v, (bool, np.bool_)):
                raise TypeError(f"Context {name} must be True or False, got {type(v).__name__}"
                                f" {v!r}")
        self._buffers = dict(depth_bits=bits["depth"], stencil_bits=bits["stencil"],
                             accum_bits=bits["accum"], alpha_bits=8 if alpha else 0,
                             srgb=bool(srgb))
        self.width = int(width)
        self.height = int(height)
        self.state = State(self.width, self.height)
        self.lists = {}                 # display lists: name -> recorded entries
        self.on_flush = None            # f(): called by glFlush (a GLUT window counts frames)
        self.recorder = None            # record=True: the draw log softgl explain reads
        # Immediate-mode primitives not drawn yet (softgl.pipeline.Pending, or None): the next
        # call that may change state or read pixels draws them first (flush_pending).
        self.pending = None
        # Triangles set up but not rasterized yet (softgl.raster.triangles.Queue, or None), run
        # before anything else touches the buffers (the framebuffer property).
        self.queued = None
        self.inflight = None            # the queue last handed to the band threads (.result())
        # What the entry points changed since the last derived state (softgl.state.derived:
        # CHANGED_*, set by softgl.api._entry), and that state, which derive() builds on.
        self.changed = 2
        self.last_draw = None
        self.buffers = self._new_framebuffer()  # (the framebuffer, as the pipeline draws in it)
        if record:
            self.recorder = Context.recorder_factory(self)
        self.make_current()
        _warm.maybe_start()             # a first run: compile on the other cores too

    def _new_framebuffer(self):
        try:
            return Framebuffer(self.width, self.height, **self._buffers)
        except MemoryError:
            per_pixel = 9 + (8 if self._buffers["accum_bits"] else 0)   # RGBA8, Z24S8, accum
            need = self.width * self.height * per_pixel / 2 ** 20
            raise MemoryError(f"cannot allocate a {self.width}x{self.height} context: its "
                              f"buffers need {need:.0f} MiB") from None

    def resize(self, width, height):
        """New buffers of ``width`` x ``height`` (contents undefined, as after a window resize),
        the same kinds as before; all GL state is kept."""
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or \
                    not 1 <= v <= MAX_VIEWPORT_DIM:
                raise ValueError(f"window size {width}x{height} is outside 1..{MAX_VIEWPORT_DIM}")
        self.finish_drawing()
        self.width, self.height = int(width), int(height)
        self.framebuffer = self._new_framebuffer()

    @property
    def framebuffer(self):
        """The colour, depth and stencil buffers (softgl.framebuffer.Framebuffer), with every
        primitive drawn so far in them (reading it draws the pending batch first)."""
        if self.pending is not None or self.queued is not None or self.inflight is not None:
            self.finish_drawing()
        return self.buffers

    @framebuffer.setter
    def framebuffer(self, fb):
        self.finish_drawing()
        self.buffers = fb
        self.changed = 2                        # (the clip rectangle and buffer bits)

    def flush_pending(self):
        """Draw the immediate-mode primitives batched so far (softgl.pipeline.Pending), if any:
        what a state change, a pixel read, glFlush / glFinish or a context switch does first,
        as Mesa's FLUSH_VERTICES."""
        pending = self.pending
        if pending is not None:
            self.pending = None
            pending.draw(self)

    def finish_drawing(self):
        """Draw everything drawn so far into the buffers: the pending batch, then the queued
        triangles, after those on the background thread (what glFinish, glFlush and any access
        to the buffers do first)."""
        self.flush_pending()
        inflight = self.inflight
        if inflight is not None:                # (before the rest: the order of the draws)
            self.inflight = None
            inflight.result()
        queued = self.queued
        if queued is not None:
            self.queued = None
            queued.run()

    def make_current(self):
        """Make this context current in the calling thread (the context current before draws
        what it has batched)."""
        old = getattr(_tls, "context", None)
        if old is not None and old is not self:
            old.finish_drawing()
        _tls.context = self
        return self

    def explain(self, x, y):
        """Why window pixel (x, y) (origin bottom-left, as glReadPixels) has its colour: a
        story (``print(story)``, ``story.to_dict()``) of every fragment that reached it this
        frame and the lighting terms of each.  Needs ``Context(w, h, record=True)``."""
        return self._recorded("explain").explain(x, y)

    def terms(self, path=None):
        """One float image (H, W, 3, top row first) per lighting term of the frame so far:
        emission, global ambient, and each enabled light's ambient, diffuse and specular, as a
        dict; ``path``: also write them as one labelled sheet.  Needs ``record=True``."""
        images = self._recorded("terms").terms()
        if path is not None:
            self.recorder.save_sheet(images, path)
        return images

    def save_terms(self, path):
        """Write the term images of ctx.terms() as one labelled PNG sheet."""
        self.terms(path)
        return path

    def _recorded(self, what):
        if self.recorder is None:
            raise RuntimeError(f"ctx.{what}() needs a record of the draws: create the context "
                               f"with softgl.Context({self.width}, {self.height}, record=True)")
        return self.recorder

    def image(self):
        """The colour buffer as an (H, W, 4) uint8 array, top row first."""
        return self.framebuffer.image()

    def save(self, path):
        """Write the colour buffer as a PNG (or any format Pillow knows from the suffix)."""
        from PIL import Image
        Image.fromarray(self.image(), "RGBA").save(path)
        return path

    def _repr_png_(self):
        """The colour buffer as PNG bytes: a context shows inline as its image in Jupyter."""
        import io

        from PIL import Image
        buf = io.BytesIO()
        Image.fromarray(self.image(), "RGBA").save(buf, format="PNG")
        return buf.getvalue()

    def __repr__(self):
        return f"<softgl.Context {self.width}x{self.height}>"
