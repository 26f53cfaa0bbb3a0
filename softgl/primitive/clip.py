"""Homogeneous clipping (2.14.8) of points, lines and triangles; every attribute follows.

The vertex kernel computes the outcodes of a draw (``outcodes`` is the same in NumPy, for
points, lines and the tests); only triangles that cross the near or far plane, w = 0 or the
guard band go to the Numba clipping kernel, the rest being bounded by the rasterizer.
Primitives with a non-finite coordinate are dropped.
"""
import numpy as np

from ._clip_kernels import (GUARD_BAND, MAX_POLY, NEEDS_CLIPPING, OUTSIDE_BITS, USER_SHIFT,  # noqa: F401
                            W_MIN, clip_triangles)


def outcodes(clip):
    """(N, 4) -> (N,) bit mask of the planes each vertex is outside of (bit 7: non-finite;
    bit 8: outside the guard band).  The vertex kernel computes the same codes."""
    x, y, z, w = clip.T
    with np.errstate(invalid="ignore"):
        planes = np.stack([w + x, w - x, w + y, w - y, w + z, w - z, w - W_MIN])
        codes = ((planes < 0) << np.arange(7)[:, None]).sum(axis=0)
        guard = (np.abs(x) > GUARD_BAND * w) | (np.abs(y) > GUARD_BAND * w)
    codes = codes | (guard << 8)
    codes[~np.isfinite(clip).all(axis=1)] = 1 << 7
    return codes.astype(np.int64)


def user_codes(distances):
    """(N, P) signed distances to the enabled user clip planes -> their outcode bits (9-14)."""
    bits = (distances < 0) | ~np.isfinite(distances)
    return (bits.astype(np.int64) << (USER_SHIFT + np.arange(distances.shape[1]))).sum(axis=1)


def triangles(clip, attrs, tris, codes=None, nuser=0):
    """Clip triangles (``codes``: the vertices' outcodes, if already known, with the user-plane
    bits when the last ``nuser`` columns of attrs are user clip distances).  Returns (clip,
    attrs, tris, parent): new vertex arrays with all survivors indexed by ``tris``; ``parent``
    gives, per output triangle, its row in the input ``tris``."""
    if codes is None:
        codes = outcodes(clip)
    c = codes[tris]                                    # (T, 3)
    any_code = c[:, 0] | c[:, 1] | c[:, 2]
    inside = (any_code & NEEDS_CLIPPING) == 0          # the rasterizer bounds the rest
    outside = ((c[:, 0] & c[:, 1] & c[:, 2] & OUTSIDE_BITS) != 0) | ((any_code & (1 << 7)) != 0)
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
