"""The extension modules softgl run serves (OpenGL.GL.ARB.*, OpenGL.GL.EXT.*): their names, a
program drawing through them, the fog coordinate (state, errors, exact values; the scenes of
tests/scenes/fog_coord.py compare whole frames with Mesa), shader modules as an ImportError."""
import os
import subprocess
import sys

import numpy as np
import pytest

import softgl
from softgl import gl
from softgl.api import extensions

HERE = os.path.dirname(__file__)


def test_module_names():
    names = extensions.names("ARB.vertex_buffer_object", gl)
    assert names["glBindBufferARB"] is gl.glBindBuffer
    assert names["GL_ARRAY_BUFFER_ARB"] == 0x8892
    assert names["glInitVertexBufferObjectARB"]() is True
    fog = extensions.names("EXT.fog_coord", gl)
    assert fog["GL_FOG_COORDINATE_SOURCE_EXT"] == 0x8450 and fog["GL_FRAGMENT_DEPTH_EXT"] == 0x8452
    assert "glFogCoordfEXT" in fog and "glInitFogCoordEXT" in fog


def test_fog_coordinate_state(ctx):
    """The fog coordinate's state as Mesa 22 keeps it (each value below read from OSMesa)."""
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_SRC) == gl.GL_FRAGMENT_DEPTH    # the default
    assert gl.glGetFloatv(gl.GL_CURRENT_FOG_COORD) == 0.0
    gl.glFogCoordf(3.0)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)                  # the current fog coordinate is in it
    gl.glFogCoordd(5.0)
    assert gl.glGetFloatv(gl.GL_CURRENT_FOG_COORD) == 5.0
    gl.glPopAttrib()
    assert gl.glGetFloatv(gl.GL_CURRENT_FOG_COORD) == 3.0
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glPushAttrib(gl.GL_FOG_BIT)                      # Mesa's glPopAttrib keeps the source
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FRAGMENT_DEPTH)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_SRC) == gl.GL_FRAGMENT_DEPTH
    # the raster distance: the fog coordinate itself (signed) when it is the source, else |z|
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogCoordfv([-3.5])
    gl.glRasterPos3f(0, 0, -0.5)
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_DISTANCE) == -3.5
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FRAGMENT_DEPTH)
    gl.glRasterPos3f(0, 0, -0.5)
    assert gl.glGetFloatv(gl.GL_CURRENT_RASTER_DISTANCE) == 0.5


