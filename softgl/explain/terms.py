"""``ctx.terms()``: one float image per term of the lighting equation for a recorded frame -
emission, global ambient, and each enabled light's ambient, diffuse and specular (each already
multiplied by its attenuation and spot factor) - and ``ctx.save_terms(path)``, the labelled sheet.

How: the frame is re-drawn into scratch buffers from its base, every recorded entry in order,
with blending, logic ops, fog and texturing off.  Clears, pixel rectangles and glAccum's writes happen as
recorded; unlit draws (the lecture's shadows and light markers) take no part.  Each lit draw
is drawn by the real triangle / line / point kernels with its recorded Draw, its geometry
re-run through the stages (softgl.explain.replay.build), once as it is (the "lit image": the
frame's lit surfaces, unblended) and once with every primitive flat-coloured by its number, which
leaves in the scratch colour buffer which primitive of which draw wrote each pixel last.  At
those pixels the terms are then evaluated in float64:

- lit per vertex: the lighting equation (softgl.explain.equation) at every vertex, term by term,
  carried through clipping as extra varyings and interpolated with the kernel's plane equations
  (perspective-correct), or the provoking vertex's under flat shading;
- GL_PHONG_WIN: at the fragment, from the interpolated eye position, normal and colour.

Their sum, clamped, is the lit image (within 1/255) wherever the fragment's colour did not
saturate at a vertex before interpolation (GL clamps each vertex colour; ``exact`` marks the
pixels where that did not matter).
"""
import copy

import numpy as np

from ..framebuffer import Framebuffer
from ..primitive import assembly, clip
from ..primitive.primitives import LINES, POINTS
from ..raster import _kernels, lines, points, triangles
from ..state.layout import FS, VARY
from ..vertex import stage as vertex
from ..vertex.stage import Vertices
from ..vertex.viewport import SUBPIXEL
from . import equation, replay

SENTINEL = 0xFFFFFF
_ID_LEVELS = np.arange(256) / 255.0          # unorm8(k / 255) == k (checked below)
assert all(replay.unorm8(v) == k for k, v in enumerate(_ID_LEVELS))


class TermImages(dict):
    """name -> (H, W, 3) float64 image, top row first (as ctx.image()).  Also: ``lit`` the lit
    image (H, W, 3) in [0, 1] the terms add up to, ``covered`` (H, W) the pixels a lit draw
    wrote last, ``exact`` those where the clamped sum of the terms is the lit image."""


class _Target:
    def __init__(self, framebuffer):
        self.framebuffer = framebuffer


def _names(frame):
    lights = sorted({i for e in frame.entries if e.kind == "draw" and e.d.lit for i in e.lights})
    names = ["emission", "global ambient"]
    for i in lights:
        names += [f"light {i} ambient", f"light {i} diffuse", f"light {i} specular"]
    return names


def _columns(e):
    """The term names of a lit draw, in the order of its term columns."""
    out = ["emission", "global ambient"]
    for i in e.lights:
        out += [f"light {i} ambient", f"light {i} diffuse", f"light {i} specular"]
    return out


def _stack(t):
    """(P, 2 + 3L, 3) from equation.Terms: emission, global ambient, then per light its
    attenuated ambient, diffuse, specular."""
    k = (t.attenuation * t.spot)[..., None]
    parts = [t.emission[:, None], t.global_ambient[:, None]]
    if t.ambient.shape[1]:
        per = np.stack([k * t.ambient, k * t.diffuse, k * t.specular], axis=2)   # (P, L, 3, 3)
        parts.append(per.reshape(per.shape[0], -1, 3))
    return np.concatenate(parts, axis=1)


def vertex_terms(d, batch, back):
    """(N, 2 + 3L, 3): the terms at every vertex of the batch, as the vertex stage lit them."""
    n = len(batch.pos_obj)
    faces = np.full(n, back)
    lights, nlights, material, model = d.lighting_state(len(batch.color) > 1)
    color = np.broadcast_to(batch.color, (n, 4))
    if batch.materials:
        per_point = replay._per_vertex_materials(d, batch, np.arange(n))
        mat = equation.materials(material, model, faces, None, per_point)
    else:
        mat = equation.materials(material, model, faces, color)
    return _stack(equation.evaluate(batch.pos_eye, batch.normal_eye, mat, lights, nlights, model,
                                    faces))


