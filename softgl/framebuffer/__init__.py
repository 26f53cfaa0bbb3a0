"""The framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil, an optional accumulation buffer;
clear and readback.

Which buffers a context has is chosen when it is created (``softgl.Context(w, h, depth=24,
stencil=8, accum=0, alpha=True)``, or a GLUT window's display mode) and recorded as
``depth_bits``, ``stencil_bits``, ``accum_bits`` and ``alpha_bits``, which glGet and glutGet
report.  The ``depth`` and ``stencil`` arrays exist even when their buffer does not (the
kernels take them as arguments); without the buffer nothing reads them and glClear leaves them
alone.  Without an alpha buffer the colour's alpha channel reads as 1.0 (255), as Mesa's RGB
visuals do.  The accumulation buffer, like Mesa's, holds signed 16-bit RGBA (SNORM16:
value * 32767).

Row 0 of every array is the bottom row of the window (GL's window origin is bottom-left);
``image()`` flips to the top-row-first order image files use.
"""
import numpy as np

DEPTH_MAX = (1 << 24) - 1           # the 24-bit depth buffer's largest value (depth 1.0)

# The buffer sizes softgl can make, in bits
DEPTH_CHOICES = (0, 24)
STENCIL_CHOICES = (0, 8)
ACCUM_CHOICES = (0, 16)


def depth_to_fixed(z):
    """Window depth in [0, 1] -> the 24-bit value stored (round to nearest)."""
    return np.uint32(min(max(z, 0.0), 1.0) * DEPTH_MAX + 0.5)


def float_to_snorm16(v):
    """Mesa's FLOAT_TO_SHORT for the accumulation clear value: ((int)(65535 v) - 1) / 2, the
    division truncating toward zero as C's does."""
    scaled = np.trunc(np.float32(65535.0) * np.asarray(v, np.float32)).astype(np.int32) - 1
    return (np.sign(scaled) * (np.abs(scaled) // 2)).astype(np.int16)


class Framebuffer:
    def __init__(self, width, height, depth_bits=24, stencil_bits=8, accum_bits=0, alpha_bits=8,
                 srgb=False):
        self.width = width
        self.height = height
        self.depth_bits = depth_bits
        self.stencil_bits = stencil_bits
        self.accum_bits = accum_bits
        self.alpha_bits = alpha_bits
        self.srgb = srgb                # sRGB-encoded colour, for glAccum only (see Context)
        self.color = np.zeros((height, width, 4), dtype=np.uint8)
        if not alpha_bits:
            self.color[..., 3] = 255               # no alpha buffer: alpha reads as 1
        self.depth = np.full((height, width), DEPTH_MAX, dtype=np.uint32)
        self.stencil = np.zeros((height, width), dtype=np.uint8)
        self.accum = np.zeros((height, width, 4), dtype=np.int16) if accum_bits else None
        self._ids = None

    def triangle_ids(self):
        """Scratch (H, W) int32 buffer: which triangle of a draw won each pixel's depth test
        (-1 where none: the shading passes leave it so, softgl.raster.triangles)."""
        if self._ids is None:
            self._ids = np.full((self.height, self.width), -1, np.int32)
        return self._ids

    def clear(self, box, color=None, color_mask=(True,) * 4, depth=None, stencil=None,
              stencil_writemask=0xFF, accum=None):
        """Clear the pixels of ``box`` (x0, y0, x1, y1, already clipped to the window).  A buffer
        the framebuffer does not have is left alone (clearing it is not an error, 4.2.3)."""
        x0, y0, x1, y1 = box
        if x1 <= x0 or y1 <= y0:
            return
        if not self.alpha_bits:
            color_mask = tuple(color_mask[:3]) + (False,)      # alpha stays 1
        if color is not None and any(color_mask):
            rgba = np.round(np.clip(np.asarray(color, dtype=np.float64), 0, 1) * 255)
            if all(color_mask):
                # one 32-bit fill of the RGBA8 pixels runs at memory speed; assigning the four
                # channels by broadcasting is an order of magnitude slower
                pixel = rgba.astype(np.uint8).view(np.uint32)[0]
                self.color.view(np.uint32)[y0:y1, x0:x1] = pixel
            else:
                channels = [i for i in range(4) if color_mask[i]]
                self.color[y0:y1, x0:x1, channels] = rgba.astype(np.uint8)[channels]
        if depth is not None and self.depth_bits:
            self.depth[y0:y1, x0:x1] = depth_to_fixed(depth)
        if stencil is not None and self.stencil_bits and stencil_writemask & 0xFF:
            m = np.uint8(stencil_writemask & 0xFF)
            region = self.stencil[y0:y1, x0:x1]
            if m == 0xFF:
                region[...] = np.uint8(stencil & 0xFF)
            else:
                region[...] = (region & ~m) | (np.uint8(stencil & 0xFF) & m)
        if accum is not None and self.accum is not None:
            self.accum[y0:y1, x0:x1] = float_to_snorm16(accum)  # every channel; no mask (4.2.3)

    def image(self):
        """(H, W, 4) uint8, top row first (a copy)."""
        return self.color[::-1].copy()
