"""Homogeneous clipping (2.14.8) of points, lines and triangles; every attribute follows.

The vertex kernel computes the outcodes of a draw (softgl.vertex.outcodes); only triangles
that cross the near or far plane, w = 0 or the guard band go to the Numba clipping kernel, the
rest being bounded by the rasterizer.
Primitives with a non-finite coordinate are dropped.
"""
import numpy as np

from ..state.layout import VARY
from ..vertex.outcodes import NEEDS_CLIPPING, NON_FINITE, OUTSIDE_BITS, W_MIN
from ..vertex.viewport import snap_array, to_window
from ._clip_kernels import MAX_POLY, clip_triangles
from ..vertex.stage import Vertices
from .primitives import LINES, POINTS, TRIANGLES, Primitives


def triangles(clip, attrs, tris, codes, nuser=0):
    """Clip triangles (``codes``: the vertices' outcodes, with the user-plane bits when the
    last ``nuser`` columns of attrs are user clip distances).  Returns (clip,
    attrs, tris, parent): new vertex arrays with all survivors indexed by ``tris``; ``parent``
    gives, per output triangle, its row in the input ``tris``."""
    c = codes[tris]                                    # (T, 3)
    any_code = c[:, 0] | c[:, 1] | c[:, 2]
    inside = (any_code & NEEDS_CLIPPING) == 0          # the rasterizer bounds the rest
    outside = ((c[:, 0] & c[:, 1] & c[:, 2] & OUTSIDE_BITS) != 0) | ((any_code & NON_FINITE) != 0)
    partial = ~inside & ~outside
    keep = np.nonzero(inside)[0]
    if not partial.any():
        return clip, attrs, tris[keep], keep
    part = np.nonzero(partial)[0]
    n_part = part.size
    k = attrs.shape[1]
    out_clip = np.empty((n_part * MAX_POLY, 4))
    out_attrs = np.empty((n_part * MAX_POLY, k))
    out_tris = np.empty((n_part * (MAX_POLY - 2), 3), np.int64)
    out_parent = np.empty(n_part * (MAX_POLY - 2), np.int64)
    nv, nt = clip_triangles(np.ascontiguousarray(clip, dtype=np.float64),
                            np.ascontiguousarray(attrs, dtype=np.float64),
                            np.ascontiguousarray(tris[part]), nuser, out_clip, out_attrs, out_tris,
                            out_parent)
    base = clip.shape[0]
    clip = np.vstack([clip, out_clip[:nv]])
    attrs = np.vstack([attrs, out_attrs[:nv]])
    tris = np.vstack([tris[keep], out_tris[:nt] + base])
    parent = np.concatenate([keep, part[out_parent[:nt]]])
    return clip, attrs, tris, parent


def lines(clip, attrs, segs, user=None):
    """Liang-Barsky clipping of line segments, vectorised, against the view volume and the user
    clip planes whose signed distances per vertex are ``user`` (N, P).  Returns (clip0, clip1,
    attrs0, attrs1, kept) with the endpoints of the surviving part of each kept segment."""
    a, b = clip[segs[:, 0]], clip[segs[:, 1]]
    fa, fb = attrs[segs[:, 0]], attrs[segs[:, 1]]

    def dist(p):
        x, y, z, w = p.T
        return np.stack([w + x, w - x, w + y, w - y, w + z, w - z, w - W_MIN], axis=1)

    with np.errstate(invalid="ignore", divide="ignore"):
        da, db = dist(a), dist(b)
        if user is not None:
            da = np.hstack([da, user[segs[:, 0]]])
            db = np.hstack([db, user[segs[:, 1]]])
        t0 = np.zeros(len(segs))
        t1 = np.ones(len(segs))
        entering = (da < 0) & (db >= 0)
        leaving = (da >= 0) & (db < 0)
        t = da / (da - db)
        t0 = np.maximum(t0, np.where(entering, t, 0.0).max(axis=1))
        t1 = np.minimum(t1, np.where(leaving, t, 1.0).min(axis=1))
        kept = ~((da < 0) & (db < 0)).any(axis=1) & (t0 <= t1)
        kept &= np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    t0, t1 = t0[kept, None], t1[kept, None]
    a, b, fa, fb = a[kept], b[kept], fa[kept], fb[kept]
    return (a + t0 * (b - a), a + t1 * (b - a), fa + t0 * (fb - fa), fa + t1 * (fb - fa),
            np.nonzero(kept)[0])


