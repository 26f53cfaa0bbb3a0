"""gluScaleImage, gluBuild1DMipmaps and gluBuild2DMipmaps with SGI GLU's sizes, filters and
rounding (libutil/mipmap.c of SGI's GLU 9.0, which Mesa ships; shared/texture-rules.md 7).

- Sizes: ``nearestPower`` of each side (3 -> 4, 5 -> 4, 6 -> 8, 640 -> 512), capped at
  GL_MAX_TEXTURE_SIZE; the chain runs to 1x1.
- gluBuild2DMipmaps on 8-bit data: level 0 is the caller's image when its sides are already
  powers of two, else ``scale_internal_ubyte``'s area-weighted box filter in float32 (its
  accumulation order kept, truncated to 8 bits); every further level halves the previous one,
  ``(a + b + c + d + 2) / 4``, or ``(a + b) / 2`` truncated once a side is 1.
- gluBuild1DMipmaps and gluScaleImage go through 16-bit components (``v * 257``) and
  ``scale_internal``'s box filter with ``(total + 0.5) / area``; gluScaleImage writes 8-bit
  results back as ``v >> 8``.

Data of other types than GL_UNSIGNED_BYTE is first converted to 8 bits (GLU filters it in its
own type; the results can differ by a unit in the last place).  Levels are uploaded with
glTexImage1D/2D, the unpack state restored afterwards, as GLU does.
"""
import numpy as np

from .. import constants as C
from .._jit import kernel
from ..api import pixels as _pixels
from ..api import texture as _texture
from ..context import current
from ..pixels import transfer

GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_OPERATION = 100900, 100901, 100904
f32 = np.float32

_FORMATS = {C.GL_COLOR_INDEX: 1, C.GL_STENCIL_INDEX: 1, C.GL_DEPTH_COMPONENT: 1, C.GL_RED: 1,
            C.GL_GREEN: 1, C.GL_BLUE: 1, C.GL_ALPHA: 1, C.GL_RGB: 3, C.GL_RGBA: 4,
            C.GL_BGR: 3, C.GL_BGRA: 4, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2}
_UNPACK = (C.GL_UNPACK_ALIGNMENT, C.GL_UNPACK_ROW_LENGTH, C.GL_UNPACK_SKIP_ROWS,
           C.GL_UNPACK_SKIP_PIXELS, C.GL_UNPACK_SWAP_BYTES)


