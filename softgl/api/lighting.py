"""Lighting entry points (2.14): glLight*, glLightModel*, glMaterial*, glColorMaterial, and
their queries.  glMaterial is allowed between glBegin and glEnd, where it applies to the
vertices that follow; glLight and glLightModel are not (GL_INVALID_OPERATION)."""
import math

import numpy as np

from .. import constants as C
from ..state import MAX_LIGHTS
from ..state.lighting import MATERIAL_PROPERTIES
from . import query
from ._entry import as_enum, as_vector, entry, reject

_COLOR_PARAMS = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR)


def _color_or_vector(values, n, is_color):
    """The parameter vector; an RGB colour given for an RGBA one gets alpha 1 (programs pass
    GLfloat_3 colours to PyOpenGL, where GL reads a fourth value from beyond the array)."""
    if is_color and n == 4:
        try:
            a = np.asarray(values, np.float64).reshape(-1)
        except (TypeError, ValueError):
            a = None
        if a is not None and a.size == 3:
            return np.append(a, 1.0)
    return as_vector(values, n, "params")


_LIGHT_SCALARS = (C.GL_SPOT_EXPONENT, C.GL_SPOT_CUTOFF, C.GL_CONSTANT_ATTENUATION,
                  C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION)
_LIGHT_SIZES = {C.GL_AMBIENT: 4, C.GL_DIFFUSE: 4, C.GL_SPECULAR: 4, C.GL_POSITION: 4,
                C.GL_SPOT_DIRECTION: 3, **{p: 1 for p in _LIGHT_SCALARS}}
_FACES = (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK)
_MATERIAL_SIZES = {C.GL_AMBIENT: 4, C.GL_DIFFUSE: 4, C.GL_SPECULAR: 4, C.GL_EMISSION: 4,
                   C.GL_AMBIENT_AND_DIFFUSE: 4, C.GL_SHININESS: 1, C.GL_COLOR_INDEXES: 3}
_COLOR_MATERIAL_MODES = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_EMISSION,
                         C.GL_AMBIENT_AND_DIFFUSE)


def _int_color(v):
    """glLightiv/glMaterialiv colours: the integer range maps linearly onto [-1, 1]."""
    return (2.0 * v + 1.0) / 4294967295.0


def _light(ctx, light):
    i = as_enum(light, "light") - C.GL_LIGHT0
    if not 0 <= i < MAX_LIGHTS:
        reject(C.GL_INVALID_ENUM)
    return ctx.state.lighting.lights[i]


def _scalar(values):
    v = float(values[0])
    if not math.isfinite(v):
        reject(C.GL_INVALID_VALUE)
    return v


def _set_light(ctx, light, pname, values, integer):
    lt = _light(ctx, light)
    pname = as_enum(pname, "pname")
    if pname not in _LIGHT_SIZES:
        reject(C.GL_INVALID_ENUM)
    v = _color_or_vector(values, _LIGHT_SIZES[pname], pname in _COLOR_PARAMS)
    if integer and pname in _COLOR_PARAMS:
        v = _int_color(v)
    mv = ctx.state.eye_from_object
    if pname in _COLOR_PARAMS:
        setattr(lt, {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse",
                     C.GL_SPECULAR: "specular"}[pname], tuple(v.tolist()))
    elif pname == C.GL_POSITION:
        with np.errstate(all="ignore"):
            lt.position = tuple((mv @ v).tolist())        # the modelview current at the call
    elif pname == C.GL_SPOT_DIRECTION:
        with np.errstate(all="ignore"):
            lt.spot_direction = tuple((mv[:3, :3] @ v).tolist())  # upper-left 3x3 only
    elif pname == C.GL_SPOT_EXPONENT:
        e = _scalar(v)
        if not 0 <= e <= 128:
            reject(C.GL_INVALID_VALUE)
        lt.spot_exponent = e
    elif pname == C.GL_SPOT_CUTOFF:
        c = _scalar(v)
        if not (0 <= c <= 90 or c == 180):
            reject(C.GL_INVALID_VALUE)
        lt.spot_cutoff = c
    else:
        a = _scalar(v)
        if a < 0:
            reject(C.GL_INVALID_VALUE)
        k = {C.GL_CONSTANT_ATTENUATION: 0, C.GL_LINEAR_ATTENUATION: 1,
             C.GL_QUADRATIC_ATTENUATION: 2}[pname]
        att = list(lt.attenuation)
        att[k] = a
        lt.attenuation = tuple(att)


def _scalar_only(pname, allowed):
    if as_enum(pname, "pname") not in allowed:
        reject(C.GL_INVALID_ENUM)


@entry
def glLightf(ctx, light, pname, param):
    _scalar_only(pname, _LIGHT_SCALARS)
    _set_light(ctx, light, pname, [param], False)


