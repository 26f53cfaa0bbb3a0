"""The fixed-function pipeline, written once, in order.

    vertex:     object -> eye -> clip -> window (snapped), outcodes, lighting  (vertex kernel)
    primitive:  assembly -> homogeneous clipping of what crosses near/far/the guard band
    raster:     per triangle: setup, facing + culling, coverage, interpolation  (triangle kernel)
    fragment:   [Phong lighting] alpha -> stencil -> depth -> blend -> mask -> write

``draw`` takes one batch: the vertices of a glBegin/glEnd pair or of a glDraw* call, as
structure-of-arrays in object space.
"""
import numpy as np

from . import constants as C
from ._jit import announce_compile
from ._parallel import launch, parts_for
from .fragment import ops, shading
from .primitive import assembly, clip, viewport
from .raster import _kernels, setup
from .raster._snap import SUBPIXEL_BITS, snap_array
from .vertex import _kernels as _vertex_kernels
from .vertex import lighting, transform


class Batch:
    """One draw's vertices as structure-of-arrays; stages add fields as they go."""

    def __init__(self, mode, pos_obj, color, normal, materials=None, elements=None):
        self.mode = mode
        # glDrawElements: the primitives' vertices, as indices into these arrays (else 0..N-1)
        self.elements = elements
        self.pos_obj = pos_obj          # (N, 4) object space
        self.color = color              # (N, 4) current / array colour, or (1, 4) for all
        self.normal = normal            # (N, 3) object-space normals, or (1, 3) for all
        # glMaterial calls between glBegin and glEnd: ((front, back) at glBegin, changes)
        self.materials = materials
        self.pos_clip = None            # (N, 4) clip space
        self.win = None                 # (N, 4) window x, y, z, 1/w
        self.fixed = None               # (N, 2) window x, y on the sub-pixel grid
        self.codes = None               # (N,) outcodes
        self.pos_eye = None             # (N, 3 or 4) eye space, for lighting
        self.normal_eye = None          # (N, 3)
        self.user = None                # (N, P) signed distances to the enabled clip planes
        self.fog = None                 # (N,) fog coordinates, when fog is on
        self.tris_override = None       # (tris, provoking) instead of assembling the mode


def draw(ctx, batch):
    # Hostile input (NaN, inf, w = 0) is handled stage by stage; NumPy need not warn about it.
    with np.errstate(all="ignore"):
        _draw(ctx, batch)


def _draw(ctx, batch):
    st, fb = ctx.state, ctx.framebuffer
    if len(batch.pos_obj) == 0:
        return
    rect = setup.clip_rect(st.viewport, st.scissor, st.enabled[C.GL_SCISSOR_TEST],
                           fb.width, fb.height)
    if rect[2] <= rect[0] or rect[3] <= rect[1]:
        return
    # --- vertex stage -------------------------------------------------------------------
    lit = st.enabled[C.GL_LIGHTING]
    per_fragment = lit and st.shade_model == C.GL_PHONG_WIN and \
        batch.mode in assembly.TRIANGLE_MODES and st.polygon_mode == (C.GL_FILL, C.GL_FILL)
    # glMaterial between glBegin and glEnd gives per-vertex materials: the NumPy lighting
    # (softgl.vertex.lighting) handles those; everything else runs in the vertex kernel.
    per_vertex_materials = lit and not per_fragment and bool(batch.materials)
    colors, back = _vertex_stage(st, batch, lit and not per_fragment and not per_vertex_materials,
                                 per_fragment)
    if per_vertex_materials:
        colors, back = _light(st, batch)

    fs, fsf = ops.pack(st)
    # User clip planes: each vertex's signed distances, and outcode bits for those outside.
    batch.user = clip_plane_distances(st, batch.pos_obj)
    if batch.user is not None:
        batch.codes = batch.codes | clip.user_codes(batch.user)
    # Fog: the fog coordinate of each vertex, |z| in eye space (Mesa's default, eye plane
    # absolute), interpolated per fragment as one more varying.
    batch.fog = np.abs(batch.pos_obj @ st.eye_from_object[2]) if fs[ops.K.FS_FOG] else None
    mode, el = batch.mode, batch.elements
    if mode in assembly.POINT_MODES or mode in assembly.LINE_MODES:
        sel = slice(None) if el is None else el
        if mode in assembly.POINT_MODES:
            _points(ctx, batch.win[sel], batch.codes[sel], colors[sel], rect, fs, fsf,
                    None if batch.fog is None else batch.fog[sel])
        else:
            segs, provoking = assembly.lines(mode, len(batch.pos_clip[sel]))
            resets = np.ones(len(segs), bool) if mode == C.GL_LINES else \
                np.arange(len(segs)) == 0
            _segments(ctx, batch.pos_clip[sel], _with_fog(colors, batch.fog)[sel],
                      None if batch.user is None else batch.user[sel], segs, provoking, resets,
                      rect, fs, fsf)
    elif st.polygon_mode != (C.GL_FILL, C.GL_FILL):
        _unfilled(ctx, batch, colors, back, rect, fs, fsf)
    elif per_fragment:
        _triangles_per_fragment(ctx, batch, rect, fs, fsf)
    else:
        _triangles(ctx, batch, colors, back, rect, fs, fsf)


