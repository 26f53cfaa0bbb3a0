"""Buffer objects: storage, bindings, offsets into them, errors and queries (exact values);
the VBO-drawn scene vbo_mesh (tests/scenes/round2.py) is compared with Mesa by test_scenes."""
import ctypes

import numpy as np
import pytest

import softgl
from softgl import gl


def test_store_sub_data_map_and_queries(ctx):
    a, b = gl.glGenBuffers(2)
    assert (int(a), int(b)) == (1, 2) and gl.glIsBuffer(a) == gl.GL_FALSE   # not bound yet
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
    assert gl.glIsBuffer(a) == gl.GL_TRUE
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == a
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.arange(4, dtype=np.float32), gl.GL_STREAM_DRAW)
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE) == 16
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_USAGE) == gl.GL_STREAM_DRAW
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 4, np.array([9.5], np.float32))
    got = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16)
    assert got.view(np.float32).tolist() == [0.0, 9.5, 2.0, 3.0]
    ptr = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    (ctypes.c_float * 4).from_address(ptr)[3] = -1.0
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED) == 1
    assert gl.glUnmapBufferARB(gl.GL_ARRAY_BUFFER) == gl.GL_TRUE
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 12, 4).view(np.float32)[0] == -1.0
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, ctypes.c_void_p(8))
    assert gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING) == a
    gl.glDeleteBuffers(1, [a])
    assert gl.glIsBuffer(a) == gl.GL_FALSE
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == 0
    assert gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING) == 0


def test_errors(ctx):
    softgl.ERROR_CHECKING = False
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, None, gl.GL_STATIC_DRAW)      # nothing bound
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glBindBuffer(gl.GL_TEXTURE_2D, 1)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 5)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, None, gl.GL_ZERO)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 6, 4, b"abcd")                   # past the end
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    softgl.ERROR_CHECKING = True
    with pytest.raises(TypeError, match="needs a buffer object bound to GL_ARRAY_BUFFER"):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
    with pytest.raises(TypeError, match="GL_ELEMENT_ARRAY_BUFFER"):
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, ctypes.c_void_p(0))


def test_array_sees_later_buffer_data(ctx):
    """The array reads the buffer when drawn: glBufferData after glVertexPointer is used."""
    softgl.Context(4, 4)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, None)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.array([-1, -1, 1, -1, 1, 1, -1, 1], np.float32),
                    gl.GL_STATIC_DRAW)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 2)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 0, 2, 3], np.uint8),
                    gl.GL_STATIC_DRAW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, None)
    pixels = np.frombuffer(gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                           np.uint8).reshape(4, 4, 4)
    assert (pixels == 255).all()
