"""The matrices of the GL spec (2.11.2) and GLU, as row-major ``dst_from_src`` arrays."""
import math

import numpy as np


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def rotate(angle_deg, x, y, z):
    """glRotate: rotation by ``angle_deg`` about the axis (x, y, z), right-handed."""
    m = np.eye(4)
    norm = math.sqrt(x * x + y * y + z * z)
    if norm == 0.0 or not math.isfinite(norm):
        return m                                  # Mesa: a zero axis leaves the matrix alone
    x, y, z = x / norm, y / norm, z / norm
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    t = 1.0 - c
    m[:3, :3] = [[x * x * t + c, x * y * t - z * s, x * z * t + y * s],
                 [y * x * t + z * s, y * y * t + c, y * z * t - x * s],
                 [x * z * t - y * s, y * z * t + x * s, z * z * t + c]]
    return m


def frustum(l, r, b, t, n, f):
    m = np.zeros((4, 4))
    m[0, 0] = 2 * n / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = 2 * n / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2 * f * n / (f - n)
    m[3, 2] = -1.0
    return m


def ortho(l, r, b, t, n, f):
    m = np.eye(4)
    m[0, 0] = 2 / (r - l)
    m[1, 1] = 2 / (t - b)
    m[2, 2] = -2 / (f - n)
    m[:3, 3] = (-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n))
    return m


def look_at(eye, center, up):
    """gluLookAt's eye_from_world."""
    eye = np.asarray(eye, dtype=np.float64)
    forward = np.asarray(center, dtype=np.float64) - eye
    fn = np.linalg.norm(forward)
    if fn > 0:
        forward = forward / fn
    side = np.cross(forward, np.asarray(up, dtype=np.float64))
    sn = np.linalg.norm(side)
    if sn > 0:
        side = side / sn
    up2 = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, up2, -forward
    return m @ translate(*(-eye))


def from_gl(values):
    """16 numbers in GL's column-major memory order -> the row-major matrix."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T


def to_gl(m):
    """The row-major matrix -> the 4x4 array whose memory order is GL's (the transpose)."""
    return np.ascontiguousarray(np.asarray(m).T)
