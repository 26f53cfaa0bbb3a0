"""Render the same GL calls on Mesa (llvmpipe through OSMesa, driven by PyOpenGL) and on softgl.

A *scene* is a function ``scene(gl, glu, width, height)`` that only uses the two namespaces it is
given; ``render_mesa`` passes PyOpenGL's OpenGL.GL / OpenGL.GLU, ``render_softgl`` softgl's.
Both return the colour buffer as an (H, W, 4) uint8 array, bottom row first (GL order).
"""
import os

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

_mesa = None


class MesaUnavailable(RuntimeError):
    pass


def mesa():
    """(GL, GLU, osmesa) modules of PyOpenGL on OSMesa, or MesaUnavailable saying why."""
    global _mesa
    if _mesa is None:
        if os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
            raise MesaUnavailable("PYOPENGL_PLATFORM must be 'osmesa' before OpenGL is imported")
        try:
            from OpenGL import GL, GLU, osmesa
            osmesa.OSMesaCreateContextExt          # resolves libOSMesa
        except Exception as e:  # ImportError, NullFunctionError, OSError
            raise MesaUnavailable(f"Mesa's OSMesa is not usable ({e}); install Debian's"
                                  " libosmesa6 (make test does this)") from e
        _mesa = (GL, GLU, osmesa)
    return _mesa


def render_mesa(scene, width, height):
    GL, GLU, osmesa = mesa()
    from OpenGL import arrays
    accum = getattr(scene, "accum_bits", 0)                  # scenes of tests/scenes/accum.py
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, accum, None)
    buf = arrays.GLubyteArray.zeros((height, width, 4))
    _mesa_specular_phong["on"] = False
    try:
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise MesaUnavailable("OSMesaMakeCurrent failed")
        scene(GL, GLU, width, height)
        GL.glFinish()
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(height, width, 4).copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def render_softgl(scene, width, height):
    import softgl
    from softgl import gl, glu
    softgl.Context(width, height, accum=getattr(scene, "accum_bits", 0))
    scene(gl, glu, width, height)
    gl.glFinish()
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4).copy()


def compare(ref, out, tol=2, max_frac=0.005, max_mean=0.5):
    """The differential criterion: at most ``max_frac`` of the pixels differ by more than
    ``tol``/255 in any of R, G, B, and the mean absolute difference is at most ``max_mean``/255.
    Returns (ok, fraction of bad pixels, mean absolute difference)."""
    d = np.abs(ref[..., :3].astype(np.int16) - out[..., :3].astype(np.int16))
    frac = float((d.max(axis=-1) > tol).mean())
    mean = float(d.mean())
    return frac <= max_frac and mean <= max_mean, frac, mean


def save_diff(path_stem, ref, out):
    """Write reference / result / difference images (top row first) for a person to look at."""
    from PIL import Image
    os.makedirs(os.path.dirname(path_stem) or ".", exist_ok=True)
    d = np.abs(ref.astype(np.int16) - out.astype(np.int16)).max(axis=-1)
    diff = np.zeros(ref.shape[:2] + (3,), np.uint8)
    diff[..., 0] = np.where(d > 2, 255, 0)
    diff[..., 1] = np.clip(d * 16, 0, 255)
    paths = []
    for name, img in (("reference", ref[..., :3]), ("result", out[..., :3]), ("difference", diff)):
        p = f"{path_stem}-{name}.png"
        Image.fromarray(np.ascontiguousarray(img[::-1])).save(p)
        paths.append(p)
    return paths


# --- per-fragment lighting on Mesa ----------------------------------------------------------
# Mesa has no GL_PHONG_WIN; the reference for softgl's per-fragment shading is a GLSL 1.20
# program evaluating the same fixed-function equation per fragment from the built-in state
# (gl_LightSource, gl_FrontMaterial / gl_BackMaterial, gl_LightModel), with Mesa's choices:
# attenuation and spot cones for positional lights only, inside a cone when strictly greater.

PHONG_VERTEX = """
#version 120
varying vec3 v_eye;
varying vec3 v_normal;
varying vec4 v_color;
void main() {
    v_eye = (gl_ModelViewMatrix * gl_Vertex).xyz;
    v_normal = gl_NormalMatrix * gl_Normal;
    v_color = gl_Color;
    gl_Position = ftransform();
}
"""

