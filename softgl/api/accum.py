"""The accumulation buffer (4.2.4): glAccum and glClearAccum.

As Mesa keeps it (main/accum.c over an RGBA_SNORM16 renderbuffer), the buffer holds signed
16-bit values v * 32767, every step in float32 then truncated toward zero to 16 bits:

    GL_LOAD    acc  = short(colour * (value * 32767))
    GL_ACCUM   acc += short(colour * (value * 32767))        (the sum wraps at 16 bits)
    GL_ADD     acc += short(value * 32767)                   (skipped when value == 0)
    GL_MULT    acc  = short(acc * value)                     (skipped when value == 1)
    GL_RETURN  colour = unorm8(clamp(acc * (value / 32767)))  (round half to even; the colour
                                                               write mask applies)

``colour`` is the colour buffer read as unorm8 * (1 / 255) (alpha 1 without an alpha buffer).
In an sRGB-encoded buffer (a GLUT window: Mesa's GLX visuals are sRGB-capable) Mesa unpacks
and packs with the sRGB format, so red, green and blue are decoded to linear on the way in and
encoded on the way out (IEC 61966-2-1; Mesa's encoder is a table within 1/255 of the formula).
Each operation covers the window, or the scissor box when the scissor test is on; NumPy does a
whole region at once.  Without an accumulation buffer glAccum is GL_INVALID_OPERATION.
"""
import numpy as np

from .. import constants as C
from ._entry import as_enum, as_float, entry, reject
from .query import register

ACCUM_OPS = (C.GL_ACCUM, C.GL_LOAD, C.GL_RETURN, C.GL_MULT, C.GL_ADD)

_F32 = np.float32
_SNORM_MAX = _F32(32767.0)
_UNORM8_TO_FLOAT = _F32(1.0) / _F32(255.0)


def _to_short(x):
    """float32 -> GLshort as C converts it on x86: truncate toward zero to 32 bits (a value
    outside int32 becomes INT_MIN), keep the low 16 (so out-of-range values wrap, as in Mesa)."""
    t = np.trunc(x)
    t = np.where((t >= -2.0 ** 31) & (t < 2.0 ** 31), t, -2.0 ** 31)
    return t.astype(np.int64).astype(np.int16)


def _region(ctx):
    """(y0, y1, x0, x1): the window, cut to the scissor box when the scissor test is on."""
    st, fb = ctx.state, ctx.framebuffer
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if st.enabled[C.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        x0, y0, x1, y1 = max(sx, 0), max(sy, 0), min(sx + sw, fb.width), min(sy + sh, fb.height)
    return y0, max(y1, y0), x0, max(x1, x0)


def _srgb_decode_table():
    c = np.arange(256) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(_F32)


_SRGB_TO_LINEAR = _srgb_decode_table()       # Mesa's util_format_srgb_8unorm_to_linear_float


def _srgb_encode(x):
    x = np.clip(x.astype(np.float64), 0.0, 1.0)
    s = np.where(x <= 0.0031308, x * 12.92, 1.055 * x ** (1 / 2.4) - 0.055)
    return np.rint(s * 255.0).astype(np.uint8)


def _colour(fb, y0, y1, x0, x1):
    """The colour buffer's region as float32 RGBA in [0, 1], as Mesa unpacks it."""
    stored = fb.color[y0:y1, x0:x1]
    rgba = stored.astype(_F32) * _UNORM8_TO_FLOAT
    if fb.srgb:
        rgba[..., :3] = _SRGB_TO_LINEAR[stored[..., :3]]
    if not fb.alpha_bits:
        rgba[..., 3] = 1.0
    return rgba


@entry
def glAccum(ctx, op, value):
    op = as_enum(op, "op")
    value = _F32(as_float(value, "value"))
    if op not in ACCUM_OPS:
        reject(C.GL_INVALID_ENUM)
    fb = ctx.framebuffer
    if fb.accum is None:
        reject(C.GL_INVALID_OPERATION)          # no accumulation buffer (4.2.4)
    y0, y1, x0, x1 = _region(ctx)
    if y1 == y0 or x1 == x0:
        return
    acc = fb.accum[y0:y1, x0:x1]
    if op == C.GL_LOAD:
        acc[...] = _to_short(_colour(fb, y0, y1, x0, x1) * (value * _SNORM_MAX))
    elif op == C.GL_ACCUM:
        if value != 0:
            acc += _to_short(_colour(fb, y0, y1, x0, x1) * (value * _SNORM_MAX))
    elif op == C.GL_ADD:
        if value != 0:
            acc += _to_short(value * _SNORM_MAX)
    elif op == C.GL_MULT:
        if value != 1:
            acc[...] = _to_short(acc.astype(_F32) * value)
    else:                                       # GL_RETURN
        rgba = acc.astype(_F32) * (value / _SNORM_MAX)
        out = np.rint(np.clip(rgba, 0, 1) * _F32(255.0)).astype(np.uint8)   # rint: half even
        if fb.srgb:
            out[..., :3] = _srgb_encode(rgba[..., :3])
        mask = list(ctx.state.color_mask)
        if not fb.alpha_bits:
            mask[3] = False                     # no alpha buffer: alpha stays 1
        dst = fb.color[y0:y1, x0:x1]
        if all(mask):
            dst[...] = out
        else:
            channels = [i for i in range(4) if mask[i]]
            dst[..., channels] = out[..., channels]
        if ctx.recorder is not None:            # softgl explain: Context(record=True)
            ctx.recorder.overwrite((x0, y0, x1, y1), "glAccum(GL_RETURN)")


@entry
def glClearAccum(ctx, red, green, blue, alpha):
    rgba = tuple(float(np.clip(_F32(as_float(v, "glClearAccum")), -1, 1))
                 for v in (red, green, blue, alpha))
    ctx.state.clear_accum = rgba


register(C.GL_ACCUM_CLEAR_VALUE, lambda c: c.state.clear_accum, "n")
for _bits in (C.GL_ACCUM_RED_BITS, C.GL_ACCUM_GREEN_BITS, C.GL_ACCUM_BLUE_BITS,
              C.GL_ACCUM_ALPHA_BITS):
    register(_bits, lambda c: (c.framebuffer.accum_bits,))
