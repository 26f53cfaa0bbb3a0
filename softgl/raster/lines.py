"""The line driver: clipped segments to window coordinates, line stipple, then each segment
as llvmpipe's parallelogram (softgl.raster.setup) drawn by the triangle kernel."""
import numpy as np

from ..state.layout import FS
from ..vertex.stage import Vertices
from ..vertex.viewport import to_window
from . import _kernels, setup
from .triangles import _queue, buffers, run_kernel


def draw(ctx, d, prims):
    verts = prims.verts
    a, b = prims.index[:, 0], prims.index[:, 1]
    wa = to_window(verts.pos_clip[a], d.viewport, d.depth_range)
    wb = to_window(verts.pos_clip[b], d.viewport, d.depth_range)
    ca, cb = verts.vary[a], verts.vary[b]
    if d.line_stipple is not None:
        wa, wb, ca, cb = setup.stipple(wa, wb, ca, cb, prims.resets, *d.line_stipple)
        if len(wa) == 0:
            return
    win, fixed, vary, tris = setup.line_setup(wa, wb, ca, cb, d.line_width,
                                              buffers(ctx).height)
    fs = d.fs
    if fs[FS.STIPPLE]:                                 # polygon stipple is for polygons
        fs = fs.copy()
        fs[FS.STIPPLE] = 0
    quads = Vertices(None, win, fixed, None, None, vary, None, verts.vl)
    provoking = tris[:, 0].copy()
    if d.textures is None and not d.separate_specular and _queue(
            ctx, d, quads, tris, provoking, fs, False, False, False):
        return
    run_kernel(ctx.framebuffer, d, quads, tris, provoking, d.rect, fs, _kernels.COLOR, False,
               False, False, d.lighting_state(False), textures=_kernels.texture_args(d))
