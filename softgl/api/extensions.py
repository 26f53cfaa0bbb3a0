"""The extension modules classic programs import (OpenGL.GL.ARB.*, OpenGL.GL.EXT.*), for the
GL 1.2-1.5 functionality softgl's fixed-function pipeline honours, and the fog coordinate calls.

``MODULES`` maps a served module name ("ARB.vertex_buffer_object") to the core names it renames:
each module binds ``glFooARB`` / ``GL_FOO_ARB`` (the vendor's suffix) for the core ``glFoo`` /
``GL_FOO`` softgl.gl has, and PyOpenGL's ``glInit<Name><VENDOR>()`` check (True).  Shader
extensions are not listed: importing them stays softgl run's ImportError.

EXT_fog_coord / GL 1.4: glFogCoord{f,d}[v] set the current fog coordinate (softgl.api.fogcoord),
glFogCoordPointer gives an array of them (enabled with glEnableClientState(GL_FOG_COORD_ARRAY));
with glFog(GL_FOG_COORD_SRC, GL_FOG_COORD) they, not the eye depth, are what fog uses
(softgl.vertex.stage: |fog coordinate| per vertex, as Mesa's fixed-function vertex program).
"""
import numpy as np

from .. import constants as C
from . import query
from ._entry import as_float, entry
from .fogcoord import set_fog_coord
from .geometry import _pointer

__all__ = ["glFogCoordf", "glFogCoordd", "glFogCoordfv", "glFogCoorddv", "glFogCoordPointer"]


@entry(in_begin=True, compiled=False)     # recorded by set_fog_coord, which keeps the value
def glFogCoordf(ctx, coord):
    set_fog_coord(ctx, as_float(coord, "the fog coordinate"))


glFogCoordd = glFogCoordf


def glFogCoordfv(coord):
    v = np.asarray(coord, np.float64).reshape(-1)
    if v.size < 1:
        raise ValueError("glFogCoordfv needs a value")
    glFogCoordf(float(v[0]))


glFogCoorddv = glFogCoordfv


@entry(compiled=False)
def glFogCoordPointer(ctx, type, stride, pointer):
    """The fog coordinate array (GL 1.4): one GL_FLOAT or GL_DOUBLE per vertex."""
    _pointer(ctx, C.GL_FOG_COORD_ARRAY, 1, type, stride, pointer, (1,),
             (C.GL_FLOAT, C.GL_DOUBLE), "glFogCoordPointer")


def _fog_array(field):
    return lambda c: (getattr(c.state.arrays[C.GL_FOG_COORD_ARRAY], field),)


query.register(C.GL_FOG_COORD_SRC, lambda c: (c.state.fog_coord_src,))
query.register(C.GL_CURRENT_FOG_COORD, lambda c: (c.state.fog_coord,), "f")
query.register(C.GL_FOG_COORD_ARRAY_TYPE, _fog_array("type"))
query.register(C.GL_FOG_COORD_ARRAY_STRIDE, _fog_array("stride"))

_BUFFER_CONSTANTS = ["ARRAY_BUFFER", "ELEMENT_ARRAY_BUFFER", "ARRAY_BUFFER_BINDING",
                     "ELEMENT_ARRAY_BUFFER_BINDING", "VERTEX_ARRAY_BUFFER_BINDING",
                     "NORMAL_ARRAY_BUFFER_BINDING", "COLOR_ARRAY_BUFFER_BINDING",
                     "TEXTURE_COORD_ARRAY_BUFFER_BINDING", "STREAM_DRAW", "STREAM_READ",
                     "STREAM_COPY", "STATIC_DRAW", "STATIC_READ", "STATIC_COPY", "DYNAMIC_DRAW",
                     "DYNAMIC_READ", "DYNAMIC_COPY", "READ_ONLY", "WRITE_ONLY", "READ_WRITE",
                     "BUFFER_SIZE", "BUFFER_USAGE", "BUFFER_ACCESS", "BUFFER_MAPPED",
                     "BUFFER_MAP_POINTER"]

