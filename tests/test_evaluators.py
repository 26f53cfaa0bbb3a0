"""Evaluators (5.1): map storage and queries, the errors the spec names (checked against Mesa),
the evaluation arithmetic on small exact cases, GL_EVAL_BIT and the current values."""
import numpy as np
import pytest

import softgl
from softgl.api import eval as ev
from softgl.gl import *
from tests import reference

CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]


def test_initial_maps_and_grid(ctx):
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF), [1, 1, 1, 1])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF), [0, 0, 0, 1])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_NORMAL, GL_COEFF), [0, 0, 1])
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_INDEX, GL_ORDER), [1, 1])
    np.testing.assert_array_equal(glGetMapdv(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN), [0, 1])
    assert glGetIntegerv(GL_MAX_EVAL_ORDER) == 30
    np.testing.assert_array_equal(glGetFloatv(GL_MAP2_GRID_DOMAIN), [0, 1, 0, 1])
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [1, 1])
    assert not glIsEnabled(GL_AUTO_NORMAL) and not glIsEnabled(GL_MAP2_VERTEX_3)


def test_map_storage_both_signatures(ctx):
    glMap1f(GL_MAP1_VERTEX_3, 1.0, 3.0, CURVE)                     # PyOpenGL's form
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF), np.ravel(CURVE))
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 4
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN), [1, 3])
    # the C form with a stride: every other 4-float group of a flat array, as GL_MAP1_COLOR_4
    flat = np.arange(24, dtype=np.float32)
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 8, 3, flat)
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF),
                                  [0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19])
    glMap2d(GL_MAP2_TEXTURE_COORD_2, 0, 2, 3, 2, 5, 6, 12, 2, np.arange(30.0))
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF),
                                  [0, 1, 12, 13, 3, 4, 15, 16])
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER), [2, 2])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN), [0, 2, 5, 6])
    # glGetMapiv rounds as Mesa (lroundf: halves away from zero); PyOpenGL's out-array filled
    glMap1f(GL_MAP1_TEXTURE_COORD_1, -2.5, 1.5, [[0.5], [-1.5], [2.49]])
    np.testing.assert_array_equal(glGetMapiv(GL_MAP1_TEXTURE_COORD_1, GL_COEFF), [1, -2, 2])
    np.testing.assert_array_equal(glGetMapiv(GL_MAP1_TEXTURE_COORD_1, GL_DOMAIN), [-3, 2])
    out = np.zeros(3, np.float32)
    glGetMapfv(GL_MAP1_TEXTURE_COORD_1, GL_COEFF, out)
    np.testing.assert_array_equal(out, np.float32([0.5, -1.5, 2.49]))


def test_horner_and_de_casteljau_exact():
    # a quadratic Bézier curve at t = 0.5: (p0 + 2 p1 + p2) / 4, exact in binary
    cp = [np.array([0, 0], np.float32), np.array([2, 4], np.float32),
          np.array([4, 0], np.float32)]
    t = np.array([[0.5], [0.0], [1.0]], np.float32)
    np.testing.assert_array_equal(ev._horner(cp, t), [[2, 2], [0, 0], [4, 0]])
    # a bilinear patch: point, du, dv and the auto normal
    cn = np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], np.float32)
    u = v = np.array([[0.5]], np.float32)
    out, du, dv = ev._de_casteljau_surf(cn, u, v)
    np.testing.assert_array_equal(out, [[0.5, 0.5, 0.25]])
    np.testing.assert_array_equal(du, [[1, 0, 0.5]])
    np.testing.assert_array_equal(dv, [[0, 1, 0.5]])
    n = ev._auto_normal(out, du, dv)
    np.testing.assert_allclose(n, [[-0.5, -0.5, 1]] / np.sqrt(1.5), rtol=1e-6)
    # the cubic surface agrees with the tensor-product Bernstein form
    rng = np.random.default_rng(1)
    cn = rng.normal(size=(4, 3, 3)).astype(np.float32)
    u = np.array([[0.2], [0.7]], np.float32)
    v = np.array([[0.9], [0.35]], np.float32)

    def bern(n, t):
        from math import comb
        return np.array([comb(n, i) * t ** i * (1 - t) ** (n - i) for i in range(n + 1)])
    for k in range(2):
        ref = np.einsum("i,j,ijc->c", bern(3, float(u[k, 0])), bern(2, float(v[k, 0])), cn)
        np.testing.assert_allclose(ev._horner_surf(cn, u, v)[k], ref, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(ev._de_casteljau_surf(cn, u, v)[0][k], ref, rtol=1e-5,
                                   atol=1e-6)


def test_mesh_steps_are_running_float_sums():
    # Mesa's loop adds du each step: 10 steps of 0.1f do not land on 1.0f exactly
    s = ev._steps(np.float32(0), np.float32(0.1), 11)
    acc = np.float32(0)
    for i in range(1, 11):
        acc = np.float32(acc + np.float32(0.1))
        assert s[i] == acc
    assert s.dtype == np.float32


def test_current_values_unchanged_by_evaluation(ctx):
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, CURVE)
    glMap1f(GL_MAP1_COLOR_4, 0, 1, [[1, 0, 0, 1], [0, 0, 1, 1]])
    glMap1f(GL_MAP1_NORMAL, 0, 1, [[1, 0, 0], [0, 1, 0]])
    for cap in (GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP1_NORMAL):
        glEnable(cap)
    glColor4f(0.25, 0.5, 0.75, 1.0)
    glNormal3f(0, 0, -1)
    glBegin(GL_LINE_STRIP)
    glEvalCoord1f(0.3)
    glEvalCoord1f(0.8)
    glEnd()
    glMapGrid1f(4, 0, 1)
    glEvalMesh1(GL_LINE, 0, 4)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 1.0])
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_NORMAL), [0, 0, -1])


