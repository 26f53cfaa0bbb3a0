"""Evaluators (5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2, glEvalMesh1/2,
GL_AUTO_NORMAL and glGetMap*, evaluated as Mesa evaluates them.

Mesa keeps the control points in single precision and evaluates Bézier maps with a Horner
scheme (``math/m_eval.c``); with GL_AUTO_NORMAL the vertex map is evaluated by de Casteljau
instead, which yields the two partial derivatives whose cross product is the normal.  Both are
ported here term for term in float32, vectorised over every grid point of a draw.  Mesa's mesh
loops step the parameter by repeated float addition (``u += du``); the grid parameters here are
the same running sums.

Evaluated values reach the pipeline through the public calls only: glEvalMesh evaluates its
whole grid at once and draws it from vertex arrays (one glDrawElements of the triangle strips'
triangles, or one glDrawArrays per line strip); glEvalCoord / glEvalPoint inside glBegin/glEnd
issue glColor / glTexCoord / glNormal / glVertex.  As in Mesa (``vbo_exec_EvalCoord*``), the
current colour, normal and texture coordinates are the same afterwards as before.

In a display list, glEvalMesh is recorded as a call, and a glEvalCoord / glEvalPoint between
glBegin and glEnd leaves a placeholder vertex in the list's batch (softgl.api.lists): both are
evaluated when the list is called, with the maps, grid and GL_AUTO_NORMAL then in force, as in
Mesa (whose lists loop such a glBegin/glEnd back through the immediate calls).
"""
import numpy as np

from .. import constants as C
from .. import pipeline
from ..context import current
from .geometry import (glColor4f, glColorPointer, glDrawArrays, glDrawElements, glNormal3f,
                       glNormalPointer, glTexCoord1f, glTexCoord2f, glTexCoord3f, glTexCoord4f,
                       glVertex3f, glVertex4f, glVertexPointer)
from ._entry import as_enum, as_float, as_int, entry, reject
from .attrib import glPopClientAttrib, glPushClientAttrib
from .texture import glTexCoordPointer
from .query import register
from .state import glDisableClientState, glEnableClientState

__all__ = ["glMap1f", "glMap1d", "glMap2f", "glMap2d", "glMapGrid1f", "glMapGrid1d", "glMapGrid2f",
           "glMapGrid2d", "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord1fv", "glEvalCoord1dv",
           "glEvalCoord2f", "glEvalCoord2d", "glEvalCoord2fv", "glEvalCoord2dv", "glEvalPoint1",
           "glEvalPoint2", "glEvalMesh1", "glEvalMesh2", "glGetMapfv", "glGetMapdv", "glGetMapiv"]

f32 = np.float32
MAX_EVAL_ORDER = 30                      # GL_MAX_EVAL_ORDER, as Mesa

# components per control point (table 5.1)
MAP1_SIZES = {C.GL_MAP1_VERTEX_3: 3, C.GL_MAP1_VERTEX_4: 4, C.GL_MAP1_INDEX: 1,
              C.GL_MAP1_COLOR_4: 4, C.GL_MAP1_NORMAL: 3, C.GL_MAP1_TEXTURE_COORD_1: 1,
              C.GL_MAP1_TEXTURE_COORD_2: 2, C.GL_MAP1_TEXTURE_COORD_3: 3,
              C.GL_MAP1_TEXTURE_COORD_4: 4}
MAP2_SIZES = {t + (C.GL_MAP2_COLOR_4 - C.GL_MAP1_COLOR_4): k for t, k in MAP1_SIZES.items()}
_ANY_SIZES = {**MAP1_SIZES, **MAP2_SIZES}
_INITIAL = {"vertex": (0.0, 0.0, 0.0, 1.0), "index": (1.0,), "color": (1.0, 1.0, 1.0, 1.0),
            "normal": (0.0, 0.0, 1.0), "texcoord": (0.0, 0.0, 0.0, 1.0)}


def _initial_point(target):
    base = target - (C.GL_MAP2_COLOR_4 if target >= C.GL_MAP2_COLOR_4 else C.GL_MAP1_COLOR_4)
    kind = ("color", "index", "normal", "texcoord", "texcoord", "texcoord", "texcoord", "vertex",
            "vertex")[base]
    k = (MAP1_SIZES if target < C.GL_MAP2_COLOR_4 else MAP2_SIZES)[target]
    return np.array(_INITIAL[kind][:k], f32)


