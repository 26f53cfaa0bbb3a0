"""The raster position (2.13), glBitmap (3.7), glDrawPixels (3.6.4), glPixelStore, glPixelZoom.

The raster position is a vertex: transformed, clipped (valid or not) and lit like one, through
the pipeline's vertex stage.  Bitmaps and pixel rectangles become fragments at pixel centres
(softgl.raster.pixel_rects), with the raster position's depth and colour where the image does not
give them, and go through the same fragment operations as everything else.
"""
import numpy as np

from .. import constants as C
from .. import pipeline
from ..framebuffer import DEPTH_MAX
from ..pixels import transfer
from ..primitive import feedback
from ..raster import pixel_rects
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
    pipeline.vertex_only(ctx, batch)
    inside = batch.codes[0] == 0                  # inside the view volume and the clip planes
    st.raster_valid = bool(inside)
    if inside:
        wx, wy, wz, oow = batch.win[0]
        st.raster_pos = (float(wx), float(wy), float(wz), float(batch.pos_clip[0, 3]))
        st.raster_color = tuple(float(c) for c in np.clip(batch.front[0], 0, 1))
        with np.errstate(all="ignore"):           # (hostile coordinates: NaN, inf)
            tex = st.texture.unit_stack(st, 0).top @ np.asarray(st.texture.units[0].texcoord)
        st.raster_texcoord = tuple(float(c) for c in tex.astype(np.float32))   # (no texgen)
        # the fog coordinate itself (signed) when it is the fog source, as Mesa sets it
        st.raster_distance = st.fog_coord if st.fog_coord_src == C.GL_FOG_COORD else \
            float(abs(batch.pos_eye[0, 2]))
        feedback.record_raster_pos(st)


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
    st.raster_texcoord = tuple(st.texture.units[0].texcoord)
    feedback.record_raster_pos(st)


_raster_pos_entry.__name__ = "glRasterPos"
_window_pos_entry.__name__ = "glWindowPos"
globals().update(_make_raster_pos())


# --- pixel rectangles: unpacked (softgl.pixels.transfer), then fragments (raster.pixel_rects)

@entry
def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap):
    width, height = as_int(width, "width"), as_int(height, "height")
    xorig, yorig, xmove, ymove = (as_float(v) for v in (xorig, yorig, xmove, ymove))
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    st = ctx.state
    if not st.raster_valid:
        return
    if feedback.record_rectangle(st, C.GL_BITMAP_TOKEN):
        pass                                           # GL_SELECT / GL_FEEDBACK: not drawn
    elif width and height and bitmap is not None:
        bits = transfer.unpack_bitmap(bitmap, width, height, st.pixel_store, "glBitmap")
        j, i = np.nonzero(bits)                        # row j from the bottom, column i
        # Mesa (and SGI's GL) add a small epsilon before truncating, for the conformance tests
        x0 = np.floor(st.raster_pos[0] + BITMAP_EPSILON - xorig)
        y0 = np.floor(st.raster_pos[1] + BITMAP_EPSILON - yorig)
        with np.errstate(all="ignore"):
            xs, ys = x0 + i, y0 + j
            keep = np.isfinite(xs) & np.isfinite(ys) & (np.abs(xs) < 2 ** 62) & (np.abs(ys) < 2 ** 62)
        pixel_rects.fragments(ctx, xs[keep].astype(np.int64), ys[keep].astype(np.int64),
                              st.raster_color, st.raster_pos[2])
    x, y, z, w = st.raster_pos
    st.raster_pos = (x + xmove, y + ymove, z, w)


def _window_depth(st, z):
    """Depth values in [0, 1] of a pixel rectangle -> window depth, through the depth range."""
    near, far = st.depth_range
    return near + z * (far - near)


@entry
def glDrawPixels(ctx, width, height, format, type, pixels):
    width, height = as_int(width, "width"), as_int(height, "height")
    fmt, gltype = as_enum(format, "format"), as_enum(type, "type")
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    if fmt not in transfer.FORMATS or gltype not in transfer.TYPES:
        reject(C.GL_INVALID_ENUM)
    st, fb = ctx.state, ctx.framebuffer
    if not st.raster_valid or feedback.record_rectangle(st, C.GL_DRAW_PIXEL_TOKEN) or \
            width == 0 or height == 0:
        return
    values = transfer.unpack(pixels, width, height, fmt, gltype, st.pixel_store, "glDrawPixels")
    frags = pixel_rects.zoomed(st, fb, width, height)
    if frags is None:
        return
    xs, ys, i, j = frags
    if fmt == C.GL_DEPTH_COMPONENT:      # depth from the image, the raster colour (3.6.4)
        pixel_rects.fragments(ctx, xs, ys, st.raster_color, _window_depth(st, values[j, i, 0]))
    else:
        pixel_rects.fragments(ctx, xs, ys, transfer.to_rgba(values, fmt)[j, i], st.raster_pos[2])


@entry
def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a rectangle of the framebuffer to the raster position (4.3.3), as if read with
    glReadPixels and drawn with glDrawPixels: colour and depth become fragments; stencil
    indices are written under the scissor box and the writemask."""
    x, y, width, height = (as_int(v) for v in (x, y, width, height))
    gltype = as_enum(type, "type")
    if width < 0 or height < 0:
        reject(C.GL_INVALID_VALUE)
    if gltype not in (C.GL_COLOR, C.GL_DEPTH, C.GL_STENCIL):
        reject(C.GL_INVALID_ENUM)
    st, fb = ctx.state, ctx.framebuffer
    if not st.raster_valid or width == 0 or height == 0 or \
            feedback.record_rectangle(st, C.GL_COPY_PIXEL_TOKEN):
        return
    # the source: pixels outside the window read as undefined; softgl reads them as zero
    src = {C.GL_COLOR: fb.color, C.GL_DEPTH: fb.depth, C.GL_STENCIL: fb.stencil}[gltype]
    block = np.zeros((height, width) + src.shape[2:], src.dtype)
    sx0, sy0 = max(x, 0), max(y, 0)
    sx1, sy1 = min(x + width, fb.width), min(y + height, fb.height)
    if sx1 > sx0 and sy1 > sy0:
        block[sy0 - y:sy1 - y, sx0 - x:sx1 - x] = src[sy0:sy1, sx0:sx1]
    frags = pixel_rects.zoomed(st, fb, width, height)
    if frags is None:
        return
    xs, ys, i, j = frags
    if gltype == C.GL_COLOR:
        pixel_rects.fragments(ctx, xs, ys, block[j, i].astype(np.float64) / 255.0,
                              st.raster_pos[2])
    elif gltype == C.GL_DEPTH:
        z = block[j, i].astype(np.float64) / DEPTH_MAX
        pixel_rects.fragments(ctx, xs, ys, st.raster_color, _window_depth(st, z))
    else:
        pixel_rects.stencil_values(ctx, xs, ys, block[j, i])
