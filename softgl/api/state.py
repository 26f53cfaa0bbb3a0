"""Enables, viewport, scissor, clears and the rasterization / fragment state calls."""
import numpy as np

from .. import constants as C
from ..state import CAPABILITIES, CLIENT_ARRAYS, MAX_CLIP_PLANES, MAX_VIEWPORT_DIM
from ..state.enums import BLEND_EQUATIONS, BLEND_FACTORS, COMPARE_FUNCS, FACES, STENCIL_OPS
from ._entry import as_bool, as_enum, as_float, as_int, as_vector, entry, reject


def _clamp01(x):
    return min(max(x, 0.0), 1.0)


# --- enables ---------------------------------------------------------------------------

def _set_capability(ctx, cap, value):
    cap = as_enum(cap, "cap")
    if cap not in CAPABILITIES:
        reject(C.GL_INVALID_ENUM)
    ctx.state.enabled[cap] = value
    if value and cap == C.GL_COLOR_MATERIAL:
        # The current colour goes into the tracked properties now; but Mesa commits the
        # glMaterial calls made since the last draw after it, so those values stay.
        st = ctx.state
        pending = getattr(st, "material_pending", None) or ()
        lm = st.lighting
        kept = [(m, p, getattr(m, p)) for m in lm.materials(lm.color_material_face)
                for p in lm.color_material_properties() if (id(m), p) in pending]
        st.track_color_material()
        for m, p, v in kept:
            setattr(m, p, v)


@entry
def glEnable(ctx, cap):
    _set_capability(ctx, cap, True)


@entry
def glDisable(ctx, cap):
    _set_capability(ctx, cap, False)


@entry
def glIsEnabled(ctx, cap):
    cap = as_enum(cap, "cap")
    if cap in CAPABILITIES:
        return C.GL_TRUE if ctx.state.enabled[cap] else C.GL_FALSE
    if cap in CLIENT_ARRAYS:
        return C.GL_TRUE if ctx.state.client_enabled[cap] else C.GL_FALSE
    reject(C.GL_INVALID_ENUM)


def _set_client_state(ctx, array, value):
    array = as_enum(array, "array")
    if array not in CLIENT_ARRAYS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.client_enabled[array] = value


@entry
def glEnableClientState(ctx, array):
    _set_client_state(ctx, array, True)


@entry
def glDisableClientState(ctx, array):
    _set_client_state(ctx, array, False)


# --- viewport, depth range, scissor --------------------------------------------------

@entry
def glViewport(ctx, x, y, width, height):
    x, y, w, h = (as_int(v, "viewport") for v in (x, y, width, height))
    if w < 0 or h < 0:
        reject(C.GL_INVALID_VALUE)
    # The viewport size is silently clamped to GL_MAX_VIEWPORT_DIMS (2.11.1).
    ctx.state.viewport = (x, y, min(w, MAX_VIEWPORT_DIM), min(h, MAX_VIEWPORT_DIM))


@entry
def glDepthRange(ctx, near, far):
    ctx.state.depth_range = (_clamp01(as_float(near, "near")), _clamp01(as_float(far, "far")))


@entry
def glScissor(ctx, x, y, width, height):
    x, y, w, h = (as_int(v, "scissor") for v in (x, y, width, height))
    if w < 0 or h < 0:
        reject(C.GL_INVALID_VALUE)
    ctx.state.scissor = (x, y, w, h)


# --- clears --------------------------------------------------------------------------

@entry
def glClearColor(ctx, red, green, blue, alpha):
    ctx.state.clear_color = tuple(_clamp01(as_float(v, "colour")) for v in (red, green, blue, alpha))


@entry
def glClearDepth(ctx, depth):
    ctx.state.clear_depth = _clamp01(as_float(depth, "depth"))


glClearDepthf = glClearDepth


@entry
def glClearStencil(ctx, s):
    ctx.state.clear_stencil = as_int(s, "stencil")