class Map:
    """One evaluator map: control points (uorder[, vorder], k) float32, its domain and the
    reciprocal domain lengths Mesa stores (0 before any glMap: the initial maps have order 1)."""

    def __init__(self, points, domain, inverse):
        self.points = points
        self.domain = domain              # (u1, u2) or (u1, u2, v1, v2), float32
        self.inverse = inverse            # (1 / (u2 - u1),) or (.., 1 / (v2 - v1)), float32

    @property
    def order(self):
        return self.points.shape[:-1]


class Grid:
    """glMapGrid1 / glMapGrid2 (GL_EVAL_BIT): segments, domain and Mesa's float steps."""

    def __init__(self):
        self.un1, self.u1_1, self.u2_1 = 1, f32(0), f32(1)
        self.du1 = f32(1)
        self.un2, self.u1_2, self.u2_2, self.vn2, self.v1_2, self.v2_2 = 1, f32(0), f32(1), 1, \
            f32(0), f32(1)
        self.du2, self.dv2 = f32(1), f32(1)


def _maps(st):
    """The context's evaluator maps (not part of any attribute group), made on first use."""
    maps = getattr(st, "eval_maps", None)
    if maps is None:
        maps = {}
        for t in MAP1_SIZES:
            maps[t] = Map(_initial_point(t)[None, :], (f32(0), f32(1)), (f32(0),))
        for t in MAP2_SIZES:
            maps[t] = Map(_initial_point(t)[None, None, :], (f32(0), f32(1), f32(0), f32(1)),
                          (f32(0), f32(0)))
        st.eval_maps = maps
    return maps


def _grid(st):
    """The grid state; glPushAttrib(GL_EVAL_BIT) saves ``st.eval_grid`` (None: the initial)."""
    grid = getattr(st, "eval_grid", None)
    if grid is None:
        grid = st.eval_grid = Grid()
    return grid


# --- Mesa's evaluation, vectorised: t and the results are arrays over the points --------------

_INV = [f32(0)] + [f32(1) / f32(i) for i in range(1, MAX_EVAL_ORDER + 1)]


def _horner(cp, t):
    """_math_horner_bezier_curve: cp a list of `order` control points, each (k,) or (N, k);
    t (N, 1) float32 -> (N, k)."""
    order = len(cp)
    if order < 2:
        return np.broadcast_to(cp[0], np.broadcast_shapes(np.shape(cp[0]), t.shape)).astype(f32)
    bincoeff = f32(order - 1)
    s = f32(1) - t
    out = s * cp[0] + (bincoeff * t) * cp[1]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * f32(order - i)
        bincoeff = bincoeff * _INV[i]
        out = s * out + (bincoeff * powert) * cp[i]
        powert = powert * t
    return out


def _horner_surf(cn, u, v):
    """_math_horner_bezier_surf: cn (uorder, vorder, k); u, v (N, 1) -> (N, k)."""
    uorder, vorder = cn.shape[:2]
    if vorder > uorder:
        if uorder >= 2:
            cp = [_horner([cn[i, j] for i in range(uorder)], u) for j in range(vorder)]
            return _horner(cp, v)
        return _horner([cn[0, j] for j in range(vorder)], v)
    if vorder > 1:
        cp = [_horner([cn[i, j] for j in range(vorder)], v) for i in range(uorder)]
        return _horner(cp, u)
    return _horner([cn[i, 0] for i in range(uorder)], u)


class _Scratch(dict):
    """Mesa's DCN scratch net.  For uorder > vorder >= 3 its last bilinear step runs one
    iteration past the points the first step wrote, reading scratch memory never set; what it
    computes from them is never used in the point or the derivatives.  Unset entries read 0."""

    def __missing__(self, key):
        return f32(0)


