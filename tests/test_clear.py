"""glClear: exact bytes for the whole window, a scissor box, colour masks and a stencil
writemask (the fast fills must give what the channel-by-channel rules say)."""
import numpy as np

import softgl
from softgl import gl


def test_clear_colour_depth_stencil_exactly_inside_the_scissor_box():
    ctx = softgl.Context(7, 5)
    gl.glClearColor(0.1, 0.2, 0.3, 0.4)
    gl.glClearDepth(0.25)
    gl.glClearStencil(0x1F3)                       # masked to 8 bits: 0xF3
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    fb = ctx.framebuffer
    assert (fb.color == [26, 51, 76, 102]).all()
    assert (fb.depth == np.uint32(0.25 * (2 ** 24 - 1) + 0.5)).all() and (fb.stencil == 0xF3).all()
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(2, 1, 3, 2)
    gl.glClearColor(1, 0, 0.5, 1)
    gl.glClearStencil(7)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    inside = np.zeros((5, 7), bool)
    inside[1:3, 2:5] = True
    assert (fb.color[inside] == [255, 0, 128, 255]).all()
    assert (fb.color[~inside] == [26, 51, 76, 102]).all()
    assert (fb.stencil[inside] == 7).all() and (fb.stencil[~inside] == 0xF3).all()


def test_colour_mask_and_stencil_writemask_keep_the_masked_bits():
    ctx = softgl.Context(4, 3)
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearStencil(0xAA)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glColorMask(True, False, True, False)
    gl.glStencilMask(0x0F)
    gl.glClearColor(1, 1, 1, 1)
    gl.glClearStencil(0x55)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    fb = ctx.framebuffer
    assert (fb.color == [255, 102, 255, 204]).all()
    assert (fb.stencil == 0xA5).all()
