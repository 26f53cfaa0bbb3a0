"""The fragment state packed once per draw for the kernels, in the layouts FS / FSF of
softgl.state.layout (see softgl.fragment._kernels for what reads them)."""
import numpy as np

from .. import constants as C
from ..state.enums import BLEND_EQUATIONS, BLEND_FACTORS, STENCIL_OPS
from ..state.layout import FOG_EXP, FOG_EXP2, FOG_LINEAR, FS, FSF

_FOG_MODES = {C.GL_LINEAR: FOG_LINEAR, C.GL_EXP: FOG_EXP, C.GL_EXP2: FOG_EXP2}


def pack(st, fb):
    """-> (fs int64 (FS.SIZE,), fsf float64 (FSF.SIZE,)) for the state ``st`` drawing into the
    framebuffer ``fb``: packed once per distinct fragment state (the key is the values
    themselves), a fresh copy per draw."""
    en = st.enabled
    key = (en[C.GL_DEPTH_TEST], st.depth_func, st.depth_mask, en[C.GL_STENCIL_TEST],
           st.stencil_func, st.stencil_op, st.stencil_writemask, en[C.GL_BLEND], st.blend_func,
           tuple(st.color_mask), st.blend_equation, en[C.GL_COLOR_LOGIC_OP], st.logic_op,
           en[C.GL_ALPHA_TEST], st.alpha_func, tuple(st.blend_color),
           en[C.GL_POLYGON_STIPPLE] and bytes(st.polygon_stipple), en[C.GL_FOG],
           en[C.GL_FOG] and (st.fog_mode, tuple(st.fog_color), st.fog_density, st.fog_start,
                             st.fog_end),
           fb.depth_bits, fb.stencil_bits, fb.alpha_bits)
    hit = _PACKED.get(key)
    if hit is None:
        hit = _pack(st, fb)
        if len(_PACKED) >= 256:
            _PACKED.clear()
        _PACKED[key] = hit
    return hit[0].copy(), hit[1].copy()


_PACKED = {}


def _pack(st, fb):
    """The packing itself (see ``pack``).  A buffer the framebuffer lacks takes no part (4.1.5,
    4.1.6): without a depth buffer the depth test passes and writes nothing, without a stencil
    buffer the stencil test passes, without an alpha buffer alpha is not written (it reads
    as 1)."""
    fs = np.zeros(FS.SIZE, np.int64)
    fsf = np.zeros(FSF.SIZE, np.float64)
    en = st.enabled
    fs[FS.DEPTH_TEST] = en[C.GL_DEPTH_TEST] and fb.depth_bits > 0
    fs[FS.DEPTH_FUNC] = st.depth_func - C.GL_NEVER
    fs[FS.DEPTH_MASK] = st.depth_mask
    fs[FS.STENCIL_TEST] = en[C.GL_STENCIL_TEST] and fb.stencil_bits > 0
    func, ref, mask = st.stencil_func
    fs[FS.STENCIL_FUNC] = func - C.GL_NEVER
    fs[FS.STENCIL_REF] = min(max(ref, 0), 255)          # ref is clamped to [0, 2^s - 1]
    fs[FS.STENCIL_MASK] = mask & 0xFF
    for i, op in enumerate(st.stencil_op):
        fs[FS.STENCIL_SFAIL + i] = STENCIL_OPS.index(op)
    fs[FS.STENCIL_WRITEMASK] = st.stencil_writemask & 0xFF
    fs[FS.BLEND] = en[C.GL_BLEND]
    fs[FS.BLEND_SRC] = BLEND_FACTORS.index(st.blend_func[0])
    fs[FS.BLEND_DST] = BLEND_FACTORS.index(st.blend_func[1])
    fs[FS.MASK:FS.MASK + 4] = st.color_mask
    if not fb.alpha_bits:
        fs[FS.MASK + 3] = 0
    fs[FS.BLEND_EQUATION] = BLEND_EQUATIONS.index(st.blend_equation)
    fs[FS.LOGIC_OP] = st.logic_op - C.GL_CLEAR if en[C.GL_COLOR_LOGIC_OP] else -1
    fs[FS.ALPHA_TEST] = en[C.GL_ALPHA_TEST]
    fs[FS.ALPHA_FUNC] = st.alpha_func[0] - C.GL_NEVER
    fsf[FSF.BLEND_COLOR:FSF.BLEND_COLOR + 4] = st.blend_color
    fsf[FSF.BLEND_SRC_K:FSF.BLEND_SRC_K + 8] = _affine(fs[FS.BLEND_SRC], st.blend_color)
    fsf[FSF.BLEND_DST_K:FSF.BLEND_DST_K + 8] = _affine(fs[FS.BLEND_DST], st.blend_color)
    fsf[FSF.ALPHA_REF] = st.alpha_func[1]
    if en[C.GL_POLYGON_STIPPLE]:
        fs[FS.STIPPLE] = 1
        rows = np.frombuffer(st.polygon_stipple, np.uint8).reshape(32, 4).astype(np.int64)
        fs[FS.STIPPLE_ROWS:FS.STIPPLE_ROWS + 32] = \
            (rows[:, 0] << 24) | (rows[:, 1] << 16) | (rows[:, 2] << 8) | rows[:, 3]
    if en[C.GL_FOG]:
        fs[FS.FOG] = _FOG_MODES[st.fog_mode]
        fsf[FSF.FOG_COLOR:FSF.FOG_COLOR + 4] = st.fog_color
        fsf[FSF.FOG_DENSITY] = st.fog_density
        fsf[FSF.FOG_END] = st.fog_end
        span = st.fog_end - st.fog_start
        fsf[FSF.FOG_SCALE] = 1.0 / span if span != 0 else 1.0     # as Mesa guards it
    # The depth test may run first, before the colour is known, when nothing before it (alpha
    # test, stencil test) could act on a fragment that fails it; after it, the rest may be only
    # "write depth and colour".
    fs[FS.EARLY_Z] = fs[FS.DEPTH_TEST] and not fs[FS.ALPHA_TEST] and not fs[FS.STENCIL_TEST]
    fs[FS.PLAIN] = fs[FS.EARLY_Z] and fs[FS.DEPTH_MASK] and not fs[FS.BLEND] and \
        fs[FS.LOGIC_OP] < 0 and all(fs[FS.MASK:FS.MASK + 4])
    return fs, fsf


