"""The lighting equation (2.14.1) term by term, in NumPy over points x lights: what ``softgl
explain`` shows at a vertex or a fragment, and what ``ctx.terms()`` paints.

It is softgl.lighting.reference's equation with every part kept apart: for each enabled light
the distance, the attenuation, the spot factor (with the angle to the spot axis), N.L, N.H (or
R.V under GL_PHONG_SOFTGL) and the ambient, diffuse and specular products; then

    sum = emission + global ambient + sum over lights of att * spot * (ambient + diffuse + specular)

and clamped = clamp(sum) (alpha: the diffuse alpha).  Mesa's choices are the reference's:
attenuation and spot cones for positional lights only, inside a cone when cos > cos(cutoff).

The lighting state comes as the kernels get it: the packed LIGHT / MATERIAL / MODEL arrays of a
draw (softgl.state.layout); materials may also be given per point (glMaterial between glBegin
and glEnd).
"""
import numpy as np

from ..state.layout import CM_AMBIENT, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR, LIGHT, MATERIAL, MODEL

PROPERTIES = ("ambient", "diffuse", "specular", "emission")
_CM = {"ambient": CM_AMBIENT, "diffuse": CM_DIFFUSE, "specular": CM_SPECULAR,
       "emission": CM_EMISSION}
_COLUMN = {"ambient": MATERIAL.AMBIENT, "diffuse": MATERIAL.DIFFUSE,
           "specular": MATERIAL.SPECULAR, "emission": MATERIAL.EMISSION}


def materials(material, model, back, color=None, per_point=None):
    """The material of each point's face, GL_COLOR_MATERIAL applied: a dict property -> (P, 4)
    (shininess (P,)).  ``material``: packed (2, MATERIAL.SIZE); ``back`` (P,) bool;
    ``color`` (P, 4): the colours colour material tracks (when the model's bits say so);
    ``per_point``: {"front"/"back": {property: (P, 4) / (P,)}} materials per point instead."""
    back = np.asarray(back, bool)
    n = back.shape[0]
    out = {}
    for key in PROPERTIES + ("shininess",):
        if per_point is not None:
            f = np.broadcast_to(per_point["front"][key], (n, 4) if key != "shininess" else (n,))
            b = np.broadcast_to(per_point["back"][key], f.shape)
            v = np.where(back[:, None] if f.ndim == 2 else back, b, f)
        elif key == "shininess":
            v = np.where(back, material[1, MATERIAL.SHININESS], material[0, MATERIAL.SHININESS])
        else:
            c = _COLUMN[key]
            v = np.where(back[:, None], material[1, c:c + 4], material[0, c:c + 4])
        out[key] = np.array(v, np.float64)
    cm = int(model[MODEL.COLOR_MATERIAL])
    faces = int(model[MODEL.COLOR_MATERIAL_FACES])
    if cm and color is not None:
        tracked = np.where(back, (faces & 2) != 0, (faces & 1) != 0)
        color = np.broadcast_to(np.asarray(color, np.float64), (n, 4))
        for key in PROPERTIES:
            if cm & _CM[key]:
                out[key] = np.where(tracked[:, None], color, out[key])
    return out


class Terms:
    """The equation's parts at P points for L lights (arrays; rgb unless said):
    emission, global_ambient (P, 3); distance, attenuation, spot, cos_spot, n_dot_l, n_dot_h
    (P, L; distance NaN for a directional light, cos_spot NaN for a light that is no spot);
    ambient, diffuse, specular (P, L, 3), not yet multiplied by attenuation * spot;
    alpha (P,); sum (P, 4) and clamped (P, 4).  phong: n_dot_h holds R.V."""

    def lights_total(self):
        """(P, L, 3): att * spot * (ambient + diffuse + specular) of each light."""
        k = (self.attenuation * self.spot)[..., None]
        return k * (self.ambient + self.diffuse + self.specular)


