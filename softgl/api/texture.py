"""Texture entry points (3.8, 2.11.4, 2.7 glMultiTexCoord, 2.8 glTexCoordPointer): objects and
names, images (glTexImage, glTexSubImage, glCopyTexImage, glGetTexImage), parameters, the
texture environment, texture-coordinate generation, multitexture units and their ARB names.

Images are unpacked through softgl.pixels.transfer with the context's unpack state, converted
to the internal format's base format (L and I take R, A takes A, 3.8.1) and stored once per
level, swizzled and quantized as llvmpipe's sampler reads them (softgl.state.texture).  A
misused call sets the GL error the specification names and changes nothing; data too short
for the image is a ValueError naming the argument, raised before anything is stored.
"""
import numpy as np

from .. import constants as C
from ..fragment.texture import downsample
from ..geometry.matrices import inverse
from ..pixels import transfer
from ..state.texture import (COORDS, ENV_MODES, GEN_MODES, INTERNAL_FORMATS, MAG_FILTERS,
                             MAX_TEXTURE_LEVELS, MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS, MIN_FILTERS,
                             TARGETS, WRAPS, Level, TextureObject, quantize)
from . import query
from ._entry import as_enum, as_float, as_int, as_vector, entry, reject
from .geometry import _pointer, set_texcoord

# formats glTexImage / glTexSubImage take (3.8.1): every colour format of glDrawPixels
TEX_FORMATS = {f for f in transfer.FORMATS if f != C.GL_DEPTH_COMPONENT}
PROXIES = {C.GL_PROXY_TEXTURE_1D: C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_2D: C.GL_TEXTURE_2D}


def _tex(ctx):
    return ctx.state.texture


def _target(target, targets=TARGETS):
    target = as_enum(target, "target")
    if target not in targets:
        reject(C.GL_INVALID_ENUM)
    return target


def _bound(ctx, target):
    tex = _tex(ctx)
    return tex.units[tex.active].bound[target]


def _unit(texture, what="texture"):
    """GL_TEXTUREi -> i; GL_INVALID_ENUM beyond the units softgl has."""
    u = as_enum(texture, what) - C.GL_TEXTURE0
    if not 0 <= u < MAX_TEXTURE_UNITS:
        reject(C.GL_INVALID_ENUM)
    return u


def _names(textures, n=None):
    """Texture names from PyOpenGL's forms: an int, or a sequence / array (first n)."""
    a = np.asarray(textures).reshape(-1)
    if a.size and not np.issubdtype(a.dtype, np.integer):
        if not np.all(np.mod(a, 1) == 0):
            raise TypeError(f"texture names must be integers, got {a.dtype}")
    a = a.astype(np.int64)
    if n is not None:
        if n < 0:
            reject(C.GL_INVALID_VALUE)
        if a.size < n:
            raise ValueError(f"textures: {n} names needed, got {a.size}")
        a = a[:n]
    return [int(v) for v in a]


# --- names and objects (3.8.12) ------------------------------------------------------------

@entry(compiled=False)
def glGenTextures(ctx, n, textures=None):
    """n unused texture names, as PyOpenGL returns them: one np.uint32 for n == 1, else a
    uint32 array; ``textures`` (PyOpenGL's two-argument form) is filled as well."""
    n = as_int(n, "n")
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    if textures is not None and np.asarray(textures).size < n:
        raise ValueError(f"glGenTextures: textures holds {np.asarray(textures).size} names,"
                         f" {n} asked for")
    names = np.array(_tex(ctx).gen_names(n), np.uint32)
    if textures is not None:
        if isinstance(textures, np.ndarray):
            textures.reshape(-1)[:n] = names
        else:
            for i, v in enumerate(names):
                textures[i] = int(v)
    return names[0] if n == 1 else names


@entry
def glBindTexture(ctx, target, texture):
    target = _target(target)
    name = as_int(texture, "texture")
    if name < 0:
        reject(C.GL_INVALID_VALUE)
    obj = _tex(ctx).lookup_for_bind(target, name)
    if obj is None:                       # the name holds a texture of the other dimension
        reject(C.GL_INVALID_OPERATION)
    tex = _tex(ctx)
    tex.units[tex.active].bound[target] = obj


@entry(compiled=False)
def glDeleteTextures(ctx, textures, array=None):
    """glDeleteTextures(names) or PyOpenGL's glDeleteTextures(n, names)."""
    names = _names(textures) if array is None else _names(array, as_int(textures, "n"))
    for name in names:
        if name > 0:
            _tex(ctx).delete(ctx.state, name)


@entry(compiled=False)
def glIsTexture(ctx, texture):
    return C.GL_TRUE if _tex(ctx).is_texture(as_int(texture, "texture")) else C.GL_FALSE