@entry
def glClear(ctx, mask):
    mask = as_int(mask, "mask")
    allowed = C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT | C.GL_STENCIL_BUFFER_BIT | \
        C.GL_ACCUM_BUFFER_BIT
    if mask & ~allowed:
        reject(C.GL_INVALID_VALUE)
    st, fb = ctx.state, ctx.framebuffer
    box = (0, 0, fb.width, fb.height)
    if st.enabled[C.GL_SCISSOR_TEST]:                 # glClear honours the scissor box
        sx, sy, sw, sh = st.scissor
        box = (max(sx, 0), max(sy, 0), min(sx + sw, fb.width), min(sy + sh, fb.height))
    fb.clear(box,
             color=st.clear_color if mask & C.GL_COLOR_BUFFER_BIT else None,
             color_mask=st.color_mask,
             depth=st.clear_depth if (mask & C.GL_DEPTH_BUFFER_BIT and st.depth_mask) else None,
             stencil=st.clear_stencil if mask & C.GL_STENCIL_BUFFER_BIT else None,
             stencil_writemask=st.stencil_writemask,
             accum=st.clear_accum if mask & C.GL_ACCUM_BUFFER_BIT else None)
    if ctx.recorder is not None:                      # softgl explain: Context(record=True)
        ctx.recorder.clear(box, mask)


# --- rasterization state -------------------------------------------------------------

