import os

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")   # before anything imports OpenGL
os.environ.setdefault("SOFTGL_QUIET", "1")

import pytest  # noqa: E402

import softgl  # noqa: E402
from softgl import gl  # noqa: E402

from tests import reference  # noqa: E402


@pytest.fixture
def ctx():
    """A small current context; the test fails if it leaves a GL error behind."""
    softgl.ERROR_CHECKING = True
    c = softgl.Context(8, 6)
    yield c
    softgl.ERROR_CHECKING = True
    c.make_current()
    assert gl.glGetError() == gl.GL_NO_ERROR, "test left a GL error behind"


@pytest.fixture(scope="session")
def mesa():
    """PyOpenGL on OSMesa.  Missing Mesa fails the run in CI (CI=true) and skips elsewhere."""
    try:
        return reference.mesa()
    except reference.MesaUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"differential tests need Mesa in CI: {e}")
        pytest.skip(str(e))


@pytest.fixture(scope="session")
def xdisplay():
    """An Xvfb display for the freeglut side of the GLUT tests and for --window.  Missing Xvfb
    fails the run in CI and skips elsewhere."""
    from tests.glut_programs import Xvfb, XvfbUnavailable
    try:
        x = Xvfb()
    except XvfbUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"the GLUT tests need Xvfb in CI: {e}")
        pytest.skip(str(e))
    yield x.display
    x.close()