def _affine(factor, constant):
    """Blend factor ``factor`` (an index into BLEND_FACTORS) as the coefficients k0 (r, g, b, a),
    k1, k2, k3, k4 of k0[c] + k1 s_c + k2 d_c + k3 s_a + k4 d_a (layout FSF.BLEND_SRC_K).  Each
    factor has one term besides k0, of coefficient 1 or -1, so the sum is the factor to the bit
    (1 - x as 1 + (-x)); the constant ones are k0 alone, computed as _factor4 computes them."""
    k0 = [0.0] * 4
    k = [0.0] * 4                                    # k1 .. k4
    name = BLEND_FACTORS[factor]
    ones = {C.GL_ONE, C.GL_ONE_MINUS_SRC_COLOR, C.GL_ONE_MINUS_DST_COLOR,
            C.GL_ONE_MINUS_SRC_ALPHA, C.GL_ONE_MINUS_DST_ALPHA}
    if name in ones:
        k0 = [1.0] * 4
    term = {C.GL_SRC_COLOR: (0, 1.0), C.GL_ONE_MINUS_SRC_COLOR: (0, -1.0),
            C.GL_DST_COLOR: (1, 1.0), C.GL_ONE_MINUS_DST_COLOR: (1, -1.0),
            C.GL_SRC_ALPHA: (2, 1.0), C.GL_ONE_MINUS_SRC_ALPHA: (2, -1.0),
            C.GL_DST_ALPHA: (3, 1.0), C.GL_ONE_MINUS_DST_ALPHA: (3, -1.0)}.get(name)
    if term is not None:
        k[term[0]] = term[1]
    c = [float(v) for v in constant]
    if name == C.GL_CONSTANT_COLOR:
        k0 = c
    elif name == C.GL_ONE_MINUS_CONSTANT_COLOR:
        k0 = [1.0 - v for v in c]
    elif name == C.GL_CONSTANT_ALPHA:
        k0 = [c[3]] * 4
    elif name == C.GL_ONE_MINUS_CONSTANT_ALPHA:
        k0 = [1.0 - c[3]] * 4
    elif name == C.GL_SRC_ALPHA_SATURATE:
        k0 = [0.0, 0.0, 0.0, 1.0]                    # (rgb: min(s_a, 1 - d_a), in the kernel)
    return k0 + k
