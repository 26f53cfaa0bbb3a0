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
    mvp = np.zeros((4, 4), f32)
    for k in range(4):
        mvp += p[:, k:k + 1] * mv[k:k + 1, :]
    return mvp
