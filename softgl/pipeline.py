"""The fixed-function pipeline, written once, in order.

    vertex:     object -> eye -> clip; colours (lighting slots in here)
    primitive:  assembly -> homogeneous clipping -> divide + viewport -> culling
    raster:     setup (vectorised over primitives) -> Numba coverage kernels
    fragment:   alpha -> stencil -> depth -> blend -> mask -> write  (inside the kernels)

``draw`` takes one batch: the vertices of a glBegin/glEnd pair or of a glDraw* call, as
structure-of-arrays in object space.
"""
import numpy as np

from . import constants as C
from ._jit import announce_compile
from .fragment import ops, shading
from .primitive import assembly, clip, viewport
from .raster import _kernels, setup
from .vertex import lighting, transform


class Batch:
    """One draw's vertices as structure-of-arrays; stages add fields as they go."""

    def __init__(self, mode, pos_obj, color, normal, materials=None):
        self.mode = mode
        self.pos_obj = pos_obj          # (N, 4) object space
        self.color = color              # (N, 4) current / array colour
        self.normal = normal            # (N, 3) object-space normals
        # glMaterial calls between glBegin and glEnd: ((front, back) at glBegin, changes)
        self.materials = materials
        self.pos_eye = None             # (N, 4) eye space
        self.pos_clip = None            # (N, 4) clip space
        self.normal_eye = None          # (N, 3), when lighting


def draw(ctx, batch):
    # Hostile input (NaN, inf, w = 0) is handled stage by stage; NumPy need not warn about it.
    with np.errstate(all="ignore"):
        _draw(ctx, batch)


def _draw(ctx, batch):
    st, fb = ctx.state, ctx.framebuffer
    if len(batch.pos_obj) == 0:
        return
    # --- vertex stage -------------------------------------------------------------------
    batch.pos_clip = transform.to_clip_direct(st.clip_from_eye, st.eye_from_object, batch.pos_obj)
    per_fragment = st.enabled[C.GL_LIGHTING] and st.shade_model == C.GL_PHONG_WIN and \
        batch.mode in assembly.TRIANGLE_MODES
    if per_fragment:
        colors, back = None, None                    # lit per fragment, in the raster stage
    elif st.enabled[C.GL_LIGHTING]:
        colors, back = _light(st, batch)
    else:
        colors, back = transform.colors_unlit(batch.color), None

    rect = setup.clip_rect(st.viewport, st.scissor, st.enabled[C.GL_SCISSOR_TEST],
                           fb.width, fb.height)
    if rect[2] <= rect[0] or rect[3] <= rect[1]:
        return
    fs, fsf = ops.pack(st)
    announce_compile(_kernels.raster_triangles, _kernels.raster_points)
    mode = batch.mode
    if mode in assembly.POINT_MODES:
        _points(ctx, batch.pos_clip, colors, rect, fs, fsf)
    elif mode in assembly.LINE_MODES:
        _lines(ctx, mode, batch.pos_clip, colors, rect, fs, fsf)
    elif per_fragment:
        _triangles_per_fragment(ctx, batch, rect, fs, fsf)
    else:
        _triangles(ctx, mode, batch.pos_clip, colors, back, rect, fs, fsf)


def _eye_space(st, batch):
    batch.pos_eye = transform.to_eye(st.eye_from_object, batch.pos_obj)
    batch.normal_eye = lighting.eye_normals(batch.normal, st.eye_from_object,
                                            st.enabled[C.GL_NORMALIZE],
                                            st.enabled[C.GL_RESCALE_NORMAL])


