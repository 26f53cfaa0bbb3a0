"""GLU's NURBS renderer (gluNewNurbsRenderer & co.), following SGI's libnurbs as Mesa ships it.

What SGI's GLU does, and so what this does:
- gluNurbsCurve / gluNurbsSurface convert the B-spline to Bezier segments (one per knot span of
  the valid range) and draw each segment through the GL evaluators: glMap1f/glMap2f, glEnable,
  glMapGrid, glEvalMesh, inside glPushAttrib(GL_EVAL_BIT) (surfaces also save and restore the
  polygon mode and set GL_FILL, or GL_LINE for GLU_OUTLINE_POLYGON).
- Curves: the step along each segment comes from the sampling method.  GLU_PATH_LENGTH projects
  the control points through the sampling matrix (modelview x projection, x and y scaled to
  pixels) and bounds the first derivative (mapdesc.cc calcPartialVelocity); too small a step
  halves the segment, up to 6 times (curvesub.cc).  All of it in single precision, as in SGI's
  code, so the number of samples is the same as Mesa's.
- Untrimmed surfaces with GLU_DOMAIN_DISTANCE take SGI's "optimized untrimmed case"
  (subdivider.cc): per Bezier patch, glMapGrid2d(nu, u0, u1, nv, v1, v0) (v reversed) and
  glEvalMesh2 with nu = (int)(u_step * span).  That path is reproduced exactly.
- Other surfaces (GLU_PATH_LENGTH, the default, and GLU_PARAMETRIC_ERROR) go through SGI's
  subdivider and slicer, reproduced for untrimmed patches: the patch's steps from the projected
  control net (patch.cc), halving while a step is below range / GLU_U_STEP, the border
  tessellated at its side steps (arctess.cc), then triangulateRectGen's fans between the border
  and the inner lines (glEvalCoord2f) around one glEvalMesh2 of the inner grid, or
  triangulateRectAux's fans when there are no inner lines.
- Trimmed surfaces are approximated: SGI splits the trimmed region into monotone pieces and
  triangulates each on its own grid (sampleMonoPoly), which is not ported.  Here the grid cells
  of each patch wholly inside the trim loops are glEvalMesh2 runs, and the ring between them and
  the trim loops is one tessellation by softgl's GLU tessellator, drawn with glEvalCoord2f;
  README states the measured difference.
"""
import math

import numpy as np

from .. import gl
from .. import constants as C
from . import tess as _tess

f32 = np.float32

GLU_NURBS_ERROR, GLU_ERROR = 100103, 100103
GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL = 100164, 100165, 100166
GLU_NURBS_COLOR, GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END = 100167, 100168, 100169
GLU_NURBS_BEGIN_DATA, GLU_NURBS_VERTEX_DATA, GLU_NURBS_NORMAL_DATA = 100170, 100171, 100172
GLU_NURBS_COLOR_DATA, GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END_DATA = 100173, 100174, 100175
GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR, GLU_NURBS_RENDERER = 100160, 100161, 100162
GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_PARAMETRIC_TOLERANCE = 100200, 100201, 100202
GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD = 100203, 100204, 100205
GLU_U_STEP, GLU_V_STEP = 100206, 100207
GLU_OBJECT_PARAMETRIC_ERROR, GLU_OBJECT_PATH_LENGTH = 100208, 100209
GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3 = 100210, 100211
GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE = 100215, 100216, 100217
GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH = 100240, 100241
GLU_FILL = 100012
GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
GLU_NURBS_ERROR1 = 100251

NAMES = {k: v for k, v in globals().items() if k.startswith("GLU_")}

MAXORDER = 24                       # SGI's MAXORDER (defines.h)
SUBDIVISIONS = 6                    # Renderhints::subdivisions

# the ranges of the maps SGI's GLUnurbs defines: type -> (rational, coordinates)
_CURVE_TYPES = {C.GL_MAP1_VERTEX_3: (0, 3), C.GL_MAP1_VERTEX_4: (1, 4), C.GL_MAP1_INDEX: (0, 1),
                C.GL_MAP1_COLOR_4: (0, 4), C.GL_MAP1_NORMAL: (0, 3),
                C.GL_MAP1_TEXTURE_COORD_1: (0, 1), C.GL_MAP1_TEXTURE_COORD_2: (0, 2),
                C.GL_MAP1_TEXTURE_COORD_3: (0, 3), C.GL_MAP1_TEXTURE_COORD_4: (1, 4),
                GLU_MAP1_TRIM_2: (0, 2), GLU_MAP1_TRIM_3: (1, 3)}
_SURFACE_TYPES = {C.GL_MAP2_VERTEX_3: (0, 3), C.GL_MAP2_VERTEX_4: (1, 4), C.GL_MAP2_INDEX: (0, 1),
                  C.GL_MAP2_COLOR_4: (0, 4), C.GL_MAP2_NORMAL: (0, 3),
                  C.GL_MAP2_TEXTURE_COORD_1: (0, 1), C.GL_MAP2_TEXTURE_COORD_2: (0, 2),
                  C.GL_MAP2_TEXTURE_COORD_3: (0, 3), C.GL_MAP2_TEXTURE_COORD_4: (1, 4)}
_VERTEX_TYPES = (C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4)
_TRIM_TYPES = (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3)
_CALLBACKS = (GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL, GLU_NURBS_COLOR,
              GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END, GLU_NURBS_BEGIN_DATA,
              GLU_NURBS_VERTEX_DATA, GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR_DATA,
              GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END_DATA)


# --- knots and the conversion to Bezier form -----------------------------------------------

def check_knots(knots, order):
    """Knotvector::validate: 0, or the NURBS error number (1..5) the knot vector earns."""
    n = len(knots)
    if order < 1 or order > MAXORDER:
        return 1
    if n < 2 * order:
        return 2
    if knots[n - 1 - (order - 1)] - knots[order - 1] < 1e-5:
        return 3
    if np.any(knots[1:] < knots[:-1]):
        return 4
    multi = 1
    for k in range(n - 1, 0, -1):            # the last knot is not counted, as in SGI's loop
        if knots[k] - knots[k - 1] < 1e-5:
            multi += 1
            continue
        if multi > order:
            return 5
        multi = 1
    return 5 if multi > order else 0


def breakpoints(knots, order, ncoef):
    """The distinct knot values of the valid range [knots[order-1], knots[ncoef]] and, for
    each span between two of them, the index of its last knot <= the span's start."""
    lo, hi = knots[order - 1], knots[ncoef]
    spans = [i for i in range(order - 1, ncoef) if knots[i] < knots[i + 1]]
    values = [knots[i] for i in spans] + [hi]
    assert values[0] == lo
    return np.array(values, f32), spans


def to_bezier(knots, order, cpts, axis):
    """Bezier control points of every span along ``axis`` of cpts (float64 blossoms, de Boor):
    returns an array with that axis replaced by (span, order)."""
    k = np.asarray(knots, np.float64)
    p = order - 1
    ncoef = cpts.shape[axis]
    values, spans = breakpoints(knots, order, ncoef)
    pts = np.moveaxis(np.asarray(cpts, np.float64), axis, 0)
    out = []
    for i in spans:
        a, b = k[i], k[i + 1]
        seg = []
        for j in range(order):                       # blossom(a^(p-j), b^j)
            args = [a] * (p - j) + [b] * j
            d = [pts[i - p + m] for m in range(order)]
            for r in range(1, p + 1):
                x = args[r - 1]
                for m in range(p, r - 1, -1):
                    idx = i - p + m
                    den = k[idx + p + 1 - r] - k[idx]
                    alpha = 0.0 if den == 0 else (x - k[idx]) / den
                    d[m] = (1 - alpha) * d[m - 1] + alpha * d[m]
            seg.append(d[p])
        out.append(np.stack(seg))
    res = np.stack(out).astype(f32)                  # (span, order, *the other axes)
    return np.moveaxis(res, [0, 1], [axis, axis + 1]), values


