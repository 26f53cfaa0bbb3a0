"""Numba kernel: Sutherland-Hodgman clipping of triangles in homogeneous clip space (2.14.8)."""
import numpy as np

from .._jit import kernel

W_MIN = 1e-30          # an extra plane w >= W_MIN keeps the perspective divide finite
GUARD_BAND = 64.0      # |x|, |y| <= GUARD_BAND * w: the rasterizer's clip rectangle is enough

# Outcode bits: 0-5 the six planes (-x, +x, -y, +y, -z, +z), 6 the w plane, 7 a non-finite
# coordinate, 8 outside the guard band, 9-14 outside user clip plane 0-5 (of those enabled, in
# order).  Triangles whose vertices only leave the x/y planes inside the guard band need no
# geometric clipping (as in llvmpipe): the rasterizer bounds them by the viewport.
USER_SHIFT = 9
USER_BITS = 0x3F << USER_SHIFT
NEEDS_CLIPPING = (1 << 4) | (1 << 5) | (1 << 6) | (1 << 7) | (1 << 8) | USER_BITS
OUTSIDE_BITS = 0x7F | USER_BITS          # all three vertices outside one of these: rejected

# Up to 6 frustum planes, the w plane and 6 user planes each add at most one vertex.
MAX_POLY = 3 + 7 + 6


@kernel
def _plane_distance(p, x, y, z, w):
    if p == 0:
        return w + x
    if p == 1:
        return w - x
    if p == 2:
        return w + y
    if p == 3:
        return w - y
    if p == 4:
        return w + z
    if p == 5:
        return w - z
    return w - W_MIN


@kernel
def clip_triangles(clip, attrs, tris, nuser, out_clip, out_attrs, out_tris, out_parent):
    """Clip each triangle of ``tris`` (indices into clip/attrs) against the view volume and
    ``nuser`` user clip planes, whose signed distances are the last ``nuser`` columns of attrs
    (distances are linear in clip coordinates, so they interpolate like any attribute).

    Each surviving piece is written as a fan of new vertices: ``out_clip``/``out_attrs`` receive
    the vertices, ``out_tris`` index them, ``out_parent`` names the input triangle (row of tris).
    Capacity: len(tris) * MAX_POLY vertices and len(tris) * (MAX_POLY - 2) triangles.
    Returns (vertices written, triangles written).
    """
    k = attrs.shape[1]
    nv = 0
    nt = 0
    poly = np.empty((MAX_POLY, 4 + k))
    tmp = np.empty((MAX_POLY, 4 + k))
    for t in range(tris.shape[0]):
        n = 3
        bad = False
        for j in range(3):
            v = tris[t, j]
            for c in range(4):
                poly[j, c] = clip[v, c]
                if not np.isfinite(clip[v, c]):
                    bad = True
            for c in range(k):
                poly[j, 4 + c] = attrs[v, c]
        if bad:
            continue
        nu = min(max(nuser, 0), min(k, 6))
        for p in range(7 + nu):
            m = 0
            for j in range(n):
                jn = j + 1 if j + 1 < n else 0
                if p < 7:
                    da = _plane_distance(p, poly[j, 0], poly[j, 1], poly[j, 2], poly[j, 3])
                    db = _plane_distance(p, poly[jn, 0], poly[jn, 1], poly[jn, 2], poly[jn, 3])
                else:
                    da = poly[j, 4 + k - nu + (p - 7)]
                    db = poly[jn, 4 + k - nu + (p - 7)]
                if da >= 0.0:
                    if m < MAX_POLY:
                        for c in range(4 + k):
                            tmp[m, c] = poly[j, c]
                        m += 1
                if (da >= 0.0) != (db >= 0.0):
                    s = da / (da - db)
                    if m < MAX_POLY:
                        for c in range(4 + k):
                            tmp[m, c] = poly[j, c] + s * (poly[jn, c] - poly[j, c])
                        m += 1
            n = m
            for j in range(n):
                for c in range(4 + k):
                    poly[j, c] = tmp[j, c]
            if n < 3:
                break
        if n < 3:
            continue
        if nv + n > out_clip.shape[0] or nt + n - 2 > out_tris.shape[0]:
            break                                           # cannot happen with the capacity above
        for j in range(n):
            for c in range(4):
                out_clip[nv + j, c] = poly[j, c]
            for c in range(k):
                out_attrs[nv + j, c] = poly[j, 4 + c]
        for j in range(n - 2):
            out_tris[nt, 0] = nv
            out_tris[nt, 1] = nv + j + 1
            out_tris[nt, 2] = nv + j + 2
            out_parent[nt] = t
            nt += 1
        nv += n
    return nv, nt