def test_eval_bit_saves_grid_and_enables(ctx):
    glMapGrid2f(5, 0, 2, 7, 1, 3)
    glPushAttrib(GL_EVAL_BIT)
    glMapGrid2f(9, 0, 1, 9, 0, 1)
    glMapGrid1f(3, 0, 1)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_MAP2_VERTEX_4)
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, CURVE)                 # the maps are not in the group
    glPopAttrib()
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [5, 7])
    np.testing.assert_array_equal(glGetFloatv(GL_MAP2_GRID_DOMAIN), [0, 2, 1, 3])
    assert glGetIntegerv(GL_MAP1_GRID_SEGMENTS) == 1       # pushed before any glMapGrid1
    assert not glIsEnabled(GL_AUTO_NORMAL) and not glIsEnabled(GL_MAP2_VERTEX_4)
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 4


def test_map_and_eval_mesh_in_a_display_list_run_when_called(ctx):
    """glMap is compiled with a copy of its points; glEvalMesh evaluates when called."""
    pts = np.array(CURVE, np.float32)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, pts)
    glEndList()
    pts[:] = 0                                             # the list kept its own copy
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 1     # compiled, not executed
    glCallList(lst)
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF), np.ravel(CURVE))


# --- the errors, call for call against Mesa ---------------------------------------------------

def _error_calls(gl):
    """A sequence of misused calls; each is followed by the GL error it leaves."""
    pts3 = [[0, 0, 0], [1, 1, 0], [2, 0, 0]]
    grid3 = [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 1]]]
    return [
        lambda: gl.glMapGrid1f(1, 0.0, 1.0),                              # fine
        lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 0.0, pts3),          # u1 == u2
        lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, pts3),          # stride 3 < 4
        lambda: gl.glMap1f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, pts3),          # a 2D target
        lambda: gl.glMap1f(gl.GL_TEXTURE_2D, 0.0, 1.0, pts3),             # not a map
        lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[0, 0, 0]] * 31),   # order 31
        lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 1, 1, grid3),       # v1 == v2
        lambda: gl.glMap2f(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1, grid3),        # stride 3 < 4
        lambda: gl.glMap2f(gl.GL_MAP1_COLOR_4, 0, 1, 0, 1, grid3),        # a 1D target
        lambda: gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1, grid3),         # fine
        lambda: gl.glMapGrid1f(0, 0.0, 1.0),
        lambda: gl.glMapGrid2f(4, 0.0, 1.0, -1, 0.0, 1.0),
        lambda: gl.glMapGrid2d(4, 0.0, 1.0, 2, 0.0, 1.0),                 # fine
        lambda: gl.glEvalMesh1(gl.GL_FILL, 0, 4),
        lambda: gl.glEvalMesh2(gl.GL_POINTS, 0, 4, 0, 4),
        lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4),                   # fine (no map on)
        lambda: gl.glGetMapfv(gl.GL_TEXTURE_2D, gl.GL_COEFF, np.zeros(16, np.float32)),
        lambda: gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, gl.GL_TEXTURE_2D, np.zeros(16, np.float32)),
        lambda: (gl.glBegin(gl.GL_POINTS), gl.glEvalCoord2f(0.5, 0.5), gl.glEvalPoint1(1),
                 gl.glEnd()),                                             # fine
    ]


