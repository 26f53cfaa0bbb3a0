"""GL_SELECT and GL_FEEDBACK (5.2, 5.3): where a draw's assembled primitives go instead of the
rasterizer.

As in Mesa (state_tracker/st_cb_feedback.c over the draw module), primitives are clipped
against the whole view volume and the user clip planes in single precision
(softgl.primitive._feedback_kernels), triangles are then culled by the facing of their
window-space determinant, and what survives is recorded:

- GL_SELECT: each surviving primitive's vertices' window depths widen the hit's [min, max]
  (softgl.state.select: the hit record is written when the name stack changes);
- GL_FEEDBACK: a GL_POLYGON_TOKEN per triangle (3 vertices), a GL_LINE_TOKEN per segment, a
  GL_POINT_TOKEN per point, each vertex as the buffer's type asks (window x, y, z, clip w;
  colour; texture coordinates).

Pixel rectangles record through ``record_rectangle``: in feedback a GL_DRAW_PIXEL_TOKEN,
GL_COPY_PIXEL_TOKEN or GL_BITMAP_TOKEN with the raster position as its vertex, in selection
nothing (Mesa's drawpix.c); a valid raster position itself is a selection hit (rastpos.c).

Window coordinates are Mesa's ``clip * (1 / w) * scale + translate`` in float32, unsnapped.
"""
import numpy as np

from .. import constants as C
from ..state.layout import CULL_BACK, CULL_BOTH, CULL_FRONT, VARY
from ..state.select import FEEDBACK_TYPES, recording
from ._feedback_kernels import MAX_CLIPPED, clip_triangles
from .primitives import LINES, POINTS, TRIANGLES

f32 = np.float32
_NO_USER = np.zeros((0, 0), f32)


def recorder(ctx):
    """The render-mode state when the context records instead of drawing, else None."""
    return recording(ctx.state)


def _window(d, clip):
    """(M, 4) float32 clip -> (M, 4) float32 window x, y, z and clip w, as Mesa's draw module."""
    with np.errstate(all="ignore"):
        oow = f32(1) / clip[:, 3]
        win = np.empty((len(clip), 4), f32)
        win[:, :3] = clip[:, :3] * oow[:, None] * d.vp_scale + d.vp_trans
        win[:, 3] = f32(1) / oow
    return win


def _inputs(prims):
    verts = prims.verts
    n = len(verts.pos_clip)
    clip = np.ascontiguousarray(verts.pos_clip, f32)
    c = verts.vl[VARY.COLOR]
    color = np.ascontiguousarray(np.broadcast_to(verts.vary, (n, verts.vary.shape[1]))
                                 [:, c:c + 4], f32)
    user = _NO_USER if verts.user is None else np.ascontiguousarray(verts.user, f32)
    if user.shape[0] != n:
        user = np.zeros((n, 0), f32)
    return clip, color, user


def _codes(clip, user):
    """The draw module's clip masks (bit p: outside plane p, user planes from bit 6)."""
    x, y, z, w = clip.T
    m = ((-x + w < 0) * 1 | (x + w < 0) * 2 | (-y + w < 0) * 4 | (y + w < 0) * 8 |
         (z + w < 0) * 16 | (-z + w < 0) * 32).astype(np.int64)
    for p in range(user.shape[1]):
        m |= (user[:, p] < 0).astype(np.int64) << (6 + p)
    m[~np.isfinite(clip).all(axis=1)] = -1         # never drawn
    return m