@entry(compiled=False)
def glAreTexturesResident(ctx, *args):
    """Every texture is resident: GL_TRUE for each name (PyOpenGL returns the array), after
    checking them (GL_INVALID_VALUE for 0 or a name that is not a texture)."""
    if len(args) == 1:
        names = _names(args[0])
    elif len(args) in (2, 3):
        try:
            names = _names(args[1], as_int(args[0], "n"))
        except TypeError:
            names = _names(args[0])
    else:
        raise TypeError("glAreTexturesResident takes (textures), (n, textures) or"
                        " (n, textures, residences)")
    if any(not _tex(ctx).is_texture(n) for n in names):
        reject(C.GL_INVALID_VALUE)
    return np.ones(len(names), np.uint8)


@entry
def glPrioritizeTextures(ctx, *args):
    """glPrioritizeTextures(n, textures, priorities) (or (textures, priorities)); priorities
    are clamped to [0, 1]; names that are not textures are ignored."""
    if len(args) == 3:
        n = as_int(args[0], "n")
        names = _names(args[1], n)
        prios = np.asarray(args[2], np.float64).reshape(-1)
    elif len(args) == 2:
        names = _names(args[0])
        prios = np.asarray(args[1], np.float64).reshape(-1)
        n = len(names)
    else:
        raise TypeError("glPrioritizeTextures takes (n, textures, priorities)")
    if prios.size < n:
        raise ValueError(f"glPrioritizeTextures: {n} priorities needed, got {prios.size}")
    for name, p in zip(names, prios[:n]):
        obj = _tex(ctx).objects.get(name)
        if obj is not None:
            obj.params.priority = float(min(max(p, 0.0), 1.0))


# --- images ----------------------------------------------------------------------------------

def _check_level(level, border=0):
    level = as_int(level, "level")
    if not 0 <= level < MAX_TEXTURE_LEVELS:
        reject(C.GL_INVALID_VALUE)
    return level


def _check_size(size, border, level):
    """A width or height including the border: GL_INVALID_VALUE when negative or larger than
    the level allows (GL_MAX_TEXTURE_SIZE >> level).  Non-power-of-two sizes are accepted, as
    Mesa accepts them (ARB_texture_non_power_of_two)."""
    inner = size - 2 * border
    if size < 0 or inner < 0 or inner > (MAX_TEXTURE_SIZE >> level):
        reject(C.GL_INVALID_VALUE)
    return inner


def _check_internal(internalformat):
    fmt = as_int(internalformat, "internalformat")
    if fmt not in INTERNAL_FORMATS:
        reject(C.GL_INVALID_VALUE)
    return fmt


def _check_format(fmt, gltype):
    fmt, gltype = as_enum(fmt, "format"), as_enum(gltype, "type")
    err = transfer.check(fmt, gltype, TEX_FORMATS)
    if err is not None:
        reject(err)
    return fmt, gltype


def _client_rgba8(ctx, pixels, width, height, fmt, gltype, what):
    """Client pixels -> (height, width, 4) uint8 RGBA as table 3.15 builds it (rows as in
    memory).  8-bit data stays integer; other types go through [0, 1] floats and round half
    to even to 8 bits, as Mesa's texstore does."""
    store = ctx.state.pixel_store
    if gltype == C.GL_UNSIGNED_BYTE:
        comps = transfer.unpack_raw(pixels, width, height, fmt, gltype, store, what)
        return _ubyte_rgba(comps, fmt)
    values = transfer.normalize(transfer.unpack_raw(pixels, width, height, fmt, gltype, store,
                                                    what), gltype)
    return np.rint(transfer.to_rgba(values, fmt) * 255.0).astype(np.uint8)


def _ubyte_rgba(comps, fmt):
    h, w = comps.shape[:2]
    out = np.empty((h, w, 4), np.uint8)
    out[..., 3] = 255
    if fmt == C.GL_RGBA:
        out[...] = comps
    elif fmt == C.GL_RGB:
        out[..., :3] = comps
    elif fmt == C.GL_BGRA:
        out[...] = comps[..., [2, 1, 0, 3]]
    elif fmt == C.GL_BGR:
        out[..., :3] = comps[..., [2, 1, 0]]
    elif fmt in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA):
        out[..., :3] = comps[..., :1]
        if fmt == C.GL_LUMINANCE_ALPHA:
            out[..., 3] = comps[..., 1]
    elif fmt == C.GL_ALPHA:
        out[..., :3] = 0
        out[..., 3] = comps[..., 0]
    else:                                                   # GL_RED, GL_GREEN, GL_BLUE
        out[..., :3] = 0
        out[..., {C.GL_RED: 0, C.GL_GREEN: 1, C.GL_BLUE: 2}[fmt]] = comps[..., 0]
    return out


