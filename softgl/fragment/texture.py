"""Texture state packed for the kernels (softgl.fragment._texture samples with it).

Once per texture change, an object's levels become one flat uint8 array (``pack_object``; the
levels' texels become views into it, so a glTexSubImage writes through and the texels are held
once).  Once per draw, ``pack_units`` gathers, for each enabled unit with a complete texture in
unit order, references to those arrays and two small parameter tables: no texel is copied per
draw.  The table layouts are the TU_* / TF_* columns of softgl.fragment._texture.
"""
import numpy as np

from .. import constants as C
from ..state.texture import (ENV_MODES, MAX_TEXTURE_LEVELS, MAX_TEXTURE_UNITS, MIN_FILTERS,
                             WRAPS)
from . import _texture as K
from ._texture_spans import stages_ok

_BASE_CODES = {C.GL_ALPHA: K.BASE_ALPHA, C.GL_LUMINANCE: K.BASE_LUMINANCE,
               C.GL_LUMINANCE_ALPHA: K.BASE_LUMINANCE_ALPHA, C.GL_INTENSITY: K.BASE_INTENSITY,
               C.GL_RGB: K.BASE_RGB, C.GL_RGBA: K.BASE_RGBA}
_SIMPLE_WRAPS = (C.GL_REPEAT, C.GL_CLAMP_TO_EDGE)      # llvmpipe's 8-bit (AoS) filtering
_NO_TEXELS = np.zeros(1, np.uint32)


class PackedTextures:
    """What the kernels need to texture a draw: ``n`` packed units; ``units[k]`` the GL unit
    of packed slot k (whose texture coordinates the vertex stage must deliver); ``tu`` int64
    (MAX_TEXTURE_UNITS, TU_SIZE) and ``tf`` float32 (MAX_TEXTURE_UNITS, TF_SIZE) parameter
    tables; ``texels`` a tuple of MAX_TEXTURE_UNITS flat uint32 arrays, a texel's r, g, b, a
    bytes per word (views of the objects' flat uint8 levels; unused slots: a dummy)."""

    def __init__(self, units, tu, tf, texels):
        self.units = units
        self.n = len(units)
        self.tu = tu
        self.tf = tf
        self.texels = texels
        self._staged = None

    def staged(self):
        """Can draws of this state take their texels from fragment._texture_spans alone (one
        unit of its case: span_unit_ok)?  Asked once."""
        if self._staged is None:
            self._staged = bool(stages_ok(self.n, self.tu, self.texels))
        return self._staged


def pack_object(obj):
    """(flat uint8 texels of every level, (MAX_TEXTURE_LEVELS, 3) int64 offset/width/height),
    rebuilt only when the object's levels changed (layout_version)."""
    if obj.packed is not None and obj.packed[0] == obj.layout_version:
        return obj.packed[1], obj.packed[2]
    table = np.zeros((MAX_TEXTURE_LEVELS, 3), np.int64)
    sizes = [lvl.texels.size if lvl is not None else 0 for lvl in obj.levels]
    flat = np.empty(max(sum(sizes), 4), np.uint8)
    offset = 0
    for i, lvl in enumerate(obj.levels):
        if lvl is None:
            continue
        n = sizes[i]
        flat[offset:offset + n] = lvl.texels.reshape(-1)
        lvl.texels = flat[offset:offset + n].reshape(lvl.texels.shape)   # held once, in flat
        table[i] = (offset, lvl.width, lvl.height)
        offset += n
    obj.packed = (obj.layout_version, flat, table)
    return flat, table


def _border_by_base(color, base):
    """GL_TEXTURE_BORDER_COLOR as a texel of the base format (st_translate_color): RGB and L
    get alpha 1, L and I take R, A keeps only alpha."""
    r, g, b, a = color
    return {K.BASE_RGBA: (r, g, b, a), K.BASE_RGB: (r, g, b, 1.0),
            K.BASE_LUMINANCE: (r, r, r, 1.0), K.BASE_LUMINANCE_ALPHA: (r, r, r, a),
            K.BASE_INTENSITY: (r, r, r, r), K.BASE_ALPHA: (0.0, 0.0, 0.0, a)}[base]