def _triangles(d, prims):
    """The triangles after clipping and culling: (V (M, 4) window, colours (M, 4), tris)."""
    clip, color, user = _inputs(prims)
    tris = np.ascontiguousarray(prims.index, np.int64)
    cap = len(tris) * MAX_CLIPPED
    out_v = np.empty((cap, 4 + 4 + user.shape[1]), f32)
    out_t = np.empty((len(tris) * (MAX_CLIPPED - 2), 3), np.int64)
    parent = np.empty(len(out_t), np.int64)
    nv, nt = clip_triangles(clip, color, user, tris, out_v, out_t, parent)
    v, t = out_v[:nv], out_t[:nt]
    win = _window(d, v[:, :4])
    if prims.polygon and d.cull:
        # Mesa's cull stage: the determinant of the (clipped) triangle in window space
        p0, p1, p2 = win[t[:, 0], :2], win[t[:, 1], :2], win[t[:, 2], :2]
        ex, ey = p0[:, 0] - p2[:, 0], p0[:, 1] - p2[:, 1]
        fx, fy = p1[:, 0] - p2[:, 0], p1[:, 1] - p2[:, 1]
        det = ex * fy - ey * fx
        front = (det > 0) == d.front_ccw
        culled = (det == 0) | ~np.isfinite(det) | (d.cull == CULL_BOTH) | \
            ((d.cull == CULL_FRONT) & front) | ((d.cull == CULL_BACK) & ~front)
        t = t[~culled]
    return win, v[:, 4:8], t


def _lines(d, prims):
    """Mesa's do_clip_line in float32: each segment's ends moved to where it enters and leaves
    the planes its ends' masks name.  -> (window (2S, 4), colours (2S, 4)) as pairs, and the
    kept segments' stipple resets (S,)."""
    clip, color, user = _inputs(prims)
    segs = prims.index
    codes = _codes(clip, user)
    c0, c1 = codes[segs[:, 0]], codes[segs[:, 1]]
    keep = ((c0 & c1) == 0) & (c0 >= 0) & (c1 >= 0)
    segs, c0, c1 = segs[keep], c0[keep], c1[keep]
    resets = np.ones(len(keep), bool) if prims.resets is None else np.asarray(prims.resets, bool)
    resets = _carry(resets, keep)
    a, b = clip[segs[:, 0]], clip[segs[:, 1]]
    ua, ub = user[segs[:, 0]], user[segs[:, 1]]
    mask = c0 | c1
    t0 = np.zeros(len(segs), f32)
    t1 = np.zeros(len(segs), f32)
    with np.errstate(all="ignore"):
        for p in range(6 + user.shape[1]):
            on = (mask >> p) & 1 == 1
            if not on.any():
                continue
            if p < 6:
                sign = f32(-1) if p % 2 == 0 else f32(1)
                axis = p // 2
                dp0 = sign * a[:, axis] + a[:, 3]
                dp1 = sign * b[:, axis] + b[:, 3]
            else:
                dp0, dp1 = ua[:, p - 6], ub[:, p - 6]
            out1 = on & (dp1 < 0)
            t1 = np.where(out1, np.maximum(t1, dp1 / (dp1 - dp0)), t1).astype(f32)
            out0 = on & (dp0 < 0)
            t0 = np.where(out0, np.maximum(t0, dp0 / (dp0 - dp1)), t0).astype(f32)
    keep = t0 + t1 < f32(1)
    a, b, t0, t1, c0, c1, segs = a[keep], b[keep], t0[keep], t1[keep], c0[keep], c1[keep], segs[keep]
    resets = _carry(resets, keep)
    ca, cb = color[segs[:, 0]], color[segs[:, 1]]
    # interp(v0 -> v1, t0) where v0 was outside, interp(v1 -> v0, t1) where v1 was
    na = np.where((c0 != 0)[:, None], a + t0[:, None] * (b - a), a)
    nb = np.where((c1 != 0)[:, None], b + t1[:, None] * (a - b), b)
    nca = np.where((c0 != 0)[:, None], ca + t0[:, None] * (cb - ca), ca)
    ncb = np.where((c1 != 0)[:, None], cb + t1[:, None] * (ca - cb), cb)
    pos = np.empty((2 * len(a), 4), f32)
    pos[0::2], pos[1::2] = na, nb
    col = np.empty((2 * len(a), 4), f32)
    col[0::2], col[1::2] = nca, ncb
    return _window(d, pos), col, resets