def to_texels(rgba8, internal_format):
    """(h, w, 4) uint8 RGBA -> the texels of an internal format as the sampler reads them:
    the base format's components (L and I take R, A takes A), swizzled back to RGBA
    (L -> L,L,L,1; A -> 0,0,0,A; I -> I,I,I,I; LA -> L,L,L,A; RGB -> R,G,B,1) and rounded to
    the format's channel sizes."""
    base, bits = INTERNAL_FORMATS[internal_format]
    out = np.empty(rgba8.shape, np.uint8)
    if base == C.GL_RGBA:
        out[...] = rgba8
    elif base == C.GL_RGB:
        out[..., :3] = rgba8[..., :3]
        out[..., 3] = 255
    elif base == C.GL_LUMINANCE:
        out[..., :3] = rgba8[..., :1]
        out[..., 3] = 255
    elif base == C.GL_LUMINANCE_ALPHA:
        out[..., :3] = rgba8[..., :1]
        out[..., 3] = rgba8[..., 3]
    elif base == C.GL_INTENSITY:
        out[...] = rgba8[..., :1]
    else:                                                   # GL_ALPHA
        out[..., :3] = 0
        out[..., 3] = rgba8[..., 3]
    return quantize(out, bits)


def _store(ctx, obj, level, texels, internal_format):
    obj.set_level(level, np.ascontiguousarray(texels), internal_format)
    if level == obj.params.base_level and obj.params.generate_mipmap:
        generate_mipmaps(obj)


