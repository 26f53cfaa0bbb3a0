"""Buffer objects (GL 1.5, 2.9) in PyOpenGL's forms, and their ARB_vertex_buffer_object names.

glGenBuffers(n) returns one np.uint32 for n == 1, else an array; glBufferData takes
(target, size, data, usage) or PyOpenGL's (target, data, usage); glBufferSubData (target,
offset, size, data) or (target, offset, data); glGetBufferSubData returns the bytes as a uint8
array when no array is given; glMapBuffer returns the address of the data store (an int, as
PyOpenGL's c_void_p value), valid until glUnmapBuffer.  Vertex arrays specified while a buffer is
bound to GL_ARRAY_BUFFER read it from their offset, and glDrawElements reads its indices from the
GL_ELEMENT_ARRAY_BUFFER (softgl.state.buffers, softgl.api.geometry).  None of these commands is
compiled into a display list (5.4).
"""
import numpy as np

from .. import constants as C
from ..state import buffers as B
from ._entry import as_enum, as_int, entry, reject
from .query import register

__all__ = ["glGenBuffers", "glBindBuffer", "glBufferData", "glBufferSubData",
           "glGetBufferSubData", "glDeleteBuffers", "glIsBuffer", "glMapBuffer", "glUnmapBuffer",
           "glGetBufferParameteriv", "glGetBufferPointerv"]


def _target(target):
    target = as_enum(target, "target")
    if target not in B.TARGETS:
        reject(C.GL_INVALID_ENUM)
    return target


def _bound(ctx, target):
    """The buffer bound to ``target``: binding 0 is GL_INVALID_OPERATION for data calls."""
    buf = B.of(ctx.state).bound[_target(target)]
    if buf is None:
        reject(C.GL_INVALID_OPERATION)
    return buf


def _bytes(data, what):
    """Data as PyOpenGL accepts it -> its bytes (uint8), or None for "no data"."""
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    try:
        a = np.ascontiguousarray(data)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: data must be a NumPy array, a sequence or bytes, got "
                        f"{type(data).__name__}") from None
    if a.dtype == object or a.dtype.kind not in "biuf":
        raise TypeError(f"{what}: data must hold numbers, got {a.dtype}")
    if a.dtype.kind == "f" and a.dtype != np.float32 and not isinstance(data, np.ndarray):
        a = a.astype(np.float32)         # a Python list of floats: GLfloat, as PyOpenGL does
    if a.dtype.kind in "iu" and not isinstance(data, np.ndarray):
        a = a.astype(np.int32)
    return a.reshape(-1).view(np.uint8)


@entry(compiled=False)
def glGenBuffers(ctx, n, buffers=None):
    n = as_int(n, "n")
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    bs = B.of(ctx.state)
    names = np.arange(bs.next_name, bs.next_name + n, dtype=np.uint32)
    bs.next_name += n
    bs.reserved.update(int(v) for v in names)
    if buffers is not None:
        np.asarray(buffers).reshape(-1)[:n] = names
    return names[0] if n == 1 else names


@entry(compiled=False)
def glBindBuffer(ctx, target, buffer):
    target = _target(target)
    name = as_int(buffer, "buffer")
    bs = B.of(ctx.state)
    if name == 0:
        bs.bound[target] = None
        return
    obj = bs.objects.get(name)
    if obj is None:                              # a name binds (and creates) its object
        obj = bs.objects[name] = B.BufferObject(name)
        bs.reserved.discard(name)
        bs.next_name = max(bs.next_name, name + 1)
    bs.bound[target] = obj


@entry(compiled=False)
def glBufferData(ctx, target, size, data=None, usage=None):
    if usage is None:                             # PyOpenGL's glBufferData(target, data, usage)
        size, data, usage = None, size, data
    buf = _bound(ctx, target)
    usage = as_enum(usage, "usage")
    if usage not in B.USAGES:
        reject(C.GL_INVALID_ENUM)
    raw = _bytes(data, "glBufferData")
    size = raw.size if size is None else as_int(size, "size")
    if size < 0:
        reject(C.GL_INVALID_VALUE)
    if raw is not None and raw.size < size:
        raise ValueError(f"glBufferData: size is {size} bytes but the data holds {raw.size}")
    store = np.zeros(size, np.uint8)
    if raw is not None:
        store[:] = raw[:size]
    buf.data, buf.usage, buf.mapped = store, usage, False


@entry(compiled=False)
def glBufferSubData(ctx, target, offset, size=None, data=None):
    if data is None:                              # glBufferSubData(target, offset, data)
        size, data = None, size
    buf = _bound(ctx, target)
    offset = as_int(offset, "offset")
    raw = _bytes(data, "glBufferSubData")
    if raw is None:
        raise TypeError("glBufferSubData: data is required")
    size = raw.size if size is None else as_int(size, "size")
    if offset < 0 or size < 0 or offset + size > buf.data.size:
        reject(C.GL_INVALID_VALUE)
    if buf.mapped:
        reject(C.GL_INVALID_OPERATION)
    if raw.size < size:
        raise ValueError(f"glBufferSubData: size is {size} bytes but the data holds {raw.size}")
    buf.data[offset:offset + size] = raw[:size]


