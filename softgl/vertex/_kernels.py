"""The vertex stage's kernel, the first fusion of the pipeline: 2.11 transform, 2.14.8 outcodes,
2.11.1 perspective divide, viewport transform and snapping, and 2.14.1 lighting of every vertex
of a draw in one pass (split across threads when the draw is big: softgl._parallel).

It computes exactly what the NumPy references compute (softgl.vertex.outcodes.outcodes,
softgl.vertex.viewport.to_window / snap_array, softgl.lighting.reference): the clip position
through one single-precision ModelViewProjection matrix, as Mesa does; window coordinates in
single precision; the lighting equation by the same arithmetic the per-fragment path uses
(softgl.lighting._spans.shade_span: softgl.lighting._equation.shade over many points).
"""
import math

import numpy as np

from .._jit import helper, kernel, noalias_kernel
from ..lighting import _spans as _lit_spans
from .outcodes import (GUARD_BAND, NON_FINITE, OUT_BOTTOM, OUT_FAR, OUT_GUARD_BAND, OUT_LEFT,
                       OUT_NEAR, OUT_RIGHT, OUT_TOP, OUT_W, W_MIN)
from .viewport import snap


# noalias: its outputs are arrays of their own (those not wanted one empty array, never written)
@noalias_kernel
def vertex_stage(pos, normal, color, seg, mvps, mvs, nmats, nscales, materials, normalize,
                 vp_scale, vp_trans, lit, two_side, lights, nlights, model,
                 out_clip, out_win, out_fixed, out_codes, out_front, out_back, out_eye,
                 out_normal, out_spec, part, parts):
    """pos (N, 4) object space; normal (N, 3) and color (N, 4), or one row each for every
    vertex.  The vertices come in S segments, each drawn with its own matrices and material
    (draws batched across matrix and glMaterial changes: softgl.pipeline.Pending): segment s
    holds the rows seg[s] .. seg[s + 1] - 1 and takes mvps[s] (4, 4) float32 clip_from_object,
    mvs[s] (4, 4) eye_from_object, nmats[s] (3, 3) the normal matrix (inverse transpose),
    nscales[s] the GL_RESCALE_NORMAL factor (0 for none) and materials[s] (2, MATERIAL.SIZE).
    normalize: GL_NORMALIZE; vp_scale / vp_trans (3,)
    float32 viewport transform.  Writes clip (N, 4), window x, y, z, 1/w (N, 4), their snapped
    x, y (N, 2), outcodes (N,)
    and, when ``lit``, the lit front (and back) colours, else the clamped colour; out_eye /
    out_normal (N, 3) receive eye-space position and normal when they have N rows.  Works on
    the vertices of ``part`` of ``parts`` equal slices (one per thread).  With N rows, out_spec
    receives GL_SEPARATE_SPECULAR_COLOR's secondary colours (front in columns 0:3, back in
    3:6), and the lit colours leave the specular out.

    The vertices are lit CHUNK at a time by softgl.lighting._spans.shade_span (``shade``'s
    arithmetic as loops the compiler vectorises), from their eye positions and normals, which
    the transform loop leaves in its scratch."""
    n = pos.shape[0]
    want_eye = out_eye.shape[0] == n
    per_vertex_color = color.shape[0] == n
    per_vertex_normal = normal.shape[0] == n
    nseg = mvps.shape[0]
    if seg.shape[0] < nseg + 1 or mvs.shape[0] < nseg or nmats.shape[0] < nseg or \
            nscales.shape[0] < nseg or materials.shape[0] < nseg:
        return
    if lit and (out_front.shape[0] < n or (two_side and out_back.shape[0] < n)):
        return
    separate = lit and out_spec.shape[0] == n
    m = CHUNK if lit else 1
    inp, mat, geo, hil, acc0, acc1 = _lit_spans.span_scratch(m)
    start, end = part * n // parts, (part + 1) * n // parts
    for s in range(nseg):
        lo, hi = max(seg[s], start), min(seg[s + 1], end)
        while lo < hi:
            top = min(lo + CHUNK, hi) if lit else hi
            _segment(pos, normal, color, mvps[s], mvs[s], nmats[s], nscales[s], normalize,
                     vp_scale, vp_trans, lit, out_clip, out_win, out_fixed, out_codes,
                     out_front, out_eye, out_normal, lo, top, want_eye, per_vertex_color,
                     per_vertex_normal, inp)
            if lit:
                for face in range(2 if two_side else 1):    # the front, then the back
                    _light(inp, mat, geo, hil, acc0, acc1, top - lo, face, lights, nlights,
                           materials[s], model, separate,
                           out_back if face == 1 else out_front, out_spec, lo)
            lo = top


# The vertices lit at a time (the lighting scratch stays in the first-level cache).
CHUNK = 64


@helper
def _light(inp, mat, geo, hil, acc0, acc1, m, face, lights, nlights, material, model,
           separate, out, out_spec, lo):
    """Light the m vertices of ``inp`` (rows lo .. lo + m - 1) for ``face`` (1: the back of
    two-sided lighting): out[lo + j] the colours (single precision, clamped to [0, 1], as
    ``shade`` writes them); with ``separate``, out_spec's columns of the face the specular
    sums."""
    f = 1.0 if face == 1 else 0.0
    for j in range(m):
        inp[_lit_spans.INP_FACE, j] = f
    which = _lit_spans.shade_span(inp, mat, geo, hil, acc0, acc1, m, lights, nlights,
                                  material, model, separate)
    acc = acc1 if which == 1 else acc0
    f32 = np.float32
    for j in range(m):
        i = lo + j
        for c in range(3):                           # colours are single precision in GL
            out[i, c] = np.float64(f32(min(max(acc[_lit_spans.ACC_R + c, j], 0.0), 1.0)))
        out[i, 3] = np.float64(f32(min(max(mat[_lit_spans.MAT_ALPHA, j], 0.0), 1.0)))
        if separate:
            for c in range(3):
                out_spec[i, 3 * face + c] = np.float64(
                    f32(min(max(acc[_lit_spans.ACC_SR + c, j], 0.0), 1.0)))


