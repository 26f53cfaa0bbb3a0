"""The vertex stage's driver: runs the vertex kernel (softgl.vertex._kernels) over every vertex
of a batch with the draw's derived state, and adds what the later stages need to the batch:
clip, window and snapped positions, outcodes (with the user clip planes' bits), user clip
distances, fog coordinates and the lit (or clamped) colours - front, and back for two-sided
lighting."""
import numpy as np

from .. import constants as C
from .._parallel import launch, parts_for
from ..geometry.matrices import apply
from ..lighting import reference
from ..state.layout import VARY
from . import _kernels, texgen
from .outcodes import user_codes
from .transform import clip_from_object_f32_many, normal_matrices

# Rough serial costs (ns) per vertex that decide whether the kernel is worth splitting across
# threads (softgl._parallel.parts_for); benchmarks/ measures them.
VERTEX_NS, VERTEX_LIT_NS = 15, 40
_NO_ROWS = np.zeros((0, 4))
_NO_NORMALS = (np.eye(3), 0.0)         # unlit, no eye-space output: normals unused


class Vertices:
    """Per-vertex arrays after the vertex stage, as the primitives index them: clip, window
    and snapped positions, outcodes, user clip distances (or None), and the varyings ``vary``
    (N, K) (``vary_back``: with the back colours, for two-sided lighting) in the columns that
    ``vl`` (layout VARY of softgl.state.layout) names."""

    def __init__(self, pos_clip, win, fixed, codes, user, vary, vary_back, vl):
        self.pos_clip, self.win, self.fixed, self.codes, self.user = pos_clip, win, fixed, codes, user
        self.vary, self.vary_back, self.vl = vary, vary_back, vl
        self.box = None              # (clip rectangle, pixel box): raster.triangles.verts_box

    def take(self, rows, vary=None):
        """The vertices ``rows`` (with other varyings ``vary`` for them, when given)."""
        return Vertices(self.pos_clip[rows], self.win[rows], self.fixed[rows], self.codes[rows],
                        None if self.user is None else self.user[rows],
                        self.vary[rows] if vary is None else vary, None, self.vl)


def run(d, batch, lit, want_eye):
    """Transform (and light, when ``lit``) every vertex of the batch in the vertex kernel.
    Sets batch.pos_clip, .win, .fixed, .codes, .front, .back (None unless two-sided lighting),
    .spec (GL_SEPARATE_SPECULAR_COLOR's secondary colours, front then back, when lit with it),
    .pos_eye / .normal_eye when ``want_eye``, .user and .fog."""
    n = len(batch.pos_obj)
    two_side = lit and d.two_side
    lights, nlights, material, model = d.lighting_state(len(batch.color) > 1) if lit else \
        (d.lights, d.nlights, d.material, d.model)
    clip_out = np.empty((n, 4))
    win = np.empty((n, 4))
    fixed = np.empty((n, 2), np.int64)
    codes = np.empty(n, np.int64)
    front = np.empty((n, 4))
    back = np.empty((n, 4)) if two_side else _NO_ROWS
    eye = np.empty((n, 3)) if want_eye else _NO_ROWS
    normal_eye = np.empty((n, 3)) if want_eye else _NO_ROWS
    separate = lit and d.separate_specular
    spec = np.empty((n, 6)) if separate else _NO_ROWS
    launch(_kernels.vertex_stage, (
        np.ascontiguousarray(batch.pos_obj, np.float64), np.ascontiguousarray(batch.normal, np.float64),
        np.ascontiguousarray(batch.color, np.float64),
        *_segments(d, batch, n, material, lit or want_eye), d.normalize,
        d.vp_scale, d.vp_trans, lit, two_side,
        lights, nlights, model,
        clip_out, win, fixed, codes, front, back, eye, normal_eye, spec),
        parts_for(n * (VERTEX_LIT_NS if lit else VERTEX_NS)))
    batch.pos_clip, batch.win, batch.fixed, batch.codes = clip_out, win, fixed, codes
    batch.front, batch.back = front, (back if two_side else None)
    batch.spec = spec if separate else None
    if want_eye:
        batch.pos_eye, batch.normal_eye = eye, normal_eye
    # User clip planes: each vertex's signed distances, and outcode bits for those outside.
    batch.user = clip_plane_distances(d, batch.pos_obj)
    if batch.user is not None:
        batch.codes = batch.codes | user_codes(batch.user)
    # Fog: the fog coordinate of each vertex, |z| in eye space (Mesa's default, eye plane
    # absolute), interpolated per fragment as one more varying.
    batch.fog = np.abs(batch.pos_obj @ d.eye_from_object[2]) if d.fog and d.fog_coord is None \
        else None
    if d.fog_coord is not None:         # GL_FOG_COORD source: |glFogCoord|, as Mesa 22 takes it
        given = d.fog_coord if batch.fogcoord is None else batch.fogcoord
        batch.fog = np.abs(np.broadcast_to(np.float32(given), (n,))).astype(np.float64)


