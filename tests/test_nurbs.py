"""GLU's NURBS renderer: SGI's arithmetic on tiny inputs (exact values), properties and the
error callback against Mesa's (SGI) GLU, argument handling, and the trimmed surface of the Red
Book's trim.c held to its measured difference from Mesa (the untrimmed scenes are in
tests/scenes/nurbs.py and match exactly)."""
import numpy as np
import pytest

from softgl import gl as sgl, glu as sglu
from softgl.glu import nurbs as N
from tests import reference
from tests.scenes import nurbs as scenes

# --- SGI's arithmetic, exact --------------------------------------------------------------


def test_knot_validation_codes():
    k = np.float32
    assert N.check_knots(np.array([0, 0, 0, 0, 1, 1, 1, 1], k), 4) == 0
    assert N.check_knots(np.array([0, 0, 0, 1, 1, 1], k), 25) == 1      # order unsupported
    assert N.check_knots(np.array([0, 0, 1, 1, 1], k), 3) == 2          # too few knots
    assert N.check_knots(np.array([0] * 8, k), 4) == 3                  # empty valid range
    assert N.check_knots(np.array([0, 0, 0, 0, 2, 1, 1, 1, 1], k), 4) == 4  # decreasing
    assert N.check_knots(np.array([0, 0, 0, 0, 0, 1, 1, 1, 1], k), 4) == 5   # multiplicity


def test_uniform_cubic_span_to_bezier():
    # one span [3, 4] of a uniform cubic B-spline: (P0+4P1+P2)/6, (2P1+P2)/3, (P1+2P2)/3,
    # (P1+4P2+P3)/6
    bez, bps = N.to_bezier(np.arange(8, dtype=np.float32), 4,
                           np.array([[0.0], [6.0], [12.0], [30.0]]), 0)
    assert bez.shape == (1, 4, 1)
    assert bez[0, :, 0].tolist() == [6.0, 8.0, 10.0, 14.0]
    assert bps.tolist() == [3.0, 4.0]


def test_bezier_knots_are_kept_exactly():
    pts = np.array(scenes.redbook_points(), np.float32)
    knots = np.array(scenes.BEZIER_KNOTS, np.float32)
    bez, _ = N.to_bezier(knots, 4, pts, 0)
    bez, _ = N.to_bezier(knots, 4, bez, 2)
    assert bez.shape == (1, 4, 1, 4, 3)
    assert np.array_equal(bez[0, :, 0], pts)


def test_curve_velocity():
    p = np.array([[0, 0, 0], [3, 4, 0], [6, 8, 0]], np.float32)
    assert N.curve_velocity(p, 1, 2.0) == 5.0       # |3,4| * (order-1) / range
    assert N.curve_velocity(p, 2, 1.0) == 0.0


def test_border_tessellation():
    assert [float(x) for x in N._pwl_up(0.0, 1.0, 0.3)] == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert [float(x) for x in N._pwl_down(1.0, 0.0, 0.6)] == [1.0, 0.5, 0.0]
    assert len(N._pwl_up(0.0, 1.0, 5.0)) == 2       # at least one step


def test_strip_fans(monkeypatch):
    fans = []
    monkeypatch.setattr(N, "_fan", lambda pts: fans.append([(float(u), float(v)) for u, v in pts]))
    N._eval_strip([0.0, 0.5, 1.0], 1.0, [0.25, 0.75], 0.5, False)
    assert fans == [[(0.5, 1.0), (0.0, 1.0), (0.25, 0.5)],
                    [(0.75, 0.5), (0.5, 1.0), (0.25, 0.5)],
                    [(1.0, 1.0), (0.5, 1.0), (0.75, 0.5)]]


def test_split_border_shares_the_cut_vertex():
    border = {"bottom": [0.0, 0.25, 0.5, 0.75, 1.0], "right": [0.0, 1.0],
              "top": [1.0, 0.6, 0.2, 0.0], "left": [1.0, 0.0]}
    lo, up = N._split_border(border, 0, 0.5)
    assert lo["bottom"] == [0.0, 0.25, 0.5] and up["bottom"] == [0.5, 0.75, 1.0]
    assert lo["top"] == [0.5, 0.2, 0.0] and up["top"] == [1.0, 0.6, 0.5]
    assert lo["right"] is None and up["left"] is None


# --- against Mesa's GLU ---------------------------------------------------------------------

