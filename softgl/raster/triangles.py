"""The triangle driver: runs the fused setup + raster + fragment kernel
(softgl.raster._kernels.draw_triangles) over a draw's triangles, with a visibility pass first
where the fragment state allows it, for per-fragment lighting and for textured small triangles
(_passes: each pixel then shaded once).

Untextured triangles with interpolated or flat colours (and the lines drawn as triangles) are
queued on the context rather than rasterized at once, as llvmpipe bins a scene's triangles and
rasterizes them at a flush: a launch that differs from the queued ones only in its vertices and
triangles joins them, and the queue is run as one launch, in primitive order, when a launch
with other arguments comes or anything else touches the buffers (Context.framebuffer, glFinish,
glFlush).  The kernel sees each triangle as it would alone, so the pixels are the same.
A queue handed on while the program draws on is split into bands of rows (softgl.raster.bands:
a part per thread, or per fine band for a few large triangles, each part after the earlier
ones on its rows, taken by whichever band thread is free), so that every pixel keeps
primitive order (a launch of many tiny triangles, which costs more split, runs whole).
Textured and per-fragment lit draws are not queued but handed on the same way at once
(softgl.raster.bands.behind); contexts that record (softgl explain) draw at once.
"""
import numpy as np

from .._parallel import launch, parts_for, run_part, thread_count
from .bands import behind, fine_bands
from ..fragment._texture import TU_NEED_LOD
from ..state.layout import CULL_NONE, FS, VARY
from ..vertex.viewport import SUBPIXEL_BITS
from . import _kernels

# Rough serial costs (ns) that decide whether the kernel is worth splitting across threads
# (softgl._parallel.parts_for): per triangle, per pixel of the draw's bounding box.
TRIANGLE_NS, PIXEL_NS, PHONG_PIXEL_NS = 20, 60, 150
TEXTURED_PIXEL_NS = 130      # (a textured pixel of the one-pass kernels)
_NO_IDS = np.zeros((1, 1), np.int32)
_NO_TEXTURES = (0,) + _kernels.NO_TEXTURES


# The queue is run once it holds this many vertices; from this many triangles on, it is run
# on the band threads (softgl.raster.bands) while the program draws on.
QUEUE_VERTICES = 1 << 18
BACKGROUND_TRIANGLES = 4096


class Queue:
    """COLOR-mode launches of draw_triangles not run yet, all with the same arguments but the
    vertices (win, fixed, vary, vary_back) and the triangles (tris, provoking)."""

    __slots__ = ("key", "fb", "args", "parts", "n", "ntris")

    def __init__(self, key, fb, args):
        self.key, self.fb, self.args = key, fb, args
        self.parts = []
        self.n = self.ntris = 0

    def add(self, win, fixed, vary, vary_back, tris, provoking):
        self.parts.append((win, fixed, vary, vary_back, tris, provoking))
        self.n += len(win)
        self.ntris += len(tris)

    def run(self):
        """One launch for all the queued triangles, split across threads when it pays: the
        caller waits for it (glFinish, a pixel read), so the other cores would be idle."""
        kernel, args, ntris, area = self.launch_args()
        launch(kernel, args, split_parts(ntris * TRIANGLE_NS + area * PIXEL_NS)
               if worth_splitting(ntris, area) else 1)

    def launch_args(self):
        """(kernel, arguments, triangles, pixels of their draws' boxes) of the launch: the
        queued vertices and triangles joined (by the thread that hands the queue on, so that
        the band threads only run the kernel, which releases the GIL)."""
        parts = self.parts
        if len(parts) == 1:
            win, fixed, vary, vary_back, tris, provoking = parts[0]
            area = _area(pixel_box(fixed, self.args[0]))
        else:
            counts = [len(p[0]) for p in parts]
            starts = np.cumsum([0] + counts[:-1])
            win = np.concatenate([p[0] for p in parts])
            fixed = np.concatenate([p[1] for p in parts])
            vary = np.concatenate([p[2] for p in parts])
            vary_back = None if parts[0][3] is None else np.concatenate([p[3] for p in parts])
            tris = np.concatenate([p[4] + s for p, s in zip(parts, starts.tolist())])
            provoking = np.concatenate([p[5] + s for p, s in zip(parts, starts.tolist())])
            area = _boxes_area(fixed, starts, self.args[0])
        rect, cull, front_ccw, two_side, use_flat, factor, units, fs, fsf, lighting = self.args
        fb = self.fb
        vary = np.ascontiguousarray(vary)
        vary_back = vary if vary_back is None else np.ascontiguousarray(vary_back)
        return (_kernels.draw_triangles,
                (fb.color, fb.depth, fb.stencil, win, fixed, vary, vary_back, self.key[-1],
                 tris, provoking, rect, cull, front_ccw, two_side, use_flat, factor, units, fs,
                 fsf, _kernels.COLOR, _NO_IDS, _NO_PLANES, _NO_BACK, *lighting,
                 *_NO_TEXTURES, False),
                len(tris), area)


