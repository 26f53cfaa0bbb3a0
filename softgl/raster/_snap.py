"""Window positions on llvmpipe's sub-pixel grid: 8 bits of sub-pixel precision, pixel centres
at integer multiples of SUBPIXEL (the 0.5 pixel offset taken off first).  The vertex kernel
snaps every vertex once; clipped and line vertices are snapped in NumPy the same way."""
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