PHONG_FRAGMENT = """
#version 120
varying vec3 v_eye;
varying vec3 v_normal;
varying vec4 v_color;
uniform bool u_light_on[8];
uniform bool u_local_viewer;
uniform bool u_phong;
uniform bool u_two_side;
uniform bool u_cm_front, u_cm_back, u_cm_ambient, u_cm_diffuse, u_cm_specular, u_cm_emission;

float power(float x, float e) { return e == 0.0 ? 1.0 : pow(max(x, 0.0), e); }

void main() {
    vec3 n = normalize(v_normal);
    bool back = u_two_side && !gl_FrontFacing;
    vec4 amb = gl_FrontMaterial.ambient, dif = gl_FrontMaterial.diffuse;
    vec4 spc = gl_FrontMaterial.specular, emi = gl_FrontMaterial.emission;
    float shin = gl_FrontMaterial.shininess;
    bool cm = u_cm_front;
    if (back) {
        n = -n;
        amb = gl_BackMaterial.ambient; dif = gl_BackMaterial.diffuse;
        spc = gl_BackMaterial.specular; emi = gl_BackMaterial.emission;
        shin = gl_BackMaterial.shininess;
        cm = u_cm_back;
    }
    if (cm) {
        if (u_cm_ambient) amb = v_color;
        if (u_cm_diffuse) dif = v_color;
        if (u_cm_specular) spc = v_color;
        if (u_cm_emission) emi = v_color;
    }
    vec3 V = u_local_viewer ? normalize(-v_eye) : vec3(0.0, 0.0, 1.0);
    vec3 c = emi.rgb + amb.rgb * gl_LightModel.ambient.rgb;
    for (int i = 0; i < 8; i++) {
        if (!u_light_on[i]) continue;
        vec4 P = gl_LightSource[i].position;
        vec3 L;
        float att = 1.0;
        if (P.w != 0.0) {
            vec3 d = P.xyz / P.w - v_eye;
            float dist = length(d);
            L = d / dist;
            att = 1.0 / (gl_LightSource[i].constantAttenuation
                         + gl_LightSource[i].linearAttenuation * dist
                         + gl_LightSource[i].quadraticAttenuation * dist * dist);
            if (gl_LightSource[i].spotCutoff != 180.0) {
                float cs = dot(-L, normalize(gl_LightSource[i].spotDirection));
                att *= cs > gl_LightSource[i].spotCosCutoff ?
                    power(cs, gl_LightSource[i].spotExponent) : 0.0;
            }
        } else {
            L = normalize(P.xyz);
        }
        float ndl = dot(n, L);
        float s;
        if (u_phong) {
            s = dot(2.0 * ndl * n - L, V);
        } else {
            s = dot(n, normalize(L + V));
        }
        float spec = ndl > 0.0 ? power(s, shin) : 0.0;
        c += att * (amb.rgb * gl_LightSource[i].ambient.rgb
                    + max(ndl, 0.0) * dif.rgb * gl_LightSource[i].diffuse.rgb
                    + spec * spc.rgb * gl_LightSource[i].specular.rgb);
    }
    gl_FragColor = clamp(vec4(c, dif.a), 0.0, 1.0);
}
"""

_mesa_specular_phong = {"on": False}


def _is_softgl(gl):
    return gl.__name__.startswith("softgl")


def specular_model(gl, phong):
    """Choose Phong's (R.V)^n (phong=True) or Blinn's N.H specular for what follows."""
    if _is_softgl(gl):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_SPECULAR_SOFTGL,
                         gl.GL_PHONG_SOFTGL if phong else gl.GL_BLINN_SOFTGL)
    else:
        _mesa_specular_phong["on"] = bool(phong)


def _compile(gl, kind, source):
    shader = gl.glCreateShader(kind)
    gl.glShaderSource(shader, source)
    gl.glCompileShader(shader)
    if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
        raise RuntimeError(gl.glGetShaderInfoLog(shader).decode())
    return shader


def use_program(gl, vertex, fragment):
    """The current GLSL program, or (the first time) one built from the two sources and made
    current."""
    prog = gl.glGetIntegerv(gl.GL_CURRENT_PROGRAM)
    if not prog:
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, _compile(gl, gl.GL_VERTEX_SHADER, vertex))
        gl.glAttachShader(prog, _compile(gl, gl.GL_FRAGMENT_SHADER, fragment))
        gl.glLinkProgram(prog)
        if not gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            raise RuntimeError(gl.glGetProgramInfoLog(prog).decode())
        gl.glUseProgram(prog)
    return prog


def per_fragment(gl):
    """Light what follows per fragment: GL_PHONG_WIN on softgl; on Mesa the GLSL program above,
    its uniforms taken from the current fixed-function state (call again after changing it)."""
    if _is_softgl(gl):
        gl.glShadeModel(gl.GL_PHONG_WIN)
        return
    prog = use_program(gl, PHONG_VERTEX, PHONG_FRAGMENT)

    def set_bool(name, value):
        gl.glUniform1i(gl.glGetUniformLocation(prog, name), int(bool(value)))
    for i in range(8):
        set_bool(f"u_light_on[{i}]", gl.glIsEnabled(gl.GL_LIGHT0 + i))
    set_bool("u_local_viewer", gl.glGetIntegerv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER))
    set_bool("u_two_side", gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE))
    set_bool("u_phong", _mesa_specular_phong["on"])
    cm = gl.glIsEnabled(gl.GL_COLOR_MATERIAL)
    face = gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE)
    mode = gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    set_bool("u_cm_front", cm and face in (gl.GL_FRONT, gl.GL_FRONT_AND_BACK))
    set_bool("u_cm_back", cm and face in (gl.GL_BACK, gl.GL_FRONT_AND_BACK))
    set_bool("u_cm_ambient", mode in (gl.GL_AMBIENT, gl.GL_AMBIENT_AND_DIFFUSE))
    set_bool("u_cm_diffuse", mode in (gl.GL_DIFFUSE, gl.GL_AMBIENT_AND_DIFFUSE))
    set_bool("u_cm_specular", mode == gl.GL_SPECULAR)
    set_bool("u_cm_emission", mode == gl.GL_EMISSION)


def fixed_function(gl):
    """Back to the fixed-function (per-vertex) path."""
    if _is_softgl(gl):
        gl.glShadeModel(gl.GL_SMOOTH)
    else:
        gl.glUseProgram(0)


def check_scene(name, fn, out_dir):
    """Render scene ``fn`` on Mesa and softgl and fail the test, with the diff images saved in
    ``out_dir``, unless they match by the project's criterion; a blank reference fails too."""
    import pytest
    w, h = fn.size
    ref = render_mesa(fn, w, h)
    out = render_softgl(fn, w, h)
    ok, frac, mean = compare(ref, out)
    if not ok:
        paths = save_diff(os.path.join(out_dir, name), ref, out)
        pytest.fail(f"{name}: {frac:.3%} of pixels differ by more than 2/255 (limit 0.5%), mean "
                    f"difference {mean:.3f}/255 (limit 0.5); images: {', '.join(paths)}")
    assert (ref[..., :3] != ref[0, 0, :3]).any(), f"{name}: the reference image is blank"