def generate_mipmaps(obj):
    """GL_GENERATE_MIPMAP (GL 1.4): the levels below the base level rebuilt from it.  llvmpipe
    generates them with a bilinear blit from each level to the next (util_gen_mipmap): the
    8-bit bilinear filter at the centre of each destination texel, with edge clamping."""
    base = obj.base()
    if base is None:
        return
    img = base.texels
    for level in range(obj.params.base_level + 1, obj.last_level() + 1):
        img = downsample(img, max(1, img.shape[1] // 2),
                         max(1, img.shape[0] // 2) if obj.target == C.GL_TEXTURE_2D else 1)
        obj.set_level(level, img, base.internal_format)


def _tex_image(ctx, target, level, internalformat, width, height, border, fmt, gltype, pixels,
               dims, what):
    proxy = target in PROXIES
    level = _check_level(level)
    internal = _check_internal(internalformat)
    border = as_int(border, "border")
    if border not in (0, 1):
        reject(C.GL_INVALID_VALUE)
    w = _check_size(width, border, level)
    h = _check_size(height, border, level) if dims == 2 else 1
    fmt, gltype = _check_format(fmt, gltype)
    tex = _tex(ctx)
    if proxy:
        # a proxy only records the image's size and format (GLU's closestFit asks for it)
        obj = tex.proxies[target]
        obj.set_level(level, np.broadcast_to(np.zeros(4, np.uint8), (h, w, 4)), internal)
        return
    obj = _bound(ctx, target)
    rows = height if dims == 2 else 1
    if pixels is None or w == 0 or h == 0:
        texels = np.zeros((h, w, 4), np.uint8)           # allocated, contents undefined
    else:
        rgba = _client_rgba8(ctx, pixels, width, rows, fmt, gltype, f"{what} pixels")
        # Mesa strips the border texels (teximage.c strip_texture_border): GL_CLAMP then
        # blends with GL_TEXTURE_BORDER_COLOR, never with border texels.
        rgba = rgba[border:rows - border, border:width - border] if dims == 2 else \
            rgba[:, border:width - border]
        texels = to_texels(rgba, internal)
    _store(ctx, obj, level, texels, internal)


def _sub_region(obj, level, xoffset, yoffset, width, height, dims):
    lvl = obj.levels[level]
    if lvl is None:
        reject(C.GL_INVALID_OPERATION)
    if width < 0 or height < 0 or xoffset < 0 or xoffset + width > lvl.width or (
            dims == 2 and (yoffset < 0 or yoffset + height > lvl.height)):
        reject(C.GL_INVALID_VALUE)
    return lvl


def _write_sub(ctx, obj, lvl, level, x, y, texels):
    """Texels written in place (glTexSubImage, glCopyTexSubImage): after the draws handed to
    other threads that may still sample them (softgl.raster.triangles)."""
    ctx.finish_drawing()
    h, w = texels.shape[:2]
    lvl.texels[y:y + h, x:x + w] = texels
    if level == obj.params.base_level and obj.params.generate_mipmap:
        generate_mipmaps(obj)


def _tex_sub_image(ctx, target, level, xoffset, yoffset, width, height, fmt, gltype, pixels,
                   dims, what):
    target = _target(target)
    level = _check_level(level)
    x, y = as_int(xoffset, "xoffset"), as_int(yoffset, "yoffset")
    w, h = as_int(width, "width"), as_int(height, "height")
    fmt, gltype = _check_format(fmt, gltype)
    obj = _bound(ctx, target)
    lvl = _sub_region(obj, level, x, y, w, h, dims)
    if w == 0 or h == 0:
        return
    if pixels is None:
        raise ValueError(f"{what}: pixels is None")
    rgba = _client_rgba8(ctx, pixels, w, h, fmt, gltype, f"{what} pixels")
    _write_sub(ctx, obj, lvl, level, x, y, to_texels(rgba, lvl.internal_format))


@entry
def glTexImage1D(ctx, target, level, internalformat, width, border, format, type, pixels):
    target = _target(target, (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D))
    _tex_image(ctx, target, level, internalformat, as_int(width, "width"), 1,
               as_int(border, "border"), format, type, pixels, 1, "glTexImage1D")


@entry
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type,
                 pixels):
    target = _target(target, (C.GL_TEXTURE_2D, C.GL_PROXY_TEXTURE_2D))
    _tex_image(ctx, target, level, internalformat, as_int(width, "width"),
               as_int(height, "height"), as_int(border, "border"), format, type, pixels, 2,
               "glTexImage2D")


@entry
def glTexSubImage1D(ctx, target, level, xoffset, width, format, type, pixels):
    _target(target, (C.GL_TEXTURE_1D,))
    _tex_sub_image(ctx, target, level, xoffset, 0, width, 1, format, type, pixels, 1,
                   "glTexSubImage1D")


@entry
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    _target(target, (C.GL_TEXTURE_2D,))
    _tex_sub_image(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels,
                   2, "glTexSubImage2D")


def _framebuffer_rgba8(ctx, x, y, w, h):
    """The colour buffer's (h, w, 4) rectangle at (x, y), rows bottom first; pixels outside
    the window read as 0 (undefined in GL)."""
    fb = ctx.framebuffer
    out = np.zeros((h, w, 4), np.uint8)
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, fb.width), min(y + h, fb.height)
    if x1 > x0 and y1 > y0:
        out[y0 - y:y1 - y, x0 - x:x1 - x] = fb.color[y0:y1, x0:x1]
    return out


@entry
def glCopyTexImage1D(ctx, target, level, internalformat, x, y, width, border):
    _target(target, (C.GL_TEXTURE_1D,))
    level, internal = _check_level(level), _check_internal(internalformat)
    border = as_int(border, "border")
    if border not in (0, 1):
        reject(C.GL_INVALID_VALUE)
    width = as_int(width, "width")
    w = _check_size(width, border, level)
    rgba = _framebuffer_rgba8(ctx, as_int(x, "x"), as_int(y, "y"), width, 1)
    _store(ctx, _bound(ctx, C.GL_TEXTURE_1D), level,
           to_texels(rgba[:, border:border + w], internal), internal)


@entry
def glCopyTexImage2D(ctx, target, level, internalformat, x, y, width, height, border):
    _target(target, (C.GL_TEXTURE_2D,))
    level, internal = _check_level(level), _check_internal(internalformat)
    border = as_int(border, "border")
    if border not in (0, 1):
        reject(C.GL_INVALID_VALUE)
    width, height = as_int(width, "width"), as_int(height, "height")
    w, h = _check_size(width, border, level), _check_size(height, border, level)
    rgba = _framebuffer_rgba8(ctx, as_int(x, "x"), as_int(y, "y"), width, height)
    _store(ctx, _bound(ctx, C.GL_TEXTURE_2D), level,
           to_texels(rgba[border:border + h, border:border + w], internal), internal)


@entry
def glCopyTexSubImage1D(ctx, target, level, xoffset, x, y, width):
    _target(target, (C.GL_TEXTURE_1D,))
    level = _check_level(level)
    xo, w = as_int(xoffset, "xoffset"), as_int(width, "width")
    obj = _bound(ctx, C.GL_TEXTURE_1D)
    lvl = _sub_region(obj, level, xo, 0, w, 1, 1)
    rgba = _framebuffer_rgba8(ctx, as_int(x, "x"), as_int(y, "y"), w, 1)
    _write_sub(ctx, obj, lvl, level, xo, 0, to_texels(rgba, lvl.internal_format))


@entry
def glCopyTexSubImage2D(ctx, target, level, xoffset, yoffset, x, y, width, height):
    _target(target, (C.GL_TEXTURE_2D,))
    level = _check_level(level)
    xo, yo = as_int(xoffset, "xoffset"), as_int(yoffset, "yoffset")
    w, h = as_int(width, "width"), as_int(height, "height")
    obj = _bound(ctx, C.GL_TEXTURE_2D)
    lvl = _sub_region(obj, level, xo, yo, w, h, 2)
    rgba = _framebuffer_rgba8(ctx, as_int(x, "x"), as_int(y, "y"), w, h)
    _write_sub(ctx, obj, lvl, level, xo, yo, to_texels(rgba, lvl.internal_format))


# glGetTexImage returns the base format's components (Mesa: L, I -> (L, 0, 0, 1); LA ->
# (L, 0, 0, A); A -> (0, 0, 0, A); RGB -> (R, G, B, 1)), then the format's selection of them.
_GET_FORMATS = {C.GL_RGBA: (0, 1, 2, 3), C.GL_RGB: (0, 1, 2), C.GL_BGRA: (2, 1, 0, 3),
                C.GL_BGR: (2, 1, 0), C.GL_RED: (0,), C.GL_GREEN: (1,), C.GL_BLUE: (2,),
                C.GL_ALPHA: (3,), C.GL_LUMINANCE: (0,), C.GL_LUMINANCE_ALPHA: (0, 3)}


@entry(compiled=False)
def glGetTexImage(ctx, target, level, format, type, outputType=bytes):
    """The texels of a level as PyOpenGL returns them: bytes for GL_UNSIGNED_BYTE (rows
    first row first, tightly packed), else an array shaped (width, height[, n])."""
    target = _target(target)
    level = _check_level(level)
    fmt, typ = as_enum(format, "format"), as_enum(type, "type")
    if fmt not in _GET_FORMATS or typ not in transfer.READ_TYPES:
        reject(C.GL_INVALID_ENUM)
    lvl = _bound(ctx, target).levels[level]
    if lvl is None:
        return transfer.pack(np.zeros((0, 0, len(_GET_FORMATS[fmt]))), typ,
                             outputType is bytes)
    rgba = lvl.texels.astype(np.float64) / 255.0
    if lvl.base_format in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY):
        rgba[..., 1:3] = 0.0
    if lvl.base_format == C.GL_INTENSITY:
        rgba[..., 3] = 1.0
    return transfer.pack(rgba[..., list(_GET_FORMATS[fmt])], typ, outputType is bytes)


