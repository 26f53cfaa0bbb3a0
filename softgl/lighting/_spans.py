"""The lighting equation (softgl.lighting._equation.shade) over a span of fragments at once, as
loops the compiler vectorises: the per-fragment shading pass (GL_PHONG_WIN,
softgl.raster._kernels.shade_visible) lights a row of pixels with this instead of calling
``shade`` per pixel.

The arithmetic is ``shade``'s, operation for operation, with its branches as selects: a value
``shade`` does not compute for a fragment is computed here and not used.  What a light's
uniforms decide (positional, spot, Phong or Blinn, local viewer) picks the loop, never a branch
per fragment.  The powers (the spot exponent and the shininess) are the library's ``pow`` as in
``shade``, in a scalar loop of their own over the fragments that need one: the loops around
them stay vectorised.

Each loop writes one scratch array and reads others (a loop that reads a row of the array it
writes is not vectorised): ``inp`` the fragments (INP_* rows, written by the caller), ``mat``
their material and normal (MAT_*), ``geo`` / ``hil`` a light's geometry and highlight, and two
accumulator arrays used in turn, light after light (ACC_*).  ``shade_span`` returns which of the
two holds the result.
"""
import math

import numpy as np

from .._jit import allocating_helper, helper, span_call, span_helper
from ..state.layout import CM_AMBIENT, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR, LIGHT, MATERIAL, MODEL

# inp rows: eye position, normal (unit length, as the fragment's), colour, face (0 front, 1 back)
INP_EX, INP_EY, INP_EZ, INP_NX, INP_NY, INP_NZ, INP_R, INP_G, INP_B, INP_A, INP_FACE = range(11)
INP_ROWS = 11
# mat rows: the fragment's material (colour material applied), its normal for its face, the
# direction to the viewer, and whether the material's specular colour is non-zero (1.0 / 0.0)
(MAT_AR, MAT_AG, MAT_AB, MAT_DR, MAT_DG, MAT_DB, MAT_ALPHA, MAT_SR, MAT_SG, MAT_SB, MAT_SH,
 MAT_NX, MAT_NY, MAT_NZ, MAT_VX, MAT_VY, MAT_VZ, MAT_SPEC) = range(18)
MAT_ROWS = 18
# geo rows: the direction to the light, the attenuation (spot included), n.L, the spot power's
# base and whether it is needed
GEO_LX, GEO_LY, GEO_LZ, GEO_ATT, GEO_NDL, GEO_BASE, GEO_POW = range(7)
GEO_ROWS = 7
# hil rows: the highlight's power base and whether it is needed, then the highlight
HIL_BASE, HIL_POW, HIL_SPEC = range(3)
HIL_ROWS = 3
# acc rows: the colour so far, and the specular sum (GL_SEPARATE_SPECULAR_COLOR)
ACC_R, ACC_G, ACC_B, ACC_SR, ACC_SG, ACC_SB = range(6)
ACC_ROWS = 6


@helper
def _face(back, c, colour0, colour1, v0, v1):
    """A material property of a fragment's face: the fragment's colour channel ``c`` where that
    face's colour material replaces the property (``colour0`` front, ``colour1`` back), else the
    face's value (v0 front, v1 back) - selects, no branch."""
    return (c if colour1 else v1) if back else (c if colour0 else v0)