PROPS = ("GLU_SAMPLING_TOLERANCE", "GLU_PARAMETRIC_TOLERANCE", "GLU_SAMPLING_METHOD",
         "GLU_U_STEP", "GLU_V_STEP", "GLU_DISPLAY_MODE", "GLU_CULLING", "GLU_AUTO_LOAD_MATRIX",
         "GLU_NURBS_MODE")


def _properties(G):
    """Every property after a series of settings, valid and not, and the errors reported."""
    errors = []
    n = G.gluNewNurbsRenderer()
    G.gluNurbsCallback(n, G.GLU_NURBS_ERROR, lambda e: errors.append(int(e)))
    seen = [[float(G.gluGetNurbsProperty(n, getattr(G, p))) for p in PROPS]]
    for prop, value in (("GLU_SAMPLING_TOLERANCE", 12.5), ("GLU_U_STEP", -5.0),
                        ("GLU_V_STEP", 33.0), ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                        ("GLU_CULLING", 2.0), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
                        ("GLU_DISPLAY_MODE", 7.0), ("GLU_SAMPLING_METHOD", 3.0),
                        ("GLU_PARAMETRIC_TOLERANCE", 0.125),
                        ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),
                        ("GLU_NURBS_MODE", "GLU_NURBS_RENDERER"),
                        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH")):
        value = getattr(G, value) if isinstance(value, str) else value
        G.gluNurbsProperty(n, getattr(G, prop), value)
        seen.append([float(G.gluGetNurbsProperty(n, getattr(G, p))) for p in PROPS])
    G.gluNurbsProperty(n, 12345, 1.0)
    G.gluGetNurbsProperty(n, 12345)
    with pytest.raises(ValueError):
        G.gluNurbsCallback(n, 12345, lambda *a: None)
    return seen, errors


def test_properties_as_mesa(mesa):
    GL, GLU, _ = reference.mesa()
    ref, out = _properties(GLU), _properties(sglu)
    assert out == ref
    assert sglu.GLU_INVALID_VALUE in out[1] and sglu.GLU_INVALID_ENUM in out[1]


def _misuse(codes):
    """A sequence of wrong calls: ``scene(gl, glu, w, h)`` recording the error callback."""
    def scene(gl, glu, w, h):
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsCallback(n, glu.GLU_NURBS_ERROR, lambda e: codes.append(int(e)))
        knots = scenes.BEZIER_KNOTS
        net = scenes.redbook_points()
        glu.gluEndSurface(n)                                   # 13
        glu.gluEndCurve(n)                                     # 7
        glu.gluEndTrim(n)                                      # 17
        glu.gluBeginSurface(n)
        glu.gluBeginSurface(n)                                 # 27
        glu.gluNurbsSurface(n, [0.0] * 8, knots, net, gl.GL_MAP2_VERTEX_3)   # 3
        glu.gluEndSurface(n)
        glu.gluBeginTrim(n)                                    # 15 (a surface begins)
        glu.gluEndTrim(n)                                      # 18: no curve
        glu.gluEndSurface(n)
        glu.gluBeginCurve(n)
        glu.gluBeginCurve(n)                                   # 6, and 9 for the empty curve
        glu.gluNurbsCurve(n, [0, 0, 0, 0, 0, 1, 1, 1, 1], [[0, 0, 0]] * 5,
                          gl.GL_MAP1_VERTEX_3)                 # 5
        glu.gluEndCurve(n)                                     # 9
        glu.gluPwlCurve(n, [[0, 0], [1, 1]], glu.GLU_MAP1_TRIM_2)            # 19
        glu.gluBeginSurface(n)
        glu.gluNurbsSurface(n, knots, knots, net, gl.GL_MAP2_VERTEX_3)
        glu.gluBeginTrim(n)
        glu.gluBeginCurve(n)
        glu.gluPwlCurve(n, [[0, 0], [1, 0], [1, 1]], glu.GLU_MAP1_TRIM_2)
        glu.gluNurbsCurve(n, knots, [[1, 1], [0, 1], [0, 0.5], [0, 0]],
                          glu.GLU_MAP1_TRIM_2)                 # 24: mixed in one curve
        glu.gluEndCurve(n)
        glu.gluEndTrim(n)
        glu.gluEndSurface(n)                                   # invalid: nothing drawn
        glu.gluBeginSurface(n)
        glu.gluBeginTrim(n)
        glu.gluEndSurface(n)                                   # 12, then 18
        glu.gluNurbsCurve(n, knots, [[0, 0, 0]] * 4, 0x1234)   # 35
    return scene


