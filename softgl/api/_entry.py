"""The wrapper every gl* entry point goes through, and argument conversion helpers.

An entry point is written ``def glFoo(ctx, ...)``; ``@entry`` finds the current context, draws
the immediate-mode primitives it has batched (for every call outside glBegin/glEnd but glBegin:
softgl.pipeline.Pending), refuses calls between glBegin and glEnd (GL_INVALID_OPERATION) unless
the call is allowed there, and turns ``reject(code)`` into the GL error: recorded for
glGetError, and raised as ``softgl.GLError`` when ``softgl.ERROR_CHECKING`` is true (PyOpenGL's
default behaviour).
"""
import functools
import numbers
import sys

import numpy as np

from .. import constants as C
from ..context import _tls, current
from ..errors import GLError, _Reject
from ..state.derived import CHANGED_ANY, CHANGED_MATERIALS, CHANGED_MATRICES, CHANGED_NOTHING


def reject(code):
    """Abort the current entry point with GL error ``code``; nothing has been changed."""
    raise _Reject(code)


def record_error(ctx, code, fn, args):
    st = ctx.state
    if st.list_depth > 0:
        # A display list runs on after a command of it fails (5.4); under error checking the
        # first failure is raised when the outermost glCallList / glEndList returns.
        if st.deferred_error is None:
            st.deferred_error = (code, fn, args)
    elif sys.modules["softgl"].ERROR_CHECKING:
        # PyOpenGL calls glGetError after each call, which also clears the flag.
        st.pending_error = C.GL_NO_ERROR
        raise GLError(err=code, baseOperation=fn, cArguments=args)
    if st.pending_error == C.GL_NO_ERROR:
        st.pending_error = code


def raise_deferred(ctx):
    """After a display list has run (outermost level): raise its first failure, as PyOpenGL's
    check after glCallList would, when error checking is on."""
    st = ctx.state
    failure, st.deferred_error = st.deferred_error, None
    if failure is not None and sys.modules["softgl"].ERROR_CHECKING:
        st.pending_error = C.GL_NO_ERROR
        code, fn, args = failure
        raise GLError(err=code, baseOperation=fn, cArguments=args)


# Commands executed immediately even while a display list is compiled (5.4), besides every
# glGet*/glIs*; glDraw* record their vertices as batches themselves (softgl.api.lists).
NOT_COMPILED = {"glReadPixels", "glFinish", "glFlush", "glEnableClientState",
                "glDisableClientState", "glVertexPointer", "glColorPointer", "glNormalPointer",
                "glPixelStorei", "glPixelStoref", "glPushClientAttrib", "glPopClientAttrib",
                "glNewList", "glEndList", "glGenLists", "glDeleteLists", "glBegin",
                "glDrawArrays", "glDrawElements", "glDrawRangeElements", "glMultiDrawArrays",
                "glInterleavedArrays", "glRenderMode", "glSelectBuffer",
                "glFeedbackBuffer"}


# What a call may change of the state a draw derives (softgl.state.derived.derive builds on the
# last derived state when only the matrices changed): queries, the draws and pixel
# rectangles, glBegin/glEnd (whose effects on the current values the derived state does not
# read) and the raster position change nothing of it; glMaterial says CHANGED_MATERIALS (the
# materials are packed again for every draw, by value: the flag tells a pending batch to
# derive the next primitive's state); the matrix calls the matrices; everything else anything.
_MATERIALS = {"glMaterialf", "glMateriali", "glMaterialfv", "glMaterialiv"}
_CHANGES_NOTHING = {"glBegin", "glEnd", "glFinish", "glFlush", "glDrawArrays", "glDrawElements",
                    "glDrawRangeElements", "glMultiDrawArrays", "_rect", "glClear",
                    "glReadPixels", "glDrawPixels", "glCopyPixels", "glBitmap",
                    "_raster_pos_entry", "_window_pos_entry"}
_CHANGES_MATRICES = {"glMatrixMode", "glLoadIdentity", "glLoadMatrixf", "glMultMatrixf",
                     "glLoadTransposeMatrixf", "glMultTransposeMatrixf", "glPushMatrix",
                     "glPopMatrix", "glTranslatef", "glScalef", "glRotatef", "glFrustum",
                     "glOrtho"}


