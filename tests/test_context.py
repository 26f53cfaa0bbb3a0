"""Contexts: sizes, several at once, current per thread."""
import threading

import numpy as np
import pytest

import softgl
from softgl.gl import *


def fill(ctx, rgb):
    ctx.make_current()
    glClearColor(*rgb, 1)
    glClear(GL_COLOR_BUFFER_BIT)


def test_buffers_have_the_promised_formats():
    ctx = softgl.Context(7, 3)
    fb = ctx.framebuffer
    assert fb.color.shape == (3, 7, 4) and fb.color.dtype == np.uint8
    assert fb.depth.dtype == np.uint32 and fb.stencil.dtype == np.uint8
    assert glGetIntegerv(GL_DEPTH_BITS) == 24 and glGetIntegerv(GL_STENCIL_BITS) == 8
    assert list(glGetIntegerv(GL_VIEWPORT)) == [0, 0, 7, 3]
    assert list(glGetIntegerv(GL_MAX_VIEWPORT_DIMS)) == [16384, 16384]


@pytest.mark.parametrize("w, h", [(0, 5), (5, -1), (16385, 2)])
def test_bad_sizes_are_rejected_before_allocation(w, h):
    with pytest.raises(ValueError, match="16384"):
        softgl.Context(w, h)


def test_size_type_is_checked():
    with pytest.raises(TypeError):
        softgl.Context(5.5, 2)


def test_several_contexts_keep_their_own_state():
    a, b = softgl.Context(2, 2), softgl.Context(2, 2)
    fill(a, (1, 0, 0))
    fill(b, (0, 0, 1))
    assert a.image()[0, 0, :3].tolist() == [255, 0, 0]
    assert b.image()[0, 0, :3].tolist() == [0, 0, 255]
    a.make_current()
    glEnable(GL_DEPTH_TEST)
    b.make_current()
    assert not glIsEnabled(GL_DEPTH_TEST)


def test_current_context_is_per_thread():
    main = softgl.Context(2, 2)
    seen = {}

    def worker():
        ctx = softgl.Context(3, 3)
        fill(ctx, (0, 1, 0))
        seen["viewport"] = list(glGetIntegerv(GL_VIEWPORT))
    t = threading.Thread(target=worker)
    t.start()
    t.join()
    assert seen["viewport"] == [0, 0, 3, 3]
    assert softgl.current_context() is main
    assert list(glGetIntegerv(GL_VIEWPORT)) == [0, 0, 2, 2]


def test_a_context_shows_inline_as_its_png():
    import io

    from PIL import Image

    import softgl
    from softgl import gl
    ctx = softgl.Context(6, 4)
    gl.glClearColor(1, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    png = ctx._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    img = Image.open(io.BytesIO(png))
    assert img.size == (6, 4)
    assert (__import__("numpy").asarray(img) == ctx.image()).all()
