"""Pack the lighting state for per-fragment shading, once per draw."""
import numpy as np

from .. import constants as C
from . import _shading as K


def pack(lighting, packed_lights, materials):
    """-> (lights (8, LIGHT_COLS), count, material (2, MAT_COLS), model (MODEL_COLS,)).

    packed_lights: softgl.vertex.lighting.PackedLights of the draw; materials: the (front, back)
    Material objects in force."""
    pl = packed_lights
    lights = np.zeros((8, K.LIGHT_COLS))
    n = pl.count
    lights[:n, 0:3] = np.where(pl.positional[:, None], pl.position, pl.direction)
    lights[:n, 3] = pl.positional
    lights[:n, 4:7] = pl.spot_direction
    lights[:n, 7] = pl.cos_cutoff
    lights[:n, 8] = pl.spot_exponent
    lights[:n, 9] = pl.spot
    lights[:n, 10:13] = pl.attenuation
    lights[:n, 13:17] = pl.ambient
    lights[:n, 17:21] = pl.diffuse
    lights[:n, 21:25] = pl.specular
    material = np.zeros((2, K.MAT_COLS))
    for f, m in enumerate(materials):
        material[f] = [*m.ambient, *m.diffuse, *m.specular, *m.emission, m.shininess]
    model = np.zeros(K.MODEL_COLS)
    model[0:4] = pl.model_ambient
    model[4] = pl.local_viewer
    model[5] = pl.phong
    model[6] = lighting.two_side
    return lights, n, material, model


def color_material_bits(lighting, enabled):
    """(property bits, face bits) of GL_COLOR_MATERIAL for the model array."""
    if not enabled:
        return 0, 0
    bits = {"ambient": 1, "diffuse": 2, "specular": 4, "emission": 8}
    props = sum(bits[p] for p in lighting.color_material_properties())
    face = lighting.color_material_face
    faces = (1 if face in (C.GL_FRONT, C.GL_FRONT_AND_BACK) else 0) | \
        (2 if face in (C.GL_BACK, C.GL_FRONT_AND_BACK) else 0)
    return props, faces