# --- parameters (3.8.4) ------------------------------------------------------------------------

_ENUM_PARAMS = {C.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
                C.GL_TEXTURE_MAG_FILTER: ("mag_filter", MAG_FILTERS),
                C.GL_TEXTURE_WRAP_S: ("wrap_s", WRAPS), C.GL_TEXTURE_WRAP_T: ("wrap_t", WRAPS),
                C.GL_TEXTURE_WRAP_R: ("wrap_r", WRAPS)}
_FLOAT_PARAMS = {C.GL_TEXTURE_MIN_LOD: "min_lod", C.GL_TEXTURE_MAX_LOD: "max_lod",
                 C.GL_TEXTURE_LOD_BIAS: "lod_bias"}
_LEVEL_PARAMS = {C.GL_TEXTURE_BASE_LEVEL: "base_level", C.GL_TEXTURE_MAX_LEVEL: "max_level"}


def _normalized_int(v):
    """An integer colour component of a *iv call -> [-1, 1] (2.3, table 2.7)."""
    return (2.0 * v + 1.0) / (2.0 ** 32 - 1.0)


def _tex_parameter(ctx, target, pname, values, integer, vector):
    target = _target(target)
    pname = as_enum(pname, "pname")
    p = _bound(ctx, target).params
    if pname == C.GL_TEXTURE_BORDER_COLOR:
        if not vector:
            reject(C.GL_INVALID_ENUM)
        v = as_vector(values, 4, "params")
        v = [_normalized_int(c) for c in v] if integer else list(v)
        p.border_color = tuple(min(max(float(c), 0.0), 1.0) for c in v)
        return
    value = as_vector(values, 1, "params")[0] if vector else values
    if pname in _ENUM_PARAMS:
        attr, allowed = _ENUM_PARAMS[pname]
        v = as_float(value, "param")
        if not float(v).is_integer() or int(v) not in allowed:
            reject(C.GL_INVALID_ENUM)
        setattr(p, attr, int(v))
    elif pname == C.GL_TEXTURE_PRIORITY:
        p.priority = min(max(as_float(value, "param"), 0.0), 1.0)
    elif pname in _FLOAT_PARAMS:
        setattr(p, _FLOAT_PARAMS[pname], as_float(value, "param"))
    elif pname in _LEVEL_PARAMS:
        v = int(round(as_float(value, "param")))
        if v < 0:
            reject(C.GL_INVALID_VALUE)
        setattr(p, _LEVEL_PARAMS[pname], v)
    elif pname == C.GL_GENERATE_MIPMAP:
        p.generate_mipmap = bool(as_float(value, "param"))
    else:
        reject(C.GL_INVALID_ENUM)


@entry
def glTexParameteri(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, param, True, False)


@entry
def glTexParameterf(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, param, False, False)


@entry
def glTexParameteriv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, params, True, True)


@entry
def glTexParameterfv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, params, False, True)


def _tex_parameter_values(ctx, target, pname):
    """(values, kind) of glGetTexParameter: kind "e" enums/ints, "f" floats, "n" colours."""
    target = _target(target)
    pname = as_enum(pname, "pname")
    p = _bound(ctx, target).params
    if pname == C.GL_TEXTURE_BORDER_COLOR:
        return p.border_color, "n"
    if pname in _ENUM_PARAMS:
        return (getattr(p, _ENUM_PARAMS[pname][0]),), "e"
    if pname == C.GL_TEXTURE_PRIORITY:
        return (p.priority,), "f"
    if pname in _FLOAT_PARAMS:
        return (getattr(p, _FLOAT_PARAMS[pname]),), "f"
    if pname in _LEVEL_PARAMS:
        return (getattr(p, _LEVEL_PARAMS[pname]),), "e"
    if pname == C.GL_GENERATE_MIPMAP:
        return (int(p.generate_mipmap),), "e"
    if pname == C.GL_TEXTURE_RESIDENT:
        return (1,), "e"
    reject(C.GL_INVALID_ENUM)


