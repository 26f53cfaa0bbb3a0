"""Replaying a recorded frame at one pixel: every fragment produced there, exactly.

Each recorded draw is re-run through the same stages with its recorded Draw (vertex stage,
assembly, clipping; a line's parallelogram setup), with one more varying column: each vertex's
row in the batch, which tells the lit vertices a fragment came from.  Then, for the one pixel:

- coverage in NumPy with the triangle kernel's integer edge functions and tie rule
  (softgl.raster._kernels.draw_triangles), or the point kernel's squares;
- the plane equations with the kernel's float64 operations in the kernel's order, so the
  interpolated depth, 1/w and colours are bit-identical; the lit colour of a GL_PHONG_WIN
  fragment by the kernels' own function (softgl.fragment._kernels.lit_call);
- the fragment operations (alpha, stencil, depth, blending or logic op, masks) in Python against
  a replayed copy of the pixel's colour, depth and stencil, starting from the frame's base.

Texturing and GL_SEPARATE_SPECULAR_COLOR's colour sum run through the kernels' own function
(softgl.fragment._kernels.texture_call) with the recorded textures; the story's account of each
unit (coordinates, level of detail, the level(s) and filter, the texel, the environment) comes
from the sampler's own helpers (softgl.fragment._texture), called one fragment at a time.

Clears, pixel rectangles and glAccum's GL_RETURN are replayed from the log as well.
"""
import copy

import numpy as np

from .. import constants as C
from ..fragment import _kernels as F
from ..fragment import _texture as K
from ..fragment._kernels import SPEC_LIT, SPEC_NONE, SPEC_PLANE, lit_call, needs_lod, texture_call
from ..framebuffer import DEPTH_MAX, Framebuffer
from ..lighting import reference
from ..primitive import assembly, clip
from ..primitive.primitives import LINES, POINTS
from ..raster import setup
from ..raster._kernels import COLOR, NO_TEXTURES, PHONG, _z24
from ..state import enums
from ..state import texture as texture_state
from ..state.layout import CULL_BACK, CULL_BOTH, CULL_FRONT, CULL_NONE, FOG_EXP, FOG_LINEAR, FS, \
    FSF, VARY
from ..vertex import stage as vertex
from ..vertex.stage import Vertices
from ..vertex.viewport import SUBPIXEL, SUBPIXEL_BITS, to_window
from . import equation
from .story import Fragment, Story

FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS")
# names of the tokens of softgl.state.enums, by the positions the fragment state codes them as
STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
               "GL_INCR_WRAP", "GL_DECR_WRAP")
BLEND_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                 "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA",
                 "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR",
                 "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA",
                 "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE")
BLEND_EQUATIONS = ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN",
                   "GL_MAX")
assert tuple(getattr(C, n) for n in STENCIL_OPS) == enums.STENCIL_OPS
assert tuple(getattr(C, n) for n in BLEND_FACTORS) == enums.BLEND_FACTORS
assert tuple(getattr(C, n) for n in BLEND_EQUATIONS) == enums.BLEND_EQUATIONS
MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")
WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_BORDER")
ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD")
BASE_FORMATS = ("GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
                "GL_RGBA")                            # by softgl.fragment._texture's BASE_* codes
assert tuple(getattr(C, n) for n in MIN_FILTERS) == texture_state.MIN_FILTERS
assert tuple(getattr(C, n) for n in WRAPS) == texture_state.WRAPS
assert tuple(getattr(C, n) for n in ENV_MODES) == texture_state.ENV_MODES
assert (K.BASE_ALPHA, K.BASE_LUMINANCE, K.BASE_LUMINANCE_ALPHA, K.BASE_INTENSITY, K.BASE_RGB,
        K.BASE_RGBA) == tuple(range(6))


class ExplainError(ValueError):
    """A pixel that cannot be explained (outside the window) or a context without a record."""


# --- the fragment operations: the kernels' own functions, called one fragment at a time ------
# (softgl.fragment._kernels and the raster kernel's depth conversion, so the story cannot drift
# from what the kernels do)

def compare(func, a, b):
    return bool(F.compare(func, a, b))


def _stencil_op(op, s, ref):
    return int(F._stencil_op(op, s, ref))


def _factor4(f, s, d, fsf):
    return F._factor4(f, *s, *d, fsf)


def _equation(eq, s, d, fs_, fd):
    return float(F._equation(eq, s, d, fs_, fd))


def _logic(op, s, d):
    return int(F._logic(op, s, d))


def unorm8(c):
    """llvmpipe's float -> unorm8 (softgl.fragment._kernels.unorm8)."""
    return int(F.unorm8(float(c)))


def z24(z):
    return int(_z24(float(z)))


class Pixel:
    """The replayed colour (4 bytes), depth (24-bit) and stencil of the pixel."""

    def __init__(self, color, depth, stencil):
        self.color = [int(v) for v in color]
        self.depth = int(depth)
        self.stencil = int(stencil)