def _de_casteljau_surf(cn, u, v):
    """_math_de_casteljau_surf: the point and the (unscaled) partial derivatives, each (N, k),
    with Mesa's case analysis and operation order."""
    uorder, vorder = cn.shape[:2]
    us, vs = f32(1) - u, f32(1) - v
    minorder = min(uorder, vorder)
    if minorder == 1:
        # Mesa reads past the control points here (undefined); a map of order 1 in u or v has
        # no derivative in that direction, so the normal is left at zero
        zero = np.zeros(np.broadcast_shapes(u.shape, cn.shape[2:]), f32)
        return _horner_surf(cn, u, v), zero, zero
    CN = lambda i, j: cn[i, j]  # noqa: E731
    D = _Scratch()                                  # DCN(i, j) -> (N, k)
    if minorder < 3:
        if uorder == vorder:                        # both 2 (or 1: treated as bilinear by Mesa)
            du = vs * (CN(1, 0) - CN(0, 0)) + v * (CN(1, 1) - CN(0, 1))
            dv = us * (CN(0, 1) - CN(0, 0)) + u * (CN(1, 1) - CN(1, 0))
            out = us * (vs * CN(0, 0) + v * CN(0, 1)) + u * (vs * CN(1, 0) + v * CN(1, 1))
            return out, du, dv
        if minorder == uorder:
            D[1, 0] = CN(1, 0) - CN(0, 0)
            D[0, 0] = us * CN(0, 0) + u * CN(1, 0)
            for j in range(vorder - 1):
                D[1, j + 1] = CN(1, j + 1) - CN(0, j + 1)
                D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                D[0, j + 1] = us * CN(0, j + 1) + u * CN(1, j + 1)
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            dv = D[0, 1] - D[0, 0]
            du = vs * D[1, 0] + v * D[1, 1]
            out = vs * D[0, 0] + v * D[0, 1]
            return out, du, dv
        D[0, 1] = CN(0, 1) - CN(0, 0)               # minorder == vorder
        D[0, 0] = vs * CN(0, 0) + v * CN(0, 1)
        for i in range(uorder - 1):
            D[i + 1, 1] = CN(i + 1, 1) - CN(i + 1, 0)
            D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
            D[i + 1, 0] = vs * CN(i + 1, 0) + v * CN(i + 1, 1)
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
        du = D[1, 0] - D[0, 0]
        dv = us * D[0, 1] + u * D[1, 1]
        out = us * D[0, 0] + u * D[1, 0]
        return out, du, dv

    # first bilinear de Casteljau step, then the remaining ones until the second last
    for i in range(uorder - 1):
        D[i, 0] = us * CN(i, 0) + u * CN(i + 1, 0)
        for j in range(vorder - 1):
            D[i, j + 1] = us * CN(i, j + 1) + u * CN(i + 1, j + 1)
            D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    for h in range(2, minorder - 1):
        for i in range(uorder - h):
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            for j in range(vorder - h):
                D[i, j + 1] = us * D[i, j + 1] + u * D[i + 1, j + 1]
                D[i, j] = vs * D[i, j] + v * D[i, j + 1]
    if uorder == vorder:
        du = vs * (D[1, 0] - D[0, 0]) + v * (D[1, 1] - D[0, 1])
        dv = us * (D[0, 1] - D[0, 0]) + u * (D[1, 1] - D[1, 0])
        out = us * (vs * D[0, 0] + v * D[0, 1]) + u * (vs * D[1, 0] + v * D[1, 1])
        return out, du, dv
    if minorder == uorder:
        D[2, 0] = D[1, 0] - D[0, 0]
        D[0, 0] = us * D[0, 0] + u * D[1, 0]
        for j in range(vorder - 1):
            D[2, j + 1] = D[1, j + 1] - D[0, j + 1]
            D[2, j] = vs * D[2, j] + v * D[2, j + 1]
            D[0, j + 1] = us * D[0, j + 1] + u * D[1, j + 1]
            D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
        dv = D[0, 1] - D[0, 0]
        du = vs * D[2, 0] + v * D[2, 1]
        out = vs * D[0, 0] + v * D[0, 1]
        return out, du, dv
    D[0, 2] = D[0, 1] - D[0, 0]                     # minorder == vorder
    D[0, 0] = vs * D[0, 0] + v * D[0, 1]
    for i in range(uorder - 1):
        D[i + 1, 2] = D[i + 1, 1] - D[i + 1, 0]
        D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
        D[i + 1, 0] = vs * D[i + 1, 0] + v * D[i + 1, 1]
        D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    for h in range(minorder, uorder - 1):
        for i in range(uorder - h):
            D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
            D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
    du = D[1, 0] - D[0, 0]
    dv = us * D[0, 2] + u * D[1, 2]
    out = us * D[0, 0] + u * D[1, 0]
    return out, du, dv


def _auto_normal(vertex, du, dv):
    """Mesa's GL_AUTO_NORMAL: du x dv (rational maps: the quotient rule's numerators), then
    NORMALIZE_3FV, in float32."""
    if vertex.shape[1] == 4:
        w = vertex[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * vertex[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * vertex[:, :3]
    n = np.empty((len(vertex), 3), f32)
    n[:, 0] = du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1]
    n[:, 1] = du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2]
    n[:, 2] = du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0]
    length = n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]
    nonzero = length != 0
    scale = np.where(nonzero, f32(1) / np.sqrt(np.where(nonzero, length, f32(1))), f32(1))
    return n * scale[:, None]


