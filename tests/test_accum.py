"""The accumulation buffer and the buffers a context is made with: exact values on tiny
buffers, GL's errors, and whole sequences of glAccum byte for byte against OSMesa (a context
with a 16-bit accumulation buffer, as Mesa makes it)."""
import numpy as np
import pytest

import softgl
from softgl import gl
from softgl.gl import *

W, H = 48, 32


def _fill(rgba):
    glClearColor(*rgba)
    glClear(GL_COLOR_BUFFER_BIT)


def _pixel(ctx, x=0, y=0):
    return ctx.framebuffer.color[y, x].tolist()


# --- the buffers a context has ------------------------------------------------------------

def test_default_context_has_depth_stencil_alpha_and_no_accum():
    softgl.Context(4, 4)
    assert glGetIntegerv(GL_DEPTH_BITS) == 24 and glGetIntegerv(GL_STENCIL_BITS) == 8
    assert glGetIntegerv(GL_ALPHA_BITS) == 8 and glGetIntegerv(GL_ACCUM_RED_BITS) == 0


def test_chosen_buffers_are_reported_and_kept_over_a_resize():
    ctx = softgl.Context(4, 4, depth=0, stencil=0, accum=16, alpha=False)
    fb = ctx.framebuffer
    assert (fb.depth_bits, fb.stencil_bits, fb.accum_bits, fb.alpha_bits) == (0, 0, 16, 0)
    assert [int(glGetIntegerv(p)) for p in (GL_DEPTH_BITS, GL_STENCIL_BITS, GL_ALPHA_BITS,
                                            GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS,
                                            GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS)] == \
        [0, 0, 0, 16, 16, 16, 16]
    ctx.resize(6, 5)
    fb = ctx.framebuffer
    assert fb.accum.shape == (5, 6, 4) and fb.accum.dtype == np.int16
    assert (fb.depth_bits, fb.alpha_bits) == (0, 0)


@pytest.mark.parametrize("kwargs, error, message", [
    ({"depth": 16}, ValueError, "depth must be 0 or 24"),
    ({"stencil": 1}, ValueError, "stencil must be 0 or 8"),
    ({"accum": 8}, ValueError, "accum must be 0 or 16"),
    ({"depth": True}, TypeError, "number of bits"),
    ({"accum": 16.0}, TypeError, "number of bits"),
    ({"alpha": 8}, TypeError, "True or False"),
])
def test_bad_buffer_choices_are_clear_errors(kwargs, error, message):
    with pytest.raises(error, match=message):
        softgl.Context(4, 4, **kwargs)


def test_buffer_choices_are_keyword_only():
    with pytest.raises(TypeError):
        softgl.Context(4, 4, 24)


def test_without_alpha_buffer_alpha_reads_one_and_clear_leaves_it():
    ctx = softgl.Context(2, 2, alpha=False)
    assert _pixel(ctx) == [0, 0, 0, 255]
    _fill((0.2, 0.4, 0.6, 0.0))
    assert _pixel(ctx) == [51, 102, 153, 255]


def test_clear_leaves_buffers_a_context_does_not_have():
    ctx = softgl.Context(2, 2, depth=0, stencil=0)
    glClearDepth(0.0)
    glClearStencil(3)
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)   # no error
    assert glGetError() == GL_NO_ERROR
    assert (ctx.framebuffer.stencil == 0).all()


# --- glAccum, exact values -------------------------------------------------------------

@pytest.fixture
def acc_ctx():
    softgl.ERROR_CHECKING = True
    c = softgl.Context(3, 2, accum=16)
    yield c
    c.make_current()
    assert glGetError() == GL_NO_ERROR


def test_load_accum_return_by_mesas_rules(acc_ctx):
    _fill((1.0, 0.5, 0.25, 1.0))                   # stored as 255, 128, 64, 255
    glAccum(GL_LOAD, 0.5)
    # short(c / 255 * (0.5 * 32767)) in float32, truncated: 255 -> 16383, 128 -> 8223
    assert acc_ctx.framebuffer.accum[0, 0].tolist() == [16383, 8223, 4111, 16383]
    glAccum(GL_ACCUM, 0.5)
    assert acc_ctx.framebuffer.accum[0, 0].tolist() == [32766, 16446, 8222, 32766]
    glAccum(GL_RETURN, 1.0)
    assert _pixel(acc_ctx) == [255, 128, 64, 255]
    glAccum(GL_RETURN, 0.5)                        # 32766 / 32767 * 0.5 * 255 = 127.496
    assert _pixel(acc_ctx) == [127, 64, 32, 127]