def fragment_ops(px, z, rgba, fs, fsf, frag):
    """Run one fragment (24-bit depth ``z``, colour ``rgba``) through the fragment operations
    against the replayed pixel ``px``; fills frag.tests / .checks / .written / .blend."""
    t, checks = frag.tests, frag.checks
    r, g, b, a = (float(v) for v in rgba)
    if fs[FS.ALPHA_TEST]:
        ok = compare(int(fs[FS.ALPHA_FUNC]), a, float(fsf[FSF.ALPHA_REF]))
        t["alpha"] = ok
        checks["alpha"] = (a, FUNCS[fs[FS.ALPHA_FUNC]], float(fsf[FSF.ALPHA_REF]))
        if not ok:
            return
    else:
        t["alpha"] = True
    depth_on = bool(fs[FS.DEPTH_TEST])
    if fs[FS.STENCIL_TEST]:
        s = px.stencil
        ref, m, wm = int(fs[FS.STENCIL_REF]), int(fs[FS.STENCIL_MASK]), int(fs[FS.STENCIL_WRITEMASK])
        ok = compare(int(fs[FS.STENCIL_FUNC]), ref & m, s & m)
        t["stencil"] = ok
        if not ok:
            ns = _stencil_op(int(fs[FS.STENCIL_SFAIL]), s, ref)
            px.stencil = (s & ~wm) | (ns & wm)
            checks["stencil"] = (ref, FUNCS[fs[FS.STENCIL_FUNC]], s, m,
                                 STENCIL_OPS[fs[FS.STENCIL_SFAIL]], px.stencil)
            return
        passed = compare(int(fs[FS.DEPTH_FUNC]), z, px.depth) if depth_on else True
        if depth_on:
            t["depth"] = passed
            checks["depth"] = (z, FUNCS[fs[FS.DEPTH_FUNC]], px.depth)
        else:
            t["depth"] = True
        op = fs[FS.STENCIL_DPPASS] if passed else fs[FS.STENCIL_DPFAIL]
        ns = _stencil_op(int(op), s, ref)
        px.stencil = (s & ~wm) | (ns & wm)
        checks["stencil"] = (ref, FUNCS[fs[FS.STENCIL_FUNC]], s, m, STENCIL_OPS[op], px.stencil)
        if not passed:
            return
        if depth_on and fs[FS.DEPTH_MASK]:
            px.depth = z
            checks["depth_written"] = True
    else:
        t["stencil"] = True
        if depth_on:
            ok = compare(int(fs[FS.DEPTH_FUNC]), z, px.depth)
            t["depth"] = ok
            checks["depth"] = (z, FUNCS[fs[FS.DEPTH_FUNC]], px.depth)
            if not ok:
                return
            if fs[FS.DEPTH_MASK]:
                px.depth = z
                checks["depth_written"] = True
        else:
            t["depth"] = True
    src = [min(max(v, 0.0), 1.0) for v in (r, g, b, a)]
    mask = [bool(fs[FS.MASK + c]) for c in range(4)]
    op = int(fs[FS.LOGIC_OP])
    if op >= 0:
        s8 = [unorm8(v) for v in src]
        for c in range(4):
            if mask[c]:
                px.color[c] = _logic(op, s8[c], px.color[c])
        frag.blend = ("logic", C.GL_CLEAR + op, s8)
        frag.written = any(mask)
        return
    if fs[FS.BLEND]:
        dst = [v / 255.0 for v in px.color]
        sf = _factor4(int(fs[FS.BLEND_SRC]), src, dst, fsf)
        df = _factor4(int(fs[FS.BLEND_DST]), src, dst, fsf)
        eq = int(fs[FS.BLEND_EQUATION])
        frag.blend = ("blend", BLEND_FACTORS[fs[FS.BLEND_SRC]], BLEND_FACTORS[fs[FS.BLEND_DST]],
                      BLEND_EQUATIONS[eq], list(src), dst)
        src = [_equation(eq, src[c], dst[c], sf[c], df[c]) for c in range(4)]
    for c in range(4):
        if mask[c]:
            px.color[c] = unorm8(src[c])
    frag.written = any(mask)
    if not all(mask):
        frag.checks["mask"] = mask


def _fog(rgba, coord, fs, fsf):
    mode = int(fs[FS.FOG])
    c = abs(coord)
    if mode == FOG_LINEAR:
        f = (fsf[FSF.FOG_END] - c) * fsf[FSF.FOG_SCALE]
    elif mode == FOG_EXP:
        f = np.exp(-fsf[FSF.FOG_DENSITY] * c)
    else:
        dd = fsf[FSF.FOG_DENSITY] * c
        f = np.exp(-dd * dd)
    f = float(f)
    f = 0.0 if not (f > 0.0) else min(f, 1.0)
    before = list(rgba)
    for i in range(3):
        rgba[i] = f * rgba[i] + (1.0 - f) * fsf[FSF.FOG_COLOR + i]
    return {"factor": f, "coordinate": c, "before": before}


# --- texturing and the colour sum at one fragment ----------------------------------------------

def texture_step(d, vl, mode, pl, x, y, height, inv, rgba, point=False):
    """Texture the fragment at pixel (x, y) as the raster kernels do (texture_call, with the
    same arguments): ``pl`` its plane equations, ``inv`` 1/(1/w) there (1 for a point), ``mode``
    COLOR or PHONG, ``rgba`` its primary colour (4), or under GL_PHONG_WIN with a separate
    specular colour the 7 values the lit call gave; ``point``: a point's fragment (no level of
    detail: the point kernel's flat planes).  Returns (the colour, the story's account:
    None when the draw neither textures nor adds a secondary colour)."""
    t = d.textures
    ntex = t.n if t is not None else 0
    spec = SPEC_NONE
    if mode == PHONG and d.separate_specular:
        spec = SPEC_LIT
    elif mode == COLOR and vl[VARY.SPEC] >= 0:
        spec = SPEC_PLANE
    if ntex == 0 and spec == SPEC_NONE:
        return [float(v) for v in rgba[:4]], None
    tu, tf, texels = (t.tu, t.tf, t.texels) if ntex else NO_TEXTURES
    tex_row = 2 + int(vl[VARY.TEX]) if ntex else 2
    spec_row = 2 + int(vl[VARY.SPEC]) if spec == SPEC_PLANE else 2
    need_lod = bool(needs_lod(ntex, tu)) and not point
    tc = _quad_coords(pl, tex_row, ntex, int(x), int(y), int(height), need_lod)
    buf = np.zeros(7)
    buf[:len(rgba)] = rgba
    primary = [float(v) for v in buf[:4]]
    texture_call(np.ascontiguousarray(pl, np.float64), tex_row, ntex, need_lod, tu, tf, texels,
                 K.span_buffer(ntex, 1), int(x), int(y), int(height), spec, spec_row, float(inv),
                 buf)
    out = [float(v) for v in buf[:4]]
    info = {"primary": primary, "units": []}
    if spec == SPEC_PLANE:
        info["secondary"] = [float(at(pl[spec_row + c], x + 0.5, y + 0.5) * inv) for c in range(3)]
    elif spec == SPEC_LIT:
        info["secondary"] = [float(v) for v in rgba[4:7]]
    f32 = np.float32                # (the helpers' argument types as the kernels give them, so
    r, g, b, a = (f32(v) for v in primary)          # their compiled code comes from the cache)
    for k in range(ntex):
        unit = _unit(t, k, tc)
        unit["before"] = [float(r), float(g), float(b), float(a)]
        tr, tg, tb, ta = (f32(v) for v in unit.pop("_texel"))
        env = tf[k, K.TF_ENV_COLOR:K.TF_ENV_COLOR + 4]
        r, g, b, a = (f32(v) for v in K.tex_env(tu[k, K.TU_ENV], tu[k, K.TU_BASE], *env, r, g, b,
                                                a, tr, tg, tb, ta))
        unit["after"] = [float(r), float(g), float(b), float(a)]
        info["units"].append(unit)
    info["after"] = out
    return out, info