def _errors(gl, calls):
    codes = []
    for call in calls:
        try:
            call()
        except Exception as e:                     # PyOpenGL's and softgl's GLError
            if getattr(e, "err", None) is None:
                raise
            codes.append(int(e.err))
            continue
        codes.append(int(gl.glGetError()))
    return codes


def test_errors_match_mesa(mesa):
    got = {}

    def scene(gl, glu, w, h):
        got[gl.__name__] = _errors(gl, _error_calls(gl))
    reference.render_mesa(scene, 8, 8)
    reference.render_softgl(scene, 8, 8)
    mesa_codes, soft_codes = got["OpenGL.GL"], got["softgl.gl"]
    assert mesa_codes.count(GL_NO_ERROR) < len(mesa_codes)           # the test has teeth
    assert soft_codes == mesa_codes


def test_map_calls_between_begin_and_end_are_invalid_operation(ctx):
    """The spec's GL_INVALID_OPERATION (Mesa 22 lets glMap / glMapGrid through there)."""
    softgl.ERROR_CHECKING = False
    for call in (lambda: glMap1f(GL_MAP1_VERTEX_3, 0, 1, CURVE),
                 lambda: glMapGrid1f(2, 0, 1), lambda: glEvalMesh1(GL_LINE, 0, 2),
                 lambda: glEvalMesh2(GL_FILL, 0, 2, 0, 2)):
        glBegin(GL_POINTS)
        call()
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 1        # nothing was stored


def test_wrong_argument_types_are_readable(ctx):
    with pytest.raises(ValueError, match="points must be 2-D"):
        glMap1f(GL_MAP1_VERTEX_3, 0, 1, [0, 1, 2])
    with pytest.raises(TypeError, match="glMap2f takes"):
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, [[[0, 0, 0]]])
    with pytest.raises(ValueError, match="needs 12 values"):
        glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, [0.0] * 8)


def _mixed_strip(maps_on):
    """A lit line strip mixing glVertex, glEvalCoord1f, glEvalPoint1, glMaterial and glTexCoord
    calls, drawn with the 1D maps on or off."""
    def draw():
        glBegin(GL_LINE_STRIP)
        glVertex3f(-0.9, -0.9, 0)
        glEvalCoord1f(0.0)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 1.0, 0.3, 1.0))
        glVertex3f(-0.5, 0.8, 0)
        glEvalPoint1(2)
        glTexCoord2f(0.5, 0.5)
        glEvalCoord1f(1.0)
        glVertex3f(0.9, -0.9, 0)
        glEnd()
    return draw


@pytest.mark.parametrize("maps_on", [False, True])
def test_eval_calls_in_a_list_draw_as_immediate_mode(ctx, maps_on):
    """A glBegin/glEnd with glEvalCoord / glEvalPoint compiled into a list draws the pixels
    the same calls draw in immediate mode, with the maps and grid enabled after compiling (or
    none: the evaluations are dropped and the glMaterial change still lands on its vertex),
    and leaves the same current colour, normal and texture coordinates."""
    def frame(listed):
        softgl.Context(48, 48)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLineWidth(3)
        draw = _mixed_strip(maps_on)
        if listed:
            lst = glGenLists(1)
            glNewList(lst, GL_COMPILE)
            draw()
            glEndList()
        glColor3f(0.3, 0.6, 0.9)
        glNormal3f(0, 0.6, 0.8)
        if maps_on:
            glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, [[-0.8, 0.9, 0], [0, -2, 0], [0.8, 0.9, 0]])
            glMap1f(GL_MAP1_NORMAL, 0.0, 1.0, [[1, 0, 0], [0, 0, 1]])
            glEnable(GL_MAP1_VERTEX_3)
            glEnable(GL_MAP1_NORMAL)
            glMapGrid1f(4, 0.0, 1.0)
        glCallList(lst) if listed else draw()
        img = glReadPixels(0, 0, 48, 48, GL_RGBA, GL_UNSIGNED_BYTE)
        return (np.frombuffer(img, np.uint8).copy(), tuple(glGetFloatv(GL_CURRENT_COLOR)),
                tuple(glGetFloatv(GL_CURRENT_NORMAL)),
                tuple(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)))
    immediate, listed = frame(False), frame(True)
    assert (immediate[0] != immediate[0][:4].tolist() * (48 * 48)).any()     # not blank
    np.testing.assert_array_equal(listed[0], immediate[0])
    assert listed[1:] == immediate[1:]
    ctx.make_current()
