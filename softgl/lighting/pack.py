"""The lighting state packed once per draw for the lighting equation (softgl.lighting._equation):
the enabled lights, the materials and the light model, in the layouts LIGHT, MATERIAL and MODEL
of softgl.state.layout."""
import numpy as np

from .. import constants as C
from ..state.layout import CM_AMBIENT, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR, LIGHT, MATERIAL, MODEL
from ..state.limits import MAX_LIGHTS


class PackedLights:
    """The enabled lights as arrays of shape (L, ...), derived once per draw."""

    def __init__(self, lighting, enabled):
        lights = [lt for i, lt in enumerate(lighting.lights) if enabled[C.GL_LIGHT0 + i]]
        self.count = len(lights)

        def f(attr, size):
            return np.array([getattr(lt, attr) for lt in lights], np.float64).reshape(len(lights), size)
        self.ambient, self.diffuse, self.specular = f("ambient", 4), f("diffuse", 4), f("specular", 4)
        pos = f("position", 4)
        self.positional = pos[:, 3] != 0
        w = np.where(self.positional, pos[:, 3], 1.0)
        self.position = pos[:, :3] / w[:, None]                 # positional: a point
        norm = np.linalg.norm(pos[:, :3], axis=1)
        self.direction = pos[:, :3] / np.where(norm > 0, norm, 1.0)[:, None]   # directional: L
        d = f("spot_direction", 3)
        dn = np.linalg.norm(d, axis=1)
        self.spot_direction = d / np.where(dn > 0, dn, 1.0)[:, None]
        cutoff = f("spot_cutoff", 1)[:, 0]
        self.spot = self.positional & (cutoff != 180.0)
        self.cos_cutoff = np.cos(np.radians(np.where(cutoff == 180.0, 0.0, cutoff)))
        self.spot_exponent = f("spot_exponent", 1)[:, 0]
        self.attenuation = f("attenuation", 3)
        self.model_ambient = np.array(lighting.model_ambient, np.float64)
        self.local_viewer = lighting.local_viewer
        self.phong = lighting.specular_model == C.GL_PHONG_SOFTGL


def pack(lights):
    """-> (lights (MAX_LIGHTS, LIGHT.SIZE), count, model (MODEL.SIZE,)) for the PackedLights
    ``lights``.  The colour-material bits are left 0 (see with_color_material); the materials
    are packed by packed_materials."""
    packed = np.zeros((MAX_LIGHTS, LIGHT.SIZE))
    n = lights.count
    packed[:n, LIGHT.POSITION:LIGHT.POSITION + 3] = np.where(lights.positional[:, None],
                                                             lights.position, lights.direction)
    packed[:n, LIGHT.POSITIONAL] = lights.positional
    packed[:n, LIGHT.SPOT_DIRECTION:LIGHT.SPOT_DIRECTION + 3] = lights.spot_direction
    packed[:n, LIGHT.COS_CUTOFF] = lights.cos_cutoff
    packed[:n, LIGHT.SPOT_EXPONENT] = lights.spot_exponent
    packed[:n, LIGHT.SPOT] = lights.spot
    packed[:n, LIGHT.ATTENUATION:LIGHT.ATTENUATION + 3] = lights.attenuation
    packed[:n, LIGHT.AMBIENT:LIGHT.AMBIENT + 4] = lights.ambient
    packed[:n, LIGHT.DIFFUSE:LIGHT.DIFFUSE + 4] = lights.diffuse
    packed[:n, LIGHT.SPECULAR:LIGHT.SPECULAR + 4] = lights.specular
    model = np.zeros(MODEL.SIZE)
    model[MODEL.AMBIENT:MODEL.AMBIENT + 4] = lights.model_ambient
    model[MODEL.LOCAL_VIEWER] = lights.local_viewer
    model[MODEL.PHONG] = lights.phong
    return packed, n, model


