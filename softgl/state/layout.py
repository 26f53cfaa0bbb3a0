"""Named layouts of the arrays the kernels read: every packed state array and the varying
columns a draw carries.  No column number appears outside these definitions.

A layout is an IntEnum of offsets built from "name" / "name:size" fields in order, plus SIZE;
Numba folds its members to constants inside kernels (``fs[FS.DEPTH_FUNC]``,
``lights[i, LIGHT.DIFFUSE + c]``).
"""
import enum


def layout(name, fields):
    members, offset = [], 0
    for field in fields.split():
        key, _, size = field.partition(":")
        members.append((key.upper(), offset))
        offset += int(size or 1)
    members.append(("SIZE", offset))
    return enum.IntEnum(name, members, module=__name__)


# --- the fragment state (int64 fs, float64 fsf), packed by softgl.fragment.ops ------------
FS = layout("FS", """
    depth_test depth_func depth_mask
    stencil_test stencil_func stencil_ref stencil_mask
    stencil_sfail stencil_dpfail stencil_dppass stencil_writemask
    blend blend_src blend_dst blend_equation logic_op mask:4
    alpha_test alpha_func
    fog stipple stipple_rows:32
    early_z plain""")
"""Codes: compare functions as GL_NEVER + i; stencil ops, blend factors and equations as
positions in softgl.state.enums; logic_op -1 off, else GL_CLEAR + i; fog 0 off, else one of
FOG_LINEAR / FOG_EXP / FOG_EXP2; stipple_rows: the 32 rows of the pattern, bit 31 = x 0, from
y 0.  early_z: the depth test can run before the fragment's colour is known; plain: after an
early depth test, the rest is "write depth and colour" (decided once per draw)."""
FSF = layout("FSF", """blend_color:4 alpha_ref fog_color:4 fog_density fog_end fog_scale
    blend_src_k:8 blend_dst_k:8""")
"""blend_src_k / blend_dst_k: a blend factor as the affine function k0[c] + k1 s_c + k2 d_c +
k3 s_a + k4 d_a of the source and destination colours (k0 for r, g, b, a, then k1 .. k4), for
the span kernels (GL_SRC_ALPHA_SATURATE's rgb is not affine: they take it from the code)."""
FOG_LINEAR, FOG_EXP, FOG_EXP2 = 1, 2, 3
CULL_NONE, CULL_FRONT, CULL_BACK, CULL_BOTH = 0, 1, 2, 3     # the triangle kernel's cull codes

# --- the lighting state (float64), packed by softgl.lighting.pack -----------------------------
LIGHT = layout("LIGHT", """
    position:3 positional spot_direction:3 cos_cutoff spot_exponent spot attenuation:3
    ambient:4 diffuse:4 specular:4""")
"""Per enabled light: position (positional) or unit direction towards the light
(directional); the unit spot direction; attenuation k_c, k_l, k_q."""
MATERIAL = layout("MATERIAL", "ambient:4 diffuse:4 specular:4 emission:4 shininess")
"""Rows: front, back."""
MODEL = layout("MODEL", "ambient:4 local_viewer phong color_material color_material_faces")
"""The light model: global ambient, local viewer, Phong's R.V highlight; GL_COLOR_MATERIAL's
property bits (CM_AMBIENT ...) and face bits (1 front, 2 back) when the draw's colours vary."""
CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR, CM_EMISSION = 1, 2, 4, 8

# --- varyings: which column of a draw's (N, K) attribute array holds what ----------------------
VARY = layout("VARY", "color eye normal fog tex spec")
"""Each entry is the first column of that varying in the draw's attribute array (-1: not
carried); the triangle kernel's plane of column c is row 2 + c (rows 0, 1: 1/w and depth).
color: rgba (4); eye: eye position (3) and normal: eye normal (3) for per-fragment lighting;
fog: the fog coordinate (1); tex: (s, t, r, q) of each packed texture unit in slot order
(4 per unit; never flat-shaded); spec: the secondary colour's rgb (3) of
GL_SEPARATE_SPECULAR_COLOR, added after texturing."""
