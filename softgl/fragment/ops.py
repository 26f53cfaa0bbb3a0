"""Pack the fragment-operation state once per draw for the kernels (see _ops for the layout)."""
import numpy as np

from .. import constants as C
from ..api.state import BLEND_FACTORS, STENCIL_OPS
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
    fs[K.FS_ALPHA_TEST] = en[C.GL_ALPHA_TEST]
    fs[K.FS_ALPHA_FUNC] = st.alpha_func[0] - C.GL_NEVER
    fsf[K.FSF_BLEND_COLOR:K.FSF_BLEND_COLOR + 4] = st.blend_color
    fsf[K.FSF_ALPHA_REF] = st.alpha_func[1]
    return fs, fsf
