"""Planar projected shadows: the plane through a point, and the matrix that flattens geometry
onto it as seen from a light."""
import numpy as np


def plane_from_point_normal(p, n):
    """The plane (a, b, c, d) through point ``p`` with normal ``n``: a x + b y + c z + d = 0,
    with (a, b, c) = n and d = -n . p."""
    p = np.asarray(p, dtype=np.float64).reshape(3)
    n = np.asarray(n, dtype=np.float64).reshape(3)
    if not np.isfinite(p).all() or not np.isfinite(n).all() or not n.any():
        raise ValueError("plane_from_point_normal needs a finite point and a non-zero normal")
    return np.array([n[0], n[1], n[2], -float(n @ p)])


def shadow_matrix(plane, light):
    """The shadow projection onto ``plane`` (a, b, c, d) from ``light`` (x, y, z, w):
    w = 1 a point light, w = 0 a directional one (its direction points towards the light).

    Returns a (4, 4) float32 array laid out for GL, so that ``glMultMatrixf(M)`` applies it.
    Its transpose ``M.T`` is the textbook matrix of the lecture,

        S = (P . L) I - L P^T,     S @ v  projects the point v,

    i.e. ``M.T @ (x, y, z, 1)`` is the shadow of (x, y, z) (in homogeneous coordinates).  Put it
    between the object-to-world transform and the world-to-eye one:

        glLoadIdentity(); gluLookAt(...)           # world -> eye
        glMultMatrixf(shadow_matrix(plane, light)) # flatten onto the plane (world space)
        draw_objects()                             # object -> world inside
    """
    P = np.asarray(plane, dtype=np.float64).reshape(4)
    L = np.asarray(light, dtype=np.float64).reshape(4)
    if not np.isfinite(P).all() or not np.isfinite(L).all():
        raise ValueError("shadow_matrix needs finite plane and light coefficients")
    S = (P @ L) * np.eye(4) - np.outer(L, P)
    return np.ascontiguousarray(S.T, dtype=np.float32)