def test_fog_coordinate_errors(ctx):
    with pytest.raises(softgl.GLError) as e:
        gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_MODE)
    assert e.value.err == gl.GL_INVALID_ENUM
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_SRC) == gl.GL_FRAGMENT_DEPTH   # unchanged
    with pytest.raises(softgl.GLError) as e:
        gl.glFogCoordPointer(gl.GL_INT, 0, np.zeros(4, np.int32))
    assert e.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(softgl.GLError) as e:
        gl.glFogCoordPointer(gl.GL_FLOAT, -4, np.zeros(4, np.float32))
    assert e.value.err == gl.GL_INVALID_VALUE
    gl.glFogCoordPointer(gl.GL_DOUBLE, 16, np.zeros(8))
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_ARRAY_TYPE) == gl.GL_DOUBLE
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_ARRAY_STRIDE) == 16
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    assert gl.glIsEnabled(gl.GL_FOG_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
    with pytest.raises(TypeError, match="fog coordinate must be a number"):
        gl.glFogCoordf("near")
    with pytest.raises(ValueError, match="needs a value"):
        gl.glFogCoordfv([])


def _fog_row(gl, glu, w, h):
    """One rectangle per fog coordinate (negative, zero, inside, beyond the end), linear fog
    from 0 to 4, then EXP; and one quad whose coordinates go from -2 to 2."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 8, 0, 3, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_FOG)
    gl.glFogfv(gl.GL_FOG_COLOR, (0, 0, 1, 1))
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 4.0)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.3)
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FOG_COORDINATE)
    gl.glColor3f(1, 0, 0)
    for row, mode in enumerate((gl.GL_LINEAR, gl.GL_EXP)):
        gl.glFogi(gl.GL_FOG_MODE, mode)
        for i, c in enumerate([-2, -1, 0, 1, 2, 3, 5, -6]):
            gl.glFogCoordf(c)
            gl.glRectf(i, row, i + 1, row + 1)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glBegin(gl.GL_QUADS)                 # |c| per vertex, then interpolated: 2 everywhere
    gl.glFogCoordf(-2)
    gl.glVertex2f(0, 2)
    gl.glFogCoordf(2)
    gl.glVertex2f(8, 2)
    gl.glVertex2f(8, 3)
    gl.glFogCoordf(-2)
    gl.glVertex2f(0, 3)
    gl.glEnd()


# Mesa 22.3 (OSMesa) renders _fog_row at 8x3 as (red, blue) per pixel, bottom row first:
_FOG_ROW_MESA = [[(128, 128), (191, 64), (255, 0), (191, 64), (128, 128), (64, 191), (0, 255),
                  (0, 255)],
                 [(140, 115), (189, 66), (255, 0), (189, 66), (140, 115), (104, 151), (57, 198),
                  (42, 213)],
                 [(128, 128)] * 8]


def test_fog_coordinate_values(ctx):
    """Exact: the fog factor of |c| (clamped) per fog coordinate c, and |c| taken per vertex
    before interpolation, as Mesa's fixed-function vertex program does."""
    from tests import reference
    img = reference.render_softgl(_fog_row, 8, 3)
    assert img[..., [0, 2]].tolist() == [[list(p) for p in row] for row in _FOG_ROW_MESA]
    assert (img[..., 1] == 0).all()
    ctx.make_current()


def test_fog_coordinate_values_on_mesa(mesa):
    from tests import reference
    img = reference.render_mesa(_fog_row, 8, 3)
    assert img[..., [0, 2]].tolist() == [[list(p) for p in row] for row in _FOG_ROW_MESA]


def _run(program, tmp_path, *args):
    return subprocess.run([sys.executable, "-m", "softgl", "run", *args,
                           os.path.join(HERE, "programs", program) if not os.path.isabs(program)
                           else program], capture_output=True, text=True, cwd=tmp_path,
                          env={**os.environ, "SOFTGL_QUIET": "1"})


def test_program_through_extension_modules(tmp_path):
    out = tmp_path / "ext.png"
    r = _run("extension_modules.py", tmp_path, "--output", str(out))
    assert r.returncode == 0, r.stderr
    from PIL import Image
    img = np.asarray(Image.open(out))
    assert img.shape == (64, 64, 3)
    assert img[48, 32].tolist() == [255, 255, 255]           # inside the triangle
    assert img[2, 2].tolist() == [0, 0, 0]                   # outside


@pytest.mark.parametrize("frames", [1, 3])
def test_fog_coordinate_program_matches_mesa_and_freeglut(frames, xdisplay, tmp_path):
    """tests/programs/fog_coord_glut.py (NeHe lesson 41's fog by EXT_fog_coord names, per vertex
    and from an array) on softgl run and on Mesa + freeglut."""
    from tests import reference
    from tests.glut_programs import load, program, run_mesa, run_softgl
    ours, theirs = str(tmp_path / "softgl.png"), str(tmp_path / "mesa.png")
    r = run_softgl(program("fog_coord_glut.py"), ours, frames=frames)
    assert r.returncode == 0, r.stderr
    m = run_mesa(program("fog_coord_glut.py"), theirs, xdisplay, frames=frames)
    assert m.returncode == 0, m.stderr
    a, b = load(ours), load(theirs)
    assert a.shape == b.shape and (b.reshape(-1, 3).std(axis=0) > 0).any()
    ok, frac, mean = reference.compare(b, a)
    assert ok, f"{frac:.3%} of pixels off by > 2/255, mean {mean:.3f}/255"


def test_shader_module_is_an_import_error(tmp_path):
    prog = tmp_path / "shader.py"
    prog.write_text("from OpenGL.GL.ARB.shader_objects import *\n")
    r = _run(str(prog), tmp_path)
    assert r.returncode == 1
    assert "softgl is the fixed-function pipeline" in r.stderr


def _lit_quad(phong, fog_coord):
    def scene(gl, glu, w, h):
        gl.glClearColor(0, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        if phong:
            gl.glShadeModel(gl.GL_PHONG_WIN)
        if fog_coord is not None:
            gl.glEnable(gl.GL_FOG)
            gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
            gl.glFogfv(gl.GL_FOG_COLOR, (0, 1, 0, 1))
            gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
        gl.glBegin(gl.GL_QUADS)
        for k, (x, y) in enumerate(((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8))):
            if fog_coord is not None:
                gl.glFogCoordf(fog_coord[k])
            gl.glNormal3f(x, y, 1)
            gl.glVertex2f(x, y)
        gl.glEnd()
    return scene


def test_fog_coordinate_with_per_fragment_lighting(ctx):
    """GL_PHONG_WIN carries the fog coordinates as a varying of their own (not the eye z):
    coordinate 0 leaves the lit colours as they are, 1 (the end) is all fog colour, and 0 to 1
    across the quad blends as per-vertex lighting does."""
    from tests import reference
    plain = reference.render_softgl(_lit_quad(True, None), 16, 16)
    assert plain[8, 8, 0] > 0
    assert (reference.render_softgl(_lit_quad(True, (0, 0, 0, 0)), 16, 16) == plain).all()
    fogged = reference.render_softgl(_lit_quad(True, (1, 1, 1, 1)), 16, 16)
    covered = plain[..., 0] > 0
    assert (fogged[covered][:, :3] == (0, 255, 0)).all()
    ramp = reference.render_softgl(_lit_quad(True, (0, 1, 1, 0)), 16, 16)
    assert ramp[8, 3, 1] < ramp[8, 8, 1] < ramp[8, 12, 1]      # more fog to the right
    ctx.make_current()


def test_fog_coordinate_array_in_client_attrib(ctx):
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, np.zeros(4, np.float32))
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glFogCoordPointer(gl.GL_DOUBLE, 8, np.zeros(4))
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glPopClientAttrib()
    assert not gl.glIsEnabled(gl.GL_FOG_COORD_ARRAY)
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_ARRAY_TYPE) == gl.GL_FLOAT
    assert gl.glGetIntegerv(gl.GL_FOG_COORD_ARRAY_STRIDE) == 0
