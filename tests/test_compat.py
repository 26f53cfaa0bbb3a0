"""PyOpenGL's convenience names behave as the calls they stand for."""
import numpy as np
import pytest

from softgl.gl import *


def test_generic_colour_vertex_and_matrix_helpers(ctx):
    glColor(0.5, 0.25, 1.0)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.5, 0.25, 1.0, 1.0])
    glColor((0.1, 0.2, 0.3, 0.4))
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.1, 0.2, 0.3, 0.4], rtol=1e-6)
    glTranslate(1, 2, 3)
    glScale(2, 2, 2)
    np.testing.assert_allclose(glGetFloatv(GL_MODELVIEW_MATRIX)[3][:3], [1, 2, 3])
    np.testing.assert_allclose(glGetFloatv(GL_MODELVIEW_MATRIX)[0][0], 2)
    with pytest.raises(TypeError, match="takes 3, 4 values"):
        glColor(1, 2)


def test_rgb_light_colours_get_alpha_one(ctx):
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.8, 0.8, 0.3))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [0.8, 0.8, 0.3, 1], rtol=1e-6)

