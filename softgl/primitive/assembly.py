"""Primitive assembly (2.6.1): the ten glBegin modes -> index arrays, with provoking vertices.

Every function is vectorised over the primitives of a draw.  Quads, quad strips and polygons are
split into triangles the way Mesa's draw module decomposes them, so that smooth shading across the
split diagonal matches; each triangle keeps the provoking vertex of the primitive it came from.
"""
import numpy as np

from .. import constants as C
from ..vertex.outcodes import NEEDS_CLIPPING, OUTSIDE_BITS
from . import polygon_mode
from .primitives import LINES, POINTS, TRIANGLES, Primitives

POINT_MODES = (C.GL_POINTS,)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
TRIANGLE_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                  C.GL_QUAD_STRIP, C.GL_POLYGON)
ALL_MODES = POINT_MODES + LINE_MODES + TRIANGLE_MODES


def lines(mode, n):
    """-> (L, 2) vertex indices and (L,) provoking vertex of each line."""
    if n < 2:
        return np.zeros((0, 2), np.int64), np.zeros(0, np.int64)
    if mode == C.GL_LINES:
        a = np.arange(0, n - 1, 2)
        seg = np.stack([a, a + 1], axis=1)
    else:
        a = np.arange(n - 1)
        seg = np.stack([a, a + 1], axis=1)
        if mode == C.GL_LINE_LOOP:
            seg = np.vstack([seg, [[n - 1, 0]]])
    return seg, seg[:, 1].copy()        # provoking: the second vertex of each segment


