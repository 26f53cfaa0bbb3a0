"""Texture state (3.8): texture objects and their images, the texture units, the texture names.

Objects belong to the context (``State.texture``).  Each level's texels are stored once, at
upload, in the form the sampler reads: an RGBA8 uint8 array (height, width, 4) with the base
format's swizzle already applied (L -> (L, L, L, 1), A -> (0, 0, 0, A), I -> (I, I, I, I),
LA -> (L, L, L, A), RGB -> (R, G, B, 1)) and quantized to the channel sizes the internal format
gets on llvmpipe (GL_RGBA4 keeps 4 bits per channel, bit-replicated to 8).  softgl.fragment.texture
packs an object's levels into one flat array the first time it is drawn after its images change.

The active unit's per-unit enables (GL_TEXTURE_1D/2D, GL_TEXTURE_GEN_S..Q), its texture matrix
stack and the client-active unit's texture-coordinate array live where the rest of softgl reads
them (``State.enabled``, ``State.stacks[GL_TEXTURE]``, ``State.arrays`` / ``client_enabled``);
glActiveTexture / glClientActiveTexture swap the other units' values in and out (``set_active``,
``set_client_active``), and ``unit_enabled`` / ``unit_stack`` read any unit.
"""
import copy

import numpy as np

from .. import constants as C

MAX_TEXTURE_SIZE = 16384          # GL_MAX_TEXTURE_SIZE, as llvmpipe reports
MAX_TEXTURE_LEVELS = 15           # log2(MAX_TEXTURE_SIZE) + 1
MAX_TEXTURE_UNITS = 4             # GL_MAX_TEXTURE_UNITS (llvmpipe has 8; classic programs use 2)

TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D)
GEN_CAPS = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
UNIT_CAPS = TARGETS + GEN_CAPS    # enables that belong to a texture unit
COORDS = (C.GL_S, C.GL_T, C.GL_R, C.GL_Q)