def pack_units(st):
    """The draw's texturing state, or None when no unit is on (enabled with a complete
    texture: an incomplete texture disables its unit, 3.8.10 / Mesa's texstate.c)."""
    tex = st.texture
    en = st.enabled
    if not (en[C.GL_TEXTURE_2D] or en[C.GL_TEXTURE_1D] or tex.others_on):
        return None                                  # (the common case, once per draw)
    objs = [(u, tex.current_object(st, u)) for u in range(MAX_TEXTURE_UNITS)]
    objs = [(u, obj) for u, obj in objs if obj is not None]
    if not objs:
        return None
    tu = np.zeros((MAX_TEXTURE_UNITS, K.TU_SIZE), np.int64)
    tf = np.zeros((MAX_TEXTURE_UNITS, K.TF_SIZE), np.float32)
    texels = [_NO_TEXELS] * MAX_TEXTURE_UNITS
    for k, (u, obj) in enumerate(objs):
        unit, p = tex.units[u], obj.params
        flat, table = pack_object(obj)
        base = obj.base()
        dims = 2 if obj.target == C.GL_TEXTURE_2D else 1
        mip = p.min_filter not in (C.GL_NEAREST, C.GL_LINEAR)
        last = obj.last_level() - p.base_level if mip else 0
        wraps = (p.wrap_s, p.wrap_t) if dims == 2 else (p.wrap_s,)
        row = tu[k]
        row[K.TU_DIMS] = dims
        row[K.TU_BASE] = _BASE_CODES[base.base_format]
        row[K.TU_ENV] = ENV_MODES.index(unit.env_mode)
        row[K.TU_MIN] = MIN_FILTERS.index(p.min_filter)
        row[K.TU_MAG] = 1 if p.mag_filter == C.GL_LINEAR else 0
        row[K.TU_WRAP_S] = WRAPS.index(p.wrap_s)
        row[K.TU_WRAP_T] = WRAPS.index(p.wrap_t) if dims == 2 else K.WRAP_REPEAT
        row[K.TU_FIXED] = int(all(w in _SIMPLE_WRAPS for w in wraps) and not base.wide)
        row[K.TU_LAST] = last
        row[K.TU_NEED_LOD] = int(mip or p.min_filter != p.mag_filter)
        bias = p.lod_bias + unit.lod_bias
        row[K.TU_LOD_ADJUST] = int(bias != 0.0 or p.min_lod > 0.0 or p.max_lod < last)
        for i in range(last + 1):
            row[K.TU_LEVELS + 3 * i:K.TU_LEVELS + 3 * i + 3] = table[p.base_level + i]
            row[K.TU_LEVELS + 3 * i] //= 4                       # in texels (uint32 words)
        tf[k, K.TF_BORDER:K.TF_BORDER + 4] = _border_by_base(p.border_color, row[K.TU_BASE])
        tf[k, K.TF_ENV_COLOR:K.TF_ENV_COLOR + 4] = unit.env_color
        tf[k, K.TF_LOD_BIAS] = bias
        tf[k, K.TF_MIN_LOD] = p.min_lod
        tf[k, K.TF_MAX_LOD] = p.max_lod
        texels[k] = flat.view(np.uint32)            # a texel per word (a view: nothing copied)
    return PackedTextures([u for u, _ in objs], tu, tf, tuple(texels))


def downsample(img, w, h):
    """(H, W, 4) uint8 -> (h, w, 4): each destination texel the 8-bit bilinear filter (x then
    y, round-half-even coordinates, clamp to edge) at its centre, as llvmpipe's mipmap blit
    samples the level above (GL_GENERATE_MIPMAP)."""
    def taps(n_src, n_dst):
        s = ((np.arange(n_dst, dtype=np.float32) + np.float32(0.5)) / np.float32(n_dst))
        ci = np.rint(s * np.float32(n_src * 256)).astype(np.int64) - 128
        i0 = ci >> 8
        return (np.clip(i0, 0, n_src - 1), np.clip(i0 + 1, 0, n_src - 1), ci & 255)

    def lerp8(wt, a, b):
        return a + ((wt * (b - a) + 128) >> 8)

    src = img.astype(np.int64)
    x0, x1, wx = taps(img.shape[1], w)
    y0, y1, wy = taps(img.shape[0], h)
    rows = lerp8(wx[None, :, None], src[:, x0], src[:, x1])
    return lerp8(wy[:, None, None], rows[y0], rows[y1]).astype(np.uint8)