def _no_blend(d):
    """A Draw copy whose fragment state has blending, logic op, fog and texturing off (the
    terms are the lighting's: a texture would scale their sum)."""
    d2 = copy.copy(d)
    fs = d.fs.copy()
    fs[FS.BLEND] = 0
    fs[FS.LOGIC_OP] = -1
    fs[FS.FOG] = 0
    fs[FS.PLAIN] = int(fs[FS.EARLY_Z] and fs[FS.DEPTH_MASK] and all(fs[FS.MASK:FS.MASK + 4]))
    d2.fs = fs
    d2.fog = False
    d2.textures = d2.tex_units = None
    return d2


def _draw_lit(target, entry):
    """The recorded draw through the real stages, blending and fog off (pipeline.draw's
    steps, with the recorded Draw)."""
    d = _no_blend(replay.replay_draw(entry))
    src = entry.batch
    batch = copy.copy(src)
    with np.errstate(all="ignore"):
        per_fragment = d.phong and batch.mode in assembly.TRIANGLE_MODES
        per_vertex_materials = d.lit and not per_fragment and bool(batch.materials)
        vertex.run(d, batch, d.lit and not per_fragment and not per_vertex_materials, per_fragment)
        if per_vertex_materials:
            vertex.light_reference(d, batch)
        verts = vertex.vertices(d, batch, per_fragment)
        lighting = d.lighting_state(len(batch.color) > 1, batch.materials[0] if
                                    batch.materials else None) if per_fragment else None
        for prims in assembly.assemble(d, batch, verts):
            prims = clip.clip(d, prims)
            if prims is None:
                continue
            if prims.kind == LINES:
                lines.draw(target, d, prims)
            elif prims.kind == POINTS:
                points.draw(target, d, prims)
            else:
                triangles.draw(target, d, prims, lighting)


def _id_colors(count, alpha):
    ids = np.arange(count)
    out = np.empty((count, 4))
    out[:, 0] = _ID_LEVELS[ids & 0xFF]
    out[:, 1] = _ID_LEVELS[(ids >> 8) & 0xFF]
    out[:, 2] = _ID_LEVELS[(ids >> 16) & 0xFF]
    out[:, 3] = alpha
    return out


def _id_pass(fb, geo, g, d):
    """Draw group g with every primitive flat-coloured by its number; -> (H, W) ids (-1: not
    written)."""
    fb.color[..., :3] = 255
    vl = np.full(VARY.SIZE, -1, np.int64)
    vl[VARY.COLOR] = 0
    if g.kind == "point":
        ids = _id_colors(len(g.xyz), 1.0)
        _kernels.raster_points(fb.color, fb.depth, fb.stencil, g.xyz, ids, vl, g.size, d.rect,
                               d.fs, d.fsf)
    else:
        T = len(g.tris)
        if T >= SENTINEL:
            raise ValueError(f"ctx.terms(): a draw of {T} triangles is more than it can tell apart")
        c0 = int(g.vl[VARY.COLOR])
        alpha = g.vary[g.provoking, c0 + 3] if d.fs[FS.ALPHA_TEST] else 1.0
        rows = max(T, len(g.win))
        colors = np.zeros((rows, 4))
        colors[:T] = _id_colors(T, alpha)
        verts = Vertices(None, g.win, g.fixed, None, None, colors, None, vl)
        fs = d.fs.copy()
        if g.kind == "line":
            fs[FS.STIPPLE] = 0
        triangles.run_kernel(fb, d, verts, g.tris, np.arange(T), d.rect, fs, _kernels.COLOR, True,
                             False, g.polygon, d.lighting_state(False))
    c = fb.color.astype(np.int64)
    ids = c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16)
    return np.where(ids == SENTINEL, -1, ids)


