"""The fixed-function pipeline, written once, in order.

``draw`` takes one batch - the vertices of a glBegin/glEnd pair or of a glDraw* call, as
structure-of-arrays in object space - and sends it through the stages:

    derive      the per-draw contract: every value the GL state decides   state/derived.py
    vertex      transform, outcodes, window + snap, lighting              vertex/stage.py
    assemble    primitives of the mode; element indices resolved;         primitive/assembly.py
                glPolygonMode's edges and points
    clip        homogeneous clipping of what crosses near/far/w/guard     primitive/clip.py
    rasterize   triangles, lines, points: coverage -> fragment colour     raster/triangles.py,
                -> fragment operations -> framebuffer                     lines.py, points.py

Two fusions make it fast, and each is one kernel: the vertex kernel (vertex/_kernels.py) does
2.11 transform + 2.14.8 outcodes + 2.11.1 viewport and snapping + 2.14.1 lighting per vertex;
the triangle kernel (raster/_kernels.py) does setup + rasterization + the fragment stage
(fragment/_kernels.py: colour, then the fragment operations) per triangle.  Pixel rectangles
(glDrawPixels, glCopyPixels, glBitmap) enter at the fragment stage (raster/pixel_rects.py).
"""
from itertools import accumulate

import numpy as np

from .primitive import assembly, clip, feedback
from .primitive.primitives import LINES, POINTS
from .raster import lines, points, triangles
from .state.derived import CHANGED_ANY, CHANGED_NOTHING, derive
from .vertex import stage as vertex


class Batch:
    """One draw's vertices as structure-of-arrays; the vertex stage adds fields as it goes."""

    def __init__(self, mode, pos_obj, color, normal, materials=None, elements=None,
                 texcoord=None, fogcoord=None, prims=None):
        self.mode = mode
        # several immediate-mode primitives drawn as one batch (Pending): ((mode, start,
        # count), ...) over the rows, all points, all lines or all triangles; None: one
        # primitive of ``mode`` over every row (or the elements)
        self.prims = prims
        # glDrawElements: the primitives' vertices, as indices into these arrays (else 0..N-1)
        self.elements = elements
        self.pos_obj = pos_obj          # (N, 4) object space
        self.color = color              # (N, 4) current / array colour, or (1, 4) for all
        self.normal = normal            # (N, 3) object-space normals, or (1, 3) for all
        # glMaterial calls between glBegin and glEnd: ((front, back) at glBegin, changes)
        self.materials = materials
        # texture coordinates per GL unit: None (every unit takes its current coordinates) or
        # a sequence indexed by unit of (N, 4) / (1, 4) arrays, or None for the current ones
        self.texcoord = texcoord
        self.fogcoord = fogcoord        # (N,) glFogCoord values, or None for the current one
        # primitives batched across matrix and glMaterial changes (Pending): (seg (S + 1,)
        # int64, (Draw, ...) S): rows seg[s] .. seg[s + 1] - 1 take the matrices and material
        # of the s-th derived state (the rest of the state is the same); None: one for all
        self.segments = None
        # the batches Pending joined, as ((first row, rows, their prims from row 0), ...):
        # the assembly keeps each one's triangles (a GLU shape's repeat), or None
        self.groups = None
        # set by the vertex stage (softgl.vertex.stage.run)
        self.pos_clip = None            # (N, 4) clip space
        self.win = None                 # (N, 4) window x, y, z, 1/w
        self.fixed = None               # (N, 2) window x, y on the sub-pixel grid
        self.codes = None               # (N,) outcodes, user clip planes' bits included
        self.pos_eye = None             # (N, 3) eye space, for per-fragment lighting
        self.normal_eye = None          # (N, 3)
        self.user = None                # (N, P) signed distances to the enabled clip planes
        self.fog = None                 # (N,) fog coordinates, when fog is on
        self.front = None               # (N, 4) lit (or clamped) colours
        self.back = None                # (N, 4) back colours of two-sided lighting, or None
        self.spec = None                # (N, 6) secondary colours (front, back) of
                                        # GL_SEPARATE_SPECULAR_COLOR, or None


_RASTERIZE = {LINES: lines.draw, POINTS: points.draw}