def _as_ints(values, kind):
    if kind == "n":
        return np.clip(np.round(((2.0 ** 32 - 1) * np.asarray(values, np.float64) - 1) / 2),
                       -2 ** 31, 2 ** 31 - 1).astype(np.int32)
    return np.round(np.asarray(values, np.float64)).astype(np.int32)


def _shape(a):
    return a[0] if a.shape == (1,) else a


@entry
def glGetTexParameteriv(ctx, target, pname, params=None):
    values, kind = _tex_parameter_values(ctx, target, pname)
    return _shape(_as_ints(values, kind))


@entry
def glGetTexParameterfv(ctx, target, pname, params=None):
    values, kind = _tex_parameter_values(ctx, target, pname)
    return _shape(np.asarray(values, np.float32))


_LEVEL_SIZES = {C.GL_TEXTURE_RED_SIZE: 0, C.GL_TEXTURE_GREEN_SIZE: 1, C.GL_TEXTURE_BLUE_SIZE: 2,
                C.GL_TEXTURE_ALPHA_SIZE: 3, C.GL_TEXTURE_LUMINANCE_SIZE: 4,
                C.GL_TEXTURE_INTENSITY_SIZE: 5}


def _level_parameter(ctx, target, level, pname):
    target = _target(target, TARGETS + tuple(PROXIES))
    level = _check_level(level)
    pname = as_enum(pname, "pname")
    tex = _tex(ctx)
    obj = tex.proxies[target] if target in PROXIES else _bound(ctx, target)
    lvl = obj.levels[level]
    known = (C.GL_TEXTURE_WIDTH, C.GL_TEXTURE_HEIGHT, C.GL_TEXTURE_DEPTH,
             C.GL_TEXTURE_INTERNAL_FORMAT, C.GL_TEXTURE_BORDER, C.GL_TEXTURE_COMPRESSED)
    if pname not in known and pname not in _LEVEL_SIZES:
        reject(C.GL_INVALID_ENUM)
    if lvl is None:
        # no image: zeros, and internal format 1 (as Mesa answers)
        return 1 if pname == C.GL_TEXTURE_INTERNAL_FORMAT else 0
    if pname == C.GL_TEXTURE_WIDTH:
        return lvl.width
    if pname == C.GL_TEXTURE_HEIGHT:
        return lvl.height
    if pname == C.GL_TEXTURE_DEPTH:
        return 1
    if pname == C.GL_TEXTURE_INTERNAL_FORMAT:
        return lvl.internal_format
    if pname in (C.GL_TEXTURE_BORDER, C.GL_TEXTURE_COMPRESSED):
        return 0                         # borders are stripped at upload, as Mesa does
    return lvl.bits[_LEVEL_SIZES[pname]]


@entry
def glGetTexLevelParameteriv(ctx, target, level, pname, params=None):
    return np.int32(_level_parameter(ctx, target, level, pname))


@entry
def glGetTexLevelParameterfv(ctx, target, level, pname, params=None):
    return np.float32(_level_parameter(ctx, target, level, pname))


# --- the texture environment (3.8.13) ----------------------------------------------------------

# the GL 1.3 combiner parameters (GL_COMBINE_RGB .. GL_OPERAND2_ALPHA): not implemented yet
_NOT_YET_ENV = {C.GL_COMBINE_RGB, C.GL_COMBINE_ALPHA, C.GL_RGB_SCALE, C.GL_ALPHA_SCALE,
                *range(C.GL_SOURCE0_RGB, C.GL_OPERAND2_ALPHA + 1)}


def _tex_env(ctx, target, pname, values, integer, vector):
    target, pname = as_enum(target, "target"), as_enum(pname, "pname")
    tex = _tex(ctx)
    unit = tex.units[tex.active]
    if target == C.GL_TEXTURE_FILTER_CONTROL:
        if pname != C.GL_TEXTURE_LOD_BIAS:
            reject(C.GL_INVALID_ENUM)
        unit.lod_bias = as_float(as_vector(values, 1)[0] if vector else values, "param")
        return
    if target != C.GL_TEXTURE_ENV:
        reject(C.GL_INVALID_ENUM)
    if pname == C.GL_TEXTURE_ENV_COLOR:
        if not vector:
            reject(C.GL_INVALID_ENUM)
        v = as_vector(values, 4, "params")
        v = [_normalized_int(c) for c in v] if integer else list(v)
        unit.env_color = tuple(min(max(float(c), 0.0), 1.0) for c in v)
    elif pname == C.GL_TEXTURE_ENV_MODE:
        mode = as_float(as_vector(values, 1)[0] if vector else values, "param")
        if mode == C.GL_COMBINE:
            raise NotImplementedError("glTexEnv GL_TEXTURE_ENV_MODE GL_COMBINE: softgl has the"
                                      " GL 1.1 modes (MODULATE, DECAL, BLEND, REPLACE) and"
                                      " GL_ADD, not the combiners yet")
        if not float(mode).is_integer() or int(mode) not in ENV_MODES:
            reject(C.GL_INVALID_ENUM)
        unit.env_mode = int(mode)
    elif pname in _NOT_YET_ENV:
        raise NotImplementedError(f"glTexEnv pname {pname:#x}: softgl has no texture combiners"
                                  " (GL_COMBINE) yet")
    else:
        reject(C.GL_INVALID_ENUM)