MIN_FILTERS = (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
               C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
MAG_FILTERS = (C.GL_NEAREST, C.GL_LINEAR)
WRAPS = (C.GL_REPEAT, C.GL_CLAMP, C.GL_CLAMP_TO_EDGE, C.GL_MIRRORED_REPEAT, C.GL_CLAMP_TO_BORDER)
ENV_MODES = (C.GL_MODULATE, C.GL_DECAL, C.GL_BLEND, C.GL_REPLACE, C.GL_ADD)
GEN_MODES = (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_SPHERE_MAP)

# internal format -> (base format, bits of R, G, B, A, L, I) as llvmpipe stores it (measured on
# Mesa 22.3.6 with glGetTexLevelParameter: e.g. GL_RGB4 keeps 4 bits, GL_LUMINANCE4 gets 8).
_RGBA = lambda r, g, b, a: (r, g, b, a, 0, 0)  # noqa: E731
INTERNAL_FORMATS = {
    1: (C.GL_LUMINANCE, (0, 0, 0, 0, 8, 0)), 2: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 8, 8, 0)),
    3: (C.GL_RGB, _RGBA(8, 8, 8, 0)), 4: (C.GL_RGBA, _RGBA(8, 8, 8, 8)),
    C.GL_ALPHA: (C.GL_ALPHA, _RGBA(0, 0, 0, 8)), C.GL_ALPHA4: (C.GL_ALPHA, _RGBA(0, 0, 0, 8)),
    C.GL_ALPHA8: (C.GL_ALPHA, _RGBA(0, 0, 0, 8)), C.GL_ALPHA12: (C.GL_ALPHA, _RGBA(0, 0, 0, 16)),
    C.GL_ALPHA16: (C.GL_ALPHA, _RGBA(0, 0, 0, 16)),
    C.GL_LUMINANCE: (C.GL_LUMINANCE, (0, 0, 0, 0, 8, 0)),
    C.GL_LUMINANCE4: (C.GL_LUMINANCE, (0, 0, 0, 0, 8, 0)),
    C.GL_LUMINANCE8: (C.GL_LUMINANCE, (0, 0, 0, 0, 8, 0)),
    C.GL_LUMINANCE12: (C.GL_LUMINANCE, (0, 0, 0, 0, 16, 0)),
    C.GL_LUMINANCE16: (C.GL_LUMINANCE, (0, 0, 0, 0, 16, 0)),
    C.GL_LUMINANCE_ALPHA: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 8, 8, 0)),
    C.GL_LUMINANCE4_ALPHA4: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 4, 4, 0)),
    C.GL_LUMINANCE6_ALPHA2: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 8, 8, 0)),
    C.GL_LUMINANCE8_ALPHA8: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 8, 8, 0)),
    C.GL_LUMINANCE12_ALPHA4: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 16, 16, 0)),
    C.GL_LUMINANCE12_ALPHA12: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 16, 16, 0)),
    C.GL_LUMINANCE16_ALPHA16: (C.GL_LUMINANCE_ALPHA, (0, 0, 0, 16, 16, 0)),
    C.GL_INTENSITY: (C.GL_INTENSITY, (0, 0, 0, 0, 0, 8)),
    C.GL_INTENSITY4: (C.GL_INTENSITY, (0, 0, 0, 0, 0, 8)),
    C.GL_INTENSITY8: (C.GL_INTENSITY, (0, 0, 0, 0, 0, 8)),
    C.GL_INTENSITY12: (C.GL_INTENSITY, (0, 0, 0, 0, 0, 16)),
    C.GL_INTENSITY16: (C.GL_INTENSITY, (0, 0, 0, 0, 0, 16)),
    C.GL_RGB: (C.GL_RGB, _RGBA(8, 8, 8, 0)), C.GL_R3_G3_B2: (C.GL_RGB, _RGBA(3, 3, 2, 0)),
    C.GL_RGB4: (C.GL_RGB, _RGBA(4, 4, 4, 0)), C.GL_RGB5: (C.GL_RGB, _RGBA(5, 5, 5, 0)),
    C.GL_RGB8: (C.GL_RGB, _RGBA(8, 8, 8, 0)), C.GL_RGB10: (C.GL_RGB, _RGBA(10, 10, 10, 0)),
    C.GL_RGB12: (C.GL_RGB, _RGBA(16, 16, 16, 0)), C.GL_RGB16: (C.GL_RGB, _RGBA(16, 16, 16, 0)),
    C.GL_RGBA: (C.GL_RGBA, _RGBA(8, 8, 8, 8)), C.GL_RGBA2: (C.GL_RGBA, _RGBA(4, 4, 4, 4)),
    C.GL_RGBA4: (C.GL_RGBA, _RGBA(4, 4, 4, 4)), C.GL_RGB5_A1: (C.GL_RGBA, _RGBA(5, 5, 5, 1)),
    C.GL_RGBA8: (C.GL_RGBA, _RGBA(8, 8, 8, 8)), C.GL_RGB10_A2: (C.GL_RGBA, _RGBA(10, 10, 10, 2)),
    C.GL_RGBA12: (C.GL_RGBA, _RGBA(16, 16, 16, 16)),
    C.GL_RGBA16: (C.GL_RGBA, _RGBA(16, 16, 16, 16)),
}


class Level:
    """One mipmap level: ``texels`` (height, width, 4) uint8 as the sampler reads them (a 1D
    texture has height 1); the internal format as the program gave it; its base format."""

    __slots__ = ("texels", "internal_format", "base_format", "bits")

    def __init__(self, texels, internal_format):
        self.texels = texels
        self.internal_format = internal_format
        self.base_format, self.bits = INTERNAL_FORMATS[internal_format]

    @property
    def width(self):
        return self.texels.shape[1]

    @property
    def height(self):
        return self.texels.shape[0]

    @property
    def wide(self):
        """More than 8 bits in some channel: llvmpipe's 8-bit (AoS) filtering does not apply."""
        return max(self.bits) > 8