@helper
def _segment(pos, normal, color, mvp, mv, nmat, nscale, normalize, vp_scale, vp_trans, lit,
             out_clip, out_win, out_fixed, out_codes, out_front, out_eye, out_normal, lo, hi,
             want_eye, per_vertex_color, per_vertex_normal, inp):
    """The vertices lo .. hi - 1 of vertex_stage, all of one segment (inlined: one call per
    segment, not per vertex): transformed, and their colours clamped when unlit; when ``lit``
    (at most CHUNK of them) their eye positions, normals and colours are left in ``inp`` (the
    rows of softgl.lighting._spans) for _light."""
    f32 = np.float32
    for i in range(lo, hi):
        ci = i if per_vertex_color else 0
        ni = i if per_vertex_normal else 0
        # clip = MVP v in float32, summed left to right as Mesa's vertex program does
        x, y, z, w = f32(pos[i, 0]), f32(pos[i, 1]), f32(pos[i, 2]), f32(pos[i, 3])
        finite = True
        code = 0
        for r in range(4):
            c = x * mvp[r, 0] + y * mvp[r, 1]
            c = c + z * mvp[r, 2]
            c = c + w * mvp[r, 3]
            out_clip[i, r] = c
            if not math.isfinite(c):
                finite = False
        cx, cy, cz, cw = out_clip[i, 0], out_clip[i, 1], out_clip[i, 2], out_clip[i, 3]
        if not finite:
            code = NON_FINITE
        else:
            if cw + cx < 0:
                code |= OUT_LEFT
            if cw - cx < 0:
                code |= OUT_RIGHT
            if cw + cy < 0:
                code |= OUT_BOTTOM
            if cw - cy < 0:
                code |= OUT_TOP
            if cw + cz < 0:
                code |= OUT_NEAR
            if cw - cz < 0:
                code |= OUT_FAR
            if cw - W_MIN < 0:
                code |= OUT_W
            if abs(cx) > GUARD_BAND * cw or abs(cy) > GUARD_BAND * cw:
                code |= OUT_GUARD_BAND
        out_codes[i] = code
        # window coordinates, float32 (ndc * scale + translate)
        fcw = f32(cw)
        oow = f32(1.0) / fcw if fcw != 0 else f32(np.inf)
        out_win[i, 0] = f32(f32(cx) * oow) * vp_scale[0] + vp_trans[0]
        out_win[i, 1] = f32(f32(cy) * oow) * vp_scale[1] + vp_trans[1]
        out_win[i, 2] = f32(f32(cz) * oow) * vp_scale[2] + vp_trans[2]
        out_win[i, 3] = oow
        out_fixed[i, 0] = snap(out_win[i, 0])
        out_fixed[i, 1] = snap(out_win[i, 1])
        if not lit and not want_eye:
            for c in range(4):
                out_front[i, c] = min(max(np.float64(f32(color[ci, c])), 0.0), 1.0)
            continue
        ex = mv[0, 0] * pos[i, 0] + mv[0, 1] * pos[i, 1] + mv[0, 2] * pos[i, 2] + mv[0, 3] * pos[i, 3]
        ey = mv[1, 0] * pos[i, 0] + mv[1, 1] * pos[i, 1] + mv[1, 2] * pos[i, 2] + mv[1, 3] * pos[i, 3]
        ez = mv[2, 0] * pos[i, 0] + mv[2, 1] * pos[i, 1] + mv[2, 2] * pos[i, 2] + mv[2, 3] * pos[i, 3]
        nx = nmat[0, 0] * normal[ni, 0] + nmat[0, 1] * normal[ni, 1] + nmat[0, 2] * normal[ni, 2]
        ny = nmat[1, 0] * normal[ni, 0] + nmat[1, 1] * normal[ni, 1] + nmat[1, 2] * normal[ni, 2]
        nz = nmat[2, 0] * normal[ni, 0] + nmat[2, 1] * normal[ni, 1] + nmat[2, 2] * normal[ni, 2]
        if normalize:
            length = math.sqrt(nx * nx + ny * ny + nz * nz)
            if length > 0.0:
                nx, ny, nz = nx / length, ny / length, nz / length
        elif nscale != 0.0:
            nx, ny, nz = nx * nscale, ny * nscale, nz * nscale
        if want_eye:
            out_eye[i, 0], out_eye[i, 1], out_eye[i, 2] = ex, ey, ez
            out_normal[i, 0], out_normal[i, 1], out_normal[i, 2] = nx, ny, nz
        if not lit:
            for c in range(4):
                out_front[i, c] = min(max(np.float64(f32(color[ci, c])), 0.0), 1.0)
            continue
        j = i - lo
        inp[_lit_spans.INP_EX, j] = ex
        inp[_lit_spans.INP_EY, j] = ey
        inp[_lit_spans.INP_EZ, j] = ez
        inp[_lit_spans.INP_NX, j] = nx
        inp[_lit_spans.INP_NY, j] = ny
        inp[_lit_spans.INP_NZ, j] = nz
        for c in range(4):
            inp[_lit_spans.INP_R + c, j] = color[ci, c]