# module -> (core function stems, core constant stems); names softgl lacks are left out
MODULES = {
    "ARB.vertex_buffer_object": (
        ["GenBuffers", "BindBuffer", "BufferData", "BufferSubData", "GetBufferSubData",
         "DeleteBuffers", "IsBuffer", "MapBuffer", "UnmapBuffer", "GetBufferParameteriv",
         "GetBufferPointerv"], _BUFFER_CONSTANTS),
    "ARB.multitexture": (
        ["ActiveTexture", "ClientActiveTexture"] +
        [f"MultiTexCoord{n}{t}{v}" for n in "1234" for t in "dfis" for v in ("", "v")],
        ["ACTIVE_TEXTURE", "CLIENT_ACTIVE_TEXTURE", "MAX_TEXTURE_UNITS"] +
        [f"TEXTURE{i}" for i in range(32)]),
    "ARB.transpose_matrix": (
        ["LoadTransposeMatrixf", "LoadTransposeMatrixd", "MultTransposeMatrixf",
         "MultTransposeMatrixd"],
        ["TRANSPOSE_MODELVIEW_MATRIX", "TRANSPOSE_PROJECTION_MATRIX",
         "TRANSPOSE_TEXTURE_MATRIX", "TRANSPOSE_COLOR_MATRIX"]),
    "ARB.window_pos": (
        [f"WindowPos{n}{t}{v}" for n in "23" for t in "dfis" for v in ("", "v")], []),
    "ARB.texture_border_clamp": ([], ["CLAMP_TO_BORDER"]),
    "ARB.texture_non_power_of_two": ([], []),
    "EXT.fog_coord": (
        ["FogCoordf", "FogCoordd", "FogCoordfv", "FogCoorddv", "FogCoordPointer"],
        ["FOG_COORDINATE_SOURCE", "FOG_COORDINATE", "FRAGMENT_DEPTH",
         "CURRENT_FOG_COORDINATE", "FOG_COORDINATE_ARRAY_TYPE", "FOG_COORDINATE_ARRAY_STRIDE",
         "FOG_COORDINATE_ARRAY_POINTER", "FOG_COORDINATE_ARRAY"]),
    "EXT.blend_color": (["BlendColor"], ["CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR",
                                         "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA",
                                         "BLEND_COLOR"]),
    "EXT.blend_minmax": (["BlendEquation"], ["FUNC_ADD", "MIN", "MAX", "BLEND_EQUATION"]),
    "EXT.blend_subtract": ([], ["FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT"]),
    "EXT.texture_object": (["GenTextures", "BindTexture", "DeleteTextures", "IsTexture"],
                           ["TEXTURE_1D_BINDING", "TEXTURE_2D_BINDING"]),
    "EXT.rescale_normal": ([], ["RESCALE_NORMAL"]),
    "EXT.bgra": ([], ["BGR", "BGRA"]),
    "EXT.texture_edge_clamp": ([], ["CLAMP_TO_EDGE"]),
    "SGIS.texture_edge_clamp": ([], ["CLAMP_TO_EDGE"]),
    "EXT.separate_specular_color": ([], ["LIGHT_MODEL_COLOR_CONTROL", "SINGLE_COLOR",
                                         "SEPARATE_SPECULAR_COLOR"]),
    "EXT.polygon_offset": (["PolygonOffset"], ["POLYGON_OFFSET_FILL"]),
    "EXT.vertex_array": (["DrawArrays", "VertexPointer", "NormalPointer", "ColorPointer",
                          "ArrayElement"], ["VERTEX_ARRAY", "NORMAL_ARRAY", "COLOR_ARRAY"]),
}


def _init_name(module):
    """PyOpenGL's extension check: ARB.vertex_buffer_object -> glInitVertexBufferObjectARB."""
    vendor, ext = module.split(".")
    return "glInit" + "".join(w[:1].upper() + w[1:] for w in ext.split("_")) + vendor


def names(module, gl):
    """The names OpenGL.GL.<module> binds, from the namespace ``gl`` (softgl.gl)."""
    vendor = module.split(".")[0]
    funcs, consts = MODULES[module]
    out = {_init_name(module): lambda: True}
    for stem in funcs:
        f = getattr(gl, "gl" + stem, None)
        if f is not None:
            out["gl" + stem + vendor] = f
    for stem in consts:
        v = getattr(gl, "GL_" + stem, getattr(C, "GL_" + stem, None))
        if v is not None:
            out[f"GL_{stem}_{vendor}"] = v
    return out
