"""Outcodes (2.14.8): which clip planes a vertex lies outside of.  The vertex kernel computes
them for every vertex of a draw; ``outcodes`` is the same in NumPy (the tests' reference).

Bits: OUT_LEFT .. OUT_FAR the six frustum planes (-x, +x, -y, +y, -z, +z); OUT_W the plane
w >= W_MIN that keeps the perspective divide finite; NON_FINITE a NaN or infinite coordinate;
OUT_GUARD_BAND outside |x|, |y| <= GUARD_BAND * w; from USER_SHIFT, outside user clip plane 0-5
(of those enabled, in order).  Triangles whose vertices only leave the x/y planes inside the
guard band need no geometric clipping (as in llvmpipe): the rasterizer bounds them by the
viewport.
"""
import numpy as np

from ..state.limits import MAX_CLIP_PLANES

W_MIN = 1e-30
GUARD_BAND = 64.0
OUT_LEFT, OUT_RIGHT, OUT_BOTTOM, OUT_TOP, OUT_NEAR, OUT_FAR = 1, 2, 4, 8, 16, 32
OUT_W = 1 << 6
NON_FINITE = 1 << 7
OUT_GUARD_BAND = 1 << 8
USER_SHIFT = 9
USER_BITS = ((1 << MAX_CLIP_PLANES) - 1) << USER_SHIFT
FRUSTUM_BITS = OUT_LEFT | OUT_RIGHT | OUT_BOTTOM | OUT_TOP | OUT_NEAR | OUT_FAR
NEEDS_CLIPPING = OUT_NEAR | OUT_FAR | OUT_W | NON_FINITE | OUT_GUARD_BAND | USER_BITS
OUTSIDE_BITS = FRUSTUM_BITS | OUT_W | USER_BITS     # all three vertices outside one: rejected


def outcodes(clip):
    """(N, 4) clip positions -> (N,) outcodes (without the user-plane bits)."""
    x, y, z, w = clip.T
    with np.errstate(invalid="ignore"):
        planes = np.stack([w + x, w - x, w + y, w - y, w + z, w - z, w - W_MIN])
        codes = ((planes < 0) << np.arange(7)[:, None]).sum(axis=0)
        guard = (np.abs(x) > GUARD_BAND * w) | (np.abs(y) > GUARD_BAND * w)
    codes = codes | (guard * OUT_GUARD_BAND)
    codes[~np.isfinite(clip).all(axis=1)] = NON_FINITE
    return codes.astype(np.int64)


def user_codes(distances):
    """(N, P) signed distances to the enabled user clip planes -> their outcode bits."""
    bits = (distances < 0) | ~np.isfinite(distances)
    return (bits.astype(np.int64) << (USER_SHIFT + np.arange(distances.shape[1]))).sum(axis=1)
