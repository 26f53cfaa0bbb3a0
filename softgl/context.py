"""softgl.Context: an offscreen GL context, current per thread as in GL."""
import threading

import numpy as np

from . import errors
from .framebuffer import Framebuffer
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
    """An offscreen OpenGL 1.x context: RGBA8 colour, 24-bit depth, 8-bit stencil.

    Creating it makes it current in the calling thread.  Several contexts may exist; each thread
    has its own current one (``make_current``).
    """

    def __init__(self, width, height):
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"Context {name} must be an int, got {type(v).__name__}")
            if not 1 <= v <= MAX_VIEWPORT_DIM:
                raise ValueError(f"Context size {width}x{height} is outside 1..{MAX_VIEWPORT_DIM}"
                                 f" (GL_MAX_VIEWPORT_DIMS) in each dimension")
        self.width = int(width)
        self.height = int(height)
        self.state = State(self.width, self.height)
        self.lists = {}                 # display lists: name -> recorded entries
        try:
            self.framebuffer = Framebuffer(self.width, self.height)
        except MemoryError:
            need = self.width * self.height * 9 / 2 ** 20       # RGBA8 + 24/8 depth-stencil
            raise MemoryError(f"cannot allocate a {width}x{height} context: its buffers need "
                              f"{need:.0f} MiB") from None
        self.make_current()

    def resize(self, width, height):
        """New buffers of ``width`` x ``height`` (contents undefined, as after a window resize);
        all GL state is kept."""
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or \
                    not 1 <= v <= MAX_VIEWPORT_DIM:
                raise ValueError(f"window size {width}x{height} is outside 1..{MAX_VIEWPORT_DIM}")
        self.width, self.height = int(width), int(height)
        self.framebuffer = Framebuffer(self.width, self.height)

    def make_current(self):
        """Make this context current in the calling thread."""
        _tls.context = self
        return self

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
