"""Raw GL state, grouped as glPushAttrib groups it, and the matrix stacks.

Entry points in softgl.api validate and store here; the pipeline reads.  Nothing here touches
pixels.  Matrices are stored as 4x4 float64 arrays in the mathematical (row-major) sense,
``dst_from_src @ column_vector``; GL's column-major memory order is only a matter of the API.
"""
import numpy as np

from .. import constants as C

from .lighting import Lighting
from .texture import TextureState
from .limits import MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES, MAX_LIGHTS, MAX_VIEWPORT_DIM  # noqa: F401
STACK_DEPTHS = {C.GL_MODELVIEW: 32, C.GL_PROJECTION: 32, C.GL_TEXTURE: 10}

# Capabilities glEnable accepts, with their initial values (table 6.x of the spec).
CAPABILITIES = {
    C.GL_DEPTH_TEST: False, C.GL_CULL_FACE: False, C.GL_BLEND: False, C.GL_STENCIL_TEST: False,
    C.GL_SCISSOR_TEST: False, C.GL_ALPHA_TEST: False, C.GL_DITHER: True,
    C.GL_POLYGON_OFFSET_FILL: False, C.GL_POLYGON_OFFSET_LINE: False,
    C.GL_POLYGON_OFFSET_POINT: False,
    C.GL_LIGHTING: False, C.GL_NORMALIZE: False, C.GL_RESCALE_NORMAL: False,
    C.GL_COLOR_MATERIAL: False,
    C.GL_POINT_SMOOTH: False, C.GL_LINE_SMOOTH: False, C.GL_POLYGON_SMOOTH: False,
    C.GL_LINE_STIPPLE: False, C.GL_POLYGON_STIPPLE: False, C.GL_FOG: False,
    C.GL_TEXTURE_1D: False, C.GL_TEXTURE_2D: False, C.GL_COLOR_LOGIC_OP: False,
    C.GL_MULTISAMPLE: True,
}
# Accepted and kept (glIsEnabled, glPushAttrib) though softgl has no evaluators, texture
# coordinate generation or multisampling yet: enabling them changes nothing drawn.
CAPABILITIES.update({cap: False for cap in (
    C.GL_AUTO_NORMAL, *range(C.GL_MAP1_COLOR_4, C.GL_MAP1_COLOR_4 + 9),
    *range(C.GL_MAP2_COLOR_4, C.GL_MAP2_COLOR_4 + 9), *range(C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_S + 4),
    C.GL_INDEX_LOGIC_OP, C.GL_COLOR_SUM, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP,
    C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE)})
CAPABILITIES.update({C.GL_LIGHT0 + i: False for i in range(MAX_LIGHTS)})
CAPABILITIES.update({C.GL_CLIP_PLANE0 + i: False for i in range(MAX_CLIP_PLANES)})

# glPixelStore parameters and their initial values
PIXEL_STORE = {C.GL_PACK_ALIGNMENT: 4, C.GL_UNPACK_ALIGNMENT: 4, C.GL_PACK_ROW_LENGTH: 0,
               C.GL_UNPACK_ROW_LENGTH: 0, C.GL_PACK_SKIP_ROWS: 0, C.GL_UNPACK_SKIP_ROWS: 0,
               C.GL_PACK_SKIP_PIXELS: 0, C.GL_UNPACK_SKIP_PIXELS: 0,
               C.GL_PACK_SWAP_BYTES: 0, C.GL_UNPACK_SWAP_BYTES: 0,
               C.GL_PACK_LSB_FIRST: 0, C.GL_UNPACK_LSB_FIRST: 0}

CLIENT_ARRAYS = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY,
                 C.GL_TEXTURE_COORD_ARRAY, C.GL_INDEX_ARRAY, C.GL_EDGE_FLAG_ARRAY,
                 C.GL_FOG_COORD_ARRAY)


class MatrixStack:
    """A GL matrix stack; ``top`` is the current matrix (dst_from_src)."""

    def __init__(self, depth):
        self.max_depth = depth
        self.stack = [np.eye(4)]

    @property
    def top(self):
        return self.stack[-1]

    @top.setter
    def top(self, m):
        self.stack[-1] = np.asarray(m, dtype=np.float64)

    def __len__(self):
        return len(self.stack)


class ClientArray:
    """One client-side vertex array as glXPointer described it."""

    def __init__(self):
        self.size = 4
        self.type = C.GL_FLOAT
        self.stride = 0
        self.data = None          # the bytes of the pointer, as a flat uint8 array
        self.source = None        # what the user passed (kept alive, returned by glGetPointerv)