def _active(st, dims):
    """The enabled maps Mesa evaluates (vbo_exec_eval_update): attribute -> map target.  Vertex
    4 before 3 and texture coordinates 4 before 3, 2, 1; colour index maps are ignored (RGBA)."""
    en = st.enabled
    base = C.GL_MAP1_COLOR_4 if dims == 1 else C.GL_MAP2_COLOR_4
    out = {}
    if en[base]:
        out["color"] = base
    for k in (4, 3, 2, 1):
        if en[base + 2 + k]:                      # GL_MAPn_TEXTURE_COORD_k
            out["texcoord"] = base + 2 + k
            break
    if en[base + 2]:
        out["normal"] = base + 2
    if en[base + 8]:
        out["vertex"] = base + 8
    elif en[base + 7]:
        out["vertex"] = base + 7
    return out


def _evaluate(st, dims, u, v=None):
    """Evaluate the active maps at parameters u (and v), float32 (N,) -> {attribute: (N, k)}."""
    maps = _maps(st)
    out = {}
    u = np.asarray(u, f32).reshape(-1, 1)
    v = None if v is None else np.asarray(v, f32).reshape(-1, 1)
    for attr, target in _active(st, dims).items():
        m = maps[target]
        uu = (u - m.domain[0]) * m.inverse[0]
        if dims == 1:
            out[attr] = _horner(list(m.points), uu)
            continue
        vv = (v - m.domain[2]) * m.inverse[1]
        if attr == "vertex" and st.enabled[C.GL_AUTO_NORMAL]:
            out[attr], du, dv = _de_casteljau_surf(m.points, uu, vv)
            out["normal"] = _auto_normal(out[attr], du, dv)
        else:
            out[attr] = _horner_surf(m.points, uu, vv)
    for attr, a in out.items():
        out[attr] = np.broadcast_to(a, (len(u), a.shape[1]))
    return out


# --- emitting the evaluated vertices through the public calls ------------------------------

_TEXCOORD = {1: glTexCoord1f, 2: glTexCoord2f, 3: glTexCoord3f, 4: glTexCoord4f}


def _emit_one(st, values):
    """One glEvalCoord between glBegin and glEnd: the evaluated attributes for this vertex only
    (the current ones are restored afterwards, as Mesa does)."""
    if "vertex" not in values:
        return                                    # no vertex map: the call has no effect
    saved = st.color, st.normal
    if "color" in values:
        glColor4f(*values["color"][0].tolist())
    if "texcoord" in values:
        tc = values["texcoord"][0].tolist()
        _TEXCOORD[len(tc)](*tc)
    if "normal" in values:
        glNormal3f(*values["normal"][0].tolist())
    p = values["vertex"][0].tolist()
    (glVertex4f if len(p) == 4 else glVertex3f)(*p)
    st.color, st.normal = saved


def _draw_arrays(values, draws):
    """Draw evaluated vertices from vertex arrays.  ``draws``: a list of ("arrays", mode, first,
    count) and ("elements", mode, indices) items.  Client array state is restored afterwards."""
    glPushClientAttrib(C.GL_CLIENT_VERTEX_ARRAY_BIT)
    try:
        pos = np.ascontiguousarray(values["vertex"], np.float64)
        glVertexPointer(pos.shape[1], C.GL_DOUBLE, 0, pos)
        glEnableClientState(C.GL_VERTEX_ARRAY)
        for attr, enable, pointer in (("color", C.GL_COLOR_ARRAY, glColorPointer),
                                      ("normal", C.GL_NORMAL_ARRAY, glNormalPointer)):
            if attr in values:
                a = np.ascontiguousarray(values[attr], np.float64)
                if attr == "color":
                    pointer(4, C.GL_DOUBLE, 0, a)
                else:
                    pointer(C.GL_DOUBLE, 0, a)
                glEnableClientState(enable)
            else:
                glDisableClientState(enable)
        if "texcoord" in values:
            tc = np.ascontiguousarray(values["texcoord"], np.float64)
            glTexCoordPointer(tc.shape[1], C.GL_DOUBLE, 0, tc)
            glEnableClientState(C.GL_TEXTURE_COORD_ARRAY)
        for d in draws:
            if d[0] == "arrays":
                glDrawArrays(d[1], d[2], d[3])
            else:
                glDrawElements(d[1], len(d[2]), C.GL_UNSIGNED_INT, d[2])
    finally:
        glPopClientAttrib()


