"""Vertex transform (2.11): object -> eye -> clip, NumPy over all vertices of a draw."""
import numpy as np


def apply(m, v):
    """Rows of ``v`` (N, k) times the (r, k) matrix ``m``: (N, r) = v @ m.T.

    Written as k broadcast multiply-adds rather than a BLAS matmul: for k <= 4 it is as fast,
    and it leaves BLAS's worker threads asleep, which would otherwise spin on the same cores as
    the rasterizer's threads right after."""
    out = v[:, 0:1] * m[:, 0]
    for j in range(1, m.shape[1]):
        out += v[:, j:j + 1] * m[:, j]
    return out


def to_eye(eye_from_object, pos_obj):
    """(N, 4) object positions -> (N, 4) eye positions."""
    return apply(eye_from_object, pos_obj)


def clip_from_object_f32(clip_from_eye, eye_from_object):
    """The ModelViewProjection matrix in float32, each element summed left to right as Mesa
    does (((a0 b0 + a1 b1) + a2 b2) + a3 b3)."""
    f32 = np.float32
    p, mv = clip_from_eye.astype(f32), eye_from_object.astype(f32)
    mvp = np.zeros((4, 4), f32)
    for k in range(4):
        mvp += p[:, k:k + 1] * mv[k:k + 1, :]
    return mvp


def to_clip_direct(clip_from_eye, eye_from_object, pos_obj):
    """Object -> clip through the combined matrix, in float32 as Mesa does (its vertex stage
    multiplies by one ModelViewProjection matrix in single precision).  Matching its rounding
    matters for geometry that lands exactly on pixel boundaries, e.g. 2D scenes under
    gluOrtho2D(0, w, 0, h) with integer coordinates."""
    f32 = np.float32
    mvp = clip_from_object_f32(clip_from_eye, eye_from_object)
    v = pos_obj.astype(f32)
    clip = v[:, 0:1] * mvp[:, 0] + v[:, 1:2] * mvp[:, 1]
    clip = clip + v[:, 2:3] * mvp[:, 2]
    clip = clip + v[:, 3:4] * mvp[:, 3]
    return clip
