"""The perspective divide and viewport transform (2.11.1), and window positions on llvmpipe's
sub-pixel grid: 8 bits of sub-pixel precision, pixel centres at integer multiples of SUBPIXEL
(the 0.5 pixel offset taken off first).  The vertex kernel does both for every vertex of a
draw; ``to_window`` and ``snap_array`` do the same in NumPy for clipped and line vertices, to
the float32 bit."""
import numpy as np

from .._jit import helper

SUBPIXEL = 256
SUBPIXEL_BITS = 8                   # SUBPIXEL == 1 << SUBPIXEL_BITS: floor division is a shift
COORD_LIMIT = float(1 << 24)        # window coordinates are clamped here before snapping


@helper
def snap(v):
    v = min(max(v, -COORD_LIMIT), COORD_LIMIT)
    return np.int64(np.rint((v - 0.5) * SUBPIXEL))


def snap_array(xy):
    """The same for an array of window coordinates (round half to even, as np.rint)."""
    with np.errstate(invalid="ignore"):
        v = np.clip(xy, -COORD_LIMIT, COORD_LIMIT)
        return np.nan_to_num(np.rint((v - 0.5) * SUBPIXEL), nan=-COORD_LIMIT * SUBPIXEL).astype(np.int64)


def to_window(clip, viewport, depth_range):
    """(N, 4) clip -> (N, 4) window x, y, z and 1/w (kept for perspective-correct attributes)."""
    # In float32 like Mesa's draw module: ndc * scale + translate.
    f32 = np.float32
    vx, vy, vw, vh = viewport
    n, f = depth_range
    clip = clip.astype(f32)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        oow = f32(1.0) / clip[:, 3]
        ndc = clip[:, :3] * oow[:, None]
    scale = np.array([vw * 0.5, vh * 0.5, (f - n) * 0.5], f32)
    trans = np.array([vx + vw * 0.5, vy + vh * 0.5, (n + f) * 0.5], f32)
    win = np.empty((clip.shape[0], 4))
    win[:, :3] = ndc * scale + trans
    win[:, 3] = oow
    return win