class Quilt:
    """One gluNurbsCurve / gluNurbsSurface, as Bezier segments: ``bez`` has shape
    (nspan_s, order_s, [nspan_t, order_t,] ncoords), ``bps`` the breakpoints per direction."""

    def __init__(self, type_, rational, bez, bps, orders):
        self.type, self.rational, self.bez, self.bps, self.orders = \
            type_, rational, bez, bps, orders

    def segment(self, lo, hi):
        """(control points, their domain) of the Bezier segment holding [lo, hi] per direction
        (Quilt::select: the last span that contains it)."""
        idx, dom = [], []
        for d in range(len(self.bps)):
            b = self.bps[d]
            j = len(b) - 2
            while j > 0 and not (b[j] <= lo[d] and hi[d] <= b[j + 1]):
                j -= 1
            idx.append(j)
            dom += [b[j], b[j + 1]]
        if len(idx) == 1:
            return self.bez[idx[0]], dom
        return self.bez[idx[0], :, idx[1]], dom


def merged_breakpoints(quilts, d):
    """Quilt::getRange: every quilt's breakpoints, sorted, duplicates dropped, cut to the range
    all quilts share."""
    lo = max(q.bps[d][0] for q in quilts)
    hi = min(q.bps[d][-1] for q in quilts)
    allb = np.unique(np.concatenate([q.bps[d] for q in quilts]))
    return allb[(allb >= lo) & (allb <= hi)]


# --- SGI's sampling arithmetic (single precision) ------------------------------------------

def xform_sampling(smat, pts, rational):
    """Mapdesc::xformRational / xformNonrational through the 4x4 ``smat`` (row-vector form),
    with the C code's order of float operations.  pts (..., 3 or 4) -> (..., 4)."""
    x, y, z = pts[..., 0], pts[..., 1], pts[..., 2]
    out = []
    for i in range(4):
        acc = x * smat[0, i] + y * smat[1, i]
        acc = acc + z * smat[2, i]
        acc = acc + (pts[..., 3] * smat[3, i] if rational else smat[3, i])
        out.append(acc.astype(f32))
    return np.stack(out, -1)


def project(h):
    """Mapdesc::project: homogeneous -> inhomogeneous; None where the weights change sign."""
    w = h[..., 3]
    s = np.sign(w.reshape(-1)[0])
    if np.any(np.sign(w) != s):
        return None
    with np.errstate(divide="ignore", invalid="ignore"):
        return (h[..., :3] / w[..., None]).astype(f32)


def _mag(diff):
    """x*x + y*y + z*z accumulated in float, as calcPartialVelocity does."""
    m = f32(0) + diff[..., 0] * diff[..., 0]
    m = m + diff[..., 1] * diff[..., 1]
    return (m + diff[..., 2] * diff[..., 2]).astype(f32)


def curve_velocity(p, partial, rng):
    """Mapdesc::calcPartialVelocity for a curve: the maximum magnitude of the ``partial``-th
    derivative of the Bezier control points p (order, 3)."""
    t = p.astype(f32)
    for _ in range(partial):
        t = (t[1:] - t[:-1]).astype(f32)
    mx = f32(max(0.0, float(_mag(t).max()))) if len(t) else f32(0)
    fac = f32(1)
    inv = f32(1) / f32(rng)
    n = len(p)
    for k in range(n - 1, n - 1 - partial, -1):
        fac = f32(fac * f32(f32(k) * inv))
    return f32(fac * f32(math.sqrt(mx)))


def surface_velocity(p, sp, tp, srange, trange, side=None):
    """The 2-D calcPartialVelocity: p (sorder, torder, 3) projected control points.  Returns
    the bound over the whole patch and, for side 0 (1), the bounds along its first and last
    column (row): (max, (first, last))."""
    t = p.astype(f32)
    for _ in range(sp):
        t = (t[1:] - t[:-1]).astype(f32)
    for _ in range(tp):
        t = (t[:, 1:] - t[:, :-1]).astype(f32)
    mag = _mag(t)
    fac = f32(1)
    invs, invt = f32(1.0 / float(srange)), f32(1.0 / float(trange))
    for s in range(p.shape[0] - 1, p.shape[0] - 1 - sp, -1):
        fac = f32(fac * f32(f32(s) * invs))
    for s in range(p.shape[1] - 1, p.shape[1] - 1 - tp, -1):
        fac = f32(fac * f32(f32(s) * invt))
    mx = f32(fac * f32(math.sqrt(max(0.0, float(mag.max())))))
    if side is None:
        return mx, None
    edges = (mag[:, 0], mag[:, -1]) if side == 0 else (mag[0, :], mag[-1, :])
    dist = tuple(f32(fac * f32(math.sqrt(max(0.0, float(e.max()))))) for e in edges)
    return mx, dist


class Patchspec:
    """One direction's sampling of a patch (patch.h Patchspec): the interior step, the steps
    along the two borders across it, and whether the patch needs splitting."""

    def __init__(self, rng):
        self.range = f32(rng)
        self.single_step()
        self.minstepsize = f32(0)

    def single_step(self):
        self.stepsize = self.sidestep0 = self.sidestep1 = f32(abs(self.range))

    def fixed(self, mx):
        st = f32(self.range / mx) if mx >= 1 else self.range
        self.stepsize = self.sidestep0 = self.sidestep1 = self.minstepsize = f32(abs(st))


def subdivide(src, v):
    """Mapdesc::subdivide (de Casteljau at v along axis 0): (lower, upper) halves, float."""
    v = f32(v)
    mv = f32(1) - v
    work = src.astype(f32).copy()
    lower = np.empty_like(work)
    n = len(work)
    for i in range(n):
        lower[i] = work[0]
        for q in range(n - 1 - i):
            work[q] = (work[q] * mv + work[q + 1] * v).astype(f32)
    return lower, work


def clip_cull(cpts, cmat, rational):
    """Mapdesc::cullCheck over all control points: True when every point is outside one and the
    same clip plane (CULL_TRIVIAL_REJECT)."""
    h = xform_sampling(cmat, cpts.reshape(-1, cpts.shape[-1]), rational).astype(np.float64)
    w = h[:, 3:4]
    xyz = h[:, :3]
    inside_pos = np.concatenate([xyz <= w, xyz >= -w], 1)
    inside_neg = np.concatenate([xyz <= -w, xyz >= w], 1)
    inside = np.where(w > 0, inside_pos, inside_neg)
    inside[w[:, 0] == 0] = True
    return not inside.any(axis=0).all()


# --- the renderer --------------------------------------------------------------------------