def _segments(d, batch, n, material, normals):
    """The vertex kernel's per-segment arguments (seg, mvps, mvs, nmats, nscales, materials):
    one segment of ``d``'s matrices and ``material`` for every row, or those of each Draw of
    batch.segments (primitives batched across matrix and glMaterial changes, each segment
    with its own derived state; their other state is d's).  ``normals``: the normal matrices
    are needed (lit, or the eye normals are)."""
    if batch.segments is None:
        nmat, nscale = (d.normal_matrix, d.rescale) if normals else _NO_NORMALS
        return (np.array((0, n), np.int64), d.clip_from_object[None], d.eye_from_object[None],
                nmat[None], np.array((nscale,)), material[None])
    seg, ds = batch.segments
    mvs = _stacked([e.eye_from_object for e in ds])
    if normals and d._rescale_on and not d.normalize:
        nm = [e._normals for e in ds]          # (the rescale factors: one norm per matrix)
        nmats, nscales = _stacked([m for m, _ in nm]), np.array([k for _, k in nm], np.float64)
    elif normals:
        nmats, nscales = normal_matrices(mvs), np.zeros(len(ds))
    else:
        nmats, nscales = np.broadcast_to(_NO_NORMALS[0], (len(ds), 3, 3)).copy(), \
            np.zeros(len(ds))
    mvps = clip_from_object_f32_many(_stacked([e._clip_from_eye for e in ds]), mvs)
    return seg, mvps, mvs, nmats, nscales, _stacked([e.material for e in ds])


def _stacked(arrays):
    """np.stack of arrays of one shape, at a third of its cost (a batch has a segment per
    object)."""
    return np.concatenate(arrays).reshape((len(arrays),) + arrays[0].shape)


def clip_plane_distances(d, pos_obj):
    """(N, P) signed distances of the vertices to the P enabled user clip planes (2.12):
    p_eye . (eye_from_object @ pos_obj); None when no plane is enabled."""
    if d.clip_planes is None:
        return None
    pos_eye = np.asarray(pos_obj, np.float64) @ d.eye_from_object.T
    return pos_eye @ d.clip_planes.T


def light_reference(d, batch):
    """Light the batch with the NumPy equation (softgl.lighting.reference), replacing
    batch.front / .back: the path for per-vertex materials (glMaterial between glBegin and
    glEnd, batch.materials), and the reference the tests hold the vertex kernel to."""
    lm = d.lighting
    n = len(batch.pos_obj)
    pos_eye = apply(d.eye_from_object, batch.pos_obj)
    normal = apply(d.normal_matrix, np.broadcast_to(batch.normal, (n, 3)))
    if d.normalize:
        length = np.linalg.norm(normal, axis=1, keepdims=True)
        normal = normal / np.where(length > 0, length, 1.0)
    elif d.rescale:
        normal = normal * d.rescale
    start, changes = batch.materials if batch.materials else ((lm.front, lm.back), [])
    faces = [(start[0], C.GL_FRONT)] + ([(start[1], C.GL_BACK)] if lm.two_side else [])
    mats = []
    for material, bit in faces:
        m = reference.material_arrays(material, changes, n, bit)
        if len(batch.color) > 1 and d.color_material:
            m = reference.apply_color_material(m, np.broadcast_to(batch.color, (n, 4)), lm, bit)
        mats.append(m)
    front, back = reference.light_vertices(pos_eye, normal, mats[0],
                                           mats[1] if lm.two_side else None, d.packed_lights)
    single = lambda c: None if c is None else c.astype(np.float32).astype(np.float64)  # noqa: E731
    batch.front, batch.back = single(front), single(back)


def vertices(d, batch, per_fragment):
    """The vertex stage's output for assembly: positions, outcodes and the varyings of every
    vertex (softgl.primitive.primitives.Vertices), in the layout VARY:

    - colour (the lit or clamped front colour; back colours apart, for two-sided lighting),
      then the fog coordinate when fog is on;
    - per-fragment lighting (``per_fragment``): the clamped vertex colour, the eye position and
      the eye normal; the fog coordinate is then |z| of the eye position;
    - then GL_SEPARATE_SPECULAR_COLOR's secondary colour (3, per vertex lighting), then the
      texture coordinates of the packed units (4 each: softgl.vertex.texgen)."""
    n = len(batch.pos_clip)
    fog = batch.fog
    vl = np.full(VARY.SIZE, -1, np.int64)
    vl[VARY.COLOR] = 0
    if per_fragment:
        color = np.clip(batch.color.astype(np.float32), 0, 1).astype(np.float64)
        vary = np.hstack([np.broadcast_to(color, (n, 4)), batch.pos_eye, batch.normal_eye])
        vl[VARY.EYE], vl[VARY.NORMAL] = 4, 7
        if fog is not None:
            vl[VARY.FOG] = vl[VARY.EYE] + 2
        if d.fog_coord is not None:     # the fog coordinates, not the eye z
            vary, vl[VARY.FOG] = np.hstack([vary, fog[:, None]]), vary.shape[1]
        vary_back = None
    else:
        if fog is not None:
            vl[VARY.FOG] = 4
        vary, vary_back = batch.front, batch.back
        if fog is not None:
            vary = np.hstack([vary, fog[:, None]])
            vary_back = None if vary_back is None else np.hstack([vary_back, fog[:, None]])
    spec = getattr(batch, "spec", None)
    tex = texgen.texcoords(d, batch)
    if spec is not None or tex is not None:
        front, back = [vary], [vary_back]
        k = vary.shape[1]
        if spec is not None:
            vl[VARY.SPEC] = k
            front.append(spec[:, :3])
            back.append(spec[:, 3:6])
            k += 3
        if tex is not None:
            vl[VARY.TEX] = k
            front.append(tex)
            back.append(tex)
        vary = np.hstack(front)
        vary_back = None if vary_back is None else np.hstack(back)
    return Vertices(batch.pos_clip, batch.win, batch.fixed, batch.codes, batch.user, vary,
                    vary_back, vl)
