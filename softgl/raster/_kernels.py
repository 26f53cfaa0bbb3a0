"""Numba rasterizers: triangles (fixed-point edge functions), lines and points.

Each kernel walks its primitives in order and hands every covered pixel to the fragment
operations.  The setup (softgl.raster.setup) has already clamped every bounding box to the clip
rectangle (framebuffer ∩ viewport ∩ scissor), so no kernel can address a pixel outside the
buffers whatever the input was.
"""
import numpy as np

from .._jit import kernel
from ..fragment._ops import FS_DEPTH_FUNC, FS_MASK_R, compare, fragment, unorm8
from ..fragment._shading import shade

DEPTH_MAX = (1 << 24) - 1
SUBPIXEL = 256                       # 8 bits of sub-pixel precision, as llvmpipe


@kernel
def _z24(z):
    if not (z > 0.0):                # also catches NaN
        return np.int64(0)
    if z >= 1.0:
        return np.int64(DEPTH_MAX)
    return np.int64(z * DEPTH_MAX + 0.5)


# What raster_triangles does with a covered pixel.
COLOR, PHONG, VISIBILITY = 0, 1, 2


@kernel
def _plane(planes, t, k, wx, wy):
    return planes[t, k, 0] + planes[t, k, 1] * wx + planes[t, k, 2] * wy


@kernel
def raster_triangles(color, depth, stencil, fixed, bias, bbox, planes, flat, use_flat, fs, fsf,
                     mode, ids, back, lights, nlights, material, model):
    """Walk the pixels of each triangle in order and hand the covered ones on.

    fixed (T, 6): snapped window x, y of the three vertices (CCW), pixel centres at multiples of
    SUBPIXEL; bias (T, 3): 0 where an edge owns the pixels on it, else 1; bbox (T, 4): x0, y0,
    x1, y1 (exclusive) within the buffers; planes (T, K, 3): a + b*x + c*y at window (x, y) for
    1/w, z, rgba/w and, for PHONG, eye position/w and normal/w; flat (T, 4): the provoking
    colour used when use_flat.

    mode COLOR: interpolated (or flat) colour through the fragment operations;
    PHONG: the lighting equation per fragment (lights, material, model as packed by
    softgl.fragment.shading; back (T,) marks back-facing two-sided triangles);
    VISIBILITY: depth test and write only, recording the winning triangle in ``ids``."""
    h, w = depth.shape
    rgba = np.empty(4)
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
                    z24 = _z24(_plane(planes, t, 1, wx, wy))
                    if mode == VISIBILITY:
                        if compare(fs[FS_DEPTH_FUNC], z24, np.int64(depth[py, px])):
                            depth[py, px] = np.uint32(z24)
                            ids[py, px] = t
                    elif use_flat and mode == COLOR:
                        fragment(px, py, z24, flat[t, 0], flat[t, 1], flat[t, 2], flat[t, 3],
                                 color, depth, stencil, fs, fsf)
                    else:
                        oow = _plane(planes, t, 0, wx, wy)
                        inv = 1.0 / oow if oow != 0.0 else 0.0
                        if mode == PHONG:
                            _phong(planes, t, wx, wy, inv, back[t], lights, nlights, material,
                                   model, rgba)
                        else:
                            for c in range(4):
                                rgba[c] = _plane(planes, t, 2 + c, wx, wy) * inv
                        fragment(px, py, z24, rgba[0], rgba[1], rgba[2], rgba[3],
                                 color, depth, stencil, fs, fsf)
                E0 += s0
                E1 += s1
                E2 += s2


@kernel
def _phong(planes, t, wx, wy, inv, back, lights, nlights, material, model, out):
    """Interpolate eye position, normal and colour perspective-correctly; light them."""
    shade(_plane(planes, t, 6, wx, wy) * inv, _plane(planes, t, 7, wx, wy) * inv,
          _plane(planes, t, 8, wx, wy) * inv, _plane(planes, t, 9, wx, wy) * inv,
          _plane(planes, t, 10, wx, wy) * inv, _plane(planes, t, 11, wx, wy) * inv,
          _plane(planes, t, 2, wx, wy) * inv, _plane(planes, t, 3, wx, wy) * inv,
          _plane(planes, t, 4, wx, wy) * inv, _plane(planes, t, 5, wx, wy) * inv,
          back, lights, nlights, material, model, out)


@kernel
def shade_visible(color, ids, rect, planes, back, lights, nlights, material, model, fs):
    """The shading pass after VISIBILITY: light each pixel of ``rect`` once, with the triangle
    that won its depth test, and write it (no blending, stencil or alpha test on this path)."""
    rgba = np.empty(4)
    h, w = ids.shape
    for py in range(max(rect[1], 0), min(rect[3], h)):
        wy = py + 0.5
        for px in range(max(rect[0], 0), min(rect[2], w)):
            t = ids[py, px]
            if t < 0 or t >= planes.shape[0]:
                continue
            wx = px + 0.5
            oow = _plane(planes, t, 0, wx, wy)
            inv = 1.0 / oow if oow != 0.0 else 0.0
            _phong(planes, t, wx, wy, inv, back[t], lights, nlights, material, model, rgba)
            for c in range(4):
                if fs[FS_MASK_R + c] != 0:
                    color[py, px, c] = unorm8(rgba[c])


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
