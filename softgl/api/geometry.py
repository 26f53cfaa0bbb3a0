"""Geometry: glBegin/glEnd and the current vertex attributes, client arrays and glDraw*.

glVertex/glColor/glNormal are the hot path of immediate mode: they only append to Python lists,
and glEnd turns those into one batch for the pipeline.
"""
import numpy as np

from .. import constants as C
from .. import pipeline
from ..context import current
from ..state import buffers
from ..state.texture import MAX_TEXTURE_UNITS
from ._entry import as_enum, as_int, entry, reject
from .fogcoord import set_fog_coord
from .state import glEnableClientState, glDisableClientState  # noqa: F401  (re-exported)

_GL_DTYPES = {
    C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
    C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
    C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64,
}
INDEX_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_INT)
_DTYPES = {t: np.dtype(d) for t, d in _GL_DTYPES.items()}


# --- the current colour and normal ------------------------------------------------------

def _num(v):
    try:
        return v + 0.0
    except TypeError:
        raise TypeError(f"expected a number, got {type(v).__name__} {v!r}") from None


def _set_color(r, g, b, a=1.0):
    ctx = current()
    st = ctx.state
    old, st.color = st.color, (_num(r), _num(g), _num(b), _num(a))
    # Mesa's vbo module updates colour material only when the current colour changes
    if st.begin_mode is not None:
        st.imm_color_called = True
    elif st.enabled[C.GL_COLOR_MATERIAL] and st.color != old:
        ctx.flush_pending()                   # batched primitives keep the old material
        st.track_color_material()


def _set_normal(x, y, z):
    current().state.normal = (_num(x), _num(y), _num(z))


def _vertex(x, y, z=0.0, w=1.0):
    st = current().state
    v = (_num(x), _num(y), _num(z), _num(w))
    if st.begin_mode is None:
        return                         # a vertex outside glBegin/glEnd has no effect
    st.imm_pos.extend(v)
    st.imm_col.extend(st.color)
    st.imm_nrm.extend(st.normal)
    for coords, unit in st.imm_tex:
        coords.extend(unit.texcoord)


# Integer colour components map to [0, 1] (signed: [-1, 1]) as table 2.9 of the spec gives.
_NORM = {
    "f": None, "d": None,
    "ub": 1.0 / 255, "us": 1.0 / 65535, "ui": 1.0 / 4294967295,
    "b": "s8", "s": "s16", "i": "s32",
}
_SIGNED = {"s8": 255.0, "s16": 65535.0, "s32": 4294967295.0}


def _normalizer(suffix):
    n = _NORM[suffix]
    if n is None:
        return lambda *c: c
    if isinstance(n, float):
        return lambda *c: tuple(_num(x) * n for x in c)
    d = _SIGNED[n]
    return lambda *c: tuple((2.0 * _num(x) + 1.0) / d for x in c)


def _make_attr_functions():
    out = {}
    for n in (2, 3, 4):
        for t in ("f", "d", "i", "s"):
            def vtx(*args, _n=n):
                if len(args) != _n:
                    raise TypeError(f"glVertex{_n} takes {_n} arguments, got {len(args)}")
                _vertex(*args)

            def vtxv(v, _n=n):
                _vertex(*tuple(v)[:_n]) if len(v) >= _n else _short(v, _n)
            out[f"glVertex{n}{t}"] = vtx
            out[f"glVertex{n}{t}v"] = vtxv
    for n in (3, 4):
        for t in _NORM:
            norm = _normalizer(t)

            def col(*args, _n=n, _norm=norm):
                if len(args) != _n:
                    raise TypeError(f"glColor{_n} takes {_n} arguments, got {len(args)}")
                _set_color(*_norm(*args))

            def colv(v, _n=n, _norm=norm):
                v = tuple(v)
                if len(v) < _n:
                    _short(v, _n)
                _set_color(*_norm(*v[:_n]))
            out[f"glColor{n}{t}"] = col
            out[f"glColor{n}{t}v"] = colv
    for t in ("f", "d", "b", "s", "i"):
        norm = _normalizer(t)

        def nrm(x, y, z, _norm=norm):
            _set_normal(*_norm(x, y, z))

        def nrmv(v, _norm=norm):
            v = tuple(v)
            if len(v) < 3:
                _short(v, 3)
            _set_normal(*_norm(*v[:3]))
        out[f"glNormal3{t}"] = nrm
        out[f"glNormal3{t}v"] = nrmv
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


def _short(v, n):
    raise ValueError(f"expected {n} values, got {len(v)}")


globals().update(_make_attr_functions())


# The hot calls of immediate mode, written out: one thread-local lookup, no helper calls.
from ..context import _tls  # noqa: E402


def _no_context():
    current()                                     # raises the clear NoContextError


def glVertex3f(x, y, z):
    ctx = getattr(_tls, "context", None)
    if ctx is None:
        return _no_context()
    st = ctx.state
    try:
        v = (x + 0.0, y + 0.0, z + 0.0, 1.0)
    except TypeError:
        raise TypeError(f"glVertex3f expects numbers, got {(x, y, z)!r}") from None
    if st.begin_mode is None:
        return
    st.imm_pos.extend(v)
    st.imm_col.extend(st.color)
    st.imm_nrm.extend(st.normal)
    if st.imm_tex:
        for coords, unit in st.imm_tex:
            coords.extend(unit.texcoord)


