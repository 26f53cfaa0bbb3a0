"""Planar shadow matrices against points projected by hand."""
import numpy as np
import pytest

import softgl
from softgl.gl import *


def project(M, p):
    v = M.T.astype(np.float64) @ np.append(p, 1.0)
    return v[:3] / v[3]


def test_plane_from_point_normal():
    np.testing.assert_allclose(softgl.plane_from_point_normal((0, 2, 0), (0, 1, 0)), [0, 1, 0, -2])
    np.testing.assert_allclose(softgl.plane_from_point_normal((1, 1, 1), (1, 2, 3)), [1, 2, 3, -6])
    with pytest.raises(ValueError):
        softgl.plane_from_point_normal((0, 0, 0), (0, 0, 0))


def test_point_light_projects_along_the_ray_from_the_light():
    plane = softgl.plane_from_point_normal((0, 0, 0), (0, 1, 0))          # y = 0
    M = softgl.shadow_matrix(plane, (0, 4, 0, 1))
    assert M.shape == (4, 4) and M.dtype == np.float32
    # from (0, 4, 0) through (1, 2, 0): the ray hits y = 0 at x = 2
    np.testing.assert_allclose(project(M, (1, 2, 0)), [2, 0, 0], atol=1e-6)
    np.testing.assert_allclose(project(M, (-1, 1, 3)), [-4 / 3, 0, 4], atol=1e-6)


def test_directional_light_projects_along_its_direction():
    plane = softgl.plane_from_point_normal((0, -1, 0), (0, 1, 0))         # y = -1
    M = softgl.shadow_matrix(plane, (1, 1, 0, 0))                         # light up and to +x
    np.testing.assert_allclose(project(M, (0, 1, 0)), [-2, -1, 0], atol=1e-6)


def test_points_on_the_plane_stay_put_and_gl_applies_it_like_the_textbook_matrix():
    plane = softgl.plane_from_point_normal((0, 1, 0), (0.3, 1, 0.2))
    M = softgl.shadow_matrix(plane, (2, 5, 1, 1))
    p = np.array([1.0, 1.0 - (0.3 * 1 + 0.2 * 2) / 1.0, 2.0])             # on the plane
    np.testing.assert_allclose(project(M, p), p, atol=1e-5)
    softgl.Context(2, 2)
    glMultMatrixf(M)
    np.testing.assert_allclose(glGetFloatv(GL_MODELVIEW_MATRIX).T, M.T, atol=1e-6)
