"""Matrix stacks and the projection / transform matrices, against the formulas of 2.11."""
import math

import numpy as np
import pytest

import softgl
from softgl.gl import *
from softgl.glu import *


def current(mode=GL_MODELVIEW_MATRIX):
    return glGetDoublev(mode).T                 # GL returns column-major: transpose to row-major


def test_frustum_matches_formula(ctx):
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 3, -2, 1, 1, 10)
    l, r, b, t, n, f = -1, 3, -2, 1, 1, 10
    expected = np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                         [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                         [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                         [0, 0, -1, 0]])
    np.testing.assert_allclose(current(GL_PROJECTION_MATRIX), expected)


def test_ortho_matches_formula(ctx):
    glMatrixMode(GL_PROJECTION)
    glOrtho(-2, 6, -1, 3, 0.5, 4)
    expected = np.array([[2 / 8, 0, 0, -4 / 8], [0, 2 / 4, 0, -2 / 4],
                         [0, 0, -2 / 3.5, -4.5 / 3.5], [0, 0, 0, 1]])
    np.testing.assert_allclose(current(GL_PROJECTION_MATRIX), expected)


def test_perspective_is_a_symmetric_frustum(ctx):
    glMatrixMode(GL_PROJECTION)
    gluPerspective(60, 2.0, 1, 100)
    p = current(GL_PROJECTION_MATRIX)
    f = 1 / math.tan(math.radians(30))
    np.testing.assert_allclose(np.diag(p)[:2], [f / 2, f])
    np.testing.assert_allclose(p[2:, 2:], [[-101 / 99, -200 / 99], [-1, 0]])


def test_lookat_maps_eye_to_origin_and_center_to_minus_z(ctx):
    gluLookAt(1, 2, 3, 1, 2, -7, 0, 1, 0)
    m = current()
    np.testing.assert_allclose(m @ [1, 2, 3, 1], [0, 0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(m @ [1, 2, -7, 1], [0, 0, -10, 1], atol=1e-12)


def test_lookat_cross_products_are_np_cross_bit_for_bit():
    """gluLookAt's cross products (geometry.matrices._cross) are np.cross's arithmetic: the same
    bytes on random and special vectors, signed zeros, infinities and NaNs included (a changed
    last bit of the view matrix would move pixels)."""
    from softgl.geometry.matrices import _cross
    rng = np.random.default_rng(7)
    special = [0.0, -0.0, 1.0, -1.0, 1 / 3, 1e300, -1e-300, 5e-324, math.inf, -math.inf, math.nan]
    with np.errstate(all="ignore"):
        for i in range(5000):
            if i % 3:
                v = rng.standard_normal(6) * 10.0 ** rng.integers(-6, 6, 6)
            else:
                v = rng.choice(special, 6)
            got, want = _cross(v[:3], v[3:]), np.cross(v[:3], v[3:])
            nan = np.isnan(want)
            assert (np.isnan(got) == nan).all(), v
            assert got[~nan].tobytes() == want[~nan].tobytes(), v


def test_get_returns_column_major_and_load_reads_memory_order(ctx):
    glTranslatef(1, 2, 3)
    got = glGetFloatv(GL_MODELVIEW_MATRIX)
    assert got.dtype == np.float32 and got.shape == (4, 4)
    np.testing.assert_array_equal(got[3], [1, 2, 3, 1])         # translation in the last row
    glLoadIdentity()
    glLoadMatrixf(got)                                           # round trip through memory order
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), got)
    glLoadIdentity()
    glMultMatrixd(list(got.reshape(-1)))
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), got)


def test_transforms_compose_right_to_left(ctx):
    glTranslatef(10, 0, 0)
    glRotatef(90, 0, 0, 1)
    glScalef(2, 3, 4)
    m = current()
    np.testing.assert_allclose(m @ [1, 0, 0, 1], [10, 2, 0, 1], atol=1e-12)
    np.testing.assert_allclose(m @ [0, 1, 0, 1], [7, 0, 0, 1], atol=1e-12)