def nearest_power(value):
    """SGI GLU's nearestPower: the power of two nearest ``value``, rounding up when the bit
    below the top bit is set."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _log2(n):
    return int(n).bit_length() - 1


# --- the filters (Numba: per-texel float32 loops in GLU's order) -----------------------------

@kernel
def scale_internal_ubyte(src, hout, wout, out):
    """SGI GLU's scale_internal_ubyte: src (hin, win, n) uint8 -> out (hout, wout, n) uint8."""
    hin, win, n = src.shape
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    convy_int = np.int64(np.floor(convy))
    convy_float = np.float32(convy - np.float32(convy_int))
    convx_int = np.int64(np.floor(convx))
    convx_float = np.float32(convx - np.float32(convx_int))
    area = np.float32(convx * convy)
    one = np.float32(1.0)
    totals = np.zeros(4, np.float32)
    lowy_int, lowy_float = np.int64(0), np.float32(0.0)
    highy_int, highy_float = convy_int, convy_float
    for i in range(hout):
        if highy_int >= hin:
            highy_int = hin - 1
        lowx_int, lowx_float = np.int64(0), np.float32(0.0)
        highx_int, highx_float = convx_int, convx_float
        for j in range(wout):
            for k in range(n):
                totals[k] = 0.0
            hx = min(highx_int, win - 1)              # (GLU reads past the row, weight ~0)
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = np.float32(one - lowy_float)
                percent = np.float32(y_percent * np.float32(one - lowx_float))
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, lowx_int, k]) * percent
                for col in range(lowx_int + 1, highx_int):
                    for k in range(n):
                        totals[k] += np.float32(src[lowy_int, col, k]) * y_percent
                percent = np.float32(y_percent * highx_float)
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, hx, k]) * percent
                y_percent = highy_float
                percent = np.float32(y_percent * np.float32(one - lowx_float))
                for k in range(n):
                    totals[k] += np.float32(src[highy_int, lowx_int, k]) * percent
                for col in range(lowx_int + 1, highx_int):
                    for k in range(n):
                        totals[k] += np.float32(src[highy_int, col, k]) * y_percent
                percent = np.float32(y_percent * highx_float)
                for k in range(n):
                    totals[k] += np.float32(src[highy_int, hx, k]) * percent
                for row in range(lowy_int + 1, highy_int):
                    for k in range(n):
                        totals[k] += np.float32(
                            np.float32(np.float32(src[row, lowx_int, k]) *
                                       np.float32(one - lowx_float)) +
                            np.float32(np.float32(src[row, hx, k]) * highx_float))
            elif highy_int > lowy_int:
                x_percent = np.float32(highx_float - lowx_float)
                percent = np.float32(np.float32(one - lowy_float) * x_percent)
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, lowx_int, k]) * percent
                for row in range(lowy_int + 1, highy_int):
                    for k in range(n):
                        totals[k] += np.float32(src[row, lowx_int, k]) * x_percent
                percent = np.float32(x_percent * highy_float)
                for k in range(n):
                    totals[k] += np.float32(src[highy_int, lowx_int, k]) * percent
            elif highx_int > lowx_int:
                y_percent = np.float32(highy_float - lowy_float)
                percent = np.float32(np.float32(one - lowx_float) * y_percent)
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, lowx_int, k]) * percent
                for col in range(lowx_int + 1, highx_int):
                    for k in range(n):
                        totals[k] += np.float32(src[lowy_int, col, k]) * y_percent
                percent = np.float32(y_percent * highx_float)
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, hx, k]) * percent
            else:
                percent = np.float32(np.float32(highy_float - lowy_float) *
                                     np.float32(highx_float - lowx_float))
                for k in range(n):
                    totals[k] += np.float32(src[lowy_int, lowx_int, k]) * percent
            for row in range(lowy_int + 1, highy_int):           # the body
                for col in range(lowx_int + 1, highx_int):
                    for k in range(n):
                        totals[k] += np.float32(src[row, col, k])
            for k in range(n):
                out[i, j, k] = np.uint8(np.float32(totals[k] / area))   # C truncation
            lowx_int, lowx_float = highx_int, highx_float
            highx_int += convx_int
            highx_float = np.float32(highx_float + convx_float)
            if highx_float > one:
                highx_float = np.float32(highx_float - one)
                highx_int += 1
        lowy_int, lowy_float = highy_int, highy_float
        highy_int += convy_int
        highy_float = np.float32(highy_float + convy_float)
        if highy_float > one:
            highy_float = np.float32(highy_float - one)
            highy_int += 1


@kernel
def scale_internal(src, hout, wout, out):
    """SGI GLU's scale_internal on 16-bit components: src (hin, win, n) uint16 -> out (hout,
    wout, n) uint16, ``(total + 0.5) / area`` truncated."""
    hin, win, n = src.shape
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    halfconvx = np.float32(convx / np.float32(2.0))
    halfconvy = np.float32(convy / np.float32(2.0))
    totals = np.zeros(4, np.float32)
    for i in range(hout):
        y = np.float32(np.float64(convy) * (i + 0.5))
        if hin > hout:
            highy, lowy = np.float32(y + halfconvy), np.float32(y - halfconvy)
        else:
            highy, lowy = np.float32(np.float64(y) + 0.5), np.float32(np.float64(y) - 0.5)
        for j in range(wout):
            x = np.float32(np.float64(convx) * (j + 0.5))
            if win > wout:
                highx, lowx = np.float32(x + halfconvx), np.float32(x - halfconvx)
            else:
                highx, lowx = np.float32(np.float64(x) + 0.5), np.float32(np.float64(x) - 0.5)
            for k in range(n):
                totals[k] = 0.0
            area = np.float32(0.0)
            yy = lowy
            yint = np.int64(np.floor(yy))
            while yy < highy:
                yindex = (yint + hin) % hin
                if highy < np.float32(yint + 1):
                    ypercent = np.float32(highy - yy)
                else:
                    ypercent = np.float32(np.float32(yint + 1) - yy)
                xx = lowx
                xint = np.int64(np.floor(xx))
                while xx < highx:
                    xindex = (xint + win) % win
                    if highx < np.float32(xint + 1):
                        xpercent = np.float32(highx - xx)
                    else:
                        xpercent = np.float32(np.float32(xint + 1) - xx)
                    percent = np.float32(xpercent * ypercent)
                    area = np.float32(area + percent)
                    for k in range(n):
                        totals[k] += np.float32(src[yindex, xindex, k]) * percent
                    xint += 1
                    xx = np.float32(xint)
                yint += 1
                yy = np.float32(yint)
            for k in range(n):
                out[i, j, k] = np.uint16((np.float64(totals[k]) + 0.5) / np.float64(area))