def test_add_and_mult_truncate_and_wrap_at_16_bits(acc_ctx):
    fb = acc_ctx.framebuffer
    glAccum(GL_ADD, 0.75)                          # short(0.75 * 32767) = 24575
    assert fb.accum[1, 2].tolist() == [24575] * 4
    glAccum(GL_ADD, 0.75)                          # 49150 wraps to -16386, as in Mesa
    assert fb.accum[1, 2].tolist() == [-16386] * 4
    glAccum(GL_MULT, -0.5)                         # short(8193.0) = 8193
    assert fb.accum[0, 0].tolist() == [8193] * 4
    glAccum(GL_MULT, 0.3)                          # short(2457.9) = 2457, toward zero
    assert fb.accum[0, 0].tolist() == [2457] * 4


def test_return_clamps_and_honours_the_colour_mask(acc_ctx):
    _fill((0.2, 0.2, 0.2, 0.2))
    glClearAccum(-0.5, 0.5, 1.0, 0.25)
    glClear(GL_ACCUM_BUFFER_BIT)
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE)
    glAccum(GL_RETURN, 2.0)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    # -0.5 clamps to 0; 16383 * 2 / 32767 * 255 = 254.98; blue masked; 8191 * 2 / 32767
    assert _pixel(acc_ctx) == [0, 255, 51, 127]


def test_clear_accum_value_is_clamped_stored_as_mesa_does_and_queried(acc_ctx):
    glClearAccum(2.0, -3.0, 0.5, 0.0)
    assert glGetFloatv(GL_ACCUM_CLEAR_VALUE).tolist() == [1.0, -1.0, 0.5, 0.0]
    glClear(GL_ACCUM_BUFFER_BIT)
    # FLOAT_TO_SHORT: ((int)(65535 v) - 1) / 2, truncating: 1 -> 32767, -1 -> -32768, .5 -> 16383
    assert acc_ctx.framebuffer.accum[0, 0].tolist() == [32767, -32768, 16383, 0]


def test_scissor_limits_clear_and_every_accum_operation(acc_ctx):
    fb = acc_ctx.framebuffer
    _fill((1, 1, 1, 1))
    glEnable(GL_SCISSOR_TEST)
    glScissor(1, 0, 1, 1)
    glAccum(GL_LOAD, 1.0)
    glAccum(GL_ADD, -0.5)
    glClearColor(0, 0, 0, 0)
    glDisable(GL_SCISSOR_TEST)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glAccum(GL_RETURN, 1.0)
    glDisable(GL_SCISSOR_TEST)
    assert fb.accum[:, :, 0].tolist() == [[0, 16384, 0], [0, 0, 0]]
    assert fb.color[:, :, 0].tolist() == [[0, 128, 0], [0, 0, 0]]


def test_accum_reads_alpha_one_without_an_alpha_buffer():
    ctx = softgl.Context(2, 1, accum=16, alpha=False)
    _fill((0, 0, 0, 0))
    glAccum(GL_LOAD, 1.0)
    assert ctx.framebuffer.accum[0, 0, 3] == 32767
    glClearAccum(0, 0, 0, 0)
    glClear(GL_ACCUM_BUFFER_BIT)
    glAccum(GL_RETURN, 1.0)                        # no alpha buffer to write
    assert _pixel(ctx) == [0, 0, 0, 255]


def test_accum_clear_value_is_pushed_and_popped(acc_ctx):
    glClearAccum(0.1, 0.2, 0.3, 0.4)
    glPushAttrib(GL_ACCUM_BUFFER_BIT)
    glClearAccum(1, 1, 1, 1)
    glPopAttrib()
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), [0.1, 0.2, 0.3, 0.4])


def test_accum_in_a_display_list(acc_ctx):
    _fill((1, 1, 1, 1))
    n = glGenLists(1)
    glNewList(n, GL_COMPILE)
    glAccum(GL_LOAD, 0.25)
    glEndList()
    assert (acc_ctx.framebuffer.accum == 0).all()       # compiled, not run
    glCallList(n)
    assert acc_ctx.framebuffer.accum[0, 0, 0] == 8191


def test_without_accum_buffer_glaccum_is_invalid_operation():
    softgl.ERROR_CHECKING = False
    try:
        softgl.Context(2, 2)
        glAccum(GL_ACCUM, 0.5)
        assert glGetError() == GL_INVALID_OPERATION
        glClearAccum(0.5, 0.5, 0.5, 0.5)          # state only: fine without the buffer
        assert glGetError() == GL_NO_ERROR
    finally:
        softgl.ERROR_CHECKING = True


