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
import numpy as np

from .primitive import assembly, clip, feedback
from .primitive.primitives import LINES, POINTS
from .raster import lines, points, triangles
from .state.derived import derive
from .vertex import stage as vertex


class Batch:
    """One draw's vertices as structure-of-arrays; the vertex stage adds fields as it goes."""

    def __init__(self, mode, pos_obj, color, normal, materials=None, elements=None,
                 texcoord=None, fogcoord=None):
        self.mode = mode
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


def draw(ctx, batch):
    # Hostile input (NaN, inf, w = 0) is handled stage by stage; NumPy need not warn about it.
    with np.errstate(all="ignore"):
        if len(batch.pos_obj) == 0:
            return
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
