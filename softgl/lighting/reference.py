"""The lighting equation (2.14.1) in NumPy over all vertices x enabled lights of a draw: the
reference the Numba equation (softgl.lighting._equation) is tested against, and the path for
per-vertex materials (glMaterial between glBegin and glEnd).

The enabled lights arrive as softgl.lighting.pack.PackedLights; materials per vertex as (N, 4)
arrays, or (1, 4) when uniform, and broadcast.

Where Mesa (ffvertex_prog.c) makes a choice the spec leaves open, this follows Mesa:
- attenuation and the spot cone apply to positional lights only (w != 0);
- a vertex is inside a spot cone when the cosine is strictly greater than cos(cutoff);
- eye coordinates of the vertex are used without dividing by their w.
"""
import numpy as np

from .. import constants as C
from ..geometry.matrices import apply

MATERIAL_KEYS = ("ambient", "diffuse", "specular", "emission", "shininess")


def _unit(v):
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(length > 0, length, 1.0)


def geometry(pos_eye, lights):
    """Per vertex and light: unit vector to the light L (N, L, 3), and att * spot (N, L)."""
    v = pos_eye[:, None, :3]                                  # (N, 1, 3)
    to_light = np.where(lights.positional[None, :, None], lights.position[None] - v,
                        lights.direction[None])
    dist = np.linalg.norm(to_light, axis=-1)
    L = to_light / np.where(dist > 0, dist, 1.0)[..., None]
    k = lights.attenuation
    att = np.where(lights.positional, 1.0 / (k[:, 0] + k[:, 1] * dist + k[:, 2] * dist * dist), 1.0)
    cos = -np.einsum("nlc,lc->nl", L, lights.spot_direction)
    spot = np.where(cos > lights.cos_cutoff, np.power(np.maximum(cos, 0.0), lights.spot_exponent), 0.0)
    att = att * np.where(lights.spot, spot, 1.0)
    return L, att


def eye_vector(pos_eye, local_viewer):
    """Unit vector towards the eye: (0, 0, 1) for an infinite viewer."""
    if local_viewer:
        return _unit(-pos_eye[:, :3])[:, None, :]             # (N, 1, 3)
    return np.array([0.0, 0.0, 1.0])[None, None, :]


def shade(normal, L, att, E, material, lights):
    """The lighting equation for unit-or-not normals (N, 3) and one face's material."""
    ndl = np.einsum("nc,nlc->nl", normal, L)
    if lights.phong:
        R = 2.0 * ndl[..., None] * normal[:, None, :] - L
        s = np.einsum("nlc,nlc->nl", R, np.broadcast_to(E, R.shape))
    else:
        H = _unit(L + E)
        s = np.einsum("nc,nlc->nl", normal, H)
    shin = np.asarray(material["shininess"], np.float64).reshape(-1, 1)
    spec = np.where(ndl > 0, np.power(np.maximum(s, 0.0), shin), 0.0)     # f_i; x^0 = 1
    diff = np.maximum(ndl, 0.0)
    amb_m, dif_m, spc_m = material["ambient"], material["diffuse"], material["specular"]
    color = material["emission"] + amb_m * lights.model_ambient
    if lights.count:
        color = color + amb_m * apply(lights.ambient.T, att) + \
            dif_m * apply(lights.diffuse.T, att * diff) + spc_m * apply(lights.specular.T, att * spec)
    color = np.broadcast_to(color, (normal.shape[0], 4)).copy()
    color[:, 3] = np.broadcast_to(dif_m[:, 3], (normal.shape[0],))  # alpha: the diffuse alpha
    return np.clip(color, 0.0, 1.0)


def light_vertices(pos_eye, normal_eye, front, back, lights):
    """Lit colours (N, 4) for the front material, and for the back one (with -n) when given."""
    if lights.count == 0:
        L = np.zeros((len(pos_eye), 0, 3))
        att = np.zeros((len(pos_eye), 0))
    else:
        L, att = geometry(pos_eye, lights)
    E = eye_vector(pos_eye, lights.local_viewer)
    f = shade(normal_eye, L, att, E, front, lights)
    b = shade(-normal_eye, L, att, E, back, lights) if back is not None else None
    return f, b


def material_arrays(start, changes, n, face_bit):
    """Per-vertex material properties of one face.

    start: the Material in force at the first vertex; changes: glMaterial calls made between
    glBegin and glEnd as (first vertex, face, {property: value}); face_bit: which face this is
    (C.GL_FRONT or C.GL_BACK).  Returns {property: (1, 4) or (N, 4) array} ((1,) / (N,) for
    shininess): uniform properties stay one row and broadcast."""
    out = {}
    for key in MATERIAL_KEYS:
        value = np.atleast_1d(np.asarray(getattr(start, key), np.float64))
        touched = [(k, u[key]) for k, face, u in changes
                   if key in u and face in (face_bit, C.GL_FRONT_AND_BACK)]
        if not touched:
            out[key] = value[None, :] if key != "shininess" else value
            continue
        arr = np.repeat(value[None, :], n, axis=0)
        for k, v in touched:
            arr[k:] = v
        out[key] = arr if key != "shininess" else arr[:, 0]
    return out


def apply_color_material(material, colors, lighting, face_bit):
    """GL_COLOR_MATERIAL: the vertex colours replace the tracked properties of this face."""
    if lighting.color_material_face not in (face_bit, C.GL_FRONT_AND_BACK):
        return material
    material = dict(material)
    for prop in lighting.color_material_properties():
        material[prop] = colors
    return material
