"""Numba rasterizers: triangles (fixed-point edge functions), lines and points.

Each kernel walks its primitives in order and hands every covered pixel to the fragment
operations.  The setup (softgl.raster.setup) has already clamped every bounding box to the clip
rectangle (framebuffer ∩ viewport ∩ scissor), so no kernel can address a pixel outside the
buffers whatever the input was.
"""
import numpy as np

from .._jit import kernel
from ..fragment._ops import fragment

DEPTH_MAX = (1 << 24) - 1
SUBPIXEL = 256                       # 8 bits of sub-pixel precision, as llvmpipe


@kernel
def _z24(z):
    if not (z > 0.0):                # also catches NaN
        return np.int64(0)
    if z >= 1.0:
        return np.int64(DEPTH_MAX)
    return np.int64(z * DEPTH_MAX + 0.5)


@kernel
def raster_triangles(color, depth, stencil, fixed, bias, bbox, planes, flat, use_flat, fs, fsf):
    """fixed (T, 6): snapped window x, y of the three vertices (CCW), pixel centres at multiples
    of SUBPIXEL; bias (T, 3): 0 where an edge owns the pixels on it, else 1; bbox (T, 4): x0, y0,
    x1, y1 (exclusive) within the buffers; planes (T, 6, 3): a + b*x + c*y for 1/w, z and
    rgba/w at window position (x, y); flat (T, 4): the provoking colour used when use_flat."""
    h, w = depth.shape
    for t in range(fixed.shape[0]):
        x0 = max(bbox[t, 0], 0)
        y0 = max(bbox[t, 1], 0)
        x1 = min(bbox[t, 2], w)
        y1 = min(bbox[t, 3], h)
        if x0 >= x1 or y0 >= y1:
            continue
        # Edge e goes from vertex e to vertex e+1: E = dx*(py - ya) - dy*(px - xa) >= bias.
        ax = fixed[t, 0]
        ay = fixed[t, 1]
        bx = fixed[t, 2]
        by = fixed[t, 3]
        cx = fixed[t, 4]
        cy = fixed[t, 5]
        e0dx = bx - ax
        e0dy = by - ay
        e1dx = cx - bx
        e1dy = cy - by
        e2dx = ax - cx
        e2dy = ay - cy
        b0 = bias[t, 0]
        b1 = bias[t, 1]
        b2 = bias[t, 2]
        for py in range(y0, y1):
            fy = np.int64(py) * SUBPIXEL
            fx = np.int64(x0) * SUBPIXEL
            E0 = e0dx * (fy - ay) - e0dy * (fx - ax)
            E1 = e1dx * (fy - by) - e1dy * (fx - bx)
            E2 = e2dx * (fy - cy) - e2dy * (fx - cx)
            s0 = -e0dy * SUBPIXEL
            s1 = -e1dy * SUBPIXEL
            s2 = -e2dy * SUBPIXEL
            wy = py + 0.5
            for px in range(x0, x1):
                if E0 >= b0 and E1 >= b1 and E2 >= b2:
                    wx = px + 0.5
                    z = planes[t, 1, 0] + planes[t, 1, 1] * wx + planes[t, 1, 2] * wy
                    if use_flat:
                        r = flat[t, 0]
                        g = flat[t, 1]
                        b = flat[t, 2]
                        a = flat[t, 3]
                    else:
                        oow = planes[t, 0, 0] + planes[t, 0, 1] * wx + planes[t, 0, 2] * wy
                        inv = 1.0 / oow if oow != 0.0 else 0.0
                        r = (planes[t, 2, 0] + planes[t, 2, 1] * wx + planes[t, 2, 2] * wy) * inv
                        g = (planes[t, 3, 0] + planes[t, 3, 1] * wx + planes[t, 3, 2] * wy) * inv
                        b = (planes[t, 4, 0] + planes[t, 4, 1] * wx + planes[t, 4, 2] * wy) * inv
                        a = (planes[t, 5, 0] + planes[t, 5, 1] * wx + planes[t, 5, 2] * wy) * inv
                    fragment(px, py, _z24(z), r, g, b, a, color, depth, stencil, fs, fsf)
                E0 += s0
                E1 += s1
                E2 += s2


@kernel
def raster_points(color, depth, stencil, xyz, rgba, size, clip_rect, fs, fsf):
    """Aliased square points (3.4) of integer side ``size`` at window xyz[i, :2]: an odd size is
    centred on the pixel holding the point, an even one on the nearest pixel corner, i.e. the
    pixels floor(x - (size - 1) / 2) + [0, size) in x and likewise in y; clipped to clip_rect
    (x0, y0, x1, y1)."""
    h, w = depth.shape
    rx0 = max(clip_rect[0], 0)
    ry0 = max(clip_rect[1], 0)
    rx1 = min(clip_rect[2], w)
    ry1 = min(clip_rect[3], h)
    lead = (size - 1) * 0.5
    for i in range(xyz.shape[0]):
        x = xyz[i, 0]
        y = xyz[i, 1]
        if not (np.isfinite(x) and np.isfinite(y)):
            continue
        sx = np.floor(x - lead)
        sy = np.floor(y - lead)
        px0 = max(sx, rx0)
        px1 = min(sx + size, rx1)
        py0 = max(sy, ry0)
        py1 = min(sy + size, ry1)
        z24 = _z24(xyz[i, 2])
        for py in range(int(py0), int(py1)):
            for px in range(int(px0), int(px1)):
                fragment(px, py, z24, rgba[i, 0], rgba[i, 1], rgba[i, 2], rgba[i, 3],
                         color, depth, stencil, fs, fsf)