def term_images(frame):
    """The term images of a recorded frame (see the module's docstring)."""
    H, W = frame.height, frame.width
    bits = frame.bits
    names = _names(frame)
    images = {n: np.zeros((H, W, 3)) for n in names}
    ref = Framebuffer(W, H, **bits)
    ids_fb = Framebuffer(W, H, **bits)
    for fb in (ref, ids_fb):
        fb.color[...] = frame.base[0]
        fb.depth[...] = frame.base[1]
        fb.stencil[...] = frame.base[2]
    owner = np.full((H, W), -1, np.int64)          # index into ``owned`` of the last lit writer
    tri = np.full((H, W), -1, np.int64)
    owned = []
    target = _Target(ref)
    for e in frame.entries:
        if e.kind == "draw" and not e.d.lit:
            continue
        if e.kind == "draw":
            _draw_lit(target, e)
            geo = frame.cache.get(("terms", e.number))
            if geo is None:
                geo = frame.cache[("terms", e.number)] = replay.build(e, _extra)
            d = _no_blend(geo.d)
            if not any(d.fs[FS.MASK:FS.MASK + 4]):
                continue                            # depth / stencil only
            d.fs[FS.MASK:FS.MASK + 4] = 1
            d.fs[FS.PLAIN] = int(d.fs[FS.EARLY_Z] and d.fs[FS.DEPTH_MASK])
            for gi, g in enumerate(geo.groups):
                if g.kind == "line":
                    replay._line_setup(g, H)
                ids = _id_pass(ids_fb, geo, g, d)
                hit = ids >= 0
                owner[hit] = len(owned)
                tri[hit] = ids[hit]
                owned.append((e, geo, g))
            continue
        before = ref.color.copy()
        _apply(ref, e, frame)
        _apply(ids_fb, e, frame)
        owner[(ref.color != before).any(axis=-1)] = -1
    covered = owner >= 0
    exact = covered.copy()
    for k, (e, geo, g) in enumerate(owned):
        sel = owner == k
        if not sel.any():
            continue
        ys, xs = np.nonzero(sel)
        values, ok = _evaluate(geo, g, xs, ys, tri[ys, xs])
        cols = _columns(e)
        for j, name in enumerate(cols):
            images[name][ys, xs] = values[:, j]
        exact[ys, xs] = ok
    out = TermImages((n, img[::-1].copy()) for n, img in images.items())
    out.lit = np.where(covered[..., None], ref.color[..., :3] / 255.0, 0.0)[::-1].copy()
    out.covered = covered[::-1].copy()
    out.exact = exact[::-1].copy()
    return out


def _extra(d, batch, verts):
    """The term columns a lit draw carries (front, then back for two-sided lighting)."""
    n = len(batch.pos_obj)
    if d.phong and batch.mode in assembly.TRIANGLE_MODES:
        return np.zeros((n, 0)), np.zeros((n, 0))
    front = vertex_terms(d, batch, False).reshape(n, -1)
    return front, (vertex_terms(d, batch, True).reshape(n, -1) if d.two_side else front)


def _apply(fb, e, frame):
    """A recorded clear, pixel rectangle, stencil write or accumulation return, on ``fb``."""
    if e.kind == "clear":
        if not e.in_base:
            fb.clear(e.box, **e.fields)
    elif e.kind == "pixels":
        if len(e.xs) == 0:
            return
        fs = e.fs.copy()
        fs[FS.BLEND] = 0
        fs[FS.LOGIC_OP] = -1
        _kernels.pixel_fragments(fb.color, fb.depth, fb.stencil,
                                 np.ascontiguousarray(e.xs, np.int64),
                                 np.ascontiguousarray(e.ys, np.int64), e.z, e.rgba, e.rect, fs,
                                 e.fsf)
    elif e.kind == "stencil":
        m = np.uint8(e.writemask)
        keep = (e.xs >= e.rect[0]) & (e.xs < e.rect[2]) & (e.ys >= e.rect[1]) & (e.ys < e.rect[3])
        xs, ys = e.xs[keep], e.ys[keep]
        fb.stencil[ys, xs] = (fb.stencil[ys, xs] & ~m) | (e.values[keep].astype(np.uint8) & m)
    elif e.kind == "overwrite":
        x0, y0, x1, y1 = e.box
        fb.color[y0:y1, x0:x1] = e.block


