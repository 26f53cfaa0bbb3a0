"""Vertex transform (2.11): object -> eye -> clip, NumPy over all vertices of a draw."""
import numpy as np

from .._jit import kernel
from ..geometry.matrices import apply


def to_eye(eye_from_object, pos_obj):
    """(N, 4) object positions -> (N, 4) eye positions."""
    return apply(eye_from_object, pos_obj)


def clip_from_object_f32(clip_from_eye, eye_from_object):
    """The ModelViewProjection matrix in float32, each element summed left to right as Mesa
    does (((a0 b0 + a1 b1) + a2 b2) + a3 b3), the factors and every step rounded to float32."""
    mvp = np.empty((4, 4), np.float32)
    _mvp_f32(np.ascontiguousarray(clip_from_eye, np.float64),
             np.ascontiguousarray(eye_from_object, np.float64), mvp)
    return mvp


@kernel
def _mvp_f32(p, mv, out):
    """out = p @ mv in float32 (a kernel: a dozen NumPy calls on 4x4 arrays cost more)."""
    for r in range(4):
        for c in range(4):
            s = np.float32(0.0)                     # (0 + t0: a -0 first product sums to +0)
            for k in range(4):
                s = s + np.float32(p[r, k]) * np.float32(mv[k, c])
            out[r, c] = s