@entry(compiled=False)
def glGetBufferSubData(ctx, target, offset, size, data=None):
    buf = _bound(ctx, target)
    offset, size = as_int(offset, "offset"), as_int(size, "size")
    if offset < 0 or size < 0 or offset + size > buf.data.size:
        reject(C.GL_INVALID_VALUE)
    if buf.mapped:
        reject(C.GL_INVALID_OPERATION)
    out = buf.data[offset:offset + size].copy()
    if data is None:
        return out
    np.asarray(data).reshape(-1).view(np.uint8)[:size] = out
    return data


def _names(buffers, n=None):
    a = np.atleast_1d(np.asarray(buffers)).reshape(-1)
    return [int(v) for v in (a if n is None else a[:n])]


@entry(compiled=False)
def glDeleteBuffers(ctx, n, buffers=None):
    """glDeleteBuffers(n, names) or glDeleteBuffers(names)."""
    names = _names(n) if buffers is None else _names(buffers, as_int(n, "n"))
    if buffers is not None and as_int(n, "n") < 0:
        reject(C.GL_INVALID_VALUE)
    bs = B.of(ctx.state)
    st = ctx.state
    for name in names:
        obj = bs.objects.pop(name, None)
        bs.reserved.discard(name)
        if obj is None:
            continue
        for t in B.TARGETS:                       # a deleted buffer is unbound (2.9)
            if bs.bound[t] is obj:
                bs.bound[t] = None
        for a in st.arrays.values():
            if getattr(a, "buffer", None) is obj:
                a.buffer, a.data = None, None


@entry(compiled=False)
def glIsBuffer(ctx, buffer):
    return C.GL_TRUE if as_int(buffer, "buffer") in B.of(ctx.state).objects else C.GL_FALSE


@entry(compiled=False)
def glMapBuffer(ctx, target, access):
    buf = _bound(ctx, target)
    access = as_enum(access, "access")
    if access not in B.ACCESSES:
        reject(C.GL_INVALID_ENUM)
    if buf.mapped:
        reject(C.GL_INVALID_OPERATION)
    buf.mapped, buf.access = True, access
    return buf.data.ctypes.data if buf.data.size else None


@entry(compiled=False)
def glUnmapBuffer(ctx, target):
    buf = _bound(ctx, target)
    if not buf.mapped:
        reject(C.GL_INVALID_OPERATION)
    buf.mapped = False
    return C.GL_TRUE


_PARAMETERS = {C.GL_BUFFER_SIZE: lambda b: b.data.size, C.GL_BUFFER_USAGE: lambda b: b.usage,
               C.GL_BUFFER_ACCESS: lambda b: b.access,
               C.GL_BUFFER_MAPPED: lambda b: int(b.mapped)}


@entry(compiled=False)
def glGetBufferParameteriv(ctx, target, pname, params=None):
    pname = as_enum(pname, "pname")
    buf = _bound(ctx, target)
    if pname not in _PARAMETERS:
        reject(C.GL_INVALID_ENUM)
    return np.int32(_PARAMETERS[pname](buf))


@entry(compiled=False)
def glGetBufferPointerv(ctx, target, pname, params=None):
    buf = _bound(ctx, target)
    if as_enum(pname, "pname") != C.GL_BUFFER_MAP_POINTER:
        reject(C.GL_INVALID_ENUM)
    return buf.data.ctypes.data if buf.mapped and buf.data.size else None


def _binding(target):
    def get(c):
        buf = B.bound(c.state, target)
        return (0 if buf is None else buf.name,)
    return get


def _array_binding(which):
    def get(c):
        buf = getattr(c.state.arrays[which], "buffer", None)
        return (0 if buf is None else buf.name,)
    return get


register(C.GL_ARRAY_BUFFER_BINDING, _binding(C.GL_ARRAY_BUFFER))
register(C.GL_ELEMENT_ARRAY_BUFFER_BINDING, _binding(C.GL_ELEMENT_ARRAY_BUFFER))
register(C.GL_VERTEX_ARRAY_BUFFER_BINDING, _array_binding(C.GL_VERTEX_ARRAY))
register(C.GL_COLOR_ARRAY_BUFFER_BINDING, _array_binding(C.GL_COLOR_ARRAY))
register(C.GL_NORMAL_ARRAY_BUFFER_BINDING, _array_binding(C.GL_NORMAL_ARRAY))

# OpenGL.GL.ARB.vertex_buffer_object's names for the same calls
for _name in __all__[:]:
    globals()[_name + "ARB"] = globals()[_name]
    __all__.append(_name + "ARB")
