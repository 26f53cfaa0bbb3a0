"""Buffer objects (GL 1.5, 2.9): named data stores, the GL_ARRAY_BUFFER and
GL_ELEMENT_ARRAY_BUFFER bindings, and how a vertex array or glDrawElements reads one.

A client array specified while a buffer is bound to GL_ARRAY_BUFFER records the buffer and the
offset (ClientArray.buffer / .offset); its bytes are read from the buffer's store at draw time,
so glBufferData / glBufferSubData after glVertexPointer are seen, as in GL.
"""
import ctypes

import numpy as np

from .. import constants as C

TARGETS = (C.GL_ARRAY_BUFFER, C.GL_ELEMENT_ARRAY_BUFFER)
USAGES = (C.GL_STREAM_DRAW, C.GL_STREAM_READ, C.GL_STREAM_COPY, C.GL_STATIC_DRAW,
          C.GL_STATIC_READ, C.GL_STATIC_COPY, C.GL_DYNAMIC_DRAW, C.GL_DYNAMIC_READ,
          C.GL_DYNAMIC_COPY)
ACCESSES = (C.GL_READ_ONLY, C.GL_WRITE_ONLY, C.GL_READ_WRITE)


class BufferObject:
    """One buffer object: its data store (uint8) and parameters (table 2.6)."""

    def __init__(self, name):
        self.name = name
        self.data = np.zeros(0, np.uint8)
        self.usage = C.GL_STATIC_DRAW
        self.access = C.GL_READ_WRITE
        self.mapped = False

    def view(self, offset):
        """The store's bytes from ``offset`` on (empty past its end)."""
        return self.data[min(offset, self.data.size):]


class BufferState:
    """The buffer objects of a context (shared state) and its two bindings."""

    def __init__(self):
        self.objects = {}                 # name -> BufferObject (made when first bound)
        self.reserved = set()             # names glGenBuffers returned, not bound yet
        self.next_name = 1
        self.bound = {t: None for t in TARGETS}


def of(st):
    """The buffer state of raw state ``st``, made on first use."""
    bs = getattr(st, "buffer_state", None)
    if bs is None:
        bs = st.buffer_state = BufferState()
    return bs


def bound(st, target):
    """The buffer object bound to ``target``, or None."""
    bs = getattr(st, "buffer_state", None)
    return None if bs is None else bs.bound[target]


def as_offset(pointer):
    """What a glXPointer / glDrawElements call passes while a buffer is bound -> a byte offset
    (PyOpenGL passes None, an int or ctypes.c_void_p(offset)); None when it is data."""
    if pointer is None:
        return 0
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, bool):
        return int(pointer)
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    return None


def array_bytes(a):
    """The bytes of client array ``a``: its pointer's, or its buffer object's from its offset."""
    buf = getattr(a, "buffer", None)
    return a.data if buf is None else buf.view(a.offset)