def _quad_coords(pl, tex_row, ntex, x, y, height, need_lod):
    """float32 (units, 4, 4): each packed unit's interpolated (s, t, r, q) at the fragment
    ([k, 0]) and, when a level of detail is computed, at the top-left, top-right and
    bottom-left pixels of its 2x2 quad in llvmpipe's y-down rows ([k, 1..3]) - the coordinates
    the sampler takes (softgl.fragment._texture: apply_textures' ``tc``), in the same float64
    arithmetic rounded to float32."""
    tc = np.zeros((max(ntex, 1), 4, 4), np.float32)
    points = [(x + 0.5, y + 0.5)]
    if need_lod:
        qx = x - (x & 1)                         # the quad's left column
        yd = height - 1 - y                      # the row, counted from the top
        ytl = height - 1 - (yd - (yd & 1))       # the quad's top row, in GL's rows
        points += [(qx + 0.5, ytl + 0.5), (qx + 1.5, ytl + 0.5), (qx + 0.5, ytl - 0.5)]
    pl = np.asarray(pl, np.float64)
    for j, (wx, wy) in enumerate(points):
        oow = pl[0, 0] + pl[0, 1] * wx + pl[0, 2] * wy
        inv = 1.0 / oow if oow != 0.0 else 0.0
        for k in range(ntex):
            for c in range(4):
                row = tex_row + 4 * k + c
                tc[k, j, c] = np.float32((pl[row, 0] + pl[row, 1] * wx + pl[row, 2] * wy) * inv)
    return tc


def _unit(t, k, tc):
    """What packed unit k did at the fragment: its coordinates, level of detail, level(s) and
    filter, and its texel (the sampler's own helpers, with texture_call's coordinates)."""
    tu, tf = t.tu, t.tf
    f32 = np.float32

    def project(c):
        return tuple(f32(v) for v in K._project(c))
    s, tt = project(tc[k, 0])
    rho = f32(0.0)
    lod_on = tu[k, K.TU_NEED_LOD] == 1              # (as apply_textures: a point's quad is tc's 0s)
    if lod_on:
        s0, t0 = project(tc[k, 1])
        s1, t1 = project(tc[k, 2])
        s2, t2 = project(tc[k, 3])
        rho = f32(K._rho(tu, k, s0, t0, s1, t1, s2, t2))
    texel = K.sample_unit(tu, tf, t.texels[k], k, s, tt, rho)
    dims = int(tu[k, K.TU_DIMS])
    unit = {"unit": int(t.units[k]), "target": "GL_TEXTURE_2D" if dims == 2 else "GL_TEXTURE_1D",
            "coords": [float(v) for v in tc[k, 0]],
            "st": [float(s), float(tt)] if dims == 2 else [float(s)],
            "base_format": BASE_FORMATS[tu[k, K.TU_BASE]],
            "wrap": [WRAPS[tu[k, K.TU_WRAP_S]]] + ([WRAPS[tu[k, K.TU_WRAP_T]]] if dims == 2 else []),
            "env": ENV_MODES[tu[k, K.TU_ENV]],
            "texel": [float(v) for v in texel], "_texel": texel}
    unit.update(_levels(tu, tf, k, rho if lod_on else None))
    if unit["env"] == "GL_BLEND":
        unit["env_color"] = [float(v) for v in tf[k, K.TF_ENV_COLOR:K.TF_ENV_COLOR + 4]]
    return unit


def _levels(tu, tf, k, rho):
    """Which level(s) and filter sample_unit takes for a quad of ``rho`` (None: no level of
    detail computed): {"lod", "minified", "filter", "levels": [[level, width, height,
    weight]...]}, following sample_unit's choices (lp_build_lod_selector)."""
    f32 = np.float32
    last = int(tu[k, K.TU_LAST])
    minf = int(tu[k, K.TU_MIN])
    mag = "GL_LINEAR" if tu[k, K.TU_MAG] == 1 else "GL_NEAREST"
    dims = int(tu[k, K.TU_DIMS])

    def size(level):
        return [int(level), int(tu[k, K.TU_LEVELS + 3 * level + 1]),
                int(tu[k, K.TU_LEVELS + 3 * level + 2])]
    if rho is None:
        return {"lod": None, "minified": None, "filter": MIN_FILTERS[minf] if minf == tu[k, K.TU_MAG]
                else mag, "levels": [size(0) + [1.0]]}
    rho2 = rho if dims == 2 else f32(rho * rho)
    adjust = tu[k, K.TU_LOD_ADJUST] == 1
    lod = f32(f32(K._fast_log2(rho2)) * f32(0.5))
    if adjust:
        lod = f32(lod + tf[k, K.TF_LOD_BIAS])
        lod = min(max(lod, tf[k, K.TF_MIN_LOD]), tf[k, K.TF_MAX_LOD])
        minify = bool(lod > 0)
    else:
        minify = bool(rho2 > 1) if dims == 2 else bool(rho > 1)
    out = {"lod": float(lod), "minified": minify}
    if not minify:
        out.update(filter=mag, levels=[size(0) + [1.0]])
        return out
    out["filter"] = MIN_FILTERS[minf]
    if minf <= K.MIN_LINEAR:
        out["levels"] = [size(0) + [1.0]]
    elif minf in (K.MIN_NEAREST_MIPMAP_NEAREST, K.MIN_LINEAR_MIPMAP_NEAREST):
        if adjust:
            level = int(np.floor(f32(lod + f32(0.5))))
        elif dims == 2:
            level = (int(K._exponent_bits(rho)) - 126) >> 1
        else:
            level = int(K._exponent_bits(f32(rho * f32(1.4142135)))) - 127
        out["levels"] = [size(min(max(level, 0), last)) + [1.0]]
    else:
        fl = f32(np.floor(lod))
        l0, frac = int(fl), f32(lod - fl)
        if l0 < 0:
            l0, frac = 0, f32(0.0)
        elif l0 >= last:
            l0, frac = last, f32(0.0)
        out["levels"] = [size(l0) + [float(1 - frac)]] + \
            ([size(l0 + 1) + [float(frac)]] if frac > 0 else [])
    return out


# --- the geometry of a recorded draw, as the stages make it -----------------------------------

