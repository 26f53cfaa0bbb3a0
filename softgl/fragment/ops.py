"""Pack the fragment-operation state once per draw for the kernels (see _ops for the layout)."""
import numpy as np

from .. import constants as C
from ..state.enums import BLEND_EQUATIONS, BLEND_FACTORS, STENCIL_OPS
from . import _ops as K


def pack(st):
    fs = np.zeros(K.FS_SIZE, np.int64)
    fsf = np.zeros(K.FSF_SIZE, np.float64)
    en = st.enabled
    fs[K.FS_DEPTH_TEST] = en[C.GL_DEPTH_TEST]
    fs[K.FS_DEPTH_FUNC] = st.depth_func - C.GL_NEVER
    fs[K.FS_DEPTH_MASK] = st.depth_mask
    fs[K.FS_STENCIL_TEST] = en[C.GL_STENCIL_TEST]
    func, ref, mask = st.stencil_func
    fs[K.FS_STENCIL_FUNC] = func - C.GL_NEVER
    fs[K.FS_STENCIL_REF] = min(max(ref, 0), 255)          # ref is clamped to [0, 2^s - 1]
    fs[K.FS_STENCIL_MASK] = mask & 0xFF
    for i, op in enumerate(st.stencil_op):
        fs[K.FS_STENCIL_SFAIL + i] = STENCIL_OPS.index(op)
    fs[K.FS_STENCIL_WRITEMASK] = st.stencil_writemask & 0xFF
    fs[K.FS_BLEND] = en[C.GL_BLEND]
    fs[K.FS_BLEND_SRC] = BLEND_FACTORS.index(st.blend_func[0])
    fs[K.FS_BLEND_DST] = BLEND_FACTORS.index(st.blend_func[1])
    fs[K.FS_MASK_R:K.FS_MASK_R + 4] = st.color_mask
    fs[K.FS_BLEND_EQUATION] = BLEND_EQUATIONS.index(st.blend_equation)
    fs[K.FS_LOGIC_OP] = st.logic_op - C.GL_CLEAR if en[C.GL_COLOR_LOGIC_OP] else -1
    fs[K.FS_ALPHA_TEST] = en[C.GL_ALPHA_TEST]
    fs[K.FS_ALPHA_FUNC] = st.alpha_func[0] - C.GL_NEVER
    fsf[K.FSF_BLEND_COLOR:K.FSF_BLEND_COLOR + 4] = st.blend_color
    fsf[K.FSF_ALPHA_REF] = st.alpha_func[1]
    if en[C.GL_POLYGON_STIPPLE]:
        fs[K.FS_STIPPLE] = 1
        rows = np.frombuffer(st.polygon_stipple, np.uint8).reshape(32, 4).astype(np.int64)
        fs[K.FS_STIPPLE_ROWS:K.FS_STIPPLE_ROWS + 32] = \
            (rows[:, 0] << 24) | (rows[:, 1] << 16) | (rows[:, 2] << 8) | rows[:, 3]
    if en[C.GL_FOG]:
        fs[K.FS_FOG] = _FOG_MODES[st.fog_mode]
        fs[K.FS_FOG_COLUMN] = 4                       # after the colour; PHONG says otherwise
        fsf[K.FSF_FOG_COLOR:K.FSF_FOG_COLOR + 4] = st.fog_color
        fsf[K.FSF_FOG_DENSITY] = st.fog_density
        fsf[K.FSF_FOG_END] = st.fog_end
        span = st.fog_end - st.fog_start
        fsf[K.FSF_FOG_SCALE] = 1.0 / span if span != 0 else 1.0     # as Mesa guards it
    return fs, fsf


_FOG_MODES = {C.GL_LINEAR: K.FOG_LINEAR, C.GL_EXP: K.FOG_EXP, C.GL_EXP2: K.FOG_EXP2}


def fog_colors(fs, fsf, rgba, coord):
    """Fog applied in NumPy (points, bitmaps and pixel rectangles): rgba (N, 4), coord (N,)."""
    mode = fs[K.FS_FOG]
    c = np.abs(np.asarray(coord, np.float64))
    if mode == K.FOG_LINEAR:
        f = (fsf[K.FSF_FOG_END] - c) * fsf[K.FSF_FOG_SCALE]
    elif mode == K.FOG_EXP:
        f = np.exp(-fsf[K.FSF_FOG_DENSITY] * c)
    else:
        f = np.exp(-(fsf[K.FSF_FOG_DENSITY] * c) ** 2)
    f = np.nan_to_num(np.clip(f, 0.0, 1.0))[:, None]
    out = np.array(rgba, np.float64)
    out[:, :3] = f * out[:, :3] + (1 - f) * fsf[K.FSF_FOG_COLOR:K.FSF_FOG_COLOR + 3]
    return out