def halve_ubyte(img):
    """halveImage_ubyte: 2x2 boxes ``(a + b + c + d + 2) / 4``; once a side is 1,
    halve1Dimage_ubyte's ``(a + b) / 2`` (truncated)."""
    h, w = img.shape[:2]
    v = img.astype(np.int32)
    if w == 1 or h == 1:
        flat = v.reshape(max(h, w), -1)
        out = (flat[0::2] + flat[1::2]) // 2
        return out.reshape((max(h // 2, 1), max(w // 2, 1), -1)).astype(np.uint8)
    return ((v[0::2, 0::2] + v[0::2, 1::2] + v[1::2, 0::2] + v[1::2, 1::2] + 2) // 4) \
        .astype(np.uint8)


def scale_ubyte(img, hout, wout):
    """scale_internal_ubyte, with its shortcut to halveImage_ubyte at exactly 2:1."""
    h, w = img.shape[:2]
    if w == 2 * wout and h == 2 * hout:
        return halve_ubyte(img)
    out = np.zeros((hout, wout, img.shape[2]), np.uint8)
    scale_internal_ubyte(np.ascontiguousarray(img), hout, wout, out)
    return out


# --- client memory --------------------------------------------------------------------------

def _pixels_store():
    return current().state.pixel_store


def _read_ubyte(data, width, height, fmt, gltype, what):
    """The caller's image (unpack state honoured) as (height, width, n) uint8 components."""
    store = _pixels_store()
    comps = transfer.unpack_raw(data, width, height, fmt, gltype, store, what)
    if gltype == C.GL_UNSIGNED_BYTE:
        return np.ascontiguousarray(comps)
    return np.rint(transfer.normalize(comps, gltype) * 255.0).astype(np.uint8)


class _TightUnpack:
    """GLU's glPixelStore dance: tight rows while it uploads its levels, then the caller's
    unpack state back."""

    def __enter__(self):
        st = _pixels_store()
        self.saved = {p: st[p] for p in _UNPACK}
        for p, v in ((C.GL_UNPACK_ALIGNMENT, 1), (C.GL_UNPACK_ROW_LENGTH, 0),
                     (C.GL_UNPACK_SKIP_ROWS, 0), (C.GL_UNPACK_SKIP_PIXELS, 0),
                     (C.GL_UNPACK_SWAP_BYTES, 0)):
            _pixels.glPixelStorei(p, v)

    def __exit__(self, *exc):
        for p, v in self.saved.items():
            _pixels.glPixelStorei(p, v)


def _check(internal_format, fmt, gltype):
    if internal_format not in _texture.INTERNAL_FORMATS or fmt not in _FORMATS or \
            fmt in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX, C.GL_DEPTH_COMPONENT):
        return GLU_INVALID_ENUM
    if gltype not in transfer.TYPES and gltype not in transfer.PACKED_TYPES:
        return GLU_INVALID_ENUM
    if gltype in transfer.PACKED_TYPES and \
            len(transfer.PACKED_TYPES[gltype][1]) != _FORMATS[fmt]:
        return GLU_INVALID_OPERATION
    return 0


def _fit(size):
    return min(nearest_power(size), _texture.MAX_TEXTURE_SIZE)


# --- the GLU calls --------------------------------------------------------------------------

def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Build and upload the whole mipmap chain of ``data`` (0, or a GLU error code)."""
    err = _check(int(internalFormat), int(format), int(type))
    if err:
        return err
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    new_w, new_h = _fit(width), _fit(height)
    levels = max(_log2(new_w), _log2(new_h))
    img = _read_ubyte(data, width, height, format, type, "gluBuild2DMipmaps data")
    if width == new_w and height == new_h:
        # the caller's image as level 0, through the caller's own unpack state
        _texture.glTexImage2D(target, 0, internalFormat, width, height, 0, format, type, data)
        level, first = 1, None
    else:
        level, first = 0, scale_ubyte(img, new_h, new_w)
    with _TightUnpack():
        if first is not None:
            img = first
            _texture.glTexImage2D(target, 0, internalFormat, new_w, new_h, 0, format,
                                  C.GL_UNSIGNED_BYTE, img)
            level = 1
        for lv in range(level, levels + 1):
            img = halve_ubyte(img)
            _texture.glTexImage2D(target, lv, internalFormat, img.shape[1], img.shape[0], 0,
                                  format, C.GL_UNSIGNED_BYTE, img)
    return 0


def _to_ushort(data, width, height, fmt, gltype, what):
    """fill_image: the caller's components as 16-bit values (8-bit data * 257)."""
    store = _pixels_store()
    comps = transfer.unpack_raw(data, width, height, fmt, gltype, store, what)
    if gltype == C.GL_UNSIGNED_BYTE:
        return comps.astype(np.uint16) * np.uint16(257)
    return (transfer.normalize(comps, gltype) * 65535.0).astype(np.uint16)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """The 1D mipmap chain (16-bit box filters, as GLU's gluBuild1DMipmapLevelsCore)."""
    err = _check(int(internalFormat), int(format), int(type))
    if err:
        return err
    width = int(width)
    if width < 1:
        return GLU_INVALID_VALUE
    new_w = _fit(width)
    img = _to_ushort(data, width, 1, format, type, "gluBuild1DMipmaps data")
    with _TightUnpack():
        for level in range(_log2(new_w) + 1):
            if img.shape[1] != new_w:
                out = np.zeros((1, new_w, img.shape[2]), np.uint16)
                scale_internal(np.ascontiguousarray(img), 1, new_w, out)
                img = out
            _texture.glTexImage1D(target, level, internalFormat, new_w, 0, format,
                                  C.GL_UNSIGNED_SHORT, img)
            new_w = max(new_w // 2, 1)
    return 0


def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout,
                  dataout=None):
    """Scale an image (16-bit box filter, GLU's scale_internal) into ``dataout`` (a writable
    array or bytearray, laid out by the pack state); returns 0 or a GLU error code.  With
    ``dataout`` None, returns the scaled image as bytes instead (8-bit output only)."""
    wi, hi, wo, ho = int(widthin), int(heightin), int(widthout), int(heightout)
    if 0 in (wi, hi, wo, ho):
        return 0
    if min(wi, hi, wo, ho) < 0:
        return GLU_INVALID_VALUE
    fmt = int(format)
    if fmt not in _FORMATS or not all(t in transfer.TYPES or t in transfer.PACKED_TYPES
                                      for t in (int(typein), int(typeout))):
        return GLU_INVALID_ENUM
    src = _to_ushort(datain, wi, hi, fmt, int(typein), "gluScaleImage datain")
    out = np.zeros((ho, wo, src.shape[2]), np.uint16)
    if wi == 2 * wo and hi == 2 * ho:
        v = src.astype(np.int64)
        out[...] = (v[0::2, 0::2] + v[0::2, 1::2] + v[1::2, 0::2] + v[1::2, 1::2] + 2) // 4
    else:
        scale_internal(np.ascontiguousarray(src), ho, wo, out)
    if int(typeout) != C.GL_UNSIGNED_BYTE:
        raise NotImplementedError("gluScaleImage: softgl writes GL_UNSIGNED_BYTE output only")
    result = (out >> 8).astype(np.uint8)                  # empty_image: v >> 8
    store = _pixels_store()
    row = wo * src.shape[2]
    align = store[C.GL_PACK_ALIGNMENT]
    stride = -(-row // align) * align
    packed = np.zeros((ho, stride), np.uint8)
    packed[:, :row] = result.reshape(ho, row)
    if dataout is None:
        return packed.tobytes()
    dst = dataout if isinstance(dataout, np.ndarray) else np.frombuffer(dataout, np.uint8)
    flat = dst.reshape(-1).view(np.uint8)
    need = stride * (ho - 1) + row
    if flat.size < need:
        raise ValueError(f"gluScaleImage: dataout holds {flat.size} bytes, {need} needed")
    flat[:need] = packed.reshape(-1)[:need]
    return 0