@entry
def glTexEnvi(ctx, target, pname, param):
    _tex_env(ctx, target, pname, param, True, False)


@entry
def glTexEnvf(ctx, target, pname, param):
    _tex_env(ctx, target, pname, param, False, False)


@entry
def glTexEnviv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, params, True, True)


@entry
def glTexEnvfv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, params, False, True)


def _tex_env_values(ctx, target, pname):
    target, pname = as_enum(target, "target"), as_enum(pname, "pname")
    tex = _tex(ctx)
    unit = tex.units[tex.active]
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        return (unit.lod_bias,), "f"
    if target != C.GL_TEXTURE_ENV:
        reject(C.GL_INVALID_ENUM)
    if pname == C.GL_TEXTURE_ENV_MODE:
        return (unit.env_mode,), "e"
    if pname == C.GL_TEXTURE_ENV_COLOR:
        return unit.env_color, "n"
    reject(C.GL_INVALID_ENUM)


@entry
def glGetTexEnviv(ctx, target, pname, params=None):
    values, kind = _tex_env_values(ctx, target, pname)
    return _shape(_as_ints(values, kind))


@entry
def glGetTexEnvfv(ctx, target, pname, params=None):
    values, kind = _tex_env_values(ctx, target, pname)
    return _shape(np.asarray(values, np.float32))


# --- texture-coordinate generation (2.11.4) --------------------------------------------------

def _tex_gen(ctx, coord, pname, values, vector):
    coord, pname = as_enum(coord, "coord"), as_enum(pname, "pname")
    if coord not in COORDS:
        reject(C.GL_INVALID_ENUM)
    tex = _tex(ctx)
    unit = tex.units[tex.active]
    if pname == C.GL_TEXTURE_GEN_MODE:
        mode = as_float(as_vector(values, 1)[0] if vector else values, "param")
        if mode in (C.GL_NORMAL_MAP, C.GL_REFLECTION_MAP):
            raise NotImplementedError("glTexGen GL_NORMAL_MAP / GL_REFLECTION_MAP (cube maps):"
                                      " softgl has no cube-map textures yet")
        if not float(mode).is_integer() or int(mode) not in GEN_MODES or (
                int(mode) == C.GL_SPHERE_MAP and coord in (C.GL_R, C.GL_Q)):
            reject(C.GL_INVALID_ENUM)
        unit.gen_mode[coord] = int(mode)
    elif pname in (C.GL_OBJECT_PLANE, C.GL_EYE_PLANE):
        if not vector:
            reject(C.GL_INVALID_ENUM)
        p = np.asarray(as_vector(values, 4, "params"), np.float64)
        if pname == C.GL_OBJECT_PLANE:
            unit.object_plane[coord] = tuple(float(v) for v in p)
        else:
            # taken under the modelview of this moment: p' = p . M^-1 (2.11.4), as Mesa does
            eye_from_object = ctx.state.stacks[C.GL_MODELVIEW].top
            unit.eye_plane[coord] = tuple(float(v) for v in p @ inverse(eye_from_object))
    else:
        reject(C.GL_INVALID_ENUM)


@entry
def glTexGeni(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, param, False)


@entry
def glTexGenf(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, param, False)


@entry
def glTexGend(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, param, False)


@entry
def glTexGeniv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, params, True)


@entry
def glTexGenfv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, params, True)


@entry
def glTexGendv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, params, True)


def _tex_gen_values(ctx, coord, pname):
    coord, pname = as_enum(coord, "coord"), as_enum(pname, "pname")
    if coord not in COORDS:
        reject(C.GL_INVALID_ENUM)
    tex = _tex(ctx)
    unit = tex.units[tex.active]
    if pname == C.GL_TEXTURE_GEN_MODE:
        return (unit.gen_mode[coord],)
    if pname == C.GL_OBJECT_PLANE:
        return unit.object_plane[coord]
    if pname == C.GL_EYE_PLANE:
        return unit.eye_plane[coord]
    reject(C.GL_INVALID_ENUM)


@entry
def glGetTexGeniv(ctx, coord, pname, params=None):
    return _shape(np.round(np.asarray(_tex_gen_values(ctx, coord, pname))).astype(np.int32))


@entry
def glGetTexGenfv(ctx, coord, pname, params=None):
    return _shape(np.asarray(_tex_gen_values(ctx, coord, pname), np.float32))


@entry
def glGetTexGendv(ctx, coord, pname, params=None):
    return _shape(np.asarray(_tex_gen_values(ctx, coord, pname), np.float64))


# --- multitexture (GL 1.3) -----------------------------------------------------------------

@entry
def glActiveTexture(ctx, texture):
    _tex(ctx).set_active(ctx.state, _unit(texture))


