"""glutSolidTeapot / glutWireTeapot: Newell's teapot as freeglut 3 tessellates it.

The control points are Martin Newell's teapot (1975) as freeglut arranges them (fg_teapot_data.h,
MIT licence): the 10 input patches are the rim, body, lid and bottom, each rotated into the four
quadrants, and the handle and spout, each reflected across the x-y plane: 32 patches.  Each is
evaluated on an n x n grid of the bicubic Bezier patch (8 for solid, 10 for wire) with normals
from the cross product of the two tangents, in single precision.  The solid teapot also has
texture coordinates: every patch's grid point (row u, column v) gets (u, v) / (n - 1), the same
for each copy of a patch (freeglut copies the first patch's); the wire one has none.
"""
import functools

import numpy as np

from .. import constants as C
from ._draw import draw_arrays as _draw

f32 = np.float32

# x y z of each control point (129 of them), four to a line
_CONTROL_POINTS = """
    1.40000 0.00000 2.40000,  1.40000 -0.78400 2.40000,  0.78400 -1.40000 2.40000,  0.00000 -1.40000 2.40000
    1.33750 0.00000 2.53125,  1.33750 -0.74900 2.53125,  0.74900 -1.33750 2.53125,  0.00000 -1.33750 2.53125
    1.43750 0.00000 2.53125,  1.43750 -0.80500 2.53125,  0.80500 -1.43750 2.53125,  0.00000 -1.43750 2.53125
    1.50000 0.00000 2.40000,  1.50000 -0.84000 2.40000,  0.84000 -1.50000 2.40000,  0.00000 -1.50000 2.40000
    1.75000 0.00000 1.87500,  1.75000 -0.98000 1.87500,  0.98000 -1.75000 1.87500,  0.00000 -1.75000 1.87500
    2.00000 0.00000 1.35000,  2.00000 -1.12000 1.35000,  1.12000 -2.00000 1.35000,  0.00000 -2.00000 1.35000
    2.00000 0.00000 0.90000,  2.00000 -1.12000 0.90000,  1.12000 -2.00000 0.90000,  0.00000 -2.00000 0.90000
    2.00000 0.00000 0.45000,  2.00000 -1.12000 0.45000,  1.12000 -2.00000 0.45000,  0.00000 -2.00000 0.45000
    1.50000 0.00000 0.22500,  1.50000 -0.84000 0.22500,  0.84000 -1.50000 0.22500,  0.00000 -1.50000 0.22500
    1.50000 0.00000 0.15000,  1.50000 -0.84000 0.15000,  0.84000 -1.50000 0.15000,  0.00000 -1.50000 0.15000
    0.00000 0.00000 3.15000,  0.00000 -0.00200 3.15000,  0.00200 0.00000 3.15000,  0.80000 0.00000 3.15000
    0.80000 -0.45000 3.15000,  0.45000 -0.80000 3.15000,  0.00000 -0.80000 3.15000,  0.00000 0.00000 2.85000
    0.20000 0.00000 2.70000,  0.20000 -0.11200 2.70000,  0.11200 -0.20000 2.70000,  0.00000 -0.20000 2.70000
    0.40000 0.00000 2.55000,  0.40000 -0.22400 2.55000,  0.22400 -0.40000 2.55000,  0.00000 -0.40000 2.55000
    1.30000 0.00000 2.55000,  1.30000 -0.72800 2.55000,  0.72800 -1.30000 2.55000,  0.00000 -1.30000 2.55000
    1.30000 0.00000 2.40000,  1.30000 -0.72800 2.40000,  0.72800 -1.30000 2.40000,  0.00000 -1.30000 2.40000
    0.00000 0.00000 0.00000,  0.00000 -1.42500 0.00000,  0.79800 -1.42500 0.00000,  1.42500 -0.79800 0.00000
    1.42500 0.00000 0.00000,  0.00000 -1.50000 0.07500,  0.84000 -1.50000 0.07500,  1.50000 -0.84000 0.07500
    1.50000 0.00000 0.07500,  -1.60000 0.00000 2.02500,  -1.60000 -0.30000 2.02500,  -1.50000 -0.30000 2.25000
    -1.50000 0.00000 2.25000,  -2.30000 0.00000 2.02500,  -2.30000 -0.30000 2.02500,  -2.50000 -0.30000 2.25000
    -2.50000 0.00000 2.25000,  -2.70000 0.00000 2.02500,  -2.70000 -0.30000 2.02500,  -3.00000 -0.30000 2.25000
    -3.00000 0.00000 2.25000,  -2.70000 0.00000 1.80000,  -2.70000 -0.30000 1.80000,  -3.00000 -0.30000 1.80000
    -3.00000 0.00000 1.80000,  -2.70000 0.00000 1.57500,  -2.70000 -0.30000 1.57500,  -3.00000 -0.30000 1.35000
    -3.00000 0.00000 1.35000,  -2.50000 0.00000 1.12500,  -2.50000 -0.30000 1.12500,  -2.65000 -0.30000 0.93750
    -2.65000 0.00000 0.93750,  -2.00000 0.00000 0.90000,  -2.00000 -0.30000 0.90000,  -1.90000 -0.30000 0.60000
    -1.90000 0.00000 0.60000,  1.70000 0.00000 1.42500,  1.70000 -0.66000 1.42500,  1.70000 -0.66000 0.60000
    1.70000 0.00000 0.60000,  2.60000 0.00000 1.42500,  2.60000 -0.66000 1.42500,  3.10000 -0.66000 0.82500
    3.10000 0.00000 0.82500,  2.30000 0.00000 2.10000,  2.30000 -0.25000 2.10000,  2.40000 -0.25000 2.02500
    2.40000 0.00000 2.02500,  2.70000 0.00000 2.40000,  2.70000 -0.25000 2.40000,  3.30000 -0.25000 2.40000
    3.30000 0.00000 2.40000,  2.80000 0.00000 2.47500,  2.80000 -0.25000 2.47500,  3.52500 -0.25000 2.49375
    3.52500 0.00000 2.49375,  2.90000 0.00000 2.47500,  2.90000 -0.15000 2.47500,  3.45000 -0.15000 2.51250
    3.45000 0.00000 2.51250,  2.80000 0.00000 2.40000,  2.80000 -0.15000 2.40000,  3.20000 -0.15000 2.40000
    3.20000 0.00000 2.40000
"""