@span_helper
def _materials(inp, mat, acc, n, material, model):
    """mat and the starting colour (emission + ambient of the model) of each fragment, as the
    first part of ``shade``.  Each face's material and colour-material flags are read once:
    per fragment, selects between the two faces' values (no gather), so that the loop is
    vectorised; the viewer's direction in a loop of its own when it is local."""
    cmf = np.int64(model[MODEL.COLOR_MATERIAL_FACES])
    cmc = np.int64(model[MODEL.COLOR_MATERIAL])
    cm0 = cmc if (cmf & 1) != 0 else 0
    cm1 = cmc if (cmf & 2) != 0 else 0
    a0 = (cm0 & CM_AMBIENT) != 0
    d0 = (cm0 & CM_DIFFUSE) != 0
    s0 = (cm0 & CM_SPECULAR) != 0
    e0 = (cm0 & CM_EMISSION) != 0
    a1 = (cm1 & CM_AMBIENT) != 0
    d1 = (cm1 & CM_DIFFUSE) != 0
    s1 = (cm1 & CM_SPECULAR) != 0
    e1 = (cm1 & CM_EMISSION) != 0
    ma, md, ms, me = MATERIAL.AMBIENT, MATERIAL.DIFFUSE, MATERIAL.SPECULAR, MATERIAL.EMISSION
    far0, fag0, fab0 = material[0, ma], material[0, ma + 1], material[0, ma + 2]
    fdr0, fdg0, fdb0, fda0 = material[0, md], material[0, md + 1], material[0, md + 2], \
        material[0, md + 3]
    fsr0, fsg0, fsb0 = material[0, ms], material[0, ms + 1], material[0, ms + 2]
    fer0, feg0, feb0 = material[0, me], material[0, me + 1], material[0, me + 2]
    fsh0 = material[0, MATERIAL.SHININESS]
    far1, fag1, fab1 = material[1, ma], material[1, ma + 1], material[1, ma + 2]
    fdr1, fdg1, fdb1, fda1 = material[1, md], material[1, md + 1], material[1, md + 2], \
        material[1, md + 3]
    fsr1, fsg1, fsb1 = material[1, ms], material[1, ms + 1], material[1, ms + 2]
    fer1, feg1, feb1 = material[1, me], material[1, me + 1], material[1, me + 2]
    fsh1 = material[1, MATERIAL.SHININESS]
    local = model[MODEL.LOCAL_VIEWER] != 0.0
    amr = model[MODEL.AMBIENT]
    amg = model[MODEL.AMBIENT + 1]
    amb = model[MODEL.AMBIENT + 2]
    # (loops of a few rows each: one writing all of mat's rows is not vectorised)
    for i in range(n):
        back = inp[INP_FACE, i] != 0.0
        cr = inp[INP_R, i]
        cg = inp[INP_G, i]
        cb = inp[INP_B, i]
        mat[MAT_AR, i] = _face(back, cr, a0, a1, far0, far1)
        mat[MAT_AG, i] = _face(back, cg, a0, a1, fag0, fag1)
        mat[MAT_AB, i] = _face(back, cb, a0, a1, fab0, fab1)
    for i in range(n):
        back = inp[INP_FACE, i] != 0.0
        cr = inp[INP_R, i]
        cg = inp[INP_G, i]
        cb = inp[INP_B, i]
        ca = inp[INP_A, i]
        mat[MAT_DR, i] = _face(back, cr, d0, d1, fdr0, fdr1)
        mat[MAT_DG, i] = _face(back, cg, d0, d1, fdg0, fdg1)
        mat[MAT_DB, i] = _face(back, cb, d0, d1, fdb0, fdb1)
        mat[MAT_ALPHA, i] = _face(back, ca, d0, d1, fda0, fda1)
    for i in range(n):
        back = inp[INP_FACE, i] != 0.0
        cr = inp[INP_R, i]
        cg = inp[INP_G, i]
        cb = inp[INP_B, i]
        sr = _face(back, cr, s0, s1, fsr0, fsr1)
        sg = _face(back, cg, s0, s1, fsg0, fsg1)
        sb = _face(back, cb, s0, s1, fsb0, fsb1)
        mat[MAT_SR, i] = sr
        mat[MAT_SG, i] = sg
        mat[MAT_SB, i] = sb
        mat[MAT_SH, i] = fsh1 if back else fsh0
        mat[MAT_SPEC, i] = 1.0 if (sr != 0.0) | (sg != 0.0) | (sb != 0.0) else 0.0
    for i in range(n):
        back = inp[INP_FACE, i] != 0.0
        nx = inp[INP_NX, i]
        ny = inp[INP_NY, i]
        nz = inp[INP_NZ, i]
        mat[MAT_NX, i] = -nx if back else nx
        mat[MAT_NY, i] = -ny if back else ny
        mat[MAT_NZ, i] = -nz if back else nz
    for i in range(n):                                 # (the ambient from mat, as set above)
        back = inp[INP_FACE, i] != 0.0
        er = _face(back, inp[INP_R, i], e0, e1, fer0, fer1)
        eg = _face(back, inp[INP_G, i], e0, e1, feg0, feg1)
        eb = _face(back, inp[INP_B, i], e0, e1, feb0, feb1)
        acc[ACC_R, i] = er + mat[MAT_AR, i] * amr
        acc[ACC_G, i] = eg + mat[MAT_AG, i] * amg
        acc[ACC_B, i] = eb + mat[MAT_AB, i] * amb
        acc[ACC_SR, i] = 0.0
        acc[ACC_SG, i] = 0.0
        acc[ACC_SB, i] = 0.0
    if local:                                          # towards the eye
        for i in range(n):
            ex = inp[INP_EX, i]
            ey = inp[INP_EY, i]
            ez = inp[INP_EZ, i]
            vl = math.sqrt(ex * ex + ey * ey + ez * ez)
            ok = vl > 0.0
            mat[MAT_VX, i] = -ex / vl if ok else 0.0
            mat[MAT_VY, i] = -ey / vl if ok else 0.0
            mat[MAT_VZ, i] = -ez / vl if ok else 0.0
    else:
        for i in range(n):
            mat[MAT_VX, i] = 0.0
            mat[MAT_VY, i] = 0.0
            mat[MAT_VZ, i] = 1.0