# The calls that leave the batched immediate-mode primitives pending (softgl.pipeline.Pending
# takes the next primitive with the matrices and materials they set: its state is derived at
# its glEnd; the batch is drawn first when they cannot go together).
_DEFERS = _MATERIALS | _CHANGES_MATRICES


def _changes(name):
    if name in _CHANGES_NOTHING or name.startswith(("glGet", "glIs")):
        return CHANGED_NOTHING
    if name in _MATERIALS:
        return CHANGED_MATERIALS
    return CHANGED_MATRICES if name in _CHANGES_MATRICES else CHANGED_ANY


def entry(fn=None, *, in_begin=False, compiled=None):
    """Decorate ``fn(ctx, *args)`` as the gl entry point ``fn(*args)``.

    ``compiled``: between glNewList and glEndList the call is recorded into the display list
    (and not executed); commands the spec executes immediately (queries, client state,
    glReadPixels, the list commands themselves) say ``compiled=False``."""
    def wrap(f):
        name = f.__name__
        flushes = name != "glBegin" and name not in _DEFERS
        finishes = name in ("glFinish", "glFlush")
        changes = _changes(name)
        record = compiled if compiled is not None else not (
            name in NOT_COMPILED or name.startswith(("glGet", "glIs")))

        @functools.wraps(f)
        def gl_call(*args, **kwargs):
            ctx = getattr(_tls, "context", None)
            if ctx is None:
                ctx = current()                         # (raises NoContextError)
            st = ctx.state
            # Batched immediate-mode primitives are drawn before any other call outside
            # glBegin/glEnd: it may change the state they were derived with or read pixels
            # (glBegin itself may add to the batch: softgl.pipeline.submit_immediate).
            if ctx.pending is not None and flushes and st.begin_mode is None:
                ctx.flush_pending()
            if changes:
                ctx.changed |= changes
            if finishes:
                ctx.finish_drawing()                    # (the queued triangles too)
            if st.compiling is not None and record and st.begin_mode is None:
                return st.compiling.record_call(st, gl_call, args, kwargs)
            if st.begin_mode is not None and not in_begin:
                return record_error(ctx, C.GL_INVALID_OPERATION, gl_call, args)
            try:
                return f(ctx, *args, **kwargs)
            except _Reject as r:
                return record_error(ctx, r.code, gl_call, args)
        return gl_call
    return wrap(fn) if fn is not None else wrap


# --- argument conversion: a wrong Python type is a TypeError with a readable message ---

def as_enum(v, what="enum"):
    if type(v) is int:                                  # (the common case, first)
        return v
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Integral, np.integer)):
        raise TypeError(f"{what} must be a GL enum (int), got {type(v).__name__} {v!r}")
    return int(v)


def as_int(v, what="value"):
    if type(v) is int:
        return v
    if isinstance(v, (numbers.Integral, np.integer)):
        return int(v)
    if isinstance(v, (numbers.Real, np.floating)) and float(v).is_integer():
        return int(v)
    raise TypeError(f"{what} must be an int, got {type(v).__name__} {v!r}")


def as_float(v, what="value"):
    if type(v) is float:
        return v
    if type(v) is int:                                  # (glRotatef(a, 1, 1, 0))
        return float(v)
    if isinstance(v, (numbers.Real, np.number)) and not isinstance(v, complex):
        return float(v)
    raise TypeError(f"{what} must be a number, got {type(v).__name__} {v!r}")


def as_bool(v, what="flag"):
    if isinstance(v, (numbers.Real, np.number)):
        return bool(v)
    raise TypeError(f"{what} must be GL_TRUE/GL_FALSE or a bool, got {type(v).__name__} {v!r}")


def as_vector(v, n, what="vector", dtype=np.float64):
    """A sequence or array of at least n numbers -> float64 array of the first n."""
    try:
        a = np.asarray(v, dtype=dtype).reshape(-1)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be a sequence of {n} numbers, got {type(v).__name__}") from None
    if a.size < n:
        raise ValueError(f"{what} needs {n} values, got {a.size}")
    return a[:n]
