"""The triangle driver: runs the fused setup + raster + fragment kernel
(softgl.raster._kernels.draw_triangles) over a draw's triangles, with the per-fragment
lighting path's visibility pass where the fragment state allows it."""
import numpy as np

from .._parallel import launch, parts_for
from ..state.layout import CULL_NONE
from ..vertex.viewport import SUBPIXEL_BITS
from . import _kernels

# Rough serial costs (ns) that decide whether the kernel is worth splitting across threads
# (softgl._parallel.parts_for): per triangle, per pixel of the draw's bounding box.
TRIANGLE_NS, PIXEL_NS, PHONG_PIXEL_NS = 20, 60, 150
_NO_IDS = np.zeros((1, 1), np.int32)
_NO_TEXTURES = (0,) + _kernels.NO_TEXTURES


def run_kernel(fb, d, verts, tris, provoking, rect, fs, mode, use_flat, two_side, polygon,
               lighting, ids=_NO_IDS, store=0, textures=None):
    """One launch of draw_triangles; returns the stored (planes, back) when ``store``.
    ``polygon``: culling and polygon offset apply (not to the triangles lines are drawn as);
    ``textures``: the draw's (ntex, tu, tf, texels) (raster._kernels.texture_args), or None
    for none."""
    factor, units = d.offset if polygon else (0.0, 0.0)
    cull = d.cull if polygon else CULL_NONE
    vary = np.ascontiguousarray(verts.vary)
    vary_back = vary if verts.vary_back is None else np.ascontiguousarray(verts.vary_back)
    planes = np.empty((store, 2 + vary.shape[1], 3))
    back = np.zeros(store, np.bool_)
    kernel = _kernels.draw_triangles_textured if _kernels.textures_or_sum(d, textures) else \
        _kernels.draw_triangles
    launch(kernel,
           (fb.color, fb.depth, fb.stencil, verts.win, verts.fixed, vary, vary_back, verts.vl,
            tris, provoking, rect, cull, d.front_ccw, two_side, use_flat, factor, units, fs,
            d.fsf, mode, ids, planes, back, *lighting,
            *(textures or _NO_TEXTURES), bool(d.separate_specular)),
           parts_for(len(tris) * TRIANGLE_NS + _area(pixel_box(verts.fixed, rect)) *
                     (PHONG_PIXEL_NS if mode == _kernels.PHONG else PIXEL_NS)))
    return planes, back


def draw(ctx, d, prims, lighting=None):
    """Filled triangles: colours interpolated (or flat), or - given the draw's packed
    ``lighting`` state - lit per fragment (GL_PHONG_WIN)."""
    fb, verts = ctx.framebuffer, prims.verts
    textures = _kernels.texture_args(d)
    if lighting is None:
        run_kernel(fb, d, verts, prims.index, prims.provoking, d.rect, d.fs, _kernels.COLOR,
                   d.flat, verts.vary_back is not None, prims.polygon, d.lighting_state(False),
                   textures=textures)
        return
    if not d.two_pass:
        run_kernel(fb, d, verts, prims.index, prims.provoking, d.rect, d.fs, _kernels.PHONG,
                   False, d.two_side, prims.polygon, lighting, textures=textures)
        return
    # A visibility pass first resolves depth, so that only the fragment that survives is
    # shaded.  The shading pass only needs the pixels the draw can cover.
    box = pixel_box(verts.fixed, d.rect)
    if _area(box) == 0:
        return
    ids = fb.triangle_ids()
    ids[box[1]:box[3], box[0]:box[2]] = -1
    planes, back = run_kernel(fb, d, verts, prims.index, prims.provoking, box, d.fs,
                              _kernels.VISIBILITY, False, d.two_side, prims.polygon, lighting,
                              ids, len(prims.index))
    kernel = _kernels.shade_visible_textured if _kernels.textures_or_sum(d, textures) else \
        _kernels.shade_visible
    launch(kernel,
           (fb.color, ids, box, planes, back, verts.vl, *lighting, d.fs, *textures,
            bool(d.separate_specular)),
           parts_for((box[2] - box[0]) * (box[3] - box[1]) * PHONG_PIXEL_NS))


def pixel_box(fixed, rect):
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
