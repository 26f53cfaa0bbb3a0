"""Per-fragment (Phong) lighting: the equation of 2.14.1 evaluated per fragment in Numba.

The same equation as softgl.vertex.lighting (the NumPy per-vertex version, which the tests use
as the oracle for this one), on state packed once per draw by softgl.fragment.shading.pack.

lights (8, LIGHT_COLS): per enabled light
    0-2 position (positional) or unit direction L (directional), 3 positional flag,
    4-6 unit spot direction, 7 cos(cutoff), 8 spot exponent, 9 spot flag,
    10-12 attenuation k_c, k_l, k_q, 13-16 ambient, 17-20 diffuse, 21-24 specular
material (2, MAT_COLS): front, back: 0-3 ambient, 4-7 diffuse, 8-11 specular, 12-15 emission,
    16 shininess
model (MODEL_COLS,): 0-3 global ambient, 4 local viewer, 5 Phong specular, 6 two-sided,
    7 colour-material property bits (1 ambient, 2 diffuse, 4 specular, 8 emission),
    8 colour-material face bits (1 front, 2 back)
"""
import math

import numpy as np

from .._jit import kernel

LIGHT_COLS = 25
MAT_COLS = 17
MODEL_COLS = 9


@kernel
def _mat(material, face, col, cm_on, cm_bit, color_c, model):
    """Material property channel ``col``; replaced by the colour where colour material says."""
    if cm_on and (int(model[7]) & cm_bit) != 0:
        return color_c
    return material[face, col]


@kernel
def shade(ex, ey, ez, nx, ny, nz, cr, cg, cb, ca, back, lights, nlights, material, model, out,
          renormalize):
    """Light one point: eye position (ex, ey, ez), normal (nx, ny, nz), vertex colour (for
    colour material); ``back``: the back face of a two-sided polygon; ``renormalize``: make the
    normal unit length first (per fragment; per vertex GL uses the normal as it comes).
    Writes r, g, b, a clamped to [0, 1] into out[0:4]."""
    if renormalize:
        length = math.sqrt(nx * nx + ny * ny + nz * nz)
        if length > 0.0:
            nx /= length
            ny /= length
            nz /= length
    face = 0
    if back:
        face = 1
        nx, ny, nz = -nx, -ny, -nz
    cm_faces = int(model[8])
    cm_on = (cm_faces & (1 << face)) != 0
    color = (cr, cg, cb, ca)
    if model[4] != 0.0:                                   # local viewer: towards the eye
        vl = math.sqrt(ex * ex + ey * ey + ez * ez)
        if vl > 0.0:
            vx, vy, vz = -ex / vl, -ey / vl, -ez / vl
        else:
            vx, vy, vz = 0.0, 0.0, 0.0
    else:
        vx, vy, vz = 0.0, 0.0, 1.0
    shininess = material[face, 16]
    for c in range(3):
        amb_m = _mat(material, face, c, cm_on, 1, color[c], model)
        out[c] = _mat(material, face, 12 + c, cm_on, 8, color[c], model) + amb_m * model[c]
    for i in range(nlights):
        if lights[i, 3] != 0.0:
            lx = lights[i, 0] - ex
            ly = lights[i, 1] - ey
            lz = lights[i, 2] - ez
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            if d > 0.0:
                lx /= d
                ly /= d
                lz /= d
            att = 1.0 / (lights[i, 10] + lights[i, 11] * d + lights[i, 12] * d * d)
            if lights[i, 9] != 0.0:
                cs = -(lx * lights[i, 4] + ly * lights[i, 5] + lz * lights[i, 6])
                if cs > lights[i, 7]:
                    att *= max(cs, 0.0) ** lights[i, 8]
                else:
                    att = 0.0
        else:
            lx, ly, lz = lights[i, 0], lights[i, 1], lights[i, 2]
            att = 1.0
        ndl = nx * lx + ny * ly + nz * lz
        if model[5] != 0.0:                               # Phong: R = 2 (n.L) n - L
            rx = 2.0 * ndl * nx - lx
            ry = 2.0 * ndl * ny - ly
            rz = 2.0 * ndl * nz - lz
            s = rx * vx + ry * vy + rz * vz
        else:                                             # Blinn: n . normalize(L + V)
            hx, hy, hz = lx + vx, ly + vy, lz + vz
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            if hl > 0.0:
                hx /= hl
                hy /= hl
                hz /= hl
            s = nx * hx + ny * hy + nz * hz
        spec = max(s, 0.0) ** shininess if ndl > 0.0 else 0.0     # f_i; 0^0 = 1
        diff = max(ndl, 0.0)
        for c in range(3):
            amb_m = _mat(material, face, c, cm_on, 1, color[c], model)
            dif_m = _mat(material, face, 4 + c, cm_on, 2, color[c], model)
            spc_m = _mat(material, face, 8 + c, cm_on, 4, color[c], model)
            out[c] += att * (amb_m * lights[i, 13 + c] + diff * dif_m * lights[i, 17 + c]
                             + spec * spc_m * lights[i, 21 + c])
    out[3] = _mat(material, face, 7, cm_on, 2, ca, model)          # alpha: the diffuse alpha
    for c in range(4):
        out[c] = min(max(out[c], 0.0), 1.0)
