"""Pixel transfer: unpacking client memory into pixel values (3.6.4: glDrawPixels, glBitmap,
glTexImage) and packing the framebuffer's values into what glReadPixels returns (4.3.2).

Unpacking honours the unpack state of glPixelStore (alignment, row length, skip rows and
pixels, LSB first for bitmaps); values come out as float64 components in [0, 1] and become RGBA
as table 3.15 builds it.
"""
import numpy as np

from .. import constants as C
from ..framebuffer import DEPTH_MAX

# components per pixel of each format, and the client type of each type enum
FORMATS = {C.GL_RGBA: 4, C.GL_RGB: 3, C.GL_BGRA: 4, C.GL_BGR: 3, C.GL_LUMINANCE: 1,
           C.GL_LUMINANCE_ALPHA: 2, C.GL_ALPHA: 1, C.GL_RED: 1, C.GL_GREEN: 1, C.GL_BLUE: 1,
           C.GL_DEPTH_COMPONENT: 1}
TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
         C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
         C.GL_FLOAT: np.float32}


def client_rows(data, row_bytes, height, align, what, stride=None):
    """The rows of client memory ``data``, each ``row_bytes`` long and starting at a multiple of
    ``align`` (or ``stride``) bytes: a (height, row_bytes) uint8 view.  ``data`` is bytes (PIL's
    tobytes()), a str, a NumPy array of any shape, or nested sequences of numbers (taken as
    elements of ``dtype`` by ``unpack``).  Too little data is a ValueError naming ``what``."""
    stride = stride if stride is not None else -(-row_bytes // align) * align
    if isinstance(data, str):
        data = data.encode("latin-1")
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(data), np.uint8)
    else:
        a = np.ascontiguousarray(data)
        raw = a.view(np.uint8).reshape(-1)
    need = stride * (height - 1) + row_bytes if height else 0
    if raw.size < need:
        raise ValueError(f"{what}: {height} rows of {row_bytes} bytes (aligned to {align}) need"
                         f" {need} bytes, got {raw.size}")
    if height == 0:
        return np.zeros((0, row_bytes), np.uint8)
    return np.lib.stride_tricks.as_strided(raw, (height, row_bytes), (stride, 1))


# packed pixel types (GL 1.2): type -> (client dtype, component sizes in bits, first component in
# the high bits (False: the _REV types, first component in the low bits))
PACKED_TYPES = {
    C.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), True),
    C.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (3, 3, 2), False),
    C.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), True),
    C.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), False),
    C.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), True),
    C.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), False),
    C.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), True),
    C.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (5, 5, 5, 1), False),
    C.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), True),
    C.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), False),
    C.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), True),
    C.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (10, 10, 10, 2), False),
}


def check(fmt, gltype, formats=None):
    """The GL error for a (format, type) pair of a pixel call (GL_INVALID_ENUM for an unknown
    one, GL_INVALID_OPERATION for a packed type whose component count does not match the
    format, 3.6.4), or None.  ``formats``: the formats the call accepts (default FORMATS)."""
    if fmt not in (formats or FORMATS) or (gltype not in TYPES and gltype not in PACKED_TYPES):
        return C.GL_INVALID_ENUM
    if gltype in PACKED_TYPES and len(PACKED_TYPES[gltype][1]) != FORMATS[fmt]:
        return C.GL_INVALID_OPERATION
    return None


