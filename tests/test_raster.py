"""Coverage, tie rules, points, lines, interpolation and the fragment operations on tiny grids,
against exact expected arrays."""
import numpy as np
import pytest

import softgl
from softgl.gl import *
from softgl.glu import *


def pixel_ortho(w, h):
    ctx = softgl.Context(w, h)
    glMatrixMode(GL_PROJECTION)
    gluOrtho2D(0, w, 0, h)
    glMatrixMode(GL_MODELVIEW)
    return ctx


def red(ctx):
    """The red channel, top row first, as 0/1 ints (255 -> 1)."""
    return (ctx.image()[..., 0] // 255).astype(int)


def count(ctx):
    """How many times each pixel was drawn, with additive blending of 1/8 red (top row first)."""
    return (ctx.image()[..., 0].astype(int) + 16) // 32


def test_triangle_covers_pixel_centres_inside():
    ctx = pixel_ortho(5, 4)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glVertex2f(0, 0); glVertex2f(5, 0); glVertex2f(0, 4)
    glEnd()
    # centres (x + .5, y + .5) with x/5 + y/4 < 1; the hypotenuse passes through no centre
    expected = [[1, 0, 0, 0, 0],
                [1, 1, 0, 0, 0],
                [1, 1, 1, 0, 0],
                [1, 1, 1, 1, 0]]
    np.testing.assert_array_equal(red(ctx), expected)


def test_shared_edges_draw_each_pixel_exactly_once():
    """Two triangles sharing a diagonal through pixel centres, and a fan around a centre:
    with additive blending every covered pixel must be hit exactly once."""
    ctx = pixel_ortho(6, 6)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor3f(1 / 8, 0, 0)
    glBegin(GL_QUADS)
    glVertex2f(0.5, 0.5); glVertex2f(5.5, 0.5); glVertex2f(5.5, 5.5); glVertex2f(0.5, 5.5)
    glEnd()
    c = count(ctx)
    assert c.max() == 1
    # pixel centres on the quad's own edges: left and bottom edges are owned (llvmpipe's rule)
    expected = np.zeros((6, 6), int)
    expected[1:6, 0:5] = 1             # rows y = 0..4 (image rows 5..1), columns x = 0..4
    np.testing.assert_array_equal(c, expected)


def test_fan_around_a_pixel_centre_hits_it_once():
    ctx = pixel_ortho(5, 5)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor3f(1 / 8, 0, 0)
    glBegin(GL_TRIANGLE_FAN)
    glVertex2f(2.5, 2.5)
    for x, y in ((4.5, 2.5), (2.5, 4.5), (0.5, 2.5), (2.5, 0.5), (4.5, 2.5)):
        glVertex2f(x, y)
    glEnd()
    c = count(ctx)
    assert c.max() == 1 and c[2, 2] == 1


@pytest.mark.parametrize("size, x, expected_cols", [
    (1, 5.0, [5]), (1, 5.75, [5]), (2, 5.25, [4, 5]), (2, 5.5, [5, 6]), (3, 5.9, [4, 5, 6]),
    (4, 5.5, [4, 5, 6, 7]), (1.5, 5.0, [5]), (1.6, 5.0, [4, 5]),
])
def test_point_squares_snap_as_the_spec_says(size, x, expected_cols):
    ctx = pixel_ortho(12, 12)
    glPointSize(size)
    glBegin(GL_POINTS)
    glColor3f(1, 0, 0)
    glVertex2f(x, 6.25)
    glEnd()
    img = red(ctx)[::-1]                              # bottom row first
    ys, xs = np.nonzero(img)
    assert sorted(set(xs.tolist())) == expected_cols
    assert sorted(set(ys.tolist())) == [int(np.floor(6.25 - (len(expected_cols) - 1) / 2)) + i
                                        for i in range(len(expected_cols))]


def test_horizontal_line_skips_its_last_pixel():
    ctx = pixel_ortho(8, 3)
    glBegin(GL_LINES)
    glColor3f(1, 0, 0)
    glVertex2f(1.5, 1.5); glVertex2f(6.5, 1.5)      # centre to centre: 1..5 drawn, 6 not
    glEnd()
    np.testing.assert_array_equal(red(ctx), [[0] * 8, [0, 1, 1, 1, 1, 1, 0, 0], [0] * 8])


def test_line_strip_joins_without_double_hits():
    ctx = pixel_ortho(8, 8)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor3f(1 / 8, 0, 0)
    glBegin(GL_LINE_STRIP)
    glVertex2f(0.5, 0.5); glVertex2f(6.5, 0.5); glVertex2f(6.5, 6.5)
    glEnd()
    c = count(ctx)[::-1]
    assert c.max() == 1
    assert c[0, :6].tolist() == [1] * 6 and c[0:6, 6].tolist() == [1] * 6


def test_flat_shading_uses_the_provoking_vertex():
    ctx = pixel_ortho(4, 4)
    glShadeModel(GL_FLAT)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(0, 0)
    glColor3f(0, 1, 0); glVertex2f(4, 0)
    glColor3f(0, 0, 1); glVertex2f(0, 4)              # provoking: the last
    glEnd()
    glBegin(GL_POLYGON)
    glColor3f(1, 1, 0); glVertex2f(4, 4)              # provoking: the first
    glColor3f(0, 1, 1); glVertex2f(4, 1)
    glColor3f(1, 0, 1); glVertex2f(1, 4)
    glEnd()
    img = ctx.image()
    assert tuple(img[3, 0, :3]) == (0, 0, 255)        # bottom-left pixel: the triangle
    assert tuple(img[0, 3, :3]) == (255, 255, 0)      # top-right pixel: the polygon


def test_smooth_colour_is_perspective_correct():
    """A quad receding in depth: halfway across the screen is not halfway in colour."""
    ctx = softgl.Context(64, 8)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -0.125, 0.125, 1, 10)
    glBegin(GL_QUADS)
    glColor3f(0, 0, 0); glVertex3f(-1, -0.125, -1); glColor3f(1, 0, 0); glVertex3f(9, -1.25, -10)
    glColor3f(1, 0, 0); glVertex3f(9, 1.25, -10); glColor3f(0, 0, 0); glVertex3f(-1, 0.125, -1)
    glEnd()
    row = ctx.image()[4, :, 0].astype(float) / 255
    # window x = 32 + 32 * x/(-z); colour t along the quad: x = -1 + 10 t, z = -1 - 9 t
    xs = np.arange(64) + 0.5
    ndc = xs / 32 - 1
    t = (ndc + 1) / (10 - 9 * ndc)                   # solve ndc = (-1 + 10t) / (1 + 9t)
    inside = t < 1                                   # the far edge is at ndc 0.9
    assert inside.sum() == 61
    np.testing.assert_allclose(row[inside], t[inside], atol=1.5 / 255)
    assert (row[~inside] == 0).all()


