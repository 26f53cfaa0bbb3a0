"""Hostile input never crashes and never writes outside the viewport and scissor box."""
import numpy as np
import pytest

import softgl
from softgl.gl import *

MODES = [GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
         GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON]
NASTY = [np.nan, np.inf, -np.inf, 1e30, -1e30, 1e-310, 0.0, -0.0, 1e-30, 5e5]


def canaried_context():
    ctx = softgl.Context(24, 20)
    glClearColor(0.2, 0.4, 0.6, 0.8)
    glClearStencil(0x5A)
    glClearDepth(0.75)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glViewport(4, 3, 14, 12)
    glEnable(GL_SCISSOR_TEST)
    glScissor(2, 5, 20, 8)                       # clip rect: x 4..18, y 5..13
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glPointSize(40)
    glLineWidth(30)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -1, 1, 0.1, 10)
    inside = np.zeros((20, 24), bool)
    inside[5:13, 4:18] = True
    return ctx, inside


def check_canary(ctx, inside):
    fb = ctx.framebuffer
    assert fb.color.shape == (20, 24, 4) and fb.color.dtype == np.uint8
    assert fb.depth.dtype == np.uint32 and fb.stencil.dtype == np.uint8
    out = ~inside
    assert (fb.color[out] == [51, 102, 153, 204]).all()
    assert (fb.stencil[out] == 0x5A).all()
    assert (fb.depth[out] == round(0.75 * (2 ** 24 - 1))).all()


@pytest.mark.parametrize("seed", range(60))
def test_hostile_vertices_stay_inside(seed):
    rng = np.random.default_rng(seed)
    ctx, inside = canaried_context()
    for _ in range(4):
        mode = MODES[rng.integers(len(MODES))]
        n = int(rng.integers(0, 12))
        v = rng.normal(0, 3, (n, 4))
        v[:, 3] = rng.choice([1.0, -1.0, 0.0, 1e-8, 2.0], n)
        mask = rng.random((n, 4)) < 0.25
        v[mask] = rng.choice(NASTY, mask.sum())
        glShadeModel(GL_FLAT if rng.random() < 0.5 else GL_SMOOTH)
        glBegin(mode)
        for p in v:
            glColor4f(*rng.random(4))
            glVertex4f(*p)
        glEnd()
    check_canary(ctx, inside)
    assert glGetError() == GL_NO_ERROR


def test_huge_and_degenerate_triangles():
    ctx, inside = canaried_context()
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glBegin(GL_TRIANGLES)
    for tri in ([(-1e7, -1e7), (1e7, -1e7), (0, 1e7)],        # huge: covers the whole clip rect
                [(0, 0), (0, 0), (0, 0)],                    # a point
                [(-1, -1), (0, 0), (1, 1)],                  # a line (zero area)
                [(-1, 0), (1, 0.0000001), (1, 0)]):          # a needle
        for x, y in tri:
            glVertex2f(x, y)
    glEnd()
    check_canary(ctx, inside)
    assert (ctx.framebuffer.stencil[inside] > 0x5A).all()


def test_singular_and_nan_matrices():
    ctx, inside = canaried_context()
    glMatrixMode(GL_MODELVIEW)
    for m in (np.zeros(16), np.full(16, np.nan), np.full(16, np.inf)):
        glLoadMatrixf(m)
        glBegin(GL_TRIANGLES)
        glVertex3f(0, 0, -1); glVertex3f(1, 0, -1); glVertex3f(0, 1, -1)
        glEnd()
    check_canary(ctx, inside)


def test_zero_viewport_draws_nothing():
    ctx = softgl.Context(4, 4)
    glViewport(0, 0, 0, 0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1)
    glEnd()
    assert not ctx.framebuffer.color.any()


def test_indices_past_the_arrays_are_a_clear_error():
    softgl.Context(4, 4)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, np.zeros((3, 3), np.float32))
    with pytest.raises(ValueError, match="vertex array"):
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, np.array([0, 1, 7], np.uint32))
    with pytest.raises(ValueError, match="vertex array"):
        glDrawArrays(GL_TRIANGLES, 1, 3)
    with pytest.raises(ValueError, match="count"):
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, np.array([0, 1, 2], np.uint16))
    glEnableClientState(GL_COLOR_ARRAY)
    glColorPointer(4, GL_FLOAT, 0, np.zeros((2, 4), np.float32))
    with pytest.raises(ValueError, match="colour array"):
        glDrawArrays(GL_TRIANGLES, 0, 3)


def test_large_draws_are_chunked_without_changing_the_image(monkeypatch):
    """A draw longer than the chunk size gives the same pixels as one drawn in one piece."""
    from softgl.api import geometry
    rng = np.random.default_rng(5)
    pos = rng.uniform(-1, 1, (3000, 3)).astype(np.float32)
    col = rng.random((3000, 4)).astype(np.float32)
    idx = rng.integers(0, 3000, 3 * 5000).astype(np.uint32)

    def render():
        ctx = softgl.Context(64, 48)
        glEnable(GL_DEPTH_TEST)
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, pos)
        glColorPointer(4, GL_FLOAT, 0, col)
        glDrawElements(GL_TRIANGLES, len(idx), GL_UNSIGNED_INT, idx)
        glDrawArrays(GL_POINTS, 0, 3000)
        return ctx.image()
    whole = render()
    monkeypatch.setattr(geometry, "CHUNK", 999)        # 15 chunks of 333 triangles
    assert len(geometry._chunks(GL_TRIANGLES, len(idx))) == 16
    np.testing.assert_array_equal(render(), whole)


def test_a_short_array_draws_nothing_at_all():
    ctx = softgl.Context(8, 8)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, np.array([[-1, -1], [1, -1], [0, 1]] * 10, np.float32))
    idx = np.array([0, 1, 2] * 10 + [0, 1, 99], np.uint32)
    with pytest.raises(ValueError, match="index 99"):
        glDrawElements(GL_TRIANGLES, len(idx), GL_UNSIGNED_INT, idx)
    assert not ctx.framebuffer.color.any()


CTRL_C = r"""
import os, signal, threading
import numpy as np
import softgl
from softgl.gl import *
ctx = softgl.Context(64, 48)
g = 400
u, v = np.meshgrid(np.linspace(-1, 1, g, dtype=np.float32), np.linspace(-1, 1, g, dtype=np.float32))
pos = np.stack([u, v, np.zeros_like(u)], -1).reshape(-1, 3)
idx = np.random.default_rng(0).integers(0, g * g - g - 1, 9_000_000, dtype=np.uint32)
idx = np.stack([idx, idx + 1, idx + g], 1).reshape(-1)
glEnableClientState(GL_VERTEX_ARRAY)
glVertexPointer(3, GL_FLOAT, 0, pos)
glDrawElements(GL_TRIANGLES, 3000, GL_UNSIGNED_INT, idx[:3000])       # compile first
threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    glDrawElements(GL_TRIANGLES, len(idx), GL_UNSIGNED_INT, idx)
    print("not interrupted")
except KeyboardInterrupt:
    print("interrupted")
glDisableClientState(GL_VERTEX_ARRAY)
glClearColor(0, 0, 1, 1)
glClear(GL_COLOR_BUFFER_BIT)
glBegin(GL_TRIANGLES); glColor3f(1, 0, 0)
glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3)
glEnd()
assert glGetError() == GL_NO_ERROR
assert (ctx.image()[..., :3] == [255, 0, 0]).all(), "context unusable after Ctrl-C"
print("usable")
"""


def test_ctrl_c_during_a_long_draw_leaves_the_context_usable():
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-c", CTRL_C], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["interrupted", "usable"], r.stdout