def _planes(g, t, back):
    """Vectorised replay.planes over triangles ``t``: the corners (counter-clockwise), 1/w
    plane and the corners' weight planes, (M, 3) and (M, 3, 3)."""
    f = g.fixed
    tr = g.tris[t]
    ax, ay = f[tr[:, 0], 0], f[tr[:, 0], 1]
    bx, by = f[tr[:, 1], 0], f[tr[:, 1], 1]
    cx, cy = f[tr[:, 2], 0], f[tr[:, 2], 1]
    swap = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay) < 0
    tr = np.where(swap[:, None], tr[:, [0, 2, 1]], tr)
    bx, cx = np.where(swap, cx, bx), np.where(swap, bx, cx)
    by, cy = np.where(swap, cy, by), np.where(swap, by, cy)
    inv_sub = 1.0 / SUBPIXEL
    fx0, fy0 = ax * inv_sub + 0.5, ay * inv_sub + 0.5
    dx1, dy1 = (bx - ax) * inv_sub, (by - ay) * inv_sub
    dx2, dy2 = (cx - ax) * inv_sub, (cy - ay) * inv_sub
    inv_area = 1.0 / (dx1 * dy2 - dx2 * dy1)
    w = g.win[tr, 3]                                                   # (M, 3)

    def plane(v0, v1, v2):
        dq1, dq2 = v1 - v0, v2 - v0
        dqdx = (dq1 * dy2 - dq2 * dy1) * inv_area
        dqdy = (dq2 * dx1 - dq1 * dx2) * inv_area
        return np.stack([v0 - dqdx * fx0 - dqdy * fy0, dqdx, dqdy], axis=-1)
    zero = np.zeros_like(w[:, 0])
    pw = plane(w[:, 0], w[:, 1], w[:, 2])
    corners = np.stack([plane(w[:, 0], zero, zero), plane(zero, w[:, 1], zero),
                        plane(zero, zero, w[:, 2])], axis=1)
    return tr, pw, corners


