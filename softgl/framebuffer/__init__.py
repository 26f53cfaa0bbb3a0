"""The framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil; clear and readback.

Row 0 of every array is the bottom row of the window (GL's window origin is bottom-left);
``image()`` flips to the top-row-first order image files use.
"""
import numpy as np

DEPTH_MAX = (1 << 24) - 1           # the 24-bit depth buffer's largest value (depth 1.0)


def depth_to_fixed(z):
    """Window depth in [0, 1] -> the 24-bit value stored (round to nearest)."""
    return np.uint32(min(max(z, 0.0), 1.0) * DEPTH_MAX + 0.5)


class Framebuffer:
    def __init__(self, width, height):
        self.width = width
        self.height = height
        self.color = np.zeros((height, width, 4), dtype=np.uint8)
        self.depth = np.full((height, width), DEPTH_MAX, dtype=np.uint32)
        self.stencil = np.zeros((height, width), dtype=np.uint8)
        self._ids = None

    def triangle_ids(self):
        """Scratch (H, W) int32 buffer: which triangle of a draw won each pixel's depth test."""
        if self._ids is None:
            self._ids = np.full((self.height, self.width), -1, np.int32)
        return self._ids

    def clear(self, box, color=None, color_mask=(True,) * 4, depth=None, stencil=None,
              stencil_writemask=0xFF):
        """Clear the pixels of ``box`` (x0, y0, x1, y1, already clipped to the window)."""
        x0, y0, x1, y1 = box
        if x1 <= x0 or y1 <= y0:
            return
        if color is not None and any(color_mask):
            rgba = np.round(np.clip(np.asarray(color, dtype=np.float64), 0, 1) * 255)
            if all(color_mask):
                self.color[y0:y1, x0:x1] = rgba.astype(np.uint8)
            else:
                channels = [i for i in range(4) if color_mask[i]]
                self.color[y0:y1, x0:x1, channels] = rgba.astype(np.uint8)[channels]
        if depth is not None:
            self.depth[y0:y1, x0:x1] = depth_to_fixed(depth)
        if stencil is not None and stencil_writemask & 0xFF:
            m = np.uint8(stencil_writemask & 0xFF)
            region = self.stencil[y0:y1, x0:x1]
            region[...] = (region & ~m) | (np.uint8(stencil & 0xFF) & m)

    def image(self):
        """(H, W, 4) uint8, top row first (a copy)."""
        return self.color[::-1].copy()
