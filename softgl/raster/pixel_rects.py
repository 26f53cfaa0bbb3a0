"""Pixel rectangles as fragments: glDrawPixels (3.6.4), glCopyPixels (4.3.3) and glBitmap
(3.7) rasterize to one fragment per covered pixel, which goes through the same fragment
operations as a primitive's (scissor, alpha, stencil, depth, blending, logic op, masks).  They
are bounded by the window and the scissor box, not by the viewport."""
import numpy as np

from .. import constants as C
from ..fragment import ops
from . import _kernels
from .setup import clip_rect


def covered(start, zoom, n, limit):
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


def zoomed(st, fb, width, height):
    """The fragments of a width x height rectangle drawn at the raster position under
    glPixelZoom: window pixels (xs, ys) and the source pixel (i, j) of each, flattened; or None
    when it covers no pixel.  The rectangle starts at the raster position rounded to a pixel
    corner, as in Mesa."""
    x0, y0 = (float(np.floor(v + 0.5)) for v in st.raster_pos[:2])
    zx, zy = st.pixel_zoom
    xs, si = covered(x0, zx, width, fb.width)
    ys, sj = covered(y0, zy, height, fb.height)
    if len(xs) == 0 or len(ys) == 0:
        return None
    gx, gy = np.meshgrid(xs, ys)
    gi, gj = np.meshgrid(si, sj)
    return gx.reshape(-1), gy.reshape(-1), gi.reshape(-1), gj.reshape(-1)


def _rect(st, fb):
    return clip_rect((0, 0, fb.width, fb.height), st.scissor, st.enabled[C.GL_SCISSOR_TEST],
                     fb.width, fb.height)


def fragments(ctx, xs, ys, rgba, z):
    """Fragments at window pixels (xs, ys) with colours rgba (N or 1, 4) and window depths z
    (N or 1,) through the fragment operations."""
    if len(xs) == 0:
        return
    st, fb = ctx.state, ctx.framebuffer
    rect = _rect(st, fb)
    if rect[2] <= rect[0] or rect[3] <= rect[1]:
        return
    fs, fsf = ops.pack(st, fb)
    if ctx.recorder is not None:                      # softgl explain: Context(record=True)
        ctx.recorder.pixels(xs, ys, rgba, z, rect, fs, fsf)
    _kernels.pixel_fragments(fb.color, fb.depth, fb.stencil, np.ascontiguousarray(xs, np.int64),
                             np.ascontiguousarray(ys, np.int64),
                             np.ascontiguousarray(np.atleast_1d(z), np.float64),
                             np.ascontiguousarray(np.atleast_2d(rgba), np.float64), rect, fs, fsf)


def stencil_values(ctx, xs, ys, values):
    """Stencil indices written straight into the stencil buffer (4.3.1: a stencil rectangle
    replaces the pixels' stencil values under the scissor box and the stencil writemask; the
    fragment tests do not apply)."""
    st, fb = ctx.state, ctx.framebuffer
    rect = _rect(st, fb)
    keep = (xs >= rect[0]) & (xs < rect[2]) & (ys >= rect[1]) & (ys < rect[3])
    xs, ys = xs[keep], ys[keep]
    m = np.uint8(st.stencil_writemask & 0xFF)
    if ctx.recorder is not None:
        ctx.recorder.stencil(xs, ys, np.asarray(values)[keep], rect, st.stencil_writemask)
    fb.stencil[ys, xs] = (fb.stencil[ys, xs] & ~m) | (np.asarray(values)[keep].astype(np.uint8) & m)
