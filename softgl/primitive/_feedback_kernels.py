"""Numba kernel: the clipping of Mesa's draw module (draw_pipe_clip.c ``do_clip_tri``) in single
precision, for GL_SELECT and GL_FEEDBACK, where primitives are clipped against the whole view
volume (no guard band) and their clipped vertices are what is recorded.

Planes in the draw module's order: 0 w - x, 1 w + x, 2 w - y, 3 w + y, 4 w + z, 5 w - z, then
the user clip planes (their distances ride along as attributes).  An edge crossing a plane gets
a new vertex interpolated from whichever end is nearer the plane; the clipped polygon is emitted
as the fan (p[i-1], p[i], p[0]) for i >= 2, as Mesa emits it with the last vertex provoking;
a triangle no plane cuts is emitted as it came.
"""
import numpy as np

from .._jit import kernel

MAX_CLIPPED = 2 * (6 + 8) + 1          # MAX_CLIPPED_VERTICES of draw_pipe_clip.c
f32 = np.float32


@kernel
def outcode(x, y, z, w, user, nuser):
    """The draw module's clip mask of one vertex (float32 coordinates)."""
    m = 0
    if -x + w < 0:
        m |= 1
    if x + w < 0:
        m |= 2
    if -y + w < 0:
        m |= 4
    if y + w < 0:
        m |= 8
    if z + w < 0:
        m |= 16
    if -z + w < 0:
        m |= 32
    for p in range(nuser):
        if user[p] < 0:
            m |= 64 << p
    return m


@kernel
def _distance(v, plane, k, nuser):
    """Signed distance of vertex row ``v`` (x, y, z, w, attrs..., user...) to ``plane``."""
    if plane == 0:
        return -v[0] + v[3]
    if plane == 1:
        return v[0] + v[3]
    if plane == 2:
        return -v[1] + v[3]
    if plane == 3:
        return v[1] + v[3]
    if plane == 4:
        return v[2] + v[3]
    if plane == 5:
        return -v[2] + v[3]
    return v[4 + k + plane - 6]


@kernel
def clip_triangles(clip, attrs, user, tris, out_v, out_tris, out_parent):
    """Clip triangles ``tris`` (T, 3) of vertices ``clip`` (N, 4) float32 with ``attrs`` (N, K)
    float32 and user clip distances ``user`` (N, P) float32.

    Writes the vertices of the emitted triangles into ``out_v`` (rows x, y, z, w, attrs..., in
    clip space), their indices into ``out_tris`` and each one's input triangle into
    ``out_parent``.  Capacity: T * MAX_CLIPPED rows, T * (MAX_CLIPPED - 2) triangles.  Returns
    (rows written, triangles written)."""
    k = attrs.shape[1]
    nuser = user.shape[1]
    width = 4 + k + nuser
    store = np.empty((MAX_CLIPPED * 2 + 4, width), np.float32)
    a = np.empty(MAX_CLIPPED + 1, np.int64)
    b = np.empty(MAX_CLIPPED + 1, np.int64)
    nv = 0
    nt = 0
    for t in range(tris.shape[0]):
        mask_or = 0
        mask_and = -1
        for j in range(3):
            v = tris[t, j]
            for c in range(4):
                store[j, c] = clip[v, c]
            for c in range(k):
                store[j, 4 + c] = attrs[v, c]
            for c in range(nuser):
                store[j, 4 + k + c] = user[v, c]
            m = outcode(store[j, 0], store[j, 1], store[j, 2], store[j, 3], user[v], nuser)
            mask_or |= m
            mask_and &= m
        if mask_and != 0:
            continue                                   # all outside one plane
        used = 3
        inlist, outlist = a, b
        inlist[0], inlist[1], inlist[2] = 0, 1, 2
        n = 3
        clipmask = mask_or
        dropped = False
        while clipmask != 0 and n >= 3:
            plane = 0
            while not (clipmask >> plane) & 1:
                plane += 1
            clipmask &= ~(1 << plane)
            prev = inlist[0]
            dp_prev = _distance(store[prev], plane, k, nuser)
            if not np.isfinite(dp_prev):
                dropped = True
                break
            inlist[n] = inlist[0]
            outcount = 0
            for i in range(1, n + 1):
                vert = inlist[i]
                dp = _distance(store[vert], plane, k, nuser)
                if not np.isfinite(dp):
                    dropped = True
                    break
                if dp_prev >= f32(0):
                    outlist[outcount] = prev
                    outcount += 1
                if (dp_prev >= f32(0)) != (dp >= f32(0)):
                    denom = f32(dp - dp_prev)
                    if dp < f32(0):                    # going out
                        if -dp < dp_prev:
                            s, frm, to = f32(dp / denom), vert, prev
                        else:
                            s, frm, to = f32(-dp_prev / denom), prev, vert
                    else:                              # coming back in
                        if -dp_prev < dp:
                            s, frm, to = f32(-dp_prev / denom), prev, vert
                        else:
                            s, frm, to = f32(dp / denom), vert, prev
                    new = used
                    used += 1
                    for c in range(width):
                        store[new, c] = store[frm, c] + s * (store[to, c] - store[frm, c])
                    outlist[outcount] = new
                    outcount += 1
                prev = vert
                dp_prev = dp
            if dropped:
                break
            inlist, outlist = outlist, inlist
            n = outcount
        if dropped or n < 3:
            continue
        for j in range(n):
            for c in range(width):
                out_v[nv + j, c] = store[inlist[j], c]
        if mask_or == 0:                               # not clipped: as it came
            out_tris[nt, 0], out_tris[nt, 1], out_tris[nt, 2] = nv, nv + 1, nv + 2
            out_parent[nt] = t
            nt += 1
        else:
            for i in range(2, n):
                out_tris[nt, 0] = nv + i - 1
                out_tris[nt, 1] = nv + i
                out_tris[nt, 2] = nv
                out_parent[nt] = t
                nt += 1
        nv += n
    return nv, nt