@entry
def glShadeModel(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in (C.GL_FLAT, C.GL_SMOOTH, C.GL_PHONG_WIN):
        reject(C.GL_INVALID_ENUM)
    ctx.state.shade_model = mode


@entry
def glPointSize(ctx, size):
    size = as_float(size, "size")
    if not size > 0:
        reject(C.GL_INVALID_VALUE)
    ctx.state.point_size = size


@entry
def glLineWidth(ctx, width):
    width = as_float(width, "width")
    if not width > 0:
        reject(C.GL_INVALID_VALUE)
    ctx.state.line_width = width


@entry
def glCullFace(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in FACES:
        reject(C.GL_INVALID_ENUM)
    ctx.state.cull_face = mode


@entry
def glFrontFace(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in (C.GL_CW, C.GL_CCW):
        reject(C.GL_INVALID_ENUM)
    ctx.state.front_face = mode


@entry
def glPolygonOffset(ctx, factor, units):
    ctx.state.polygon_offset = (as_float(factor, "factor"), as_float(units, "units"))


# --- per-fragment state --------------------------------------------------------------

@entry
def glDepthFunc(ctx, func):
    func = as_enum(func, "func")
    if func not in COMPARE_FUNCS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.depth_func = func


@entry
def glDepthMask(ctx, flag):
    ctx.state.depth_mask = as_bool(flag)


@entry
def glAlphaFunc(ctx, func, ref):
    func = as_enum(func, "func")
    if func not in COMPARE_FUNCS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.alpha_func = (func, _clamp01(as_float(ref, "ref")))


@entry
def glStencilFunc(ctx, func, ref, mask):
    func = as_enum(func, "func")
    if func not in COMPARE_FUNCS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.stencil_func = (func, as_int(ref, "ref"), as_int(mask, "mask") & 0xFFFFFFFF)


@entry
def glStencilOp(ctx, fail, zfail, zpass):
    ops = tuple(as_enum(v, "stencil op") for v in (fail, zfail, zpass))
    if any(op not in STENCIL_OPS for op in ops):
        reject(C.GL_INVALID_ENUM)
    ctx.state.stencil_op = ops


@entry
def glStencilMask(ctx, mask):
    ctx.state.stencil_writemask = as_int(mask, "mask") & 0xFFFFFFFF


@entry
def glBlendFunc(ctx, sfactor, dfactor):
    s, d = as_enum(sfactor, "sfactor"), as_enum(dfactor, "dfactor")
    if s not in BLEND_FACTORS or d not in BLEND_FACTORS[:-1]:   # SATURATE is source-only in 1.x
        reject(C.GL_INVALID_ENUM)
    ctx.state.blend_func = (s, d)


@entry
def glBlendEquation(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in BLEND_EQUATIONS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.blend_equation = mode


@entry
def glLogicOp(ctx, opcode):
    """The logic op for GL_COLOR_LOGIC_OP (GL_CLEAR ... GL_SET): it replaces blending."""
    op = as_enum(opcode, "opcode")
    if not C.GL_CLEAR <= op <= C.GL_SET:
        reject(C.GL_INVALID_ENUM)
    ctx.state.logic_op = op


@entry
def glBlendColor(ctx, red, green, blue, alpha):
    ctx.state.blend_color = tuple(_clamp01(as_float(v, "colour")) for v in (red, green, blue, alpha))


@entry
def glColorMask(ctx, red, green, blue, alpha):
    ctx.state.color_mask = tuple(as_bool(v) for v in (red, green, blue, alpha))


_HINT_TARGETS = (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT, C.GL_LINE_SMOOTH_HINT,
                 C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT, C.GL_GENERATE_MIPMAP_HINT,
                 C.GL_TEXTURE_COMPRESSION_HINT)


@entry
def glHint(ctx, target, mode):
    target, mode = as_enum(target, "target"), as_enum(mode, "mode")
    if target not in _HINT_TARGETS or mode not in (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE):
        reject(C.GL_INVALID_ENUM)
    ctx.state.hints[target] = mode          # hints are kept (and pushed); they change nothing


# --- polygon mode, stipples, edge flag --------------------------------------------------

@entry
def glPolygonMode(ctx, face, mode):
    face, mode = as_enum(face, "face"), as_enum(mode, "mode")
    if face not in FACES or mode not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
        reject(C.GL_INVALID_ENUM)
    front, back = ctx.state.polygon_mode
    ctx.state.polygon_mode = (mode if face != C.GL_BACK else front,
                              mode if face != C.GL_FRONT else back)


@entry
def glLineStipple(ctx, factor, pattern):
    factor = min(max(as_int(factor, "factor"), 1), 256)     # clamped to [1, 256] (3.5.2)
    ctx.state.line_stipple = (factor, as_int(pattern, "pattern") & 0xFFFF)


@entry
def glPolygonStipple(ctx, mask):
    data = bytes(np.asarray(mask, np.uint8).reshape(-1)[:128]) if not isinstance(
        mask, (bytes, bytearray)) else bytes(mask[:128])
    if len(data) < 128:
        raise ValueError(f"glPolygonStipple needs a 32x32 bit mask (128 bytes), got {len(data)}")
    if ctx.state.pixel_store[C.GL_UNPACK_LSB_FIRST]:      # kept most significant bit first
        data = bytes(np.packbits(np.unpackbits(np.frombuffer(data, np.uint8), bitorder="little")))
    ctx.state.polygon_stipple = data


@entry(in_begin=True)
def glEdgeFlag(ctx, flag):
    ctx.state.edge_flag = as_bool(flag)


glEdgeFlagv = glEdgeFlag


# --- user clip planes (2.12) ------------------------------------------------------------

@entry
def glClipPlane(ctx, plane, equation):
    plane = as_enum(plane, "plane")
    if not C.GL_CLIP_PLANE0 <= plane < C.GL_CLIP_PLANE0 + MAX_CLIP_PLANES:
        reject(C.GL_INVALID_ENUM)
    p_obj = as_vector(equation, 4, "equation")
    # stored in eye coordinates: (p1 p2 p3 p4) (M^-1), M the modelview when it is specified
    from ..geometry.matrices import inverse
    eye_from_object = ctx.state.eye_from_object
    with np.errstate(all="ignore"):                 # a singular or non-finite modelview
        p_eye = np.asarray(p_obj, np.float64) @ inverse(eye_from_object)
    planes = list(ctx.state.clip_planes)
    planes[plane - C.GL_CLIP_PLANE0] = tuple(float(v) for v in p_eye)
    ctx.state.clip_planes = planes


@entry
def glGetClipPlane(ctx, plane):
    plane = as_enum(plane, "plane")
    if not C.GL_CLIP_PLANE0 <= plane < C.GL_CLIP_PLANE0 + MAX_CLIP_PLANES:
        reject(C.GL_INVALID_ENUM)
    return np.array(ctx.state.clip_planes[plane - C.GL_CLIP_PLANE0], np.float64)


# --- fog (3.10) -------------------------------------------------------------------------

_FOG_MODES = (C.GL_LINEAR, C.GL_EXP, C.GL_EXP2)


def _fog(ctx, pname, values):
    pname = as_enum(pname, "pname")
    st = ctx.state
    v = np.asarray(values, np.float64).reshape(-1)
    if v.size == 0:
        raise ValueError("glFog needs a value")
    if pname == C.GL_FOG_MODE:
        mode = int(v[0]) if np.isfinite(v[0]) else -1
        if mode not in _FOG_MODES:
            reject(C.GL_INVALID_ENUM)
        st.fog_mode = mode
    elif pname == C.GL_FOG_DENSITY:
        if v[0] < 0:
            reject(C.GL_INVALID_VALUE)
        st.fog_density = float(v[0])
    elif pname == C.GL_FOG_START:
        st.fog_start = float(v[0])
    elif pname == C.GL_FOG_END:
        st.fog_end = float(v[0])
    elif pname == C.GL_FOG_INDEX:
        st.fog_index = float(v[0])
    elif pname == C.GL_FOG_COLOR:
        if v.size < 4:
            raise ValueError(f"GL_FOG_COLOR needs 4 values, got {v.size}")
        st.fog_color = tuple(_clamp01(float(c)) for c in v[:4])
    elif pname == C.GL_FOG_COORD_SRC:
        if v[0] not in (C.GL_FRAGMENT_DEPTH, C.GL_FOG_COORD):
            reject(C.GL_INVALID_ENUM)
        st.fog_coord_src = int(v[0])
    else:
        reject(C.GL_INVALID_ENUM)


def _fog_scalar(ctx, pname, param):
    if as_enum(pname, "pname") == C.GL_FOG_COLOR:
        reject(C.GL_INVALID_ENUM)                  # a vector parameter needs glFogfv
    _fog(ctx, pname, [as_float(param, "param")])


@entry
def glFogf(ctx, pname, param):
    _fog_scalar(ctx, pname, param)


@entry
def glFogi(ctx, pname, param):
    _fog_scalar(ctx, pname, param)


@entry
def glFogfv(ctx, pname, params):
    if as_enum(pname, "pname") == C.GL_FOG_COLOR:
        _fog(ctx, pname, params)
    else:
        _fog(ctx, pname, np.asarray(params, np.float64).reshape(-1)[:1])


@entry
def glFogiv(ctx, pname, params):
    pname = as_enum(pname, "pname")
    v = np.asarray(params, np.float64).reshape(-1)
    if pname == C.GL_FOG_COLOR:                     # integer colours map to [-1, 1] (2.7)
        v = (2.0 * v[:4] + 1.0) / 4294967295.0
    _fog(ctx, pname, v)


# --- buffers ------------------------------------------------------------------------------

_BUFFERS = (C.GL_NONE, C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK, C.GL_FRONT_LEFT,
            C.GL_BACK_LEFT, C.GL_LEFT)


@entry
def glDrawBuffer(ctx, mode):
    """softgl has one colour buffer: front and back name the same one."""
    if as_enum(mode, "mode") not in _BUFFERS:
        reject(C.GL_INVALID_ENUM)
    ctx.state.draw_buffer = mode


@entry
def glReadBuffer(ctx, mode):
    if as_enum(mode, "mode") not in _BUFFERS[1:]:
        reject(C.GL_INVALID_ENUM)
    ctx.state.read_buffer = mode


# --- errors, strings, synchronisation ------------------------------------------------

@entry(in_begin=True)
def glGetError(ctx):
    if ctx.state.begin_mode is not None:
        # glGetError between glBegin and glEnd is itself GL_INVALID_OPERATION (2.6.3);
        # it returns 0 and the error is recorded.
        if ctx.state.pending_error == C.GL_NO_ERROR:
            ctx.state.pending_error = C.GL_INVALID_OPERATION
        return C.GL_NO_ERROR
    err, ctx.state.pending_error = ctx.state.pending_error, C.GL_NO_ERROR
    return err


_STRINGS = {
    C.GL_VENDOR: b"softgl",
    C.GL_RENDERER: b"softgl (NumPy + Numba)",
    C.GL_VERSION: b"1.5 softgl",
    C.GL_EXTENSIONS: b"GL_WIN_phong_shading GL_SOFTGL_specular_model",
}


@entry
def glGetString(ctx, name):
    name = as_enum(name, "name")
    if name not in _STRINGS:
        reject(C.GL_INVALID_ENUM)
    return _STRINGS[name]


@entry
def glFinish(ctx):
    pass                        # every draw has completed when its call returns


@entry
def glFlush(ctx):
    if ctx.on_flush is not None:        # a single-buffered GLUT window: a frame is done
        ctx.on_flush()
