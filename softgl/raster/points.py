"""The point driver: aliased square points (3.4) of the draw's point size, each carrying its
vertex's varyings, through the point kernel."""
import numpy as np

from .._jit import announce_compile
from . import _kernels


def draw(ctx, d, prims):
    fb, verts = ctx.framebuffer, prims.verts
    idx = prims.index
    xyz = np.ascontiguousarray(verts.win[idx, :3])
    vary = np.ascontiguousarray(np.broadcast_to(verts.vary, (len(verts.win), verts.vary.shape[1]))[idx],
                                np.float64)
    textures = _kernels.texture_args(d)
    kernel = _kernels.draw_points_textured if _kernels.textures_or_sum(d, textures) else \
        _kernels.draw_points
    announce_compile(kernel)
    kernel(fb.color, fb.depth, fb.stencil, xyz, vary, verts.vl, d.point_size, d.rect, d.fs,
           d.fsf, *textures)