def _with_fog(colors, fog):
    """Colours (N, 4) with the fog coordinate appended as a fifth varying when fog is on."""
    if fog is None:
        return colors
    return np.hstack([np.broadcast_to(colors, (len(fog), colors.shape[1])), fog[:, None]])


def _vertex_stage(st, batch, lit, want_eye):
    """Transform (and light, when ``lit``) every vertex of the batch in the vertex kernel.
    Sets batch.pos_clip, .win, .fixed, .codes (and .pos_eye / .normal_eye when ``want_eye``); returns
    the front and back colours (back None unless two-sided lighting)."""
    n = len(batch.pos_obj)
    mv = st.eye_from_object
    normalize = st.enabled[C.GL_NORMALIZE]
    normal_matrix, nscale = lighting.normal_transform(mv, normalize, st.enabled[C.GL_RESCALE_NORMAL])
    vx, vy, vw, vh = st.viewport
    near, far = st.depth_range
    f32 = np.float32
    vp_scale = np.array([vw * 0.5, vh * 0.5, (far - near) * 0.5], f32)
    vp_trans = np.array([vx + vw * 0.5, vy + vh * 0.5, (near + far) * 0.5], f32)
    lm = st.lighting
    two_side = lit and lm.two_side
    if lit:
        lights, count, material, model = shading.pack(lm, lighting.PackedLights(lm, st.enabled),
                                                      (lm.front, lm.back))
        model[7], model[8] = shading.color_material_bits(lm, _varying_color_material(st, batch))
    else:
        lights, count, material, model = _NO_LIGHTS
    clip_out = np.empty((n, 4))
    win = np.empty((n, 4))
    fixed = np.empty((n, 2), np.int64)
    codes = np.empty(n, np.int64)
    front = np.empty((n, 4))
    back = np.empty((n, 4)) if two_side else _NO_ROWS
    eye = np.empty((n, 3)) if want_eye else _NO_ROWS
    normal_eye = np.empty((n, 3)) if want_eye else _NO_ROWS
    launch(_vertex_kernels.vertex_stage, (
        np.ascontiguousarray(batch.pos_obj, np.float64), np.ascontiguousarray(batch.normal, np.float64),
        np.ascontiguousarray(batch.color, np.float64), transform.clip_from_object_f32(st.clip_from_eye, mv),
        np.ascontiguousarray(mv), normal_matrix, nscale, normalize,
        vp_scale, vp_trans, lit, two_side, lights, count, material, model,
        clip_out, win, fixed, codes, front, back, eye, normal_eye),
        parts_for(n * (VERTEX_LIT_NS if lit else VERTEX_NS)))
    batch.pos_clip, batch.win, batch.fixed, batch.codes = clip_out, win, fixed, codes
    if want_eye:
        batch.pos_eye, batch.normal_eye = eye, normal_eye
    return front, (back if two_side else None)


def clip_plane_distances(st, pos_obj):
    """(N, P) signed distances of the vertices to the P enabled user clip planes (2.12):
    p_eye . (eye_from_object @ pos_obj); None when no plane is enabled."""
    planes = [p for i, p in enumerate(st.clip_planes) if st.enabled[C.GL_CLIP_PLANE0 + i]]
    if not planes:
        return None
    pos_eye = np.asarray(pos_obj, np.float64) @ st.eye_from_object.T
    return pos_eye @ np.array(planes, np.float64).T