_CM_BITS = {"ambient": CM_AMBIENT, "diffuse": CM_DIFFUSE, "specular": CM_SPECULAR,
            "emission": CM_EMISSION}


def with_color_material(model, lighting):
    """A copy of ``model`` with GL_COLOR_MATERIAL's property and face bits set: the draw's
    varying colours replace the tracked material properties per vertex."""
    model = model.copy()
    model[MODEL.COLOR_MATERIAL] = sum(_CM_BITS[p] for p in lighting.color_material_properties())
    face = lighting.color_material_face
    model[MODEL.COLOR_MATERIAL_FACES] = \
        (1 if face in (C.GL_FRONT, C.GL_FRONT_AND_BACK) else 0) | \
        (2 if face in (C.GL_BACK, C.GL_FRONT_AND_BACK) else 0)
    return model


# --- the packed state, cached on its values --------------------------------------------------
# Programs change the material and the matrices between draws far more often than the lights:
# the lights and the materials are each packed once per distinct value (the key is the values
# themselves, so a cache hit is always right), and the arrays are shared by the draws, which
# only read them.  (They are not marked read-only: Numba would compile every kernel again for
# read-only arrays.)

def _values(v):
    """A parameter as a hashable tuple of floats (state stores tuples or small arrays)."""
    return v if type(v) is tuple else tuple(np.ravel(v).tolist())


def lights_key(lighting, enabled):
    """Everything PackedLights reads: the enabled lights' parameters and the light model."""
    return (tuple((i, _values(lt.ambient), _values(lt.diffuse), _values(lt.specular),
                   _values(lt.position), _values(lt.spot_direction), float(lt.spot_exponent),
                   float(lt.spot_cutoff), _values(lt.attenuation))
                  for i, lt in enumerate(lighting.lights) if enabled[C.GL_LIGHT0 + i]),
            _values(lighting.model_ambient), bool(lighting.local_viewer),
            lighting.specular_model)


_LIGHTS, _MATERIALS = {}, {}
_CACHE_SIZE = 256


def packed_lights(lighting, enabled):
    """(PackedLights, lights array, count, model array) for the current lights and light model,
    packed once per distinct value."""
    key = lights_key(lighting, enabled)
    hit = _LIGHTS.get(key)
    if hit is None:
        lights = PackedLights(lighting, enabled)
        packed, n, model = pack(lights)
        hit = (lights, packed, n, model)
        if len(_LIGHTS) >= _CACHE_SIZE:
            _LIGHTS.clear()
        _LIGHTS[key] = hit
    return hit


def packed_materials(front, back):
    """The (2, MATERIAL.SIZE) array of the front and back materials, packed once per distinct
    value."""
    key = (_material_key(front), _material_key(back))
    hit = _MATERIALS.get(key)
    if hit is None:
        hit = np.zeros((2, MATERIAL.SIZE))
        for f, (ambient, diffuse, specular, emission, shininess) in enumerate(key):
            hit[f, MATERIAL.AMBIENT:MATERIAL.AMBIENT + 4] = ambient
            hit[f, MATERIAL.DIFFUSE:MATERIAL.DIFFUSE + 4] = diffuse
            hit[f, MATERIAL.SPECULAR:MATERIAL.SPECULAR + 4] = specular
            hit[f, MATERIAL.EMISSION:MATERIAL.EMISSION + 4] = emission
            hit[f, MATERIAL.SHININESS] = shininess
        if len(_MATERIALS) >= _CACHE_SIZE:
            _MATERIALS.clear()
        _MATERIALS[key] = hit
    return hit


def _material_key(m):
    a, d, s, e = m.ambient, m.diffuse, m.specular, m.emission
    if type(a) is tuple and type(d) is tuple and type(s) is tuple and type(e) is tuple:
        return (a, d, s, e, float(m.shininess))        # (the common case, without calls)
    return (_values(a), _values(d), _values(s), _values(e), float(m.shininess))
