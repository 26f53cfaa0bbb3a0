"""The matrices of the GL spec (2.11.2) and GLU, as row-major ``dst_from_src`` arrays."""
import math

import numpy as np


_IDENTITY = np.eye(4)


def translate(x, y, z):
    m = _IDENTITY.copy()               # (a third of the cost of an array of nested lists)
    m[0, 3], m[1, 3], m[2, 3] = x, y, z
    return m


def scale(x, y, z):
    return np.array([[x, 0.0, 0.0, 0.0], [0.0, y, 0.0, 0.0], [0.0, 0.0, z, 0.0],
                     [0.0, 0.0, 0.0, 1.0]])


def rotate(angle_deg, x, y, z):
    """glRotate: rotation by ``angle_deg`` about the axis (x, y, z), right-handed."""
    norm = math.sqrt(x * x + y * y + z * z)
    if norm == 0.0 or not math.isfinite(norm):
        return np.eye(4)                          # Mesa: a zero axis leaves the matrix alone
    x, y, z = x / norm, y / norm, z / norm
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    t = 1.0 - c
    return np.array((x * x * t + c, x * y * t - z * s, x * z * t + y * s, 0.0,
                     y * x * t + z * s, y * y * t + c, y * z * t - x * s, 0.0,
                     x * z * t - y * s, y * z * t + x * s, z * z * t + c, 0.0,
                     0.0, 0.0, 0.0, 1.0)).reshape(4, 4)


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
    side = _cross(forward, np.asarray(up, dtype=np.float64))
    sn = np.linalg.norm(side)
    if sn > 0:
        side = side / sn
    up2 = _cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, up2, -forward
    return m @ translate(*(-eye))


def _cross(a, b):
    """np.cross of two 3-vectors, computed as it computes them (each component a product minus
    a product, each rounded), without its 15-30 us of generic handling: gluLookAt's two made it
    the costliest call of a frame's camera."""
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0))


def from_gl(values):
    """16 numbers in GL's column-major memory order -> the row-major matrix."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T


def to_gl(m):
    """The row-major matrix -> the 4x4 array whose memory order is GL's (the transpose)."""
    return np.ascontiguousarray(np.asarray(m).T)


def inverse(m):
    """Inverse of a 4x4 matrix from its 2x2 sub-determinants (Laplace expansion), or None when
    it is singular or not finite.  No LAPACK call: that would wake BLAS's worker threads, which
    then spin on the cores the rasterizer is about to use.  In Python floats (the same IEEE
    double operations as NumPy's, in the same order, at a tenth of the cost per element)."""
    (m00, m01, m02, m03), (m10, m11, m12, m13), (m20, m21, m22, m23), (m30, m31, m32, m33) = \
        np.asarray(m, dtype=np.float64).tolist()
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
    if det == 0 or not math.isfinite(det):
        return None
    inv = np.array([
        [m11 * c5 - m12 * c4 + m13 * c3, -m01 * c5 + m02 * c4 - m03 * c3,
         m31 * s5 - m32 * s4 + m33 * s3, -m21 * s5 + m22 * s4 - m23 * s3],
        [-m10 * c5 + m12 * c2 - m13 * c1, m00 * c5 - m02 * c2 + m03 * c1,
         -m30 * s5 + m32 * s2 - m33 * s1, m20 * s5 - m22 * s2 + m23 * s1],
        [m10 * c4 - m11 * c2 + m13 * c0, -m00 * c4 + m01 * c2 - m03 * c0,
         m30 * s4 - m31 * s2 + m33 * s0, -m20 * s4 + m21 * s2 - m23 * s0],
        [-m10 * c3 + m11 * c1 - m12 * c0, m00 * c3 - m01 * c1 + m02 * c0,
         -m30 * s3 + m31 * s1 - m32 * s0, m20 * s3 - m21 * s1 + m22 * s0]])
    return inv / det


def apply(m, v):
    """Rows of ``v`` (N, k) times the (r, k) matrix ``m``: (N, r) = v @ m.T.

    Written as k broadcast multiply-adds rather than a BLAS matmul: for k <= 4 it is as fast,
    and it leaves BLAS's worker threads asleep, which would otherwise spin on the same cores as
    the rasterizer's threads right after."""
    out = v[:, 0:1] * m[:, 0]
    for j in range(1, m.shape[1]):
        out += v[:, j:j + 1] * m[:, j]
    return out


def normal_matrix(eye_from_object, normalize, rescale):
    """The normal matrix (2.11.3: the inverse transpose of the modelview's upper 3x3) and the
    GL_RESCALE_NORMAL factor, 1/|third row of the inverse| (0: none; GL_NORMALIZE wins)."""
    object_from_eye = inverse(eye_from_object)
    if object_from_eye is None:
        object_from_eye = np.eye(4)                          # Mesa keeps identity for a singular one
    scale = 0.0
    if rescale and not normalize:
        row = np.linalg.norm(object_from_eye[2, :3])
        scale = 1.0 / row if row > 0 else 0.0
    return np.ascontiguousarray(object_from_eye[:3, :3].T), scale
