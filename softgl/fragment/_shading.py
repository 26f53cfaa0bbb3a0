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

from .._jit import helper, kernel

LIGHT_COLS = 25
MAT_COLS = 17
MODEL_COLS = 9


@helper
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
    # the material of this face, colour material applied (written out: a helper call per
    # property, with the arrays it needs, costs more than the lighting itself)
    cm = int(model[7]) if (int(model[8]) & (1 << face)) != 0 else 0
    if cm & 1:
        ar, ag, ab = cr, cg, cb
    else:
        ar, ag, ab = material[face, 0], material[face, 1], material[face, 2]
    if cm & 2:
        dr, dg, db, alpha = cr, cg, cb, ca                 # alpha: the diffuse alpha
    else:
        dr, dg, db, alpha = material[face, 4], material[face, 5], material[face, 6], material[face, 7]
    if cm & 4:
        sr, sg, sb = cr, cg, cb
    else:
        sr, sg, sb = material[face, 8], material[face, 9], material[face, 10]
    if cm & 8:
        er, eg, eb = cr, cg, cb
    else:
        er, eg, eb = material[face, 12], material[face, 13], material[face, 14]
    shininess = material[face, 16]
    r = er + ar * model[0]
    g = eg + ag * model[1]
    b = eb + ab * model[2]
    if model[4] != 0.0:                                   # local viewer: towards the eye
        vl = math.sqrt(ex * ex + ey * ey + ez * ez)
        if vl > 0.0:
            vx, vy, vz = -ex / vl, -ey / vl, -ez / vl
        else:
            vx, vy, vz = 0.0, 0.0, 0.0
    else:
        vx, vy, vz = 0.0, 0.0, 1.0
    phong = model[5] != 0.0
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
                    e = lights[i, 8]
                    if e != 0.0:
                        att *= max(cs, 0.0) ** e
                else:
                    att = 0.0
        else:
            lx, ly, lz = lights[i, 0], lights[i, 1], lights[i, 2]
            att = 1.0
        if att == 0.0:
            continue
        ndl = nx * lx + ny * ly + nz * lz
        spec = 0.0
        if ndl > 0.0:                                     # f_i: no highlight facing away
            if phong:                                     # Phong: R = 2 (n.L) n - L
                s = (2.0 * ndl * nx - lx) * vx + (2.0 * ndl * ny - ly) * vy + \
                    (2.0 * ndl * nz - lz) * vz
            else:                                         # Blinn: n . normalize(L + V)
                hx, hy, hz = lx + vx, ly + vy, lz + vz
                hl = math.sqrt(hx * hx + hy * hy + hz * hz)
                s = (nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0
            spec = 1.0 if shininess == 0.0 else max(s, 0.0) ** shininess      # x^0 = 1
        diff = max(ndl, 0.0)
        r += att * (ar * lights[i, 13] + diff * dr * lights[i, 17] + spec * sr * lights[i, 21])
        g += att * (ag * lights[i, 14] + diff * dg * lights[i, 18] + spec * sg * lights[i, 22])
        b += att * (ab * lights[i, 15] + diff * db * lights[i, 19] + spec * sb * lights[i, 23])
    out[0] = min(max(r, 0.0), 1.0)
    out[1] = min(max(g, 0.0), 1.0)
    out[2] = min(max(b, 0.0), 1.0)
    out[3] = min(max(alpha, 0.0), 1.0)
