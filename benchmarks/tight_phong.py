"""The tight Mesa reference for phong-720p: the fixed-function equation per fragment as a GLSL
1.20 program unrolled for that scene's three lights (a point light with attenuation, a spot
light, a directional light), with no loop and no branch on disabled lights - as Mesa's own
fixed-function programs are built per state.  tests.reference.per_fragment is the general
program (a loop over eight lights); this one shows what a tightly written shader costs."""
from tests.reference import PHONG_VERTEX, use_program

FRAGMENT = """
#version 120
varying vec3 v_eye;
varying vec3 v_normal;
varying vec4 v_color;

float power(float x, float e) { return e == 0.0 ? 1.0 : pow(max(x, 0.0), e); }

vec3 term(int i, vec3 L, float att, vec3 n, vec3 amb, vec3 dif, vec3 spc, float shin) {
    float ndl = dot(n, L);
    float spec = ndl > 0.0 ? power(dot(n, normalize(L + vec3(0.0, 0.0, 1.0))), shin) : 0.0;
    return att * (amb * gl_LightSource[i].ambient.rgb
                  + max(ndl, 0.0) * dif * gl_LightSource[i].diffuse.rgb
                  + spec * spc * gl_LightSource[i].specular.rgb);
}

void main() {
    vec3 n = normalize(v_normal);
    vec3 amb = gl_FrontMaterial.ambient.rgb, dif = gl_FrontMaterial.diffuse.rgb;
    vec3 spc = gl_FrontMaterial.specular.rgb;
    float shin = gl_FrontMaterial.shininess;
    vec3 c = gl_FrontMaterial.emission.rgb + amb * gl_LightModel.ambient.rgb;
    // light 0: positional, attenuated
    vec3 d0 = gl_LightSource[0].position.xyz / gl_LightSource[0].position.w - v_eye;
    float r0 = length(d0);
    float a0 = 1.0 / (gl_LightSource[0].constantAttenuation
                      + gl_LightSource[0].linearAttenuation * r0
                      + gl_LightSource[0].quadraticAttenuation * r0 * r0);
    c += term(0, d0 / r0, a0, n, amb, dif, spc, shin);
    // light 1: a spot light
    vec3 d1 = gl_LightSource[1].position.xyz / gl_LightSource[1].position.w - v_eye;
    float r1 = length(d1);
    vec3 l1 = d1 / r1;
    float a1 = 1.0 / (gl_LightSource[1].constantAttenuation
                      + gl_LightSource[1].linearAttenuation * r1
                      + gl_LightSource[1].quadraticAttenuation * r1 * r1);
    float cs = dot(-l1, normalize(gl_LightSource[1].spotDirection));
    a1 *= cs > gl_LightSource[1].spotCosCutoff ? power(cs, gl_LightSource[1].spotExponent) : 0.0;
    c += term(1, l1, a1, n, amb, dif, spc, shin);
    // light 2: directional
    c += term(2, normalize(gl_LightSource[2].position.xyz), 1.0, n, amb, dif, spc, shin);
    gl_FragColor = clamp(vec4(c, gl_FrontMaterial.diffuse.a), 0.0, 1.0);
}
"""


def per_fragment(gl):
    use_program(gl, PHONG_VERTEX, FRAGMENT)
