"""Selection and feedback (5.2, 5.3): glRenderMode, glSelectBuffer, the name stack,
glFeedbackBuffer, glPassThrough, in PyOpenGL's forms.

PyOpenGL's wrappers are reproduced: glSelectBuffer(size[, buffer]) and glFeedbackBuffer(size,
type[, buffer]) return the array GL writes into (uint32 / float32, made when not given), and
glRenderMode returns, when it leaves GL_SELECT, the hit records as GLSelectRecord objects
(``.near``, ``.far`` as floats in [0, 1], ``.names``), when it leaves GL_FEEDBACK the parsed
feedback list (tuples of a token and Vertex objects with ``.vertex``, ``.color``, ``.texture``),
and 0 when it leaves GL_RENDER.  An overflowed buffer is PyOpenGL's GLError(GL_STACK_OVERFLOW).
The depths and the recording itself are Mesa's (softgl.state.select, softgl.primitive.feedback).
"""
import numpy as np

from .. import constants as C
from ..context import current
from ..errors import GLError
from ..state import select as S
from ._entry import as_enum, as_float, as_int, entry, record_error, reject
from .query import register

__all__ = ["glRenderMode", "glSelectBuffer", "glFeedbackBuffer", "glInitNames", "glPushName",
           "glPopName", "glLoadName", "glPassThrough", "GLSelectRecord", "FeedbackVertex"]

_DIVISOR = float(2 ** 32 - 1)


class GLSelectRecord:
    """One hit record, as PyOpenGL's OpenGL.GL.selection.GLSelectRecord: near and far depths as
    floats (the record's integers / (2^32 - 1)) and the names on the stack at the hit."""
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near = int(near) / _DIVISOR
        self.far = int(far) / _DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, (int, np.integer)):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            return getattr(self, key)
        raise KeyError(key)

    def __repr__(self):
        return f"GLSelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


class FeedbackVertex:
    """A vertex of the parsed feedback buffer (PyOpenGL's OpenGL.GL.feedback.Vertex)."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"Vertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def _hit_records(buf, count):
    """PyOpenGL's GLSelectRecord.fromArray: ``count`` records from the start of ``buf``."""
    out, i = [], 0
    for _ in range(count):
        if i + 2 >= len(buf):
            break
        n = int(buf[i])
        out.append(GLSelectRecord(buf[i + 1], buf[i + 2], [int(v) for v in buf[i + 3:i + 3 + n]]))
        i += 3 + n
    return out


_SINGLE = (C.GL_POINT_TOKEN, C.GL_BITMAP_TOKEN, C.GL_DRAW_PIXEL_TOKEN, C.GL_COPY_PIXEL_TOKEN)
_DOUBLE = (C.GL_LINE_TOKEN, C.GL_LINE_RESET_TOKEN)


def _parse_feedback(buf, count, gltype):
    """PyOpenGL's parseFeedback: the first ``count`` values of ``buf`` as records."""
    ncoord, with_color, with_tex = S.FEEDBACK_TYPES[gltype]

    def vertex(i):
        end = i + ncoord
        v = FeedbackVertex(buf[i:end])
        if with_color:
            v.color, end = buf[end:end + 4], end + 4
        if with_tex:
            v.texture, end = buf[end:end + 4], end + 4
        return v, end

    out, i = [], 0
    while i < count:
        token = int(buf[i])
        i += 1
        if token in _SINGLE:
            v, i = vertex(i)
            out.append((token, v))
        elif token in _DOUBLE:
            v0, i = vertex(i)
            v1, i = vertex(i)
            out.append((token, v0, v1))
        elif token == C.GL_PASS_THROUGH_TOKEN:
            out.append((token, buf[i]))
            i += 1
        elif token == C.GL_POLYGON_TOKEN:
            n = int(buf[i])
            i += 1
            rec = [token]
            for _ in range(n):
                v, i = vertex(i)
                rec.append(v)
            out.append(tuple(rec))
        else:
            raise ValueError(f"glRenderMode: unrecognised token {token} in the feedback buffer")
    return out


@entry
def _render_mode(ctx, mode):
    """Mesa's _mesa_RenderMode: -> (the mode left, its count or -1 on overflow)."""
    mode = as_enum(mode, "mode")
    rm = S.of(ctx.state)
    if mode not in (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK):
        reject(C.GL_INVALID_ENUM)
    old, result = rm.mode, 0
    if old == C.GL_SELECT:
        if rm.hit_flag:
            rm.write_hit()
        result = -1 if rm.select_count > rm.select_size else rm.hits
        rm.select_count = rm.hits = 0
        rm.names = []
    elif old == C.GL_FEEDBACK:
        result = -1 if rm.feedback_count > rm.feedback_size else rm.feedback_count
        rm.feedback_count = 0
    rm.mode = mode
    # no buffer for the new mode: an error, yet the mode changes (as in Mesa)
    missing = (mode == C.GL_SELECT and rm.select_size == 0) or \
        (mode == C.GL_FEEDBACK and rm.feedback_size == 0)
    if missing:
        record_error(ctx, C.GL_INVALID_OPERATION, glRenderMode, (mode,))
    return old, result


