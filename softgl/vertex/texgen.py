"""Texture coordinates per vertex (2.11.4 texgen, 2.11.2 the texture matrix), in NumPy over all
vertices of a draw, as Mesa's fixed-function vertex program computes them (ffvertex_prog.c;
shared/texture-rules.md 8): only for the units a draw textures with (an enabled unit with a
complete texture), in packed-slot order; texgen first, then the unit's texture matrix (skipped
when it is the identity).  The result is four varying columns (s, t, r, q) per packed unit.
"""
import numpy as np

from .. import constants as C
from ..geometry.matrices import apply
from ..state.texture import COORDS, GEN_CAPS


class UnitVertexState:
    """What the vertex stage needs of one packed texture unit: the GL unit ``unit``; ``gen``
    per coordinate s, t, r, q: None (no texgen) or (mode, plane (4,)) with the eye plane as
    glTexGen stored it (already times the inverse modelview of that moment); ``matrix``: the
    texture matrix (4, 4), or None for the identity; ``current``: the unit's current texture
    coordinates (1, 4), for a draw that carries none."""

    __slots__ = ("unit", "gen", "matrix", "current")

    def __init__(self, unit, gen, matrix, current):
        self.unit, self.gen, self.matrix, self.current = unit, gen, matrix, current

    def __repr__(self):
        modes = [None if g is None else g[0] for g in self.gen]
        return (f"UnitVertexState(unit={self.unit}, gen={modes}, "
                f"matrix={'identity' if self.matrix is None else 'set'})")


_IDENTITY = np.eye(4)


def pack(st, units):
    """The vertex state of the packed units ``units`` (GL unit numbers in slot order)."""
    tex = st.texture
    out = []
    for u in units:
        unit = tex.units[u]
        gen = []
        for cap, coord in zip(GEN_CAPS, COORDS):
            if not tex.unit_enabled(st, u, cap):
                gen.append(None)
                continue
            mode = unit.gen_mode[coord]
            plane = unit.object_plane[coord] if mode == C.GL_OBJECT_LINEAR else \
                unit.eye_plane[coord]
            gen.append((mode, np.array(plane, np.float64)))
        m = tex.unit_stack(st, u).top
        matrix = None if np.array_equal(m, _IDENTITY) else np.array(m, np.float64)
        out.append(UnitVertexState(u, tuple(gen), matrix,
                                   np.array([unit.texcoord], np.float64)))
    return out


def _sphere_map(pos_eye, normal_eye):
    """GL_SPHERE_MAP's (s, t) (2.11.4; Mesa's build_sphere_texgen): u the unit vector to the
    vertex, r its reflection about the eye normal (as it comes: not renormalized unless
    GL_NORMALIZE), m' = 0.5 / |r + (0, 0, 1)|."""
    length = np.sqrt((pos_eye * pos_eye).sum(axis=1, keepdims=True))
    u = pos_eye / np.where(length > 0, length, 1.0)
    ndu = (normal_eye * u).sum(axis=1, keepdims=True)
    r = u - 2.0 * ndu * normal_eye
    m = r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2
    inv = 0.5 / np.sqrt(np.where(m > 0, m, 1.0))
    return r[:, 0] * inv + 0.5, r[:, 1] * inv + 0.5


def texcoords(d, batch):
    """(N, 4 * n) float64: the (s, t, r, q) of every vertex of ``batch`` for each of the draw's
    n packed units (d.tex_units), or None when the draw textures nothing."""
    units = d.tex_units
    if not units:
        return None
    n = len(batch.pos_obj)
    pos_obj = np.asarray(batch.pos_obj, np.float64)
    given = getattr(batch, "texcoord", None)
    modes = {g[0] for tv in units for g in tv.gen if g is not None}
    pos_eye = normal_eye = None
    if modes & {C.GL_EYE_LINEAR, C.GL_SPHERE_MAP}:
        pos_eye = apply(d.eye_from_object, pos_obj)
    if C.GL_SPHERE_MAP in modes:
        normal_eye = apply(d.normal_matrix, np.broadcast_to(np.asarray(batch.normal, np.float64),
                                                            (n, 3)))
        if d.normalize:
            length = np.linalg.norm(normal_eye, axis=1, keepdims=True)
            normal_eye = normal_eye / np.where(length > 0, length, 1.0)
        elif d.rescale:
            normal_eye = normal_eye * d.rescale
    out = np.empty((n, 4 * len(units)))
    for k, tv in enumerate(units):
        tc = out[:, 4 * k:4 * k + 4]
        src = given[tv.unit] if given is not None and tv.unit < len(given) else None
        tc[:] = tv.current if src is None else src
        sphere = None
        for i, g in enumerate(tv.gen):
            if g is None:
                continue
            mode, plane = g
            if mode == C.GL_OBJECT_LINEAR:
                tc[:, i] = pos_obj @ plane
            elif mode == C.GL_EYE_LINEAR:
                tc[:, i] = pos_eye @ plane
            elif i < 2:                              # GL_SPHERE_MAP (s and t only)
                if sphere is None:
                    sphere = _sphere_map(pos_eye[:, :3], normal_eye)
                tc[:, i] = sphere[i]
        if tv.matrix is not None:
            tc[:] = apply(tv.matrix, tc.copy())
    return out
