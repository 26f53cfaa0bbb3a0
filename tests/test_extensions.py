"""The extension modules softgl run serves (OpenGL.GL.ARB.*, OpenGL.GL.EXT.*): their names, a
program drawing through them, the fog coordinate source, shader modules as an ImportError."""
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


def test_fog_coordinate_source(ctx):
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FRAGMENT_DEPTH)      # the default: accepted
    gl.glFogCoordf(0.25)
    with pytest.raises(NotImplementedError, match="fragment depth only"):
        gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FOG_COORDINATE)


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


def test_shader_module_is_an_import_error(tmp_path):
    prog = tmp_path / "shader.py"
    prog.write_text("from OpenGL.GL.ARB.shader_objects import *\n")
    r = _run(str(prog), tmp_path)
    assert r.returncode == 1
    assert "softgl is the fixed-function pipeline" in r.stderr
