"""The raster position (2.13), glBitmap (3.7), glDrawPixels (3.6.4), glPixelStore, glPixelZoom.

The raster position is a vertex: transformed, clipped (valid or not) and lit like one, through
the pipeline's vertex stage.  Bitmaps and pixel rectangles become fragments at pixel centres,
with the raster position's depth and (for bitmaps) colour, and go through the same fragment
operations as everything else (the point kernel with points of size 1).
"""
import numpy as np

from .. import constants as C
from .. import pipeline
from ..state import PIXEL_STORE
from ._entry import as_enum, as_float, as_int, entry, reject

BITMAP_EPSILON = 1e-4


# --- glPixelStore, glPixelZoom -----------------------------------------------------------

def _pixel_store(ctx, pname, param):
    pname = as_enum(pname, "pname")
    if pname not in PIXEL_STORE:
        reject(C.GL_INVALID_ENUM)
    value = int(round(param))
    if pname in (C.GL_PACK_ALIGNMENT, C.GL_UNPACK_ALIGNMENT):
        if value not in (1, 2, 4, 8):
            reject(C.GL_INVALID_VALUE)
    elif value < 0 and pname not in (C.GL_PACK_SWAP_BYTES, C.GL_UNPACK_SWAP_BYTES,
                                     C.GL_PACK_LSB_FIRST, C.GL_UNPACK_LSB_FIRST):
        reject(C.GL_INVALID_VALUE)
    ctx.state.pixel_store[pname] = value


@entry
def glPixelStorei(ctx, pname, param):
    _pixel_store(ctx, pname, as_int(param, "param"))


@entry
def glPixelStoref(ctx, pname, param):
    _pixel_store(ctx, pname, as_float(param, "param"))


@entry
def glPixelZoom(ctx, xfactor, yfactor):
    ctx.state.pixel_zoom = (as_float(xfactor, "xfactor"), as_float(yfactor, "yfactor"))


# --- the raster position ---------------------------------------------------------------------

def _set_raster_pos(ctx, x, y, z, w):
    st = ctx.state
    pos = np.array([[x, y, z, w]], np.float64)
    batch = pipeline.Batch(C.GL_POINTS, pos, np.array([st.color], np.float64),
                           np.array([st.normal], np.float64))
    with np.errstate(all="ignore"):
        colors, _ = pipeline._vertex_stage(st, batch, st.enabled[C.GL_LIGHTING], True)
    inside = batch.codes[0] == 0 and pipeline.inside_clip_planes(st, pos)[0]
    st.raster_valid = bool(inside)
    if inside:
        wx, wy, wz, oow = batch.win[0]
        st.raster_pos = (float(wx), float(wy), float(wz), float(batch.pos_clip[0, 3]))
        st.raster_color = tuple(float(c) for c in np.clip(colors[0], 0, 1))
        st.raster_distance = float(abs(batch.pos_eye[0, 2]))


def _make_raster_pos():
    out = {}
    for n in (2, 3, 4):
        for t in ("f", "d", "i", "s"):
            def rp(*args, _n=n):
                if len(args) != _n:
                    raise TypeError(f"glRasterPos{_n} takes {_n} arguments, got {len(args)}")
                v = [as_float(a, "coordinate") for a in args] + [0.0, 1.0][len(args) - 2:]
                _raster_pos_entry(*v[:4])

            def rpv(v, _n=n):
                rp(*tuple(v)[:_n], _n=_n)
            out[f"glRasterPos{n}{t}"] = rp
            out[f"glRasterPos{n}{t}v"] = rpv
    for n in (2, 3):
        for t in ("f", "d", "i", "s"):
            def wp(*args, _n=n):
                if len(args) != _n:
                    raise TypeError(f"glWindowPos{_n} takes {_n} arguments, got {len(args)}")
                v = [as_float(a, "coordinate") for a in args] + [0.0]
                _window_pos_entry(*v[:3])

            def wpv(v, _n=n):
                wp(*tuple(v)[:_n], _n=_n)
            out[f"glWindowPos{n}{t}"] = wp
            out[f"glWindowPos{n}{t}v"] = wpv
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


@entry
def _raster_pos_entry(ctx, x, y, z, w):
    _set_raster_pos(ctx, x, y, z, w)


@entry
def _window_pos_entry(ctx, x, y, z):
    """glWindowPos (GL 1.4): window coordinates directly; always valid; the current colour."""
    st = ctx.state
    near, far = st.depth_range
    st.raster_pos = (x, y, near + min(max(z, 0.0), 1.0) * (far - near), 1.0)
    st.raster_valid = True
    st.raster_color = tuple(min(max(c, 0.0), 1.0) for c in st.color)
    st.raster_distance = 0.0


_raster_pos_entry.__name__ = "glRasterPos"
_window_pos_entry.__name__ = "glWindowPos"
globals().update(_make_raster_pos())


# --- fragments of a pixel rectangle ----------------------------------------------------------

