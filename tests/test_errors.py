"""Each misuse sets the GL error the spec names and changes nothing; PyOpenGL's raising model."""
import numpy as np
import pytest

import softgl
from softgl.gl import *


def raises(err, fn, *args):
    with pytest.raises(softgl.GLError) as e:
        fn(*args)
    assert e.value.err == err, f"{fn.__name__}{args}: {e.value.err:#x} != {err:#x}"
    return e.value


def test_glerror_has_pyopengl_fields(ctx):
    e = raises(GL_INVALID_ENUM, glEnable, 0x1234)
    assert e.baseOperation is glEnable and e.cArguments == (0x1234,)
    assert e.description == b"invalid enumerant"
    assert glGetError() == GL_NO_ERROR                    # raising consumed the flag


@pytest.mark.parametrize("call", [
    (GL_INVALID_ENUM, glEnable, 0x1234), (GL_INVALID_ENUM, glDepthFunc, GL_TRIANGLES),
    (GL_INVALID_ENUM, glMatrixMode, GL_LESS), (GL_INVALID_ENUM, glBegin, 0x20),
    (GL_INVALID_ENUM, glBlendFunc, GL_ONE, GL_SRC_ALPHA_SATURATE),
    (GL_INVALID_ENUM, glStencilOp, GL_KEEP, GL_LESS, GL_KEEP), (GL_INVALID_ENUM, glCullFace, GL_CW),
    (GL_INVALID_ENUM, glShadeModel, GL_LINE), (GL_INVALID_ENUM, glGetIntegerv, GL_TRIANGLES),
    (GL_INVALID_VALUE, glViewport, 0, 0, -1, 5), (GL_INVALID_VALUE, glScissor, 0, 0, 3, -2),
    (GL_INVALID_VALUE, glFrustum, -1, 1, -1, 1, 0, 10), (GL_INVALID_VALUE, glFrustum, -1, -1, -1, 1, 1, 10),
    (GL_INVALID_VALUE, glOrtho, 0, 1, 0, 1, 2, 2), (GL_INVALID_VALUE, glPointSize, 0),
    (GL_INVALID_VALUE, glLineWidth, -1), (GL_INVALID_VALUE, glDrawArrays, GL_POINTS, 0, -1),
    (GL_INVALID_VALUE, glClear, 0x1), (GL_INVALID_VALUE, glVertexPointer, 5, GL_FLOAT, 0, [0.0] * 10),
    (GL_INVALID_ENUM, glVertexPointer, 3, GL_UNSIGNED_BYTE, 0, [0] * 9),
    (GL_INVALID_OPERATION, glEnd),
])
def test_misuse_sets_the_named_error(ctx, call):
    raises(*call)


def test_error_changes_nothing(ctx):
    glDepthFunc(GL_GREATER)
    raises(GL_INVALID_ENUM, glDepthFunc, 0x9999)
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_GREATER
    glViewport(1, 2, 3, 4)
    raises(GL_INVALID_VALUE, glViewport, 0, 0, -5, 5)
    assert list(glGetIntegerv(GL_VIEWPORT)) == [1, 2, 3, 4]


def test_state_calls_between_begin_and_end_are_invalid_operation(ctx):
    glBegin(GL_TRIANGLES)
    for fn, args in ((glEnable, (GL_DEPTH_TEST,)), (glViewport, (0, 0, 1, 1)),
                     (glMatrixMode, (GL_PROJECTION,)), (glBegin, (GL_POINTS,)), (glClear, (GL_COLOR_BUFFER_BIT,))):
        raises(GL_INVALID_OPERATION, fn, *args)
    glEnd()
    assert not glIsEnabled(GL_DEPTH_TEST)
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW


def test_without_error_checking_errors_are_only_recorded(ctx):
    softgl.ERROR_CHECKING = False
    glEnable(0x1234)                           # no exception
    glViewport(0, 0, -1, -1)                   # a second error does not replace the first
    assert glGetError() == GL_INVALID_ENUM
    assert glGetError() == GL_NO_ERROR


def test_wrong_python_types_are_type_errors(ctx):
    with pytest.raises(TypeError, match="enum"):
        glEnable("GL_DEPTH_TEST")
    with pytest.raises(TypeError):
        glVertex3f("a", 0, 0)
    with pytest.raises(TypeError):
        glClearColor(None, 0, 0, 0)
    with pytest.raises(ValueError):
        glColor3fv([1, 2])


def test_no_context_is_a_clear_error():
    import threading
    errors = []

    def run():
        try:
            glClear(GL_COLOR_BUFFER_BIT)
        except softgl.NoContextError as e:
            errors.append(str(e))
    t = threading.Thread(target=run)
    t.start()
    t.join()
    assert errors and "softgl.Context" in errors[0]
