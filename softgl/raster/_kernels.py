"""The rasterizers in Numba: triangles (lines are drawn as triangles), points and the fragments
of pixel rectangles - the second fusion of the pipeline, raster + fragment: each kernel walks
its primitives in order, and every covered pixel goes through the fragment stage
(softgl.fragment._kernels: fragment colour, then the fragment operations).

Every pixel range is clamped to the clip rectangle (framebuffer ∩ viewport ∩ scissor) and
then to the buffers' own shape, so no kernel can address a pixel outside the buffers whatever
the input was.
"""
import numpy as np

from .._jit import helper, kernel, noalias_kernel
from ..framebuffer import DEPTH_MAX
from ..fragment import _spans
from ..fragment._kernels import (SPEC_LIT, SPEC_NONE, SPEC_PLANE, _at3, compare, fragment,
                                 fragment_color, lit_call, lit_triangle, texture_call, unorm8,
                                 write_plain)
from ..lighting._equation import unit_normal
from ..lighting import _spans as _lit_spans
from ..fragment._texture import (TF_SIZE, TU_BASE, TU_ENV, TU_NEED_LOD, TU_SIZE, span_buffer,
                                 texture_pixel, texture_span)
from ..fragment._texture_spans import (LK_SIZE, LT_SIZE, LV_ROWS, coords, covered, environment,
                                       level0_texels, span_unit_ok, texel_at,
                                       texel_environment, texture_colors, texture_texels)
from ..state.texture import MAX_TEXTURE_UNITS
from ..state.layout import FS, VARY
from ..vertex.viewport import SUBPIXEL, SUBPIXEL_BITS


@helper
def _z24(z):
    if not (z > 0.0):                # also catches NaN
        return np.int64(0)
    if z >= 1.0:
        return np.int64(DEPTH_MAX)
    return np.int64(z * DEPTH_MAX + 0.5)


# The texture arguments of a draw that textures nothing (ntex = 0): tu, tf, texels.
NO_TEXTURES = (np.zeros((1, TU_SIZE), np.int64), np.zeros((1, TF_SIZE), np.float32),
               (np.zeros(1, np.uint32),) * MAX_TEXTURE_UNITS)


def texture_args(d):
    """(ntex, tu, tf, texels) of the draw ``d`` for the raster kernels."""
    t = d.textures
    if t is None:
        return (0,) + NO_TEXTURES
    return (t.n, t.tu, t.tf, t.texels)


def textures_or_sum(d, textures):
    """Does the draw need the kernels' textured variant: texture units to sample (``textures``
    as texture_args gives them), or GL_SEPARATE_SPECULAR_COLOR's colour sum?"""
    return (textures is not None and textures[0] > 0) or \
        bool(d.separate_specular)


def triangle_kernel(d, textures, mode, vl, fs):
    """The variant of draw_triangles for a draw (``textures`` as texture_args gives them, the
    draw's varying layout ``vl`` and fragment state ``fs``): untextured, staged (COLOR mode,
    the one unit a case of fragment._texture_spans, no colour sum, no fog) or textured."""
    if not textures_or_sum(d, textures):
        return draw_triangles
    if mode == COLOR and d.textures is not None and d.textures.staged() and \
            fs[FS.FOG] == 0 and vl[VARY.SPEC] < 0:
        return draw_triangles_staged
    return draw_triangles_textured


# What draw_triangles does with a covered pixel.
COLOR, PHONG, VISIBILITY = 0, 1, 2


# Rows are dealt to threads in interleaved bands of BAND_ROWS: every part walks every triangle
# of its launch to its box, and sets up those that cross into its rows, so that a small triangle
# crossing a band boundary is set up twice; bands of 32 rows rather than 16 (frames against 16,
# alternating processes: many-draws 0.83-0.88, shadows-720p 0.91-0.94, textured-720p 0.88-0.92;
# 64 rows were 1.01-1.09 of 32: too coarse for the fine bands of a frame's large triangles).
BAND_BITS = 5
BAND_ROWS = 1 << BAND_BITS
NARROW_SPAN = 8             # spans this wide or less are found by stepping, not dividing
PIXEL_SPAN = 8              # spans this wide or less are shaded pixel by pixel
SPAN_CHUNK = 256            # (draw_triangles_staged: a longer span's stages by chunks this wide)


