"""softgl.glu: gluPerspective, gluLookAt, gluOrtho2D, gluProject, gluUnProject, the quadrics, the
polygon tessellator (GLU 1.3), the NURBS renderer."""
import math

import numpy as np

from ..api._entry import as_float, as_vector
from ..api.matrix import glMultMatrixf, glOrtho
from ..api.query import glGetDoublev, glGetIntegerv
from ..constants import GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_VIEWPORT
from ..geometry import matrices as M
from ..geometry.matrices import from_gl, to_gl

GLU_FALSE, GLU_TRUE = 0, 1

from . import quadrics as _q
from .mipmap import gluBuild1DMipmaps, gluBuild2DMipmaps, gluScaleImage  # noqa: F401
from .pick import gluPickMatrix  # noqa: F401
from . import tess as _tess
from .tess import *  # noqa: F401,F403  (gluNewTess & co., GLU_TESS_*)
from . import nurbs as _nurbs
from .nurbs import *  # noqa: F401,F403  (gluNewNurbsRenderer & co., the NURBS GLU_* names)
from .quadrics import (GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE,  # noqa: F401
                                GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_LINE, GLU_NONE,
                                GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH)

__all__ = ["gluPerspective", "gluLookAt", "gluOrtho2D", "gluProject", "gluUnProject",
           "gluNewQuadric", "gluDeleteQuadric", "gluQuadricNormals", "gluQuadricDrawStyle",
           "gluQuadricOrientation", "gluQuadricTexture", "gluQuadricCallback", "gluSphere",
           "gluCylinder", "gluDisk", "gluPartialDisk", "gluErrorString",
           "GLU_FALSE", "GLU_TRUE", "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_POINT", "GLU_LINE",
           "GLU_FILL", "GLU_SILHOUETTE", "GLU_OUTSIDE", "GLU_INSIDE", "GLU_ERROR",
           "GLU_INVALID_ENUM", "GLU_INVALID_VALUE", "GLU_VERSION", "GLU_EXTENSIONS",
           "gluGetString", "gluNewNurbsRenderer", "gluBuild2DMipmaps", "gluBuild1DMipmaps",
           "gluScaleImage",
           "GLU_VERSION_1_1", "GLU_VERSION_1_2", "GLU_VERSION_1_3", "GLU_OUT_OF_MEMORY",
           "GLU_INVALID_OPERATION", "GLU_INCOMPATIBLE_GL_VERSION", "gluPickMatrix"] \
    + _tess.__all__ + _nurbs.__all__

GLU_VERSION, GLU_EXTENSIONS = 100800, 100801
GLU_VERSION_1_1 = GLU_VERSION_1_2 = GLU_VERSION_1_3 = 1       # glu.h's feature macros
GLU_OUT_OF_MEMORY, GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_OPERATION = 100902, 100903, 100904


def gluPerspective(fovy, aspect, zNear, zFar):
    fovy, aspect, n, f = (as_float(v) for v in (fovy, aspect, zNear, zFar))
    t = n * math.tan(math.radians(fovy) / 2)
    r = t * aspect
    # GLU builds the matrix itself; a degenerate one (aspect 0, n == f) is ignored as GLU does.
    if n == f or aspect == 0 or t == 0:
        return
    m = np.zeros((4, 4))
    m[0, 0] = n / r
    m[1, 1] = n / t
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2 * f * n / (f - n)
    m[3, 2] = -1
    glMultMatrixf(to_gl(m).reshape(-1))


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    v = [as_float(a) for a in (eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ)]
    glMultMatrixf(to_gl(M.look_at(v[0:3], v[3:6], v[6:9])).reshape(-1))


