"""Scenes of GLU's NURBS renderer, drawn through each library's own GLU (Mesa's is SGI's
libnurbs): the Red Book's surface.c under every display mode and sampling method, multi-span and
rational surfaces, NURBS curves.  The filled and polygon-outlined trimmed surface of trim.c is not
registered here: softgl approximates SGI's slicer there, and tests/test_nurbs.py holds it to its
measured bound (its GLU_OUTLINE_PATCH, the trim loops alone, is registered and exact)."""
from . import scene


def _view(gl, glu, w, h):
    """surface.c's reshape and init: a lit, depth-tested view of the surface."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, w / h, 3.0, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (100.0,))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)


def redbook_points():
    """surface.c's init_surface: a 4 x 4 net, raised in the middle."""
    return [[[2.0 * (u - 1.5), 2.0 * (v - 1.5),
              3.0 if (u in (1, 2) and v in (1, 2)) else -3.0] for v in range(4)]
            for u in range(4)]


BEZIER_KNOTS = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]


def redbook_surface(gl, glu, w, h, *properties):
    _view(gl, glu, w, h)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_FILL)
    for prop, value in properties:
        glu.gluNurbsProperty(nurb, getattr(glu, prop), value)
    gl.glPushMatrix()
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()
    glu.gluDeleteNurbsRenderer(nurb)


@scene("nurbs_redbook_surface", 250, 250)
def nurbs_redbook_surface(gl, glu, w, h):
    """surface.c as it is: GLU_PATH_LENGTH sampling (the default) at tolerance 25, filled."""
    redbook_surface(gl, glu, w, h)


@scene("nurbs_outline_polygon", 250, 250)
def nurbs_outline_polygon(gl, glu, w, h):
    """surface.c's GLU_OUTLINE_POLYGON: SGI's strips and inner mesh drawn as lines."""
    redbook_surface(gl, glu, w, h, ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))


@scene("nurbs_outline_patch", 250, 250)
def nurbs_outline_patch(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_PATCH))


@scene("nurbs_domain_distance", 250, 250)
def nurbs_domain_distance(gl, glu, w, h):
    """GLU_DOMAIN_DISTANCE with GLU_U_STEP / GLU_V_STEP: SGI's untrimmed fast path."""
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_DOMAIN_DISTANCE),
                    ("GLU_U_STEP", 7.0), ("GLU_V_STEP", 13.0))


@scene("nurbs_domain_distance_outline", 250, 250)
def nurbs_domain_distance_outline(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_DOMAIN_DISTANCE),
                    ("GLU_U_STEP", 9.0), ("GLU_V_STEP", 6.0),
                    ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))


@scene("nurbs_parametric_error", 250, 250)
def nurbs_parametric_error(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_PARAMETRIC_ERROR),
                    ("GLU_PARAMETRIC_TOLERANCE", 0.25))


@scene("nurbs_fine_tolerance", 250, 250)
def nurbs_fine_tolerance(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_TOLERANCE", 6.0),
                    ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))


@scene("nurbs_coarse_tolerance", 250, 250)
def nurbs_coarse_tolerance(gl, glu, w, h):
    """Tolerance 3000: no inner lines, SGI's triangulateRect fans."""
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_TOLERANCE", 3000.0))


@scene("nurbs_coarse_outline", 250, 250)
def nurbs_coarse_outline(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_TOLERANCE", 1500.0),
                    ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))


@scene("nurbs_linear_surface", 240, 200)
def nurbs_linear_surface(gl, glu, w, h):
    """Order 2 in s (linear), cubic in t, and the reverse: the slicer's linear cases."""
    _view(gl, glu, w, h)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_POLYGON)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glRotatef(310.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.45, 0.45, 0.45)
    ribbon = [[[-3.0 + 3.0 * u, 3.0 * (v - 1.5), 2.0 * (v in (1, 2)) - 1.0] for v in range(4)]
              for u in range(2)]
    glu.gluNurbsSurface(nurb, [0.0, 0.0, 1.0, 1.0], BEZIER_KNOTS, ribbon, gl.GL_MAP2_VERTEX_3)
    gl.glTranslatef(3.5, 0.0, 0.0)
    ribbon_t = [[[3.0 * (u - 1.5) / 1.5, 2.0 * v - 2.0, 1.5 * (u in (1, 2)) - 1.0]
                 for v in range(2)] for u in range(4)]
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, [0.0, 0.0, 1.0, 1.0], ribbon_t, gl.GL_MAP2_VERTEX_3)
    gl.glPopMatrix()


