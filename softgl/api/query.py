"""State queries (glGet*, glIsEnabled lives with glEnable) and glReadPixels, returning what
PyOpenGL returns: NumPy scalars for single values, arrays for vectors, GL's column-major matrices,
and glReadPixels' bytes for GL_UNSIGNED_BYTE / arrays of shape (width, height[, components])."""
import numpy as np

from .. import constants as C
from ..pixels import transfer
from ..geometry.matrices import to_gl
from ..state import CAPABILITIES, CLIENT_ARRAYS, MAX_VIEWPORT_DIM, PIXEL_STORE
from ..state.limits import (MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES, MAX_LIGHTS,
                            MAX_LIST_NESTING)
from ..vertex.viewport import SUBPIXEL_BITS
from ._entry import as_enum, as_int, entry, reject

# Each query: name -> (function of the context returning a sequence, kind).
# kind "i": integers/enums; "f": floats (rounded for glGetIntegerv); "n": normalised values
# (colours, depth range) that glGetIntegerv maps to [-2^31, 2^31 - 1]; "b": booleans.
_S = lambda f, kind="i": (f, kind)  # noqa: E731

_QUERIES = {
    C.GL_VIEWPORT: _S(lambda c: c.state.viewport),
    C.GL_DEPTH_RANGE: _S(lambda c: c.state.depth_range, "n"),
    C.GL_SCISSOR_BOX: _S(lambda c: c.state.scissor),
    C.GL_COLOR_CLEAR_VALUE: _S(lambda c: c.state.clear_color, "n"),
    C.GL_DEPTH_CLEAR_VALUE: _S(lambda c: (c.state.clear_depth,), "n"),
    C.GL_STENCIL_CLEAR_VALUE: _S(lambda c: (c.state.clear_stencil,)),
    C.GL_COLOR_WRITEMASK: _S(lambda c: c.state.color_mask, "b"),
    C.GL_DEPTH_WRITEMASK: _S(lambda c: (c.state.depth_mask,), "b"),
    C.GL_DEPTH_FUNC: _S(lambda c: (c.state.depth_func,)),
    C.GL_STENCIL_FUNC: _S(lambda c: (c.state.stencil_func[0],)),
    C.GL_STENCIL_REF: _S(lambda c: (c.state.stencil_func[1],)),
    C.GL_STENCIL_VALUE_MASK: _S(lambda c: (c.state.stencil_func[2],)),
    C.GL_STENCIL_FAIL: _S(lambda c: (c.state.stencil_op[0],)),
    C.GL_STENCIL_PASS_DEPTH_FAIL: _S(lambda c: (c.state.stencil_op[1],)),
    C.GL_STENCIL_PASS_DEPTH_PASS: _S(lambda c: (c.state.stencil_op[2],)),
    C.GL_STENCIL_WRITEMASK: _S(lambda c: (c.state.stencil_writemask,)),
    C.GL_BLEND_SRC: _S(lambda c: (c.state.blend_func[0],)),
    C.GL_BLEND_DST: _S(lambda c: (c.state.blend_func[1],)),
    C.GL_BLEND_COLOR: _S(lambda c: c.state.blend_color, "n"),
    C.GL_ALPHA_TEST_FUNC: _S(lambda c: (c.state.alpha_func[0],)),
    C.GL_ALPHA_TEST_REF: _S(lambda c: (c.state.alpha_func[1],), "n"),
    C.GL_SHADE_MODEL: _S(lambda c: (c.state.shade_model,)),
    C.GL_POINT_SIZE: _S(lambda c: (c.state.point_size,), "f"),
    C.GL_LINE_WIDTH: _S(lambda c: (c.state.line_width,), "f"),
    C.GL_POINT_SIZE_RANGE: _S(lambda c: (1.0, 255.0), "f"),
    C.GL_LINE_WIDTH_RANGE: _S(lambda c: (1.0, 255.0), "f"),
    C.GL_CULL_FACE_MODE: _S(lambda c: (c.state.cull_face,)),
    C.GL_FRONT_FACE: _S(lambda c: (c.state.front_face,)),
    C.GL_POLYGON_OFFSET_FACTOR: _S(lambda c: (c.state.polygon_offset[0],), "f"),
    C.GL_POLYGON_OFFSET_UNITS: _S(lambda c: (c.state.polygon_offset[1],), "f"),
    C.GL_MATRIX_MODE: _S(lambda c: (c.state.matrix_mode,)),
    C.GL_MODELVIEW_STACK_DEPTH: _S(lambda c: (len(c.state.stacks[C.GL_MODELVIEW]),)),
    C.GL_PROJECTION_STACK_DEPTH: _S(lambda c: (len(c.state.stacks[C.GL_PROJECTION]),)),
    C.GL_TEXTURE_STACK_DEPTH: _S(lambda c: (len(c.state.stacks[C.GL_TEXTURE]),)),
    C.GL_MAX_MODELVIEW_STACK_DEPTH: _S(lambda c: (c.state.stacks[C.GL_MODELVIEW].max_depth,)),
    C.GL_MAX_PROJECTION_STACK_DEPTH: _S(lambda c: (c.state.stacks[C.GL_PROJECTION].max_depth,)),
    C.GL_MAX_TEXTURE_STACK_DEPTH: _S(lambda c: (c.state.stacks[C.GL_TEXTURE].max_depth,)),
    C.GL_MAX_VIEWPORT_DIMS: _S(lambda c: (MAX_VIEWPORT_DIM, MAX_VIEWPORT_DIM)),
    C.GL_MAX_LIGHTS: _S(lambda c: (MAX_LIGHTS,)),
    C.GL_MAX_CLIP_PLANES: _S(lambda c: (MAX_CLIP_PLANES,)),
    C.GL_RED_BITS: _S(lambda c: (8,)), C.GL_GREEN_BITS: _S(lambda c: (8,)),
    C.GL_BLUE_BITS: _S(lambda c: (8,)), C.GL_ALPHA_BITS: _S(lambda c: (c.framebuffer.alpha_bits,)),
    C.GL_DEPTH_BITS: _S(lambda c: (c.framebuffer.depth_bits,)),
    C.GL_STENCIL_BITS: _S(lambda c: (c.framebuffer.stencil_bits,)),
    C.GL_SUBPIXEL_BITS: _S(lambda c: (SUBPIXEL_BITS,)),
    C.GL_CURRENT_COLOR: _S(lambda c: c.state.color, "n"),
    C.GL_CURRENT_NORMAL: _S(lambda c: c.state.normal, "n"),
    C.GL_DOUBLEBUFFER: _S(lambda c: (False,), "b"),
    C.GL_RGBA_MODE: _S(lambda c: (True,), "b"),
    C.GL_VERTEX_ARRAY_SIZE: _S(lambda c: (c.state.arrays[C.GL_VERTEX_ARRAY].size,)),
    C.GL_VERTEX_ARRAY_TYPE: _S(lambda c: (c.state.arrays[C.GL_VERTEX_ARRAY].type,)),
    C.GL_VERTEX_ARRAY_STRIDE: _S(lambda c: (c.state.arrays[C.GL_VERTEX_ARRAY].stride,)),
    C.GL_COLOR_ARRAY_SIZE: _S(lambda c: (c.state.arrays[C.GL_COLOR_ARRAY].size,)),
    C.GL_COLOR_ARRAY_TYPE: _S(lambda c: (c.state.arrays[C.GL_COLOR_ARRAY].type,)),
    C.GL_COLOR_ARRAY_STRIDE: _S(lambda c: (c.state.arrays[C.GL_COLOR_ARRAY].stride,)),
    C.GL_NORMAL_ARRAY_TYPE: _S(lambda c: (c.state.arrays[C.GL_NORMAL_ARRAY].type,)),
    C.GL_NORMAL_ARRAY_STRIDE: _S(lambda c: (c.state.arrays[C.GL_NORMAL_ARRAY].stride,)),
    C.GL_POLYGON_MODE: _S(lambda c: c.state.polygon_mode),
    C.GL_BLEND_EQUATION: _S(lambda c: (c.state.blend_equation,)),
    C.GL_LOGIC_OP_MODE: _S(lambda c: (c.state.logic_op,)),
    C.GL_LINE_STIPPLE_REPEAT: _S(lambda c: (c.state.line_stipple[0],)),
    C.GL_LINE_STIPPLE_PATTERN: _S(lambda c: (c.state.line_stipple[1],)),
    C.GL_FOG_MODE: _S(lambda c: (c.state.fog_mode,)),
    C.GL_FOG_DENSITY: _S(lambda c: (c.state.fog_density,), "f"),
    C.GL_FOG_START: _S(lambda c: (c.state.fog_start,), "f"),
    C.GL_FOG_END: _S(lambda c: (c.state.fog_end,), "f"),
    C.GL_FOG_INDEX: _S(lambda c: (c.state.fog_index,), "f"),
    C.GL_FOG_COLOR: _S(lambda c: c.state.fog_color, "n"),
    C.GL_CURRENT_RASTER_POSITION: _S(lambda c: c.state.raster_pos, "f"),
    C.GL_CURRENT_RASTER_POSITION_VALID: _S(lambda c: (c.state.raster_valid,), "b"),
    C.GL_CURRENT_RASTER_COLOR: _S(lambda c: c.state.raster_color, "n"),
    C.GL_CURRENT_RASTER_DISTANCE: _S(lambda c: (c.state.raster_distance,), "f"),
    # (unit 0's, which is all the raster position keeps: Mesa keeps each unit's)
    C.GL_CURRENT_RASTER_TEXTURE_COORDS: _S(lambda c: c.state.raster_texcoord, "f"),
    C.GL_ZOOM_X: _S(lambda c: (c.state.pixel_zoom[0],), "f"),
    C.GL_ZOOM_Y: _S(lambda c: (c.state.pixel_zoom[1],), "f"),
    C.GL_LIST_BASE: _S(lambda c: (c.state.list_base,)),
    C.GL_LIST_INDEX: _S(lambda c: (c.state.compiling.name if c.state.compiling else 0,)),
    C.GL_LIST_MODE: _S(lambda c: (c.state.compiling.mode if c.state.compiling else 0,)),
    C.GL_MAX_LIST_NESTING: _S(lambda c: (MAX_LIST_NESTING,)),
    C.GL_ATTRIB_STACK_DEPTH: _S(lambda c: (len(c.state.attrib_stack),)),
    C.GL_CLIENT_ATTRIB_STACK_DEPTH: _S(lambda c: (len(c.state.client_attrib_stack),)),
    C.GL_MAX_ATTRIB_STACK_DEPTH: _S(lambda c: (MAX_ATTRIB_STACK_DEPTH,)),
    C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: _S(lambda c: (MAX_ATTRIB_STACK_DEPTH,)),
    C.GL_DRAW_BUFFER: _S(lambda c: (c.state.draw_buffer,)),
    C.GL_READ_BUFFER: _S(lambda c: (c.state.read_buffer,)),
    C.GL_EDGE_FLAG: _S(lambda c: (c.state.edge_flag,), "b"),
    C.GL_DOUBLEBUFFER: _S(lambda c: (False,), "b"),

}
_MATRICES = {C.GL_MODELVIEW_MATRIX: C.GL_MODELVIEW, C.GL_PROJECTION_MATRIX: C.GL_PROJECTION,
             C.GL_TEXTURE_MATRIX: C.GL_TEXTURE}