def _light(st, batch):
    """The vertex stage's lighting: lit front colours, and back colours for two-sided lighting."""
    lm = st.lighting
    _eye_space(st, batch)
    start, changes = batch.materials if batch.materials else ((lm.front, lm.back), [])
    n = len(batch.pos_obj)
    faces = [(start[0], C.GL_FRONT)] + ([(start[1], C.GL_BACK)] if lm.two_side else [])
    mats = []
    for material, bit in faces:
        m = lighting.material_arrays(material, changes, n, bit)
        if st.enabled[C.GL_COLOR_MATERIAL]:
            m = lighting.apply_color_material(m, batch.color, lm, bit)
        mats.append(m)
    lights = lighting.PackedLights(lm, st.enabled)
    front, back = lighting.light_vertices(batch.pos_eye, batch.normal_eye, mats[0],
                                          mats[1] if lm.two_side else None, lights)
    single = lambda c: None if c is None else c.astype(np.float32).astype(np.float64)  # noqa: E731
    return single(front), single(back)


def _points(ctx, pos_clip, colors, rect, fs, fsf):
    st, fb = ctx.state, ctx.framebuffer
    keep = clip.points(pos_clip)
    if not keep.any():
        return
    win = viewport.to_window(pos_clip[keep], st.viewport, st.depth_range)
    # Mesa rounds the size half down to an integer: 1.5 -> 1, 1.6 -> 2.
    size = float(min(max(np.ceil(st.point_size - 0.5), 1.0), setup.MAX_WIDTH))
    _kernels.raster_points(fb.color, fb.depth, fb.stencil, np.ascontiguousarray(win[:, :3]),
                           np.ascontiguousarray(colors[keep]), size, rect, fs, fsf)


def _lines(ctx, mode, pos_clip, colors, rect, fs, fsf):
    st, fb = ctx.state, ctx.framebuffer
    segs, provoking = assembly.lines(mode, len(pos_clip))
    if len(segs) == 0:
        return
    a, b, ca, cb, kept = clip.lines(pos_clip, colors, segs)
    if len(kept) == 0:
        return
    flat = st.shade_model == C.GL_FLAT                 # the provoking vertex colours the line
    flat_colors = colors[provoking[kept]]
    wa = viewport.to_window(a, st.viewport, st.depth_range)
    wb = viewport.to_window(b, st.viewport, st.depth_range)
    width = float(min(max(np.ceil(st.line_width - 0.5), 1.0), setup.MAX_WIDTH))
    fixed, bias, bbox, planes, flat_c = setup.line_setup(wa, wb, ca, cb, flat_colors, width, rect,
                                                         fb.height)
    _kernels.raster_triangles(fb.color, fb.depth, fb.stencil, fixed, bias, bbox, planes, flat_c,
                              flat, fs, fsf, _kernels.COLOR, _NO_IDS, np.zeros(len(fixed), np.bool_),
                              *_NO_LIGHTS)


def _assemble_clip_cull(st, mode, pos_clip, attrs):
    """Assembly -> clipping -> viewport -> culling for triangles carrying ``attrs`` (N, K).

    Returns (win, tris, tri_attrs (T, 3, K), provoking attrs (T, K), front (T,)) or None."""
    codes = clip.outcodes(pos_clip)
    tris, provoking = assembly.triangles(mode, len(pos_clip), any_clipped=bool(codes.any()))
    if len(tris) == 0:
        return None
    flat_attrs = attrs[provoking]                    # per triangle, before clipping
    pos, attrs, tris, parent = clip.triangles(pos_clip, attrs, tris, codes)
    if len(tris) == 0:
        return None
    win = viewport.to_window(pos, st.viewport, st.depth_range)
    area = viewport.signed_area(win, tris)
    front = viewport.front_facing(area, st.front_face)
    keep = viewport.cull_mask(front, st.enabled[C.GL_CULL_FACE], st.cull_face)
    if not keep.any():
        return None
    tris, parent = tris[keep], parent[keep]
    return win, tris, attrs[tris], flat_attrs[parent], front[keep]


def _offset(st):
    return st.polygon_offset if st.enabled[C.GL_POLYGON_OFFSET_FILL] else None


_NO_LIGHTS = (np.zeros((8, shading.K.LIGHT_COLS)), 0, np.zeros((2, shading.K.MAT_COLS)),
              np.zeros(shading.K.MODEL_COLS))