class Group:
    """One launch of a raster kernel: what draw_triangles (or raster_points) would get."""


def replay_draw(entry):
    """The recorded Draw, with the lighting object as it was at the draw."""
    d = entry.d
    if entry.lighting is not None:
        d = copy.copy(d)
        d.lighting = entry.lighting
        d._model_cm = None
    return d


def _with_columns(verts, extra, extra_back):
    """verts with ``extra`` (N, E) appended to its varyings (``extra_back`` to the back
    ones)."""
    vary = np.hstack([np.broadcast_to(verts.vary, (len(extra), verts.vary.shape[1])), extra])
    back = None if verts.vary_back is None else np.hstack([verts.vary_back, extra_back])
    return Vertices(verts.pos_clip, verts.win, verts.fixed, verts.codes, verts.user, vary, back,
                    verts.vl)


def _parent(prims, out):
    """Per output triangle of clip.clip, its row in prims.index (clip.clip keeps it to
    itself: recomputed the same way)."""
    verts = prims.verts
    if out.verts is verts:
        return np.arange(len(out.index))
    n = len(verts.pos_clip)
    nuser = 0 if verts.user is None else verts.user.shape[1]
    attrs = np.zeros((n, 1)) if not nuser else np.hstack([np.zeros((n, 1)), verts.user])
    pos, _, _, parent = clip.triangles(verts.pos_clip, attrs, prims.index, verts.codes, nuser)
    if len(pos) != n:
        parent = parent[np.argsort(parent, kind="stable")]
    return parent


def build(entry, extra=None):
    """The groups a recorded draw rasterizes, with each vertex's batch row as the last varying
    column (and the columns ``extra(d, batch, verts) -> (front (N, E), back (N, E))`` before
    it, the back ones in the back varyings, for ctx.terms)."""
    d = replay_draw(entry)
    src = entry.batch
    batch = copy.copy(src)
    geo = Group()
    geo.d, geo.batch, geo.entry = d, batch, entry
    geo.groups = []
    with np.errstate(all="ignore"):
        if len(batch.pos_obj) == 0 or d.empty:
            return geo
        per_fragment = d.phong and batch.mode in assembly.TRIANGLE_MODES
        per_vertex_materials = d.lit and not per_fragment and bool(batch.materials)
        vertex.run(d, batch, d.lit and not per_fragment and not per_vertex_materials, True)
        if per_vertex_materials:
            vertex.light_reference(d, batch)
        verts = vertex.vertices(d, batch, per_fragment)
        n = len(batch.pos_obj)
        index = np.arange(n, dtype=np.float64)[:, None]
        front, back = extra(d, batch, verts) if extra is not None else (index[:, :0],) * 2
        verts = _with_columns(verts, np.hstack([front, index]), np.hstack([back, index]))
        geo.index_column = verts.vary.shape[1] - 1
        geo.per_fragment, geo.per_vertex_materials = per_fragment, per_vertex_materials
        lighting = d.lighting_state(len(batch.color) > 1, batch.materials[0] if
                                    batch.materials else None) if per_fragment else None
        geo.lighting = lighting
        for prims in assembly.assemble(d, batch, verts):
            out = clip.clip(d, prims)
            if out is None:
                continue
            if out.kind == POINTS:
                geo.groups.append(_points(d, out))
            elif out.kind == LINES:
                g = _lines(d, out, entry.height if hasattr(entry, "height") else None)
                if g is not None:
                    geo.groups.append(g)
            else:
                geo.groups.append(_triangles(d, prims, out, lighting))
    return geo


def _triangles(d, prims, out, lighting):
    g = Group()
    g.kind = "triangle"
    v = out.verts
    g.win, g.fixed, g.vl = v.win, v.fixed, v.vl
    g.vary = np.ascontiguousarray(v.vary)
    g.vary_back = g.vary if v.vary_back is None else np.ascontiguousarray(v.vary_back)
    g.tris, g.provoking = out.index, out.provoking
    g.polygon = out.polygon
    g.lighting = lighting
    if lighting is None:
        g.mode, g.use_flat, g.two_side, g.two_pass = COLOR, d.flat, v.vary_back is not None, False
    else:
        g.mode, g.use_flat, g.two_side, g.two_pass = PHONG, False, d.two_side, d.two_pass
    g.cull = d.cull if out.polygon else CULL_NONE
    g.offset = d.offset if out.polygon else (0.0, 0.0)
    g.fs, g.fsf = d.fs, d.fsf
    g.prims, g.out = prims, out
    g.parent = _parent(prims, out)
    g.orig = prims.index                          # the assembled triangles, before clipping
    g.n_orig = len(prims.verts.pos_clip)
    g.pos_clip = v.pos_clip
    g.orig_clip = prims.verts.pos_clip
    return g


def _lines(d, out, height):
    verts = out.verts
    a, b = out.index[:, 0], out.index[:, 1]
    wa = to_window(verts.pos_clip[a], d.viewport, d.depth_range)
    wb = to_window(verts.pos_clip[b], d.viewport, d.depth_range)
    ca, cb = verts.vary[a], verts.vary[b]
    k = ca.shape[1]
    # the weights of the two ends ride along as two more columns
    ca = np.hstack([ca, np.tile([1.0, 0.0], (len(ca), 1))])
    cb = np.hstack([cb, np.tile([0.0, 1.0], (len(cb), 1))])
    if d.line_stipple is not None:
        wa, wb, ca, cb = setup.stipple(wa, wb, ca, cb, out.resets, *d.line_stipple)
        if len(wa) == 0:
            return None
    g = Group()
    g.kind = "line"
    g.ends = (ca[:, :k], cb[:, :k])
    g.height = None
    g.wa, g.wb, g.ca, g.cb = wa, wb, ca, cb
    g.d = d
    g.vl = verts.vl
    g.fs = d.fs.copy()
    g.fs[FS.STIPPLE] = 0
    g.fsf = d.fsf
    g.mode, g.use_flat, g.two_side, g.two_pass = COLOR, False, False, False
    g.cull, g.offset, g.polygon = CULL_NONE, (0.0, 0.0), False
    g.lighting = None
    g.setup_done = False
    return g


def _line_setup(g, height):
    if not g.setup_done:
        win, fixed, vary, tris = setup.line_setup(g.wa, g.wb, g.ca, g.cb, g.d.line_width, height)
        g.win, g.fixed, g.vary, g.tris = win, fixed, vary, tris
        g.vary_back = vary
        g.provoking = tris[:, 0].copy()
        g.setup_done = True