class NurbsRenderer:
    """The state of one gluNewNurbsRenderer object (SGI's GLUnurbs + NurbsTessellator)."""

    def __init__(self):
        self.sampling_tolerance = f32(50.0)
        self.parametric_tolerance = f32(0.5)
        self.sampling_method = GLU_PATH_LENGTH
        self.is_domain_distance = False      # SGI sets it for GLU_DOMAIN_DISTANCE, never clears
        self.u_step = f32(100.0)
        self.v_step = f32(100.0)
        self.domain_u_rate = f32(100.0)
        self.domain_v_rate = f32(100.0)
        self.display_mode = GLU_FILL
        self.culling = False
        self.auto_load = True
        self.tessellator_mode = False
        self.callbacks = {}
        self.user_data = None
        self.error_callback = None
        self.smat = np.eye(4, dtype=f32)
        self.cmat = np.eye(4, dtype=f32)
        self.in_surface = self.in_curve = self.in_trim = 0
        self.valid = True
        self._reset()

    def _reset(self):
        self.quilts = []            # surface quilts, or the curve's quilts
        self.trims = []             # loops: lists of ("pwl", points) / ("nurbs", Quilt)
        self.curve_kind = None      # "nurbs" / "pwl" inside the current curve

    # errors: SGI's errorHandler posts GLU_NURBS_ERROR1 - 1 + number
    def nurbs_error(self, number):
        self.post(GLU_NURBS_ERROR1 - 1 + number)

    def post(self, code):
        if self.error_callback is not None:
            self.error_callback(code)

    # matrices -----------------------------------------------------------------------------
    def load_gl_matrices(self):
        mv = np.asarray(gl.glGetFloatv(C.GL_MODELVIEW_MATRIX), f32).reshape(4, 4)
        pr = np.asarray(gl.glGetFloatv(C.GL_PROJECTION_MATRIX), f32).reshape(4, 4)
        self.use_matrices(mv, pr, np.asarray(gl.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1))

    def use_matrices(self, model, proj, viewport):
        """useGLMatrices: vmat = model x proj (row-vector form, float), then the sampling matrix
        scales x and y by half the viewport and drops z."""
        m1 = np.asarray(model, f32).reshape(4, 4)
        m2 = np.asarray(proj, f32).reshape(4, 4)
        vmat = np.empty((4, 4), f32)
        for i in range(4):
            for j in range(4):
                acc = f32(m1[i, 0] * m2[0, j]) + f32(m1[i, 1] * m2[1, j])
                acc = f32(acc + f32(m1[i, 2] * m2[2, j]))
                vmat[i, j] = f32(acc + f32(m1[i, 3] * m2[3, j]))
        self.cmat = vmat.copy()
        xs = f32(0.5 * float(viewport[2]))
        ys = f32(0.5 * float(viewport[3]))
        s = vmat.copy()
        s[:, 0] = vmat[:, 0] * xs
        s[:, 1] = vmat[:, 1] * ys
        s[:, 2] = 0
        self.smat = s

    def bgnrender(self):
        if self.auto_load:
            self.load_gl_matrices()

    # step sizes -----------------------------------------------------------------------------
    def _method(self):
        return self.sampling_method

    def curve_steps(self, quilts, seg_pts, rng):
        """Curvelist::getstepsize for the curves of one (sub)segment: (stepsize, needs split)."""
        stepsize = f32(rng)
        for q, pts in zip(quilts, seg_pts):
            if q.type not in _VERTEX_TYPES:
                continue                 # N_NOSAMPLING maps: step = range, no split
            method = self._method()
            maxrate = self.u_step
            if method == GLU_DOMAIN_DISTANCE:
                s = f32(maxrate * f32(rng))
                st = f32(f32(rng) / s) if s >= 1 else f32(rng)
                mn = st
            elif method in (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR):
                proj = project(pts)
                if proj is None:
                    st = f32(f32(rng) / maxrate) if maxrate >= 1 else f32(rng)
                    mn = st
                else:
                    t = self.sampling_tolerance
                    if method == GLU_PARAMETRIC_ERROR:
                        d = curve_velocity(proj, 2, rng)
                        st = f32(math.sqrt(f32(f32(8.0) * t) / d)) if d > 0 else f32(rng)
                    else:
                        d = curve_velocity(proj, 1, rng)
                        st = f32(t / d) if d > 0 else f32(rng)
                    mn = f32(f32(rng) / maxrate) if maxrate > 0 else f32(0)
            else:                        # the object-space methods: setstepsize(maxrate)
                st = f32(f32(rng) / maxrate) if maxrate >= 1 else f32(rng)
                mn = st
            if st < mn:
                st = f32(0)              # Curve::clamp with SGI's clamp factor 0
            stepsize = min(stepsize, st)
            if st < mn:
                return stepsize, True
        return stepsize, False

    def surface_steps(self, spts, srange, trange):
        """Patch::getstepsize for one Bezier patch of the vertex map (its control points spts
        already in sampling space): the Patchspecs of s and t."""
        method = self._method()
        ps, pt = Patchspec(srange), Patchspec(trange)
        sr, tr = ps.range, pt.range
        if method == GLU_DOMAIN_DISTANCE:
            ps.fixed(f32(self.u_step * sr))
            pt.fixed(f32(self.v_step * tr))
            return ps, pt
        proj = project(spts)
        if proj is None or method not in (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR,
                                          GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR):
            ps.fixed(self.u_step)
            pt.fixed(self.v_step)
            return ps, pt
        ps.minstepsize = f32(sr / self.u_step) if self.u_step > 0 else f32(0)
        pt.minstepsize = f32(tr / self.v_step) if self.v_step > 0 else f32(0)
        if method in (GLU_PATH_LENGTH, GLU_OBJECT_PATH_LENGTH):
            t1 = self.sampling_tolerance
            ms, msv = surface_velocity(proj, 1, 0, sr, tr, 0)
            mt, mtv = surface_velocity(proj, 0, 1, sr, tr, 1)

            def side(v, rng):
                return f32(t1 / v) if f32(v * rng) > t1 else rng
            if ms != 0 and mt != 0:
                ds = f32(float(t1) / (2.0 * float(ms)))       # C: t1 / (2.0*ms), in double
                dt = f32(float(t1) / (2.0 * float(mt)))
                ps.stepsize = ds if ds < sr else sr
                pt.stepsize = dt if dt < tr else tr
                ps.sidestep0, ps.sidestep1 = side(msv[0], sr), side(msv[1], sr)
                pt.sidestep0, pt.sidestep1 = side(mtv[0], tr), side(mtv[1], tr)
            elif ms != 0:
                ps.stepsize = f32(t1 / ms) if t1 < f32(ms * sr) else sr
                ps.sidestep0, ps.sidestep1 = side(msv[0], sr), side(msv[1], sr)
                pt.single_step()
            elif mt != 0:
                ps.single_step()
                pt.stepsize = f32(t1 / mt) if t1 < f32(mt * tr) else tr
                pt.sidestep0, pt.sidestep1 = side(mtv[0], tr), side(mtv[1], tr)
            return ps, pt
        # GLU_PARAMETRIC_ERROR (patch.cc), in double where the C code's constants are double
        t2 = float(self.parametric_tolerance)
        ss, ssv = surface_velocity(proj, 2, 0, sr, tr, 0)
        st, _ = surface_velocity(proj, 1, 1, sr, tr, None)
        tt, ttv = surface_velocity(proj, 0, 2, sr, tr, 1)
        ss, st, tt = abs(float(ss)), abs(float(st)), abs(float(tt))
        srf, trf = float(sr), float(tr)

        def side2(v, cut):
            return f32(math.sqrt(2.0 * t2 / float(v))) if float(v) > cut else None
        scut, tcut = 2.0 * t2 / (srf * srf), 2.0 * t2 / (trf * trf)
        if ss != 0 and tt != 0:
            ttq, ssq = math.sqrt(ss), math.sqrt(tt)
            ds = f32(math.sqrt(4 * t2 * ttq / (ss * ttq + st * ssq)))
            dt = f32(math.sqrt(4 * t2 * ssq / (tt * ssq + st * ttq)))
            ps.stepsize, pt.stepsize = min(ds, sr), min(dt, tr)
        elif ss != 0:
            x = trf * st
            ps.stepsize = min(f32((math.sqrt(x * x + 8.0 * t2 * ss) - x) / ss), sr)
            pt.single_step()
        elif tt != 0:
            x = srf * st
            ps.single_step()
            pt.stepsize = min(f32((math.sqrt(x * x + 8.0 * t2 * tt) - x) / tt), tr)
        elif 4.0 * t2 > st * srf * trf:
            ps.single_step()
            pt.single_step()
            return ps, pt
        else:
            area = 4.0 * t2 / st
            ps.stepsize = min(f32(math.sqrt(area * srf / trf)), sr)
            pt.stepsize = min(f32(math.sqrt(area * trf / srf)), tr)
            return ps, pt
        if ss != 0:
            ps.sidestep0 = side2(ssv[0], scut) or sr
            ps.sidestep1 = side2(ssv[1], scut) or sr
        if tt != 0:
            pt.sidestep0 = side2(ttv[0], tcut) or tr
            pt.sidestep1 = side2(ttv[1], tcut) or tr
        return ps, pt

    # drawing ----------------------------------------------------------------------------------
    def draw_curve(self):
        quilts = [q for q in self.quilts]
        if not quilts:
            return
        bps = merged_breakpoints(quilts, 0)
        gl.glPushAttrib(C.GL_EVAL_BIT)                    # bgnmap1f
        try:
            for i in range(len(bps) - 1):
                pta, ptb = bps[i], bps[i + 1]
                seg_pts = []
                for q in quilts:
                    pts, dom = q.segment([pta], [ptb])
                    gl.glMap1f(q.type, dom[0], dom[1], pts)
                    gl.glEnable(q.type)
                    if self.culling and q.type in _VERTEX_TYPES and \
                            clip_cull(pts, self.cmat, q.rational):
                        seg_pts = None
                        break
                    sp = xform_sampling(self.smat, pts, q.rational) \
                        if q.type in _VERTEX_TYPES else None
                    # Curve::Curve cuts the segment down to [pta, ptb]
                    if sp is not None and dom[0] != pta:
                        sp = subdivide(sp, (pta - dom[0]) / (dom[1] - dom[0]))[1]
                    if sp is not None and dom[1] != ptb:
                        lo = max(dom[0], pta)
                        sp = subdivide(sp, (ptb - lo) / (dom[1] - lo))[0]
                    seg_pts.append(sp)
                if seg_pts is None:
                    continue
                self._curve_split(quilts, seg_pts, f32(pta), f32(ptb), SUBDIVISIONS)
        finally:
            gl.glPopAttrib()                               # endmap1f

    def _curve_split(self, quilts, seg_pts, r0, r1, subdivisions):
        """curvesub.cc samplingSplit."""
        rng = f32(r1 - r0)
        stepsize, needs = self.curve_steps(quilts, seg_pts, rng)
        if needs and subdivisions > 0:
            mid = f32(f32(r0 + r1) * f32(0.5))
            d = f32(f32(mid - r0) / rng)
            lower, upper = [], []
            for sp in seg_pts:
                if sp is None:
                    lower.append(None)
                    upper.append(None)
                else:
                    lo, up = subdivide(sp, d)
                    lower.append(lo)
                    upper.append(up)
            self._curve_split(quilts, lower, r0, mid, subdivisions - 1)
            self._curve_split(quilts, upper, mid, r1, subdivisions - 1)
            return
        with np.errstate(divide="ignore"):
            q = float(f32(rng / stepsize)) if stepsize != 0 else math.inf
        if not math.isfinite(q) or q > 2 ** 31:
            return                      # SGI's (long) of inf: a negative grid, GL_INVALID_VALUE
        nu = 1 + int(q)
        gl.glMapGrid1f(nu, r0, r1)
        gl.glEvalMesh1(C.GL_LINE, 0, nu)

    def draw_surface(self):
        quilts = self.quilts
        if not quilts:
            return
        if self.culling and any(q.type in _VERTEX_TYPES and
                                clip_cull(q.bez, self.cmat, q.rational) for q in quilts):
            return                       # Quilt::isCulled: CULL_TRIVIAL_REJECT
        sb, tb = merged_breakpoints(quilts, 0), merged_breakpoints(quilts, 1)
        outline_patch = self.display_mode == GLU_OUTLINE_PATCH
        line = self.display_mode != GLU_FILL
        trimmed = bool(self.trims)
        loops = self._trim_loops(self._trim_rate(quilts, sb, tb)) if trimmed else None
        gl.glPushAttrib(C.GL_EVAL_BIT)                     # bgnmap2f
        saved = np.asarray(gl.glGetIntegerv(C.GL_POLYGON_MODE)).reshape(-1)
        gl.glPolygonMode(C.GL_FRONT_AND_BACK, C.GL_LINE if line else C.GL_FILL)
        try:
            for i in range(len(sb) - 1):
                for j in range(len(tb) - 1):
                    pta, ptb = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
                    vpts = None
                    for q in quilts:
                        pts, dom = q.segment(pta, ptb)
                        gl.glMap2f(q.type, dom[0], dom[1], dom[2], dom[3], pts)
                        gl.glEnable(q.type)
                        if q.type in _VERTEX_TYPES:
                            vpts = (q, pts, dom)
                    # Patchlist::get_uorder/get_vorder (the slicer's "linear" cases)
                    self._orders = np.array(quilts[0].orders)
                    if self.is_domain_distance and not outline_patch and not trimmed:
                        nu = max(1, int(f32(self.domain_u_rate * f32(ptb[0] - pta[0]))))
                        nv = max(1, int(f32(self.domain_v_rate * f32(ptb[1] - pta[1]))))
                        gl.glMapGrid2d(nu, pta[0], ptb[0], nv, ptb[1], pta[1])
                        gl.glEvalMesh2(C.GL_LINE if line else C.GL_FILL, 0, nu, 0, nv)
                        continue
                    self._sliced_patch(vpts, pta, ptb, line, outline_patch, loops)
        finally:
            gl.glPopAttrib()
            gl.glPolygonMode(C.GL_FRONT, int(saved[0]))
            gl.glPolygonMode(C.GL_BACK, int(saved[-1]))

    def _trim_rate(self, quilts, sb, tb):
        """Quilt::findRates: the domain step trim curves are sampled at, min over the quilts of
        0.4 x their range and of each patch's step over its side (at most 1)."""
        rate = [f32(min(f32(0.4 * float(q.bps[d][-1] - q.bps[d][0])) for q in quilts))
                for d in (0, 1)]
        for q in quilts:
            if q.type not in _VERTEX_TYPES:
                continue
            for i in range(len(sb) - 1):
                for j in range(len(tb) - 1):
                    pta, ptb = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
                    pts, dom = q.segment(pta, ptb)
                    ps, pt = self.surface_steps(xform_sampling(self.smat, pts, q.rational),
                                                f32(ptb[0] - pta[0]), f32(ptb[1] - pta[1]))
                    for d, spec in ((0, ps), (1, pt)):
                        edge = f32(min(abs(float(ptb[d] - pta[d])), 1.0))
                        rate[d] = min(rate[d], f32(spec.stepsize / edge))
        return min(rate)

    def _sliced_patch(self, vpts, pta, ptb, line, outline_patch, loops):
        """One Bezier patch the way SGI's subdivider and slicer take it (splitInT ->
        samplingSplit -> render -> Slicer::slice_new)."""
        spts = None
        if vpts is not None:
            q, pts, dom = vpts
            spts = xform_sampling(self.smat, pts, q.rational)
        lo = (f32(pta[0]), f32(pta[1]))
        hi = (f32(ptb[0]), f32(ptb[1]))
        border = {"bottom": None, "right": None, "top": None, "left": None}
        mode = C.GL_LINE if line else C.GL_FILL
        self._sampling_split(spts, lo, hi, border, SUBDIVISIONS, 0, mode, outline_patch, loops)

    def _sampling_split(self, spts, lo, hi, border, subdivisions, param, mode, outline_patch,
                        loops):
        """Subdivider::samplingSplit on a rectangle: its steps, its border arcs tessellated
        (those not yet: None), halved while the step is below the minimum (SGI's Patchlist
        tests the s direction's need for both, so the halving alternates t, s, t, ...)."""
        sr, tr = f32(hi[0] - lo[0]), f32(hi[1] - lo[1])
        if spts is None:
            ps, pt = Patchspec(sr), Patchspec(tr)
        else:
            ps, pt = self.surface_steps(spts, sr, tr)
        (s0, t0), (s1, t1) = lo, hi
        # Subdivider::tessellate: the arcs still Bezier get their points (arctess.cc pwl_*)
        if border["bottom"] is None:
            border["bottom"] = _pwl_up(s0, s1, ps.sidestep0)     # s at t0, s0 -> s1
        if border["right"] is None:
            border["right"] = _pwl_up(t0, t1, pt.sidestep1)      # t at s1, t0 -> t1
        if border["top"] is None:
            border["top"] = _pwl_down(s1, s0, ps.sidestep1)      # s at t1, s1 -> s0
        if border["left"] is None:
            border["left"] = _pwl_down(t1, t0, pt.sidestep0)     # t at s0, t1 -> t0
        if outline_patch:
            # Subdivider::outline -> Slicer::outline: each border arc, its points in reverse
            arcs = ([(s0, t) for t in border["left"]], [(s, t1) for s in border["top"]],
                    [(s1, t) for t in border["right"]], [(s, t0) for s in border["bottom"]])
            closed = None if loops is None else [[tuple(p) for p in np.concatenate([lp, lp[:1]])]
                                                 for lp in loops]
            for arc in (arcs if loops is None else closed):
                gl.glBegin(C.GL_LINE_STRIP)
                for u, v in reversed(arc):
                    gl.glEvalCoord2f(float(u), float(v))
                gl.glEnd()
            return
        needs = ps.stepsize < ps.minstepsize
        if needs and subdivisions > 0 and loops is None:
            param = 1 - param
            mid = f32(f32(lo[param] + hi[param]) * f32(0.5))
            d = f32(f32(mid - lo[param]) / (sr if param == 0 else tr))
            low_b, up_b = _split_border(border, param, mid)
            if param == 0:
                lower, upper = subdivide(spts, d)
                self._sampling_split(lower, lo, (mid, hi[1]), low_b, subdivisions - 1, param,
                                     mode, outline_patch, loops)
                self._sampling_split(upper, (mid, lo[1]), hi, up_b, subdivisions - 1, param,
                                     mode, outline_patch, loops)
            else:
                lower, upper = subdivide(np.swapaxes(spts, 0, 1), d)
                self._sampling_split(np.swapaxes(lower, 0, 1), lo, (hi[0], mid), low_b,
                                     subdivisions - 1, param, mode, outline_patch, loops)
                self._sampling_split(np.swapaxes(upper, 0, 1), (lo[0], mid), hi, up_b,
                                     subdivisions - 1, param, mode, outline_patch, loops)
            return
        # Slicer::slice_new: how many lines cross the patch
        du, dv = abs(ps.stepsize), abs(pt.stepsize)
        n_u = 2 if du > sr else 3 + int(f32(sr / du))
        n_v = 2 if dv >= tr else 2 + int(f32(tr / dv))
        if loops is not None:
            nu, nv = max(1, n_u - 1), max(1, n_v - 1)
            gl.glMapGrid2d(nu, s0, s1, nv, t1, t0)
            _trimmed_patch(loops, lo, hi, nu, nv, mode)
            return
        if n_u <= 2 or n_v <= 2:
            top = [(x, t1) for x in border["top"]]
            left = [(s0, y) for y in border["left"]]
            bot = [(x, t0) for x in border["bottom"]]
            right = [(s1, y) for y in border["right"]]
            ulinear, vlinear = self._orders == 2
            if vlinear or (not ulinear and len(top) + len(bot) >= len(left) + len(right)):
                _rect_aux(top, bot, left, right)
            else:
                _rect_aux(left, right, bot, top)
            return
        _rect_gen(s0, t0, s1, t1, border["bottom"], border["right"], border["top"],
                  border["left"], n_u - 2, n_v - 2, mode)

    def _trim_loops(self, geo_stepsize):
        """Every trim loop as one closed (n, 2) polyline in the domain."""
        loops = []
        for loop in self.trims:
            pts = []
            for kind, data in loop:
                if kind == "pwl":
                    p = data
                else:
                    p = _sample_trim_curve(data, geo_stepsize)
                if pts and np.allclose(pts[-1][-1], p[0]):
                    p = p[1:]
                pts.append(p)
            poly = np.concatenate(pts)
            if len(poly) > 1 and np.allclose(poly[0], poly[-1]):
                poly = poly[:-1]
            loops.append(poly)
        return loops