def inside_clip_planes(st, pos_obj):
    d = clip_plane_distances(st, pos_obj)
    return np.ones(len(pos_obj), bool) if d is None else (d >= 0).all(axis=1)


def _varying_color_material(st, batch):
    """Colour material per vertex only when the draw's colours vary (a colour array, or glColor
    between glBegin and glEnd): a constant colour was already written into the material when it
    became current, and the material may have changed since (glMaterial, glPopAttrib), as in
    Mesa, whose fixed-function program reads the material then."""
    return st.enabled[C.GL_COLOR_MATERIAL] and len(batch.color) > 1


def _eye_space(st, batch):
    batch.pos_eye = transform.to_eye(st.eye_from_object, batch.pos_obj)
    normal = np.broadcast_to(batch.normal, (len(batch.pos_obj), 3))
    batch.normal_eye = lighting.eye_normals(normal, st.eye_from_object,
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
        if _varying_color_material(st, batch):
            m = lighting.apply_color_material(m, np.broadcast_to(batch.color, (n, 4)), lm, bit)
        mats.append(m)
    lights = lighting.PackedLights(lm, st.enabled)
    front, back = lighting.light_vertices(batch.pos_eye, batch.normal_eye, mats[0],
                                          mats[1] if lm.two_side else None, lights)
    single = lambda c: None if c is None else c.astype(np.float32).astype(np.float64)  # noqa: E731
    return single(front), single(back)


def _points(ctx, win, codes, colors, rect, fs, fsf, fog=None):
    """A point is drawn when its vertex is inside the view volume and the user clip planes (its
    outcode is 0); fog applies per point, from its vertex's fog coordinate."""
    st, fb = ctx.state, ctx.framebuffer
    keep = codes == 0
    if not keep.any():
        return
    win = win[keep]
    colors = np.broadcast_to(colors, (len(codes), colors.shape[1]))[keep]
    if fog is not None:
        colors = ops.fog_colors(fs, fsf, colors[:, :4], fog[keep])
    # Mesa rounds the size half down to an integer: 1.5 -> 1, 1.6 -> 2.
    size = float(min(max(np.ceil(st.point_size - 0.5), 1.0), setup.MAX_WIDTH))
    announce_compile(_kernels.raster_points)
    _kernels.raster_points(fb.color, fb.depth, fb.stencil, np.ascontiguousarray(win[:, :3]),
                           np.ascontiguousarray(colors[:, :4], np.float64), size, rect, fs, fsf)


def _segments(ctx, pos_clip, attrs, user, segs, provoking, resets, rect, fs, fsf):
    """Draw line segments ``segs`` (S, 2) between vertices of pos_clip (M, 4) carrying attrs
    (M, K: colour, then the fog coordinate when fog is on): clipped (with the user planes'
    distances ``user``), stippled (the counter restarts where ``resets``), then each drawn as
    llvmpipe's parallelogram by the triangle kernel."""
    st, fb = ctx.state, ctx.framebuffer
    if len(segs) == 0:
        return
    attrs = np.broadcast_to(attrs, (len(pos_clip), attrs.shape[1]))
    a, b, ca, cb, kept = clip.lines(pos_clip, attrs, segs, user)
    if len(kept) == 0:
        return
    if st.shade_model == C.GL_FLAT:                    # the provoking vertex colours the line
        ca, cb = ca.copy(), cb.copy()
        ca[:, :4] = cb[:, :4] = attrs[provoking[kept], :4]
    wa = viewport.to_window(a, st.viewport, st.depth_range)
    wb = viewport.to_window(b, st.viewport, st.depth_range)
    if st.enabled[C.GL_LINE_STIPPLE]:
        wa, wb, ca, cb = setup.stipple(wa, wb, ca, cb, resets[kept], *st.line_stipple)
        if len(wa) == 0:
            return
    width = float(min(max(np.ceil(st.line_width - 0.5), 1.0), setup.MAX_WIDTH))
    win, fixed, vary, tris = setup.line_setup(wa, wb, ca, cb, width, fb.height)
    if fs[ops.K.FS_STIPPLE]:                           # polygon stipple is for polygons
        fs = fs.copy()
        fs[ops.K.FS_STIPPLE] = 0
    vary = np.ascontiguousarray(vary)
    _draw_triangles(ctx, (win, fixed, vary, tris, tris[:, 0].copy()), vary, vary, rect, fs, fsf,
                    _kernels.COLOR, False, False, polygon=False)


def _unfilled(ctx, batch, colors, back, rect, fs, fsf):
    """glPolygonMode GL_LINE / GL_POINT (3.6.4), as Mesa's draw module does it: each triangle
    of the primitive's split decides its facing and culling, then draws its edges that are
    edges of the primitive (not the split's diagonals) as lines, or the vertices that start
    them as points, in the mode of its face; two-sided lighting picks the colours by facing,
    flat shading the provoking vertex's."""
    st = ctx.state
    n = len(batch.pos_clip) if batch.elements is None else len(batch.elements)
    any_clipped = bool(batch.codes.any())
    tris, provoking = assembly.triangles(batch.mode, n, any_clipped)
    flags = assembly.edge_flags(batch.mode, n, any_clipped)
    if len(tris) == 0:
        return
    if batch.elements is not None:
        tris, provoking = batch.elements[tris], batch.elements[provoking]
    x, y = batch.win[tris, 0], batch.win[tris, 1]                  # (T, 3)
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    front = (area > 0) == (st.front_face == C.GL_CCW)
    keep = area != 0
    if st.enabled[C.GL_CULL_FACE]:
        cull = st.cull_face
        keep &= ~((cull == C.GL_FRONT_AND_BACK) | ((cull == C.GL_FRONT) & front) |
                  ((cull == C.GL_BACK) & ~front))
    colors = np.broadcast_to(colors, (len(batch.pos_clip), 4))
    back = colors if back is None else back
    for face, face_mode in ((True, st.polygon_mode[0]), (False, st.polygon_mode[1])):
        sel = keep & (front == face)
        if not sel.any():
            continue
        if face_mode == C.GL_FILL:                 # this face filled, the other one not
            batch.tris_override = (tris[sel], provoking[sel])
            _triangles(ctx, batch, colors, None if back is colors else back, rect, fs, fsf)
            batch.tris_override = None
            continue
        attrs = _with_fog(colors if face else back, batch.fog)
        t, f = tris[sel], flags[sel]
        if face_mode == C.GL_POINT:
            v = t[f]                                               # the flagged edges' starts
            _points(ctx, batch.win[v], batch.codes[v], attrs[v, :4], rect, fs, fsf,
                    None if batch.fog is None else batch.fog[v])
            continue
        ends = np.stack([t, np.roll(t, -1, axis=1)], axis=2)[f]    # (E, 2) flagged edges
        v = ends.reshape(-1)
        edge_attrs = attrs[v].copy()
        if st.shade_model == C.GL_FLAT:                            # the triangle's provoking
            prov = np.repeat(provoking[sel], f.sum(axis=1))
            edge_attrs[:, :4] = np.repeat(attrs[prov, :4], 2, axis=0)
        segs = np.arange(len(v)).reshape(-1, 2)
        # the stipple counter restarts with each triangle
        resets = np.zeros(len(segs), bool)
        resets[np.cumsum(f.sum(axis=1))[:-1]] = True
        resets[0] = True
        _segments(ctx, batch.pos_clip[v], edge_attrs, None if batch.user is None else
                  batch.user[v], segs, segs[:, 1], resets, rect, fs, fsf)


def _assemble_clip(st, batch, attrs):
    """Assembly and homogeneous clipping of the batch's triangles carrying ``attrs`` (N, K).

    Returns (win (N', 4), fixed (N', 2), attrs (N', K), tris (T, 3), provoking vertex (T,)) in
    primitive order, clipped pieces taking their triangle's place; or None when nothing is left."""
    pos_clip, codes, elements, mode = batch.pos_clip, batch.codes, batch.elements, batch.mode
    n = len(pos_clip) if elements is None else len(elements)
    if batch.tris_override is not None:
        tris, provoking = batch.tris_override
    elif mode == C.GL_TRIANGLES and elements is not None:      # the common indexed case
        tris = elements[:n // 3 * 3].reshape(-1, 3)
        provoking = tris[:, 2]
    else:
        tris, provoking = assembly.triangles(mode, n, any_clipped=bool(codes.any()))
        if elements is not None:
            tris, provoking = elements[tris], elements[provoking]
    if len(tris) == 0:
        return None
    win, fixed = batch.win, batch.fixed
    if not (codes & clip.NEEDS_CLIPPING).any():      # nothing crosses near, far or the guard band
        return win, fixed, attrs, np.ascontiguousarray(tris), np.ascontiguousarray(provoking)
    nuser = 0 if batch.user is None else batch.user.shape[1]
    if nuser:                                        # the clip distances ride along as attributes
        attrs = np.hstack([np.broadcast_to(attrs, (len(pos_clip), attrs.shape[1])), batch.user])
    pos, attrs, tris, parent = clip.triangles(pos_clip, attrs, tris, codes, nuser)
    if nuser:
        attrs = attrs[:, :attrs.shape[1] - nuser]
    if len(tris) == 0:
        return None
    if len(pos) != len(pos_clip):                     # some were clipped: restore the order
        order = np.argsort(parent, kind="stable")
        tris, parent = tris[order], parent[order]
        new = viewport.to_window(pos[len(pos_clip):], st.viewport, st.depth_range)
        win = np.vstack([win, new])
        fixed = np.vstack([fixed, snap_array(new[:, :2])])
    return win, fixed, attrs, np.ascontiguousarray(tris), np.ascontiguousarray(provoking[parent])


_CULL = {C.GL_FRONT: 1, C.GL_BACK: 2, C.GL_FRONT_AND_BACK: 3}
# Rough serial costs (ns, measured on the benchmark machine) that decide whether a kernel is
# worth splitting across threads (softgl._parallel.parts_for): per vertex, per triangle, per
# pixel of the draw's bounding box.
VERTEX_NS, VERTEX_LIT_NS, TRIANGLE_NS, PIXEL_NS, PHONG_PIXEL_NS = 15, 40, 20, 60, 150
_NO_LIGHTS = (np.zeros((8, shading.K.LIGHT_COLS)), 0, np.zeros((2, shading.K.MAT_COLS)),
              np.zeros(shading.K.MODEL_COLS))
_NO_IDS = np.zeros((1, 1), np.int32)
_NO_ROWS = np.zeros((0, 4))


def _draw_triangles(ctx, prims, vary, vary_back, rect, fs, fsf, mode, use_flat, two_side,
                    ids=_NO_IDS, store=0, shading_state=_NO_LIGHTS, polygon=True):
    """Run the fused setup + raster kernel; returns the stored (planes, back) when ``store``.
    ``polygon``: culling and polygon offset apply (not to the triangles lines are drawn as)."""
    st, fb = ctx.state, ctx.framebuffer
    win, fixed, _, tris, provoking = prims
    offset_on = polygon and st.enabled[C.GL_POLYGON_OFFSET_FILL]
    factor, units = st.polygon_offset if offset_on else (0.0, 0.0)
    cull = _CULL[st.cull_face] if polygon and st.enabled[C.GL_CULL_FACE] else 0
    planes = np.empty((store, 2 + vary.shape[1], 3))
    back = np.zeros(store, np.bool_)
    launch(_kernels.draw_triangles,
           (fb.color, fb.depth, fb.stencil, win, fixed, vary, vary_back, tris, provoking, rect, cull,
            st.front_face == C.GL_CCW, two_side, use_flat, factor, units * setup.DEPTH_MRD, fs,
            fsf, mode, ids, planes, back, *shading_state),
           parts_for(len(tris) * TRIANGLE_NS + _area(_pixel_box(fixed, rect)) *
                     (PHONG_PIXEL_NS if mode == _kernels.PHONG else PIXEL_NS)))
    return planes, back


def _pixel_box(fixed, rect):
    """The part (x0, y0, x1, y1) of the clip rectangle that holds every pixel centre the
    snapped vertices ``fixed`` can cover (the bounds the triangle kernel takes them from)."""
    if len(fixed) == 0:
        return np.array([rect[0], rect[1], rect[0], rect[1]], np.int64)
    x, y = fixed[:, 0], fixed[:, 1]             # (per column: NumPy reduces axis 0 slowly)
    return np.array([max(int(x.min()) >> SUBPIXEL_BITS, rect[0]),
                     max(int(y.min()) >> SUBPIXEL_BITS, rect[1]),
                     min((int(x.max()) >> SUBPIXEL_BITS) + 1, rect[2]),
                     min((int(y.max()) >> SUBPIXEL_BITS) + 1, rect[3])], np.int64)


def _area(box):
    return max(int(box[2] - box[0]), 0) * max(int(box[3] - box[1]), 0)


def _triangles(ctx, batch, colors, back, rect, fs, fsf):
    st = ctx.state
    # Two-sided lighting carries both colours through clipping; the kernel picks one per
    # triangle from its facing.
    both = colors if back is None else np.hstack([colors, back])
    prims = _assemble_clip(st, batch, _with_fog(both, batch.fog))
    if prims is None:
        return
    attrs = prims[2]
    fog = attrs[:, -1:] if batch.fog is not None else attrs[:, :0]
    if back is None and batch.fog is None:
        vary = np.ascontiguousarray(attrs)            # the colours themselves: no copy
    else:
        vary = np.ascontiguousarray(np.hstack([attrs[:, :4], fog]))
    vary_back = np.ascontiguousarray(np.hstack([attrs[:, 4:8], fog])) if back is not None else vary
    _draw_triangles(ctx, prims, vary, vary_back, rect, fs, fsf, _kernels.COLOR,
                    st.shade_model == C.GL_FLAT, back is not None)


def _triangles_per_fragment(ctx, batch, rect, fs, fsf):
    """GL_PHONG_WIN: eye position, normal and colour are interpolated perspective-correctly and
    lit per fragment.  Where the fragment state allows it (depth test LESS/LEQUAL writing depth,
    no blending, stencil or alpha test), a visibility pass first resolves depth, so that only the
    fragment that survives is shaded."""
    st, fb = ctx.state, ctx.framebuffer
    lm = st.lighting
    color = np.clip(batch.color.astype(np.float32), 0, 1).astype(np.float64)
    attrs = np.hstack([np.broadcast_to(color, (len(batch.pos_eye), 4)), batch.pos_eye,
                       batch.normal_eye])
    prims = _assemble_clip(st, batch, attrs)
    if prims is None:
        return
    vary = np.ascontiguousarray(prims[2])
    start = batch.materials[0] if batch.materials else (lm.front, lm.back)
    lights, n, material, model = shading.pack(lm, lighting.PackedLights(lm, st.enabled), start)
    model[7], model[8] = shading.color_material_bits(lm, _varying_color_material(st, batch))
    state = (lights, n, material, model)
    en = st.enabled
    if fs[ops.K.FS_FOG]:
        fs = fs.copy()
        fs[ops.K.FS_FOG_COLUMN] = 6                   # the fog coordinate is |z| of the eye position
    two_pass = en[C.GL_DEPTH_TEST] and st.depth_mask and \
        st.depth_func in (C.GL_LESS, C.GL_LEQUAL) and not (
            en[C.GL_BLEND] or en[C.GL_STENCIL_TEST] or en[C.GL_ALPHA_TEST] or en[C.GL_FOG] or
            en[C.GL_COLOR_LOGIC_OP])
    if not two_pass:
        _draw_triangles(ctx, prims, vary, vary, rect, fs, fsf, _kernels.PHONG, False,
                        lm.two_side, shading_state=state)
        return
    # The shading pass only needs the pixels the draw can cover.
    box = _pixel_box(prims[1], rect)
    if _area(box) == 0:
        return
    ids = fb.triangle_ids()
    ids[box[1]:box[3], box[0]:box[2]] = -1
    planes, back = _draw_triangles(ctx, prims, vary, vary, box, fs, fsf, _kernels.VISIBILITY,
                                   False, lm.two_side, ids, len(prims[3]), state)
    launch(_kernels.shade_visible,
           (fb.color, ids, box, planes, back, lights, n, material, model, fs),
           parts_for((box[2] - box[0]) * (box[3] - box[1]) * PHONG_PIXEL_NS))