def _points(d, out):
    g = Group()
    g.kind = "point"
    verts = out.verts
    g.index = out.index
    g.xyz = np.ascontiguousarray(verts.win[out.index, :3])
    g.vary = np.ascontiguousarray(np.broadcast_to(verts.vary, (len(verts.win), verts.vary.shape[1]))[out.index])
    g.vl = verts.vl
    g.size = d.point_size
    g.fs, g.fsf = d.fs, d.fsf
    g.lighting = None
    return g


def geometry(frame, entry):
    geo = frame.cache.get(entry.number)
    if geo is None:
        geo = frame.cache[entry.number] = build(entry)
        geo.height = frame.height
    return geo


# --- coverage and planes at one pixel ---------------------------------------------------------

def _owns(dx, dy):
    return (dy < 0) | ((dy == 0) & (dx > 0))


def _coverage_arrays(g, width, height):
    """Per triangle of group g: bounding box within the window, facing, culling."""
    if hasattr(g, "cov"):
        return g.cov
    t = g.tris
    f = g.fixed
    i0, i1, i2 = t[:, 0], t[:, 1], t[:, 2]
    ax, ay, bx, by, cx, cy = f[i0, 0], f[i0, 1], f[i1, 0], f[i1, 1], f[i2, 0], f[i2, 1]
    x0 = np.maximum(-((-np.minimum(ax, np.minimum(bx, cx))) >> SUBPIXEL_BITS), 0)
    y0 = np.maximum(-((-np.minimum(ay, np.minimum(by, cy))) >> SUBPIXEL_BITS), 0)
    x1 = np.minimum((np.maximum(ax, np.maximum(bx, cx)) >> SUBPIXEL_BITS) + 1, width)
    y1 = np.minimum((np.maximum(ay, np.maximum(by, cy)) >> SUBPIXEL_BITS) + 1, height)
    area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    w = g.win
    front = np.ones(len(t), bool)
    if g.cull != CULL_NONE or g.two_side:
        with np.errstate(all="ignore"):
            area_f = (w[i1, 0] - w[i0, 0]) * (w[i2, 1] - w[i0, 1]) - \
                (w[i2, 0] - w[i0, 0]) * (w[i1, 1] - w[i0, 1])
        front = (area_f > 0) == g.front_ccw
    culled = (g.cull == CULL_BOTH) | ((g.cull == CULL_FRONT) & front) | \
        ((g.cull == CULL_BACK) & ~front)
    g.cov = (x0, y0, x1, y1, area, front, culled)
    return g.cov


def covering(g, px, py, width, height):
    """Rows of g.tris whose coverage holds pixel centre (px, py), in order, with their facing
    (ignoring the clip rectangle, which the caller tests)."""
    x0, y0, x1, y1, area, front, culled = _coverage_arrays(g, width, height)
    cand = np.nonzero((x0 <= px) & (px < x1) & (y0 <= py) & (py < y1) & (area != 0) & ~culled)[0]
    if len(cand) == 0:
        return cand, front[cand]
    t = g.tris[cand]
    f = g.fixed
    i1 = np.where(area[cand, None] < 0, t[:, [0, 2, 1]], t)
    ax, ay = f[i1[:, 0], 0], f[i1[:, 0], 1]
    bx, by = f[i1[:, 1], 0], f[i1[:, 1], 1]
    cx, cy = f[i1[:, 2], 0], f[i1[:, 2], 1]
    fx, fy = np.int64(px) * SUBPIXEL, np.int64(py) * SUBPIXEL
    ok = np.ones(len(cand), bool)
    for (xa, ya, xb, yb) in ((ax, ay, bx, by), (bx, by, cx, cy), (cx, cy, ax, ay)):
        dx, dy = xb - xa, yb - ya
        E = dx * (fy - ya) - dy * (fx - xa)
        ok &= E >= 1 - _owns(dx, dy).astype(np.int64)
    return cand[ok], front[cand[ok]]


def _plane(v0, v1, v2, dx1, dy1, dx2, dy2, inv_area, fx0, fy0):
    dq1 = v1 - v0
    dq2 = v2 - v0
    dqdx = (dq1 * dy2 - dq2 * dy1) * inv_area
    dqdy = (dq2 * dx1 - dq1 * dx2) * inv_area
    return np.stack([v0 - dqdx * fx0 - dqdy * fy0, dqdx, dqdy], axis=-1)


def planes(g, t, back):
    """The kernel's plane equations of triangle t (rows: 1/w, depth, varyings) and its
    counter-clockwise vertices, computed with the kernel's operations in its order."""
    i0, i1, i2 = (int(v) for v in g.tris[t])
    f = g.fixed
    ax, ay, bx, by, cx, cy = (int(v) for v in (f[i0, 0], f[i0, 1], f[i1, 0], f[i1, 1],
                                                f[i2, 0], f[i2, 1]))
    if (bx - ax) * (cy - ay) - (cx - ax) * (by - ay) < 0:
        i1, i2 = i2, i1
        bx, cx, by, cy = cx, bx, cy, by
    inv_sub = 1.0 / SUBPIXEL
    fx0 = ax * inv_sub + 0.5
    fy0 = ay * inv_sub + 0.5
    dx1 = (bx - ax) * inv_sub
    dy1 = (by - ay) * inv_sub
    dx2 = (cx - ax) * inv_sub
    dy2 = (cy - ay) * inv_sub
    inv_area = 1.0 / (dx1 * dy2 - dx2 * dy1)
    w = g.win
    vary = g.vary_back if back and g.mode == COLOR else g.vary
    w0, w1, w2 = w[i0, 3], w[i1, 3], w[i2, 3]
    rows = [_plane(w0, w1, w2, dx1, dy1, dx2, dy2, inv_area, fx0, fy0)[None],
            _plane(w[i0, 2], w[i1, 2], w[i2, 2], dx1, dy1, dx2, dy2, inv_area, fx0, fy0)[None],
            _plane(vary[i0] * w0, vary[i1] * w1, vary[i2] * w2, dx1, dy1, dx2, dy2, inv_area,
                   fx0, fy0)]
    pl = np.ascontiguousarray(np.concatenate(rows, axis=0))
    factor, units = g.offset
    if factor != 0.0 or units != 0.0:
        m = max(abs(pl[1, 1]), abs(pl[1, 2]))
        pl[1, 0] += m * factor + units
    # the weights of the three vertices: the plane of each one's indicator (times its 1/w)
    ind = np.diag([w0, w1, w2])
    wpl = _plane(ind[0], ind[1], ind[2], dx1, dy1, dx2, dy2, inv_area, fx0, fy0)
    return pl, (i0, i1, i2), wpl