def _cut(vals, mid, ascending):
    """intersect.cc arc_split on an axis-aligned arc: (the part before mid, the part after),
    sharing the vertex at mid (an existing one, or a new one)."""
    vals = list(vals)
    before = [x for x in vals if (x < mid if ascending else x > mid)]
    after = [x for x in vals if (x > mid if ascending else x < mid)]
    return before + [mid], [mid] + after


def _split_border(border, param, mid):
    """Subdivider::split of a rectangle's four arcs at s = mid (param 0) or t = mid: the lower
    and upper rectangles' arcs, the new arc along the cut still Bezier (None)."""
    if param == 0:
        b_lo, b_up = _cut(border["bottom"], mid, True)
        t_up, t_lo = _cut(border["top"], mid, False)
        return ({"bottom": b_lo, "right": None, "top": t_lo, "left": border["left"]},
                {"bottom": b_up, "right": border["right"], "top": t_up, "left": None})
    r_lo, r_up = _cut(border["right"], mid, True)
    l_up, l_lo = _cut(border["left"], mid, False)
    return ({"bottom": border["bottom"], "right": r_lo, "top": None, "left": l_lo},
            {"bottom": None, "right": r_up, "top": border["top"], "left": l_up})


def _nsteps(large, small, rate):
    """arctess.cc steps_function: max(1, 1 + (int)((large - small) / rate))."""
    return max(1, 1 + int(f32(f32(large - small) / f32(rate))))