def _steps(start, step, n):
    """Mesa's ``for (u = start; ...; u += step)``: n float32 running sums."""
    if n <= 0:
        return np.zeros(0, f32)
    a = np.full(n, step, f32)
    a[0] = start
    return np.add.accumulate(a, dtype=f32)


# --- entry points ---------------------------------------------------------------------------

def _check_map_common(u1, u2, order):
    if u1 == u2:
        reject(C.GL_INVALID_VALUE)
    if order < 1 or order > MAX_EVAL_ORDER:
        reject(C.GL_INVALID_VALUE)


def _points_flat(points, what):
    try:
        return np.asarray(points, np.float64).astype(f32)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: points must be an array of numbers, got "
                        f"{type(points).__name__}") from None


def _map1(target, u1, u2, stride, order, points, what):
    target = as_enum(target, "target")
    u1, u2 = f32(as_float(u1, "u1")), f32(as_float(u2, "u2"))
    stride, order = as_int(stride, "stride"), as_int(order, "order")
    _check_map_common(u1, u2, order)
    # Mesa's order of checks: the target's size (of any map target), the stride, then whether
    # the target is a 1D map
    k = _ANY_SIZES.get(target)
    if k is None:
        reject(C.GL_INVALID_ENUM)
    if stride < k:
        reject(C.GL_INVALID_VALUE)
    if target not in MAP1_SIZES:
        reject(C.GL_INVALID_ENUM)
    flat = points.reshape(-1)
    need = (order - 1) * stride + k
    if flat.size < need:
        raise ValueError(f"{what}: order {order} with stride {stride} needs {need} values, got "
                         f"{flat.size}")
    idx = np.arange(order)[:, None] * stride + np.arange(k)[None, :]
    st = current().state
    _maps(st)[target] = Map(flat[idx].copy(), (u1, u2), (f32(1) / (u2 - u1),))


def _map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, what):
    target = as_enum(target, "target")
    u1, u2 = f32(as_float(u1, "u1")), f32(as_float(u2, "u2"))
    v1, v2 = f32(as_float(v1, "v1")), f32(as_float(v2, "v2"))
    ustride, uorder = as_int(ustride, "ustride"), as_int(uorder, "uorder")
    vstride, vorder = as_int(vstride, "vstride"), as_int(vorder, "vorder")
    if u1 == u2 or v1 == v2:
        reject(C.GL_INVALID_VALUE)
    for order in (uorder, vorder):
        if order < 1 or order > MAX_EVAL_ORDER:
            reject(C.GL_INVALID_VALUE)
    k = _ANY_SIZES.get(target)
    if k is None:
        reject(C.GL_INVALID_ENUM)
    if ustride < k or vstride < k:
        reject(C.GL_INVALID_VALUE)
    if target not in MAP2_SIZES:
        reject(C.GL_INVALID_ENUM)
    flat = points.reshape(-1)
    need = (uorder - 1) * ustride + (vorder - 1) * vstride + k
    if flat.size < need:
        raise ValueError(f"{what}: the orders and strides need {need} values, got {flat.size}")
    idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
           + np.arange(k)[None, None, :])
    st = current().state
    _maps(st)[target] = Map(flat[idx].copy(), (u1, u2, v1, v2),
                            (f32(1) / (u2 - u1), f32(1) / (v2 - v1)))


def _make_map1(name):
    @entry
    def glMap1(ctx, target, u1, u2, *rest):
        """PyOpenGL's form glMap1f(target, u1, u2, points) takes the order and stride from the
        shape of points (order, stride); the C form glMap1f(target, u1, u2, stride, order,
        points) is accepted too."""
        if len(rest) == 1:
            pts = _points_flat(rest[0], name)
            if pts.ndim != 2:
                raise ValueError(f"{name}(target, u1, u2, points): points must be 2-D (order, "
                                 f"components), got shape {pts.shape}")
            order, stride = pts.shape
        elif len(rest) == 3:
            stride, order, pts = rest[0], rest[1], _points_flat(rest[2], name)
        else:
            raise TypeError(f"{name} takes (target, u1, u2, points) or (target, u1, u2, stride,"
                            f" order, points)")
        _map1(target, u1, u2, stride, order, pts, name)
    glMap1.__wrapped__.__name__ = name
    glMap1.__name__ = glMap1.__qualname__ = name
    return glMap1