_PATCHES = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],             # rim
    [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27],   # body
    [24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39],
    [40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51],   # lid
    [48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63],
    [64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36],   # bottom
    [73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88],   # handle
    [85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100],
    [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116],  # spout
    [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128],
]
_ROTATED = 6              # the first six patches go round all four quadrants; the rest are mirrored
_Z_OFFSET = f32(1.575)    # centres the teapot on the origin
SOLID_DIVISIONS, WIRE_DIVISIONS = 8, 10


def _bernstein(n):
    """Cubic Bernstein polynomials and their derivatives at n evenly spaced points: (n, 4) each."""
    x = (np.arange(n, dtype=f32) / f32(n - 1)).astype(f32)[:, None]
    ix = (f32(1) - x).astype(f32)
    b0 = np.hstack([ix * ix * ix, 3 * x * ix * ix, 3 * x * x * ix, x * x * x]).astype(f32)
    b1 = np.hstack([-3 * ix * ix, 3 * ix * ix - 6 * x * ix, 6 * x * ix - 3 * x * x,
                    3 * x * x]).astype(f32)
    return b0, b1


def _copies(a, n, rotate):
    """The patch's grid ``a`` (n*n, 3) and its copies: rotated by 90, 180 and 270 degrees about y,
    or mirrored in z with the rows reversed (to keep the winding)."""
    x, y, z = a[:, 0], a[:, 1], a[:, 2]
    if rotate:
        return [a, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1), np.stack([-z, y, x], 1)]
    m = a.reshape(n, n, 3)[::-1].reshape(-1, 3) * np.array([1, 1, -1], f32)
    return [a, m]