def test_errors_as_mesa(mesa):
    ref, out = [], []
    reference.render_mesa(_misuse(ref), 32, 32)
    reference.render_softgl(_misuse(out), 32, 32)
    assert out == ref
    assert out[:3] == [100263, 100257, 100267]     # GLU_NURBS_ERROR13, 7, 17
    assert sglu.gluErrorString(out[0]) == b"gluBeginSurface() must precede gluEndSurface()"


def test_trimmed_surface_within_measured_bound(mesa):
    """trim.c: SGI's slicer (monotone regions, its own trim-curve sampling) is not ported; the
    grid and its boundary ring differ near the trim curves.  Measured: 2.93% of pixels off,
    mean 0.87/255 (filled), 8.50% and 11.5/255 outlined; the bounds leave a little room."""
    w = h = 200
    for mode, max_frac, max_mean in (("GLU_FILL", 0.035, 1.0),
                                     ("GLU_OUTLINE_POLYGON", 0.095, 12.5)):
        def fn(gl, glu, w, h):
            scenes.redbook_trim(gl, glu, w, h, mode)
        ref = reference.render_mesa(fn, w, h)
        out = reference.render_softgl(fn, w, h)
        ok, frac, mean = reference.compare(ref, out, max_frac=max_frac, max_mean=max_mean)
        assert ok, f"{mode}: {frac:.3%} of pixels off, mean {mean:.3f}/255"
        assert (ref[..., :3] != ref[0, 0, :3]).any() and (out[..., :3] != out[0, 0, :3]).any()
        if mode == "GLU_FILL":
            # the hole is open on both sides (its centre is the clear colour), below it is not
            assert out[40, 100, :3].any() and ref[40, 100, :3].any()
            assert (out[90, 100, :3] == 0).all() and (ref[90, 100, :3] == 0).all()


def test_trimmed_bspline_within_measured_bound(mesa):
    """A trimmed surface of several patches, coarsely sampled: SGI's slicer triangulates each
    monotone piece of each patch on its own grid; here the patch grids and the ring differ more.
    Measured: 8.0% of pixels off, mean 1.45/255."""
    ref = reference.render_mesa(scenes.bspline_trim, 240, 200)
    out = reference.render_softgl(scenes.bspline_trim, 240, 200)
    ok, frac, mean = reference.compare(ref, out, max_frac=0.09, max_mean=1.6)
    assert ok, f"{frac:.3%} of pixels off, mean {mean:.3f}/255"
    assert (ref[..., :3] != ref[0, 0, :3]).any() and (out[..., :3] != out[0, 0, :3]).any()


def _listed_surface(gl, glu, w, h):
    scenes._view(gl, glu, w, h)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    gl.glPushMatrix()
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    glu.gluNurbsSurface(nurb, scenes.BEZIER_KNOTS, scenes.BEZIER_KNOTS, scenes.redbook_points(),
                        gl.GL_MAP2_VERTEX_3)
    gl.glEndList()
    gl.glCallList(lst)
    gl.glPopMatrix()


def test_path_length_surface_in_display_list(mesa):
    """The border fans GLU draws with glEvalCoord2f between glBegin and glEnd are evaluated when
    the list is called, with the map GLU's glMap2f (recorded before them) then loads."""
    ref = reference.render_mesa(_listed_surface, 250, 250)
    out = reference.render_softgl(_listed_surface, 250, 250)
    ok, frac, mean = reference.compare(ref, out)
    assert ok, f"{frac:.3%} of pixels off, mean {mean:.3f}/255"


# --- argument handling ----------------------------------------------------------------------


def test_arguments(ctx):
    n = sglu.gluNewNurbsRenderer()
    with pytest.raises(TypeError, match="gluNewNurbsRenderer"):
        sglu.gluBeginSurface(object())
    with pytest.raises(ValueError, match="2-dimensional"):
        sglu.gluNurbsCurve(n, [0, 0, 1, 1], [0, 1], sgl.GL_MAP1_VERTEX_3)
    with pytest.raises(ValueError, match="8 or less"):
        sglu.gluNurbsCurve(n, [0] * 9 + [1] * 9, [[0, 0, 0]] * 9, sgl.GL_MAP1_VERTEX_3)
    with pytest.raises(ValueError, match="decreasing"):
        sglu.gluNurbsCurve(n, [0, 0, 1, 0.5], [[0, 0, 0]] * 2, sgl.GL_MAP1_VERTEX_3)
    with pytest.raises(ValueError, match="3 coordinates"):
        sglu.gluNurbsCurve(n, [0, 0, 1, 1], [[0, 0]] * 2, sgl.GL_MAP1_VERTEX_3)
    with pytest.raises(ValueError, match="GLU_MAP1_TRIM_2"):
        sglu.gluPwlCurve(n, [[0, 0], [1, 1]], sgl.GL_MAP1_VERTEX_3)
    with pytest.raises(NotImplementedError, match="GLU_NURBS_RENDERER"):
        sglu.gluNurbsProperty(n, sglu.GLU_NURBS_MODE, sglu.GLU_NURBS_TESSELLATOR)
    assert sglu.gluGetNurbsProperty(n, sglu.GLU_SAMPLING_TOLERANCE) == 50.0
    assert sgl.glGetError() == sgl.GL_NO_ERROR


