"""Primitive setup, vectorised across the primitives of a draw.

Triangles: snap to llvmpipe's 1/256-pixel grid, orient counter-clockwise, derive the tie-rule bias
of each edge, the bounding box clamped to the clip rectangle, and the plane equations of 1/w,
depth (with polygon offset) and colour/w.  The kernels in _kernels only evaluate what is set up
here.
"""
import numpy as np

from ._kernels import DEPTH_MAX, SUBPIXEL

COORD_LIMIT = float(1 << 24)       # window coordinates are clamped here before snapping
MAX_WIDTH = 255.0                  # largest point size / line width (as Mesa's llvmpipe)
# Smallest resolvable depth difference of the 24-bit buffer, as llvmpipe scales polygon offset
# units (lp_setup: mrd of a unorm24 buffer).
DEPTH_MRD = 1.0 / DEPTH_MAX


def clip_rect(viewport, scissor, scissor_on, width, height):
    """framebuffer ∩ viewport (∩ scissor): (x0, y0, x1, y1), x1/y1 exclusive, as int64."""
    vx, vy, vw, vh = viewport
    x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw, width), min(vy + vh, height)
    if scissor_on:
        sx, sy, sw, sh = scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return np.array([x0, y0, max(x1, x0), max(y1, y0)], np.int64)


def edge_owns(dx, dy):
    """Tie rule: does an edge of a counter-clockwise triangle (window y up) own the pixel centres
    exactly on it?  llvmpipe draws GL window-system buffers y-flipped with the top-left rule, which
    in GL's y-up window coordinates owns left edges and bottom edges."""
    return (dy < 0) | ((dy == 0) & (dx > 0))


def snap(xy):
    """Window x, y -> fixed point with pixel centres at integer multiples of SUBPIXEL."""
    xy = np.clip(xy, -COORD_LIMIT, COORD_LIMIT)
    return np.rint((xy - 0.5) * SUBPIXEL).astype(np.int64)


def triangles(win, colors, tris, flat_colors, rect, offset=None):
    """win (N, 4): window x, y, z, 1/w; colors (N, 4); tris (T, 3); flat_colors (T, 4).

    Returns the kernel inputs (fixed, bias, bbox, planes, flat) for the triangles that cover any
    area; offset = (factor, units) applies polygon offset."""
    fixed = snap(win[:, :2])[tris]                         # (T, 3, 2)
    e1 = fixed[:, 1] - fixed[:, 0]
    e2 = fixed[:, 2] - fixed[:, 0]
    area = e1[:, 0] * e2[:, 1] - e2[:, 0] * e1[:, 1]
    keep = area != 0
    tris, fixed, area, flat_colors = tris[keep], fixed[keep], area[keep], flat_colors[keep]
    cw = area < 0                                          # make every triangle counter-clockwise
    tris = tris.copy()
    tris[cw, 1], tris[cw, 2] = tris[cw, 2], tris[cw, 1].copy()
    fixed = fixed.copy()
    fixed[cw, 1], fixed[cw, 2] = fixed[cw, 2], fixed[cw, 1].copy()

    d = np.roll(fixed, -1, axis=1) - fixed                 # edge e: vertex e -> e+1
    bias = (~edge_owns(d[..., 0], d[..., 1])).astype(np.int64)

    lo = fixed.min(axis=1)
    hi = fixed.max(axis=1)
    bbox = np.empty((len(tris), 4), np.int64)
    bbox[:, 0:2] = -((-lo) // SUBPIXEL)                    # ceil: first pixel centre >= min
    bbox[:, 2:4] = hi // SUBPIXEL + 1                      # floor + 1: exclusive end
    bbox[:, 0:2] = np.maximum(bbox[:, 0:2], rect[0:2])
    bbox[:, 2:4] = np.minimum(bbox[:, 2:4], rect[2:4])

    # Plane equations q(x, y) = a + b x + c y in window coordinates, from the snapped positions
    # (so that every covered pixel has a well-defined, finite plane).
    xy = fixed.astype(np.float64) / SUBPIXEL + 0.5         # (T, 3, 2)
    v = win[tris]                                          # (T, 3, 4)
    oow = v[..., 3]
    q = np.empty((len(tris), 3, 6))
    q[..., 0] = oow
    q[..., 1] = v[..., 2]
    q[..., 2:6] = colors[tris] * oow[..., None]
    x0, y0 = xy[:, 0, 0, None], xy[:, 0, 1, None]
    dx1, dy1 = xy[:, 1, 0, None] - x0, xy[:, 1, 1, None] - y0
    dx2, dy2 = xy[:, 2, 0, None] - x0, xy[:, 2, 1, None] - y0
    inv_area = 1.0 / (dx1 * dy2 - dx2 * dy1)
    dq1, dq2 = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    dqdx = (dq1 * dy2 - dq2 * dy1) * inv_area
    dqdy = (dq2 * dx1 - dq1 * dx2) * inv_area
    planes = np.empty((len(tris), 6, 3))
    planes[..., 1] = dqdx
    planes[..., 2] = dqdy
    planes[..., 0] = q[:, 0] - dqdx * x0 - dqdy * y0
    if offset is not None:
        factor, units = offset
        m = np.maximum(np.abs(dqdx[:, 1]), np.abs(dqdy[:, 1]))   # max depth slope (3.6.5)
        planes[:, 1, 0] += m * factor + units * DEPTH_MRD
    return (np.ascontiguousarray(fixed.reshape(-1, 6)), bias, bbox, planes,
            np.ascontiguousarray(flat_colors, dtype=np.float64))