def _make_map2(name):
    @entry
    def glMap2(ctx, target, *rest):
        """PyOpenGL's form glMap2f(target, u1, u2, v1, v2, points) takes the orders and strides
        from the shape of points (uorder, vorder, stride); the C form with ustride, uorder,
        vstride and vorder is accepted too."""
        if len(rest) == 5:
            u1, u2, v1, v2, pts = rest[:4] + (_points_flat(rest[4], name),)
            if pts.ndim != 3:
                raise ValueError(f"{name}(target, u1, u2, v1, v2, points): points must be 3-D "
                                 f"(uorder, vorder, components), got shape {pts.shape}")
            uorder, vorder, vstride = pts.shape
            ustride = vstride * vorder
        elif len(rest) == 9:
            u1, u2, ustride, uorder, v1, v2, vstride, vorder = rest[:8]
            pts = _points_flat(rest[8], name)
        else:
            raise TypeError(f"{name} takes (target, u1, u2, v1, v2, points) or (target, u1, u2,"
                            f" ustride, uorder, v1, v2, vstride, vorder, points)")
        _map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, pts, name)
    glMap2.__wrapped__.__name__ = name
    glMap2.__name__ = glMap2.__qualname__ = name
    return glMap2


glMap1f, glMap1d = _make_map1("glMap1f"), _make_map1("glMap1d")
glMap2f, glMap2d = _make_map2("glMap2f"), _make_map2("glMap2d")


@entry
def glMapGrid1f(ctx, un, u1, u2):
    un = as_int(un, "un")
    if un < 1:
        reject(C.GL_INVALID_VALUE)
    g = _grid(ctx.state)
    g.un1, g.u1_1, g.u2_1 = un, f32(as_float(u1, "u1")), f32(as_float(u2, "u2"))
    g.du1 = (g.u2_1 - g.u1_1) / f32(un)


@entry
def glMapGrid2f(ctx, un, u1, u2, vn, v1, v2):
    un, vn = as_int(un, "un"), as_int(vn, "vn")
    if un < 1 or vn < 1:
        reject(C.GL_INVALID_VALUE)
    g = _grid(ctx.state)
    g.un2, g.u1_2, g.u2_2 = un, f32(as_float(u1, "u1")), f32(as_float(u2, "u2"))
    g.vn2, g.v1_2, g.v2_2 = vn, f32(as_float(v1, "v1")), f32(as_float(v2, "v2"))
    g.du2 = (g.u2_2 - g.u1_2) / f32(un)
    g.dv2 = (g.v2_2 - g.v1_2) / f32(vn)


glMapGrid1d, glMapGrid2d = glMapGrid1f, glMapGrid2f


def _params(st, dims, point, args):
    """The parameters (u, v: float32 (N,), v None for dims 1) of N evaluations: ``args`` (N,
    dims) the glEvalCoord coordinates, or the glEvalPoint grid indices (``point``), which the
    grid in force maps as Mesa does (i * du + u1, du = (u2 - u1) / n, in float)."""
    a = np.asarray(args, np.float64).reshape(-1, dims)
    if not point:
        return a[:, 0].astype(f32), (a[:, 1].astype(f32) if dims == 2 else None)
    g = _grid(st)
    if dims == 1:
        du = (g.u2_1 - g.u1_1) / f32(g.un1)
        return a[:, 0].astype(f32) * du + g.u1_1, None
    du = (g.u2_2 - g.u1_2) / f32(g.un2)
    dv = (g.v2_2 - g.v1_2) / f32(g.vn2)
    return a[:, 0].astype(f32) * du + g.u1_2, a[:, 1].astype(f32) * dv + g.v1_2


