"""glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (6.1.14).

Each group bit names the State fields and the enables it saves (table 6.x of the spec gives
the groups); a pop restores exactly what its push saved.
"""
import copy

from .. import constants as C
from ..state.limits import MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES, MAX_LIGHTS
from ._entry import as_int, entry, reject

_LIGHTS = tuple(C.GL_LIGHT0 + i for i in range(MAX_LIGHTS))
_CLIP_PLANES = tuple(C.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))
_EVAL_MAPS = tuple(range(C.GL_MAP1_COLOR_4, C.GL_MAP1_COLOR_4 + 9)) + \
    tuple(range(C.GL_MAP2_COLOR_4, C.GL_MAP2_COLOR_4 + 9))

# bit -> (State fields, capabilities)
GROUPS = {
    C.GL_CURRENT_BIT: (("color", "normal", "raster_pos", "raster_valid", "raster_color",
                        "raster_distance", "raster_texcoord", "edge_flag", "fog_coord"), ()),
    C.GL_POINT_BIT: (("point_size",), (C.GL_POINT_SMOOTH,)),
    C.GL_LINE_BIT: (("line_width", "line_stipple"), (C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE)),
    C.GL_POLYGON_BIT: (("cull_face", "front_face", "polygon_mode", "polygon_offset"),
                       (C.GL_CULL_FACE, C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE,
                        C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE,
                        C.GL_POLYGON_OFFSET_POINT)),
    C.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    C.GL_PIXEL_MODE_BIT: (("pixel_zoom", "read_buffer"), ()),
    C.GL_LIGHTING_BIT: (("lighting", "shade_model"),
                        (C.GL_LIGHTING, C.GL_COLOR_MATERIAL) + _LIGHTS),
    # (not GL_FOG_COORD_SRC, though the spec lists it: Mesa 22's glPopAttrib leaves it as is)
    C.GL_FOG_BIT: (("fog_mode", "fog_density", "fog_start", "fog_end", "fog_color",
                    "fog_index"), (C.GL_FOG,)),
    C.GL_DEPTH_BUFFER_BIT: (("depth_func", "depth_mask", "clear_depth"), (C.GL_DEPTH_TEST,)),
    C.GL_ACCUM_BUFFER_BIT: (("clear_accum",), ()),
    C.GL_STENCIL_BUFFER_BIT: (("stencil_func", "stencil_op", "stencil_writemask",
                               "clear_stencil"), (C.GL_STENCIL_TEST,)),
    C.GL_VIEWPORT_BIT: (("viewport", "depth_range"), ()),
    C.GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes"),
                         (C.GL_NORMALIZE, C.GL_RESCALE_NORMAL) + _CLIP_PLANES),
    C.GL_ENABLE_BIT: ((), None),                   # None: every capability
    C.GL_COLOR_BUFFER_BIT: (("clear_color", "color_mask", "blend_func", "blend_color",
                             "blend_equation", "logic_op", "alpha_func", "draw_buffer"),
                            (C.GL_ALPHA_TEST, C.GL_BLEND, C.GL_DITHER, C.GL_COLOR_LOGIC_OP)),
    C.GL_HINT_BIT: (("hints",), ()),
    C.GL_EVAL_BIT: (("eval_grid",), (C.GL_AUTO_NORMAL,) + _EVAL_MAPS),
    C.GL_LIST_BIT: (("list_base",), ()),
    C.GL_TEXTURE_BIT: ((), (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D)),
    C.GL_SCISSOR_BIT: (("scissor",), (C.GL_SCISSOR_TEST,)),
}

CLIENT_GROUPS = {
    C.GL_CLIENT_PIXEL_STORE_BIT: ("pixel_store",),
    C.GL_CLIENT_VERTEX_ARRAY_BIT: ("arrays", "client_enabled"),
}


def _save(st, mask, groups):
    fields, caps = {}, {}
    for bit, (names, group_caps) in groups.items():
        if mask & bit:
            for name in names:
                # a field made on first use (api/eval.py's grid) saves as None: its initial value
                fields[name] = copy.deepcopy(getattr(st, name, None))
            for cap in (st.enabled if group_caps is None else group_caps):
                caps[cap] = st.enabled[cap]
    return fields, caps


def _restore(st, saved):
    fields, caps = saved
    for name, value in fields.items():
        setattr(st, name, value)
    st.enabled.update(caps)


@entry
def glPushAttrib(ctx, mask):
    st = ctx.state
    if len(st.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        reject(C.GL_STACK_OVERFLOW)
    mask = as_int(mask, "mask") & 0xFFFFFFFF
    st.attrib_stack.append(_save(st, mask, GROUPS) + (st.texture.save(st, mask),))


@entry
def glPopAttrib(ctx):
    st = ctx.state
    if not st.attrib_stack:
        reject(C.GL_STACK_UNDERFLOW)
    color_before = st.color
    saved = st.attrib_stack.pop()
    _restore(st, saved[:2])
    st.texture.restore(st, saved[2])       # every unit's texture state (after the enables)
    if "lighting" in saved[0] and st.enabled[C.GL_COLOR_MATERIAL]:
        # As Mesa: with colour material on, the restored material takes the colour that was
        # current *before* the pop (Mesa re-applies colour material before it restores the
        # current colour).
        st.track_color_material(color_before)


@entry
def glPushClientAttrib(ctx, mask):
    st = ctx.state
    if len(st.client_attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        reject(C.GL_STACK_OVERFLOW)
    mask = as_int(mask, "mask")
    fields = {}
    for bit, names in CLIENT_GROUPS.items():
        if mask & bit:
            for name in names:
                # the arrays' data is the client's memory: saved by reference, as GL does
                value = getattr(st, name)
                fields[name] = {k: copy.copy(v) for k, v in value.items()}
    st.client_attrib_stack.append((fields, {}))


@entry
def glPopClientAttrib(ctx):
    st = ctx.state
    if not st.client_attrib_stack:
        reject(C.GL_STACK_UNDERFLOW)
    _restore(st, st.client_attrib_stack.pop())