@span_helper
def _positional(inp, mat, geo, n, lights, k):
    """geo for positional light k: direction, distance attenuation, the spot cone (its power
    left to _powers)."""
    px = lights[k, LIGHT.POSITION]
    py = lights[k, LIGHT.POSITION + 1]
    pz = lights[k, LIGHT.POSITION + 2]
    kc = lights[k, LIGHT.ATTENUATION]
    kl = lights[k, LIGHT.ATTENUATION + 1]
    kq = lights[k, LIGHT.ATTENUATION + 2]
    spot = lights[k, LIGHT.SPOT] != 0.0
    sdx = lights[k, LIGHT.SPOT_DIRECTION]
    sdy = lights[k, LIGHT.SPOT_DIRECTION + 1]
    sdz = lights[k, LIGHT.SPOT_DIRECTION + 2]
    cut = lights[k, LIGHT.COS_CUTOFF]
    powered = lights[k, LIGHT.SPOT_EXPONENT] != 0.0
    for i in range(n):
        lx = px - inp[INP_EX, i]
        ly = py - inp[INP_EY, i]
        lz = pz - inp[INP_EZ, i]
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        far = d > 0.0
        lx = lx / d if far else lx
        ly = ly / d if far else ly
        lz = lz / d if far else lz
        att = 1.0 / (kc + kl * d + kq * d * d)
        cs = -(lx * sdx + ly * sdy + lz * sdz)
        inside = cs > cut
        att = att if (inside or not spot) else 0.0
        geo[GEO_LX, i] = lx
        geo[GEO_LY, i] = ly
        geo[GEO_LZ, i] = lz
        geo[GEO_ATT, i] = att
        geo[GEO_NDL, i] = mat[MAT_NX, i] * lx + mat[MAT_NY, i] * ly + mat[MAT_NZ, i] * lz
        geo[GEO_BASE, i] = max(cs, 0.0)
        geo[GEO_POW, i] = 1.0 if (spot and inside and powered) else 0.0


@span_helper
def _directional(mat, geo, n, lights, k):
    """geo for directional light k: its direction, no attenuation."""
    lx = lights[k, LIGHT.POSITION]
    ly = lights[k, LIGHT.POSITION + 1]
    lz = lights[k, LIGHT.POSITION + 2]
    for i in range(n):
        geo[GEO_LX, i] = lx
        geo[GEO_LY, i] = ly
        geo[GEO_LZ, i] = lz
        geo[GEO_ATT, i] = 1.0
        geo[GEO_NDL, i] = mat[MAT_NX, i] * lx + mat[MAT_NY, i] * ly + mat[MAT_NZ, i] * lz
        geo[GEO_BASE, i] = 0.0
        geo[GEO_POW, i] = 0.0


@span_helper
def _spot_powers(geo, n, e):
    """att *= max(cs, 0) ** e where the cone's power applies (the library's pow, as shade)."""
    for i in range(n):
        if geo[GEO_POW, i] != 0.0:
            geo[GEO_ATT, i] *= geo[GEO_BASE, i] ** e