@helper
def _span_start(E, s, b, x0, x1):
    """First px >= x0 with E + s * (px - x0) >= b (x1 when none)."""
    if s > 0:
        if E >= b:
            return x0
        return min(x0 - ((E - b) // s), x1)      # ceil((b - E) / s)
    return x0 if E >= b else x1


@helper
def _span_end(E, s, b, x0, x1):
    """One past the last px < x1 with E + s * (px - x0) >= b (x0 when none)."""
    if s < 0:
        if E < b:
            return x0
        return min(x0 + (E - b) // (-s) + 1, x1)
    if s > 0:
        return x1                                 # rising: no upper bound in the row
    return x1 if E >= b else x0


@helper
def _owns(dx, dy):
    """The tie rule: does an edge of a counter-clockwise triangle (window y up) own the pixel
    centres exactly on it?  llvmpipe draws GL window-system buffers y-flipped with the top-left
    rule, which in GL's y-up window coordinates owns left edges and bottom edges."""
    return dy < 0 or (dy == 0 and dx > 0)


@helper
def _textures_fit(vl, ncol, ntex, tu, tf, texels):
    """Do the texture-coordinate and secondary-colour columns lie inside the attribute arrays,
    and the ``ntex`` packed units inside their tables?"""
    if ntex < 0 or ntex > tu.shape[0] or ntex > tf.shape[0] or ntex > len(texels):
        return False
    if ntex > 0 and not (0 <= vl[VARY.TEX] and vl[VARY.TEX] + 4 * ntex <= ncol):
        return False
    return vl[VARY.SPEC] < 0 or vl[VARY.SPEC] + 3 <= ncol


@helper
def _buffers_fit(color, depth, stencil):
    """Are the colour (H, W, 4), depth and stencil (H, W) buffers of one shape?"""
    h, w = depth.shape
    return color.shape[0] == h and color.shape[1] == w and color.shape[2] == 4 and \
        stencil.shape[0] == h and stencil.shape[1] == w


@helper
def _need_lod(ntex, tu):
    for k in range(ntex):
        if tu[k, TU_NEED_LOD] == 1:
            return True
    return False


@helper
def _layout_fits(vl, ncol, mode, fog):
    """Do the varying columns ``vl`` (layout VARY) that this draw reads lie inside its
    attribute arrays of ``ncol`` columns?  (Numba does not check bounds: a kernel given a
    wrong layout draws nothing instead of reading outside its arrays.)"""
    if vl.shape[0] < VARY.SIZE:
        return False
    if mode == VISIBILITY:
        return True
    ok = 0 <= vl[VARY.COLOR] and vl[VARY.COLOR] + 4 <= ncol
    if mode == PHONG:
        ok = ok and 0 <= vl[VARY.EYE] and vl[VARY.EYE] + 3 <= ncol
        ok = ok and 0 <= vl[VARY.NORMAL] and vl[VARY.NORMAL] + 3 <= ncol
    if fog != 0:
        ok = ok and 0 <= vl[VARY.FOG] and vl[VARY.FOG] < ncol
    return ok


@helper
def _setup_planes(pl, win, vary, i0, i1, i2, ax, ay, bx, by, cx, cy, offset_factor,
                  offset_units):
    """Triangle setup: the plane equations of 1/w (row 0), depth (row 1, with polygon offset)
    and varying/w (rows 2 + c) from the snapped positions of the counter-clockwise vertices
    i0, i1, i2."""
    inv_sub = 1.0 / SUBPIXEL
    fx0 = ax * inv_sub + 0.5
    fy0 = ay * inv_sub + 0.5
    dx1 = (bx - ax) * inv_sub
    dy1 = (by - ay) * inv_sub
    dx2 = (cx - ax) * inv_sub
    dy2 = (cy - ay) * inv_sub
    inv_area = 1.0 / (dx1 * dy2 - dx2 * dy1)
    w0 = win[i0, 3]
    w1 = win[i1, 3]
    w2 = win[i2, 3]
    _plane(pl, 0, w0, w1, w2, dx1, dy1, dx2, dy2, inv_area, fx0, fy0)
    _plane(pl, 1, win[i0, 2], win[i1, 2], win[i2, 2], dx1, dy1, dx2, dy2, inv_area, fx0, fy0)
    for c in range(pl.shape[0] - 2):
        _plane(pl, 2 + c, vary[i0, c] * w0, vary[i1, c] * w1, vary[i2, c] * w2,
               dx1, dy1, dx2, dy2, inv_area, fx0, fy0)
    if offset_factor != 0.0 or offset_units != 0.0:
        m = max(abs(pl[1, 1]), abs(pl[1, 2]))          # max depth slope (3.6.5)
        pl[1, 0] += m * offset_factor + offset_units


def _make_draw_triangles(TEXTURED, STAGED):
    """draw_triangles, or with TEXTURED its variant that textures, or with STAGED too its
    variant for the common case of fragment._texture_spans (one unit, COLOR mode, no colour sum,
    no fog: triangle_kernel), which takes every texel from there and none per fragment.
    TEXTURED and STAGED are constants of the kernel, so a variant never compiles the texture
    code it does not run (seconds of the first run).  The drivers launch each variant only for
    the draws it serves."""
    # noalias: no two of its arrays share memory where it writes one (vary_back is vary when one
    # side is lit, both only read), so LLVM keeps what it reads of the draw's state in registers
    # across the pixel writes instead of loading it again per pixel
    @noalias_kernel
    def draw_triangles(color, depth, stencil, win, fixed, vary, vary_back, vl, tris, flat_idx, rect,
                       cull, front_ccw, two_side, use_flat, offset_factor, offset_units, fs, fsf,
                       mode, ids, out_planes, out_back, lights, nlights, material, model, ntex, tu,
                       tf, texels, separate, band, nbands):
        """Setup and rasterization of a batch of triangles in one pass, in primitive order, for
        the rows of ``band`` of ``nbands`` (rows r with (r // BAND_ROWS) % nbands == band): the
        bands run on different threads (softgl._parallel), no two touch a pixel, and every pixel
        sees the triangles in order.

        win (N, 4): window x, y, z, 1/w; fixed (N, 2): x, y snapped (softgl.vertex.viewport);
        vary (N, V): the varyings the vertices carry, in the columns ``vl`` (layout VARY) names;
        vary_back: the same with back colours when ``two_side`` (COLOR mode); tris (T, 3);
        flat_idx (T,): the provoking vertex of each triangle; rect: clip rectangle x0, y0, x1, y1;
        cull: 0 none, 1 front, 2 back, 3 both; offset_*: polygon offset (factor, units in depth
        units).  When out_planes has a row per triangle the planes and facing are stored there
        (for shade_visible after a VISIBILITY pass), by each band for the triangles that cover
        a pixel of its rows (the values the same whichever band stores them).

        What happens to a covered pixel, by ``mode``: COLOR, its colour (interpolated or flat) goes
        through the fragment stage; PHONG, the same with the lighting equation per fragment
        (lights, material, model as softgl.lighting.pack packs them); VISIBILITY, the depth test
        and write only, recording the triangle in ``ids``.

        Texturing: ``ntex`` packed units (tu, tf, texels: softgl.fragment.texture.PackedTextures;
        their coordinates in the columns vl[VARY.TEX] on), and GL_SEPARATE_SPECULAR_COLOR's colour
        sum (the secondary colour in the columns vl[VARY.SPEC], or lit per fragment when
        ``separate`` in PHONG mode): fragment._texture.texture_span per span of a row, then
        texture_pixel per fragment, decided once per call.

        The walk: bounding box -> band ownership -> facing and culling -> coverage (edge functions,
        the tie rule) -> plane setup at the first covered row -> per span: stipple, [early] depth,
        fragment colour, fragment operations - pixel by pixel in a span of up to PIXEL_SPAN
        pixels, stage by stage over a longer one (softgl.fragment._spans: the same arithmetic as
        loops the compiler vectorises; a stage costs more per span than a pixel of a short one).
        It is written out in this one function with inlined helpers: called per triangle, a
        function taking this many arrays cost more than the pixels of a small triangle."""
        height, width = depth.shape
        k = 2 + vary.shape[1]
        if not _layout_fits(vl, vary.shape[1], mode, fs[FS.FOG]):
            return
        if not _buffers_fit(color, depth, stencil) or \
                (mode == VISIBILITY and (ids.shape[0] != height or ids.shape[1] != width)):
            return
        if two_side and mode == COLOR and vary_back.shape[1] < vary.shape[1]:
            return
        if mode != VISIBILITY and not _textures_fit(vl, vary.shape[1], ntex, tu, tf, texels):
            return
        pl = np.empty((k, 3))
        lit = mode == PHONG
        rgba = np.empty(7 if lit and separate else 4)
        flat = np.empty(4)
        store = out_planes.shape[0] == tris.shape[0]
        # the span's scratch (softgl.fragment._spans) and the RGBA8 pixels as 32-bit words
        mk = np.empty(width, np.bool_)
        zs = np.empty(width, np.int32)
        cs = np.empty((_spans.CS_ROWS, width))
        color32 = color.view(np.uint32).reshape(height, width)
        # texturing and the colour sum (once per call: the untextured pixel loop stays as it was)
        spec = SPEC_NONE
        if mode == PHONG and separate:
            spec = SPEC_LIT
        elif mode == COLOR and vl[VARY.SPEC] >= 0:
            spec = SPEC_PLANE
        textured = mode != VISIBILITY and (ntex > 0 or spec != SPEC_NONE)
        tex_row = 2 + vl[VARY.TEX] if ntex > 0 else 2
        spec_row = 2 + vl[VARY.SPEC] if spec == SPEC_PLANE else 2
        need_lod = _need_lod(ntex, tu)
        tc = span_buffer(ntex, width if TEXTURED and textured else 1)   # (texture_span)
        # (STAGED: the scratch of fragment._texture_spans)
        lv = np.empty((LV_ROWS, width + 4 if STAGED else 1), np.int32)
        lt = np.empty(LT_SIZE if STAGED else 1, np.int32)
        lk = np.zeros(LK_SIZE if STAGED else 1)       # (no levels in lv yet)
        pk = np.empty(width + 4 if STAGED else 1, np.uint32)
        if STAGED:
            if not (textured and mode == COLOR and spec == SPEC_NONE and fs[FS.FOG] == 0 and
                    span_unit_ok(ntex, tu, texels[0])):
                return                     # (triangle_kernel launches it for these draws only)
        # the depth test may come first (it then decides without the colour: decided once per
        # draw, softgl.fragment.ops)
        early_z = mode != VISIBILITY and fs[FS.EARLY_Z] != 0
        direct = early_z and fs[FS.PLAIN] != 0
        stipple = fs[FS.STIPPLE]
        # the rows of the planes the fragment colour reads, and the fog mode (once per call)
        colour = 2 + vl[VARY.COLOR] if mode != VISIBILITY else 2
        fog = fs[FS.FOG] if mode != VISIBILITY else 0
        fog_row = 2 + vl[VARY.FOG] if fog != 0 else 2
        # the common case of a short span, its own loop (below): every fragment that passes
        # the early depth test is written with its interpolated or flat colour
        plain = mode == COLOR and direct and stipple == 0 and fog == 0 and not textured
        depth_func = fs[FS.DEPTH_FUNC]
        # the band each chunk of BAND_ROWS rows belongs to (a division per triangle costs more than
        # a small triangle's pixels)
        nchunks = max(((height - 1) >> BAND_BITS) + 1, 1)
        band_of = np.empty(nchunks, np.int64)
        for c in range(nchunks):
            band_of[c] = c % nbands
        for t in range(tris.shape[0]):
            i0 = tris[t, 0]
            i1 = tris[t, 1]
            i2 = tris[t, 2]
            ax = fixed[i0, 0]
            ay = fixed[i0, 1]
            bx = fixed[i1, 0]
            by = fixed[i1, 1]
            cx = fixed[i2, 0]
            cy = fixed[i2, 1]
            # bounding box of pixel centres, within the clip rectangle: most small triangles of a
            # dense mesh hold no pixel centre and end here
            # (an arithmetic shift is floor division by SUBPIXEL, for negative values too)
            x0 = max(-((-min(ax, min(bx, cx))) >> SUBPIXEL_BITS), rect[0])
            y0 = max(-((-min(ay, min(by, cy))) >> SUBPIXEL_BITS), rect[1])
            x1 = min((max(ax, max(bx, cx)) >> SUBPIXEL_BITS) + 1, rect[2])
            y1 = min((max(ay, max(by, cy)) >> SUBPIXEL_BITS) + 1, rect[3])
            if x0 >= x1 or y0 >= y1:
                continue
            # leave the triangles that miss this band's rows to the other threads
            if nbands > 1:
                c0 = min(max(y0, 0) >> BAND_BITS, nchunks - 1)
                c1 = (y1 - 1) >> BAND_BITS
                if c1 - c0 + 1 < nbands:
                    # the rows are dealt to the bands c0 .. c1 (mod nbands): is this one of them?
                    d = band - band_of[c0]
                    if d < 0:
                        d += nbands
                    if d > c1 - c0:
                        continue
            area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            if area == 0:
                continue
            # facing from the window-space signed area (2.14.1), then culling
            front = True
            if cull != 0 or two_side:
                area_f = (win[i1, 0] - win[i0, 0]) * (win[i2, 1] - win[i0, 1]) - \
                    (win[i2, 0] - win[i0, 0]) * (win[i1, 1] - win[i0, 1])
                front = (area_f > 0) == front_ccw
                if cull == 3 or (cull == 1 and front) or (cull == 2 and not front):
                    continue
            if area < 0:                                       # make it counter-clockwise
                i1, i2 = i2, i1
                bx, cx = cx, bx
                by, cy = cy, by
            back = two_side and not front
            # --- coverage: the covered pixels of this band's rows ------------------------------
            # Edge e runs from vertex e to e+1; E = dx * (py - ya) - dy * (px - xa) >= bias, the
            # bias 0 where the edge owns the pixel centres on it (the tie rule), else 1.  Each
            # row's covered span comes exactly from these integer functions.
            b0 = 1 - _owns(bx - ax, by - ay)
            b1 = 1 - _owns(cx - bx, cy - by)
            b2 = 1 - _owns(ax - cx, ay - cy)
            x0 = max(x0, 0)                                    # rect lies inside the buffers;
            y0 = max(y0, 0)                                    # this keeps any rect in bounds
            x1 = min(x1, width)
            y1 = min(y1, height)
            if x0 >= x1 or y0 >= y1:
                continue
            e0dx = bx - ax
            e0dy = by - ay
            e1dx = cx - bx
            e1dy = cy - by
            e2dx = ax - cx
            e2dy = ay - cy
            s0 = -e0dy * SUBPIXEL
            s1 = -e1dy * SUBPIXEL
            s2 = -e2dy * SUBPIXEL
            fx = np.int64(x0) * SUBPIXEL
            narrow = x1 - x0 <= NARROW_SPAN
            ready = False
            # whose rows are these: the band of row y0, then the next one every BAND_ROWS rows (an
            # integer division per row would cost more than a small triangle's pixels)
            owner = band_of[min(y0 >> BAND_BITS, nchunks - 1)]
            for py in range(y0, y1):
                if py != y0 and py & (BAND_ROWS - 1) == 0:
                    owner = owner + 1 if owner + 1 < nbands else 0
                if owner != band:
                    continue
                fy = np.int64(py) * SUBPIXEL
                E0 = e0dx * (fy - ay) - e0dy * (fx - ax)
                E1 = e1dx * (fy - by) - e1dy * (fx - bx)
                E2 = e2dx * (fy - cy) - e2dy * (fx - cx)
                if narrow:
                    # a few pixels wide: stepping the edge functions beats dividing for the span
                    xs = x1
                    xe = x0
                    for px in range(x0, x1):
                        if E0 >= b0 and E1 >= b1 and E2 >= b2:
                            if px < xs:
                                xs = px
                            xe = px + 1
                        E0 += s0
                        E1 += s1
                        E2 += s2
                else:
                    xs = max(_span_start(E0, s0, b0, x0, x1), max(_span_start(E1, s1, b1, x0, x1),
                                                                  _span_start(E2, s2, b2, x0, x1)))
                    xe = min(_span_end(E0, s0, b0, x0, x1), min(_span_end(E1, s1, b1, x0, x1),
                                                                _span_end(E2, s2, b2, x0, x1)))
                if xs >= xe:
                    continue
                if not ready:
                    # --- setup, at the first covered row (most small triangles of a dense mesh
                    # cover none)
                    _setup_planes(pl, win, vary_back if back and mode == COLOR else vary, i0, i1,
                                  i2, ax, ay, bx, by, cx, cy, offset_factor, offset_units)
                    if use_flat:
                        f = flat_idx[t]
                        for c in range(4):
                            src = vary_back if back else vary
                            flat[c] = src[f, colour - 2 + c]
                    if store:                 # (element by element: a slice assignment compiles
                        for c in range(k):    # a shape check that formats strings, seconds of it)
                            for j in range(3):
                                out_planes[t, c, j] = pl[c, j]
                        out_back[t] = back
                    ready = True
                # --- the fragments of the span: a few pixels one by one ...
                wy = py + 0.5
                n = xe - xs
                sampled = -1                   # where texture_span began this span (TEXTURED)
                if n <= PIXEL_SPAN and plain:
                    # the planes and the flat colour in locals: read from pl and flat per pixel
                    # they are loads the compiler does not hoist past the pixel writes
                    z0, z1, z2 = pl[1, 0], pl[1, 1], pl[1, 2]
                    o0, o1, o2 = pl[0, 0], pl[0, 1], pl[0, 2]
                    cr0, cr1, cr2 = pl[colour, 0], pl[colour, 1], pl[colour, 2]
                    cg0, cg1, cg2 = pl[colour + 1, 0], pl[colour + 1, 1], pl[colour + 1, 2]
                    cb0, cb1, cb2 = pl[colour + 2, 0], pl[colour + 2, 1], pl[colour + 2, 2]
                    ca0, ca1, ca2 = pl[colour + 3, 0], pl[colour + 3, 1], pl[colour + 3, 2]
                    fr, fg, fb, fa = flat[0], flat[1], flat[2], flat[3]
                    for px in range(xs, xe):
                        wx = px + 0.5
                        z24 = _z24(z0 + z1 * wx + z2 * wy)
                        if not compare(depth_func, z24, np.int64(depth[py, px])):
                            continue
                        if use_flat:
                            write_plain(px, py, z24, fr, fg, fb, fa, color, depth)
                            continue
                        oow = o0 + o1 * wx + o2 * wy
                        inv = 1.0 / oow if oow != 0.0 else 0.0
                        write_plain(px, py, z24, (cr0 + cr1 * wx + cr2 * wy) * inv,
                                    (cg0 + cg1 * wx + cg2 * wy) * inv,
                                    (cb0 + cb1 * wx + cb2 * wy) * inv,
                                    (ca0 + ca1 * wx + ca2 * wy) * inv, color, depth)
                    continue
                if n <= PIXEL_SPAN:
                    for px in range(xs, xe):
                        if stipple != 0:           # polygon stipple (3.6.2): window x, y mod 32
                            if (fs[FS.STIPPLE_ROWS + (py & 31)] >> (31 - (px & 31))) & 1 == 0:
                                continue
                        wx = px + 0.5
                        z24 = _z24(pl[1, 0] + pl[1, 1] * wx + pl[1, 2] * wy)
                        if mode == VISIBILITY:
                            if compare(fs[FS.DEPTH_FUNC], z24, np.int64(depth[py, px])):
                                depth[py, px] = np.uint32(z24)
                                ids[py, px] = t
                            continue
                        if early_z and not compare(fs[FS.DEPTH_FUNC], z24,
                                                   np.int64(depth[py, px])):
                            continue                  # hidden: nothing to interpolate or light
                        inv = 0.0
                        if lit or not use_flat or fog != 0 or textured:   # (flat: no 1/w)
                            oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
                            inv = 1.0 / oow if oow != 0.0 else 0.0
                        # the primary colour: lit per fragment, flat, or interpolated ...
                        if lit:
                            lit_call(pl, vl, wx, wy, inv, back, lights, nlights, material,
                                     model, rgba)
                        elif use_flat:
                            for c in range(4):
                                rgba[c] = flat[c]
                        else:
                            for c in range(4):
                                row = colour + c
                                rgba[c] = (pl[row, 0] + pl[row, 1] * wx + pl[row, 2] * wy) * inv
                        # ... then texturing and the colour sum, then the fragment colour
                        if TEXTURED and textured:
                            if STAGED:
                                if not need_lod:  # (no quad: the texel of this pixel)
                                    texel_environment(tu, tf, texel_at(pl, tex_row, wx, wy, inv,
                                                                       tu, texels[0]), rgba)
                                else:             # the texels from here to the span's end
                                    if sampled < 0:   # (pk from the quad of px on)
                                        texture_texels(pl, tex_row, px, xe - px, py, height, tu,
                                                       lv, lt, lk, pk, texels[0])
                                        sampled = px - (px & 1)
                                    texel_environment(tu, tf, pk[px - sampled], rgba)
                            else:
                                if sampled < 0:   # the texels from here to the span's end
                                    texture_span(pl, tex_row, ntex, need_lod, tu, tf, texels, tc,
                                                 px, xe, py, height, spec, spec_row)
                                    sampled = px
                                texture_pixel(tc, px - sampled, spec, rgba)
                        fragment_color(pl, fog_row, fog, wx, wy, inv, fsf, rgba)
                        if direct:            # the depth test passed above: write, as fragment()
                            write_plain(px, py, z24, rgba[0], rgba[1], rgba[2], rgba[3], color,
                                        depth)
                        else:
                            fragment(px, py, z24, rgba[0], rgba[1], rgba[2], rgba[3],
                                     color, depth, stencil, fs, fsf)
                    continue
                # ... a longer span stage by stage, every stage a loop over the whole span
                if mode == VISIBILITY:
                    _spans.visibility(pl, xs, n, py, wy, depth, ids, fs, t, mk, zs)
                    continue
                if STAGED:
                    # the same stages chunk by chunk of the row (the chunks' scratch stays in
                    # the first-level cache; chunks end at even x, so no quad is cut)
                    a = xs
                    while a < xe:
                        b = min(xe, (a // SPAN_CHUNK + 1) * SPAN_CHUNK)
                        m = b - a
                        _spans.prepare(pl, colour, a, m, py, wy, flat, use_flat, True, depth, fs,
                                       mk, zs, cs)
                        if covered(mk, m):   # (not a chunk the depth test hid entirely)
                            texture_colors(pl, tex_row, a, m, py, height, tu, tf, texels[0], cs,
                                           lv, lt, lk, pk)
                        _spans.operations(zs, cs, color, color32, depth, stencil, py, a, m, mk,
                                          fs, fsf)
                        a = b
                    continue
                # coverage, depth, the depth test (hidden pixels: nothing to colour), the primary
                # colour: flat or interpolated (lit per fragment below) ...
                _spans.prepare(pl, colour, xs, n, py, wy, flat, use_flat and not lit,
                               lit or not use_flat or fog != 0 or textured, depth, fs, mk, zs, cs)
                # ... then texturing stage by stage (the common case), or per fragment lighting,
                # texturing and the colour sum, and fog
                if lit or fog != 0 or (TEXTURED and textured):
                    for i in range(n):
                        if not mk[i]:
                            continue
                        px = xs + i
                        wx = px + 0.5
                        inv = cs[_spans.INV, i]
                        if lit:
                            lit_call(pl, vl, wx, wy, inv, back, lights, nlights, material, model,
                                     rgba)
                        else:
                            for c in range(4):
                                rgba[c] = cs[c, i]
                        if TEXTURED and textured:
                            if sampled < 0:   # the texels from here to the span's end, by quads
                                texture_span(pl, tex_row, ntex, need_lod, tu, tf, texels, tc, px,
                                             xe, py, height, spec, spec_row)
                                sampled = px
                            texture_pixel(tc, px - sampled, spec, rgba)
                        fragment_color(pl, fog_row, fog, wx, wy, inv, fsf, rgba)
                        for c in range(4):
                            cs[c, i] = rgba[c]
                _spans.operations(zs, cs, color, color32, depth, stencil, py, xs, n, mk, fs, fsf)
    return draw_triangles


draw_triangles = _make_draw_triangles(False, False)
draw_triangles_textured = _make_draw_triangles(True, False)
draw_triangles_staged = _make_draw_triangles(True, True)


@helper
def _plane(pl, c, v0, v1, v2, dx1, dy1, dx2, dy2, inv_area, fx0, fy0):
    """Row c of pl: the plane through the values v0, v1, v2 at the triangle's vertices (vertex 0
    at pixel-centre offset fx0, fy0; the others dx, dy from it): value at (0, 0), d/dx, d/dy."""
    dq1 = v1 - v0
    dq2 = v2 - v0
    dqdx = (dq1 * dy2 - dq2 * dy1) * inv_area
    dqdy = (dq2 * dx1 - dq1 * dx2) * inv_area
    pl[c, 0] = v0 - dqdx * fx0 - dqdy * fy0
    pl[c, 1] = dqdx
    pl[c, 2] = dqdy


@helper
def _visible_row(ids, planes, back, vl, py, x0, x1, inp, xs):
    """The fragments of row py (x0 <= x < x1) that a triangle won, densely into ``inp``
    (softgl.lighting._spans INP_* rows: as lit_triangle interpolates them) and their x into
    ``xs``; returns how many."""
    e = 2 + vl[VARY.EYE]
    nr = 2 + vl[VARY.NORMAL]
    c = 2 + vl[VARY.COLOR]
    wy = py + 0.5
    n = 0
    cap = min(inp.shape[1], xs.shape[0])
    for px in range(x0, x1):
        t = ids[py, px]
        if t < 0 or t >= planes.shape[0] or n >= cap:
            continue
        wx = px + 0.5
        oow = planes[t, 0, 0] + planes[t, 0, 1] * wx + planes[t, 0, 2] * wy
        inv = 1.0 / oow if oow != 0.0 else 0.0
        inp[_lit_spans.INP_EX, n] = _at3(planes, t, e, wx, wy) * inv
        inp[_lit_spans.INP_EY, n] = _at3(planes, t, e + 1, wx, wy) * inv
        inp[_lit_spans.INP_EZ, n] = _at3(planes, t, e + 2, wx, wy) * inv
        nx, ny, nz = unit_normal(_at3(planes, t, nr, wx, wy) * inv,
                                 _at3(planes, t, nr + 1, wx, wy) * inv,
                                 _at3(planes, t, nr + 2, wx, wy) * inv)
        inp[_lit_spans.INP_NX, n] = nx
        inp[_lit_spans.INP_NY, n] = ny
        inp[_lit_spans.INP_NZ, n] = nz
        for k in range(4):
            inp[_lit_spans.INP_R + k, n] = _at3(planes, t, c + k, wx, wy) * inv
        inp[_lit_spans.INP_FACE, n] = 1.0 if back[t] else 0.0
        xs[n] = px
        n += 1
    return n


@helper
def _write_lit(acc, mat, xs, n, py, color, fs):
    """The lit colours (clamped as shade clamps them) written at their pixels through the
    colour mask."""
    for i in range(n):
        px = xs[i]
        for k in range(4):
            if fs[FS.MASK + k] != 0:
                v = acc[k, i] if k < 3 else mat[_lit_spans.MAT_ALPHA, i]
                color[py, px, k] = unorm8(min(min(max(v, 0.0), 1.0), 1.0))


def _make_shade_visible(TEXTURED):
    """shade_visible, or with TEXTURED its variant that textures: TEXTURED is a constant of the
    kernel, so the variant without texturing never compiles the texture code (seconds of the
    first run).  The drivers launch the textured one only for draws that texture."""
    @kernel
    def shade_visible(color, ids, rect, planes, back, vl, lights, nlights, material, model, fs,
                      ntex, tu, tf, texels, separate, band, nbands):
        """The shading pass after VISIBILITY: light each pixel of ``rect`` once, with the triangle
        that won its depth test, texture it as draw_triangles does, and write it (no blending,
        stencil, alpha test or fog on this path).  The ids of ``rect`` that it reads (the rows
        of ``band``) are left -1, as the visibility pass needs them."""
        h, w = ids.shape
        if not _layout_fits(vl, planes.shape[1] - 2, PHONG, 0):
            return
        if color.shape[0] != h or color.shape[1] != w or color.shape[2] != 4 or \
                back.shape[0] < planes.shape[0]:
            return
        if not _textures_fit(vl, planes.shape[1] - 2, ntex, tu, tf, texels):
            return
        rgba = np.empty(7 if separate else 4)
        spec = SPEC_LIT if separate else SPEC_NONE
        textured = ntex > 0 or separate
        tex_row = 2 + vl[VARY.TEX] if ntex > 0 else 2
        need_lod = _need_lod(ntex, tu)
        tc = span_buffer(ntex, 1)
        # untextured: a row's fragments lit together (softgl.lighting._spans), gathered densely
        by_span = not (TEXTURED and textured)
        m = w if by_span else 1
        inp, mat, geo, hil, acc0, acc1 = _lit_spans.span_scratch(m)
        xs = np.empty(m, np.int64)
        for py in range(max(rect[1], 0), min(rect[3], h)):
            if (py >> BAND_BITS) % nbands != band:
                continue
            wy = py + 0.5
            if by_span:
                n = _visible_row(ids, planes, back, vl, py, max(rect[0], 0), min(rect[2], w),
                                 inp, xs)
                for px in range(max(rect[0], 0), min(rect[2], w)):
                    ids[py, px] = -1
                if n == 0:
                    continue
                which = _lit_spans.shade_span(inp, mat, geo, hil, acc0, acc1, n, lights,
                                              nlights, material, model, False)
                _write_lit(acc1 if which == 1 else acc0, mat, xs, n, py, color, fs)
                continue
            for px in range(max(rect[0], 0), min(rect[2], w)):
                t = ids[py, px]
                ids[py, px] = -1
                if t < 0 or t >= planes.shape[0]:
                    continue
                wx = px + 0.5
                oow = planes[t, 0, 0] + planes[t, 0, 1] * wx + planes[t, 0, 2] * wy
                inv = 1.0 / oow if oow != 0.0 else 0.0
                lit_triangle(planes, t, vl, wx, wy, inv, back[t], lights, nlights, material,
                             model, rgba)
                if TEXTURED and textured:
                    texture_call(planes[t], tex_row, ntex, need_lod, tu, tf, texels, tc, px, py,
                                 h, spec, 2, inv, rgba)
                for c in range(4):                # (clamped as write_plain: the colour sum
                    if fs[FS.MASK + c] != 0:      # of texturing may exceed 1)
                        color[py, px, c] = unorm8(min(rgba[c], 1.0))
    return shade_visible


shade_visible = _make_shade_visible(False)
shade_visible_textured = _make_shade_visible(True)


@noalias_kernel
def shade_visible_texels(color, ids, rect, planes, vl, ntex, tu, tf, texels, band, nbands):
    """The shading pass after VISIBILITY for a textured COLOR-mode draw that
    draw_triangles_staged would draw, its unit computing no level of detail, and whose every
    fragment that passes the depth test is only written (fs[FS.PLAIN], no fog, no stipple, a
    depth test that keeps the first or last nearest fragment): each pixel of ``rect`` that a
    triangle won gets that triangle's interpolated colour textured, as stages over the row's
    pixels (of any triangles) - the bytes draw_triangles_staged leaves, with one fragment per
    pixel textured instead of every one that passed the depth test when it was drawn.  The
    ids of ``rect`` that it reads (the rows of ``band``) are left -1, as it needs them."""
    h, w = ids.shape
    ncol = planes.shape[1] - 2
    if not _layout_fits(vl, ncol, COLOR, 0) or not _textures_fit(vl, ncol, ntex, tu, tf, texels):
        return
    if color.shape[0] != h or color.shape[1] != w or color.shape[2] != 4 or \
            not span_unit_ok(ntex, tu, texels[0]) or _need_lod(ntex, tu):
        return
    colour = 2 + vl[VARY.COLOR]
    tex_row = 2 + vl[VARY.TEX]
    mode = tu[0, TU_ENV]
    base = tu[0, TU_BASE]
    cs = np.empty((4, w))
    ss = np.empty(w, np.float32)
    tt = np.empty(w, np.float32)
    pk = np.empty(w, np.uint32)
    xs = np.empty(w, np.int64)
    ts = np.empty(w, np.int64)
    starts = np.empty(w + 1, np.int64)
    color32 = color.view(np.uint32).reshape(h, w)
    for py in range(max(rect[1], 0), min(rect[3], h)):
        if (py >> BAND_BITS) % nbands != band:
            continue
        wy = py + 0.5
        n = 0
        runs = 0
        last = -1
        for px in range(max(rect[0], 0), min(rect[2], w)):     # the row's fragments, densely
            t = ids[py, px]
            ids[py, px] = -1                  # (the buffer left as the visibility pass found it)
            if t < 0 or t >= planes.shape[0]:
                continue
            if t != last:                     # a run of one triangle's fragments begins
                ts[runs] = t
                starts[runs] = n
                runs += 1
                last = t
            xs[n] = px
            n += 1
        if n == 0:
            continue
        starts[runs] = n
        for r in range(runs):            # each run with its triangle's planes read once
            t = ts[r]
            o0, o1, o2 = planes[t, 0, 0], planes[t, 0, 1], planes[t, 0, 2]
            r0, r1, r2 = planes[t, colour, 0], planes[t, colour, 1], planes[t, colour, 2]
            g0, g1, g2 = planes[t, colour + 1, 0], planes[t, colour + 1, 1], \
                planes[t, colour + 1, 2]
            b0, b1, b2 = planes[t, colour + 2, 0], planes[t, colour + 2, 1], \
                planes[t, colour + 2, 2]
            a0, a1, a2 = planes[t, colour + 3, 0], planes[t, colour + 3, 1], \
                planes[t, colour + 3, 2]
            s0, s1, s2 = planes[t, tex_row, 0], planes[t, tex_row, 1], planes[t, tex_row, 2]
            t0, t1, t2 = planes[t, tex_row + 1, 0], planes[t, tex_row + 1, 1], \
                planes[t, tex_row + 1, 2]
            q0, q1, q2 = planes[t, tex_row + 3, 0], planes[t, tex_row + 3, 1], \
                planes[t, tex_row + 3, 2]
            for i in range(starts[r], starts[r + 1]):
                wx = xs[i] + 0.5
                oow = o0 + o1 * wx + o2 * wy
                inv = 1.0 / oow if oow != 0.0 else 0.0
                cs[0, i] = (r0 + r1 * wx + r2 * wy) * inv
                cs[1, i] = (g0 + g1 * wx + g2 * wy) * inv
                cs[2, i] = (b0 + b1 * wx + b2 * wy) * inv
                cs[3, i] = (a0 + a1 * wx + a2 * wy) * inv
                ss[i], tt[i] = coords(s0, s1, s2, t0, t1, t2, q0, q1, q2, wx, wy, inv)
        level0_texels(ss, tt, n, tu, texels[0], pk)
        environment(cs, pk, 0, n, mode, base, tf)
        if xs[n - 1] - xs[0] == n - 1 and xs[0] >= 0:   # (the row's fragments contiguous)
            _spans.write_row(cs, color32, py, xs[0], n)
        else:
            _spans.write_points(cs, color32, py, xs, n)


def raster_points(color, depth, stencil, xyz, vary, vl, size, clip_rect, fs, fsf):
    """draw_points without textures."""
    draw_points(color, depth, stencil, xyz, vary, vl, size, clip_rect, fs, fsf, 0, *NO_TEXTURES)


def _make_draw_points(TEXTURED):
    """draw_points, or with TEXTURED its variant that textures: TEXTURED is a constant of the
    kernel, so the variant without texturing never compiles the texture code (seconds of the
    first run).  The drivers launch the textured one only for draws that texture."""
    @kernel
    def draw_points(color, depth, stencil, xyz, vary, vl, size, clip_rect, fs, fsf, ntex, tu, tf,
                    texels):
        """Aliased square points (3.4) of integer side ``size`` at window xyz[i, :2], carrying the
        varyings vary[i] (columns as ``vl`` names them): an odd size is centred on the pixel
        holding the point, an even one on the nearest pixel corner, i.e. the pixels
        floor(x - (size - 1) / 2) + [0, size) in x and likewise in y; clipped to clip_rect
        (x0, y0, x1, y1).  A point's varyings are constant: its planes have no slope (so its
        texture coordinates are the same at every pixel of its quads: no minification).  Textures
        and the colour sum as draw_triangles applies them."""
        h, w = depth.shape
        if not _layout_fits(vl, vary.shape[1], COLOR, fs[FS.FOG]) or vary.shape[0] < xyz.shape[0]:
            return
        if not _textures_fit(vl, vary.shape[1], ntex, tu, tf, texels):
            return
        spec = SPEC_PLANE if vl[VARY.SPEC] >= 0 else SPEC_NONE
        textured = ntex > 0 or spec != SPEC_NONE
        tex_row = 2 + vl[VARY.TEX] if ntex > 0 else 2
        spec_row = 2 + vl[VARY.SPEC] if spec == SPEC_PLANE else 2
        tc = span_buffer(ntex, 1)
        rx0 = max(clip_rect[0], 0)
        ry0 = max(clip_rect[1], 0)
        rx1 = min(clip_rect[2], w)
        ry1 = min(clip_rect[3], h)
        lead = (size - 1) * 0.5
        pl = np.zeros((2 + vary.shape[1], 3))
        pl[0, 0] = 1.0                                    # 1/w: the varyings are taken as they are
        rgba = np.empty(4)
        fog = fs[FS.FOG]
        colour = 2 + vl[VARY.COLOR]
        fog_row = 2 + vl[VARY.FOG] if fog != 0 else 2
        for i in range(xyz.shape[0]):
            x = xyz[i, 0]
            y = xyz[i, 1]
            if not (np.isfinite(x) and np.isfinite(y)):
                continue
            sx = np.floor(x - lead)
            sy = np.floor(y - lead)
            px0 = max(sx, rx0)
            px1 = min(sx + size, rx1)
            py0 = max(sy, ry0)
            py1 = min(sy + size, ry1)
            z24 = _z24(xyz[i, 2])
            for c in range(vary.shape[1]):
                pl[2 + c, 0] = vary[i, c]
            for py in range(int(py0), int(py1)):
                for px in range(int(px0), int(px1)):
                    for c in range(4):
                        rgba[c] = vary[i, colour - 2 + c]
                    if TEXTURED and textured:
                        texture_call(pl, tex_row, ntex, False, tu, tf, texels, tc, px, py, h, spec,
                                     spec_row, 1.0, rgba)
                    fragment_color(pl, fog_row, fog, px + 0.5, py + 0.5, 1.0, fsf, rgba)
                    fragment(px, py, z24, rgba[0], rgba[1], rgba[2], rgba[3],
                             color, depth, stencil, fs, fsf)
    return draw_points


draw_points = _make_draw_points(False)
draw_points_textured = _make_draw_points(True)


@kernel
def pixel_fragments(color, depth, stencil, xs, ys, z, rgba, clip_rect, fs, fsf):
    """One fragment per pixel (xs[i], ys[i]) of a pixel rectangle or bitmap, with window depth
    z[i] and colour rgba[i] (or z[0] / rgba[0] for all), inside clip_rect (x0, y0, x1, y1)."""
    h, w = depth.shape
    rx0 = max(clip_rect[0], 0)
    ry0 = max(clip_rect[1], 0)
    rx1 = min(clip_rect[2], w)
    ry1 = min(clip_rect[3], h)
    if z.shape[0] == 0 or rgba.shape[0] == 0:
        return
    per_z = z.shape[0] == xs.shape[0]
    per_rgba = rgba.shape[0] == xs.shape[0]
    n = min(xs.shape[0], ys.shape[0])
    for i in range(n):
        x = xs[i]
        y = ys[i]
        if x < rx0 or x >= rx1 or y < ry0 or y >= ry1:
            continue
        zi = i if per_z else 0
        ci = i if per_rgba else 0
        fragment(x, y, _z24(z[zi]), rgba[ci, 0], rgba[ci, 1], rgba[ci, 2], rgba[ci, 3],
                 color, depth, stencil, fs, fsf)
