"""Raw lighting state (GL_LIGHTING_BIT): lights, light model, materials, colour material.

Positions and spot directions are stored in eye coordinates, transformed by the modelview
current when glLight was called (2.14.1).  Defaults are table 2.10 of the spec.
"""
from .. import constants as C
from .limits import MAX_LIGHTS


class Light:
    def __init__(self, index):
        white = (1.0, 1.0, 1.0, 1.0)
        black = (0.0, 0.0, 0.0, 1.0)
        self.ambient = (0.0, 0.0, 0.0, 1.0)
        self.diffuse = white if index == 0 else black
        self.specular = white if index == 0 else black
        self.position = (0.0, 0.0, 1.0, 0.0)        # eye space
        self.spot_direction = (0.0, 0.0, -1.0)      # eye space
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.attenuation = (1.0, 0.0, 0.0)          # constant, linear, quadratic


class Material:
    def __init__(self):
        self.ambient = (0.2, 0.2, 0.2, 1.0)
        self.diffuse = (0.8, 0.8, 0.8, 1.0)
        self.specular = (0.0, 0.0, 0.0, 1.0)
        self.emission = (0.0, 0.0, 0.0, 1.0)
        self.shininess = 0.0

    def copy(self):
        m = Material()
        m.__dict__.update(self.__dict__)
        return m


MATERIAL_PROPERTIES = {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse", C.GL_SPECULAR: "specular",
                       C.GL_EMISSION: "emission", C.GL_SHININESS: "shininess"}


class Lighting:
    def __init__(self):
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.model_ambient = (0.2, 0.2, 0.2, 1.0)
        self.local_viewer = False
        self.two_side = False
        self.specular_model = C.GL_BLINN_SOFTGL
        self.color_control = C.GL_SINGLE_COLOR     # GL_LIGHT_MODEL_COLOR_CONTROL (GL 1.2)
        self.front = Material()
        self.back = Material()
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_mode = C.GL_AMBIENT_AND_DIFFUSE

    def materials(self, face):
        """The Material objects a face token names."""
        return {C.GL_FRONT: (self.front,), C.GL_BACK: (self.back,),
                C.GL_FRONT_AND_BACK: (self.front, self.back)}[face]

    def track_color(self, color):
        """GL_COLOR_MATERIAL: ``color`` written into the tracked properties of the tracked
        faces."""
        for m in self.materials(self.color_material_face):
            for prop in self.color_material_properties():
                setattr(m, prop, tuple(color))

    def color_material_properties(self):
        """Names of the material properties GL_COLOR_MATERIAL replaces."""
        mode = self.color_material_mode
        return ("ambient", "diffuse") if mode == C.GL_AMBIENT_AND_DIFFUSE else \
            (MATERIAL_PROPERTIES[mode],)