def _evaluate(geo, g, xs, ys, t):
    """(P, terms, 3) term values at pixels (xs, ys) written by primitives ``t`` of group g,
    and whether the clamped sum there is the lit colour."""
    d = geo.d
    wx, wy = xs + 0.5, ys + 0.5
    nterms = 2 + 3 * len(geo.entry.lights)
    k = geo.index_column - nterms * 3
    if g.kind == "point":
        v = g.vary[t, k:k + nterms * 3].reshape(-1, nterms, 3)
        return v, np.ones(len(t), bool)
    uniq, inv_idx = np.unique(t, return_inverse=True)
    tr, pw, cw = _planes(g, uniq, False)
    tr, pw, cw = tr[inv_idx], pw[inv_idx], cw[inv_idx]
    oow = (pw[:, 0] + pw[:, 1] * wx) + pw[:, 2] * wy
    inv = np.where(oow != 0, 1.0 / np.where(oow != 0, oow, 1.0), 0.0)
    u = ((cw[..., 0] + cw[..., 1] * wx[:, None]) + cw[..., 2] * wy[:, None]) * inv[:, None]
    back = np.zeros(len(t), bool)
    if g.kind == "triangle" and g.two_side:
        w = g.win
        o = g.tris[t]
        area_f = (w[o[:, 1], 0] - w[o[:, 0], 0]) * (w[o[:, 2], 1] - w[o[:, 0], 1]) - \
            (w[o[:, 2], 0] - w[o[:, 0], 0]) * (w[o[:, 1], 1] - w[o[:, 0], 1])
        back = ~((area_f > 0) == d.front_ccw)
    if g.kind == "triangle" and g.mode == _kernels.PHONG:
        vl = g.vl
        vals = {}
        for key, n in ((VARY.EYE, 3), (VARY.NORMAL, 3), (VARY.COLOR, 4)):
            c = int(vl[key])
            vals[key] = np.einsum("pk,pkc->pc", u, g.vary[tr][:, :, c:c + n])
        lights, nlights, material, model = g.lighting
        mat = equation.materials(material, model, back, vals[VARY.COLOR])
        terms = equation.evaluate(vals[VARY.EYE], vals[VARY.NORMAL], mat, lights, nlights, model,
                                  back, renormalize=True)
        return _stack(terms), np.ones(len(t), bool)
    front_cols = g.vary[:, k:k + nterms * 3]                   # the kernel's choice of
    back_cols = g.vary_back[:, k:k + nterms * 3]               # varyings, by facing
    if d.flat and g.kind == "triangle":
        p = g.provoking[t]
        v = np.where(back[:, None], back_cols[p], front_cols[p])
        return v.reshape(-1, nterms, 3), np.ones(len(t), bool)    # clamp(sum) is the colour
    else:
        fc = np.einsum("pk,pkc->pc", u, front_cols[tr])
        bc = np.einsum("pk,pkc->pc", u, back_cols[tr])
        v = np.where(back[:, None], bc, fc)
        cols = np.where(back[:, None, None], back_cols[tr], front_cols[tr])
        corner_sums = cols.reshape(len(t), 3, nterms, 3).sum(axis=2)
    ok = (corner_sums <= 1.0).all(axis=(1, 2))
    if g.kind == "line":
        # a line's corners carry its endpoints' values extrapolated along it, and the kernel
        # interpolates the endpoints' clamped colours: exact only where neither end saturates
        seg = t // 2                                   # two triangles per segment
        for ends in (g.ca, g.cb):
            sums = ends[seg, k:k + nterms * 3].reshape(len(t), nterms, 3).sum(axis=1)
            ok &= (sums <= 1.0).all(axis=1)
    return v.reshape(-1, nterms, 3), ok


# --- the sheet --------------------------------------------------------------------------------

def save_sheet(images, path, width=None):
    """One labelled sheet of the term images (each clamped to [0, 1]), their sum and the lit
    image, like ``softgl demo --compare``.  Returns the path."""
    sheet = sheet_image(images, width)
    from PIL import Image
    Image.fromarray(sheet).save(path)
    return path


def sheet_image(images, width=None):
    from PIL import Image, ImageDraw, ImageFont
    tiles = [(name, img) for name, img in images.items()]
    total = sum(images.values()) if images else None
    if total is not None:
        tiles.append(("sum of the terms", total))
        tiles.append(("lit image (unblended)", images.lit))
    h, w = next(iter(images.values())).shape[:2]
    cols = min(4, len(tiles))
    rows = -(-len(tiles) // cols)
    width = width or max(cols * w // 2, 640)
    tile_w = max(16, width // cols)
    tile_h = max(16, round(h * tile_w / w))
    label_h = max(14, tile_w // 18)
    sheet = Image.new("RGBA", (tile_w * cols, (tile_h + label_h) * rows), (20, 22, 28, 255))
    draw = ImageDraw.Draw(sheet)
    try:
        font = ImageFont.load_default(size=max(10, label_h - 3))
    except TypeError:
        font = ImageFont.load_default()
    for i, (label, img) in enumerate(tiles):
        r, c = divmod(i, cols)
        rgb = (np.clip(img, 0, 1) * 255 + 0.5).astype(np.uint8)
        tile = Image.fromarray(rgb, "RGB").resize((tile_w, tile_h), Image.BILINEAR)
        x, y = c * tile_w, r * (tile_h + label_h)
        sheet.paste(tile, (x, y + label_h))
        draw.text((x + 4, y + 1), label, fill=(235, 235, 235, 255), font=font)
    return np.asarray(sheet)