class State:
    """All raw GL state of one context."""

    def __init__(self, width, height):
        self.enabled = dict(CAPABILITIES)
        self.client_enabled = {a: False for a in CLIENT_ARRAYS}
        self.arrays = {a: ClientArray() for a in (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY,
                                                  C.GL_COLOR_ARRAY)}
        self.arrays[C.GL_NORMAL_ARRAY].size = 3
        self.arrays[C.GL_FOG_COORD_ARRAY] = ClientArray()         # glFogCoordPointer (GL 1.4)
        self.arrays[C.GL_FOG_COORD_ARRAY].size = 1

        # GL_VIEWPORT_BIT / GL_TRANSFORM_BIT
        self.viewport = (0, 0, width, height)
        self.depth_range = (0.0, 1.0)
        self.matrix_mode = C.GL_MODELVIEW
        self.stacks = {mode: MatrixStack(d) for mode, d in STACK_DEPTHS.items()}
        self.texture = TextureState(self, MatrixStack, ClientArray)   # GL_TEXTURE_BIT, units

        # GL_SCISSOR_BIT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT
        self.scissor = (0, 0, width, height)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.clear_stencil = 0
        self.clear_accum = (0.0, 0.0, 0.0, 0.0)     # GL_ACCUM_BUFFER_BIT (glClearAccum)
        self.color_mask = (True, True, True, True)
        self.depth_func = C.GL_LESS
        self.depth_mask = True
        self.stencil_func = (C.GL_ALWAYS, 0, 0xFF)        # func, ref, value mask
        self.stencil_op = (C.GL_KEEP, C.GL_KEEP, C.GL_KEEP)  # sfail, dpfail, dppass
        self.stencil_writemask = 0xFF
        self.blend_func = (C.GL_ONE, C.GL_ZERO)
        self.blend_equation = C.GL_FUNC_ADD
        self.logic_op = C.GL_COPY
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        self.alpha_func = (C.GL_ALWAYS, 0.0)

        # GL_LIGHTING_BIT (shade model), GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT
        self.shade_model = C.GL_SMOOTH
        self.point_size = 1.0
        self.line_width = 1.0
        self.cull_face = C.GL_BACK
        self.front_face = C.GL_CCW
        self.polygon_offset = (0.0, 0.0)                 # factor, units
        self.polygon_mode = (C.GL_FILL, C.GL_FILL)       # front, back
        self.polygon_stipple = b"\xff" * 128
        self.line_stipple = (1, 0xFFFF)                  # repeat factor, pattern

        # GL_TRANSFORM_BIT: user clip planes, in eye space (transformed when specified, 2.12)
        self.clip_planes = [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES

        # GL_FOG_BIT (3.10)
        self.fog_mode = C.GL_EXP
        self.fog_density = 1.0
        self.fog_start, self.fog_end = 0.0, 1.0
        self.fog_color = (0.0, 0.0, 0.0, 0.0)
        self.fog_index = 0.0
        self.fog_coord_src = C.GL_FRAGMENT_DEPTH     # GL 1.4 / EXT_fog_coord

        # GL_HINT_BIT
        self.hints = {}

        # GL_CURRENT_BIT: the raster position (2.13), in window coordinates
        self.raster_pos = (0.0, 0.0, 0.0, 1.0)
        self.raster_valid = True
        self.raster_color = (1.0, 1.0, 1.0, 1.0)
        self.raster_distance = 0.0
        self.raster_texcoord = (0.0, 0.0, 0.0, 1.0)
        self.edge_flag = True

        # GL_PIXEL_MODE_BIT and the client pixel store (4.3, 3.6.1)
        self.pixel_zoom = (1.0, 1.0)
        self.draw_buffer = C.GL_BACK
        self.read_buffer = C.GL_BACK
        self.pixel_store = dict(PIXEL_STORE)

        # glPushAttrib / glPushClientAttrib
        self.attrib_stack = []
        self.client_attrib_stack = []

        # GL_CURRENT_BIT
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.normal = (0.0, 0.0, 1.0)
        self.fog_coord = 0.0                         # glFogCoord

        self.lighting = Lighting()

        # display lists (GL_LIST_BIT: the base); the list being compiled, and the call depth
        self.list_base = 0
        self.compiling = None
        self.list_depth = 0
        self.deferred_error = None     # (code, fn, args): a failure inside a list being run

        # glBegin/glEnd
        self.begin_mode = None     # the mode between glBegin and glEnd, else None
        self.pending_error = C.GL_NO_ERROR

    def track_color_material(self, color=None):
        """With GL_COLOR_MATERIAL on, the current colour (or ``color``) is written into the
        tracked material properties, and stays there when it is turned off, as in GL and Mesa.
        (While a list is compiled its glColor calls are recorded instead.)"""
        if self.enabled[C.GL_COLOR_MATERIAL] and self.compiling is None:
            self.lighting.track_color(self.color if color is None else color)

    @property
    def current_stack(self):
        return self.stacks[self.matrix_mode]

    @property
    def eye_from_object(self):
        return self.stacks[C.GL_MODELVIEW].top

    @property
    def clip_from_eye(self):
        return self.stacks[C.GL_PROJECTION].top