for _pname in PIXEL_STORE:
    _QUERIES[_pname] = _S(lambda c, _p=_pname: (c.state.pixel_store[_p],))
for _target in (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT, C.GL_LINE_SMOOTH_HINT,
                C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT):
    _QUERIES[_target] = _S(lambda c, _t=_target: (c.state.hints.get(_t, C.GL_DONT_CARE),))


def register(name, getter, kind="i"):
    """Let another part of softgl (lighting, ...) expose its state to glGet*."""
    _QUERIES[name] = (getter, kind)


def _values(ctx, pname):
    pname = as_enum(pname, "pname")
    if pname in _MATRICES:
        return to_gl(ctx.state.stacks[_MATRICES[pname]].top), "m"
    if pname in CAPABILITIES:
        return (ctx.state.enabled[pname],), "b"
    if pname in CLIENT_ARRAYS:
        return (ctx.state.client_enabled[pname],), "b"
    if pname not in _QUERIES:
        reject(C.GL_INVALID_ENUM)
    getter, kind = _QUERIES[pname]
    return tuple(getter(ctx)), kind


def _shape(a):
    return a[0] if a.shape == (1,) else a


def _norm_to_int(v):
    # 2.x rule for normalised values: [-1, 1] -> [-2^31, 2^31 - 1]
    return np.clip(np.round(((2.0 ** 32 - 1) * np.asarray(v, np.float64) - 1) / 2), -2 ** 31,
                   2 ** 31 - 1)


