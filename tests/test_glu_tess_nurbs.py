"""GLU's tessellator against Mesa's (SGI) GLU, callback for callback: the primitives, vertices,
combine calls (coordinates, vertex data, weights) and edge flags it emits; the errors it reports
through the error callback; properties and gluGetString."""
import random

import pytest

from softgl import glu as sglu

RULES = ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
         "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO")


def _record(G, contours, rule, boundary=False, edge_flags=False, combine=True, normal=None,
            data_forms=False):
    """Tessellate ``contours`` with GLU module G; -> the list of everything the callbacks saw."""
    out = []
    t = G.gluNewTess()
    if data_forms:
        G.gluTessCallback(t, G.GLU_TESS_BEGIN_DATA, lambda m, d: out.append(("B", int(m), d)))
        G.gluTessCallback(t, G.GLU_TESS_VERTEX_DATA, lambda v, d: out.append((v, d)))
        G.gluTessCallback(t, G.GLU_TESS_END_DATA, lambda d: out.append(("E", d)))
        G.gluTessCallback(t, G.GLU_TESS_ERROR_DATA, lambda e, d: out.append(("err", int(e), d)))
    else:
        G.gluTessCallback(t, G.GLU_TESS_BEGIN, lambda m: out.append(("B", int(m))))
        G.gluTessCallback(t, G.GLU_TESS_VERTEX, lambda v: out.append(v))
        G.gluTessCallback(t, G.GLU_TESS_END, lambda: out.append("E"))
        G.gluTessCallback(t, G.GLU_TESS_ERROR, lambda e: out.append(("err", int(e))))
    if edge_flags:
        G.gluTessCallback(t, G.GLU_TESS_EDGE_FLAG, lambda f: out.append(("F", int(f))))
    if combine:
        def comb(c, d, w):
            name = "c%.9f,%.9f,%.9f" % (c[0], c[1], c[2])
            out.append(("C", name, tuple(d), tuple(float(x) for x in w)))
            return name
        G.gluTessCallback(t, G.GLU_TESS_COMBINE, comb)
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, getattr(G, rule))
    G.gluTessProperty(t, G.GLU_TESS_BOUNDARY_ONLY, G.GLU_TRUE if boundary else G.GLU_FALSE)
    if normal:
        G.gluTessNormal(t, *normal)
    G.gluTessBeginPolygon(t, "poly")
    for ci, c in enumerate(contours):
        G.gluTessBeginContour(t)
        for vi, p in enumerate(c):
            G.gluTessVertex(t, p, f"v{ci}.{vi}")
        G.gluTessEndContour(t)
    G.gluTessEndPolygon(t)
    G.gluDeleteTess(t)
    return out