# --- the clip stage of a draw ---------------------------------------------------------------

def clip(d, prims):
    """Homogeneous clipping of a draw's primitives: points outside are dropped, lines cut to
    their visible part, triangles that cross near, far, w = 0, the guard band or a user plane
    cut into fans (the rest are bounded by the rasterizer).  Returns Primitives (new vertices
    where clipping made some) in primitive order, or None when nothing is left."""
    verts = prims.verts
    if prims.kind == POINTS:
        index = prims.index[verts.codes[prims.index] == 0]
        return Primitives(POINTS, index, None, verts, polygon=prims.polygon) if len(index) else None
    if prims.kind == LINES:
        return _lines(d, prims)
    tris, provoking = prims.index, prims.provoking
    if len(tris) == 0:
        return None
    if not (verts.codes & NEEDS_CLIPPING).any():    # nothing crosses near, far or the guard band
        return Primitives(TRIANGLES, np.ascontiguousarray(tris), np.ascontiguousarray(provoking),
                          verts, polygon=prims.polygon)
    n = len(verts.pos_clip)
    kf = verts.vary.shape[1]
    parts = [np.broadcast_to(verts.vary, (n, kf))]
    if verts.vary_back is not None:                 # the back colours ride along
        parts.append(verts.vary_back)
    nuser = 0 if verts.user is None else verts.user.shape[1]
    if nuser:                                       # and the clip distances, as attributes
        parts.append(verts.user)
    attrs = parts[0] if len(parts) == 1 else np.hstack(parts)
    pos, attrs, tris, parent = triangles(verts.pos_clip, attrs, tris, verts.codes, nuser)
    if len(tris) == 0:
        return None
    win, fixed = verts.win, verts.fixed
    if len(pos) != n:                               # some were clipped: restore the order
        order = np.argsort(parent, kind="stable")
        tris, parent = tris[order], parent[order]
        new = to_window(pos[n:], d.viewport, d.depth_range)
        win = np.vstack([win, new])
        fixed = np.vstack([fixed, snap_array(new[:, :2])])
    vary = attrs[:, :kf]
    vary_back = attrs[:, kf:2 * kf] if verts.vary_back is not None else None
    out = Vertices(pos, win, fixed, None, None, vary, vary_back, verts.vl)
    return Primitives(TRIANGLES, np.ascontiguousarray(tris),
                      np.ascontiguousarray(provoking[parent]), out, polygon=prims.polygon)


def _lines(d, prims):
    """Lines: each kept segment's visible part as a pair of new vertices; under flat shading
    both carry the provoking vertex's colour (taken before clipping)."""
    verts = prims.verts
    segs = prims.index
    if len(segs) == 0:
        return None
    attrs = np.broadcast_to(verts.vary, (len(verts.pos_clip), verts.vary.shape[1]))
    a, b, ca, cb, kept = lines(verts.pos_clip, attrs, segs, verts.user)
    if len(kept) == 0:
        return None
    if d.flat:
        ca, cb = ca.copy(), cb.copy()
        c = verts.vl[VARY.COLOR]
        ca[:, c:c + 4] = cb[:, c:c + 4] = attrs[prims.provoking[kept], c:c + 4]
    m = len(kept)
    pos = np.empty((2 * m, 4))
    pos[0::2], pos[1::2] = a, b
    vary = np.empty((2 * m, attrs.shape[1]))
    vary[0::2], vary[1::2] = ca, cb
    out = Vertices(pos, None, None, None, None, vary, None, verts.vl)
    index = np.arange(2 * m).reshape(-1, 2)
    return Primitives(LINES, index, index[:, 1], out, prims.resets[kept], polygon=prims.polygon)