def tessellate(size, n):
    """Vertices and normals (float32 (32 n^2, 3)) of the teapot of ``size`` on n x n grids."""
    cp_all = np.array(_CONTROL_POINTS.replace(",", " ").split(), f32).reshape(-1, 3)
    b0, b1 = _bernstein(n)
    half = f32(size) / f32(2)
    verts, norms = [], []
    for p, patch in enumerate(_PATCHES):
        raw = cp_all[patch]
        cp = np.stack([raw[:, 0] * half, (raw[:, 2] - _Z_OFFSET) * half, -raw[:, 1] * half],
                      axis=1).astype(f32).reshape(4, 4, 3)
        inner0 = np.einsum("vj,ijc->ivc", b0, cp).astype(f32)      # along v, for each row i
        inner1 = np.einsum("vj,ijc->ivc", b1, cp).astype(f32)
        pos = np.einsum("ui,ivc->uvc", b0, inner0).astype(f32).reshape(-1, 3)
        tan1 = np.einsum("ui,ivc->uvc", b0, inner1).astype(f32).reshape(-1, 3)
        tan2 = np.einsum("ui,ivc->uvc", b1, inner0).astype(f32).reshape(-1, 3)
        nrm = np.cross(tan1, tan2).astype(f32)
        with np.errstate(invalid="ignore", divide="ignore"):
            nrm = (nrm / np.sqrt((nrm * nrm).sum(axis=1, keepdims=True))).astype(f32)
        if p == 3:                     # the top of the lid is one point: its normal points up
            nrm[:n] = (0, 1, 0)
        elif p == 5:                   # and the middle of the bottom points down
            nrm[:n] = (0, -1, 0)
        rotate = p < _ROTATED
        verts += _copies(pos, n, rotate)
        norms += _copies(nrm, n, rotate)
    return np.vstack(verts).astype(f32), np.vstack(norms).astype(f32)


def _solid_indices(n, patches):
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    row1 = (r * n + c).reshape(-1)
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1).reshape(-1)
    return (np.arange(patches)[:, None] * n * n + quad[None, :]).reshape(1, -1)


def _wire_indices(n, patches):
    grid = np.arange(n * n).reshape(n, n)                        # [row u, column v]
    base = np.arange(patches)[:, None, None] * n * n
    along_u = (base + grid.T[None]).reshape(-1, n)               # constant v, increasing u
    along_v = (base + grid[None]).reshape(-1, n)
    return np.vstack([along_u, along_v])


def texcoords(n, patches):
    """(patches n^2, 2) float32: (u, v) = (row, column) / (n - 1) at each patch's grid points."""
    step = (np.arange(n, dtype=f32) / f32(n - 1)).astype(f32)
    u, v = np.meshgrid(step, step, indexing="ij")
    one = np.stack([u.reshape(-1), v.reshape(-1)], axis=1)
    return np.tile(one, (patches, 1))


@functools.lru_cache(maxsize=32)
def _teapot(size, wire):
    """(vertices, normals, index parts, texture coordinates or None) of a teapot, kept per size:
    a program draws the same teapots every frame (the Red Book's teapots.c 24 a frame), and
    tessellating one costs a millisecond or two of NumPy."""
    n = WIRE_DIVISIONS if wire else SOLID_DIVISIONS
    verts, norms = tessellate(size, n)
    patches = len(verts) // (n * n)
    if wire:
        return verts, norms, _wire_indices(n, patches), None
    return verts, norms, _solid_indices(n, patches), texcoords(n, patches)


def draw_teapot(size, wire):
    verts, norms, parts, tex = _teapot(float(size), bool(wire))
    if wire:
        _draw(verts, norms, C.GL_LINE_STRIP, parts=parts)
    else:
        _draw(verts, norms, C.GL_TRIANGLES, parts=parts, texcoords=tex)