def _triangles(ctx, mode, pos_clip, colors, back, rect, fs, fsf):
    st, fb = ctx.state, ctx.framebuffer
    # Two-sided lighting carries both colours through clipping and picks one per triangle.
    both = colors if back is None else np.hstack([colors, back])
    prims = _assemble_clip_cull(st, mode, pos_clip, both)
    if prims is None:
        return
    win, tris, tri_colors, flat_colors, front = prims
    if back is not None:                             # facing decides which colour applies
        tri_colors = np.where(front[:, None, None], tri_colors[..., :4], tri_colors[..., 4:])
        flat_colors = np.where(front[:, None], flat_colors[:, :4], flat_colors[:, 4:])
    keep, fixed, bias, bbox, planes, flat_c = setup.triangles(win, tri_colors, tris, flat_colors,
                                                              rect, _offset(st))
    _kernels.raster_triangles(fb.color, fb.depth, fb.stencil, fixed, bias, bbox, planes, flat_c,
                              st.shade_model == C.GL_FLAT, fs, fsf, _kernels.COLOR,
                              _NO_IDS, np.zeros(len(fixed), np.bool_), *_NO_LIGHTS)


_NO_IDS = np.zeros((1, 1), np.int32)


def _triangles_per_fragment(ctx, batch, rect, fs, fsf):
    """GL_PHONG_WIN: eye position, normal and colour are interpolated perspective-correctly and
    lit per fragment.  Where the fragment state allows it (depth test LESS/LEQUAL writing depth,
    no blending, stencil or alpha test), a visibility pass first resolves depth, so that only the
    fragment that survives is shaded."""
    st, fb = ctx.state, ctx.framebuffer
    lm = st.lighting
    _eye_space(st, batch)
    color = np.clip(batch.color.astype(np.float32), 0, 1).astype(np.float64)
    attrs = np.hstack([color, batch.pos_eye[:, :3], batch.normal_eye])
    prims = _assemble_clip_cull(st, batch.mode, batch.pos_clip, attrs)
    if prims is None:
        return
    win, tris, tri_attrs, flat_attrs, front = prims
    keep, fixed, bias, bbox, planes, _ = setup.triangles(win, tri_attrs, tris, flat_attrs[:, :4],
                                                         rect, _offset(st))
    if len(fixed) == 0:
        return
    back = (~front[keep]) & lm.two_side
    start = batch.materials[0] if batch.materials else (lm.front, lm.back)
    lights, n, material, model = shading.pack(lm, lighting.PackedLights(lm, st.enabled), start)
    model[7], model[8] = shading.color_material_bits(lm, st.enabled[C.GL_COLOR_MATERIAL])
    en = st.enabled
    two_pass = en[C.GL_DEPTH_TEST] and st.depth_mask and \
        st.depth_func in (C.GL_LESS, C.GL_LEQUAL) and not (
            en[C.GL_BLEND] or en[C.GL_STENCIL_TEST] or en[C.GL_ALPHA_TEST])
    if not two_pass:
        _kernels.raster_triangles(fb.color, fb.depth, fb.stencil, fixed, bias, bbox, planes,
                                  np.zeros((len(fixed), 4)), False, fs, fsf, _kernels.PHONG, _NO_IDS, back,
                                  lights, n, material, model)
        return
    x0, y0 = bbox[:, :2].min(axis=0)
    x1, y1 = bbox[:, 2:].max(axis=0)
    box = np.array([max(x0, rect[0]), max(y0, rect[1]), min(x1, rect[2]), min(y1, rect[3])])
    if box[2] <= box[0] or box[3] <= box[1]:
        return
    ids = fb.triangle_ids()
    ids[box[1]:box[3], box[0]:box[2]] = -1
    _kernels.raster_triangles(fb.color, fb.depth, fb.stencil, fixed, bias, bbox, planes,
                              np.zeros((len(fixed), 4)), False, fs, fsf, _kernels.VISIBILITY, ids, back,
                              lights, n, material, model)
    _kernels.shade_visible(fb.color, ids, box, planes, back, lights, n, material, model, fs)