def glVertex2f(x, y):
    ctx = getattr(_tls, "context", None)
    if ctx is None:
        return _no_context()
    st = ctx.state
    try:
        v = (x + 0.0, y + 0.0, 0.0, 1.0)
    except TypeError:
        raise TypeError(f"glVertex2f expects numbers, got {(x, y)!r}") from None
    if st.begin_mode is None:
        return
    st.imm_pos.extend(v)
    st.imm_col.extend(st.color)
    st.imm_nrm.extend(st.normal)
    if st.imm_tex:
        for coords, unit in st.imm_tex:
            coords.extend(unit.texcoord)


def glNormal3f(x, y, z):
    ctx = getattr(_tls, "context", None)
    if ctx is None:
        return _no_context()
    try:
        ctx.state.normal = (x + 0.0, y + 0.0, z + 0.0)
    except TypeError:
        raise TypeError(f"glNormal3f expects numbers, got {(x, y, z)!r}") from None


def glColor3f(r, g, b):
    ctx = getattr(_tls, "context", None)
    if ctx is None:
        return _no_context()
    st = ctx.state
    old = st.color
    try:
        st.color = (r + 0.0, g + 0.0, b + 0.0, 1.0)
    except TypeError:
        raise TypeError(f"glColor3f expects numbers, got {(r, g, b)!r}") from None
    if st.begin_mode is not None:
        st.imm_color_called = True
    elif st.enabled[C.GL_COLOR_MATERIAL] and st.color != old:
        ctx.flush_pending()                   # batched primitives keep the old material
        st.track_color_material()


glVertex3d, glVertex2d, glNormal3d, glColor3d = glVertex3f, glVertex2f, glNormal3f, glColor3f


def submit(ctx, batch):
    """Draw ``batch``, or record it when a display list is being compiled."""
    st = ctx.state
    if st.compiling is not None:
        st.compiling.record_batch(st, batch, False, None)
    else:
        pipeline.draw(ctx, batch)


# --- glBegin / glEnd ----------------------------------------------------------------------