def _pwl_up(a, b, rate):
    """pwl_bottom / pwl_right: a < b in float running sums, the last point b itself."""
    n = _nsteps(b, a, rate)
    step = f32(f32(b - a) / f32(n))
    vals, x = [], f32(a)
    for _ in range(n):
        vals.append(x)
        x = f32(x + step)
    return vals + [f32(b)]


def _pwl_down(a, b, rate):
    """pwl_top / pwl_left: from a down to b > ... (b < a); the sums run up from b."""
    n = _nsteps(a, b, rate)
    step = f32(f32(a - b) / f32(n))
    vals, x = [None] * (n + 1), f32(b)
    for i in range(n, 0, -1):
        vals[i] = x
        x = f32(x + step)
    vals[0] = f32(a)
    return vals


def _fan(points):
    gl.glBegin(C.GL_TRIANGLE_FAN)
    for u, v in points:
        gl.glEvalCoord2f(float(u), float(v))
    gl.glEnd()


def _eval_strip(upper, v_upper, lower, v_lower, swap):
    """glsurfeval.cc evalUStrip (evalVStrip with swap: the values are v and the fixed
    coordinate u): the triangle fans between two rows of increasing values."""
    def pt(val, fixed):
        return (fixed, val) if swap else (val, fixed)
    n_up, n_lo = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, pt(upper[0], v_upper)
    else:
        i, j, left = 0, 1, pt(lower[0], v_lower)
    while True:
        if i >= n_up:
            if j < n_lo - 1:
                _fan([left] + [pt(lower[k], v_lower) for k in range(j, n_lo)])
            return
        if j >= n_lo:
            if i < n_up - 1:
                _fan([left] + [pt(upper[k], v_upper) for k in range(n_up - 1, i - 1, -1)])
            return
        if upper[i] <= lower[j]:
            k = i
            while k < n_up and not upper[k] > lower[j]:
                k += 1
            k -= 1
            _fan([pt(lower[j], v_lower)] + [pt(upper[m], v_upper) for m in range(k, i - 1, -1)]
                 + [left])
            i, left = k + 1, pt(upper[k], v_upper)
        else:
            k = j
            fan = [pt(upper[i], v_upper), left]
            while k < n_lo and not lower[k] >= upper[i]:
                fan.append(pt(lower[k], v_lower))
                k += 1
            _fan(fan)
            j, left = k, pt(lower[k - 1], v_lower)