class TextureParams:
    """The parameters of a texture object (glTexParameter), saved by GL_TEXTURE_BIT."""

    def __init__(self):
        self.min_filter = C.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = C.GL_LINEAR
        self.wrap_s = self.wrap_t = self.wrap_r = C.GL_REPEAT
        self.border_color = (0.0, 0.0, 0.0, 0.0)
        self.priority = 1.0
        self.min_lod, self.max_lod = -1000.0, 1000.0
        self.base_level, self.max_level = 0, 1000
        self.lod_bias = 0.0
        self.generate_mipmap = False


class TextureObject:
    """A texture object (3.8.12): its target (fixed by the first glBindTexture), parameters and
    levels.  ``layout_version`` changes whenever a level is added, removed or resized (the
    packed form must be rebuilt); a glTexSubImage only writes texels in place."""

    def __init__(self, name, target=0):
        self.name = name
        self.target = target
        self.params = TextureParams()
        self.levels = [None] * MAX_TEXTURE_LEVELS
        self.layout_version = 0
        self.packed = None            # softgl.fragment.texture's cache: (layout_version, ...)

    def set_level(self, level, texels, internal_format):
        self.levels[level] = Level(texels, internal_format)
        self.layout_version += 1

    def base(self):
        """The base level (GL_TEXTURE_BASE_LEVEL), or None."""
        b = self.params.base_level
        return self.levels[b] if b < MAX_TEXTURE_LEVELS else None

    def last_level(self):
        """Index of the last level a mipmap filter uses: the chain from the base level down to
        1x1, cut at GL_TEXTURE_MAX_LEVEL."""
        base = self.base()
        p = self.params
        size = max(base.width, base.height if self.target == C.GL_TEXTURE_2D else 1)
        return min(p.base_level + int(size).bit_length() - 1, p.max_level, MAX_TEXTURE_LEVELS - 1)

    def complete(self):
        """Texture completeness (3.8.10) under the current min filter: a base level with a
        positive size; for a mipmap filter, every level down to the last with the halved sizes
        and the same internal format.  An incomplete texture disables its unit."""
        base = self.base()
        if base is None or base.width == 0 or base.height == 0:
            return False
        p = self.params
        if p.min_filter in (C.GL_NEAREST, C.GL_LINEAR):
            return True
        if p.base_level > p.max_level:
            return False
        w, h = base.width, base.height
        for i in range(p.base_level + 1, self.last_level() + 1):
            w, h = max(1, w // 2), max(1, h // 2)
            lvl = self.levels[i]
            if lvl is None or lvl.width != w or lvl.height != (h if self.target == C.GL_TEXTURE_2D
                                                                else 1) \
                    or lvl.internal_format != base.internal_format:
                return False
        return True


class TextureUnit:
    """One texture unit's server state (3.8.13, 2.11.4) and its current texture coordinates."""

    def __init__(self, defaults, stack, array):
        self.bound = dict(defaults)                    # target -> TextureObject
        self.enables = {cap: False for cap in UNIT_CAPS}   # while another unit is active
        self.env_mode = C.GL_MODULATE
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.lod_bias = 0.0
        self.gen_mode = {c: C.GL_EYE_LINEAR for c in COORDS}
        planes = {C.GL_S: (1.0, 0.0, 0.0, 0.0), C.GL_T: (0.0, 1.0, 0.0, 0.0),
                  C.GL_R: (0.0, 0.0, 0.0, 0.0), C.GL_Q: (0.0, 0.0, 0.0, 0.0)}
        self.object_plane = dict(planes)
        self.eye_plane = dict(planes)                  # in eye space (taken at the glTexGen)
        self.texcoord = (0.0, 0.0, 0.0, 1.0)           # GL_CURRENT_BIT
        self.stack = stack                             # while another unit is active
        self.array = array                             # while another unit is client-active
        self.array_enabled = False


class TextureState:
    """All texture state of one context."""

    def __init__(self, st, matrix_stack, client_array):
        """``st``: the State this belongs to (unit 0 takes over its texture matrix stack);
        ``matrix_stack`` / ``client_array``: the classes of a texture matrix stack and of a
        client array, for the other units."""
        self.defaults = {t: TextureObject(0, t) for t in TARGETS}
        self.objects = {}                              # name -> TextureObject (bound once)
        self.reserved = set()                          # names from glGenTextures, not yet bound
        self.proxies = {C.GL_PROXY_TEXTURE_1D: TextureObject(0, C.GL_TEXTURE_1D),
                        C.GL_PROXY_TEXTURE_2D: TextureObject(0, C.GL_TEXTURE_2D)}
        self.next_name = 1
        depth = st.stacks[C.GL_TEXTURE].max_depth
        st.arrays.setdefault(C.GL_TEXTURE_COORD_ARRAY, client_array())
        self.units = [TextureUnit(self.defaults, st.stacks[C.GL_TEXTURE] if i == 0 else
                                  matrix_stack(depth),
                                  st.arrays[C.GL_TEXTURE_COORD_ARRAY] if i == 0 else
                                  client_array()) for i in range(MAX_TEXTURE_UNITS)]
        self.active = 0
        self.client_active = 0
        self.others_on = False       # a unit other than the active one has a target enabled

    # --- names ---------------------------------------------------------------------------

    def gen_names(self, n):
        """n unused names, reserved until bound or deleted (Mesa hands out increasing names)."""
        first = self.next_name
        names = list(range(first, first + n))
        self.reserved.update(names)
        self.next_name = first + n
        return names

    def is_texture(self, name):
        return name in self.objects

    def delete(self, st, name):
        """glDeleteTextures of one name: units that had it bound get the default object."""
        obj = self.objects.pop(name, None)
        self.reserved.discard(name)
        if obj is None:
            return
        for unit in self.units:
            for target, bound in unit.bound.items():
                if bound is obj:
                    unit.bound[target] = self.defaults[target]

    def lookup_for_bind(self, target, name):
        """The object glBindTexture(target, name) binds (created on first bind); None when the
        name belongs to an object of another target (GL_INVALID_OPERATION)."""
        if name == 0:
            return self.defaults[target]
        obj = self.objects.get(name)
        if obj is None:
            obj = TextureObject(name, target)
            self.objects[name] = obj
            self.reserved.discard(name)
            self.next_name = max(self.next_name, name + 1)
        return obj if obj.target == target else None

    # --- units: the active unit's values live in State ----------------------------------

    def unit_enabled(self, st, u, cap):
        return st.enabled[cap] if u == self.active else self.units[u].enables[cap]

    def unit_stack(self, st, u):
        return st.stacks[C.GL_TEXTURE] if u == self.active else self.units[u].stack

    def set_active(self, st, u):
        if u == self.active:
            return
        old = self.units[self.active]
        old.enables = {cap: st.enabled[cap] for cap in UNIT_CAPS}
        old.stack = st.stacks[C.GL_TEXTURE]
        new = self.units[u]
        st.enabled.update(new.enables)
        st.stacks[C.GL_TEXTURE] = new.stack
        self.active = u
        self._update_others()

    def _update_others(self):
        self.others_on = any(unit.enables[t] for i, unit in enumerate(self.units)
                             if i != self.active for t in TARGETS)

    def unit_array(self, st, u):
        """(ClientArray, enabled) of unit u's texture-coordinate array."""
        if u == self.client_active:
            return st.arrays[C.GL_TEXTURE_COORD_ARRAY], st.client_enabled[C.GL_TEXTURE_COORD_ARRAY]
        return self.units[u].array, self.units[u].array_enabled

    def set_client_active(self, st, u):
        if u == self.client_active:
            return
        old = self.units[self.client_active]
        old.array = st.arrays[C.GL_TEXTURE_COORD_ARRAY]
        old.array_enabled = st.client_enabled[C.GL_TEXTURE_COORD_ARRAY]
        new = self.units[u]
        st.arrays[C.GL_TEXTURE_COORD_ARRAY] = new.array
        st.client_enabled[C.GL_TEXTURE_COORD_ARRAY] = new.array_enabled
        self.client_active = u

    def current_object(self, st, u):
        """The texture object unit u samples, or None when the unit is off: the enabled target
        of highest priority (2D over 1D) if it is complete (an incomplete texture disables the
        unit, as Mesa does; no fall-through to 1D)."""
        for target in (C.GL_TEXTURE_2D, C.GL_TEXTURE_1D):
            if self.unit_enabled(st, u, target):
                obj = self.units[u].bound[target]
                return obj if obj.complete() else None
        return None

    # --- glPushAttrib / glPopAttrib ------------------------------------------------------

    def save(self, st, mask):
        """What glPushAttrib(mask) saves of the texture state: GL_TEXTURE_BIT (active unit;
        per unit the bindings, the bound objects' parameters, environment, texgen, enables),
        GL_ENABLE_BIT (every unit's enables), GL_CURRENT_BIT (every unit's texcoords)."""
        saved = {}
        if mask & (C.GL_TEXTURE_BIT | C.GL_ENABLE_BIT):
            saved["enables"] = [{cap: self.unit_enabled(st, u, cap) for cap in UNIT_CAPS}
                                for u in range(MAX_TEXTURE_UNITS)]
        if mask & C.GL_CURRENT_BIT:
            saved["texcoords"] = [unit.texcoord for unit in self.units]
        if mask & C.GL_TEXTURE_BIT:
            saved["active"] = self.active
            saved["units"] = [
                ({t: (obj, copy.copy(obj.params)) for t, obj in unit.bound.items()},
                 unit.env_mode, unit.env_color, unit.lod_bias, dict(unit.gen_mode),
                 dict(unit.object_plane), dict(unit.eye_plane)) for unit in self.units]
        return saved

    def restore(self, st, saved):
        if "active" in saved:
            self.set_active(st, saved["active"])
            for unit, (bound, env_mode, env_color, bias, gen, obj_p, eye_p) in zip(
                    self.units, saved["units"]):
                for target, (obj, params) in bound.items():
                    alive = obj.name == 0 or self.objects.get(obj.name) is obj
                    unit.bound[target] = obj if alive else self.defaults[target]
                    if alive:
                        obj.params = params
                unit.env_mode, unit.env_color, unit.lod_bias = env_mode, env_color, bias
                unit.gen_mode, unit.object_plane, unit.eye_plane = gen, obj_p, eye_p
        if "enables" in saved:
            for u, enables in enumerate(saved["enables"]):
                if u == self.active:
                    st.enabled.update(enables)
                else:
                    self.units[u].enables = dict(enables)
            self._update_others()
        if "texcoords" in saved:
            for unit, tc in zip(self.units, saved["texcoords"]):
                unit.texcoord = tc


def quantize(rgba8, bits):
    """Round the (swizzled) 8-bit channels to the internal format's channel sizes as Mesa's
    texstore does (``(x * (2^b - 1) + 127) / 255``) and expand them back to 8 bits by bit
    replication, as the sampler reads them.  ``bits``: a Level's (R, G, B, A, L, I) sizes; a
    size of 0 or >= 8 leaves the channel as it is."""
    red, green, blue, alpha, lum, inten = bits
    out = rgba8
    for c, b in enumerate((red or lum or inten, green or lum or inten, blue or lum or inten,
                              alpha or inten)):
        if 0 < b < 8:
            if out is rgba8:
                out = rgba8.copy()
            q = (out[..., c].astype(np.uint32) * ((1 << b) - 1) + 127) // 255
            v = np.zeros_like(q)
            shift = 8 - b
            while shift > -b:                      # replicate the b bits down to 8
                v |= (q << shift) if shift >= 0 else (q >> -shift)
                shift -= b
            out[..., c] = v
    return out