def evaluate(eye, normal, mat, lights, nlights, model, back, renormalize=False):
    """The equation at points with eye positions ``eye`` (P, 3) and normals ``normal`` (P, 3)
    (as the stage has them: a back face's normal is negated here), materials ``mat`` (from
    ``materials``), the packed ``lights`` (first ``nlights`` rows) and ``model``."""
    eye = np.asarray(eye, np.float64).reshape(-1, 3)
    n = np.array(normal, np.float64).reshape(-1, 3)
    back = np.broadcast_to(np.asarray(back, bool), (eye.shape[0],))
    if renormalize:
        length = np.linalg.norm(n, axis=1, keepdims=True)
        n = n / np.where(length > 0, length, 1.0)
    n = np.where(back[:, None], -n, n)
    lt = np.asarray(lights, np.float64)[:nlights]
    P = eye.shape[0]
    t = Terms()
    t.normal = n
    t.eye = eye
    t.phong = bool(model[MODEL.PHONG])
    t.emission = mat["emission"][:, :3]
    t.global_ambient = mat["ambient"][:, :3] * model[MODEL.AMBIENT:MODEL.AMBIENT + 3]
    positional = lt[:, LIGHT.POSITIONAL] != 0                              # (L,)
    pos = lt[:, LIGHT.POSITION:LIGHT.POSITION + 3]
    to_light = np.where(positional[None, :, None], pos[None] - eye[:, None], pos[None])
    dist = np.linalg.norm(to_light, axis=-1)                                # (P, L)
    L = np.where(positional[None, :, None],
                 to_light / np.where(dist > 0, dist, 1.0)[..., None], to_light)
    k = lt[:, LIGHT.ATTENUATION:LIGHT.ATTENUATION + 3]
    att = np.where(positional, 1.0 / (k[:, 0] + k[:, 1] * dist + k[:, 2] * dist * dist), 1.0)
    sd = lt[:, LIGHT.SPOT_DIRECTION:LIGHT.SPOT_DIRECTION + 3]
    cos = -np.einsum("plc,lc->pl", L, sd)
    is_spot = lt[:, LIGHT.SPOT] != 0
    inside = cos > lt[:, LIGHT.COS_CUTOFF]
    spot = np.where(is_spot, np.where(inside, np.power(np.maximum(cos, 0.0),
                                                       lt[:, LIGHT.SPOT_EXPONENT]), 0.0), 1.0)
    if model[MODEL.LOCAL_VIEWER]:
        length = np.linalg.norm(eye, axis=1, keepdims=True)
        E = np.where(length > 0, -eye / np.where(length > 0, length, 1.0), 0.0)[:, None, :]
    else:
        E = np.array([0.0, 0.0, 1.0])[None, None, :]
    ndl = np.einsum("pc,plc->pl", n, L)
    if t.phong:
        R = 2.0 * ndl[..., None] * n[:, None, :] - L
        s = np.einsum("plc,plc->pl", R, np.broadcast_to(E, R.shape))
    else:
        H = L + E
        hl = np.linalg.norm(H, axis=-1)
        s = np.where(hl > 0, np.einsum("pc,plc->pl", n, H) / np.where(hl > 0, hl, 1.0), 0.0)
    shin = mat["shininess"][:, None]
    f = np.where(ndl > 0, np.where(shin == 0, 1.0, np.power(np.maximum(s, 0.0), shin)), 0.0)
    t.distance = np.where(positional, dist, np.nan)
    t.attenuation = att
    t.spot = spot
    t.cos_spot = np.where(is_spot, cos, np.nan)
    t.cos_cutoff = lt[:, LIGHT.COS_CUTOFF]
    t.spot_exponent = lt[:, LIGHT.SPOT_EXPONENT]
    t.is_spot = is_spot
    t.n_dot_l = ndl
    t.n_dot_h = s
    t.ambient = mat["ambient"][:, None, :3] * lt[None, :, LIGHT.AMBIENT:LIGHT.AMBIENT + 3]
    t.diffuse = (np.maximum(ndl, 0.0)[..., None] * mat["diffuse"][:, None, :3] *
                 lt[None, :, LIGHT.DIFFUSE:LIGHT.DIFFUSE + 3])
    t.specular = f[..., None] * mat["specular"][:, None, :3] * \
        lt[None, :, LIGHT.SPECULAR:LIGHT.SPECULAR + 3]
    t.alpha = mat["diffuse"][:, 3]
    total = t.emission + t.global_ambient + (t.lights_total().sum(axis=1) if nlights
                                             else np.zeros((P, 3)))
    t.sum = np.concatenate([total, t.alpha[:, None]], axis=1)
    t.clamped = np.clip(t.sum, 0.0, 1.0)
    return t
