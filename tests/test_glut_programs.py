"""GLUT programs run unchanged: each program of tests/programs, on softgl through ``softgl run``
and on Mesa + freeglut (GLX under Xvfb), frame for frame, by the scene tests' criterion."""
import pytest

from tests import reference
from tests.glut_programs import load, program, run_mesa, run_softgl


CASES = [
    ("gears.py", "", 1),
    ("gears.py", "z,LEFT,UP", 6),             # keys, special keys and the idle callback
    ("shapes.py", "", 1),                     # the solids, teapot included
    ("shapes.py", "w", 2),                    # the wire shapes
    ("shapes.py", "SPACE,SPACE", 3),
    ("quadrics.py", "", 1),                   # GLU quadrics: fill, smooth normals
    ("quadrics.py", "n", 2),                  # flat normals
    ("quadrics.py", "s", 2),                  # GLU_LINE
    ("quadrics.py", "s,s", 3),                # GLU_SILHOUETTE
    ("quadrics.py", "s,s,s", 4),              # GLU_POINT
    ("quadrics.py", "s,n", 3),                # lines with flat normals
    ("features.py", "", 1),                   # linear fog
    ("features.py", "n", 2),                  # exp and exp2 fog
    ("features.py", "n,n", 3),                # user clip planes on triangles, lines, points
    ("features.py", "n,n,n", 4),              # glPolygonMode, culling, flat shading
    ("features.py", "n,n,n,n", 5),            # line stipple on strips, loops and lines
    ("features.py", "n,n,n,n,n", 6),          # raster position, glBitmap, glDrawPixels, zoom
    ("features.py", "n,n,n,n,n,n", 7),        # nested lists, glCallLists, glPushAttrib
    ("textured_teapot.py", "", 1),            # glutSolidTeapot's texture coordinates, mipmapped
    ("textured_teapot.py", "d,SPACE", 3),     # GL_DECAL, turned
]


def _matches_mesa(prog, label, keys, frames, xdisplay, tmp_path):
    """The last frame of ``prog`` on softgl against Mesa + freeglut's, within the criterion
    (the reference not blank); the images and their difference kept in tmp_path."""
    ours, theirs = str(tmp_path / "softgl.png"), str(tmp_path / "mesa.png")
    r = run_softgl(prog, ours, keys, frames)
    assert r.returncode == 0, r.stderr
    m = run_mesa(prog, theirs, xdisplay, keys, frames)
    assert m.returncode == 0, m.stderr
    a, b = load(ours), load(theirs)
    assert a.shape == b.shape
    assert (b.reshape(-1, 3).std(axis=0) > 0).any(), "the reference frame is blank"
    ok, frac, mean = reference.compare(b, a)
    if not ok:
        reference.save_diff(str(tmp_path / "diff"), b[::-1], a[::-1])
    assert ok, f"{label} keys={keys!r}: {frac:.3%} of pixels off by > 2/255, mean " \
               f"{mean:.3f}/255 (images in {tmp_path})"


@pytest.mark.parametrize("name,keys,frames", CASES,
                         ids=[f"{n[:-3]}-{k or 'nokeys'}-{f}" for n, k, f in CASES])
def test_program_matches_mesa_and_freeglut(name, keys, frames, xdisplay, tmp_path):
    _matches_mesa(program(name), name, keys, frames, xdisplay, tmp_path)


# The textured NeHe lessons of the PyOpenGL-Demo package (a test dependency), unchanged, through
# tests/programs/pyopengl_demo.py: frame 3 as the lesson draws it, or after keys.
NEHE_TEXTURED = [
    ("NeHe/lesson6.py", "", 3),               # a textured cube
    ("NeHe/lesson6-multi.py", "", 3),         # two units (ARB multitexture)
    ("NeHe/lesson16.py", "", 3),              # with linear fog
    ("NeHe/lesson18.py", "", 3),              # quadrics, GL_NEAREST
    ("NeHe/lesson18.py", "t,t,l", 4),         # gluBuild2DMipmaps, lit
    ("NeHe/lesson18.py", "o,o,t,t,l", 6),     # a lit mipmapped disk
    ("NeHe/lesson19.py", "", 3),              # blended textured particles (random, seeded)
    ("NeHe/lesson23.py", "", 3),              # sphere mapping (glTexGen)
    ("NeHe/lesson26.py", "", 3),              # a stencilled reflection
    ("NeHe/lesson45.py", "", 3),              # a textured height map from vertex arrays
]


@pytest.mark.parametrize("lesson,keys,frames", NEHE_TEXTURED,
                         ids=[f"{n[5:-3]}-{k or 'nokeys'}-{f}" for n, k, f in NEHE_TEXTURED])
def test_textured_nehe_lesson_matches_mesa_and_freeglut(lesson, keys, frames, xdisplay, tmp_path,
                                                        monkeypatch):
    try:
        import OpenGL_Demo  # noqa: F401
    except ImportError:
        pytest.fail("the PyOpenGL-Demo package is not installed: pip install -e '.[test]'")
    monkeypatch.setenv("PYOPENGL_DEMO_PROGRAM", lesson)
    _matches_mesa(program("pyopengl_demo.py"), lesson, keys, frames, xdisplay, tmp_path)