def test_push_pop_and_depths(ctx):
    assert glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH) == 32
    assert glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH) == 32
    glTranslatef(1, 0, 0)
    glPushMatrix()
    glScalef(5, 5, 5)
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 2
    glPopMatrix()
    np.testing.assert_allclose(current()[:3, 3], [1, 0, 0])
    for _ in range(31):
        glPushMatrix()
    with pytest.raises(softgl.GLError) as e:
        glPushMatrix()
    assert e.value.err == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 32
    for _ in range(31):
        glPopMatrix()
    with pytest.raises(softgl.GLError) as e:
        glPopMatrix()
    assert e.value.err == GL_STACK_UNDERFLOW


def test_project_unproject_round_trip(ctx):
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, 8 / 6, 0.5, 20)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 1, 4, 0, 0, 0, 0, 1, 0)
    win = gluProject(0.3, -0.2, 0.5)
    obj = gluUnProject(*win)
    np.testing.assert_allclose(obj, [0.3, -0.2, 0.5], atol=1e-9)
    x, y, z = gluProject(0, 0, 0)                                 # the look-at centre
    assert (x, y) == pytest.approx((4.0, 3.0))


def test_draws_normal_matrix_is_the_geometry_one_bit_for_bit():
    """softgl.vertex.transform.normal_matrix (the draw's, computing only the 3x3 it needs) gives
    every bit of softgl.geometry.matrices.normal_matrix: singular, non-finite and rescaled
    matrices included."""
    from softgl.geometry.matrices import normal_matrix as reference
    from softgl.vertex.transform import normal_matrix
    rng = np.random.default_rng(7)
    cases = [np.eye(4), np.zeros((4, 4)), np.diag([2.0, 0.5, -3.0, 1.0])]
    for i in range(300):
        m = rng.standard_normal((4, 4)) * 10.0 ** float(rng.integers(-3, 4))
        if i % 4 == 0:
            m[3] = (0, 0, 0, 1)
        if i % 9 == 0:
            m[1] = 2 * m[0]                              # singular
        if i % 11 == 0:
            m[rng.integers(4), rng.integers(4)] = (np.inf, np.nan)[i % 2]
        cases.append(m)
    for m in cases:
        for normalize, rescale in ((False, False), (False, True), (True, True)):
            want, want_scale = reference(m, normalize, rescale)
            got, scale = normal_matrix(m, normalize, rescale)
            assert got.shape == (3, 3) and got.flags.c_contiguous
            np.testing.assert_array_equal(got.view(np.int64), want.view(np.int64))
            assert scale == want_scale or (math.isnan(scale) and math.isnan(want_scale))


def test_pushed_matrix_is_kept_when_the_top_changes(ctx):
    """glPushMatrix keeps the matrix below by value (the stack shares the array, which no call
    writes in place), and glLoadMatrix does not follow later changes to the caller's array."""
    glTranslatef(1, 2, 3)
    below = current().copy()
    glPushMatrix()
    glRotatef(30, 0, 0, 1)
    glScalef(2, 2, 2)
    glPopMatrix()
    np.testing.assert_array_equal(current(), below)
    m = np.eye(4)
    m[3, 0] = 5.0                                   # column-major memory: x translation 5
    glLoadMatrixd(m)
    m[3, 0] = 7.0
    assert current()[0, 3] == 5.0


def test_a_rotation_given_again_is_the_same_matrix_bit_for_bit(ctx):
    """glRotatef keeps the matrices of the angles and axes it was given (softgl.api.matrix):
    given again (zeros of either sign among them) it multiplies by exactly the matrix the
    formula gives."""
    from softgl.geometry import matrices as M
    values = (0.0, -0.0, 1.0, -1.0, 30.0)
    cases = [(a, x, y, z) for a in values for x in values for y in values for z in values]
    for _ in range(2):                                   # (the second time: kept matrices)
        for a, x, y, z in cases:
            glLoadIdentity()
            glTranslatef(1.0, -2.0, 0.5)
            base = current().copy()
            glRotatef(a, x, y, z)
            assert current().tobytes() == (base @ M.rotate(a, x, y, z)).tobytes(), (a, x, y, z)
