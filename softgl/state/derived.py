"""The per-draw contract: every value a draw derives from the GL state, computed once, in one
object (``derive``).  The stages and their kernels read only this and the batch.

    d = derive(ctx)
    print(d)          # what this draw will do

The arrays the kernels take are packed here in the named layouts of softgl.state.layout.

A Draw is immutable once built.  ``derive`` builds on the last one when the entry points
(softgl.api._entry) say that only the matrices changed since (``ctx.changed``): the
matrix-derived fields are computed again, and the materials and the texture units' current
coordinates, which calls other than entry points set too, are packed again by value; any
other change derives everything.
"""
import math

import numpy as np

from .. import constants as C
from ..fragment import ops
from ..fragment import texture as texture_pack
from ..lighting import pack as lighting_pack
from ..raster.setup import DEPTH_MRD, MAX_WIDTH, clip_rect
from ..vertex import texgen
from ..vertex.transform import clip_from_object_f32, normal_matrix
from .layout import CULL_BACK, CULL_BOTH, CULL_FRONT, CULL_NONE, FS, LIGHT, MATERIAL, MODEL
from .limits import MAX_LIGHTS

# What changed since the last derived state (Context.changed, or-ed in by the entry points):
# CHANGED_MATERIALS says a glMaterial call came (the materials are packed by value in any case).
CHANGED_NOTHING, CHANGED_MATRICES, CHANGED_ANY, CHANGED_MATERIALS = 0, 1, 2, 4

_CULL = {C.GL_FRONT: CULL_FRONT, C.GL_BACK: CULL_BACK, C.GL_FRONT_AND_BACK: CULL_BOTH}
NO_LIGHTS = (np.zeros((MAX_LIGHTS, LIGHT.SIZE)), 0, np.zeros((2, MATERIAL.SIZE)),
             np.zeros(MODEL.SIZE))


def _rounded_width(w):
    """A point size or line width as Mesa rasterizes it: rounded half down to an integer
    (1.5 -> 1, 1.6 -> 2), at least 1, at most MAX_WIDTH."""
    return float(max(math.ceil(min(w, MAX_WIDTH) - 0.5), 1.0))      # (min first: w may be inf)


class _on_first_use:
    """functools.cached_property without its lock (a microsecond per use): the value computed
    on first use, then kept in the instance's dict (two threads computing it at once would
    store the same value)."""

    def __init__(self, compute):
        self.compute, self.name = compute, compute.__name__
        self.__doc__ = compute.__doc__

    def __get__(self, obj, cls=None):
        if obj is None:
            return self
        value = obj.__dict__[self.name] = self.compute(obj)
        return value