def _rect_aux(top, bot, left, right):
    """slicer.cc triangulateRectAux: a rectangle with no inner lines, as fans from its corners'
    neighbours (and a quad strip between top and bottom when both have inner points).  Each side
    is a list of (u, v) in the loop's direction (top right to left, then left, bottom, right)."""
    nt, nb, nl, nr = len(top), len(bot), len(left), len(right)
    d = nl // 2
    if nt == 2:
        _fan([top[0]] + left + bot[1:nb - 1])
        _fan([bot[nb - 2]] + right)
        return
    if nb == 2:
        _fan([bot[0]] + right + top[1:nt - 1])
        _fan([top[nt - 2]] + left)
        return
    _fan([top[nt - 2]] + left[:d + 1])
    _fan([bot[1], top[nt - 2]] + left[d:])
    d = nr // 2
    if d < nr - 1:
        _fan([top[1]] + right[d:])
    _fan([bot[nb - 2]] + right[:d + 1] + [top[1]])
    topd_left, topd_right, botd_left, botd_right = nt - 2, 1, 1, nb - 2
    if nt < nb:
        delta = nb - nt
        half = delta // 2
        botd_left, botd_right = 1 + half, nb - 2 - (delta - half)
        if botd_left > 1:
            _fan([top[nt - 2]] + bot[1:botd_left + 1])
        if botd_right < nb - 2:
            _fan([top[1]] + bot[botd_right:nb - 1])
    elif nt > nb:
        delta = nt - nb
        half = delta // 2
        topd_left, topd_right = nt - 2 - half, 1 + delta - half
        if topd_left < nt - 2:
            _fan([bot[1]] + top[topd_left:nt - 1])
        if topd_right > 1:
            _fan([bot[nb - 2]] + top[1:topd_right + 1])
    if topd_left <= topd_right:
        return
    gl.glBegin(C.GL_QUAD_STRIP)
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        for u, v in (top[i], bot[j]):
            gl.glEvalCoord2f(float(u), float(v))
        j += 1
    gl.glEnd()


def _rect_gen(s0, t0, s1, t1, bottom, right, top, left, n_ulines, n_vlines, mode):
    """slicer.cc triangulateRectGen: n_ulines x n_vlines inner grid lines evenly spaced (float
    running sums), fans between each border and the nearest inner line, then the inner grid as
    one glEvalMesh2."""
    u_step = f32(f32(s1 - s0) / f32(n_ulines + 1))
    v_step = f32(f32(t1 - t0) / f32(n_vlines + 1))
    u_val, x = [], f32(s0 + u_step)
    for _ in range(n_ulines):
        u_val.append(x)
        x = f32(x + u_step)
    v_val, x = [], f32(t0 + v_step)
    for _ in range(n_vlines):
        v_val.append(x)
        x = f32(x + v_step)
    _eval_strip(top[::-1], t1, u_val, v_val[-1], False)         # top: upper = the border
    _eval_strip(u_val, v_val[0], bottom, t0, False)              # bottom: lower = the border
    _eval_strip(left[::-1], s0, v_val, u_val[0], True)           # left
    _eval_strip(v_val, u_val[-1], right, s1, True)               # right
    if n_ulines > 1 and n_vlines > 1:                            # triangulateRectCenter
        gl.glMapGrid2d(n_ulines - 1, u_val[0], u_val[-1], n_vlines - 1, v_val[-1], v_val[0])
        gl.glEvalMesh2(mode, 0, n_ulines - 1, 0, n_vlines - 1)


def _bernstein_to_power(order):
    """gl_Bernstein[order-1]: row r gives the coefficient of t**(order-1-r) from the Bezier
    points."""
    n = order - 1
    m = np.zeros((order, order))
    for r in range(order):
        k = n - r
        for j in range(k + 1):
            m[r, j] = math.comb(n, k) * math.comb(k, j) * (-1) ** (k - j)
    return m.astype(f32)


def _sample_trim_curve(q, geo_stepsize):
    """A NURBS trim curve (GLU_MAP1_TRIM_2 / _3) as a polyline, each Bezier span as SGI's
    ArcTessellator::tessellateNonlinear samples it: (int)(size / (geo_stepsize * arc_stepsize))
    even steps (size: the larger side of the control points' box, arc_stepsize: 1 / the
    velocity bound), the points by Horner's rule on the power basis in single precision."""
    out = []
    order = q.bez.shape[1]
    mat = _bernstein_to_power(order)
    for span in range(q.bez.shape[0]):
        cp = q.bez[span].astype(f32)
        xy = (cp[:, :2] / cp[:, 2:3]).astype(f32) if q.rational else cp[:, :2]
        d = (xy[1:] - xy[:-1]).astype(f32)
        mag = (f32(0) + d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]).astype(f32)
        vmax = f32(f32(order - 1) * f32(math.sqrt(float(mag.max()))))
        arc_step = f32(1.0 / float(vmax)) if vmax > 1.0 else f32(1.0)
        step = f32(f32(geo_stepsize) * arc_step)
        size = max(float(cp[:, 0].max() - cp[:, 0].min()), float(cp[:, 1].max() - cp[:, 1].min()))
        nsteps = max(1, int(f32(f32(size) / step)))
        dp = f32(1.0 / nsteps)
        coeffs = []
        for c in range(cp.shape[1]):
            row = []
            for r in range(order):
                acc = f32(0)
                for j in range(order):
                    acc = f32(acc + f32(mat[r, j] * cp[j, c]))
                row.append(acc)
            coeffs.append(row)
        pts = [xy[0]]
        for k in range(1, nsteps):                  # one Horner sum per step, as SGI's loop
            t = f32(dp * f32(k))
            val = []
            for row in coeffs:
                acc = row[0]
                for r in range(1, order):
                    acc = f32(f32(acc * t) + row[r])
                val.append(acc)
            pts.append(np.array([val[0] / val[2], val[1] / val[2]] if q.rational else val[:2],
                                f32))
        pts.append(xy[-1])
        out.append(np.array(pts, np.float64) if span == 0 else np.array(pts[1:], np.float64))
    return np.concatenate(out)


def _inside(loops, pts):
    """Odd winding (even-odd over all loops) of points (N, 2): bool (N,)."""
    inside = np.zeros(len(pts), bool)
    x, y = pts[:, 0:1], pts[:, 1:2]
    for loop in loops:
        a, b = loop, np.roll(loop, -1, axis=0)
        cross = ((a[:, 1] > y) != (b[:, 1] > y))
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        inside ^= (cross & (x < xint)).sum(axis=1) % 2 == 1
    return inside


def _cell_hit(loops, u, v):
    """Grid cells (nv, nu) that a trim-loop edge passes through or touches: the edges sampled
    at a quarter of the smaller cell side, a point on a grid line marking both cells."""
    nu, nv = len(u) - 1, len(v) - 1
    hit = np.zeros((nv, nu), bool)
    h = min(np.diff(u).min(), np.diff(v).min()) / 4
    for loop in loops:
        a, b = loop, np.roll(loop, -1, axis=0)
        n = np.maximum(1, np.ceil(np.hypot(*(b - a).T) / h)).astype(int)
        k = np.repeat(np.arange(len(a)), n + 1)
        f = np.concatenate([np.linspace(0, 1, m + 1) for m in n])[:, None]
        pts = a[k] * (1 - f) + b[k] * f
        for side in ("left", "right"):
            i = np.clip(np.searchsorted(u, pts[:, 0], side) - 1, 0, nu - 1)
            for vside in ("left", "right"):
                j = np.clip(np.searchsorted(v, pts[:, 1], vside) - 1, 0, nv - 1)
                hit[j, i] = True
    return hit


