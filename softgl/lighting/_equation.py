"""The lighting equation of 2.14.1 for one point, in Numba: the one function both the vertex
kernel (per vertex) and the per-fragment path (GL_PHONG_WIN) call.

It reads the state packed once per draw by softgl.lighting.pack, in the layouts LIGHT,
MATERIAL and MODEL of softgl.state.layout.  softgl.lighting.reference is the same equation in
NumPy over all vertices x lights: the oracle the tests hold this one to.
"""
import math

import numpy as np

from .._jit import helper
from ..state.layout import CM_AMBIENT, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR, LIGHT, MATERIAL, MODEL


@helper
def unit_normal(nx, ny, nz):
    """The normal made unit length (per fragment, before ``shade``; per vertex GL uses the
    normal as it comes); a zero normal as it is."""
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    if length > 0.0:
        return nx / length, ny / length, nz / length
    return nx, ny, nz


@helper
def shade(ex, ey, ez, nx, ny, nz, cr, cg, cb, ca, back, lights, nlights, material, model, out):
    """Light one point: eye position (ex, ey, ez), normal (nx, ny, nz), vertex colour (for
    colour material); ``back``: the back face of a two-sided polygon.  Writes r, g, b, a
    clamped to [0, 1] into out[0:4].  An ``out`` of 7 entries asks for
    GL_SEPARATE_SPECULAR_COLOR (2.14.1): the specular terms are left out of out[0:4] and their
    sum, clamped, goes to out[4:7] (the secondary colour, added after texturing).

    Every caller passes the same argument types (``back`` a bool computed at run time, not a
    constant): Numba compiles an inlined helper once per signature, most of a second each."""
    face = 0
    if back:
        face = 1
        nx, ny, nz = -nx, -ny, -nz
    # the material of this face, colour material applied (written out: a helper call per
    # property, with the arrays it needs, costs more than the lighting itself)
    cm = int(model[MODEL.COLOR_MATERIAL]) \
        if (int(model[MODEL.COLOR_MATERIAL_FACES]) & (1 << face)) != 0 else 0
    if cm & CM_AMBIENT:
        ar, ag, ab = cr, cg, cb
    else:
        ar = material[face, MATERIAL.AMBIENT]
        ag = material[face, MATERIAL.AMBIENT + 1]
        ab = material[face, MATERIAL.AMBIENT + 2]
    if cm & CM_DIFFUSE:
        dr, dg, db, alpha = cr, cg, cb, ca                 # alpha: the diffuse alpha
    else:
        dr = material[face, MATERIAL.DIFFUSE]
        dg = material[face, MATERIAL.DIFFUSE + 1]
        db = material[face, MATERIAL.DIFFUSE + 2]
        alpha = material[face, MATERIAL.DIFFUSE + 3]
    if cm & CM_SPECULAR:
        sr, sg, sb = cr, cg, cb
    else:
        sr = material[face, MATERIAL.SPECULAR]
        sg = material[face, MATERIAL.SPECULAR + 1]
        sb = material[face, MATERIAL.SPECULAR + 2]
    if cm & CM_EMISSION:
        er, eg, eb = cr, cg, cb
    else:
        er = material[face, MATERIAL.EMISSION]
        eg = material[face, MATERIAL.EMISSION + 1]
        eb = material[face, MATERIAL.EMISSION + 2]
    shininess = material[face, MATERIAL.SHININESS]
    r = er + ar * model[MODEL.AMBIENT]
    g = eg + ag * model[MODEL.AMBIENT + 1]
    b = eb + ab * model[MODEL.AMBIENT + 2]
    if model[MODEL.LOCAL_VIEWER] != 0.0:                  # local viewer: towards the eye
        vl = math.sqrt(ex * ex + ey * ey + ez * ez)
        if vl > 0.0:
            vx, vy, vz = -ex / vl, -ey / vl, -ez / vl
        else:
            vx, vy, vz = 0.0, 0.0, 0.0
    else:
        vx, vy, vz = 0.0, 0.0, 1.0
    phong = model[MODEL.PHONG] != 0.0
    # a highlight that is multiplied by a zero specular colour adds exactly 0: its power (a
    # library call, most of a fragment's lighting) is left out (the default GL_SPECULAR of
    # lights 1-7 is black)
    material_specular = sr != 0.0 or sg != 0.0 or sb != 0.0
    separate = out.shape[0] >= 7
    spr = 0.0
    spg = 0.0
    spb = 0.0
    for i in range(nlights):
        if lights[i, LIGHT.POSITIONAL] != 0.0:
            lx = lights[i, LIGHT.POSITION] - ex
            ly = lights[i, LIGHT.POSITION + 1] - ey
            lz = lights[i, LIGHT.POSITION + 2] - ez
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            if d > 0.0:
                lx /= d
                ly /= d
                lz /= d
            kc = LIGHT.ATTENUATION
            att = 1.0 / (lights[i, kc] + lights[i, kc + 1] * d + lights[i, kc + 2] * d * d)
            if lights[i, LIGHT.SPOT] != 0.0:
                kd = LIGHT.SPOT_DIRECTION
                cs = -(lx * lights[i, kd] + ly * lights[i, kd + 1] + lz * lights[i, kd + 2])
                if cs > lights[i, LIGHT.COS_CUTOFF]:
                    e = lights[i, LIGHT.SPOT_EXPONENT]
                    if e != 0.0:
                        att *= max(cs, 0.0) ** e
                else:
                    att = 0.0
        else:
            kp = LIGHT.POSITION
            lx, ly, lz = lights[i, kp], lights[i, kp + 1], lights[i, kp + 2]
            att = 1.0
        if att == 0.0:
            continue
        ndl = nx * lx + ny * ly + nz * lz
        spec = 0.0
        ks = LIGHT.SPECULAR
        highlight = material_specular and (lights[i, ks] != 0.0 or lights[i, ks + 1] != 0.0 or
                                           lights[i, ks + 2] != 0.0)
        if ndl > 0.0 and highlight:                       # f_i: no highlight facing away
            if phong:                                     # Phong: R = 2 (n.L) n - L
                s = (2.0 * ndl * nx - lx) * vx + (2.0 * ndl * ny - ly) * vy + \
                    (2.0 * ndl * nz - lz) * vz
            else:                                         # Blinn: n . normalize(L + V)
                hx, hy, hz = lx + vx, ly + vy, lz + vz
                hl = math.sqrt(hx * hx + hy * hy + hz * hz)
                s = (nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0
            spec = 1.0 if shininess == 0.0 else max(s, 0.0) ** shininess      # x^0 = 1
        diff = max(ndl, 0.0)
        ka, kd, ks = LIGHT.AMBIENT, LIGHT.DIFFUSE, LIGHT.SPECULAR
        if separate:
            r += att * (ar * lights[i, ka] + diff * dr * lights[i, kd])
            g += att * (ag * lights[i, ka + 1] + diff * dg * lights[i, kd + 1])
            b += att * (ab * lights[i, ka + 2] + diff * db * lights[i, kd + 2])
            spr += att * spec * sr * lights[i, ks]
            spg += att * spec * sg * lights[i, ks + 1]
            spb += att * spec * sb * lights[i, ks + 2]
            continue
        r += att * (ar * lights[i, ka] + diff * dr * lights[i, kd] + spec * sr * lights[i, ks])
        g += att * (ag * lights[i, ka + 1] + diff * dg * lights[i, kd + 1] +
                    spec * sg * lights[i, ks + 1])
        b += att * (ab * lights[i, ka + 2] + diff * db * lights[i, kd + 2] +
                    spec * sb * lights[i, ks + 2])
    if separate:
        out[4] = min(max(spr, 0.0), 1.0)
        out[5] = min(max(spg, 0.0), 1.0)
        out[6] = min(max(spb, 0.0), 1.0)
    out[0] = min(max(r, 0.0), 1.0)
    out[1] = min(max(g, 0.0), 1.0)
    out[2] = min(max(b, 0.0), 1.0)
    out[3] = min(max(alpha, 0.0), 1.0)
