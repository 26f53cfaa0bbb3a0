"""The enum tables of the fragment state: which tokens each call accepts, in the order whose
positions the fragment kernels use as codes (softgl.fragment.ops packs st.blend_func as
``BLEND_FACTORS.index(...)`` and the kernels branch on that index)."""
from .. import constants as C

COMPARE_FUNCS = (C.GL_NEVER, C.GL_LESS, C.GL_EQUAL, C.GL_LEQUAL, C.GL_GREATER, C.GL_NOTEQUAL,
                 C.GL_GEQUAL, C.GL_ALWAYS)
STENCIL_OPS = (C.GL_KEEP, C.GL_ZERO, C.GL_REPLACE, C.GL_INCR, C.GL_DECR, C.GL_INVERT,
               C.GL_INCR_WRAP, C.GL_DECR_WRAP)
BLEND_FACTORS = (C.GL_ZERO, C.GL_ONE, C.GL_SRC_COLOR, C.GL_ONE_MINUS_SRC_COLOR, C.GL_DST_COLOR,
                 C.GL_ONE_MINUS_DST_COLOR, C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA,
                 C.GL_DST_ALPHA, C.GL_ONE_MINUS_DST_ALPHA, C.GL_CONSTANT_COLOR,
                 C.GL_ONE_MINUS_CONSTANT_COLOR, C.GL_CONSTANT_ALPHA, C.GL_ONE_MINUS_CONSTANT_ALPHA,
                 C.GL_SRC_ALPHA_SATURATE)
BLEND_EQUATIONS = (C.GL_FUNC_ADD, C.GL_FUNC_SUBTRACT, C.GL_FUNC_REVERSE_SUBTRACT, C.GL_MIN,
                   C.GL_MAX)
FACES = (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK)