def _cases():
    cases = {
        "rect_with_hole": [[(50, 50, 0), (200, 50, 0), (200, 200, 0), (50, 200, 0)],
                           [(75, 75, 0), (125, 175, 0), (175, 75, 0)]],
        "star": [[(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]],
        "concave": [[(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 1, 0), (0, 4, 0)]],
        "nested_reversed": [[(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)],
                            [(-0.5, -0.5, 0), (-0.5, 0.5, 0), (0.5, 0.5, 0), (0.5, -0.5, 0)]],
        "tilted_3d": [[(0, 0, 0), (2, 0, 1), (2, 2, 2), (1, 0.5, 1), (0, 2, 1)]],
        "duplicate_points": [[(0, 0, 0), (2, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 0)]],
    }
    rng = random.Random(7)
    for k in range(12):           # grid-snapped: collinear edges and coincident vertices
        cases[f"grid{k}"] = [[(rng.randint(0, 12) / 2, rng.randint(0, 12) / 2, 0)
                              for _ in range(rng.randint(3, 10))]
                             for _ in range(rng.randint(1, 3))]
        cases[f"float{k}"] = [[(rng.random() * 10, rng.random() * 10, rng.random() * 0.01)
                               for _ in range(rng.randint(3, 12))]
                              for _ in range(rng.randint(1, 3))]
    return cases


CASES = _cases()


@pytest.mark.parametrize("name", sorted(CASES))
def test_callbacks_match_mesa_glu(name, mesa):
    GLU = mesa[1]
    contours = CASES[name]
    drawn = False
    for rule in RULES:
        for kw in ({}, {"boundary": True}, {"edge_flags": True}, {"data_forms": True}):
            ref = _record(GLU, contours, rule, **kw)
            out = _record(sglu, contours, rule, **kw)
            assert out == ref, (rule, kw)
            drawn |= any(isinstance(x, tuple) and x[0] == "B" for x in ref)
    assert drawn                                  # the comparison is not between empty lists


def test_explicit_normal_matches_mesa_glu(mesa):
    contours = [[(0, 0, 0), (0, 0, 2), (2, 0, 2), (1, 0, 1), (2, 0, 0)]]      # the x-z plane
    for normal in ((0, 1, 0), (0, -1, 0)):
        assert _record(sglu, contours, RULES[0], normal=normal) == \
            _record(mesa[1], contours, RULES[0], normal=normal)


def _misuse(G):
    """State-machine misuse and bad properties; -> the errors reported, in order."""
    errors = []
    t = G.gluNewTess()
    G.gluTessCallback(t, G.GLU_TESS_ERROR, lambda e: errors.append(int(e)))
    G.gluTessVertex(t, (0, 0, 0), "a")            # no polygon, no contour: both reported
    G.gluTessVertex(t, (1, 0, 0), "b")
    G.gluTessVertex(t, (0, 1, 0), "c")
    G.gluTessEndPolygon(t)                        # the contour was not ended
    G.gluTessBeginPolygon(t, None)
    G.gluTessBeginPolygon(t, None)                # polygon not ended: dropped, reported
    G.gluTessEndContour(t)                        # no contour begun
    G.gluTessEndPolygon(t)
    G.gluTessProperty(t, G.GLU_TESS_TOLERANCE, 2.0)             # out of [0, 1]
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, 100130.5)     # not an integer
    G.gluTessProperty(t, 12345, 1.0)                            # no such property
    errors.append(G.gluGetTessProperty(t, 12345))
    G.gluTessBeginPolygon(t, None)                # a star without a combine callback
    G.gluTessBeginContour(t)
    for p in [(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]:
        G.gluTessVertex(t, p, p)
    G.gluTessEndContour(t)
    G.gluTessEndPolygon(t)
    G.gluTessBeginPolygon(t, None)
    G.gluTessBeginContour(t)
    G.gluTessVertex(t, (1e151, 0, 0), "far")      # clamped to GLU_TESS_MAX_COORD, reported
    G.gluTessEndContour(t)
    G.gluTessEndPolygon(t)
    # an unknown integer winding rule falls through into GLU_TESS_BOUNDARY_ONLY in SGI's code
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, 7.0)
    errors.append(G.gluGetTessProperty(t, G.GLU_TESS_BOUNDARY_ONLY))
    errors.append(G.gluGetTessProperty(t, G.GLU_TESS_WINDING_RULE))
    G.gluTessBeginPolygon(t, None)
    G.gluDeleteTess(t)                            # deleted in a polygon: reported
    return errors


def test_error_callbacks_match_mesa_glu(mesa):
    ref = _misuse(mesa[1])
    assert sglu.GLU_TESS_NEED_COMBINE_CALLBACK in ref and sglu.GLU_INVALID_ENUM in ref
    assert _misuse(sglu) == ref


def test_properties_and_strings(mesa):
    GLU = mesa[1]
    t = sglu.gluNewTess()
    assert sglu.gluGetTessProperty(t, sglu.GLU_TESS_WINDING_RULE) == sglu.GLU_TESS_WINDING_ODD
    sglu.gluTessProperty(t, sglu.GLU_TESS_TOLERANCE, 0.25)
    assert sglu.gluGetTessProperty(t, sglu.GLU_TESS_TOLERANCE) == 0.25
    sglu.gluTessProperty(t, sglu.GLU_TESS_WINDING_RULE, sglu.GLU_TESS_WINDING_ABS_GEQ_TWO)
    assert sglu.gluGetTessProperty(t, sglu.GLU_TESS_WINDING_RULE) == 100134
    with pytest.raises(ValueError):
        sglu.gluTessCallback(t, 4242, print)
    with pytest.raises(ValueError, match="3 doubles"):
        sglu.gluTessVertex(t, (1, 2), None)
    for name in (GLU.GLU_VERSION, GLU.GLU_EXTENSIONS, 12345):
        assert sglu.gluGetString(name) == GLU.gluGetString(name)
    assert sglu.GLU_VERSION_1_1 == sglu.GLU_VERSION_1_2 == sglu.GLU_VERSION_1_3 == 1
    for code in (100151, 100156, 100251, 100287, 100900, 100902, 100904):
        assert sglu.gluErrorString(code) == GLU.gluErrorString(code)