def glRenderMode(mode):
    left = _render_mode(mode)
    if left is None:                  # the call failed (error checking off)
        return 0
    old, result = left
    if old == C.GL_RENDER:
        return result
    if result < 0:
        which = "glSelectBuffer" if old == C.GL_SELECT else "glFeedbackBuffer"
        raise GLError(err=C.GL_STACK_OVERFLOW, description=f"{which} too small to hold"
                      " selection results", baseOperation=glRenderMode, cArguments=(mode,))
    rm = S.of(current().state)
    if old == C.GL_SELECT:
        return _hit_records(rm.select_buffer, result)
    return _parse_feedback(rm.feedback_buffer, result, rm.feedback_type)


glRenderMode.__doc__ = _render_mode.__doc__


def _buffer(size, given, dtype, what):
    if given is None:
        return np.zeros(max(size, 0), dtype)
    if not isinstance(given, np.ndarray):
        try:                                # a ctypes array or another writable buffer
            given = np.frombuffer(memoryview(given).cast("B"), dtype)
        except (TypeError, ValueError):
            pass
    if not (isinstance(given, np.ndarray) and given.dtype == dtype and given.ndim == 1
            and given.flags.writeable and given.flags.c_contiguous):
        raise TypeError(f"{what}: buffer must be a writable 1-D NumPy {np.dtype(dtype).name} "
                        f"array (or None for a new one), got {type(given).__name__}")
    if given.size < size:
        raise ValueError(f"{what}: size is {size} but the buffer holds {given.size} values")
    return given


@entry
def _select_buffer(ctx, size, buffer):
    rm = S.of(ctx.state)
    if size < 0:
        reject(C.GL_INVALID_VALUE)
    if rm.mode == C.GL_SELECT:
        reject(C.GL_INVALID_OPERATION)
    rm.select_buffer, rm.select_size, rm.select_count = buffer, size, 0
    rm.reset_hit()


def glSelectBuffer(size, buffer=None):
    """Return the uint32 array hit records are written into (made when not given)."""
    size = as_int(size, "size")
    buffer = _buffer(size, buffer, np.uint32, "glSelectBuffer")
    _select_buffer(size, buffer)
    return buffer


@entry
def _feedback_buffer(ctx, size, gltype, buffer):
    rm = S.of(ctx.state)
    if rm.mode == C.GL_FEEDBACK:
        reject(C.GL_INVALID_OPERATION)
    if size < 0:
        reject(C.GL_INVALID_VALUE)
    if gltype not in S.FEEDBACK_TYPES:
        reject(C.GL_INVALID_ENUM)
    rm.feedback_buffer, rm.feedback_size, rm.feedback_type = buffer, size, gltype
    rm.feedback_count = 0


def glFeedbackBuffer(size, type, buffer=None):
    """Return the float32 array feedback is written into (made when not given)."""
    size, gltype = as_int(size, "size"), as_enum(type, "type")
    buffer = _buffer(size, buffer, np.float32, "glFeedbackBuffer")
    _feedback_buffer(size, gltype, buffer)
    return buffer


def _selecting(ctx):
    """The render-mode state in GL_SELECT (after writing a pending hit record), else None."""
    rm = S.of(ctx.state)
    if rm.mode != C.GL_SELECT:
        return None                         # the name stack calls are ignored otherwise
    if rm.hit_flag:
        rm.write_hit()
    return rm


@entry
def glInitNames(ctx):
    rm = _selecting(ctx)
    if rm is not None:
        rm.names = []
        rm.reset_hit()


@entry
def glLoadName(ctx, name):
    name = as_int(name, "name") & 0xFFFFFFFF
    rm = S.of(ctx.state)
    if rm.mode != C.GL_SELECT:
        return
    if not rm.names:
        reject(C.GL_INVALID_OPERATION)
    _selecting(ctx).names[-1] = name


@entry
def glPushName(ctx, name):
    name = as_int(name, "name") & 0xFFFFFFFF
    rm = _selecting(ctx)
    if rm is None:
        return
    if len(rm.names) >= S.MAX_NAME_STACK_DEPTH:
        reject(C.GL_STACK_OVERFLOW)
    rm.names.append(name)


@entry
def glPopName(ctx):
    rm = _selecting(ctx)
    if rm is None:
        return
    if not rm.names:
        reject(C.GL_STACK_UNDERFLOW)
    rm.names.pop()


@entry
def glPassThrough(ctx, token):
    token = as_float(token, "token")
    rm = S.of(ctx.state)
    if rm.mode == C.GL_FEEDBACK:
        rm.feedback((C.GL_PASS_THROUGH_TOKEN, token))


def _rm(c):
    return S.of(c.state)


register(C.GL_RENDER_MODE, lambda c: (_rm(c).mode,))
register(C.GL_NAME_STACK_DEPTH, lambda c: (len(_rm(c).names),))
register(C.GL_MAX_NAME_STACK_DEPTH, lambda c: (S.MAX_NAME_STACK_DEPTH,))
register(C.GL_SELECTION_BUFFER_SIZE, lambda c: (_rm(c).select_size,))
register(C.GL_FEEDBACK_BUFFER_SIZE, lambda c: (_rm(c).feedback_size,))
register(C.GL_FEEDBACK_BUFFER_TYPE, lambda c: (_rm(c).feedback_type,))