def draw(ctx, batch, d=None):
    """Draw ``batch`` with the derived state ``d`` (default: the context's current state)."""
    # Hostile input (NaN, inf, w = 0) is handled stage by stage; NumPy need not warn about it.
    with np.errstate(all="ignore"):
        if len(batch.pos_obj) == 0:
            return
        if d is None:
            d = derive(ctx)
        if ctx.recorder is not None:        # softgl explain: Context(record=True)
            ctx.recorder.draw(d, batch)
        record = feedback.recorder(ctx)     # GL_SELECT / GL_FEEDBACK: recorded, not drawn
        if d.empty and record is None:
            return
        # glMaterial between glBegin and glEnd gives per-vertex materials: the NumPy equation
        # lights those; everything else is lit in the vertex kernel, or per fragment.
        per_fragment = d.phong and batch.mode in assembly.TRIANGLE_MODES
        per_vertex_materials = d.lit and not per_fragment and bool(batch.materials)
        vertex.run(d, batch, d.lit and not per_fragment and not per_vertex_materials, per_fragment)
        if per_vertex_materials:
            vertex.light_reference(d, batch)
        verts = vertex.vertices(d, batch, per_fragment)
        lighting = d.lighting_state(len(batch.color) > 1, batch.materials[0] if
                                    batch.materials else None) if per_fragment else None
        for prims in assembly.assemble(d, batch, verts, record is not None):
            if record is not None:          # clipped there as Mesa's draw module clips
                feedback.record(ctx, d, prims)
                continue
            prims = clip.clip(d, prims)
            if prims is None:
                continue
            if prims.kind in _RASTERIZE:
                _RASTERIZE[prims.kind](ctx, d, prims)
            else:
                triangles.draw(ctx, d, prims, lighting)


def vertex_only(ctx, batch):
    """The vertex stage alone, lit as the state says (the raster position, 2.13): sets the
    batch's clip and window positions, outcodes, eye position and colours."""
    with np.errstate(all="ignore"):
        d = derive(ctx)
        vertex.run(d, batch, d.lit, True)


# --- batching immediate-mode primitives (Mesa's vbo module) -----------------------------------

# A batch is drawn once it holds this many vertices (the per-vertex arrays stay bounded); one
# of several segments (primitives of different matrices or materials) once it holds
# SEGMENTED_VERTICES, so that the raster queue's band threads get its triangles while
# the program draws on (softgl.raster.triangles).
BATCH_VERTICES = 1 << 16
SEGMENTED_VERTICES = 8192


def submit_immediate(ctx, batch):
    """glEnd's draw (and a GLU quadric's): the primitive joins the batch pending on the context
    when it can be drawn with it, else the pending batch is drawn and this one starts a new one
    - or is drawn at once when it cannot be batched.  The state a batch is drawn with is derived
    at its first glEnd; every other call that can change state or read pixels draws the batch
    first (softgl.api._entry, Context.framebuffer, flush_pending)."""
    pending = ctx.pending
    d = None
    if pending is not None:
        if ctx.changed == CHANGED_NOTHING:
            if pending.add(batch):
                return
        elif not ctx.changed & CHANGED_ANY and pending.takes(batch):
            # only the matrices or the materials changed (the calls that change them leave
            # the batch pending: softgl.api._entry): the primitive joins with its own
            d = derive(ctx)
            if pending.add(batch, d):
                if pending.n >= SEGMENTED_VERTICES:
                    ctx.flush_pending()      # (its triangles rasterize while the program goes on)
                return
    ctx.flush_pending()
    if ctx.recorder is not None or feedback.recorder(ctx) is not None or batch.materials \
            or batch.elements is not None:
        draw(ctx, batch, d)                  # recorded per draw, or lit per vertex in NumPy
        return
    if d is None:
        d = derive(ctx)
    if d.empty:
        return
    if d.phong and batch.mode in assembly.TRIANGLE_MODES:
        draw(ctx, batch, d)                  # the per-fragment path's passes are per draw
        return
    ctx.pending = Pending(d, batch)


_KIND = {**{m: POINTS for m in assembly.POINT_MODES}, **{m: LINES for m in assembly.LINE_MODES},
         **{m: "triangles" for m in assembly.TRIANGLE_MODES}}