@span_helper
def _highlight_base(mat, geo, hil, n, phong, light_specular):
    """The highlight's base (R.V or n.H) where it is needed: facing the light, attenuated, both
    specular colours non-zero."""
    for i in range(n):
        lx = geo[GEO_LX, i]
        ly = geo[GEO_LY, i]
        lz = geo[GEO_LZ, i]
        ndl = geo[GEO_NDL, i]
        nx = mat[MAT_NX, i]
        ny = mat[MAT_NY, i]
        nz = mat[MAT_NZ, i]
        vx = mat[MAT_VX, i]
        vy = mat[MAT_VY, i]
        vz = mat[MAT_VZ, i]
        if phong:
            s = (2.0 * ndl * nx - lx) * vx + (2.0 * ndl * ny - ly) * vy + \
                (2.0 * ndl * nz - lz) * vz
        else:
            hx = lx + vx
            hy = ly + vy
            hz = lz + vz
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            s = (nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0
        need = light_specular and ndl > 0.0 and mat[MAT_SPEC, i] != 0.0 and \
            geo[GEO_ATT, i] != 0.0
        hil[HIL_BASE, i] = max(s, 0.0)
        hil[HIL_POW, i] = 1.0 if need else 0.0


@span_helper
def _highlight_powers(mat, hil, n):
    """The highlight: base ** shininess (1 for a shininess of 0), the library's pow."""
    for i in range(n):
        spec = 0.0
        if hil[HIL_POW, i] != 0.0:
            sh = mat[MAT_SH, i]
            spec = 1.0 if sh == 0.0 else hil[HIL_BASE, i] ** sh
        hil[HIL_SPEC, i] = spec


@span_helper
def _accumulate(mat, geo, hil, src, dst, n, lights, k, separate):
    """dst = src + light k's terms, where its attenuation is not 0 (else src)."""
    lar = lights[k, LIGHT.AMBIENT]
    lag = lights[k, LIGHT.AMBIENT + 1]
    lab = lights[k, LIGHT.AMBIENT + 2]
    ldr = lights[k, LIGHT.DIFFUSE]
    ldg = lights[k, LIGHT.DIFFUSE + 1]
    ldb = lights[k, LIGHT.DIFFUSE + 2]
    lsr = lights[k, LIGHT.SPECULAR]
    lsg = lights[k, LIGHT.SPECULAR + 1]
    lsb = lights[k, LIGHT.SPECULAR + 2]
    for i in range(n):
        att = geo[GEO_ATT, i]
        on = att != 0.0
        spec = hil[HIL_SPEC, i]
        diff = max(geo[GEO_NDL, i], 0.0)
        ar = mat[MAT_AR, i]
        ag = mat[MAT_AG, i]
        ab = mat[MAT_AB, i]
        dr = mat[MAT_DR, i]
        dg = mat[MAT_DG, i]
        db = mat[MAT_DB, i]
        sr = mat[MAT_SR, i]
        sg = mat[MAT_SG, i]
        sb = mat[MAT_SB, i]
        r = src[ACC_R, i]
        g = src[ACC_G, i]
        b = src[ACC_B, i]
        spr = src[ACC_SR, i]
        spg = src[ACC_SG, i]
        spb = src[ACC_SB, i]
        if separate:
            nr = r + att * (ar * lar + diff * dr * ldr)
            ng = g + att * (ag * lag + diff * dg * ldg)
            nb = b + att * (ab * lab + diff * db * ldb)
            nsr = spr + att * spec * sr * lsr
            nsg = spg + att * spec * sg * lsg
            nsb = spb + att * spec * sb * lsb
        else:
            nr = r + att * (ar * lar + diff * dr * ldr + spec * sr * lsr)
            ng = g + att * (ag * lag + diff * dg * ldg + spec * sg * lsg)
            nb = b + att * (ab * lab + diff * db * ldb + spec * sb * lsb)
            nsr = spr
            nsg = spg
            nsb = spb
        dst[ACC_R, i] = nr if on else r
        dst[ACC_G, i] = ng if on else g
        dst[ACC_B, i] = nb if on else b
        dst[ACC_SR, i] = nsr if on else spr
        dst[ACC_SG, i] = nsg if on else spg
        dst[ACC_SB, i] = nsb if on else spb


@allocating_helper
def span_scratch(m):
    """The scratch of shade_span for up to m points: (inp, mat, geo, hil, acc0, acc1)."""
    return (np.empty((INP_ROWS, m)), np.empty((MAT_ROWS, m)), np.empty((GEO_ROWS, m)),
            np.empty((HIL_ROWS, m)), np.empty((ACC_ROWS, m)), np.empty((ACC_ROWS, m)))


@span_call
def shade_span(inp, mat, geo, hil, acc0, acc1, n, lights, nlights, material, model, separate):
    """Light the n fragments of ``inp`` (INP_* rows): ``shade`` for each, unclamped.  Returns
    0 or 1: the accumulator (acc0 or acc1) that holds the colours (ACC_R..ACC_B; the specular
    sum in ACC_SR..ACC_SB when ``separate``); the alpha is mat[MAT_ALPHA]."""
    if n > inp.shape[1] or n > mat.shape[1] or n > geo.shape[1] or n > hil.shape[1] or \
            n > acc0.shape[1] or n > acc1.shape[1]:
        return 0
    _materials(inp, mat, acc0, n, material, model)
    phong = model[MODEL.PHONG] != 0.0
    which = 0
    for k in range(nlights):
        if lights[k, LIGHT.POSITIONAL] != 0.0:
            _positional(inp, mat, geo, n, lights, k)
            if lights[k, LIGHT.SPOT] != 0.0 and lights[k, LIGHT.SPOT_EXPONENT] != 0.0:
                _spot_powers(geo, n, lights[k, LIGHT.SPOT_EXPONENT])
        else:
            _directional(mat, geo, n, lights, k)
        ls = LIGHT.SPECULAR
        light_specular = lights[k, ls] != 0.0 or lights[k, ls + 1] != 0.0 or \
            lights[k, ls + 2] != 0.0
        if light_specular:
            _highlight_base(mat, geo, hil, n, phong, light_specular)
            _highlight_powers(mat, hil, n)
        else:                              # a black light: no highlight anywhere
            for i in range(n):
                hil[HIL_SPEC, i] = 0.0
        if which == 0:
            _accumulate(mat, geo, hil, acc0, acc1, n, lights, k, separate)
        else:
            _accumulate(mat, geo, hil, acc1, acc0, n, lights, k, separate)
        which = 1 - which
    return which
