"""Vertex transform (2.11): object -> eye -> clip, NumPy over all vertices of a draw."""
import numpy as np


def to_eye(eye_from_object, pos_obj):
    """(N, 4) object positions -> (N, 4) eye positions."""
    return pos_obj @ eye_from_object.T


def to_clip(clip_from_eye, pos_eye):
    return pos_eye @ clip_from_eye.T


def colors_unlit(color):
    """Without lighting the vertex colour is the current/array colour, clamped to [0, 1] (2.14.6)."""
    return np.clip(color, 0.0, 1.0)