class Pending:
    """Immediate-mode primitives that share all state, not drawn yet: the derived state ``d``
    of the first and the batches of each, joined into one multi-primitive batch when drawn.

    A primitive joins when it is of the same kind (points, lines or triangles), carries no
    glMaterial of its own, has per-vertex texture coordinates for the same units, and its
    colour can go with the others': one constant colour for all, or per-vertex colours (a
    constant one repeated) when GL_COLOR_MATERIAL is off or every primitive's colours vary.
    Primitives with per-vertex fog coordinates (glFogCoord inside glBegin/glEnd) stay alone.

    Across changes of the matrices and the materials (the state Draw.joins allows to differ):
    a primitive joins with the state derived for it, a segment of its own from the first
    primitive drawn with that state on (Batch.segments: the vertex stage takes each segment's
    matrices and material; the stages after it read none of them)."""

    __slots__ = ("d", "kind", "batches", "n", "color", "varying", "units", "last", "segments")

    def __init__(self, d, batch):
        self.d = self.last = d
        self.segments = None                 # [(first batch, Draw), ...] once a second one
        self.kind = _KIND[batch.mode]
        self.batches = [batch]
        self.n = len(batch.pos_obj)
        self.varying = len(batch.color) > 1
        self.color = None if self.varying else tuple(batch.color[0].tolist())
        self.units = _units(batch.texcoord)

    def takes(self, batch):
        """``batch`` may join, with derived state of its own (the caller derives it)."""
        return _KIND[batch.mode] == self.kind and not batch.materials and \
            batch.elements is None and self.d.joinable

    def add(self, batch, d=None):
        """Join ``batch`` when it can be drawn with the others (with the derived state ``d``,
        when given: the matrices or the materials changed); False when not."""
        n = len(batch.pos_obj)
        if _KIND[batch.mode] != self.kind or batch.materials or batch.elements is not None or \
                self.n + n > BATCH_VERTICES or _units(batch.texcoord) != self.units or \
                batch.fogcoord is not None or self.batches[0].fogcoord is not None:
            return False
        new_segment = d is not None and d is not self.last
        if new_segment and not self.d.joins(d):
            return False
        varying = len(batch.color) > 1
        if varying or self.varying:
            if self.d.color_material and not (varying and self.varying):
                return False
            self.color = None
        elif self.color is not None and tuple(batch.color[0].tolist()) != self.color:
            if self.d.color_material:
                return False
            self.color = None
        self.varying = self.varying or varying
        if new_segment:
            if self.segments is None:
                self.segments = [(0, self.d)]
            self.segments.append((len(self.batches), d))
            self.last = d
        self.batches.append(batch)
        self.n += n
        return True

    def draw(self, ctx):
        batches = self.batches
        if len(batches) == 1:
            draw(ctx, batches[0], self.d)
            return
        counts = [len(b.pos_obj) for b in batches]
        starts = list(accumulate(counts, initial=0))     # (each batch's first row, then the end)
        prims, groups, whole = [], [], True
        for b, start, count in zip(batches, starts, counts):
            bp = b.prims
            if bp is None:
                prims.append((b.mode, start, count))
                groups.append((start, count, ((b.mode, 0, count),)))
            else:
                prims.extend([(m, start + s, c) for m, s, c in bp])
                groups.append((start, count, bp))
                whole = whole and all([c for _, _, c in bp])
        if self.color is not None:
            color = batches[0].color
        else:
            color = np.concatenate([_rows(b.color, n) for b, n in zip(batches, counts)])
        texcoord = None
        if self.units is not None:
            texcoord = [None if not on else np.concatenate([b.texcoord[u] for b in batches])
                        for u, on in enumerate(self.units)]
        batch = Batch(batches[0].mode, np.concatenate([b.pos_obj for b in batches]), color,
                      np.concatenate([_rows(b.normal, n) for b, n in zip(batches, counts)]),
                      texcoord=texcoord,
                      prims=tuple(prims))
        batch.groups = tuple(groups) if whole else None
        if self.segments is not None:
            batch.segments = (np.array([starts[i] for i, _ in self.segments] + [starts[-1]],
                                       np.int64), tuple([e for _, e in self.segments]))
        draw(ctx, batch, self.d)


def _rows(a, n):
    """``a`` (one row for all, or n rows) as n rows (a view)."""
    return a if len(a) == n else np.broadcast_to(a, (n, a.shape[1]))


def _units(texcoord):
    """Which texture units a batch carries per-vertex coordinates for (None: none)."""
    return None if texcoord is None else tuple(t is not None for t in texcoord)
