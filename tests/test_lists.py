"""Display lists: recording, replay as batches, list-relative current colour, errors."""
import numpy as np
import pytest

import softgl
from softgl.gl import *


def triangle_and_quad():
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.9, -0.9)
    glVertex2f(-0.1, -0.9)
    glColor3f(0, 1, 0)
    glVertex2f(-0.5, -0.1)
    glEnd()
    glTranslatef(0.9, 0.9, 0)
    glBegin(GL_QUADS)
    for x, y in ((-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3)):
        glVertex2f(x, y)
    glEnd()


def render(use_list, mode=GL_COMPILE):
    ctx = softgl.Context(24, 24)
    glColor3f(1, 0, 0)
    if use_list:
        glNewList(1, mode)
        triangle_and_quad()
        glEndList()
        if mode == GL_COMPILE:
            assert not ctx.image().any()                      # compiling draws nothing
            assert list(glGetFloatv(GL_CURRENT_COLOR)) == [1, 0, 0, 1]
            assert np.allclose(glGetFloatv(GL_MODELVIEW_MATRIX), np.eye(4))
            glCallList(1)
    else:
        triangle_and_quad()
    return ctx.image(), tuple(glGetFloatv(GL_CURRENT_COLOR)), glGetFloatv(GL_MODELVIEW_MATRIX)


@pytest.mark.parametrize("mode", [GL_COMPILE, GL_COMPILE_AND_EXECUTE])
def test_a_list_draws_what_the_calls_draw_and_leaves_the_same_state(mode):
    direct, color, matrix = render(False)
    listed, color2, matrix2 = render(True, mode)
    assert direct[..., 1].any() and direct[..., 0].any()
    np.testing.assert_array_equal(listed, direct)
    assert color2 == color == (0, 1, 0, 1)                    # the last glColor of the list
    np.testing.assert_array_equal(matrix2, matrix)


def test_vertices_before_any_glcolor_take_the_colour_current_at_the_call():
    softgl.Context(8, 8)
    glNewList(1, GL_COMPILE)
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    glEndList()
    for rgb in ((0, 0, 1), (1, 1, 0)):
        glColor3f(*rgb)
        glCallList(1)
        img = softgl.current_context().image()
        assert (img[..., :3] == np.array(rgb) * 255).all()


def test_arguments_are_copied_when_recorded():
    softgl.Context(4, 4)
    color = [0.0, 1.0, 0.0, 1.0]
    glNewList(1, GL_COMPILE)
    glClearColor(*color)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, color)
    glEndList()
    color[0] = 1.0                                            # changed after compiling
    glCallList(1)
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [0, 1, 0, 1])
    np.testing.assert_array_equal(glGetFloatv(GL_COLOR_CLEAR_VALUE), [0, 1, 0, 1])


def test_vertex_arrays_are_dereferenced_when_compiled():
    softgl.Context(8, 8)
    verts = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, verts)
    glNewList(1, GL_COMPILE)
    glDrawArrays(GL_QUADS, 0, 4)
    glEndList()
    verts[:] = 0                                              # the list keeps the old values
    glCallList(1)
    assert softgl.current_context().image()[..., 0].all()


def test_queries_and_client_state_execute_at_once_while_compiling():
    softgl.Context(4, 4)
    glNewList(1, GL_COMPILE)
    glEnableClientState(GL_NORMAL_ARRAY)
    assert glIsEnabled(GL_NORMAL_ARRAY)
    assert glGetIntegerv(GL_LIST_INDEX) == 1
    glEnable(GL_LIGHTING)                                     # compiled, not executed
    assert not glIsEnabled(GL_LIGHTING)
    glEndList()
    glCallList(1)
    assert glIsEnabled(GL_LIGHTING)


def test_call_lists_with_a_base_and_nested_calls():
    softgl.Context(4, 4)
    base = glGenLists(3)
    assert base >= 1 and all(glIsList(base + i) for i in range(3))
    for i in range(3):
        glNewList(base + i, GL_COMPILE)
        glTranslatef(1.0 + i, 0, 0)
        glEndList()
    glNewList(base + 3, GL_COMPILE)
    glCallList(base + 2)
    glEndList()
    glListBase(base)
    glCallLists([0, 1])                                       # +1, +2
    glCallLists(1, GL_UNSIGNED_BYTE, bytes([3]))              # list base+3 -> base+2: +3
    assert glGetFloatv(GL_MODELVIEW_MATRIX)[3][0] == 6.0
    glDeleteLists(base, 4)
    assert not glIsList(base)
    glCallList(base)                                          # deleted: nothing happens


def test_recursion_stops_at_the_nesting_limit():
    softgl.Context(4, 4)
    glNewList(1, GL_COMPILE)
    glTranslatef(1, 0, 0)
    glCallList(1)                                             # calls itself
    glEndList()
    glCallList(1)
    assert glGetFloatv(GL_MODELVIEW_MATRIX)[3][0] == 64       # GL_MAX_LIST_NESTING


@pytest.mark.parametrize("calls, error", [
    (lambda: glNewList(0, GL_COMPILE), GL_INVALID_VALUE),
    (lambda: glNewList(1, GL_FILL), GL_INVALID_ENUM),
    (lambda: glEndList(), GL_INVALID_OPERATION),
    (lambda: (glNewList(1, GL_COMPILE), glNewList(2, GL_COMPILE)), GL_INVALID_OPERATION),
    (lambda: glGenLists(-1), GL_INVALID_VALUE),
    (lambda: glDeleteLists(1, -1), GL_INVALID_VALUE),
])
def test_misuse_sets_the_gl_error(calls, error):
    softgl.Context(4, 4)
    softgl.ERROR_CHECKING = False
    try:
        calls()
        assert glGetError() == error
    finally:
        softgl.ERROR_CHECKING = True


def test_glrect_between_begin_and_end_adds_nothing():
    softgl.Context(8, 8)
    softgl.ERROR_CHECKING = False
    try:
        glBegin(GL_TRIANGLES)
        glVertex2f(-1, -1)
        glRectf(-1, -1, 1, 1)
        glVertex2f(1, -1)
        glVertex2f(0, 1)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
        img = softgl.current_context().image()
        assert img[..., 0].any() and not img[0, 0, 0]      # one triangle, not the full square
    finally:
        softgl.ERROR_CHECKING = True


@pytest.mark.parametrize("mode", [GL_COMPILE, GL_COMPILE_AND_EXECUTE])
def test_a_list_runs_on_past_a_failing_command_and_reports_it_after(mode):
    softgl.Context(4, 4)
    glNewList(1, mode)
    glTranslatef(1, 0, 0)
    glEnable(0)                                               # GL_INVALID_ENUM when it runs
    glTranslatef(0, 2, 0)
    if mode == GL_COMPILE:
        glEndList()
        run = lambda: glCallList(1)                           # noqa: E731
    else:
        run = glEndList
    with pytest.raises(softgl.GLError) as e:
        run()
    assert e.value.err == GL_INVALID_ENUM and e.value.baseOperation.__name__ == "glEnable"
    m = glGetFloatv(GL_MODELVIEW_MATRIX)
    assert (m[3][0], m[3][1]) == (1, 2)                       # the rest of the list ran
    assert glGetError() == GL_NO_ERROR                        # raised, so cleared
    assert glIsList(1)
    softgl.ERROR_CHECKING = False
    try:
        glCallList(1)
        assert glGetError() == GL_INVALID_ENUM
        assert glGetError() == GL_NO_ERROR
    finally:
        softgl.ERROR_CHECKING = True