@entry
def glLighti(ctx, light, pname, param):
    _scalar_only(pname, _LIGHT_SCALARS)
    _set_light(ctx, light, pname, [param], True)


@entry
def glLightfv(ctx, light, pname, params):
    _set_light(ctx, light, pname, params, False)


@entry
def glLightiv(ctx, light, pname, params):
    _set_light(ctx, light, pname, params, True)


def _get_light(ctx, light, pname):
    lt = _light(ctx, light)
    pname = as_enum(pname, "pname")
    if pname not in _LIGHT_SIZES:
        reject(C.GL_INVALID_ENUM)
    value = {C.GL_AMBIENT: lt.ambient, C.GL_DIFFUSE: lt.diffuse, C.GL_SPECULAR: lt.specular,
             C.GL_POSITION: lt.position, C.GL_SPOT_DIRECTION: lt.spot_direction,
             C.GL_SPOT_EXPONENT: (lt.spot_exponent,), C.GL_SPOT_CUTOFF: (lt.spot_cutoff,),
             C.GL_CONSTANT_ATTENUATION: (lt.attenuation[0],),
             C.GL_LINEAR_ATTENUATION: (lt.attenuation[1],),
             C.GL_QUADRATIC_ATTENUATION: (lt.attenuation[2],)}[pname]
    return pname, np.asarray(value, np.float64)


def _shape(a):
    return a[0] if a.shape == (1,) else a


@entry
def glGetLightfv(ctx, light, pname, params=None):
    return _shape(_get_light(ctx, light, pname)[1].astype(np.float32))


@entry
def glGetLightiv(ctx, light, pname, params=None):
    pname, v = _get_light(ctx, light, pname)
    v = query._norm_to_int(v) if pname in _COLOR_PARAMS else np.round(v)
    return _shape(v.astype(np.int32))


# --- light model -----------------------------------------------------------------------

def _set_model(ctx, pname, values, integer):
    lm = ctx.state.lighting
    pname = as_enum(pname, "pname")
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        v = as_vector(values, 4, "params")
        lm.model_ambient = tuple((_int_color(v) if integer else v).tolist())
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        lm.local_viewer = bool(as_vector(values, 1, "params")[0])
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        lm.two_side = bool(as_vector(values, 1, "params")[0])
    elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
        control = int(as_vector(values, 1, "params")[0])
        if control not in (C.GL_SINGLE_COLOR, C.GL_SEPARATE_SPECULAR_COLOR):
            reject(C.GL_INVALID_ENUM)
        lm.color_control = control
    elif pname == C.GL_LIGHT_MODEL_SPECULAR_SOFTGL:
        model = int(as_vector(values, 1, "params")[0])
        if model not in (C.GL_BLINN_SOFTGL, C.GL_PHONG_SOFTGL):
            reject(C.GL_INVALID_ENUM)
        lm.specular_model = model
    else:
        reject(C.GL_INVALID_ENUM)


_MODEL_SCALARS = (C.GL_LIGHT_MODEL_LOCAL_VIEWER, C.GL_LIGHT_MODEL_TWO_SIDE,
                  C.GL_LIGHT_MODEL_COLOR_CONTROL, C.GL_LIGHT_MODEL_SPECULAR_SOFTGL)


@entry
def glLightModelf(ctx, pname, param):
    _scalar_only(pname, _MODEL_SCALARS)
    _set_model(ctx, pname, [param], False)


@entry
def glLightModeli(ctx, pname, param):
    _scalar_only(pname, _MODEL_SCALARS)
    _set_model(ctx, pname, [param], True)


@entry
def glLightModelfv(ctx, pname, params):
    _set_model(ctx, pname, params, False)


@entry
def glLightModeliv(ctx, pname, params):
    _set_model(ctx, pname, params, True)


# --- materials -------------------------------------------------------------------------

_NUMBERS = (float, int)


def _material_update(ctx, face, pname, values, integer):
    """Validate a glMaterial call -> (faces, {property: value})."""
    face = as_enum(face, "face")
    pname = as_enum(pname, "pname")
    if face not in _FACES or pname not in _MATERIAL_SIZES:
        reject(C.GL_INVALID_ENUM)
    if not integer and pname in MATERIAL_PROPERTIES and pname != C.GL_SHININESS and \
            type(values) in (tuple, list) and len(values) == 4:
        a, b, c, d = values
        if type(a) in _NUMBERS and type(b) in _NUMBERS and type(c) in _NUMBERS and \
                type(d) in _NUMBERS:
            # the common call, (r, g, b, a) of Python numbers: the values the NumPy path gives
            return face, {MATERIAL_PROPERTIES[pname]: (float(a), float(b), float(c), float(d))}
    v = _color_or_vector(values, _MATERIAL_SIZES[pname],
                         pname in _COLOR_PARAMS + (C.GL_EMISSION, C.GL_AMBIENT_AND_DIFFUSE))
    if pname == C.GL_COLOR_INDEXES:
        return face, {}                           # colour-index lighting: accepted, no effect
    if pname == C.GL_SHININESS:
        s = float(v[0])
        if not 0 <= s <= 128:
            reject(C.GL_INVALID_VALUE)
        return face, {"shininess": s}
    color = tuple((_int_color(v) if integer else v).tolist())
    if pname == C.GL_AMBIENT_AND_DIFFUSE:
        return face, {"ambient": color, "diffuse": color}
    return face, {MATERIAL_PROPERTIES[pname]: color}