def _eval_vertex(ctx, dims, point, args):
    """glEvalCoord / glEvalPoint: between glBegin and glEnd, the evaluated vertex; while a
    display list is compiled, a placeholder vertex that the list evaluates when it is called."""
    st = ctx.state
    if st.begin_mode is None:
        return                        # the vertex of an evaluation outside glBegin has no effect
    if st.compiling is not None:
        glVertex4f(*_PLACEHOLDER)
        st.compiling.defer_eval(len(st.imm_pos) // 4 - 1, dims, point, args)
        return
    _emit_one(st, _evaluate(st, dims, *_params(st, dims, point, [args])))


_PLACEHOLDER = (float("nan"),) * 4


def evaluate_deferred(st, batch, evals):
    """A display list's batch with its glEvalCoord / glEvalPoint placeholders evaluated now,
    with the maps and grid in force.  ``evals``: (row, dims, point, args) per placeholder row
    (softgl.api.lists).  An evaluated attribute replaces the row's, the others keep what the
    vertex took (the current values, as immediate mode's _emit_one); rows of a dimension with
    no vertex map enabled are dropped, as the call has no effect.  Returns a new batch."""
    n = len(batch.pos_obj)
    pos = np.array(batch.pos_obj, np.float64)
    attrs = {"color": batch.color, "normal": batch.normal}
    units = list(batch.texcoord) if batch.texcoord is not None else None
    keep = np.ones(n, bool)
    for dims in (1, 2):
        sel = [e for e in evals if e[1] == dims]
        if not sel:
            continue
        if "vertex" not in _active(st, dims):
            keep[[e[0] for e in sel]] = False
            continue
        for point in (False, True):
            part = [e for e in sel if e[2] == point]
            if not part:
                continue
            r = np.array([e[0] for e in part], np.int64)
            vals = _evaluate(st, dims, *_params(st, dims, point, [e[3] for e in part]))
            p = vals["vertex"]
            pos[r, :p.shape[1]] = p
            pos[r, p.shape[1]:] = 1.0
            for attr in ("color", "normal"):
                if attr in vals:
                    a = np.array(np.broadcast_to(attrs[attr], (n, attrs[attr].shape[1])))
                    a[r] = vals[attr]
                    attrs[attr] = a
            if "texcoord" in vals:
                if units is None:
                    units = [None] * len(st.texture.units)
                base = units[0] if units[0] is not None else st.texture.units[0].texcoord
                tc = np.array(np.broadcast_to(np.asarray(base, np.float64), (n, 4)))
                k = vals["texcoord"].shape[1]
                tc[r, :k] = vals["texcoord"]
                tc[r, k:] = (0.0, 0.0, 0.0, 1.0)[k:]
                units[0] = tc
    materials, fogcoord = batch.materials, batch.fogcoord
    if not keep.all():
        pos = pos[keep]
        attrs = {k: (a[keep] if len(a) == n else a) for k, a in attrs.items()}
        if units is not None:
            units = [u if u is None or len(u) != n else u[keep] for u in units]
        if fogcoord is not None:
            fogcoord = np.asarray(fogcoord)[keep]
        if materials:
            before = np.concatenate([[0], np.cumsum(keep)])      # kept rows before each row
            start, changes = materials
            materials = (start, [(int(before[i]), face, update) for i, face, update in changes])
    return pipeline.Batch(batch.mode, pos, attrs["color"], attrs["normal"], materials=materials,
                          elements=batch.elements, texcoord=units, fogcoord=fogcoord)


@entry(in_begin=True)
def glEvalCoord1f(ctx, u):
    _eval_vertex(ctx, 1, False, (as_float(u, "u"),))


@entry(in_begin=True)
def glEvalCoord2f(ctx, u, v):
    _eval_vertex(ctx, 2, False, (as_float(u, "u"), as_float(v, "v")))


glEvalCoord1d, glEvalCoord2d = glEvalCoord1f, glEvalCoord2f


def glEvalCoord1fv(u):
    glEvalCoord1f(u[0])


def glEvalCoord2fv(u):
    glEvalCoord2f(u[0], u[1])


glEvalCoord1dv, glEvalCoord2dv = glEvalCoord1fv, glEvalCoord2fv


@entry(in_begin=True)
def glEvalPoint1(ctx, i):
    _eval_vertex(ctx, 1, True, (as_int(i, "i"),))


@entry(in_begin=True)
def glEvalPoint2(ctx, i, j):
    _eval_vertex(ctx, 2, True, (as_int(i, "i"), as_int(j, "j")))


@entry
def glEvalMesh1(ctx, mode, i1, i2):
    mode, i1, i2 = as_enum(mode, "mode"), as_int(i1, "i1"), as_int(i2, "i2")
    prim = {C.GL_POINT: C.GL_POINTS, C.GL_LINE: C.GL_LINE_STRIP}.get(mode)
    if prim is None:
        reject(C.GL_INVALID_ENUM)
    st = ctx.state
    if not (st.enabled[C.GL_MAP1_VERTEX_4] or st.enabled[C.GL_MAP1_VERTEX_3]) or i2 < i1:
        return
    g = _grid(st)
    u = _steps(g.u1_1 + f32(i1) * g.du1, g.du1, i2 - i1 + 1)
    values = _evaluate(st, 1, u)
    _draw_arrays(values, [("arrays", prim, 0, len(u))])


@entry
def glEvalMesh2(ctx, mode, i1, i2, j1, j2):
    mode = as_enum(mode, "mode")
    i1, i2, j1, j2 = (as_int(a, n) for a, n in ((i1, "i1"), (i2, "i2"), (j1, "j1"), (j2, "j2")))
    if mode not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
        reject(C.GL_INVALID_ENUM)
    st = ctx.state
    if not (st.enabled[C.GL_MAP2_VERTEX_4] or st.enabled[C.GL_MAP2_VERTEX_3]):
        return
    g = _grid(st)
    nu, nv = i2 - i1 + 1, j2 - j1 + 1
    if nu <= 0 or nv <= 0 or (mode == C.GL_FILL and nv < 2):
        return
    u = _steps(g.u1_2 + f32(i1) * g.du2, g.du2, nu)
    v = _steps(g.v1_2 + f32(j1) * g.dv2, g.dv2, nv)
    # the grid, row by row (v outer, u inner): point (j, i) is vertex j * nu + i
    uu, vv = np.meshgrid(u, v)
    values = _evaluate(st, 2, uu.reshape(-1), vv.reshape(-1))
    grid = np.arange(nu * nv, dtype=np.uint32).reshape(nv, nu)
    if mode == C.GL_POINT:
        draws = [("arrays", C.GL_POINTS, 0, nu * nv)]
    elif mode == C.GL_LINE:
        # a line strip along u for each v, then one along v for each u (Mesa's order)
        draws = [("elements", C.GL_LINE_STRIP, grid[j]) for j in range(nv)]
        draws += [("elements", C.GL_LINE_STRIP, np.ascontiguousarray(grid[:, i]))
                  for i in range(nu)]
    else:
        # one triangle strip per row, (u, v) then (u, v + dv) for each u; drawn as the
        # triangles the strips consist of, in the strips' order and windings
        strips = np.empty((nv - 1, 2 * nu), np.uint32)
        strips[:, 0::2], strips[:, 1::2] = grid[:-1], grid[1:]
        k = np.arange(2 * nu - 2)
        tri = np.stack([k, k + 1, k + 2], axis=1)
        odd = (k & 1).astype(bool)
        tri[odd, 0], tri[odd, 1] = k[odd] + 1, k[odd]
        draws = [("elements", C.GL_TRIANGLES, strips[:, tri].reshape(-1))]
    _draw_arrays(values, draws)


def _map_of(ctx, target):
    target = as_enum(target, "target")
    if target not in MAP1_SIZES and target not in MAP2_SIZES:
        reject(C.GL_INVALID_ENUM)
    return _maps(ctx.state)[target]


def _get_map(ctx, target, query):
    m = _map_of(ctx, target)
    query = as_enum(query, "query")
    if query == C.GL_COEFF:
        return m.points.reshape(-1)
    if query == C.GL_ORDER:
        return np.array(m.order, f32)
    if query == C.GL_DOMAIN:
        return np.array(m.domain, f32)
    reject(C.GL_INVALID_ENUM)


def _fill(v, values):
    """PyOpenGL's glGetMap*v(target, query, v) fills v; the values are returned as well."""
    if v is not None and isinstance(v, np.ndarray):
        v.reshape(-1)[:values.size] = values
    return values


@entry
def glGetMapfv(ctx, target, query, v=None):
    return _fill(v, _get_map(ctx, target, query).astype(np.float32))


@entry
def glGetMapdv(ctx, target, query, v=None):
    return _fill(v, _get_map(ctx, target, query).astype(np.float64))


@entry
def glGetMapiv(ctx, target, query, v=None):
    # Mesa rounds coefficients and domains with lroundf (halves away from zero)
    a = _get_map(ctx, target, query).astype(np.float64)
    return _fill(v, (np.sign(a) * np.floor(np.abs(a) + 0.5)).astype(np.int32))


# --- glGet* -------------------------------------------------------------------------------

register(C.GL_MAX_EVAL_ORDER, lambda c: (MAX_EVAL_ORDER,))
register(C.GL_MAP1_GRID_DOMAIN, lambda c: (_grid(c.state).u1_1, _grid(c.state).u2_1), "f")
register(C.GL_MAP1_GRID_SEGMENTS, lambda c: (_grid(c.state).un1,))
register(C.GL_MAP2_GRID_DOMAIN, lambda c: (_grid(c.state).u1_2, _grid(c.state).u2_2,
                                           _grid(c.state).v1_2, _grid(c.state).v2_2), "f")
register(C.GL_MAP2_GRID_SEGMENTS, lambda c: (_grid(c.state).un2, _grid(c.state).vn2))