def gluOrtho2D(left, right, bottom, top):
    glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Object coordinates -> window (x, y, z), with the current matrices and viewport by
    default (PyOpenGL's convention); None where w is 0."""
    model = glGetDoublev(GL_MODELVIEW_MATRIX) if model is None else model
    proj = glGetDoublev(GL_PROJECTION_MATRIX) if proj is None else proj
    view = glGetIntegerv(GL_VIEWPORT) if view is None else view
    p = from_gl(as_vector(proj, 16)) @ from_gl(as_vector(model, 16)) @ \
        np.array([as_float(objX), as_float(objY), as_float(objZ), 1.0])
    if p[3] == 0:
        return None
    p = p[:3] / p[3]
    vx, vy, vw, vh = as_vector(view, 4)
    return ((p[0] + 1) * vw / 2 + vx, (p[1] + 1) * vh / 2 + vy, (p[2] + 1) / 2)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Window (x, y, z) -> object coordinates; None when the matrices are singular."""
    model = glGetDoublev(GL_MODELVIEW_MATRIX) if model is None else model
    proj = glGetDoublev(GL_PROJECTION_MATRIX) if proj is None else proj
    view = glGetIntegerv(GL_VIEWPORT) if view is None else view
    vx, vy, vw, vh = as_vector(view, 4)
    ndc = np.array([(as_float(winX) - vx) / vw * 2 - 1, (as_float(winY) - vy) / vh * 2 - 1,
                    as_float(winZ) * 2 - 1, 1.0])
    clip_from_obj = from_gl(as_vector(proj, 16)) @ from_gl(as_vector(model, 16))
    try:
        p = np.linalg.inv(clip_from_obj) @ ndc
    except np.linalg.LinAlgError:
        return None
    if p[3] == 0:
        return None
    return tuple((p[:3] / p[3]).tolist())


# --- quadrics (softgl.glu.quadrics tessellates them as SGI's GLU does) ------------------

def _quadric(q, what):
    if not isinstance(q, _q.Quadric):
        raise TypeError(f"{what} needs a quadric from gluNewQuadric(), got {type(q).__name__}")
    return q


def gluNewQuadric():
    return _q.Quadric()


def gluDeleteQuadric(quad):
    _quadric(quad, "gluDeleteQuadric")


def _set(quad, what, attr, value, allowed):
    q = _quadric(quad, what)
    if value not in allowed:
        q.error(GLU_INVALID_ENUM)                 # GLU reports through the error callback
        return
    setattr(q, attr, value)


def gluQuadricNormals(quad, normal):
    _set(quad, "gluQuadricNormals", "normals", normal, (GLU_SMOOTH, GLU_FLAT, GLU_NONE))


def gluQuadricDrawStyle(quad, draw):
    _set(quad, "gluQuadricDrawStyle", "draw_style", draw,
         (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE))


def gluQuadricOrientation(quad, orientation):
    _set(quad, "gluQuadricOrientation", "orientation", orientation, (GLU_OUTSIDE, GLU_INSIDE))


def gluQuadricTexture(quad, texture):
    _quadric(quad, "gluQuadricTexture").texture = bool(texture)


def gluQuadricCallback(quad, which, func):
    q = _quadric(quad, "gluQuadricCallback")
    if which != GLU_ERROR:
        q.error(GLU_INVALID_ENUM)
        return
    q.error_callback = func


def gluSphere(quad, radius, slices, stacks):
    _q.sphere(_quadric(quad, "gluSphere"), as_float(radius), slices, stacks)


def gluCylinder(quad, base, top, height, slices, stacks):
    _q.cylinder(_quadric(quad, "gluCylinder"), as_float(base), as_float(top), as_float(height),
                slices, stacks)


def gluDisk(quad, inner, outer, slices, loops):
    _q.partial_disk(_quadric(quad, "gluDisk"), as_float(inner), as_float(outer), slices, loops,
                    0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    _q.partial_disk(_quadric(quad, "gluPartialDisk"), as_float(inner), as_float(outer), slices,
                    loops, as_float(start), as_float(sweep))


_GLU_ERRORS = {GLU_INVALID_ENUM: b"invalid enumerant", GLU_INVALID_VALUE: b"invalid value",
               GLU_OUT_OF_MEMORY: b"out of memory",
               GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
               GLU_INVALID_OPERATION: b"invalid operation", 0x8031: b"table too large"}
# SGI GLU's messages (libutil/glue.c) for GLU_TESS_ERROR1..6 and GLU_NURBS_ERROR1..37
_TESS_ERRORS = (b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
                b"gluTessBeginContour() must precede a gluTessEndContour()",
                b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
                b"gluTessEndContour() must follow a gluTessBeginContour()",
                b"a coordinate is too large", b"need combine callback")
_NURBS_ERRORS = (
    b"spline order un-supported", b"too few knots", b"valid knot range is empty",
    b"decreasing knot sequence knot", b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()", b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data", b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data", b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()",
    b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve",
    b"gluBeginSurface() must precede gluBeginTrim()", b"gluEndTrim() must follow gluBeginTrim()",
    b"gluBeginTrim() must precede gluEndTrim()", b"invalid or missing trim curve",
    b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed",
    b"improper usage of trim data type", b"nurbs curve referenced twice",
    b"nurbs curve and piecewise linear trimming curve mixed", b"nurbs surface referenced twice",
    b"invalid property", b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves", b"intersecting trim curves", b"UNUSED",
    b"unconnected trim curves", b"unknown knot error", b"negative vertex count encountered",
    b"negative byte-stride encounteed", b"unknown type descriptor",
    b"null control point reference", b"duplicate point on piecewise linear trimming curve")


def gluErrorString(code):
    if 100251 <= code <= 100287:
        return _NURBS_ERRORS[code - 100251]
    if 100151 <= code <= 100156:
        return _TESS_ERRORS[code - 100151]
    return _GLU_ERRORS.get(code, {0: b"no error", 0x500: b"invalid enumerant",
                                  0x501: b"invalid value", 0x502: b"invalid operation",
                                  0x503: b"stack overflow", 0x504: b"stack underflow",
                                  0x505: b"out of memory"}.get(code, b""))


def gluGetString(name):
    """GLU_VERSION and GLU_EXTENSIONS as Mesa's (SGI) GLU reports them; None otherwise."""
    return {GLU_VERSION: b"1.3",
            GLU_EXTENSIONS: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}.get(name)