def split_parts(cost_ns):
    """How many parts the queue's last launch is split into when the program waits for it
    (Queue.run: glFinish, a pixel read), from its estimated serial time: one per
    SPLIT_PART_NS, at most the threads.  Lower than softgl._parallel.parts_for's threshold:
    the other cores would be idle meanwhile."""
    if cost_ns < 2 * SPLIT_PART_NS:
        return 1
    return int(max(1, min(thread_count(), cost_ns // SPLIT_PART_NS)))


SPLIT_PART_NS = 500_000
_NO_PLANES = np.empty((0, 2, 3))
_NO_BACK = np.zeros(0, np.bool_)


def _boxes_area(fixed, starts, rect):
    """The summed areas of the pixel boxes (pixel_box) of the vertex runs from ``starts``."""
    lo = np.minimum.reduceat(fixed, starts, axis=0) >> SUBPIXEL_BITS
    hi = (np.maximum.reduceat(fixed, starts, axis=0) >> SUBPIXEL_BITS) + 1
    w = np.minimum(hi[:, 0], rect[2]) - np.maximum(lo[:, 0], rect[0])
    h = np.minimum(hi[:, 1], rect[3]) - np.maximum(lo[:, 1], rect[1])
    return int((np.maximum(w, 0) * np.maximum(h, 0)).sum())


def buffers(ctx):
    """The buffers of ``ctx`` to set up for, without running its queue (a softgl.Context's, or
    the framebuffer of another target)."""
    return ctx.buffers if hasattr(ctx, "queued") else ctx.framebuffer


def _queue(ctx, d, verts, tris, provoking, fs, use_flat, two_side, polygon):
    """Queue a COLOR-mode launch of the untextured kernel on ``ctx`` (a softgl.Context); False
    when it cannot be (the caller runs it now)."""
    if getattr(ctx, "recorder", True) is not None:     # (explain's targets, recording contexts)
        return False
    factor, units = d.offset if polygon else (0.0, 0.0)
    cull = d.cull if polygon else CULL_NONE
    vl, vary = verts.vl, verts.vary
    key = (d.rect.tobytes(), cull, d.front_ccw, two_side, use_flat, factor, units,
           fs.tobytes(), d.fsf.tobytes(), vary.shape[1], vl.tobytes(), vl)
    q = ctx.queued
    if q is not None and (q.key[:-1] != key[:-1] or q.n + len(verts.win) > QUEUE_VERTICES):
        _hand_off(ctx, q)
        q = None
    if q is None:
        q = ctx.queued = Queue(key, ctx.buffers, (d.rect, cull, d.front_ccw, two_side, use_flat,
                                                  factor, units, fs, d.fsf,
                                                  d.lighting_state(False)))
    q.add(verts.win, verts.fixed, vary, verts.vary_back if two_side else None, tris, provoking)
    if q.ntris >= BACKGROUND_TRIANGLES:
        _hand_off(ctx, q)
    return True


def _hand_off(ctx, q):
    """Run the queue ``q`` of ``ctx`` on the band threads while this thread goes on (behind):
    split into bands of rows when that pays (worth_splitting)."""
    ctx.queued = None
    kernel, args, ntris, area = q.launch_args()
    behind(ctx, kernel, args, handed_parts(worth_splitting(ntris, area), ntris, area))


def worth_splitting(ntris, area):
    """Bands of rows pay for a launch of ``ntris`` triangles whose boxes hold ``area`` pixels
    when its pixels are most of its work: every band walks every triangle to its bounding box
    (about BAND_TRIANGLE_NS each; a million tiny triangles cost more split than whole)."""
    pixels = area * PIXEL_NS
    return pixels >= SPLIT_MIN_NS and pixels >= 4 * ntris * BAND_TRIANGLE_NS


BAND_TRIANGLE_NS, SPLIT_MIN_NS = 10, 500_000


def handed_parts(split, ntris, area):
    """How many parts a launch handed to the band threads runs in (bands.behind): 1 unless
    ``split``; a part per fine band when its pixels outweigh its triangles' walk by every fine
    band FINE_WALKS times over (a few large triangles: the parts then spread over the threads
    as they are free) and each part has FINE_PART_NS of them, else a part per thread."""
    if not split:
        return 1
    fine = fine_bands()
    pixels = area * PIXEL_NS
    if pixels >= FINE_WALKS * ntris * BAND_TRIANGLE_NS * fine and pixels >= FINE_PART_NS * fine:
        return fine
    return thread_count()


# A part costs about 50 us of the two threads' Python (handed on, taken, waited for) besides
# its pixels: a launch of a few large triangles in a small window (a GLUT program's gear,
# a box of some 20,000 pixels) ran in 8 parts for 0.1 ms of pixels, and gears drew 2.4 ms
# a frame where it drew 3.3 (headless, 300x300); the benchmark loads' launches split as before.
FINE_WALKS, FINE_PART_NS = 32, 250_000


def run_kernel(fb, d, verts, tris, provoking, rect, fs, mode, use_flat, two_side, polygon,
               lighting, ids=_NO_IDS, store=0, textures=None):
    """One launch of draw_triangles; returns the stored (planes, back) when ``store``.
    ``polygon``: culling and polygon offset apply (not to the triangles lines are drawn as);
    ``textures``: the draw's (ntex, tu, tf, texels) (raster._kernels.texture_args), or None
    for none."""
    kernel, args, parts, planes, back = triangle_launch(
        fb, d, verts, tris, provoking, rect, fs, mode, use_flat, two_side, polygon, lighting,
        ids, store, textures)
    launch(kernel, args, parts)
    return planes, back


def triangle_launch(fb, d, verts, tris, provoking, rect, fs, mode, use_flat, two_side, polygon,
                    lighting, ids=_NO_IDS, store=0, textures=None):
    """run_kernel's launch, not run: (kernel, arguments, parts worth splitting it into, planes,
    back)."""
    factor, units = d.offset if polygon else (0.0, 0.0)
    cull = d.cull if polygon else CULL_NONE
    vary = np.ascontiguousarray(verts.vary)
    vary_back = vary if verts.vary_back is None else np.ascontiguousarray(verts.vary_back)
    planes = np.empty((store, 2 + vary.shape[1], 3))
    back = np.zeros(store, np.bool_)
    kernel = _kernels.triangle_kernel(d, textures, mode, verts.vl, fs)
    args = (fb.color, fb.depth, fb.stencil, verts.win, verts.fixed, vary, vary_back, verts.vl,
            tris, provoking, rect, cull, d.front_ccw, two_side, use_flat, factor, units, fs,
            d.fsf, mode, ids, planes, back, *lighting, *(textures or _NO_TEXTURES),
            bool(d.separate_specular))
    parts = parts_for(len(tris) * TRIANGLE_NS + _area(verts_box(verts, rect)) *
                      (PHONG_PIXEL_NS if mode == _kernels.PHONG else
                       TEXTURED_PIXEL_NS if textures is not None and textures[0] > 0 else
                       PIXEL_NS))
    return kernel, args, parts, planes, back


def _hands_off(ctx):
    """May the textured or per-fragment lit draws of ``ctx`` be handed to the band threads
    (behind) rather than run now?  A softgl.Context's, with no batch pending (explain's
    targets and recording contexts draw at once).  (A texture's texels are only ever
    replaced, never written in place, but by glTexSubImage, which first waits:
    Context.finish_drawing.)"""
    if getattr(ctx, "recorder", True) is not None or ctx.pending is not None:
        return False
    if ctx.queued is not None:                 # (in order: the queue first)
        _hand_off(ctx, ctx.queued)
    return True


def _hand_launch(ctx, kernel, args, parts, prims, rect):
    """Hand a draw's launch to the band threads (behind), in the parts handed_parts gives it:
    split when ``parts`` (parts_for's, in triangle_launch) is more than one."""
    behind(ctx, kernel, args, handed_parts(parts > 1, len(prims.index),
                                           _area(verts_box(prims.verts, rect))))


def draw(ctx, d, prims, lighting=None):
    """Filled triangles: colours interpolated (or flat), or - given the draw's packed
    ``lighting`` state - lit per fragment (GL_PHONG_WIN)."""
    verts = prims.verts
    if lighting is None:
        two_side = verts.vary_back is not None
        if d.textures is None and not d.separate_specular and _queue(
                ctx, d, verts, prims.index, prims.provoking, d.fs, d.flat, two_side,
                prims.polygon):
            return
        textures = _kernels.texture_args(d)
        if _texels_after(d, verts, prims):
            (_passes_behind if _hands_off(ctx) else _two_pass)(
                ctx, d, prims, d.lighting_state(False), _kernels.shade_visible_texels,
                (verts.vl, *textures), PIXEL_NS)
            return
        if _hands_off(ctx):
            kernel, args, parts, _, _ = triangle_launch(
                ctx.buffers, d, verts, prims.index, prims.provoking, d.rect, d.fs,
                _kernels.COLOR, d.flat, two_side, prims.polygon, d.lighting_state(False),
                textures=textures)
            _hand_launch(ctx, kernel, args, parts, prims, d.rect)
            return
        run_kernel(ctx.framebuffer, d, verts, prims.index, prims.provoking, d.rect, d.fs,
                   _kernels.COLOR, d.flat, two_side, prims.polygon, d.lighting_state(False),
                   textures=textures)
        return
    textures = _kernels.texture_args(d)
    if not d.two_pass:
        if _hands_off(ctx):
            kernel, args, parts, _, _ = triangle_launch(
                ctx.buffers, d, verts, prims.index, prims.provoking, d.rect, d.fs,
                _kernels.PHONG, False, d.two_side, prims.polygon, lighting, textures=textures)
            _hand_launch(ctx, kernel, args, parts, prims, d.rect)
            return
        run_kernel(ctx.framebuffer, d, verts, prims.index, prims.provoking, d.rect, d.fs,
                   _kernels.PHONG, False, d.two_side, prims.polygon, lighting,
                   textures=textures)
        return
    kernel = _kernels.shade_visible_textured if _kernels.textures_or_sum(d, textures) else \
        _kernels.shade_visible
    (_passes_behind if _hands_off(ctx) else _two_pass)(
        ctx, d, prims, lighting, kernel,
        (verts.vl, *lighting, d.fs, *textures, bool(d.separate_specular)), PHONG_PIXEL_NS)


# A textured draw whose triangles' boxes hold at most this many pixels each on average is
# drawn in two passes (_texels_after): a span of a small triangle costs its texels' stages
# more than their pixels (about 35 ns a pixel, against 8 for the pixels of a row).
TEXELS_AFTER_BOX = 256
_LESS, _LEQUAL = 1, 3            # (fs[FS.DEPTH_FUNC]: GL_NEVER + i)


def _texels_after(d, verts, prims):
    """Is the textured COLOR-mode draw ``d`` better drawn as a visibility pass, then its
    winning fragments textured (shade_visible_texels): small triangles, one unit of
    fragment._texture_spans' case that needs no level of detail, and fragments that are only
    written once they pass a depth test keeping the nearest (the pixels are then the same)?"""
    t = d.textures
    fs = d.fs
    if t is None or d.separate_specular or d.flat or verts.vary_back is not None or \
            not fs[FS.PLAIN] or fs[FS.DEPTH_FUNC] not in (_LESS, _LEQUAL) or fs[FS.FOG] or \
            fs[FS.STIPPLE] or verts.vl[VARY.SPEC] >= 0:
        return False
    ntris = len(prims.index)
    if ntris == 0 or t.n != 1 or t.tu[0, TU_NEED_LOD] != 0 or not t.staged():
        return False
    return _area(verts_box(verts, d.rect)) <= TEXELS_AFTER_BOX * ntris


def _passes(fb, d, prims, box, lighting, kernel, args):
    """A visibility pass first resolves depth, so that only the fragment that survives is
    shaded, by ``kernel`` (shade_visible, its textured variant or shade_visible_texels, given
    (color, ids, box, planes[, back]) + ``args``) over the pixels of ``box``: (the visibility
    launch's kernel, arguments and parts, the shading pass's arguments).  The triangle-id
    buffer is -1 wherever no pass is using it (the shading kernels leave it so)."""
    verts = prims.verts
    ids = fb.triangle_ids()
    texels = kernel is _kernels.shade_visible_texels
    vis, vis_args, parts, planes, back = triangle_launch(
        fb, d, verts, prims.index, prims.provoking, box, d.fs, _kernels.VISIBILITY, False,
        False if texels else d.two_side, prims.polygon, lighting, ids, len(prims.index))
    return vis, vis_args, parts, (fb.color, ids, box, planes) + (args if texels else
                                                                  (back,) + args)


def _passes_behind(ctx, d, prims, lighting, kernel, args, pixel_ns):
    """_passes handed to the band threads (behind): both passes of a part one after the other
    on the thread that took it (part p's shading reads the ids of part p's rows alone, and the
    planes of the triangles that won them, which part p's visibility pass stored)."""
    box = verts_box(prims.verts, d.rect)
    area = _area(box)
    if area == 0:
        return
    vis, vis_args, _, shade = _passes(ctx.buffers, d, prims, box, lighting, kernel, args)
    ntris = len(prims.index)
    behind(ctx, vis, vis_args, handed_parts(worth_splitting(ntris, area), ntris, area),
           _Passes(kernel, shade))


class _Passes:
    """What runs a part of a handed-off _passes_behind (as softgl._parallel.run_part runs a
    part): the visibility pass, then the shading pass ``kernel`` (``shade``: its arguments but
    the band), for the same rows."""

    __slots__ = ("kernel", "shade")

    def __init__(self, kernel, shade):
        self.kernel, self.shade = kernel, shade

    def __call__(self, kernel, args, part, parts):
        run_part(kernel, args, part, parts)
        run_part(self.kernel, self.shade, part, parts)


def _two_pass(ctx, d, prims, lighting, kernel, args, pixel_ns):
    """_passes run now, on this thread (and split across threads where it pays), for the
    contexts that may not hand work on (_hands_off); the shading pass's serial cost is about
    ``pixel_ns`` a pixel of the box."""
    box = verts_box(prims.verts, d.rect)
    if _area(box) == 0:
        return
    fb = ctx.framebuffer
    fb.triangle_ids()[box[1]:box[3], box[0]:box[2]] = -1   # (as the shading passes leave it)
    vis, vis_args, parts, shade = _passes(fb, d, prims, box, lighting, kernel, args)
    launch(vis, vis_args, parts)
    launch(kernel, shade, parts_for((box[2] - box[0]) * (box[3] - box[1]) * pixel_ns))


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


def verts_box(verts, rect):
    """pixel_box of the vertices ``verts`` (softgl.vertex.stage.Vertices) in the clip rectangle
    ``rect``, computed once per draw (the driver asks for it several times)."""
    cached = getattr(verts, "box", None)
    if cached is not None and cached[0] is rect:
        return cached[1]
    box = pixel_box(verts.fixed, rect)
    verts.box = (rect, box)
    return box


def _area(box):
    return max(int(box[2] - box[0]), 0) * max(int(box[3] - box[1]), 0)