def unpack_raw(data, width, height, fmt, gltype, store, what):
    """Client memory -> (height, width, n) components as the client type holds them (integers
    of TYPES[gltype], or the fields of a packed type as unsigned integers), row 0 the first row
    in memory.  Honours GL_UNPACK_ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, SWAP_BYTES.
    Nested sequences are taken as elements of the type.  Too little data: ValueError naming
    ``what``, before anything is read."""
    packed = PACKED_TYPES.get(gltype)
    n = 1 if packed else FORMATS[fmt]
    dtype = np.dtype(packed[0] if packed else TYPES[gltype])
    if not isinstance(data, (bytes, bytearray, memoryview, str, np.ndarray)):
        data = np.asarray(data, dtype)
    row_len = store[C.GL_UNPACK_ROW_LENGTH] or width
    group = n * dtype.itemsize
    align = store[C.GL_UNPACK_ALIGNMENT]
    stride = -(-row_len * group // align) * align if dtype.itemsize < align else row_len * group
    skip = store[C.GL_UNPACK_SKIP_ROWS] * stride + store[C.GL_UNPACK_SKIP_PIXELS] * group
    raw = client_rows(data, skip + width * group, height, align, what, stride)
    comps = np.ascontiguousarray(raw[:, skip:]).view(dtype).reshape(height, width, n)
    if store.get(C.GL_UNPACK_SWAP_BYTES) and dtype.itemsize > 1:
        comps = comps.byteswap()
    if packed:
        bits = packed[1]
        word = comps[..., 0].astype(np.uint32)
        fields, shift = [], 0
        for b in (bits[::-1] if packed[2] else bits):    # from the low bits up
            fields.append((word >> shift) & ((1 << b) - 1))
            shift += b
        comps = np.stack(fields[::-1] if packed[2] else fields, axis=-1)
    return comps


def normalize(comps, gltype):
    """Components from unpack_raw -> float64 in [0, 1] (unsigned: c / max; signed: clamped at
    0; packed fields: c / (2^bits - 1))."""
    if gltype in PACKED_TYPES:
        maxima = np.array([(1 << b) - 1 for b in PACKED_TYPES[gltype][1]], np.float64)
        return comps.astype(np.float64) / maxima
    dtype = np.dtype(TYPES[gltype])
    if dtype.kind == "f":
        return np.clip(comps.astype(np.float64), 0.0, 1.0)
    if dtype.kind == "u":
        return comps.astype(np.float64) / float(np.iinfo(dtype).max)
    return np.clip(comps.astype(np.float64) / float(np.iinfo(dtype).max), 0.0, 1.0)


def unpack(data, width, height, fmt, gltype, store, what):
    """Client memory -> (height, width, n) float64 components in [0, 1] (n from the format),
    row 0 the first row in memory (the bottom row of a rectangle).  ``store``: the context's
    pixel-store dict.  Nested sequences are taken as elements of ``gltype``."""
    return normalize(unpack_raw(data, width, height, fmt, gltype, store, what), gltype)


def unpack_bitmap(data, width, height, store, what):
    """A glBitmap / glPolygonStipple style bitmap -> (height, width) bool, row 0 first in
    memory; bit order from GL_UNPACK_LSB_FIRST."""
    rows = client_rows(data, (width + 7) // 8, height, store[C.GL_UNPACK_ALIGNMENT], what)
    order = "little" if store[C.GL_UNPACK_LSB_FIRST] else "big"
    return np.unpackbits(rows, axis=1, bitorder=order)[:, :width].astype(bool)


def to_rgba(values, fmt):
    """(H, W, n) components in [0, 1] -> (H, W, 4) RGBA as table 3.15 of the spec builds it."""
    h, w = values.shape[:2]
    out = np.zeros((h, w, 4))
    out[..., 3] = 1.0
    if fmt == C.GL_RGBA:
        out[...] = values
    elif fmt == C.GL_RGB:
        out[..., :3] = values
    elif fmt == C.GL_BGRA:
        out[...] = values[..., [2, 1, 0, 3]]
    elif fmt == C.GL_BGR:
        out[..., :3] = values[..., [2, 1, 0]]
    elif fmt == C.GL_LUMINANCE:
        out[..., :3] = values[..., :1]
    elif fmt == C.GL_LUMINANCE_ALPHA:
        out[..., :3] = values[..., :1]
        out[..., 3] = values[..., 1]
    elif fmt == C.GL_ALPHA:
        out[..., :3] = 0.0
        out[..., 3] = values[..., 0]
    else:                                           # a single colour component
        out[..., :3] = 0.0
        out[..., {C.GL_RED: 0, C.GL_GREEN: 1, C.GL_BLUE: 2}[fmt]] = values[..., 0]
    return out


# --- packing: glReadPixels ---------------------------------------------------------------

READ_COMPONENTS = {C.GL_RGBA: (0, 1, 2, 3), C.GL_RGB: (0, 1, 2), C.GL_RED: (0,),
                   C.GL_GREEN: (1,), C.GL_BLUE: (2,), C.GL_ALPHA: (3,)}
READ_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_FLOAT: np.float32,
              C.GL_UNSIGNED_INT: np.uint32, C.GL_UNSIGNED_SHORT: np.uint16}


def read(fb, x, y, w, h, fmt, typ, output_bytes):
    """A rectangle of framebuffer ``fb`` as PyOpenGL's glReadPixels returns it: bytes when
    ``output_bytes`` and GL_UNSIGNED_BYTE (rows bottom first, tightly packed), else an array
    shaped (w, h[, n]) over the same memory order.  Pixels outside the window read as 0."""
    if typ == C.GL_UNSIGNED_BYTE and fmt in (C.GL_RGBA, C.GL_RGB) and output_bytes and \
            0 <= x and 0 <= y and x + w <= fb.width and y + h <= fb.height:
        # the common case, straight from the colour buffer
        block = fb.color[y:y + h, x:x + w]
        return (block if fmt == C.GL_RGBA else block[..., :3]).tobytes()
    if fmt == C.GL_DEPTH_COMPONENT:
        src, scale = fb.depth, 1.0 / DEPTH_MAX
    elif fmt == C.GL_STENCIL_INDEX:
        src, scale = fb.stencil, None
    else:
        src, scale = fb.color[..., list(READ_COMPONENTS[fmt])], 1.0 / 255
    comps = 1 if src.ndim == 2 else src.shape[2]
    out = np.zeros((h, w, comps), np.float64)
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, fb.width), min(y + h, fb.height)
    if x1 > x0 and y1 > y0:
        block = src[y0:y1, x0:x1].astype(np.float64)
        out[y0 - y:y1 - y, x0 - x:x1 - x] = block.reshape(y1 - y0, x1 - x0, comps)
    if fmt == C.GL_STENCIL_INDEX:
        return pack(out, typ, output_bytes, normalized=False)   # indices are not normalised
    return pack(out * scale, typ, output_bytes)


def pack(values, typ, output_bytes, normalized=True):
    """(h, w, n) values (in [0, 1] when ``normalized``) -> what PyOpenGL's glReadPixels and
    glGetTexImage return: bytes for GL_UNSIGNED_BYTE when ``output_bytes`` (rows first row
    first, tightly packed), else an array shaped (w, h[, n]) over the same memory order."""
    h, w, comps = values.shape
    data = values
    if normalized and typ != C.GL_FLOAT:
        data = np.round(values * float(np.iinfo(READ_TYPES[typ]).max))
    data = data.astype(READ_TYPES[typ])
    if typ == C.GL_UNSIGNED_BYTE and output_bytes:
        return data.tobytes()
    return data.reshape((w, h) if comps == 1 else (w, h, comps))
