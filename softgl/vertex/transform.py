"""Vertex transform (2.11): object -> eye -> clip, NumPy over all vertices of a draw."""
import numpy as np

from ..geometry.matrices import apply


def to_eye(eye_from_object, pos_obj):
    """(N, 4) object positions -> (N, 4) eye positions."""
    return apply(eye_from_object, pos_obj)


def clip_from_object_f32(clip_from_eye, eye_from_object):
    """The ModelViewProjection matrix in float32, each element summed left to right as Mesa
    does (((a0 b0 + a1 b1) + a2 b2) + a3 b3)."""
    f32 = np.float32
    p, mv = clip_from_eye.astype(f32), eye_from_object.astype(f32)
    terms = p[:, :, None] * mv[None, :, :]          # terms[r, k, c] = p[r, k] mv[k, c], rounded
    mvp = terms[:, 0] + f32(0.0)                    # (0 + t0: a -0 product sums to +0)
    mvp += terms[:, 1]
    mvp += terms[:, 2]
    mvp += terms[:, 3]
    return mvp