def _trimmed_patch(loops, pta, ptb, nu, nv, mode):
    """The grid cells of [pta, ptb] wholly inside the trim loops (and touching no trim edge) as
    glEvalMesh2 runs (grid: glMapGrid2d(nu, u0, u1, nv, v1, v0), row j counting down from v1);
    the rest of the trimmed region in the patch tessellated, every triangle edge drawn in
    GL_LINE mode as SGI's GLU_OUTLINE_POLYGON draws its triangles'."""
    u = np.linspace(float(pta[0]), float(ptb[0]), nu + 1)
    v = np.linspace(float(pta[1]), float(ptb[1]), nv + 1)
    hit = _cell_hit(loops, u, v)
    centers = np.stack(np.meshgrid((u[:-1] + u[1:]) / 2, (v[:-1] + v[1:]) / 2), -1).reshape(-1, 2)
    inside = _inside(loops, centers).reshape(nv, nu) & ~hit
    for j in range(nv):                           # cell row j spans v[j]..v[j+1]
        row = np.concatenate([[False], inside[j], [False]]).astype(np.int8)
        starts = np.flatnonzero(np.diff(row) == 1)
        ends = np.flatnonzero(np.diff(row) == -1)
        jj = nv - 1 - j                           # grid rows count down from v1
        for s, e in zip(starts, ends):
            gl.glEvalMesh2(mode, int(s), int(e), jj, jj + 1)
    # the ring between the trim loops and those cells, within this patch: one tessellation
    # whose contours are the trim loops, the patch (both counter-clockwise: winding 2 where
    # both hold) and the cells' outline (clockwise, so the cells drop to 1); the triangles join
    # trim vertices to grid vertices as SGI's sampleMonoPoly strips do
    t = _tess.gluNewTess()
    _tess.gluTessProperty(t, _tess.GLU_TESS_WINDING_RULE, _tess.GLU_TESS_WINDING_ABS_GEQ_TWO)
    _tess.gluTessNormal(t, 0, 0, 1)
    _tess.gluTessCallback(t, _tess.GLU_TESS_BEGIN, gl.glBegin)
    _tess.gluTessCallback(t, _tess.GLU_TESS_END, gl.glEnd)
    _tess.gluTessCallback(t, _tess.GLU_TESS_VERTEX, lambda d: gl.glEvalCoord2f(d[0], d[1]))
    _tess.gluTessCallback(t, _tess.GLU_TESS_COMBINE, lambda c, d, w: (c[0], c[1]))
    _tess.gluTessBeginPolygon(t, None)
    patch = [(u[0], v[0]), (u[-1], v[0]), (u[-1], v[-1]), (u[0], v[-1])]
    for contour in list(loops) + [patch] + _cells_outline(inside, u, v):
        _tess.gluTessBeginContour(t)
        for p in contour:
            _tess.gluTessVertex(t, (float(p[0]), float(p[1]), 0.0), (float(p[0]), float(p[1])))
        _tess.gluTessEndContour(t)
    _tess.gluTessEndPolygon(t)


def _cells_outline(inside, u, v):
    """The outline of the union of the cells marked in ``inside`` (nv, nu), as clockwise closed
    loops of grid points: each cell's edges reversed, the edges two cells share dropped."""
    nv, nu = inside.shape
    edges = {}
    for j, i in np.argwhere(inside):
        corners = [(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)]       # clockwise
        for a, b in zip(corners, corners[1:] + corners[:1]):
            if (b, a) in edges:
                del edges[(b, a)]
            else:
                edges[(a, b)] = True
    succ = {}
    for a, b in edges:
        succ.setdefault(a, []).append(b)
    loops = []
    while succ:
        start = next(iter(succ))
        loop, cur = [start], start
        while True:
            nxt = succ[cur].pop()
            if not succ[cur]:
                del succ[cur]
            if nxt == start:
                break
            loop.append(nxt)
            cur = nxt
        loops.append([(u[i], v[j]) for i, j in loop])
    return loops


# --- the GLU entry points (PyOpenGL's signatures) -------------------------------------------

def _nurb(n, what):
    if not isinstance(n, NurbsRenderer):
        raise TypeError(f"{what} needs a renderer from gluNewNurbsRenderer(), got "
                        f"{type(n).__name__}")
    return n


