"""Vertex transform (2.11): object -> eye -> clip, NumPy over all vertices of a draw."""

import numpy as np

from .._jit import kernel
from ..geometry.matrices import apply


def to_eye(eye_from_object, pos_obj):
    """(N, 4) object positions -> (N, 4) eye positions."""
    return apply(eye_from_object, pos_obj)


def normal_matrix(eye_from_object, normalize, rescale):
    """softgl.geometry.matrices.normal_matrix, the same values (normal_matrices of the one
    matrix: every entry the same IEEE double operations in the same order as
    geometry.matrices.inverse, then divided by the determinant; a draw whose matrix changed
    needs it at once).  -> (normal matrix (3, 3), the GL_RESCALE_NORMAL factor or 0)."""
    nm = normal_matrices(np.asarray(eye_from_object, dtype=np.float64)[None])[0]
    scale = 0.0
    if rescale and not normalize:
        row = np.linalg.norm(np.ascontiguousarray(nm[:, 2]))     # (the inverse's third row)
        scale = 1.0 / row if row > 0 else 0.0
    return nm, scale


def clip_from_object_f32(clip_from_eye, eye_from_object):
    """The ModelViewProjection matrix in float32, each element summed left to right as Mesa
    does (((a0 b0 + a1 b1) + a2 b2) + a3 b3), the factors and every step rounded to float32."""
    mvp = np.empty((1, 4, 4), np.float32)
    _mvp_f32(np.ascontiguousarray(clip_from_eye, np.float64).reshape(1, 4, 4),
             np.ascontiguousarray(eye_from_object, np.float64).reshape(1, 4, 4), mvp)
    return mvp[0]


def clip_from_object_f32_many(clip_from_eye, eye_from_object):
    """clip_from_object_f32 of S pairs at once: (S, 4, 4) float64 each -> (S, 4, 4) float32,
    every element the same float32 operations in the same order (the segments of a batch:
    one kernel call for all their matrices)."""
    p = np.ascontiguousarray(clip_from_eye, np.float64)
    mv = np.ascontiguousarray(eye_from_object, np.float64)
    out = np.empty((len(mv), 4, 4), np.float32)
    _mvp_f32(p, mv, out)
    return out


@kernel
def _mvp_f32(p, mv, out):
    """out[s] = p[s] @ mv[s] in float32 (a kernel: a dozen NumPy calls on 4x4 arrays cost
    more), for every s of the three (S, 4, 4) arrays."""
    n = min(p.shape[0], mv.shape[0], out.shape[0])
    if p.shape[1] < 4 or p.shape[2] < 4 or mv.shape[1] < 4 or mv.shape[2] < 4 or \
            out.shape[1] < 4 or out.shape[2] < 4:
        n = 0
    for i in range(n):
        for r in range(4):
            for c in range(4):
                s = np.float32(0.0)                 # (0 + t0: a -0 first product sums to +0)
                for k in range(4):
                    s = s + np.float32(p[i, r, k]) * np.float32(mv[i, k, c])
                out[i, r, c] = s


def normal_matrices(eye_from_object):
    """The normal matrices (S, 3, 3) of the modelview matrices (S, 4, 4) (without
    GL_RESCALE_NORMAL), each exactly normal_matrix's: the transposed upper 3x3 of the inverse
    from the same 2x2 sub-determinants, the same IEEE double operations in the same order (a
    kernel: the same work as some seventy NumPy calls on arrays of S); the identity for a
    singular or non-finite matrix, as there."""
    mv = np.ascontiguousarray(eye_from_object, np.float64)
    out = np.empty((len(mv), 3, 3))
    _normal_matrices(mv, out)
    return out


@kernel
def _normal_matrices(mv, out):
    n = min(mv.shape[0], out.shape[0])
    if mv.shape[1] < 4 or mv.shape[2] < 4 or out.shape[1] < 3 or out.shape[2] < 3:
        n = 0
    for i in range(n):
        m00, m01, m02, m03 = mv[i, 0, 0], mv[i, 0, 1], mv[i, 0, 2], mv[i, 0, 3]
        m10, m11, m12, m13 = mv[i, 1, 0], mv[i, 1, 1], mv[i, 1, 2], mv[i, 1, 3]
        m20, m21, m22, m23 = mv[i, 2, 0], mv[i, 2, 1], mv[i, 2, 2], mv[i, 2, 3]
        m30, m31, m32, m33 = mv[i, 3, 0], mv[i, 3, 1], mv[i, 3, 2], mv[i, 3, 3]
        s0 = m00 * m11 - m10 * m01
        s1 = m00 * m12 - m10 * m02
        s2 = m00 * m13 - m10 * m03
        s3 = m01 * m12 - m11 * m02
        s4 = m01 * m13 - m11 * m03
        s5 = m02 * m13 - m12 * m03
        c5 = m22 * m33 - m32 * m23
        c4 = m21 * m33 - m31 * m23
        c3 = m21 * m32 - m31 * m22
        c2 = m20 * m33 - m30 * m23
        c1 = m20 * m32 - m30 * m22
        c0 = m20 * m31 - m30 * m21
        det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0
        if det == 0 or not np.isfinite(det):
            for r in range(3):
                for c in range(3):
                    out[i, r, c] = 1.0 if r == c else 0.0
            continue
        # out[i, c, r] = inverse[r, c] (the transpose)
        out[i, 0, 0] = (m11 * c5 - m12 * c4 + m13 * c3) / det
        out[i, 1, 0] = (-m01 * c5 + m02 * c4 - m03 * c3) / det
        out[i, 2, 0] = (m31 * s5 - m32 * s4 + m33 * s3) / det
        out[i, 0, 1] = (-m10 * c5 + m12 * c2 - m13 * c1) / det
        out[i, 1, 1] = (m00 * c5 - m02 * c2 + m03 * c1) / det
        out[i, 2, 1] = (-m30 * s5 + m32 * s2 - m33 * s1) / det
        out[i, 0, 2] = (m10 * c4 - m11 * c2 + m13 * c0) / det
        out[i, 1, 2] = (-m00 * c4 + m01 * c2 - m03 * c0) / det
        out[i, 2, 2] = (m30 * s4 - m31 * s2 + m33 * s0) / det