def triangles(mode, n, any_clipped=False):
    """-> (T, 3) vertex indices, (T,) provoking vertex of each triangle.

    ``any_clipped``: some vertex of the draw lies outside the view volume.  Mesa then sends the
    whole draw through its clipping pipeline, which splits quads along the other diagonal."""
    empty = (np.zeros((0, 3), np.int64), np.zeros(0, np.int64))
    if n < 3:
        return empty
    if mode == C.GL_TRIANGLES:
        t = np.arange(n // 3 * 3).reshape(-1, 3)
        return t, t[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        i = np.arange(n - 2)
        odd = (i & 1).astype(bool)
        t = np.stack([i, i + 1, i + 2], axis=1)
        t[odd, 0], t[odd, 1] = i[odd] + 1, i[odd]        # keep every triangle's winding
        return t, i + 2
    if mode == C.GL_TRIANGLE_FAN:
        i = np.arange(1, n - 1)
        t = np.stack([np.zeros_like(i), i, i + 1], axis=1)
        return t, i + 1
    if mode == C.GL_QUADS:
        q = np.arange(n // 4) * 4
        if q.size == 0:
            return empty
        t = np.empty((2 * q.size, 3), np.int64)
        if any_clipped:      # Mesa's clipping pipeline: (v0, v1, v3), (v1, v2, v3)
            t[0::2] = np.stack([q, q + 1, q + 3], axis=1)
            t[1::2] = np.stack([q + 1, q + 2, q + 3], axis=1)
        else:                # Mesa's direct path: (v0, v1, v2), (v0, v2, v3)
            t[0::2] = np.stack([q, q + 1, q + 2], axis=1)
            t[1::2] = np.stack([q, q + 2, q + 3], axis=1)
        return t, np.repeat(q + 3, 2)
    if mode == C.GL_QUAD_STRIP:
        q = np.arange((n - 2) // 2) * 2
        if q.size == 0:
            return empty
        # Quad k is v2k, v2k+1, v2k+3, v2k+2; Mesa: (v2k, v2k+1, v2k+3), (v2k, v2k+3, v2k+2);
        # its clipping pipeline (v2k+2, v2k, v2k+3), (v2k, v2k+1, v2k+3): the same diagonal
        t = np.empty((2 * q.size, 3), np.int64)
        if any_clipped:
            t[0::2] = np.stack([q + 2, q, q + 3], axis=1)
            t[1::2] = np.stack([q, q + 1, q + 3], axis=1)
        else:
            t[0::2] = np.stack([q, q + 1, q + 3], axis=1)
            t[1::2] = np.stack([q, q + 3, q + 2], axis=1)
        return t, np.repeat(q + 3, 2)
    if mode == C.GL_POLYGON:
        # A convex polygon as a fan; its provoking vertex is the *first* one.
        i = np.arange(1, n - 1)
        t = np.stack([i, i + 1, np.zeros_like(i)], axis=1)
        return t, np.zeros_like(i)
    raise ValueError(mode)


def edge_flags(mode, n, any_clipped=False):
    """(T, 3) booleans aligned with ``triangles(mode, n, any_clipped)``: whether each
    triangle's edges v0->v1, v1->v2, v2->v0 are edges of the primitive (for glPolygonMode
    GL_LINE / GL_POINT) rather than diagonals the split added."""
    tris, _ = triangles(mode, n, any_clipped)
    flags = np.ones(tris.shape, bool)
    if mode == C.GL_QUADS or mode == C.GL_QUAD_STRIP:
        if any_clipped:         # (v0, v1, v3), (v1, v2, v3); strips (v2, v0, v3), (v0, v1, v3)
            flags[0::2, 1] = False
            flags[1::2, 2] = False
        elif mode == C.GL_QUADS:                         # (v0, v1, v2), (v0, v2, v3)
            flags[0::2, 2] = False
            flags[1::2, 0] = False
        else:                                            # strips: (v0, v1, v3), (v0, v3, v2)
            flags[0::2, 2] = False
            flags[1::2, 0] = False
    elif mode == C.GL_POLYGON and len(tris):
        # the fan (i, i + 1, 0): only the polygon's own edges
        i = tris[:, 0]
        flags[:, 1] = tris[:, 1] == n - 1                # v_{i+1} -> v0 closes the polygon
        flags[:, 2] = i == 1                             # v0 -> v1 opens it
    return flags


# --- assembly of a draw ---------------------------------------------------------------------

# The index arrays of small primitives depend only on (mode, count, split): made once, kept
# (nothing downstream writes into them).  Bounded: cleared when full.
_CACHE_VERTICES = 1 << 14
_CACHE_ENTRIES = 512
_cache = {}


def _remember(key, value):
    if len(_cache) >= _CACHE_ENTRIES:
        _cache.clear()
    _cache[key] = value
    return value


# the modes whose triangles depend on whether the draw goes through Mesa's clipping pipeline
_SPLIT_BY_CLIPPING = (C.GL_QUADS, C.GL_QUAD_STRIP)


def _triangles(mode, n, any_clipped):
    """triangles(), kept for small n."""
    if n > _CACHE_VERTICES:
        return triangles(mode, n, any_clipped)
    key = (mode, n, any_clipped and mode in _SPLIT_BY_CLIPPING)
    hit = _cache.get(key)
    return hit if hit is not None else _remember(key, triangles(mode, n, any_clipped))


def assemble(d, batch, verts, recording=False):
    """The primitives of ``batch`` over ``verts``: its mode's triangles, lines or points, with
    glDrawElements' indices resolved here, once; a polygon mode other than GL_FILL turns
    triangles into edges or points (softgl.primitive.polygon_mode).  Returns a list, in
    primitive order.

    Quads are split as Mesa's draw pipeline splits them when the draw goes through it: when
    a vertex needs clipping, when a polygon mode is not GL_FILL (its unfilled stage) and when
    ``recording`` (GL_SELECT / GL_FEEDBACK).

    A batch of several primitives (batch.prims, softgl.pipeline.Pending) is assembled as each
    would be on its own - the split decided per primitive, strips and loops closed per
    primitive - and its primitives of one kind drawn together, except where they must not
    mix: under glPolygonMode other than GL_FILL, and for stippled lines (whose pattern
    restarts with each primitive), each primitive keeps its own."""
    if batch.prims is None:
        el = batch.elements
        n = len(verts.pos_clip) if el is None else len(el)
        return _primitive(d, batch.mode, el, 0, n, verts, recording)
    mode = batch.mode
    fill = d.polygon_mode == (C.GL_FILL, C.GL_FILL)
    if mode in TRIANGLE_MODES and fill:
        groups = getattr(batch, "groups", None)
        if groups is not None and 4 * len(groups) <= len(batch.prims):   # (GLU shapes)
            tris, provoking = _grouped_triangles(batch.groups, verts.codes, recording)
        else:
            tris, provoking = _triangle_batch(batch.prims, verts.codes, recording)
        return [Primitives(TRIANGLES, tris, provoking, verts)]
    if mode in POINT_MODES:
        return [Primitives(POINTS, np.arange(len(verts.pos_clip)), None, verts)]
    if mode in LINE_MODES and d.line_stipple is None:
        parts = [_primitive(d, m, None, start, count, verts, recording)[0]
                 for m, start, count in batch.prims]
        return [Primitives(LINES, np.concatenate([p.index for p in parts]),
                           np.concatenate([p.provoking for p in parts]), verts,
                           np.concatenate([p.resets for p in parts]))]
    out = []
    for m, start, count in batch.prims:
        out.extend(_primitive(d, m, None, start, count, verts, recording))
    return out


def _grouped_triangles(groups, codes, recording):
    """_triangle_batch of the joined batches ((first row, rows, prims from row 0), ...): each
    batch's triangles as it would have them alone (kept: a GLU shape's prims repeat), shifted
    to its rows - the same arrays as _triangle_batch of all the prims."""
    tris, provoking, ntris, starts = [], [], [], []
    inside = not recording and not codes.any()        # (the common case: none is split)
    shapes = {}                # id(prims) -> their triangles (groups keeps every prims alive)
    for start, count, prims in groups:
        if inside:             # (a GLU shape's batches share one prims: looked up once)
            hit = shapes.get(id(prims))
            if hit is None:
                hit = shapes[id(prims)] = _triangle_batch(prims, None, recording)
            t, p = hit
        else:
            t, p = _triangle_batch(prims, codes[start:start + count], recording)
        tris.append(t)
        provoking.append(p)
        ntris.append(len(p))
        starts.append(start)
    shift = np.repeat(np.array(starts, np.int64), ntris)
    return np.concatenate(tris) + shift[:, None], np.concatenate(provoking) + shift


def _triangle_batch(prims, codes, recording):
    """The triangles (T, 3) and provoking vertices of filled primitives ((mode, start, count),
    ...) over consecutive rows, each split as it would be alone (quads by whether a vertex of
    that primitive needs clipping); kept for batches of a few primitives.  A run of primitives
    with the same mode, count and split is one split shifted to each primitive's rows.
    ``codes`` None: no vertex needs clipping (and not ``recording``): none is split."""
    n = len(prims)
    if codes is None:
        key = (prims, None) if n <= 64 else None
        hit = _cache.get(key) if key is not None else None
        if hit is not None:
            return hit
        split = [False] * n
    else:
        split = [recording] * n
    if codes is not None and not recording and any(p[0] in _SPLIT_BY_CLIPPING for p in prims):
        outside = np.logical_or.reduceat(codes != 0, [p[1] for p in prims]).tolist() \
            if n > 1 else [bool(codes.any())]
        split = [p[0] in _SPLIT_BY_CLIPPING and o for p, o in zip(prims, outside)]
    if codes is not None:
        key = (prims, tuple(split)) if n <= 64 else None
        hit = _cache.get(key) if key is not None else None
        if hit is not None:
            return hit
    tris, provoking = [], []
    i = 0
    while i < n:
        mode, start, count = prims[i]
        j = i + 1
        while j < n and prims[j][0] == mode and prims[j][2] == count and split[j] == split[i]:
            j += 1
        t, p = _triangles(mode, count, split[i])
        if j - i == 1:
            tris.append(t + start)
            provoking.append(p + start)
        else:                                  # (the rows of a run are consecutive)
            shift = start + count * np.arange(j - i)
            tris.append((t[None] + shift[:, None, None]).reshape(-1, 3))
            provoking.append((p[None] + shift[:, None]).reshape(-1))
        i = j
    out = (np.concatenate(tris), np.concatenate(provoking))
    total = prims[-1][1] + prims[-1][2] - prims[0][1]
    return _remember(key, out) if key is not None and total <= _CACHE_VERTICES else out


def _primitive(d, mode, el, start, n, verts, recording):
    """One primitive of ``mode`` over rows start .. start + n of ``verts`` (or over the
    elements ``el``, start 0) -> a list of Primitives."""
    if mode in POINT_MODES:
        index = np.arange(start, start + n) if el is None else el
        return [Primitives(POINTS, index, None, verts)]
    if mode in LINE_MODES:
        segs, provoking = lines(mode, n)
        resets = np.ones(len(segs), bool) if mode == C.GL_LINES else np.arange(len(segs)) == 0
        if el is not None:
            segs, provoking = el[segs], el[provoking]
        elif start:
            segs, provoking = segs + start, provoking + start
        return [Primitives(LINES, segs, provoking, verts, resets)]
    codes = verts.codes
    if el is None and (start or n != len(codes)):          # one primitive of a batch
        codes = codes[start:start + n]
    any_clipped = recording or bool(codes.any()) or \
        d.polygon_mode != (C.GL_FILL, C.GL_FILL)
    if mode == C.GL_TRIANGLES and el is not None:            # the common indexed case
        tris = el[:n // 3 * 3].reshape(-1, 3)
        provoking = tris[:, 2]
    else:
        tris, provoking = _triangles(mode, n, any_clipped)
        if el is not None:
            tris, provoking = el[tris], el[provoking]
        elif start:
            tris, provoking = tris + start, provoking + start
    if d.polygon_mode != (C.GL_FILL, C.GL_FILL):
        # Mesa's decomposition restarts the line stipple at each triangle, but only at the
        # first triangle of a quad or a polygon; and at each triangle its clipper cuts
        starts = np.ones(len(tris), bool)
        if mode in (C.GL_QUADS, C.GL_QUAD_STRIP):
            starts[1::2] = False
        elif mode == C.GL_POLYGON:
            starts[1:] = False
        starts |= (verts.codes[tris] & (OUTSIDE_BITS if recording else NEEDS_CLIPPING)).any(1)
        return polygon_mode.split(d, tris, provoking, edge_flags(mode, n, any_clipped), verts,
                                  starts, ordered=recording)
    return [Primitives(TRIANGLES, tris, provoking, verts)]
