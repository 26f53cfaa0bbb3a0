"""glPushAttrib / glPopAttrib and the client attribute stack."""
import numpy as np
import pytest

import softgl
from softgl.gl import *


def test_pop_restores_exactly_the_pushed_groups(ctx):
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT)
    glEnable(GL_LIGHTING)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 0, 0, 1))
    glShadeModel(GL_FLAT)
    glClearColor(0.5, 0.5, 0.5, 1)                  # GL_COLOR_BUFFER_BIT: not pushed
    glPopAttrib()
    assert not glIsEnabled(GL_LIGHTING)
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [1, 1, 1, 1])
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    np.testing.assert_array_equal(glGetFloatv(GL_COLOR_CLEAR_VALUE), [0.5, 0.5, 0.5, 1])


@pytest.mark.parametrize("bit, change, query, before", [
    (GL_CURRENT_BIT, lambda: glColor3f(1, 0, 0), GL_CURRENT_COLOR, [1, 1, 1, 1]),
    (GL_POINT_BIT, lambda: glPointSize(5), GL_POINT_SIZE, 1),
    (GL_LINE_BIT, lambda: glLineStipple(3, 0xF0F0), GL_LINE_STIPPLE_PATTERN, 0xFFFF),
    (GL_POLYGON_BIT, lambda: glPolygonMode(GL_FRONT_AND_BACK, GL_LINE), GL_POLYGON_MODE,
     [GL_FILL, GL_FILL]),
    (GL_FOG_BIT, lambda: glFogf(GL_FOG_END, 9), GL_FOG_END, 1),
    (GL_DEPTH_BUFFER_BIT, lambda: glDepthFunc(GL_ALWAYS), GL_DEPTH_FUNC, GL_LESS),
    (GL_STENCIL_BUFFER_BIT, lambda: glStencilMask(3), GL_STENCIL_WRITEMASK, 0xFF),
    (GL_VIEWPORT_BIT, lambda: glViewport(1, 1, 2, 2), GL_VIEWPORT, [0, 0, 8, 6]),
    (GL_TRANSFORM_BIT, lambda: glMatrixMode(GL_PROJECTION), GL_MATRIX_MODE, GL_MODELVIEW),
    (GL_COLOR_BUFFER_BIT, lambda: glBlendFunc(GL_ONE, GL_ONE), GL_BLEND_SRC, GL_ONE),
    (GL_HINT_BIT, lambda: glHint(GL_FOG_HINT, GL_NICEST), GL_FOG_HINT, GL_DONT_CARE),
    (GL_LIST_BIT, lambda: glListBase(7), GL_LIST_BASE, 0),
    (GL_SCISSOR_BIT, lambda: glScissor(1, 1, 1, 1), GL_SCISSOR_BOX, [0, 0, 8, 6]),
    (GL_PIXEL_MODE_BIT, lambda: glPixelZoom(2, 2), GL_ZOOM_X, 1),
])
def test_each_group_bit(ctx, bit, change, query, before):
    glPushAttrib(bit)
    change()
    glPopAttrib()
    np.testing.assert_array_equal(glGetFloatv(query), np.asarray(before, float))


def test_a_group_not_pushed_is_not_restored(ctx):
    glPushAttrib(GL_POINT_BIT)
    glLineWidth(4)
    glPopAttrib()
    assert glGetFloatv(GL_LINE_WIDTH) == 4


def test_client_attrib_restores_arrays_and_pixel_store(ctx):
    data = np.zeros((3, 3), np.float32)
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, data)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPopClientAttrib()
    assert not glIsEnabled(GL_VERTEX_ARRAY)
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 4


def test_stack_overflow_and_underflow(ctx):
    softgl.ERROR_CHECKING = False
    for _ in range(16):
        glPushAttrib(GL_ALL_ATTRIB_BITS)
    assert glGetError() == GL_NO_ERROR and glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 16
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    assert glGetError() == GL_STACK_OVERFLOW
    for _ in range(16):
        glPopAttrib()
    glPopAttrib()
    assert glGetError() == GL_STACK_UNDERFLOW
    glPopClientAttrib()
    assert glGetError() == GL_STACK_UNDERFLOW


def test_colour_material_takes_the_colour_current_before_the_pop(ctx):
    # Mesa's order: with colour material on, the popped material takes the pre-pop colour.
    glEnable(GL_COLOR_MATERIAL)
    glColor3f(0.2, 0.4, 0.9)
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glColor3f(0.9, 0.3, 0.1)
    glPopAttrib()
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.2, 0.4, 0.9, 1])
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.9, 0.3, 0.1, 1],
                               rtol=1e-6)