def at(pl, wx, wy):
    return (pl[..., 0] + pl[..., 1] * wx) + pl[..., 2] * wy


# --- the story of one pixel -------------------------------------------------------------------

def explain(frame, x, y):
    """The Story of window pixel (x, y) of a recorded frame."""
    for v, what, size in ((x, "x", frame.width), (y, "y", frame.height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise ExplainError(f"pixel {what} must be an int, got {type(v).__name__} {v!r}")
    if not (0 <= x < frame.width and 0 <= y < frame.height):
        raise ExplainError(f"pixel ({x}, {y}) is outside the {frame.width}x{frame.height} window"
                           f" (x 0..{frame.width - 1}, y 0..{frame.height - 1}, origin bottom-left)")
    x, y = int(x), int(y)
    base = frame.base
    px = Pixel(base[0][y, x], base[1][y, x], base[2][y, x])
    story = Story(frame, x, y)
    story.base = (list(px.color), px.depth, px.stencil)
    for e in frame.entries:
        if e.kind == "draw":
            _draw(frame, e, x, y, px, story)
        elif e.kind == "clear":
            _clear(frame, e, x, y, px, story)
        elif e.kind == "pixels":
            _pixels(e, x, y, px, story)
        elif e.kind == "stencil":
            _stencil(e, x, y, px, story)
        elif e.kind == "overwrite":
            x0, y0, x1, y1 = e.box
            if x0 <= x < x1 and y0 <= y < y1:
                before = list(px.color)
                px.color = [int(v) for v in e.block[y - y0, x - x0]]
                fr = Fragment(e, "overwrite", story)
                fr.written = px.color != before
                fr.result = list(px.color)
                story.fragments.append(fr)
    story.replayed = (list(px.color), px.depth, px.stencil)
    story.finish()
    return story


def _clear(frame, e, x, y, px, story):
    x0, y0, x1, y1 = e.box
    if not (x0 <= x < x1 and y0 <= y < y1):
        return
    fr = Fragment(e, "clear", story)
    fields = e.fields
    if not e.in_base:
        fb = Framebuffer(1, 1, **frame.bits)
        fb.color[0, 0] = px.color
        fb.depth[0, 0] = px.depth
        fb.stencil[0, 0] = px.stencil
        fb.clear((0, 0, 1, 1), **fields)
        px.color = [int(v) for v in fb.color[0, 0]]
        px.depth, px.stencil = int(fb.depth[0, 0]), int(fb.stencil[0, 0])
    else:
        px.color = [int(v) for v in frame.base[0][y, x]]
        px.depth, px.stencil = int(frame.base[1][y, x]), int(frame.base[2][y, x])
    fr.clear = fields
    fr.written = fields["color"] is not None
    if fields["color"] is not None:
        fr.color = [float(v) for v in fields["color"]]
    fr.depth = px.depth / DEPTH_MAX
    fr.result = list(px.color)
    fr.after = (px.depth, px.stencil)
    story.fragments.append(fr)


def _pixels(e, x, y, px, story):
    hits = np.nonzero((e.xs == x) & (e.ys == y))[0]
    if len(hits) == 0 or len(e.z) == 0 or len(e.rgba) == 0:
        return
    rect = e.rect
    for i in hits:
        fr = Fragment(e, "bitmap" if e.through == "glBitmap" else "pixels", story)
        fr.index = int(i)
        rgba = e.rgba[i if len(e.rgba) == len(e.xs) else 0]
        zf = float(e.z[i if len(e.z) == len(e.xs) else 0])
        fr.color = [float(v) for v in rgba]
        fr.depth = zf
        if not (rect[0] <= x < rect[2] and rect[1] <= y < rect[3]):
            fr.tests["scissor"] = False
        else:
            fragment_ops(px, z24(zf), rgba, e.fs, e.fsf, fr)
        fr.result = list(px.color)
        fr.after = (px.depth, px.stencil)
        story.fragments.append(fr)


def _stencil(e, x, y, px, story):
    hits = np.nonzero((e.xs == x) & (e.ys == y))[0]
    rect = e.rect
    for i in hits:
        if not (rect[0] <= x < rect[2] and rect[1] <= y < rect[3]):
            continue
        fr = Fragment(e, "stencil", story)
        m = e.writemask
        px.stencil = (px.stencil & ~m) | (int(e.values[i]) & m)
        fr.result = list(px.color)
        fr.after = (px.depth, px.stencil)
        story.fragments.append(fr)


def _full_rect(d, width, height):
    """The clip rectangle without the scissor box: fragments outside only it are scissored."""
    return setup.clip_rect(d.viewport, None, False, width, height)


def _draw(frame, e, x, y, px, story):
    geo = geometry(frame, e)
    d = geo.d
    W, H = frame.width, frame.height
    full = _full_rect(d, W, H)
    if not (full[0] <= x < full[2] and full[1] <= y < full[3]):
        return
    inside = bool(d.rect[0] <= x < d.rect[2] and d.rect[1] <= y < d.rect[3])
    for gi, g in enumerate(geo.groups):
        if g.kind == "point":
            _point_fragments(geo, g, x, y, px, story, inside)
            continue
        if g.kind == "line":
            _line_setup(g, H)
        g.front_ccw = d.front_ccw
        rows, fronts = covering(g, x, y, W, H)
        if len(rows) == 0:
            continue
        if g.two_pass and inside:
            _two_pass(geo, g, rows, fronts, x, y, px, story)
            continue
        for t, front in zip(rows, fronts):
            _triangle_fragment(geo, g, int(t), bool(front), x, y, px, story, inside)


def _shading(geo, g):
    d = geo.d
    if not d.lit:
        return "unlit"
    if g.kind == "triangle" and g.mode == PHONG:
        return "phong"
    return "flat" if d.flat else "smooth"


def _fragment_stipple_passes(g, x, y):
    fs = g.fs
    if fs[FS.STIPPLE] == 0:
        return True
    return (int(fs[FS.STIPPLE_ROWS + (y & 31)]) >> (31 - (x & 31))) & 1 != 0


def _triangle_fragment(geo, g, t, front, x, y, px, story, inside, two_pass=None):
    d = geo.d
    back = g.two_side and not front
    fr = Fragment(geo.entry, g.kind, story)
    fr.shading = _shading(geo, g)
    fr.face = "back" if not front else "front"
    fr.index = _prim_index(g, t)
    pl, corners, wpl = planes(g, t, back)
    wx, wy = x + 0.5, y + 0.5
    zf = at(pl[1], wx, wy)
    z = z24(zf)
    fr.depth = float(zf)
    if not inside:
        fr.tests["scissor"] = False
        fr.result = list(px.color)
        fr.after = (px.depth, px.stencil)
        story.fragments.append(fr)
        return
    if not _fragment_stipple_passes(g, x, y):
        fr.tests["stipple"] = False
        fr.result = list(px.color)
        fr.after = (px.depth, px.stencil)
        story.fragments.append(fr)
        return
    fs, fsf = g.fs, g.fsf
    vl = g.vl
    oow = at(pl[0], wx, wy)
    inv = 1.0 / oow if oow != 0.0 else 0.0
    weights = at(wpl, wx, wy) * inv
    rgba = np.empty(7 if g.mode == PHONG and d.separate_specular else 4)
    c0 = int(vl[VARY.COLOR])
    if g.mode == PHONG:
        lit_call(pl, vl, wx, wy, inv, back, *g.lighting, rgba)
    elif g.use_flat:
        src = g.vary_back if back else g.vary
        rgba[:] = src[g.provoking[t], c0:c0 + 4]
    else:
        k = 2 + c0
        rgba[:] = (pl[k:k + 4, 0] + pl[k:k + 4, 1] * wx + pl[k:k + 4, 2] * wy) * inv
    rgba, fr.texture = texture_step(d, vl, g.mode, pl, x, y, geo.height, inv, rgba)
    if fs[FS.FOG] != 0:
        fr.fog = _fog(rgba, at(pl[2 + int(vl[VARY.FOG])], wx, wy) * inv, fs, fsf)
    fr.color = list(rgba)
    fr.lighting = _lighting(geo, g, t, corners, weights, back, pl, wx, wy, inv)
    if two_pass is None:
        fragment_ops(px, z, rgba, fs, fsf, fr)
    else:
        two_pass(fr, z, rgba)
    fr.result = list(px.color)
    fr.after = (px.depth, px.stencil)
    story.fragments.append(fr)


def _two_pass(geo, g, rows, fronts, x, y, px, story):
    """GL_PHONG_WIN's visibility pass (depth only), then the winner shaded and written."""
    fs = g.fs
    func = int(fs[FS.DEPTH_FUNC])
    frags = []
    winner = None
    for t, front in zip(rows, fronts):
        def visibility(fr, z, rgba):
            passed = compare(func, z, px.depth)
            fr.tests.update(alpha=True, stencil=True, depth=passed)
            fr.checks["depth"] = (z, FUNCS[func], px.depth)
            if passed:
                px.depth = z
                fr.checks["depth_written"] = True
            fr.visible = passed
        _triangle_fragment(geo, g, int(t), bool(front), x, y, px, story, True, visibility)
        fr = story.fragments[-1]
        if fr.tests.get("stipple") is False:
            continue
        frags.append(fr)
        if fr.visible:
            winner = fr
    if winner is None:
        return
    for c in range(4):
        if fs[FS.MASK + c]:
            px.color[c] = unorm8(winner.color[c])
    winner.written = bool(any(fs[FS.MASK + c] for c in range(4)))
    winner.checks["shaded_after_visibility"] = True
    winner.result = list(px.color)
    for fr in frags:
        if fr is not winner:
            fr.checks["hidden_by_later"] = fr.visible and frags.index(fr) < frags.index(winner)


def _prim_index(g, t):
    if g.kind == "triangle":
        return int(g.parent[t])
    return int(t // 2)


def _point_fragments(geo, g, x, y, px, story, inside):
    lead = (g.size - 1) * 0.5
    X, Y = g.xyz[:, 0], g.xyz[:, 1]
    with np.errstate(all="ignore"):
        sx, sy = np.floor(X - lead), np.floor(Y - lead)
        hit = np.isfinite(X) & np.isfinite(Y) & (sx <= x) & (x < sx + g.size) & \
            (sy <= y) & (y < sy + g.size)
    for i in np.nonzero(hit)[0]:
        fr = Fragment(geo.entry, "point", story)
        fr.shading = _shading(geo, g)
        fr.index = int(i)
        zf = float(g.xyz[i, 2])
        fr.depth = zf
        if not inside:
            fr.tests["scissor"] = False
        else:
            c0 = int(g.vl[VARY.COLOR])
            rgba = [float(v) for v in g.vary[i, c0:c0 + 4]]
            if geo.d.textures is not None or g.vl[VARY.SPEC] >= 0:
                pl = np.zeros((2 + g.vary.shape[1], 3))    # as the point kernel: flat planes
                pl[0, 0] = 1.0
                pl[2:, 0] = g.vary[i]
                rgba, fr.texture = texture_step(geo.d, g.vl, COLOR, pl, x, y, geo.height, 1.0,
                                                np.array(rgba), point=True)
            if g.fs[FS.FOG] != 0:
                fr.fog = _fog(rgba, float(g.vary[i, int(g.vl[VARY.FOG])]), g.fs, g.fsf)
            fr.color = list(rgba)
            row = g.vary[i, geo.index_column]
            if geo.d.lit:
                fr.lighting = _vertex_lighting(geo, [int(row)], [1.0], False)
            fragment_ops(px, z24(zf), rgba, g.fs, g.fsf, fr)
        fr.result = list(px.color)
        fr.after = (px.depth, px.stencil)
        story.fragments.append(fr)


# --- lighting at the points it was evaluated ---------------------------------------------------

def _lighting(geo, g, t, corners, weights, back, pl, wx, wy, inv):
    d = geo.d
    if not d.lit:
        return None
    if g.kind == "triangle" and g.mode == PHONG:
        vl = g.vl
        e, n, c = (2 + int(vl[k]) for k in (VARY.EYE, VARY.NORMAL, VARY.COLOR))
        eye = at(pl[e:e + 3], wx, wy) * inv
        normal = at(pl[n:n + 3], wx, wy) * inv
        color = at(pl[c:c + 4], wx, wy) * inv
        lights, nlights, material, model = g.lighting
        mat = equation.materials(material, model, np.array([back]), color[None])
        terms = equation.evaluate(eye[None], normal[None], mat, lights, nlights, model,
                                  np.array([back]), renormalize=True)
        rows, w = _original_weights(geo, g, t, corners, weights)
        return _lighting_dict(geo, "fragment", w, [terms], rows)
    if g.kind == "line":
        piece = t // 2
        ends = [g.ends[0][piece, geo.index_column], g.ends[1][piece, geo.index_column]]
        if not all(float(v).is_integer() for v in ends):
            return None                      # a clipped or stippled piece: ends are not vertices
        rows = [int(v) for v in ends]
        k = g.vary.shape[1] - 2                # the ends' weights: the last two columns
        i0, i1, i2 = corners
        vary = g.vary
        w = [float(sum(weights[j] * vary[v, k + m] for j, v in enumerate(corners)))
             for m in range(2)]
        if d.flat:
            return _vertex_lighting(geo, [rows[1]], [1.0], back)
        return _vertex_lighting(geo, rows, w, back)
    if d.flat:
        row = int(g.vary[g.provoking[t], geo.index_column])
        return _vertex_lighting(geo, [row], [1.0], back)
    rows, w = _original_weights(geo, g, t, corners, weights)
    return _vertex_lighting(geo, rows, w, back)


def _original_weights(geo, g, t, corners, weights):
    """The fragment's weights on the vertices of the assembled (unclipped) triangle it comes
    from, in that triangle's vertex order."""
    orig = [int(v) for v in g.orig[g.parent[t]]]
    n = g.n_orig
    cv = [int(v) for v in corners]
    if all(v < n for v in cv):
        local = {v: float(w) for v, w in zip(cv, weights)}
        w = [local.get(v, 0.0) for v in orig]
    else:
        # clipped: each corner is a combination of the original vertices in clip space
        P = g.orig_clip[orig].T                        # (4, 3)
        Q = g.pos_clip[cv].T                           # (4, 3)
        A = np.linalg.lstsq(P, Q, rcond=None)[0]       # corner k = P @ A[:, k]
        w = [float(v) for v in A @ np.asarray(weights, np.float64)]
    rows = [int(g.orig_vary_index(v)) if hasattr(g, "orig_vary_index") else v for v in orig]
    return _batch_rows(geo, g, rows), w


def _batch_rows(geo, g, rows):
    """Rows of the assembled vertices -> rows of the batch (the index column)."""
    vary = g.prims.verts.vary
    return [int(vary[r, geo.index_column]) for r in rows]


def _vertex_lighting(geo, rows, weights, back):
    """The lighting equation at the batch's vertices ``rows``, as the vertex stage lit them."""
    d, batch = geo.d, geo.batch
    rows = np.asarray(rows, np.int64)
    eye = batch.pos_eye[rows]
    normal = batch.normal_eye[rows]
    color = np.broadcast_to(batch.color, (len(batch.pos_obj), 4))[rows]
    faces = np.full(len(rows), bool(back))
    lights, nlights, material, model = d.lighting_state(len(batch.color) > 1)
    if geo.per_vertex_materials:
        per_point = _per_vertex_materials(d, batch, rows)
        mat = equation.materials(material, model, faces, None, per_point)
    else:
        mat = equation.materials(material, model, faces, color)
    terms = equation.evaluate(eye, normal, mat, lights, nlights, model, faces)
    return _lighting_dict(geo, "vertices", weights, [terms], [int(r) for r in rows])


def _per_vertex_materials(d, batch, rows):
    lm = d.lighting
    n = len(batch.pos_obj)
    start, changes = batch.materials
    out = {}
    for name, mat, bit in (("front", start[0], C.GL_FRONT), ("back", start[1], C.GL_BACK)):
        m = reference.material_arrays(mat, changes, n, bit)
        if len(batch.color) > 1 and d.color_material:
            m = reference.apply_color_material(m, np.broadcast_to(batch.color, (n, 4)), lm, bit)
        out[name] = {k: (np.broadcast_to(v, (n,) + v.shape[1:])[rows] if v.shape[0] == n or
                         v.shape[0] == 1 else v) for k, v in m.items()}
    return out


def _lighting_dict(geo, where, weights, terms_list, rows):
    t = terms_list[0]
    lights = geo.entry.lights
    points = []
    for p in range(t.eye.shape[0]):
        ls = []
        for i in range(t.attenuation.shape[1]):
            dist = t.distance[p, i]
            cos = t.cos_spot[p, i]
            key = "R_dot_V" if t.phong else "N_dot_H"
            ls.append({"light": int(lights[i]) if i < len(lights) else i,
                       "distance": None if np.isnan(dist) else float(dist),
                       "attenuation": float(t.attenuation[p, i]), "spot": float(t.spot[p, i]),
                       "N_dot_L": float(t.n_dot_l[p, i]), key: float(t.n_dot_h[p, i]),
                       "ambient": [float(v) for v in t.ambient[p, i]],
                       "diffuse": [float(v) for v in t.diffuse[p, i]],
                       "specular": [float(v) for v in t.specular[p, i]],
                       "_cos_spot": None if np.isnan(cos) else float(cos),
                       "_cos_cutoff": float(t.cos_cutoff[i]),
                       "_spot_exponent": float(t.spot_exponent[i])})
        points.append({"normal": [float(v) for v in t.normal[p]],
                       "eye": [float(v) for v in t.eye[p]],
                       "emission": [float(v) for v in t.emission[p]],
                       "global_ambient": [float(v) for v in t.global_ambient[p]],
                       "lights": ls, "sum": [float(v) for v in t.sum[p]],
                       "clamped": [float(v) for v in t.clamped[p]],
                       "_vertex": rows[p] if where == "vertices" else None})
        if geo.d.separate_specular:
            # GL_SEPARATE_SPECULAR_COLOR: the specular terms are a second colour, each clamped
            spec = ((t.attenuation[p] * t.spot[p])[:, None] * t.specular[p]).sum(axis=0)
            points[-1]["primary"] = [float(v) for v in np.clip(t.sum[p, :3] - spec, 0, 1)] + \
                [float(t.clamped[p, 3])]
            points[-1]["secondary"] = [float(v) for v in np.clip(spec, 0, 1)]
    return {"where": where, "weights": [float(w) for w in weights], "points": points,
            "_vertices": rows}