def test_bad_accum_op_is_invalid_enum_and_changes_nothing(acc_ctx):
    softgl.ERROR_CHECKING = False
    try:
        glAccum(GL_ADD, 0.5)
        before = acc_ctx.framebuffer.accum.copy()
        glAccum(GL_COLOR, 0.5)
        assert glGetError() == GL_INVALID_ENUM
        glBegin(GL_POINTS)
        glAccum(GL_ADD, 0.5)                       # between glBegin and glEnd
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
        assert (acc_ctx.framebuffer.accum == before).all()
    finally:
        softgl.ERROR_CHECKING = True


# --- against Mesa: the same sequences, byte for byte ------------------------------------------

def _osmesa_render(fn, w, h):
    GL, _, osmesa = __import__("tests.reference", fromlist=["mesa"]).mesa()
    from OpenGL import arrays
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 16, None)
    buf = arrays.GLubyteArray.zeros((h, w, 4))
    try:
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
        assert GL.glGetIntegerv(GL.GL_ACCUM_RED_BITS) == 16
        return fn(GL)
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def _random_sequence(seed):
    rng = np.random.default_rng(seed)
    images = rng.integers(0, 256, (2, H, W, 4), dtype=np.uint8)
    names = ["LOAD", "ACCUM", "ADD", "MULT", "RETURN", "DRAW", "SCISSOR", "MASK"]
    steps = []
    for _ in range(60):
        name = str(rng.choice(names))
        value = float(rng.choice([rng.uniform(-1.5, 1.5), 0.5, 1.0, 0.25, 1 / 3, 0.50001, 2.0,
                                  -0.7, 0.0]))
        steps.append((name, value, int(rng.integers(0, 2)), rng.integers(0, 2, 4).tolist(),
                      rng.integers(-4, 40, 4).tolist()))
    return images, steps


def _play(g, images, steps):
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
    g.glClearColor(0.1, 0.2, 0.3, 0.4)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glClearAccum(0.25, -0.5, 0.7, 0.1)
    g.glClear(g.GL_ACCUM_BUFFER_BIT)
    reads = []
    for name, value, which, mask, box in steps:
        if name == "DRAW":
            g.glWindowPos2i(0, 0)
            g.glDrawPixels(W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE, images[which].tobytes())
        elif name == "SCISSOR":
            if which:
                g.glEnable(g.GL_SCISSOR_TEST)
                g.glScissor(box[0], box[1], abs(box[2]), abs(box[3]))
            else:
                g.glDisable(g.GL_SCISSOR_TEST)
        elif name == "MASK":
            g.glColorMask(*mask)
        else:
            g.glAccum(getattr(g, "GL_" + name), value)
        if name == "RETURN":
            reads.append(g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE))
    g.glDisable(g.GL_SCISSOR_TEST)
    g.glColorMask(1, 1, 1, 1)
    g.glAccum(g.GL_RETURN, 1.0)
    reads.append(g.glReadPixels(0, 0, W, H, g.GL_RGBA, g.GL_UNSIGNED_BYTE))
    return [np.frombuffer(r, np.uint8).reshape(H, W, 4).copy() for r in reads]


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_random_accum_sequences_match_mesa_byte_for_byte(seed, mesa):
    images, steps = _random_sequence(seed)
    theirs = _osmesa_render(lambda GL: _play(GL, images, steps), W, H)
    softgl.Context(W, H, accum=16)
    ours = _play(gl, images, steps)
    assert len(ours) == len(theirs) >= 2
    assert any(len(np.unique(t.reshape(-1, 4), axis=0)) > 100 for t in theirs)   # not blank
    for i, (a, b) in enumerate(zip(theirs, ours)):
        bad = int((a != b).any(axis=-1).sum())
        assert bad == 0, f"read {i}: {bad} of {W * H} pixels differ from Mesa"


def test_srgb_buffer_converts_through_linear_as_mesas_glx_visuals():
    # Bytes read from Mesa 22 (llvmpipe, a freeglut GLX window with GLUT_ACCUM, whose colour
    # buffer is GL_SRGB-encoded): LOAD 0.5 of (255, 204, 77) returns (188, 149, 53); then
    # ADD 0.25 -> (225, 196, 146); MULT 0.5 -> (165, 143, 106)
    ctx = softgl.Context(2, 2, accum=16, alpha=False, srgb=True)
    _fill((1.0, 0.8, 0.3, 1.0))
    got = []
    for op, value in ((GL_LOAD, 0.5), (GL_ADD, 0.25), (GL_MULT, 0.5)):
        glAccum(op, value)
        glAccum(GL_RETURN, 1.0)
        got.append(_pixel(ctx)[:3])
    assert got == [[188, 149, 53], [225, 196, 146], [165, 143, 106]]