def _emit(ctx, xs, ys, rgba):
    """Fragments at pixels (xs, ys) with colours rgba (N, 4), at the raster position's depth."""
    if len(xs) == 0:
        return
    st, fb = ctx.state, ctx.framebuffer
    from ..fragment import ops
    from ..raster import _kernels, setup
    # glDrawPixels and glBitmap are not limited to the viewport, only to the window and scissor
    rect = setup.clip_rect((0, 0, fb.width, fb.height), st.scissor,
                           st.enabled[C.GL_SCISSOR_TEST], fb.width, fb.height)
    if rect[2] <= rect[0] or rect[3] <= rect[1]:
        return
    fs, fsf = ops.pack(st)
    xyz = np.empty((len(xs), 3))
    xyz[:, 0] = xs + 0.5
    xyz[:, 1] = ys + 0.5
    xyz[:, 2] = st.raster_pos[2]
    _kernels.raster_points(fb.color, fb.depth, fb.stencil, xyz,
                           np.ascontiguousarray(rgba, np.float64), 1.0, rect, fs, fsf)


def _rows(data, row_bytes, height, align, what, stride=None):
    """The rows of client memory ``data``, each ``row_bytes`` long and starting at a multiple of
    ``align`` (or ``stride``) bytes: a (height, row_bytes) uint8 view."""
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


@entry
def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap):
    width, height = as_int(width, "width"), as_int(height, "height")
    xorig, yorig, xmove, ymove = (as_float(v) for v in (xorig, yorig, xmove, ymove))
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    st = ctx.state
    if not st.raster_valid:
        return
    if width and height and bitmap is not None:
        rows = _rows(bitmap, (width + 7) // 8, height, st.pixel_store[C.GL_UNPACK_ALIGNMENT],
                     "glBitmap")
        order = "little" if st.pixel_store[C.GL_UNPACK_LSB_FIRST] else "big"
        bits = np.unpackbits(rows, axis=1, bitorder=order)[:, :width].astype(bool)
        j, i = np.nonzero(bits)                        # row j from the bottom, column i
        # Mesa (and SGI's GL) add a small epsilon before truncating, for the conformance tests
        x0 = np.floor(st.raster_pos[0] + BITMAP_EPSILON - xorig)
        y0 = np.floor(st.raster_pos[1] + BITMAP_EPSILON - yorig)
        rgba = np.broadcast_to(np.array(st.raster_color, np.float64), (len(i), 4))
        with np.errstate(all="ignore"):
            _emit(ctx, (x0 + i).astype(np.float64), (y0 + j).astype(np.float64), rgba)
    x, y, z, w = st.raster_pos
    st.raster_pos = (x + xmove, y + ymove, z, w)


_PIXEL_FORMATS = {C.GL_RGBA: 4, C.GL_RGB: 3, C.GL_BGRA: 4, C.GL_BGR: 3, C.GL_LUMINANCE: 1,
                  C.GL_LUMINANCE_ALPHA: 2, C.GL_ALPHA: 1, C.GL_RED: 1, C.GL_GREEN: 1,
                  C.GL_BLUE: 1, C.GL_DEPTH_COMPONENT: 1}
_PIXEL_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
                C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
                C.GL_FLOAT: np.float32}


def _to_rgba(values, fmt):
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


def _covered(start, zoom, n, limit):
    """Window pixels whose centres a zoomed row of ``n`` source pixels covers, and for each the
    source pixel: the pixels x with centre in [start + zoom * i, start + zoom * (i + 1))."""
    if zoom == 0 or n == 0 or not (np.isfinite(start) and np.isfinite(zoom)):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    a, b = sorted((start, start + zoom * n))
    lo = int(np.clip(np.ceil(a - 0.5), 0, limit))
    hi = int(np.clip(np.ceil(b - 0.5), 0, limit))
    x = np.arange(lo, hi)
    src = np.floor((x + 0.5 - start) / zoom).astype(np.int64)
    keep = (src >= 0) & (src < n)
    return x[keep], src[keep]