@entry
def glBegin(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in pipeline.assembly.ALL_MODES:
        reject(C.GL_INVALID_ENUM)
    st = ctx.state
    if st.compiling is not None:
        st.compiling.begin(st)
    st.begin_mode = mode
    # flat lists of floats: appending a tuple to a list costs a tenth of appending it to an
    # array.array (which converts item by item); glEnd makes one NumPy array of each
    st.imm_pos, st.imm_col, st.imm_nrm = [], [], []
    st.imm_materials = []                     # glMaterial calls until glEnd
    # texture coordinates: (coordinates, unit) of each unit given a glTexCoord since glBegin
    # (the other units' vertices take their current coordinates, one row for the draw)
    st.imm_tex = []
    st.imm_tex_units = {}
    st.imm_fog = None                         # glFogCoord inside: per vertex (fogcoord.py)
    st.imm_color_start = st.color
    st.imm_color_called = False               # a glColor inside: the colour is per vertex
    st.material_pending = set()               # Mesa commits pending glMaterial calls here
    # the (front, back) materials at glBegin, copied by the first glMaterial inside
    # (softgl.api.lighting) before it changes them
    st.imm_material_start = None


@entry(in_begin=True)
def glEnd(ctx):
    st = ctx.state
    if st.begin_mode is None:
        reject(C.GL_INVALID_OPERATION)
    mode, pos, col, nrm = st.begin_mode, st.imm_pos, st.imm_col, st.imm_nrm
    changes = st.imm_materials
    materials = (st.imm_material_start, changes) if changes else None
    texcoord = _imm_texcoords(st)
    fogcoord = None if st.imm_fog is None else np.frombuffer(st.imm_fog, np.float64)
    st.begin_mode = None
    st.imm_pos = st.imm_col = st.imm_nrm = st.imm_materials = None
    st.imm_tex, st.imm_tex_units = [], {}
    if st.compiling is not None:
        if pos:
            batch = pipeline.Batch(mode, _rows(pos, 4), _rows(col, 4), _rows(nrm, 3), materials,
                                   texcoord=texcoord, fogcoord=fogcoord)
            st.compiling.record_batch(st, batch, True, changes)
        return
    if st.color != st.imm_color_start:        # the material follows a changed colour
        if st.enabled[C.GL_COLOR_MATERIAL]:
            ctx.flush_pending()               # (the batched primitives keep the old one)
        st.track_color_material()
    if not pos:
        return
    if not st.imm_color_called:
        # No glColor inside glBegin/glEnd: one constant colour, as Mesa's vbo module sends it
        # (and colour material then leaves the material as it tracked it).  After a glColor,
        # even of the current value, Mesa sends the colour per vertex.
        colors = np.array([col[:4]], np.float64)
    else:
        colors = _rows(col, 4)
    batch = pipeline.Batch(mode, _rows(pos, 4), colors, _rows(nrm, 3), materials,
                           texcoord=texcoord, fogcoord=fogcoord)
    pipeline.submit_immediate(ctx, batch)     # batched with the next ones while state holds


def _rows(values, width):
    """The flat list of floats glBegin .. glEnd gathered as float64 rows of ``width``
    (np.fromiter: 3.3 against 5.4 ms for the 120,000 of 30,000 positions)."""
    return np.fromiter(values, np.float64, len(values)).reshape(-1, width)


def _imm_texcoords(st):
    """The batch's texcoord field for the vertices since glBegin: per unit given a glTexCoord
    inside, its coordinates per vertex; None for the others (and None when there are none)."""
    if not st.imm_tex_units:
        return None
    out = [None] * MAX_TEXTURE_UNITS
    for u, coords in st.imm_tex_units.items():
        out[u] = _rows(coords, 4)
    return out


def track_texcoord(st, u):
    """Between glBegin and glEnd, before unit u's current texture coordinates change: from now
    on its vertices carry coordinates of their own (those before take the value they had)."""
    if u in st.imm_tex_units:
        return
    unit = st.texture.units[u]
    coords = list(unit.texcoord) * (len(st.imm_pos) // 4)
    st.imm_tex_units[u] = coords
    st.imm_tex.append((coords, unit))


def set_texcoord(ctx, u, coords):
    """Unit u's current texture coordinates (s, t, r, q): glTexCoord (unit 0) and
    glMultiTexCoord; between glBegin and glEnd they go with the following vertices.  While a
    display list is compiled the call is recorded and the value kept too (as glColor's is), so
    that vertices after it in the list that carry no coordinates of their own take it."""
    st = ctx.state
    if st.begin_mode is not None:
        track_texcoord(st, u)
    elif st.compiling is not None:
        st.compiling.record_call(st, _replay_texcoord, (u, coords), {})
    st.texture.units[u].texcoord = coords


def _replay_texcoord(u, coords):
    set_texcoord(current(), u, coords)


# --- client arrays ------------------------------------------------------------------------

def _as_pointer(pointer, gltype, what):
    """What a glXPointer call was given -> an array whose bytes are the GL array's memory."""
    dtype = _GL_DTYPES[gltype]
    if buffers.as_offset(pointer) is not None:
        raise TypeError(f"{what}: an offset ({pointer!r}) needs a buffer object bound to"
                        " GL_ARRAY_BUFFER; bind one (glBindBuffer) or pass the data itself"
                        " (a NumPy array, a sequence or bytes)")
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, dtype=np.uint8)
    if isinstance(pointer, np.ndarray) and pointer.dtype == dtype:
        return np.ascontiguousarray(pointer)
    try:
        return np.ascontiguousarray(np.asarray(pointer, dtype=np.float64).astype(dtype))
    except (TypeError, ValueError):
        raise TypeError(f"{what}: pointer must be a NumPy array, a sequence of numbers or bytes,"
                        f" got {type(pointer).__name__}") from None


def _pointer(ctx, array, size, gltype, stride, pointer, sizes, types, what):
    size = as_int(size, "size")
    gltype = as_enum(gltype, "type")
    stride = as_int(stride, "stride")
    if gltype not in types:
        reject(C.GL_INVALID_ENUM)
    if size not in sizes or stride < 0:
        reject(C.GL_INVALID_VALUE)
    # a buffer bound to GL_ARRAY_BUFFER: the pointer is an offset into it (GL 1.5, 2.9.1)
    buf = buffers.bound(ctx.state, C.GL_ARRAY_BUFFER)
    offset = None if buf is None else buffers.as_offset(pointer)
    data = _as_pointer(pointer, gltype, what) if offset is None else buf.view(offset)
    a = ctx.state.arrays[array]
    a.size, a.type, a.stride, a.data, a.source = size, gltype, stride, data, pointer
    a.buffer, a.offset = (None, 0) if offset is None else (buf, offset)


@entry
def glVertexPointer(ctx, size, type, stride, pointer):
    _pointer(ctx, C.GL_VERTEX_ARRAY, size, type, stride, pointer, (2, 3, 4),
             (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE), "glVertexPointer")


@entry
def glColorPointer(ctx, size, type, stride, pointer):
    _pointer(ctx, C.GL_COLOR_ARRAY, size, type, stride, pointer, (3, 4),
             tuple(_GL_DTYPES), "glColorPointer")


@entry
def glNormalPointer(ctx, type, stride, pointer):
    _pointer(ctx, C.GL_NORMAL_ARRAY, 3, type, stride, pointer, (3,),
             (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE), "glNormalPointer")


def glVertexPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glVertexPointer(a.shape[-1] if a.ndim > 1 else 3, C.GL_FLOAT, 0, a)


def glVertexPointerd(pointer):
    a = np.asarray(pointer, dtype=np.float64)
    glVertexPointer(a.shape[-1] if a.ndim > 1 else 3, C.GL_DOUBLE, 0, a)


def glColorPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glColorPointer(a.shape[-1] if a.ndim > 1 else 4, C.GL_FLOAT, 0, a)


def glColorPointerub(pointer):
    a = np.asarray(pointer, dtype=np.uint8)
    glColorPointer(a.shape[-1] if a.ndim > 1 else 4, C.GL_UNSIGNED_BYTE, 0, a)


def glNormalPointerf(pointer):
    glNormalPointer(C.GL_FLOAT, 0, np.asarray(pointer, dtype=np.float32))


def glNormalPointerd(pointer):
    glNormalPointer(C.GL_DOUBLE, 0, np.asarray(pointer, dtype=np.float64))


_ARRAY_NAMES = {C.GL_VERTEX_ARRAY: "vertex", C.GL_COLOR_ARRAY: "colour",
                C.GL_NORMAL_ARRAY: "normal", C.GL_TEXTURE_COORD_ARRAY: "texture coordinate",
                C.GL_FOG_COORD_ARRAY: "fog coordinate"}
_NOT_NORMALIZED = (C.GL_VERTEX_ARRAY, C.GL_TEXTURE_COORD_ARRAY)   # integers taken as they are


def _fetch(a, indices, which, out=None):
    """Gather elements ``indices`` (an index array, or a range as a slice) of client array
    ``a`` -> float64 (M, size), normalised as the spec says for colours and normals of integer
    type; into the first columns of ``out`` (M, >= size) when given."""
    dtype = _DTYPES[a.type]
    raw = buffers.array_bytes(a).reshape(-1).view(np.uint8)
    elem = a.size * dtype.itemsize
    stride = a.stride or elem
    n = raw.nbytes
    count = 0 if n < elem else (n - elem) // stride + 1          # (_array_length)
    last = (indices.stop - 1 if indices.stop > indices.start else -1) if isinstance(indices, slice) \
        else (int(indices.max()) if indices.size else -1)
    if last >= count:
        raise ValueError(f"index {last} reads past the end of the {_ARRAY_NAMES[which]}"
                         f" array, which holds {count} elements")
    view = np.ndarray(buffer=raw, dtype=dtype, shape=(count, a.size), strides=(stride, dtype.itemsize))
    if out is not None and dtype.kind == "f":
        out[:, :a.size] = view[indices]                 # converted as it is copied
        return out[:, :a.size]
    out = view[indices].astype(np.float64)
    if which not in _NOT_NORMALIZED and dtype.kind in "iu":
        bits = dtype.itemsize * 8
        if dtype.kind == "u":
            out /= float(2 ** bits - 1)
        else:
            out = (2.0 * out + 1.0) / float(2 ** bits - 1)
    return out


def _array_length(a):
    """How many whole elements client array ``a`` holds."""
    itemsize = _DTYPES[a.type].itemsize
    elem = a.size * itemsize
    stride = a.stride or elem
    n = buffers.array_bytes(a).nbytes
    return 0 if n < elem else (n - elem) // stride + 1


def _check_range(ctx, last):
    """Index ``last`` must lie in every enabled array: else a ValueError naming the short one."""
    st = ctx.state
    enabled = st.client_enabled
    if not enabled[C.GL_VERTEX_ARRAY]:
        return
    for which in _RANGE_CHECKED:
        if enabled[which]:
            _check_length(st.arrays[which], last, which)
    for u in range(MAX_TEXTURE_UNITS):
        a, on = st.texture.unit_array(st, u)
        if on:
            _check_length(a, last, C.GL_TEXTURE_COORD_ARRAY)


_RANGE_CHECKED = (C.GL_VERTEX_ARRAY, C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY, C.GL_FOG_COORD_ARRAY)


def _check_length(a, last, which):
    if a.data is not None and last >= _array_length(a):
        raise ValueError(f"index {last} reads past the end of the {_ARRAY_NAMES[which]}"
                         f" array, which holds {_array_length(a)} elements")


def _gather(ctx, indices):
    """The batch attributes for the vertices ``indices`` (array or range slice) of the enabled
    arrays."""
    st = ctx.state
    n = indices.stop - indices.start if isinstance(indices, slice) else indices.size
    pos4 = np.empty((n, 4))
    pos = _fetch(st.arrays[C.GL_VERTEX_ARRAY], indices, C.GL_VERTEX_ARRAY, pos4)
    size = pos.shape[1]
    if pos.base is not pos4:                            # integer vertices came back converted
        pos4[:, :size] = pos
    if size < 4:
        pos4[:, size:] = (0.0, 0.0, 1.0)[size - 1:]    # z = 0, w = 1 where not given
    if st.client_enabled[C.GL_COLOR_ARRAY]:
        c = _fetch(st.arrays[C.GL_COLOR_ARRAY], indices, C.GL_COLOR_ARRAY)
        color = np.ones((n, 4))
        color[:, :c.shape[1]] = c
    else:
        color = np.array([st.color], np.float64)          # one row: the same for every vertex
    if st.client_enabled[C.GL_NORMAL_ARRAY]:
        normal = _fetch(st.arrays[C.GL_NORMAL_ARRAY], indices, C.GL_NORMAL_ARRAY)
    else:
        normal = np.array([st.normal], np.float64)
    return pos4, color, normal, _gather_texcoords(st, indices, n)


def _gather_texcoords(st, indices, n):
    """The batch's texcoord field from the enabled texture-coordinate arrays (one per unit;
    r = 0, q = 1 where an array gives fewer), or None when none is enabled."""
    out = None
    for u in range(MAX_TEXTURE_UNITS):
        a, enabled = st.texture.unit_array(st, u)
        if not enabled or a.data is None:
            continue
        tc = _fetch(a, indices, C.GL_TEXTURE_COORD_ARRAY)
        full = np.empty((n, 4))
        full[:, :tc.shape[1]] = tc
        full[:, tc.shape[1]:] = (0.0, 0.0, 0.0, 1.0)[tc.shape[1]:]
        if out is None:
            out = [None] * MAX_TEXTURE_UNITS
        out[u] = full
    return out


def _draw_indices(ctx, mode, indices, elements=False):
    """Draw the array elements ``indices`` (an index array, or a slice for glDrawArrays).  For
    glDrawElements (``elements``), each referenced vertex is fetched, transformed and lit once,
    and primitives index them."""
    st = ctx.state
    empty = indices.stop <= indices.start if isinstance(indices, slice) else indices.size == 0
    if not st.client_enabled[C.GL_VERTEX_ARRAY] or empty:
        return
    if st.arrays[C.GL_VERTEX_ARRAY].data is None:
        reject(C.GL_INVALID_OPERATION)
    order = None
    if elements:
        lo, hi = int(indices.min()), int(indices.max())
        _check_range(ctx, hi)
        if hi - lo + 1 <= 2 * indices.size + 1024:      # dense: the range
            order = np.subtract(indices, lo, dtype=np.int64)
            indices = slice(lo, hi + 1)
        else:                                           # sparse: the distinct ones
            indices, order = np.unique(indices, return_inverse=True)
    pos, color, normal, texcoord = _gather(ctx, indices)
    st.material_pending = set()
    fog = st.arrays[C.GL_FOG_COORD_ARRAY]             # glFogCoordPointer (extensions.py)
    fogcoord = _fetch(fog, indices, C.GL_FOG_COORD_ARRAY)[:, 0] \
        if st.client_enabled[C.GL_FOG_COORD_ARRAY] and fog.data is not None else None
    submit(ctx, pipeline.Batch(mode, pos, color, normal, elements=order, texcoord=texcoord,
                               fogcoord=fogcoord))


def _check_mode(mode):
    mode = as_enum(mode, "mode")
    if mode not in pipeline.assembly.ALL_MODES:
        reject(C.GL_INVALID_ENUM)
    return mode


@entry
def glDrawArrays(ctx, mode, first, count):
    mode = _check_mode(mode)
    first, count = as_int(first, "first"), as_int(count, "count")
    if count < 0 or first < 0:
        reject(C.GL_INVALID_VALUE)
    if count:
        _check_range(ctx, first + count - 1)
    for a, b in _chunks(mode, count):
        _draw_indices(ctx, mode, slice(first + a, first + b))


def _as_indices(indices, gltype, count):
    dtype = _GL_DTYPES[gltype]
    buf = buffers.bound(current().state, C.GL_ELEMENT_ARRAY_BUFFER)
    offset = None if buf is None else buffers.as_offset(indices)
    if offset is not None:                   # an offset into the bound element array buffer
        raw = buf.view(offset)
        indices = raw[:raw.size // dtype().itemsize * dtype().itemsize].view(dtype)
    if isinstance(indices, (bytes, bytearray, memoryview)):
        idx = np.frombuffer(indices, dtype=dtype)
    elif isinstance(indices, np.ndarray) and indices.dtype == dtype:
        idx = indices.reshape(-1)
    elif buffers.as_offset(indices) is not None:
        raise TypeError(f"glDrawElements: an offset ({indices!r}) needs a buffer object bound"
                        " to GL_ELEMENT_ARRAY_BUFFER; bind one or pass the indices themselves")
    else:
        try:
            idx = np.asarray(indices).reshape(-1).astype(dtype)
        except (TypeError, ValueError):
            raise TypeError(f"glDrawElements: indices must be an array or sequence of ints, got"
                            f" {type(indices).__name__}") from None
    if count is None:
        count = idx.size
    if idx.size < count:
        raise ValueError(f"glDrawElements: count is {count} but only {idx.size} indices were given")
    return idx[:count]                       # as given; chunks are widened when drawn


# Large draws of independent primitives are drawn in chunks of about this many vertices, so that
# the pipeline's per-vertex and per-triangle arrays stay bounded (tens of MB) whatever the count.
CHUNK = 3 << 16
_PRIMITIVE_SIZE = {C.GL_POINTS: 1, C.GL_LINES: 2, C.GL_TRIANGLES: 3, C.GL_QUADS: 4}


def _chunks(mode, count):
    """(start, stop) ranges of a draw, cut at primitive boundaries.  Strips, fans, loops and
    polygons share vertices across the whole draw and are drawn in one piece."""
    size = _PRIMITIVE_SIZE.get(mode)
    if size is None or count <= CHUNK:
        return [(0, count)]
    step = CHUNK // size * size
    return [(a, min(a + step, count)) for a in range(0, count, step)]


@entry
def glDrawElements(ctx, mode, count, type, indices):
    mode = _check_mode(mode)
    count = as_int(count, "count")
    gltype = as_enum(type, "type")
    if gltype not in INDEX_TYPES:
        reject(C.GL_INVALID_ENUM)
    if count < 0:
        reject(C.GL_INVALID_VALUE)
    idx = _as_indices(indices, gltype, count)
    chunks = _chunks(mode, count)
    if len(chunks) > 1:
        _check_range(ctx, int(idx.max()))          # before any chunk is drawn
    for a, b in chunks:
        _draw_indices(ctx, mode, idx[a:b], elements=True)


def glDrawElementsub(mode, indices):
    glDrawElements(mode, np.asarray(indices).size, C.GL_UNSIGNED_BYTE, indices)


def glDrawElementsus(mode, indices):
    glDrawElements(mode, np.asarray(indices).size, C.GL_UNSIGNED_SHORT, indices)


def glDrawElementsui(mode, indices):
    glDrawElements(mode, np.asarray(indices).size, C.GL_UNSIGNED_INT, indices)


@entry(in_begin=True)
def glArrayElement(ctx, i):
    """Between glBegin and glEnd: the colour, normal and vertex of element i of the arrays."""
    i = as_int(i, "i")
    st = ctx.state
    if i < 0:
        reject(C.GL_INVALID_VALUE)
    idx = np.array([i], np.int64)
    if st.client_enabled[C.GL_COLOR_ARRAY] and st.arrays[C.GL_COLOR_ARRAY].data is not None:
        c = _fetch(st.arrays[C.GL_COLOR_ARRAY], idx, C.GL_COLOR_ARRAY)[0]
        st.color = (*c.tolist(), 1.0)[:4] if c.size == 3 else tuple(c.tolist())
        st.imm_color_called = st.begin_mode is not None
    if st.client_enabled[C.GL_NORMAL_ARRAY] and st.arrays[C.GL_NORMAL_ARRAY].data is not None:
        st.normal = tuple(_fetch(st.arrays[C.GL_NORMAL_ARRAY], idx, C.GL_NORMAL_ARRAY)[0].tolist())
    texcoord = _gather_texcoords(st, idx, 1)
    for u, tc in enumerate(texcoord or ()):
        if tc is not None:
            set_texcoord(ctx, u, tuple(tc[0].tolist()))
    fog = st.arrays[C.GL_FOG_COORD_ARRAY]
    if st.client_enabled[C.GL_FOG_COORD_ARRAY] and fog.data is not None:
        set_fog_coord(ctx, float(_fetch(fog, idx, C.GL_FOG_COORD_ARRAY)[0, 0]))
    if st.client_enabled[C.GL_VERTEX_ARRAY] and st.arrays[C.GL_VERTEX_ARRAY].data is not None:
        _vertex(*_fetch(st.arrays[C.GL_VERTEX_ARRAY], idx, C.GL_VERTEX_ARRAY)[0].tolist())


# --- glRect (2.10): a polygon in the z = 0 plane ---------------------------------------------

@entry
def _rect(ctx, x1, y1, x2, y2):
    """glRect is glBegin(GL_POLYGON), four glVertex2, glEnd; refused between glBegin and glEnd
    (GL_INVALID_OPERATION, by @entry) before any vertex is added."""
    glBegin(C.GL_POLYGON)
    _vertex(x1, y1)
    _vertex(x2, y1)
    _vertex(x2, y2)
    _vertex(x1, y2)
    glEnd()


def _make_rects():
    out = {}
    for t in ("f", "d", "i", "s"):
        def rect(x1, y1, x2, y2):
            _rect(_num(x1), _num(y1), _num(x2), _num(y2))

        def rectv(v1, v2):
            _rect(_num(v1[0]), _num(v1[1]), _num(v2[0]), _num(v2[1]))
        out[f"glRect{t}"], out[f"glRect{t}v"] = rect, rectv
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


globals().update(_make_rects())


# --- texture coordinates (2.7): glTexCoord sets unit 0's ---------------------------------------

@entry(in_begin=True, compiled=False)
def _tex_coord(ctx, s, t, r, q):
    set_texcoord(ctx, 0, (s, t, r, q))


_tex_coord.__name__ = "glTexCoord"


def _make_texcoords():
    out = {}
    for n in (1, 2, 3, 4):
        for ty in ("f", "d", "i", "s"):
            def tc(*args, _n=n):
                if len(args) != _n:
                    raise TypeError(f"glTexCoord{_n} takes {_n} arguments, got {len(args)}")
                v = tuple(_num(a) for a in args) + (0.0, 0.0, 1.0)[_n - 1:]
                _tex_coord(*v[:4])

            def tcv(v, _n=n):
                v = tuple(np.asarray(v).reshape(-1).tolist())
                if len(v) < _n:
                    _short(v, _n)
                tc(*v[:_n], _n=_n)
            out[f"glTexCoord{n}{ty}"], out[f"glTexCoord{n}{ty}v"] = tc, tcv
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


globals().update(_make_texcoords())


def draw_group(mode, pos, normals=None, texcoords=None):
    """What glBegin(mode), a glNormal before some vertices and a glVertex3 for each, glEnd()
    do, from arrays (for GLU and GLUT, which build their shapes in NumPy): pos (N, 3); normals
    (N, 3) with NaN rows where no glNormal precedes the vertex (it keeps the previous normal),
    or None (all take the current normal); texcoords (N, 2) or (N, 4): a glTexCoord before
    every vertex (unit 0), or None."""
    ctx = current()
    st = ctx.state
    inside = st.begin_mode is not None
    glBegin(mode)
    if inside or st.begin_mode is None:         # glBegin refused (and reported) the call
        return
    n = len(pos)
    pos4 = np.ones((n, 4))
    pos4[:, :3] = pos
    if normals is None:
        nrm = np.broadcast_to(np.asarray(st.normal, np.float64), (n, 3))
    else:
        nrm = np.array(normals, np.float64)
        given = ~np.isnan(nrm[:, 0])
        # forward fill: each vertex takes the last normal given before it (or the current one)
        last = np.maximum.accumulate(np.where(given, np.arange(n), -1))
        nrm = np.where((last >= 0)[:, None], nrm[np.maximum(last, 0)],
                       np.asarray(st.normal, np.float64))
        if given.any():
            st.normal = tuple(float(v) for v in nrm[-1])
    if texcoords is not None:
        track_texcoord(st, 0)                   # (before the vertices: none to fill in)
    st.imm_pos.extend(pos4.ravel().tolist())
    st.imm_col.extend(list(st.color) * n)
    st.imm_nrm.extend(np.asarray(nrm, np.float64).ravel().tolist())
    if texcoords is not None:
        tc = np.asarray(texcoords, np.float64)
        full = np.empty((n, 4))
        full[:, :tc.shape[1]] = tc
        full[:, tc.shape[1]:] = (0.0, 0.0, 0.0, 1.0)[tc.shape[1]:]
        st.imm_tex_units[0].extend(full.ravel().tolist())
        if n:
            st.texture.units[0].texcoord = tuple(full[-1].tolist())
    glEnd()


class Groups:
    """glBegin/glEnd groups built as arrays (GLU's quadrics), joined for drawing as one batch:
    ``groups`` is a sequence of draw_group's (mode, pos, normals, texcoords).  Holds the
    primitives ((mode, start, count), ...), pos (N, 4), the normals forward-filled across the
    groups (the first ``before`` rows take the current normal) and the normal and texture
    coordinates the last glNormal / glTexCoord leave current (None: none given)."""

    def __init__(self, groups):
        groups = [(m, np.asarray(p, np.float64).reshape(-1, 3), n, t) for m, p, n, t in groups]
        self.groups = groups
        counts = [len(p) for _, p, _, _ in groups]
        starts = np.cumsum([0] + counts)
        n = int(starts[-1])
        self.prims = tuple((m, int(a), c) for (m, _, _, _), a, c in zip(groups, starts, counts)
                           if c)
        self.pos = np.ones((n, 4))
        if n:
            self.pos[:, :3] = np.concatenate([p for _, p, _, _ in groups])
        raw = np.full((n, 3), np.nan)
        for (_, _, nrm, _), a, c in zip(groups, starts, counts):
            if nrm is not None and c:
                raw[a:a + c] = nrm
        given = ~np.isnan(raw[:, 0])
        last = np.maximum.accumulate(np.where(given, np.arange(n), -1)) if n else \
            np.zeros(0, np.int64)
        self.normals = np.where((last >= 0)[:, None], raw[np.maximum(last, 0)], 0.0)
        self.before = int((last < 0).sum())
        self.last_normal = tuple(float(v) for v in self.normals[-1]) if given.any() else None
        self.tex = self.last_tex = None
        self.mixed = len({t is None for _, _, _, t in groups}) > 1
        if n and groups[0][3] is not None and not self.mixed:
            tc = np.concatenate([np.asarray(t, np.float64) for _, _, _, t in groups])
            self.tex = np.empty((n, 4))
            self.tex[:, :tc.shape[1]] = tc
            self.tex[:, tc.shape[1]:] = (0.0, 0.0, 0.0, 1.0)[tc.shape[1]:]
            self.last_tex = tuple(self.tex[-1].tolist())

    def draw(self):
        """What draw_group does for each group in turn, as one multi-primitive batch
        (softgl.pipeline.submit_immediate): the same vertices in the same order, the same
        current normal and texture coordinates after.  Group by group (draw_group) between
        glBegin and glEnd (each group's glBegin is an error), while a display list is compiled,
        and while the draws are recorded (GL_SELECT / GL_FEEDBACK, softgl explain)."""
        ctx = current()
        st = ctx.state
        if st.begin_mode is not None or st.compiling is not None or ctx.recorder is not None \
                or pipeline.feedback.recorder(ctx) is not None or self.mixed:
            for mode, pos, normals, texcoords in self.groups:
                draw_group(mode, pos, normals, texcoords)
            return
        st.material_pending = set()                   # (as each glBegin does)
        normals = self.normals
        if self.before:
            normals = normals.copy()
            normals[:self.before] = st.normal
        if self.last_normal is not None:
            st.normal = self.last_normal
        texcoord = None
        if self.tex is not None:
            texcoord = [None] * MAX_TEXTURE_UNITS
            texcoord[0] = self.tex
            st.texture.units[0].texcoord = self.last_tex
        if not self.prims:
            return
        pipeline.submit_immediate(ctx, pipeline.Batch(
            self.prims[0][0], self.pos, np.array([st.color], np.float64), normals,
            texcoord=texcoord, prims=self.prims))


@entry
def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
    """GL 1.2: glDrawElements with a promise that the indices lie in [start, end]."""
    if as_int(end, "end") < as_int(start, "start"):
        reject(C.GL_INVALID_VALUE)
    glDrawElements(mode, count, type, indices)


@entry
def glMultiDrawArrays(ctx, mode, first, count, drawcount=None):
    """GL 1.4: one glDrawArrays per (first, count) pair."""
    firsts = np.asarray(first).reshape(-1)
    counts = np.asarray(count).reshape(-1)
    n = min(len(firsts), len(counts)) if drawcount is None else as_int(drawcount, "drawcount")
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    for f, c in zip(firsts[:n].tolist(), counts[:n].tolist()):
        glDrawArrays(mode, f, c)


# glInterleavedArrays formats (2.8): (colour size, colour type, normal?, vertex size, texcoords)
_INTERLEAVED = {
    C.GL_V2F: (0, None, False, 2, 0), C.GL_V3F: (0, None, False, 3, 0),
    C.GL_C4UB_V2F: (4, C.GL_UNSIGNED_BYTE, False, 2, 0),
    C.GL_C4UB_V3F: (4, C.GL_UNSIGNED_BYTE, False, 3, 0),
    C.GL_C3F_V3F: (3, C.GL_FLOAT, False, 3, 0), C.GL_N3F_V3F: (0, None, True, 3, 0),
    C.GL_C4F_N3F_V3F: (4, C.GL_FLOAT, True, 3, 0), C.GL_T2F_V3F: (0, None, False, 3, 2),
    C.GL_T4F_V4F: (0, None, False, 4, 4), C.GL_T2F_C4UB_V3F: (4, C.GL_UNSIGNED_BYTE, False, 3, 2),
    C.GL_T2F_C3F_V3F: (3, C.GL_FLOAT, False, 3, 2), C.GL_T2F_N3F_V3F: (0, None, True, 3, 2),
    C.GL_T2F_C4F_N3F_V3F: (4, C.GL_FLOAT, True, 3, 2),
    C.GL_T4F_C4F_N3F_V4F: (4, C.GL_FLOAT, True, 4, 4),
}


@entry
def glInterleavedArrays(ctx, format, stride, pointer):
    """Set and enable the vertex, colour, normal and (for the client-active unit) texture
    coordinate arrays from one interleaved array."""
    fmt, stride = as_enum(format, "format"), as_int(stride, "stride")
    if fmt not in _INTERLEAVED:
        reject(C.GL_INVALID_ENUM)
    if stride < 0:
        reject(C.GL_INVALID_VALUE)
    csize, ctype, normal, vsize, tsize = _INTERLEAVED[fmt]
    f = 4                                                # sizeof(GLfloat)
    coffset = tsize * f
    csize_bytes = csize * (1 if ctype == C.GL_UNSIGNED_BYTE else f)
    noffset = coffset + csize_bytes
    voffset = noffset + (3 * f if normal else 0)
    stride = stride or voffset + vsize * f
    data = _as_pointer(pointer, C.GL_FLOAT, "glInterleavedArrays") if not isinstance(
        pointer, (bytes, bytearray, memoryview)) else np.frombuffer(pointer, np.uint8)
    raw = np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    st = ctx.state

    def set_array(which, size, gltype, offset):
        a = st.arrays[which]
        a.size, a.type, a.stride, a.data, a.source = size, gltype, stride, raw[offset:], pointer
        st.client_enabled[which] = True

    set_array(C.GL_VERTEX_ARRAY, vsize, C.GL_FLOAT, voffset)
    if csize:
        set_array(C.GL_COLOR_ARRAY, csize, ctype, coffset)
    else:
        st.client_enabled[C.GL_COLOR_ARRAY] = False
    if normal:
        set_array(C.GL_NORMAL_ARRAY, 3, C.GL_FLOAT, noffset)
    else:
        st.client_enabled[C.GL_NORMAL_ARRAY] = False
    if tsize:
        set_array(C.GL_TEXTURE_COORD_ARRAY, tsize, C.GL_FLOAT, 0)
    else:
        st.client_enabled[C.GL_TEXTURE_COORD_ARRAY] = False