@entry
def glGetIntegerv(ctx, pname, params=None):
    v, kind = _values(ctx, pname)
    if kind == "m":
        return np.round(v).astype(np.int32)
    a = _norm_to_int(v) if kind == "n" else np.round(np.asarray(v, np.float64))
    return _shape(a.astype(np.int32))


@entry
def glGetFloatv(ctx, pname, params=None):
    v, kind = _values(ctx, pname)
    return v.astype(np.float32) if kind == "m" else _shape(np.asarray(v, np.float32))


@entry
def glGetDoublev(ctx, pname, params=None):
    v, kind = _values(ctx, pname)
    return v.astype(np.float64) if kind == "m" else _shape(np.asarray(v, np.float64))


@entry
def glGetBooleanv(ctx, pname, params=None):
    v, kind = _values(ctx, pname)
    return (np.asarray(v) != 0).astype(np.uint8) if kind == "m" else \
        _shape((np.asarray(v, np.float64) != 0).astype(np.uint8))


glGetInteger, glGetFloat, glGetDouble, glGetBoolean = glGetIntegerv, glGetFloatv, glGetDoublev, \
    glGetBooleanv

@entry
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=bytes):
    """Read a rectangle of the framebuffer, as PyOpenGL returns it: GL_UNSIGNED_BYTE gives bytes
    (rows bottom first, tightly packed); other types an array shaped (width, height[, n]) over the
    same memory order.  Pixels outside the window read as 0."""
    x, y, w, h = (as_int(v, "glReadPixels") for v in (x, y, width, height))
    fmt, typ = as_enum(format, "format"), as_enum(type, "type")
    if fmt not in transfer.READ_COMPONENTS and fmt not in (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX):
        reject(C.GL_INVALID_ENUM)
    if typ not in transfer.READ_TYPES:
        reject(C.GL_INVALID_ENUM)
    if w < 0 or h < 0:
        reject(C.GL_INVALID_VALUE)
    return transfer.read(ctx.framebuffer, x, y, w, h, fmt, typ, outputType is bytes)