@scene("nurbs_bspline_surface", 240, 200)
def nurbs_bspline_surface(gl, glu, w, h):
    """A 6 x 5 bicubic B-spline with interior knots (3 x 2 Bezier patches), a colour map beside
    the vertex map, the polygon mode (GL_LINE at the back) left as the program set it."""
    _view(gl, glu, w, h)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    gl.glDisable(gl.GL_LIGHTING)
    pts = [[[1.2 * (u - 2.5), 1.2 * (v - 2.0), 0.8 * ((u * 7 + v * 3) % 5 - 2.0)]
            for v in range(5)] for u in range(6)]
    colors = [[[u / 5.0, v / 4.0, 1.0 - u / 5.0, 1.0] for v in range(5)] for u in range(6)]
    sk = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]
    tk = [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0]
    nurb = glu.gluNewNurbsRenderer()
    gl.glPushMatrix()
    gl.glRotatef(300.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.55, 0.55, 0.55)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, sk, tk, colors, gl.GL_MAP2_COLOR_4)
    glu.gluNurbsSurface(nurb, sk, tk, pts, gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()
    # the polygon mode GLU saved and restored: the back faces of this quad are lines
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((1.0, -1.9), (1.0, -1.2), (1.8, -1.2), (1.8, -1.9)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


@scene("nurbs_rational_surface", 240, 200)
def nurbs_rational_surface(gl, glu, w, h):
    """GL_MAP2_VERTEX_4: a quadratic-by-cubic rational patch (a weighted arch), lit."""
    _view(gl, glu, w, h)
    s = 0.5 ** 0.5
    arch = [(-2.0, 0.0, 1.0), (-2.0, 2.0, s), (0.0, 2.0, 1.0)]
    pts = [[[x * wgt, y * wgt, (v - 1.5) * 1.3 * wgt, wgt] for v in range(4)]
           for x, y, wgt in arch]
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 15.0)
    gl.glPushMatrix()
    gl.glRotatef(40.0, 0.0, 1.0, 0.0)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.6, -0.9, 0.0)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], BEZIER_KNOTS, pts,
                        gl.GL_MAP2_VERTEX_4)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()


def _curves(gl, glu, w, h, *properties):
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    nurb = glu.gluNewNurbsRenderer()
    for prop, value in properties:
        glu.gluNurbsProperty(nurb, getattr(glu, prop), value)
    # a cubic B-spline of 7 points, 4 spans
    gl.glColor3f(1.0, 1.0, 0.0)
    ctl = [[-4, -4, 0], [-2, 4, 0], [2, -4, 0], [4, 4, 0], [3, -3, 0], [0, 0, 0], [-3, 2, 0]]
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4], ctl, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)
    # a rational quadratic circle (GL_MAP1_VERTEX_4), with a colour map along it
    s = 0.5 ** 0.5
    circle = [(1, 0, 1), (s, s, s), (0, 1, 1), (-s, s, s), (-1, 0, 1), (-s, -s, s), (0, -1, 1),
              (s, -s, s), (1, 0, 1)]
    pts = [[2.5 * x, 2.5 * y, 0.0, wgt] for x, y, wgt in circle]
    colors = [[i / 8.0, 1.0, 1.0 - i / 8.0, 1.0] for i in range(9)]
    knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, knots, colors, gl.GL_MAP1_COLOR_4)
    glu.gluNurbsCurve(nurb, knots, pts, gl.GL_MAP1_VERTEX_4)
    glu.gluEndCurve(nurb)
    # a curve given without gluBeginCurve: GLU draws it at once
    gl.glColor3f(1.0, 0.3, 0.3)
    glu.gluNurbsCurve(nurb, BEZIER_KNOTS, [[-4.5, 4.5, 0], [-1, 2, 0], [1, 6, 0], [4.5, 3.5, 0]],
                      gl.GL_MAP1_VERTEX_3)


@scene("nurbs_curves", 200, 200)
def nurbs_curves(gl, glu, w, h):
    """The default GLU_PATH_LENGTH sampling (tolerance 50 pixels) of three curves."""
    _curves(gl, glu, w, h)


@scene("nurbs_curves_fine", 200, 200)
def nurbs_curves_fine(gl, glu, w, h):
    """Tolerance 1: the path-length steps fall below the minimum and the spans are halved."""
    _curves(gl, glu, w, h, ("GLU_SAMPLING_TOLERANCE", 1.0))


@scene("nurbs_curves_parametric", 200, 200)
def nurbs_curves_parametric(gl, glu, w, h):
    _curves(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_PARAMETRIC_ERROR),
            ("GLU_SAMPLING_TOLERANCE", 0.3))


@scene("nurbs_curves_domain", 200, 200)
def nurbs_curves_domain(gl, glu, w, h):
    _curves(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_DOMAIN_DISTANCE),
            ("GLU_U_STEP", 3.0))


