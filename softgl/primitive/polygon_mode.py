"""glPolygonMode GL_LINE / GL_POINT (3.6.4) as an assembly step, as Mesa's draw module does it:
each triangle of the primitive's split decides its facing and culling, then becomes, in the mode
of its face, itself (GL_FILL), its edges that are edges of the primitive (not the split's
diagonals) as lines, or the vertices that start them as points.  Two-sided lighting picks the
colours by facing, flat shading the provoking vertex's."""
import numpy as np

from .. import constants as C
from ..state.layout import CULL_BACK, CULL_BOTH, CULL_FRONT, VARY
from .primitives import LINES, POINTS, TRIANGLES, Primitives


def split(d, tris, provoking, flags, verts, starts=None, ordered=False):
    """Triangles ``tris`` (T, 3) with their provoking vertices and edge flags (T, 3) -> the
    primitives they become: a list of Primitives, front faces' first (``ordered``, for
    GL_FEEDBACK: in triangle order, one list entry per run of triangles of one facing, as
    Mesa's stages pass each triangle on).  ``starts`` (T,): the triangles at which the line
    stipple restarts (default: each).  Each triangle's edges come as Mesa's unfilled stage
    emits them: v2 -> v0, v0 -> v1, v1 -> v2."""
    if len(tris) == 0:
        return []
    x, y = verts.win[tris, 0], verts.win[tris, 1]                   # (T, 3)
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    front = (area > 0) == d.front_ccw
    keep = area != 0
    if d.cull:
        keep &= ~((d.cull == CULL_BOTH) | ((d.cull == CULL_FRONT) & front) |
                  ((d.cull == CULL_BACK) & ~front))
    out = []
    if ordered:                                    # runs of one facing among the kept ones
        k = np.flatnonzero(keep)
        cut = np.flatnonzero(np.diff(front[k].astype(np.int8))) + 1
        runs = [(bool(front[r[0]]), r) for r in np.split(k, cut) if len(r)]
    else:
        runs = [(face, np.flatnonzero(keep & (front == face))) for face in (True, False)]
    for face, rows in runs:
        face_mode = d.polygon_mode[0 if face else 1]
        sel = np.zeros(len(tris), bool)
        sel[rows] = True
        if not sel.any():
            continue
        if face_mode == C.GL_FILL:                 # this face filled, the other one not
            out.append(Primitives(TRIANGLES, tris[sel], provoking[sel], verts))
            continue
        vary = verts.vary if face or verts.vary_back is None else verts.vary_back
        t, f = tris[sel], flags[sel]
        if face_mode == C.GL_POINT:
            v = t[f]                                                # the flagged edges' starts
            out.append(Primitives(POINTS, np.arange(len(v)), None, verts.take(v, vary[v]),
                                  polygon=False))
            continue
        f = np.roll(f, 1, axis=1)                                   # edges 2, 0, 1
        ends = np.roll(np.stack([t, np.roll(t, -1, axis=1)], axis=2), 1, axis=1)[f]
        v = ends.reshape(-1)
        edge_vary = vary[v].copy()
        c = verts.vl[VARY.COLOR]
        if d.flat:                                                  # the triangle's provoking
            prov = np.repeat(provoking[sel], f.sum(axis=1))
            edge_vary[:, c:c + 4] = np.repeat(vary[prov, c:c + 4], 2, axis=0)
        segs = np.arange(len(v)).reshape(-1, 2)
        # the stipple counter restarts at the first edge drawn at or after a starting triangle
        first = np.concatenate([[0], np.cumsum(f.sum(axis=1))[:-1]])
        restart = first[np.ones(len(t), bool) if starts is None else starts[sel]]
        resets = np.zeros(len(segs), bool)
        resets[restart[restart < len(segs)]] = True
        resets[0] |= not (ordered and out)     # each list's first line (in order: the draw's)
        out.append(Primitives(LINES, segs, segs[:, 1], verts.take(v, edge_vary), resets,
                              polygon=False))
    return out