def test_surface_leaves_gl_state(ctx):
    """GLU pushes GL_EVAL_BIT and restores the polygon mode: the evaluator state and the modes
    are as before; the maps it loaded stay (maps are not in an attribute group)."""
    sgl.glPolygonMode(sgl.GL_FRONT, sgl.GL_POINT)
    sgl.glPolygonMode(sgl.GL_BACK, sgl.GL_LINE)
    n = sglu.gluNewNurbsRenderer()
    sglu.gluNurbsProperty(n, sglu.GLU_SAMPLING_METHOD, sglu.GLU_DOMAIN_DISTANCE)
    sglu.gluNurbsSurface(n, scenes.BEZIER_KNOTS, scenes.BEZIER_KNOTS, scenes.redbook_points(),
                         sgl.GL_MAP2_VERTEX_3)
    assert list(sgl.glGetIntegerv(sgl.GL_POLYGON_MODE)) == [sgl.GL_POINT, sgl.GL_LINE]
    assert not sgl.glIsEnabled(sgl.GL_MAP2_VERTEX_3)
    assert sgl.glGetMapiv(sgl.GL_MAP2_VERTEX_3, sgl.GL_ORDER).tolist() == [4, 4]
    assert sgl.glGetError() == sgl.GL_NO_ERROR


# --- a GLUT program, unchanged, through softgl run and on Mesa + freeglut -------------------

SURFACE_PROGRAM = '''"""The Red Book's surface.c in PyOpenGL: a lit NURBS surface; 'c' shows
the control points (drawn as points), 'o' outlines the surface (GLU_OUTLINE_POLYGON)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

show_points = False
outline = False
ctlpoints = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5),
               3.0 if (u in (1, 2) and v in (1, 2)) else -3.0] for v in range(4)]
             for u in range(4)]
theNurb = None
errors = []


def init():
    global theNurb
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [100.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    theNurb = gluNewNurbsRenderer()
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_FILL)
    gluNurbsCallback(theNurb, GLU_ERROR, lambda code: errors.append(gluErrorString(code)))


def display():
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON if outline else GLU_FILL)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(theNurb)
    gluNurbsSurface(theNurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
    gluEndSurface(theNurb)
    if show_points:
        glPointSize(5.0)
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 1.0, 0.0)
        glBegin(GL_POINTS)
        for row in ctlpoints:
            for p in row:
                glVertex3f(*p)
        glEnd()
        glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSwapBuffers()
    if errors:
        sys.exit("NURBS error: %r" % errors)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global show_points, outline
    if key == b"c":
        show_points = not show_points
    elif key == b"o":
        outline = not outline
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutCreateWindow(b"surface")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
'''


@pytest.mark.parametrize("keys,frames", [("", 1), ("c", 2), ("o,c", 3)])
def test_surface_program_matches_mesa_and_freeglut(keys, frames, xdisplay, tmp_path):
    from tests.glut_programs import load, run_mesa, run_softgl
    prog = tmp_path / "surface.py"
    prog.write_text(SURFACE_PROGRAM)
    ours, theirs = str(tmp_path / "softgl.png"), str(tmp_path / "mesa.png")
    r = run_softgl(str(prog), ours, keys, frames)
    assert r.returncode == 0, r.stderr
    m = run_mesa(str(prog), theirs, xdisplay, keys, frames)
    assert m.returncode == 0, m.stderr
    a, b = load(ours), load(theirs)
    assert (b.reshape(-1, 3).std(axis=0) > 0).any(), "the reference frame is blank"
    ok, frac, mean = reference.compare(b, a)
    assert ok, f"keys={keys!r}: {frac:.3%} of pixels off, mean {mean:.3f}/255"