def _material(ctx, face, pname, values, integer):
    face, update = _material_update(ctx, face, pname, values, integer)
    st = ctx.state
    lm = st.lighting
    tracked = ()
    if st.enabled[C.GL_COLOR_MATERIAL] and st.begin_mode is None:
        # Mesa: glMaterial leaves the properties colour material tracks alone
        tracked = [(id(m), p) for m in lm.materials(lm.color_material_face)
                   for p in lm.color_material_properties()]
    pending = st.__dict__.setdefault("material_pending", set())  # until the next draw
    if st.begin_mode is not None and st.imm_material_start is None:
        st.imm_material_start = (lm.front.copy(), lm.back.copy())      # (as at glBegin)
    for m in lm.materials(face):
        for k, val in update.items():
            if (id(m), k) not in tracked:
                setattr(m, k, val)
                if st.begin_mode is None:
                    pending.add((id(m), k))
    if st.begin_mode is not None and update:
        # Between glBegin and glEnd: the change applies from the next vertex on.
        st.imm_materials.append((len(st.imm_pos) // 4, face, update))


@entry(in_begin=True)
def glMaterialf(ctx, face, pname, param):
    _scalar_only(pname, (C.GL_SHININESS,))
    _material(ctx, face, pname, [param], False)


@entry(in_begin=True)
def glMateriali(ctx, face, pname, param):
    _scalar_only(pname, (C.GL_SHININESS,))
    _material(ctx, face, pname, [param], True)


@entry(in_begin=True)
def glMaterialfv(ctx, face, pname, params):
    _material(ctx, face, pname, params, False)


@entry(in_begin=True)
def glMaterialiv(ctx, face, pname, params):
    _material(ctx, face, pname, params, True)


def _get_material(ctx, face, pname):
    face, pname = as_enum(face, "face"), as_enum(pname, "pname")
    if face not in (C.GL_FRONT, C.GL_BACK) or pname not in MATERIAL_PROPERTIES:
        reject(C.GL_INVALID_ENUM)
    ctx.state.material_pending = set()          # a glGet commits Mesa's pending glMaterial
    m = ctx.state.lighting.materials(face)[0]
    return pname, np.atleast_1d(np.asarray(getattr(m, MATERIAL_PROPERTIES[pname]), np.float64))


@entry
def glGetMaterialfv(ctx, face, pname, params=None):
    return _shape(_get_material(ctx, face, pname)[1].astype(np.float32))


@entry
def glGetMaterialiv(ctx, face, pname, params=None):
    pname, v = _get_material(ctx, face, pname)
    v = np.round(v) if pname == C.GL_SHININESS else query._norm_to_int(v)
    return _shape(v.astype(np.int32))


@entry
def glColorMaterial(ctx, face, mode):
    face, mode = as_enum(face, "face"), as_enum(mode, "mode")
    if face not in _FACES or mode not in _COLOR_MATERIAL_MODES:
        reject(C.GL_INVALID_ENUM)
    lm = ctx.state.lighting
    lm.color_material_face, lm.color_material_mode = face, mode
    ctx.state.track_color_material()


query.register(C.GL_LIGHT_MODEL_AMBIENT, lambda c: c.state.lighting.model_ambient, "n")
query.register(C.GL_LIGHT_MODEL_LOCAL_VIEWER, lambda c: (c.state.lighting.local_viewer,), "b")
query.register(C.GL_LIGHT_MODEL_TWO_SIDE, lambda c: (c.state.lighting.two_side,), "b")
query.register(C.GL_LIGHT_MODEL_COLOR_CONTROL, lambda c: (c.state.lighting.color_control,))
query.register(C.GL_LIGHT_MODEL_SPECULAR_SOFTGL, lambda c: (c.state.lighting.specular_model,))
query.register(C.GL_COLOR_MATERIAL_FACE, lambda c: (c.state.lighting.color_material_face,))
query.register(C.GL_COLOR_MATERIAL_PARAMETER, lambda c: (c.state.lighting.color_material_mode,))
