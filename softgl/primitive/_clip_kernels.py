"""Numba kernel: Sutherland-Hodgman clipping of triangles in homogeneous clip space (2.14.8)."""
import numpy as np

from .._jit import kernel
from ..state.limits import MAX_CLIP_PLANES
from ..vertex.outcodes import W_MIN

# Up to 6 frustum planes, the w plane and 6 user planes each add at most one vertex.
MAX_POLY = 3 + 7 + MAX_CLIP_PLANES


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
        nu = min(max(nuser, 0), min(k, MAX_CLIP_PLANES))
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