def test_depth_test_and_mask():
    ctx = pixel_ortho(4, 1)
    glEnable(GL_DEPTH_TEST)
    glClear(GL_DEPTH_BUFFER_BIT)

    def bar(x0, x1, z, c):
        glColor3f(*c)
        glBegin(GL_QUADS)
        glVertex3f(x0, 0, z); glVertex3f(x1, 0, z); glVertex3f(x1, 1, z); glVertex3f(x0, 1, z)
        glEnd()
    bar(0, 4, 0.5, (1, 0, 0))                         # ortho z: window depth = (1 - z)/2... nearer
    bar(0, 2, 0.8, (0, 1, 0))                         # nearer: wins
    bar(2, 4, 0.2, (0, 0, 1))                         # farther: loses
    glDepthMask(GL_FALSE)
    bar(1, 2, 0.9, (1, 1, 1))                         # nearest but writes no depth
    glDepthMask(GL_TRUE)
    bar(1, 2, 0.85, (0, 0, 1))                        # still nearer than 0.8: wins
    np.testing.assert_array_equal(ctx.image()[0, :, :3],
                                  [[0, 255, 0], [0, 0, 255], [255, 0, 0], [255, 0, 0]])
    d = glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT).reshape(-1)
    np.testing.assert_allclose(d, [0.1, 0.075, 0.25, 0.25], atol=1e-6)


def test_stencil_and_blend_arithmetic():
    ctx = pixel_ortho(2, 1)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 3, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glBegin(GL_QUADS)
    glVertex2f(0, 0); glVertex2f(1, 0); glVertex2f(1, 1); glVertex2f(0, 1)
    glEnd()
    glStencilFunc(GL_EQUAL, 3, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(1, 0, 0, 0.25)
    glBegin(GL_QUADS)
    glVertex2f(0, 0); glVertex2f(2, 0); glVertex2f(2, 1); glVertex2f(0, 1)
    glEnd()
    s = np.frombuffer(glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), np.uint8)
    assert s.tolist() == [4, 0]
    px = ctx.image()[0]
    # 0.25 * red + 0.75 * the white drawn by the first pass
    assert px[0, :3].tolist() == [255, 191, 191]
    assert px[1, :3].tolist() == [0, 0, 0]             # stencil 0 != 3: untouched


def test_scissor_and_viewport_bound_every_write():
    ctx = softgl.Context(10, 10)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glViewport(2, 2, 6, 6)
    glEnable(GL_SCISSOR_TEST)
    glScissor(3, 1, 10, 4)
    glPointSize(20)
    glLineWidth(9)
    glColor3f(1, 1, 1)
    for mode in (GL_TRIANGLES, GL_POINTS, GL_LINES):
        glBegin(mode)
        glVertex2f(-50, -50); glVertex2f(50, -40); glVertex2f(0, 60)
        glEnd()
    written = ctx.image()[::-1, :, 0] > 0              # bottom row first
    expected = np.zeros((10, 10), bool)
    expected[2:5, 3:8] = True                          # viewport [2, 8) ∩ scissor [3, 13) x [1, 5)
    np.testing.assert_array_equal(written, expected)
