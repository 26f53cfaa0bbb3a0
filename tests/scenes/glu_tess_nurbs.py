"""Scenes of GLU's tessellator (the Red Book's tess.c and tesswind.c) and NURBS (surface.c,
trim.c), drawn through each library's own GLU."""
from . import scene
from .core import _clear


def _ortho(gl, glu, w, h, x0, x1, y0, y1):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(x0, x1, y0, y1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _tessellator(gl, glu, colored=False, combine=True):
    """A tessellator drawing through gl: vertex data are (x, y, z[, r, g, b]) tuples."""
    tobj = glu.gluNewTess()
    glu.gluTessCallback(tobj, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tobj, glu.GLU_TESS_END, gl.glEnd)
    if colored:
        def vertex(v):
            gl.glColor3f(v[3], v[4], v[5])
            gl.glVertex3f(v[0], v[1], v[2])
    else:
        def vertex(v):
            gl.glVertex3f(v[0], v[1], v[2])
    glu.gluTessCallback(tobj, glu.GLU_TESS_VERTEX, vertex)
    if combine:
        def combine_cb(coords, data, weights):
            # the Red Book's combineCallback: the new vertex's colour is the weighted sum
            out = [coords[0], coords[1], coords[2]]
            if colored:
                for k in range(3, 6):
                    out.append(sum(float(weights[i]) * data[i][k] for i in range(4)
                                   if data[i] is not None))
            return tuple(out)
        glu.gluTessCallback(tobj, glu.GLU_TESS_COMBINE, combine_cb)
    return tobj


def _polygon(glu, tobj, contours):
    glu.gluTessBeginPolygon(tobj, None)
    for c in contours:
        glu.gluTessBeginContour(tobj)
        for v in c:
            glu.gluTessVertex(tobj, v[:3], v)
        glu.gluTessEndContour(tobj)
    glu.gluTessEndPolygon(tobj)


@scene("tess_redbook_tess", 250, 250)
def tess_redbook_tess(gl, glu, w, h):
    """tess.c: a rectangle with a triangular hole (two contours), and the self-intersecting
    star with smooth colours, the combine callback blending the intersections' colours."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, glu, w, h, 0, 450, 0, 450)
    gl.glShadeModel(gl.GL_SMOOTH)
    tobj = _tessellator(gl, glu, colored=True)
    rect = [(50, 50, 0, 1, 1, 1), (200, 50, 0, 1, 1, 1), (200, 200, 0, 1, 1, 1),
            (50, 200, 0, 1, 1, 1)]
    tri = [(75, 75, 0, 1, 1, 1), (125, 175, 0, 1, 1, 1), (175, 75, 0, 1, 1, 1)]
    _polygon(glu, tobj, [rect, tri])
    star = [(250, 50, 0, 1, 0, 1), (325, 200, 0, 1, 1, 0), (400, 50, 0, 0, 1, 1),
            (250, 150, 0, 1, 0, 0), (400, 150, 0, 0, 1, 0)]
    glu.gluTessProperty(tobj, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    _polygon(glu, tobj, [star])
    # a concave polygon with one colour per vertex, and the GLU 1.0 interface
    glu.gluTessProperty(tobj, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_ODD)
    concave = [(60, 260, 0, 1, 0, 0), (220, 260, 0, 0, 1, 0), (220, 420, 0, 0, 0, 1),
               (140, 300, 0, 1, 1, 0), (60, 420, 0, 0, 1, 1)]
    glu.gluBeginPolygon(tobj)
    for v in concave:
        glu.gluTessVertex(tobj, v[:3], v)
    glu.gluNextContour(tobj, glu.GLU_INTERIOR)
    for v in [(100, 280, 0, 1, 1, 1), (130, 280, 0, 1, 1, 1), (115, 295, 0, 1, 1, 1)]:
        glu.gluTessVertex(tobj, v[:3], v)
    glu.gluEndPolygon(tobj)
    glu.gluDeleteTess(tobj)


def _wind_contours(kind):
    """tesswind.c's four shapes."""
    if kind == 0:       # three nested squares, all counter-clockwise
        return [[(x * s, y * s, 0) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
                for s in (1.0, 0.7, 0.4)]
    if kind == 1:       # nested squares, the middle one clockwise
        outer = [(x, y, 0) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        mid = [(x * 0.7, y * 0.7, 0) for x, y in ((-1, -1), (-1, 1), (1, 1), (1, -1))]
        inner = [(x * 0.4, y * 0.4, 0) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        return [outer, mid, inner]
    if kind == 2:       # two overlapping squares and a crossing bar
        return [[(-1, -1, 0), (0.4, -1, 0), (0.4, 0.4, 0), (-1, 0.4, 0)],
                [(-0.4, -0.4, 0), (1, -0.4, 0), (1, 1, 0), (-0.4, 1, 0)],
                [(-0.9, -0.15, 0), (0.9, -0.15, 0), (0.9, 0.15, 0), (-0.9, 0.15, 0)]]
    # a self-intersecting pentagram, one contour
    import math
    return [[(math.cos(math.radians(90 + 144 * i)), math.sin(math.radians(90 + 144 * i)), 0)
             for i in range(5)]]


@scene("tess_winding_rules", 300, 240)
def tess_winding_rules(gl, glu, w, h):
    """tesswind.c: four shapes (rows) under each of the five winding rules (columns)."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, glu, w, h, 0, 5, 0, 4)
    tobj = _tessellator(gl, glu)
    rules = (glu.GLU_TESS_WINDING_ODD, glu.GLU_TESS_WINDING_NONZERO,
             glu.GLU_TESS_WINDING_POSITIVE, glu.GLU_TESS_WINDING_NEGATIVE,
             glu.GLU_TESS_WINDING_ABS_GEQ_TWO)
    for row in range(4):
        for col, rule in enumerate(rules):
            glu.gluTessProperty(tobj, glu.GLU_TESS_WINDING_RULE, rule)
            gl.glColor3f(0.3 + 0.17 * col, 1.0 - 0.2 * row, 0.4 + 0.15 * row)
            gl.glLoadIdentity()
            gl.glTranslatef(col + 0.5, 3.5 - row, 0)
            gl.glScalef(0.42, 0.42, 1)
            _polygon(glu, tobj, _wind_contours(row))
    glu.gluDeleteTess(tobj)


@scene("tess_boundary_and_edge_flags", 240, 200)
def tess_boundary_and_edge_flags(gl, glu, w, h):
    """GLU_TESS_BOUNDARY_ONLY (line loops of the outlines), an edge-flag callback (separate
    triangles), the _DATA callbacks with polygon data, and gluTessNormal for a polygon in the
    x-z plane."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, glu, w, h, -3, 3, -2.5, 2.5)
    tobj = glu.gluNewTess()
    glu.gluTessCallback(tobj, glu.GLU_TESS_BEGIN_DATA, lambda mode, data: gl.glBegin(mode))
    glu.gluTessCallback(tobj, glu.GLU_TESS_VERTEX_DATA,
                        lambda v, data: (gl.glColor3f(*data), gl.glVertex3f(*v)))
    glu.gluTessCallback(tobj, glu.GLU_TESS_END_DATA, lambda data: gl.glEnd())
    glu.gluTessCallback(tobj, glu.GLU_TESS_COMBINE_DATA,
                        lambda coords, vd, wts, data: (coords[0], coords[1], coords[2]))
    shapes = _wind_contours(2)
    glu.gluTessProperty(tobj, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NONZERO)
    glu.gluTessProperty(tobj, glu.GLU_TESS_BOUNDARY_ONLY, glu.GLU_TRUE)
    gl.glLoadIdentity()
    gl.glTranslatef(-1.5, 1.1, 0)
    glu.gluTessBeginPolygon(tobj, (1.0, 1.0, 0.2))
    for c in shapes:
        glu.gluTessBeginContour(tobj)
        for v in c:
            glu.gluTessVertex(tobj, v, v)
        glu.gluTessEndContour(tobj)
    glu.gluTessEndPolygon(tobj)
    # the same shapes filled with an edge-flag callback: lone triangles only, no fans or strips
    # (softgl does not yet apply per-vertex edge flags to glPolygonMode(GL_LINE), so the
    # flags' effect is checked on the callback sequence in tests/test_glu_tess_nurbs.py)
    glu.gluTessProperty(tobj, glu.GLU_TESS_BOUNDARY_ONLY, glu.GLU_FALSE)
    glu.gluTessCallback(tobj, glu.GLU_TESS_EDGE_FLAG_DATA, lambda flag, data: gl.glEdgeFlag(flag))
    gl.glLoadIdentity()
    gl.glTranslatef(1.5, 1.1, 0)
    glu.gluTessBeginPolygon(tobj, (0.3, 1.0, 1.0))
    for c in shapes:
        glu.gluTessBeginContour(tobj)
        for v in c:
            glu.gluTessVertex(tobj, v, v)
        glu.gluTessEndContour(tobj)
    glu.gluTessEndPolygon(tobj)
    gl.glEdgeFlag(gl.GL_TRUE)
    glu.gluDeleteTess(tobj)
    # (PyOpenGL cannot clear a _DATA callback with None: a new tessellator)
    tobj = glu.gluNewTess()
    glu.gluTessCallback(tobj, glu.GLU_TESS_BEGIN_DATA, lambda mode, data: gl.glBegin(mode))
    glu.gluTessCallback(tobj, glu.GLU_TESS_VERTEX_DATA,
                        lambda v, data: (gl.glColor3f(*data), gl.glVertex3f(*v)))
    glu.gluTessCallback(tobj, glu.GLU_TESS_END_DATA, lambda data: gl.glEnd())
    # a concave polygon in the x-z plane with an explicit normal, rotated to face the viewer
    gl.glLoadIdentity()
    gl.glTranslatef(0, -1.2, 0)
    gl.glRotatef(90, 1, 0, 0)
    glu.gluTessNormal(tobj, 0, 1, 0)
    glu.gluTessBeginPolygon(tobj, (1.0, 0.4, 0.8))
    glu.gluTessBeginContour(tobj)
    for v in [(-2, 0, -1), (2, 0, -1), (2, 0, 1), (0, 0, -0.2), (-2, 0, 1)]:
        glu.gluTessVertex(tobj, v, v)
    glu.gluTessEndContour(tobj)
    glu.gluTessEndPolygon(tobj)
    glu.gluDeleteTess(tobj)