@scene("nurbs_loaded_matrices", 200, 200)
def nurbs_loaded_matrices(gl, glu, w, h):
    """GLU_AUTO_LOAD_MATRIX off and gluLoadSamplingMatrices with a 4x smaller viewport: the
    surface is sampled as if it were drawn that small."""
    _view(gl, glu, w, h)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_AUTO_LOAD_MATRIX, 0.0)
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_POLYGON)
    gl.glPushMatrix()
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    model = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    proj = gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    glu.gluLoadSamplingMatrices(nurb, model, proj, (0, 0, w // 4, h // 4))
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()


def redbook_trim(gl, glu, w, h, display_mode="GLU_FILL"):
    """trim.c: surface.c's surface with an outer pwl boundary and a hole of a NURBS curve and a
    pwl curve.  Not registered (softgl approximates SGI's slicer here; see test_nurbs.py)."""
    _view(gl, glu, w, h)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, getattr(glu, display_mode))
    edge = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
    curve = [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]
    pwl = [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]]
    gl.glPushMatrix()
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(), gl.GL_MAP2_VERTEX_3)
    glu.gluBeginTrim(nurb)
    glu.gluPwlCurve(nurb, edge, glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluBeginTrim(nurb)
    glu.gluNurbsCurve(nurb, BEZIER_KNOTS, curve, glu.GLU_MAP1_TRIM_2)
    glu.gluPwlCurve(nurb, pwl, glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()


def bspline_trim(gl, glu, w, h):
    """A 3 x 2-span B-spline (nurbs_bspline_surface's net, lit) with a quadrilateral hole
    across four of its patches.  Not registered, as redbook_trim."""
    _view(gl, glu, w, h)
    pts = [[[1.2 * (u - 2.5), 1.2 * (v - 2.0), 0.8 * ((u * 7 + v * 3) % 5 - 2.0)]
            for v in range(5)] for u in range(6)]
    nurb = glu.gluNewNurbsRenderer()
    gl.glPushMatrix()
    gl.glRotatef(300.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.55, 0.55, 0.55)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0],
                        [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0], pts, gl.GL_MAP2_VERTEX_3)
    glu.gluBeginTrim(nurb)
    glu.gluPwlCurve(nurb, [[0, 0], [3, 0], [3, 1], [0, 1], [0, 0]], glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluBeginTrim(nurb)
    glu.gluPwlCurve(nurb, [[0.7, 0.3], [1.2, 0.8], [2.4, 0.6], [1.6, 0.2], [0.7, 0.3]],
                    glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluEndSurface(nurb)
    gl.glPopMatrix()


@scene("nurbs_trim_outline_patch", 200, 200)
def nurbs_trim_outline_patch(gl, glu, w, h):
    """trim.c with GLU_OUTLINE_PATCH: the trim loops drawn on the surface, the NURBS trim curve
    sampled as SGI's arc tessellator samples it (this one is exact; the filled trim is not)."""
    redbook_trim(gl, glu, w, h, "GLU_OUTLINE_PATCH")


@scene("nurbs_display_list_culling", 240, 200)
def nurbs_display_list_culling(gl, glu, w, h):
    """A NURBS surface compiled into a display list (what the list holds is GLU's evaluator
    calls; GLU reads the matrices at compile time) and called twice, with GLU_DOMAIN_DISTANCE
    (a path-length surface in a list, with GLU's glEvalCoord2f fans: test_nurbs.py);
    GLU_CULLING on for a surface entirely outside the view (culled) and one partly inside
    (drawn)."""
    _view(gl, glu, w, h)
    listed = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(listed, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
    glu.gluNurbsProperty(listed, glu.GLU_U_STEP, 12.0)
    glu.gluNurbsProperty(listed, glu.GLU_V_STEP, 9.0)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 30.0)
    glu.gluNurbsProperty(nurb, glu.GLU_CULLING, 1.0)
    gl.glPushMatrix()
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.3, 0.3, 0.3)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    glu.gluNurbsSurface(listed, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(),
                        gl.GL_MAP2_VERTEX_3)
    gl.glEndList()
    gl.glTranslatef(-3.5, 0.0, 0.0)
    gl.glCallList(lst)
    gl.glTranslatef(7.0, 0.0, 0.0)
    gl.glCallList(lst)
    gl.glTranslatef(40.0, 0.0, 0.0)                  # far outside the frustum: culled
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(), gl.GL_MAP2_VERTEX_3)
    gl.glTranslatef(-43.0, 6.0, 0.0)                 # straddling the top edge: drawn
    glu.gluNurbsSurface(nurb, BEZIER_KNOTS, BEZIER_KNOTS, redbook_points(), gl.GL_MAP2_VERTEX_3)
    gl.glPopMatrix()
    gl.glDeleteLists(lst, 1)


@scene("nurbs_object_space", 250, 250)
def nurbs_object_space(gl, glu, w, h):
    """GLU_OBJECT_PATH_LENGTH (GLU 1.3): steps from the control net in object space (the
    sampling matrix becomes the identity, automatic loading off), here in outline."""
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_OBJECT_PATH_LENGTH),
                    ("GLU_SAMPLING_TOLERANCE", 0.4),
                    ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))


@scene("nurbs_object_parametric", 250, 250)
def nurbs_object_parametric(gl, glu, w, h):
    redbook_surface(gl, glu, w, h, ("GLU_SAMPLING_METHOD", glu.GLU_OBJECT_PARAMETRIC_ERROR),
                    ("GLU_PARAMETRIC_TOLERANCE", 0.02),
                    ("GLU_DISPLAY_MODE", glu.GLU_OUTLINE_POLYGON))