@entry(compiled=False)
def glClientActiveTexture(ctx, texture):
    _tex(ctx).set_client_active(ctx.state, _unit(texture))


@entry(in_begin=True, compiled=False)      # (set_texcoord records it in a display list)
def _multi_tex_coord(ctx, target, s, t, r, q):
    set_texcoord(ctx, _unit(target, "target"), (s, t, r, q))


def _make_multi_tex_coords():
    out = {}
    for n in (1, 2, 3, 4):
        for ty in ("s", "i", "f", "d"):
            def mtc(target, *args, _n=n):
                if len(args) != _n:
                    raise TypeError(f"glMultiTexCoord{_n} takes a target and {_n} coordinates,"
                                    f" got {len(args)}")
                v = [as_float(a, "coordinate") for a in args] + [0.0, 0.0, 1.0][_n - 1:]
                _multi_tex_coord(target, *v[:4])

            def mtcv(target, v, _n=n):
                mtc(target, *tuple(np.asarray(v).reshape(-1)[:_n]), _n=_n)
            out[f"glMultiTexCoord{n}{ty}"] = mtc
            out[f"glMultiTexCoord{n}{ty}v"] = mtcv
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


_multi_tex_coord.__name__ = "glMultiTexCoord"
globals().update(_make_multi_tex_coords())


# --- the texture-coordinate array (2.8) ------------------------------------------------------

@entry(compiled=False)
def glTexCoordPointer(ctx, size, type, stride, pointer):
    """The client-active unit's texture-coordinate array (1-4 coordinates)."""
    _pointer(ctx, C.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer, (1, 2, 3, 4),
             (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE), "glTexCoordPointer")


def glTexCoordPointerf(pointer):
    a = np.asarray(pointer, dtype=np.float32)
    glTexCoordPointer(a.shape[-1] if a.ndim > 1 else 2, C.GL_FLOAT, 0, a)


def glTexCoordPointerd(pointer):
    a = np.asarray(pointer, dtype=np.float64)
    glTexCoordPointer(a.shape[-1] if a.ndim > 1 else 2, C.GL_DOUBLE, 0, a)


# --- glGet (through softgl.api.query) --------------------------------------------------------

def _register():
    def binding(target):
        def get(c):
            t = c.state.texture
            return (t.units[t.active].bound[target].name,)
        return get

    def array_field(field):
        def get(c):
            return (getattr(c.state.arrays[C.GL_TEXTURE_COORD_ARRAY], field),)
        return get

    query.register(C.GL_TEXTURE_BINDING_1D, binding(C.GL_TEXTURE_1D))
    query.register(C.GL_TEXTURE_BINDING_2D, binding(C.GL_TEXTURE_2D))
    query.register(C.GL_ACTIVE_TEXTURE, lambda c: (C.GL_TEXTURE0 + c.state.texture.active,))
    query.register(C.GL_CLIENT_ACTIVE_TEXTURE,
                   lambda c: (C.GL_TEXTURE0 + c.state.texture.client_active,))
    query.register(C.GL_MAX_TEXTURE_UNITS, lambda c: (MAX_TEXTURE_UNITS,))
    query.register(C.GL_MAX_TEXTURE_SIZE, lambda c: (MAX_TEXTURE_SIZE,))
    query.register(C.GL_MAX_TEXTURE_LOD_BIAS, lambda c: (16.0,), "f")
    query.register(C.GL_CURRENT_TEXTURE_COORDS,
                   lambda c: c.state.texture.units[c.state.texture.active].texcoord, "f")
    query.register(C.GL_TEXTURE_COORD_ARRAY_SIZE, array_field("size"))
    query.register(C.GL_TEXTURE_COORD_ARRAY_TYPE, array_field("type"))
    query.register(C.GL_TEXTURE_COORD_ARRAY_STRIDE, array_field("stride"))


_register()


# --- GL_ARB_multitexture: the same calls under the ARB names (OpenGL.GL.ARB.multitexture) ----

def glInitMultitextureARB():
    """PyOpenGL's extension check: softgl has multitexture."""
    return True


ARB_MULTITEXTURE = {
    "glActiveTextureARB": glActiveTexture, "glClientActiveTextureARB": glClientActiveTexture,
    "glInitMultitextureARB": glInitMultitextureARB,
    "GL_ACTIVE_TEXTURE_ARB": C.GL_ACTIVE_TEXTURE,
    "GL_CLIENT_ACTIVE_TEXTURE_ARB": C.GL_CLIENT_ACTIVE_TEXTURE,
    "GL_MAX_TEXTURE_UNITS_ARB": C.GL_MAX_TEXTURE_UNITS,
    **{f"GL_TEXTURE{i}_ARB": C.GL_TEXTURE0 + i for i in range(32)},
    **{f"{name}ARB": f for name, f in globals().items() if name.startswith("glMultiTexCoord")},
}


__all__ = sorted(n for n in globals() if n.startswith("gl") and callable(globals()[n]))