def _floats(data, what, ndim):
    try:
        a = np.asarray(data, np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{what}: expected a sequence of numbers, got {data!r}") from e
    if a.ndim != ndim:
        raise ValueError(f"{what}: needs a {ndim}-dimensional array, got shape {a.shape}")
    return a.astype(f32)


def gluNewNurbsRenderer():
    return NurbsRenderer()


def gluDeleteNurbsRenderer(nurb):
    n = _nurb(nurb, "gluDeleteNurbsRenderer")
    if n.in_trim:
        n.nurbs_error(12)                       # NurbsTessellator's destructor
    n.in_surface = n.in_curve = n.in_trim = 0
    n._reset()


def gluNurbsCallback(nurb, which, function):
    n = _nurb(nurb, "gluNurbsCallback")
    if which == GLU_NURBS_ERROR:
        n.error_callback = function
    elif which in _CALLBACKS:
        n.callbacks[which] = function
    else:                                        # as PyOpenGL (which never reaches GLU)
        raise ValueError(f"gluNurbsCallback: no NURBS callback {which!r}")


def gluNurbsCallbackData(nurb, userData):
    _nurb(nurb, "gluNurbsCallbackData").user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluNurbsProperty(nurb, property, value):
    n = _nurb(nurb, "gluNurbsProperty")
    value = f32(value)
    if property == GLU_AUTO_LOAD_MATRIX:
        n.auto_load = bool(value)
    elif property == GLU_CULLING:
        n.culling = value != 0
    elif property == GLU_SAMPLING_METHOD:
        if value == GLU_DOMAIN_DISTANCE:
            n.is_domain_distance = True
        elif value in (GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR):
            n.auto_load = False
            n.smat = np.eye(4, dtype=f32)
        elif value not in (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR):
            n.post(GLU_INVALID_VALUE)
            return
        n.sampling_method = int(value)
    elif property == GLU_SAMPLING_TOLERANCE:
        n.sampling_tolerance = value
    elif property == GLU_PARAMETRIC_TOLERANCE:
        n.parametric_tolerance = value
    elif property == GLU_DISPLAY_MODE:
        if value not in (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH):
            n.post(GLU_INVALID_VALUE)
            return
        n.display_mode = int(value)
    elif property in (GLU_U_STEP, GLU_V_STEP):
        steps = max(value, f32(0))               # Mapdesc::setProperty clamps at 0
        if property == GLU_U_STEP:
            n.u_step, n.domain_u_rate = steps, value
        else:
            n.v_step, n.domain_v_rate = steps, value
    elif property == GLU_NURBS_MODE:
        if value == GLU_NURBS_RENDERER:
            n.tessellator_mode = False
        elif value == GLU_NURBS_TESSELLATOR:
            raise NotImplementedError("gluNurbsProperty(GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR):"
                                      " softgl's GLU NURBS renders only (GLU_NURBS_RENDERER)")
        else:
            n.post(GLU_INVALID_ENUM)
    else:
        n.post(GLU_INVALID_ENUM)


def gluGetNurbsProperty(nurb, property, value=None):
    """The property's value as a float (PyOpenGL returns it when ``value`` is not given)."""
    n = _nurb(nurb, "gluGetNurbsProperty")
    got = {GLU_AUTO_LOAD_MATRIX: float(n.auto_load), GLU_CULLING: float(n.culling),
           GLU_SAMPLING_METHOD: float(n.sampling_method),
           GLU_SAMPLING_TOLERANCE: float(n.sampling_tolerance),
           GLU_PARAMETRIC_TOLERANCE: float(n.parametric_tolerance),
           GLU_U_STEP: float(n.u_step), GLU_V_STEP: float(n.v_step),
           GLU_DISPLAY_MODE: float(n.display_mode),
           GLU_NURBS_MODE: float(GLU_NURBS_RENDERER)}.get(property)
    if got is None:
        n.post(GLU_INVALID_ENUM)
        return 0.0
    if value is not None:
        try:
            value[0] = got
        except TypeError:
            pass
    return got


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    _nurb(nurb, "gluLoadSamplingMatrices").use_matrices(
        np.asarray(model, f32).reshape(-1)[:16], np.asarray(perspective, f32).reshape(-1)[:16],
        np.asarray(view).reshape(-1)[:4])


def gluBeginSurface(nurb):
    n = _nurb(nurb, "gluBeginSurface")
    if n.in_surface:
        n.nurbs_error(27)
        gluEndSurface(n)
    n.in_surface = 1
    n.bgnrender()
    n.valid = True
    n._reset()


def gluEndSurface(nurb):
    n = _nurb(nurb, "gluEndSurface")
    if n.in_trim:
        n.nurbs_error(12)
        gluEndTrim(n)
    if not n.in_surface:
        n.nurbs_error(13)
        return
    n.in_surface = 0
    try:
        if n.valid:
            n.draw_surface()
    finally:
        n._reset()


def gluBeginCurve(nurb):
    n = _nurb(nurb, "gluBeginCurve")
    if n.in_curve:
        n.nurbs_error(6)
        gluEndCurve(n)
    n.in_curve = 1
    n.curve_kind = None
    if not n.in_trim:
        n.bgnrender()
        n.valid = True
        n.quilts = []


def gluEndCurve(nurb):
    n = _nurb(nurb, "gluEndCurve")
    if not n.in_curve:
        n.nurbs_error(7)
        return
    n.in_curve = 0
    if n.in_trim:
        return
    if not n.valid:
        n.quilts = []
        return
    if n.curve_kind == "nurbs":
        n.draw_curve()
    else:
        n.nurbs_error(9)                       # SGI draws no pwl curve (nor an empty one)
    n.quilts = []


def gluBeginTrim(nurb):
    n = _nurb(nurb, "gluBeginTrim")
    if not n.in_surface:
        n.nurbs_error(15)
        gluBeginSurface(n)
        n.in_surface = 2
    if n.in_trim:
        n.nurbs_error(16)
        gluEndTrim(n)
    n.in_trim = 1
    n.trims.append([])


def gluEndTrim(nurb):
    n = _nurb(nurb, "gluEndTrim")
    if not n.in_trim:
        n.nurbs_error(17)
        return
    n.in_trim = 0
    if not n.trims[-1]:
        n.nurbs_error(18)
        n.valid = False


def _add_curve_piece(n, kind, data):
    """do_pwlcurve / do_nurbscurve: a piece of the current curve (of a trim loop, or the curve
    being drawn)."""
    single = not n.in_curve
    if single:
        gluBeginCurve(n)
        n.in_curve = 2
    if n.curve_kind is None:
        n.curve_kind = kind
    elif n.curve_kind != kind:
        n.nurbs_error(21 if kind == "pwl" else 24)
        n.valid = False
        return
    if n.in_trim:
        n.trims[-1].append((kind, data))
    else:
        n.quilts.append(data)
    if single:
        gluEndCurve(n)


def gluPwlCurve(nurb, data, type):
    n = _nurb(nurb, "gluPwlCurve")
    if type not in _TRIM_TYPES:
        raise ValueError(f"gluPwlCurve: unrecognised type constant {type!r} (GLU_MAP1_TRIM_2 or "
                         f"GLU_MAP1_TRIM_3)")
    k = 2 if type == GLU_MAP1_TRIM_2 else 3
    try:
        pts = np.asarray(data, np.float64).reshape(-1).astype(f32)
    except (TypeError, ValueError) as e:
        raise TypeError(f"gluPwlCurve: expected a sequence of numbers, got {data!r}") from e
    pts = pts[: len(pts) // k * k].reshape(-1, k)
    if not n.in_trim:
        n.nurbs_error(19)
        return
    if k == 3:
        pts = pts[:, :2] / pts[:, 2:3]
    _add_curve_piece(n, "pwl", pts.astype(np.float64))


def _pyopengl_order_check(order, nknots, name):
    # PyOpenGL's own checks (OpenGL.GLU.glunurbs.checkOrder/checkKnots) raise GLUError
    if order < 1:
        raise ValueError(f"{name} should be 1 or more, is {order}")
    if order > 8:
        raise ValueError(f"{name} should be 8 or less, is {order}")
    if nknots < 2 * order:
        raise ValueError(f"Knotcount must be at least 2x {name} is {nknots} should be at least "
                         f"{2 * order}")


def gluNurbsCurve(nurb, knots, control, type):
    """PyOpenGL's form: knots (k,), control (n, stride); the order is k - n."""
    n = _nurb(nurb, "gluNurbsCurve")
    knots = _floats(knots, "gluNurbsCurve knots", 1)
    ctl = _floats(control, "gluNurbsCurve control points", 2)
    order = len(knots) - len(ctl)
    _pyopengl_order_check(order, len(knots), "order of NURBS curve")
    if np.any(knots[1:] < knots[:-1]):
        raise ValueError("knots of NURBS curve has a decreasing knot")
    if type not in _CURVE_TYPES:
        n.nurbs_error(35)
        n.valid = False
        return
    rational, ncoords = _CURVE_TYPES[type]
    if ctl.shape[1] < ncoords:
        raise ValueError(f"gluNurbsCurve: type needs {ncoords} coordinates per control point, "
                         f"the control array has {ctl.shape[1]}")
    status = check_knots(knots, order)
    if status:
        n.nurbs_error(status)
        return
    bez, bps = to_bezier(knots, order, ctl[:, :ncoords], 0)
    _add_curve_piece(n, "nurbs", Quilt(type, rational, bez, [bps], [order]))


def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    """PyOpenGL's form: control (ns, nt, stride); the orders are len(sKnots) - ns and
    len(tKnots) - nt."""
    n = _nurb(nurb, "gluNurbsSurface")
    sk = _floats(sKnots, "gluNurbsSurface sKnots", 1)
    tk = _floats(tKnots, "gluNurbsSurface tKnots", 1)
    ctl = _floats(control, "gluNurbsSurface control points", 3)
    so, to = len(sk) - ctl.shape[0], len(tk) - ctl.shape[1]
    _pyopengl_order_check(so, len(sk), "sOrder of NURBS surface")
    _pyopengl_order_check(to, len(tk), "tOrder of NURBS surface")
    for k, name in ((sk, "sKnots"), (tk, "tKnots")):
        if np.any(k[1:] < k[:-1]):
            raise ValueError(f"{name} of NURBS surface has a decreasing knot")
    single = not n.in_surface
    if single:
        gluBeginSurface(n)
        n.in_surface = 2
    if type not in _SURFACE_TYPES:
        n.nurbs_error(35)
        n.valid = False
    else:
        rational, ncoords = _SURFACE_TYPES[type]
        if ctl.shape[2] < ncoords:
            raise ValueError(f"gluNurbsSurface: type needs {ncoords} coordinates per control "
                             f"point, the control array has {ctl.shape[2]}")
        status = check_knots(sk, so) or check_knots(tk, to)
        if status:
            n.nurbs_error(status)
        else:
            bez, sb = to_bezier(sk, so, ctl[..., :ncoords], 0)   # (ss, so, nt, k)
            bez, tb = to_bezier(tk, to, bez, 2)                  # (ss, so, ts, to, k)
            n.quilts.append(Quilt(type, rational, bez, [sb, tb], [so, to]))
    if single:
        gluEndSurface(n)


__all__ = ["gluNewNurbsRenderer", "gluDeleteNurbsRenderer", "gluNurbsCallback",
           "gluNurbsCallbackData", "gluNurbsCallbackDataEXT", "gluNurbsProperty",
           "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluBeginSurface", "gluEndSurface",
           "gluBeginCurve", "gluEndCurve", "gluBeginTrim", "gluEndTrim", "gluPwlCurve",
           "gluNurbsCurve", "gluNurbsSurface"] + [k for k in NAMES if k not in
                                                 ("GLU_FILL", "GLU_ERROR", "GLU_INVALID_ENUM",
                                                  "GLU_INVALID_VALUE")]