class Draw:
    """What the GL state decides for a draw.

    Window:    rect (x0, y0, x1, y1: framebuffer ∩ viewport ∩ scissor), viewport, depth_range,
               vp_scale / vp_trans (float32 viewport transform)
    Vertex:    eye_from_object, clip_from_object (float32 MVP), normal_matrix, rescale,
               normalize; lit, two_side, phong (GL_PHONG_WIN with filled polygons);
               lights, nlights, material, model (the packed lighting state: LIGHT, MATERIAL,
               MODEL), packed_lights (the same for the NumPy path); clip_planes (P, 4) eye-space
               user clip planes or None; fog (the fog coordinate is carried), fog_coord
               (the current glFogCoord when it is the fog source, else None)
    Primitive: cull (CULL_*), front_ccw, polygon_mode (front, back), flat, offset
               (factor, units in depth units, when GL_POLYGON_OFFSET_FILL), point_size,
               line_width (rounded), line_stipple (factor, pattern) or None
    Fragment:  fs, fsf (FS / FSF), early_z, plain, two_pass (a visibility pass before the
               per-fragment shading: depth LESS/LEQUAL writing, no blend, stencil, alpha test,
               fog or logic op)
    Texture:   textures (softgl.fragment.texture.PackedTextures, or None when no unit is on),
               tex_units (the packed units' texgen, texture matrices and current coordinates:
               softgl.vertex.texgen.UnitVertexState, or None); separate_specular (lit with
               GL_SEPARATE_SPECULAR_COLOR: the specular term is a second colour, added after
               texturing)
    """

    def __init__(self, ctx):
        st, fb = ctx.state, ctx.buffers
        self._state, self._fb = st, fb
        en = st.enabled
        self.rect = clip_rect(st.viewport, st.scissor, en[C.GL_SCISSOR_TEST], fb.width, fb.height)
        self.viewport, self.depth_range = st.viewport, st.depth_range
        vx, vy, vw, vh = st.viewport
        near, far = st.depth_range
        f32 = np.float32
        self.vp_scale = np.array([vw * 0.5, vh * 0.5, (far - near) * 0.5], f32)
        self.vp_trans = np.array([vx + vw * 0.5, vy + vh * 0.5, (near + far) * 0.5], f32)
        # --- vertex
        mv = st.eye_from_object
        self.eye_from_object = np.ascontiguousarray(mv)
        self._clip_from_eye = st.clip_from_eye
        self.clip_from_object = clip_from_object_f32(st.clip_from_eye, mv)
        self.normalize = en[C.GL_NORMALIZE]
        self._rescale_on = en[C.GL_RESCALE_NORMAL]
        lm = st.lighting
        self.lighting = lm
        self.lit = en[C.GL_LIGHTING]
        self.two_side = self.lit and lm.two_side
        self.polygon_mode = st.polygon_mode
        self.phong = self.lit and st.shade_model == C.GL_PHONG_WIN and \
            st.polygon_mode == (C.GL_FILL, C.GL_FILL)
        self.color_material = en[C.GL_COLOR_MATERIAL]
        if self.lit:
            self.packed_lights, self.lights, self.nlights, self.model = \
                lighting_pack.packed_lights(lm, en)
            self.material = lighting_pack.packed_materials(lm.front, lm.back)
        else:
            self.packed_lights = None
            self.lights, self.nlights, self.material, self.model = NO_LIGHTS
        planes = [p for i, p in enumerate(st.clip_planes) if en[C.GL_CLIP_PLANE0 + i]]
        self.clip_planes = np.array(planes, np.float64) if planes else None
        self.fog = en[C.GL_FOG]
        # GL_FOG_COORD_SRC = GL_FOG_COORD: the current glFogCoord (None: the eye depth |z|)
        self.fog_coord = st.fog_coord if self.fog and st.fog_coord_src == C.GL_FOG_COORD else None
        # --- primitive
        self.cull = _CULL[st.cull_face] if en[C.GL_CULL_FACE] else CULL_NONE
        self.front_ccw = st.front_face == C.GL_CCW
        self.flat = st.shade_model == C.GL_FLAT
        factor, units = st.polygon_offset if en[C.GL_POLYGON_OFFSET_FILL] else (0.0, 0.0)
        self.offset = (factor, units * DEPTH_MRD)
        self.point_size = _rounded_width(st.point_size)
        self.line_width = _rounded_width(st.line_width)
        self.line_stipple = st.line_stipple if en[C.GL_LINE_STIPPLE] else None
        # --- fragment
        self.fs, self.fsf = ops.pack(st, fb)
        self.early_z = bool(self.fs[FS.EARLY_Z])
        self.plain = bool(self.fs[FS.PLAIN])
        fs = self.fs
        self.two_pass = self.phong and bool(fs[FS.DEPTH_TEST]) and st.depth_mask and \
            st.depth_func in (C.GL_LESS, C.GL_LEQUAL) and not (
                fs[FS.BLEND] or fs[FS.STENCIL_TEST] or fs[FS.ALPHA_TEST] or fs[FS.FOG]
                or fs[FS.LOGIC_OP] >= 0)
        # --- texture (3.8): the units that are on, packed once per draw; cheap when none is
        self.textures = texture_pack.pack_units(st)
        self.tex_units = texgen.pack(st, self.textures.units) if self.textures else None
        self.separate_specular = self.lit and \
            lm.color_control == C.GL_SEPARATE_SPECULAR_COLOR
        self._model_cm = None
        # the Draws built on this one by _updated share this token: their state differs only
        # in the matrices and the materials (and the units' current texture coordinates)
        self._full = object()
        # its primitives may be batched with those of such Draws (softgl.pipeline.Pending):
        # no state other than the vertex stage's transform and lighting reads the matrices
        self.joinable = self.textures is None and self.clip_planes is None and \
            not self.fog and not self.phong

    def joins(self, other):
        """The primitives of ``other`` can be batched with this one's, each drawn with its own
        matrices and material (softgl.pipeline.Pending)."""
        return self.joinable and other._full is self._full

    def _updated(self, st, matrices):
        """This draw's state after the matrices changed (``matrices``) or nothing did but the
        materials and current texture coordinates: a new Draw sharing the rest (self, when
        nothing differs)."""
        lm = st.lighting
        material = lighting_pack.packed_materials(lm.front, lm.back) if self.lit else \
            self.material
        if not matrices and material is self.material and self.textures is None:
            return self
        d = object.__new__(Draw)
        d.__dict__.update(self.__dict__)
        if matrices:
            d.eye_from_object = np.ascontiguousarray(st.eye_from_object)
            d._clip_from_eye = st.clip_from_eye
            # (both computed again on first use: the segments of a batch compute their MVPs
            # together, softgl.vertex.stage)
            d.__dict__.pop("clip_from_object", None)
            d.__dict__.pop("_normals", None)
        d.material = material
        if self.textures:
            with np.errstate(all="ignore"):
                d.tex_units = texgen.pack(st, self.textures.units)
        return d

    @_on_first_use
    def clip_from_object(self):
        """The float32 MVP (4, 4) (set at once by a full derive; for a Draw whose matrices
        changed, computed on first use)."""
        return clip_from_object_f32(self._clip_from_eye, self.eye_from_object)

    @_on_first_use
    def _normals(self):
        return normal_matrix(self.eye_from_object, self.normalize, self._rescale_on)

    @property
    def normal_matrix(self):
        """The normal matrix (3, 3) (computed on first use: unlit draws need none)."""
        return self._normals[0]

    @property
    def rescale(self):
        """The GL_RESCALE_NORMAL factor (0: none)."""
        return self._normals[1]

    @property
    def empty(self):
        """Nothing can be drawn: the clip rectangle holds no pixel."""
        return self.rect[2] <= self.rect[0] or self.rect[3] <= self.rect[1]

    def lighting_state(self, varying_colors, materials=None):
        """(lights, nlights, material, model) for the kernels.  ``varying_colors``: the draw's
        colours vary per vertex, so GL_COLOR_MATERIAL applies them per vertex (a constant colour
        was already written into the material when it became current, and the material may
        have changed since, as in Mesa); ``materials``: the (front, back) in force instead of
        the current ones (glMaterial between glBegin and glEnd)."""
        material = self.material
        if materials is not None:
            material = lighting_pack.packed_materials(*materials)
        model = self.model
        if varying_colors and self.color_material:
            if self._model_cm is None:
                self._model_cm = lighting_pack.with_color_material(self.model, self.lighting)
            model = self._model_cm
        return self.lights, self.nlights, material, model

    def __repr__(self):
        self.clip_from_object                       # (shown, when not computed yet)
        fields = ", ".join(f"{k}={v!r}" for k, v in vars(self).items()
                           if not k.startswith("_") and k not in ("lighting", "packed_lights"))
        return f"Draw({fields})"


def derive(ctx):
    """The per-draw contract for the current state of ``ctx``."""
    last, changed = ctx.last_draw, ctx.changed
    if last is None or changed & CHANGED_ANY or last._state is not ctx.state or \
            last._fb is not ctx.buffers or last.lighting is not ctx.state.lighting:
        with np.errstate(all="ignore"):     # (hostile state: NaN, inf; NumPy need not warn)
            d = Draw(ctx)
    else:
        # (no NumPy arithmetic: packing by value, the MVP and normal matrix on first use)
        d = last._updated(ctx.state, changed & CHANGED_MATRICES)
    ctx.last_draw, ctx.changed = d, CHANGED_NOTHING
    return d