@entry
def glDrawPixels(ctx, width, height, format, type, pixels):
    width, height = as_int(width, "width"), as_int(height, "height")
    fmt, gltype = as_enum(format, "format"), as_enum(type, "type")
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    if fmt not in _PIXEL_FORMATS or gltype not in _PIXEL_TYPES:
        reject(C.GL_INVALID_ENUM)
    st, fb = ctx.state, ctx.framebuffer
    if not st.raster_valid or width == 0 or height == 0:
        return
    n = _PIXEL_FORMATS[fmt]
    dtype = np.dtype(_PIXEL_TYPES[gltype])
    ps = st.pixel_store
    row_len = ps[C.GL_UNPACK_ROW_LENGTH] or width
    group = n * dtype.itemsize
    align = ps[C.GL_UNPACK_ALIGNMENT]
    stride = -(-row_len * group // align) * align if dtype.itemsize < align else row_len * group
    skip = ps[C.GL_UNPACK_SKIP_ROWS] * stride + ps[C.GL_UNPACK_SKIP_PIXELS] * group
    raw = _rows(pixels, skip + width * group, height, align, "glDrawPixels", stride)
    comps = np.ascontiguousarray(raw[:, skip:]).view(dtype).reshape(height, width, n)
    if dtype.kind == "f":
        values = np.clip(comps.astype(np.float64), 0.0, 1.0)
    elif dtype.kind == "u":
        values = comps.astype(np.float64) / float(np.iinfo(dtype).max)
    else:
        values = np.clip(comps.astype(np.float64) / float(np.iinfo(dtype).max), 0.0, 1.0)
    zx, zy = st.pixel_zoom
    # the rectangle starts at the raster position rounded to a pixel corner, as in Mesa
    x0, y0 = (float(np.floor(v + 0.5)) for v in st.raster_pos[:2])
    xs, si = _covered(x0, zx, width, fb.width)
    ys, sj = _covered(y0, zy, height, fb.height)
    if len(xs) == 0 or len(ys) == 0:
        return
    gx, gy = np.meshgrid(xs, ys)
    gi, gj = np.meshgrid(si, sj)
    if fmt == C.GL_DEPTH_COMPONENT:
        _write_depth(ctx, gx.reshape(-1), gy.reshape(-1), values[gj, gi, 0].reshape(-1))
        return
    rgba = _to_rgba(values, fmt)[gj, gi].reshape(-1, 4)
    _emit(ctx, gx.reshape(-1).astype(np.float64), gy.reshape(-1).astype(np.float64), rgba)


def _write_depth(ctx, xs, ys, z):
    """glDrawPixels of GL_DEPTH_COMPONENT: the depth values replace the buffer's (the depth test
    applies, as for any fragment)."""
    from ..framebuffer import DEPTH_MAX
    st, fb = ctx.state, ctx.framebuffer
    if st.enabled[C.GL_SCISSOR_TEST]:
        x, y, w, h = st.scissor
        keep = (xs >= x) & (xs < x + w) & (ys >= y) & (ys < y + h)
        xs, ys, z = xs[keep], ys[keep], z[keep]
    near, far = st.depth_range
    d = np.round((near + z * (far - near)) * DEPTH_MAX).astype(np.uint32)
    if st.depth_mask:
        fb.depth[ys, xs] = d


@entry
def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a rectangle of the framebuffer to the raster position (4.3.3): colours go through
    the fragment operations as glDrawPixels would draw them; depth and stencil are copied."""
    x, y, width, height = (as_int(v) for v in (x, y, width, height))
    gltype = as_enum(type, "type")
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    if gltype not in (C.GL_COLOR, C.GL_DEPTH, C.GL_STENCIL):
        reject(C.GL_INVALID_ENUM)
    st, fb = ctx.state, ctx.framebuffer
    if not st.raster_valid or width == 0 or height == 0:
        return
    # the source: pixels outside the window read as undefined; softgl reads them as zero
    src = {C.GL_COLOR: fb.color, C.GL_DEPTH: fb.depth, C.GL_STENCIL: fb.stencil}[gltype]
    block = np.zeros((height, width) + src.shape[2:], src.dtype)
    sx0, sy0 = max(x, 0), max(y, 0)
    sx1, sy1 = min(x + width, fb.width), min(y + height, fb.height)
    if sx1 > sx0 and sy1 > sy0:
        block[sy0 - y:sy1 - y, sx0 - x:sx1 - x] = src[sy0:sy1, sx0:sx1]
    x0, y0 = (float(np.floor(v + 0.5)) for v in st.raster_pos[:2])
    zx, zy = st.pixel_zoom
    xs, si = _covered(x0, zx, width, fb.width)
    ys, sj = _covered(y0, zy, height, fb.height)
    if len(xs) == 0 or len(ys) == 0:
        return
    gx, gy = np.meshgrid(xs, ys)
    gi, gj = np.meshgrid(si, sj)
    if gltype == C.GL_COLOR:
        rgba = block[gj, gi].reshape(-1, 4).astype(np.float64) / 255.0
        _emit(ctx, gx.reshape(-1).astype(np.float64), gy.reshape(-1).astype(np.float64), rgba)
        return
    keep = np.ones(gx.shape, bool)
    if st.enabled[C.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        keep = (gx >= sx) & (gx < sx + sw) & (gy >= sy) & (gy < sy + sh)
    if gltype == C.GL_DEPTH and st.depth_mask:
        fb.depth[gy[keep], gx[keep]] = block[gj[keep], gi[keep]]
    elif gltype == C.GL_STENCIL:
        m = np.uint8(st.stencil_writemask & 0xFF)
        old = fb.stencil[gy[keep], gx[keep]]
        fb.stencil[gy[keep], gx[keep]] = (old & ~m) | (block[gj[keep], gi[keep]] & m)