def _carry(resets, keep):
    """The stipple resets of the kept segments: a dropped segment's reset passes to the next
    kept one (Mesa's unfilled stage resets the counter for whatever line comes next)."""
    group = np.cumsum(keep) - keep                # kept segments before each segment
    out = np.zeros(int(keep.sum()) + 1, bool)
    np.logical_or.at(out, group, resets)
    return out[:-1]


def _points(d, prims):
    clip, color, user = _inputs(prims)
    idx = prims.index
    idx = idx[_codes(clip, user)[idx] == 0]
    return _window(d, clip[idx]), color[idx]


def _vertex_values(rm, st, win, col):
    """(M, k) float32 rows of the feedback buffer's vertex values for the buffer's type."""
    ncoord, with_color, with_tex = FEEDBACK_TYPES[rm.feedback_type]
    parts = [win[:, :ncoord]]
    if with_color:
        parts.append(col)
    if with_tex:
        tex = np.asarray(st.texture.units[0].texcoord, f32)
        parts.append(np.broadcast_to(tex, (len(win), 4)))
    return np.hstack(parts).astype(f32)


def record_rectangle(st, token):
    """glDrawPixels / glCopyPixels / glBitmap (``token``) while GL_SELECT or GL_FEEDBACK is on:
    nothing is drawn; feedback gets the token and the raster position (window x, y, z, clip w;
    its colour and texture coordinates).  Returns False when rendering (draw it)."""
    rm = recording(st)
    if rm is None:
        return False
    if rm.mode == C.GL_FEEDBACK:
        ncoord, with_color, with_tex = FEEDBACK_TYPES[rm.feedback_type]
        values = [token, *st.raster_pos[:ncoord]]
        if with_color:
            values += st.raster_color
        if with_tex:
            values += st.raster_texcoord
        rm.feedback(values)
    return True


def record_raster_pos(st):
    """A valid raster position in GL_SELECT: a hit at its window depth, as Mesa records it."""
    rm = recording(st)
    if rm is not None and rm.mode == C.GL_SELECT:
        rm.update_hit(st.raster_pos[2], st.raster_pos[2])


def record(ctx, d, prims):
    """Record a draw's assembled primitives (instead of clipping and rasterizing them)."""
    st = ctx.state
    rm = recording(st)
    if prims.kind == POINTS:
        win, col = _points(d, prims)
        groups, token, per = win, C.GL_POINT_TOKEN, 1
    elif prims.kind == LINES:
        win, col, resets = _lines(d, prims)
        groups, token, per = win, C.GL_LINE_TOKEN, 2
    else:
        win, col, tris = _triangles(d, prims)
        groups, token, per = tris, C.GL_POLYGON_TOKEN, 3
    if len(groups) == 0:
        return
    if rm.mode == C.GL_SELECT:
        z = win[:, 2] if prims.kind != TRIANGLES else win[groups.reshape(-1), 2]
        z = z[np.isfinite(z)]
        if len(z):
            rm.update_hit(float(z.min()), float(z.max()))
        return
    if prims.kind == TRIANGLES:
        win, col = win[groups.reshape(-1)], col[groups.reshape(-1)]
    rows = _vertex_values(rm, st, win, col)                   # (M, k): one row per vertex
    values = rows.reshape(-1, per * rows.shape[1])            # one row per primitive
    head = np.full((len(values), 2 if token == C.GL_POLYGON_TOKEN else 1), token, f32)
    if token == C.GL_POLYGON_TOKEN:
        head[:, 1] = 3
    elif token == C.GL_LINE_TOKEN and not prims.polygon:
        # the edges of glPolygonMode GL_LINE: Mesa's unfilled stage resets the stipple
        # counter at each polygon, which feedback reports as a GL_LINE_RESET_TOKEN
        head[resets, 0] = C.GL_LINE_RESET_TOKEN
    stream = np.hstack([head, values])
    rm.feedback(stream)
