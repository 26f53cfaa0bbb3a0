"""Batched immediate mode (softgl.pipeline.Pending) and queued triangles
(softgl.raster.triangles.Queue): consecutive glBegin/glEnd primitives that share all state are
drawn as one batch, COLOR-mode triangle launches are run together at a flush; the pixels, the
state and the GL errors are those of drawing every primitive at its glEnd."""
import time

import numpy as np
import pytest

import softgl
from softgl import gl, glu
from softgl.api import geometry
from softgl.glu import quadrics

W = H = 16


@pytest.fixture
def px():
    """A 16x16 context whose object coordinates are pixels (glOrtho 0..16), cleared to black."""
    softgl.ERROR_CHECKING = True
    c = softgl.Context(W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    yield c
    softgl.ERROR_CHECKING = True
    c.make_current()
    assert gl.glGetError() == gl.GL_NO_ERROR, "test left a GL error behind"


def quad(x0, y0, x1, y1, color=None, z=0.0):
    if color is not None:
        gl.glColor3f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def pixels(ctx):
    """(H, W, 4) top row first, read through glReadPixels (which draws what is pending)."""
    raw = gl.glReadPixels(0, 0, ctx.width, ctx.height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(raw, np.uint8).reshape(ctx.height, ctx.width, 4)[::-1]


def expected(*rects):
    """The image of pixel-exact rectangles (x0, y0, x1, y1, rgb) on black, top row first."""
    img = np.zeros((H, W, 4), np.uint8)
    img[..., 3] = 255
    for x0, y0, x1, y1, rgb in rects:
        img[H - y1:H - y0, x0:x1, :3] = rgb
    return img


# --- batching, and what draws the batch ------------------------------------------------------

def test_primitives_that_share_state_are_one_batch_drawn_as_each_alone(px):
    quad(1, 1, 5, 5, (1, 0, 0))
    quad(6, 1, 10, 5, (0, 1, 0))          # glColor outside glBegin/glEnd keeps the batch
    quad(2, 8, 14, 12, (0, 0, 1))
    assert px.pending is not None and len(px.pending.batches) == 3
    np.testing.assert_array_equal(pixels(px), expected(
        (1, 1, 5, 5, (255, 0, 0)), (6, 1, 10, 5, (0, 255, 0)), (2, 8, 14, 12, (0, 0, 255))))
    assert px.pending is None and px.queued is None


def test_later_primitives_draw_over_earlier_ones_in_order(px):
    quad(1, 1, 9, 9, (1, 0, 0))
    quad(5, 5, 13, 13, (0, 1, 0))
    quad(3, 3, 7, 7, (0, 0, 1))
    np.testing.assert_array_equal(pixels(px), expected(
        (1, 1, 9, 9, (255, 0, 0)), (5, 5, 13, 13, (0, 255, 0)), (3, 3, 7, 7, (0, 0, 255))))


@pytest.mark.parametrize("read", ["glReadPixels", "image", "framebuffer", "glFinish", "glFlush",
                                  "make_current", "glNewList", "resize"])
def test_whatever_reads_or_ends_the_frame_draws_the_batch_first(px, read):
    quad(2, 2, 6, 6, (1, 1, 0))
    quad(8, 8, 12, 12, (0, 1, 1))
    want = expected((2, 2, 6, 6, (255, 255, 0)), (8, 8, 12, 12, (0, 255, 255)))[::-1]
    if read == "glReadPixels":
        got = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                            np.uint8).reshape(H, W, 4)
    elif read == "image":
        got = px.image()[::-1]
    elif read == "framebuffer":
        got = px.framebuffer.color
    elif read in ("glFinish", "glFlush"):
        getattr(gl, read)()
        assert px.pending is None and px.queued is None
        got = px.buffers.color
    elif read == "make_current":
        other = softgl.Context(4, 4)
        assert px.pending is None and px.queued is None
        got = px.buffers.color
        other.make_current()
        px.make_current()
    elif read == "glNewList":
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        assert px.pending is None
        quad(0, 0, 16, 16, (1, 1, 1))     # compiled, not drawn
        gl.glEndList()
        got = px.framebuffer.color
        gl.glDeleteLists(name, 1)
    else:
        before = px.buffers
        px.resize(W, H)                   # the old buffers get what was drawn before
        got = before.color
    np.testing.assert_array_equal(got, want)


def test_a_state_change_draws_the_batch_with_the_state_before(px):
    quad(1, 1, 5, 5, (1, 0, 0))
    gl.glEnable(gl.GL_SCISSOR_TEST)       # any entry point draws the batch first
    assert px.pending is None
    gl.glScissor(0, 0, 8, 16)
    quad(1, 8, 15, 12, (0, 1, 0))         # only its left half passes the scissor
    gl.glDisable(gl.GL_SCISSOR_TEST)
    np.testing.assert_array_equal(pixels(px), expected(
        (1, 1, 5, 5, (255, 0, 0)), (1, 8, 8, 12, (0, 255, 0))))


def test_colour_material_changes_split_the_batch():
    """Under GL_COLOR_MATERIAL a glColor between primitives changes the material: the batch
    before keeps the old one (as if each quad were drawn at its glEnd)."""
    images = []
    for flush_each in (False, True):
        ctx = softgl.Context(W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, W, 0, H, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glNormal3f(0, 0, 1)
        for i, c in enumerate(((1, 0, 0), (0, 0.5, 1), (0.3, 1, 0.2))):
            quad(1 + 5 * i, 2, 5 + 5 * i, 14, c)
            if flush_each:
                gl.glFlush()
        images.append(pixels(ctx))
    np.testing.assert_array_equal(images[0], images[1])
    assert len({tuple(images[0][8, 3 + 5 * i, :3]) for i in range(3)}) == 3


def test_errors_between_batches_raise_at_their_call_and_keep_their_order(px):
    quad(1, 1, 5, 5, (1, 0, 0))
    with pytest.raises(softgl.GLError):
        gl.glEnable(0x7FFF)               # GL_INVALID_ENUM at this call; the batch is drawn
    assert px.pending is None
    softgl.ERROR_CHECKING = False
    quad(6, 6, 10, 10, (0, 1, 0))
    gl.glEnable(0x7FFF)                   # GL_INVALID_ENUM, recorded
    gl.glEnd()                            # GL_INVALID_OPERATION (no glBegin): not recorded
    quad(11, 11, 15, 15, (0, 0, 1))
    gl.glBegin(gl.GL_QUADS)
    gl.glBegin(gl.GL_QUADS)               # GL_INVALID_OPERATION, inside glBegin/glEnd
    gl.glEnd()
    np.testing.assert_array_equal(pixels(px), expected(
        (1, 1, 5, 5, (255, 0, 0)), (6, 6, 10, 10, (0, 255, 0)), (11, 11, 15, 15, (0, 0, 255))))
    assert gl.glGetError() == gl.GL_INVALID_ENUM        # the first error since the last read
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_select_and_feedback_record_every_primitive(px):
    buf = gl.glFeedbackBuffer(256, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    quad(1, 1, 3, 3)
    quad(5, 5, 7, 7)
    assert px.pending is None             # recorded at each glEnd, not batched
    records = gl.glRenderMode(gl.GL_RENDER)
    assert [r[0] for r in records] == [gl.GL_POLYGON_TOKEN] * 4
    corners = [tuple(v.vertex[:2]) for r in records for v in r[1:]]
    assert corners[0] == (1.0, 1.0)
    assert {c for c in corners[:6]} <= {(1.0, 1.0), (3.0, 1.0), (3.0, 3.0), (1.0, 3.0)}
    assert {c for c in corners[6:]} == {(5.0, 5.0), (7.0, 5.0), (7.0, 7.0), (5.0, 7.0)}
    del buf


# --- batched equals one by one: the tricky cases ---------------------------------------------

def _draw_sequence(sequence, flush_each):
    for setup, prims in sequence:
        setup()
        for mode, verts, colors in prims:
            gl.glBegin(mode)
            for i, v in enumerate(verts):
                if colors is not None:
                    gl.glColor4f(*colors[i % len(colors)])
                gl.glNormal3f(0.2 * (i % 3), 0.3, 1.0)
                gl.glVertex3f(*v)
            gl.glEnd()
            if flush_each:
                gl.glFlush()


def _random_prims(rng, n, modes, size=40, outside=False):
    out = []
    counts = {gl.GL_TRIANGLES: 6, gl.GL_QUADS: 8, gl.GL_POINTS: 5, gl.GL_LINES: 6}
    for k in range(n):
        mode = modes[k % len(modes)]
        m = counts.get(mode, int(rng.integers(3, 8)))
        lo, hi = (-0.6 * size, 1.6 * size) if outside else (0, size)
        verts = np.column_stack([rng.uniform(lo, hi, (m, 2)), rng.uniform(-0.9, 0.9, (m, 1))])
        if outside and k % 2 == 0:
            verts[0, 2] = 3.0              # beyond the far plane: the quad split changes
        colors = rng.uniform(0, 1, (m, 4)) if k % 3 else None
        out.append((mode, verts.tolist(), None if colors is None else colors.tolist()))
    return out


def _ortho(lit=False, flat=False, stipple=False, polygon=None, cm=False, two_side=False):
    def setup():
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 40, 0, 40, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_DEPTH_TEST)
        (gl.glEnable if lit else gl.glDisable)(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
        (gl.glEnable if cm else gl.glDisable)(gl.GL_COLOR_MATERIAL)
        gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
        (gl.glEnable if stipple else gl.glDisable)(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x33F1)
        gl.glPolygonMode(gl.GL_FRONT, polygon or gl.GL_FILL)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT if polygon else gl.GL_FILL)
    return setup


T = gl.GL_TRIANGLES
ALL_TRIANGLE_MODES = [gl.GL_TRIANGLES, gl.GL_TRIANGLE_STRIP, gl.GL_TRIANGLE_FAN, gl.GL_QUADS,
                      gl.GL_QUAD_STRIP, gl.GL_POLYGON]
LINE_MODES = [gl.GL_LINES, gl.GL_LINE_STRIP, gl.GL_LINE_LOOP]
CASES = {
    "every triangle mode, per-vertex and constant colours": (ALL_TRIANGLE_MODES, {}),
    "flat shading: each primitive's provoking vertex": (ALL_TRIANGLE_MODES, dict(flat=True)),
    "lit, two-sided, colour material": (ALL_TRIANGLE_MODES, dict(lit=True, cm=True,
                                                                 two_side=True)),
    "lit without colour material": (ALL_TRIANGLE_MODES, dict(lit=True)),
    "glPolygonMode GL_LINE / GL_POINT": (ALL_TRIANGLE_MODES, dict(polygon=gl.GL_LINE)),
    "lines, loops closed per primitive": (LINE_MODES, {}),
    "stippled lines: the pattern restarts per primitive": (LINE_MODES, dict(stipple=True)),
    "flat lines": (LINE_MODES, dict(flat=True)),
    "points": ([gl.GL_POINTS], {}),
    "points, lines and triangles mixed": ([gl.GL_POINTS, gl.GL_LINE_LOOP, gl.GL_QUADS], {}),
}


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("outside", [False, True])
def test_batched_images_are_those_of_primitives_drawn_one_by_one(case, outside):
    modes, options = CASES[case]
    rng = np.random.default_rng(len(case) + outside)
    sequence = [(_ortho(**options), _random_prims(rng, 12, modes, outside=outside))]
    images = []
    for flush_each in (False, True):
        ctx = softgl.Context(40, 40)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _draw_sequence(sequence, flush_each)
        if not flush_each and len(modes) == 1 and not options.get("cm"):
            assert ctx.pending is not None and len(ctx.pending.batches) > 1
        images.append((ctx.framebuffer.color.copy(), ctx.framebuffer.depth.copy()))
    (c0, d0), (c1, d1) = images
    assert (c0[..., :3] != 0).any(), "nothing was drawn"
    np.testing.assert_array_equal(c0, c1)
    np.testing.assert_array_equal(d0, d1)


# --- queued triangles ------------------------------------------------------------------------

def test_draws_with_their_own_matrix_and_material_are_queued_and_run_as_one():
    images = []
    for flush_each in (False, True):
        ctx = softgl.Context(64, 48)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(45, 64 / 48, 0.5, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        q = glu.gluNewQuadric()
        for i in range(6):
            gl.glPushMatrix()
            gl.glTranslatef(-2 + 0.8 * i, 0.3 * (i % 2), 0)
            gl.glRotatef(20.0 * i, 1, 1, 0)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.1 * i, 0.5, 0.9 - 0.1 * i, 1))
            glu.gluSphere(q, 0.7, 12, 8)
            gl.glPopMatrix()
            if flush_each:
                gl.glFlush()
        if not flush_each:
            # one batch of six segments (a matrix and a material each), one queued launch
            assert ctx.pending is not None and len(ctx.pending.segments) == 6
            ctx.flush_pending()
            assert ctx.queued is not None and len(ctx.queued.parts) == 1
        images.append(ctx.image().copy())
    assert (images[0][..., :3] > 30).any()
    np.testing.assert_array_equal(images[0], images[1])


def test_points_and_other_kernels_run_the_queue_first(px):
    quad(1, 1, 9, 9, (1, 0, 0))
    gl.glFlush()                          # (the quad: queued)
    gl.glColor3f(0, 0, 1)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(4.5, 4.5, 0)            # a point over the queued quad: drawn after it
    gl.glEnd()
    quad(6, 6, 12, 12, (0, 1, 0))
    px.flush_pending()
    assert px.queued is not None and len(px.queued.parts) == 1
    np.testing.assert_array_equal(pixels(px), expected(
        (1, 1, 9, 9, (255, 0, 0)), (4, 4, 5, 5, (0, 0, 255)), (6, 6, 12, 12, (0, 255, 0))))


# --- GLU quadrics as one batch ---------------------------------------------------------------

@pytest.mark.parametrize("normals", [quadrics.GLU_SMOOTH, quadrics.GLU_FLAT, quadrics.GLU_NONE])
@pytest.mark.parametrize("style", [quadrics.GLU_FILL, quadrics.GLU_LINE, quadrics.GLU_POINT,
                                   quadrics.GLU_SILHOUETTE])
@pytest.mark.parametrize("shape", ["sphere", "cylinder", "disk", "partial disk"])
def test_a_quadric_is_one_batch_with_the_pixels_and_normal_of_its_groups(shape, style, normals):
    def draw(q):
        if shape == "sphere":
            glu.gluSphere(q, 1.2, 9, 7)
        elif shape == "cylinder":
            glu.gluCylinder(q, 1.0, 0.4, 1.5, 9, 3)
        elif shape == "disk":
            glu.gluDisk(q, 0.3, 1.3, 9, 3)
        else:
            glu.gluPartialDisk(q, 0.0, 1.3, 9, 3, 30, 200)

    results = []
    for grouped in (False, True):
        ctx = softgl.Context(48, 48)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(40, 1, 0.5, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(1, 2, 5, 0, 0, 0.5, 0, 1, 0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glNormal3f(0.6, 0.0, 0.8)
        q = glu.gluNewQuadric()
        glu.gluQuadricDrawStyle(q, style)
        glu.gluQuadricNormals(q, normals)
        if grouped:                       # each group as its own glBegin/glEnd, drawn at once
            real = quadrics.Groups.draw

            def one_by_one(self):
                for mode, pos, nrm, tex in self.groups:
                    geometry.draw_group(mode, pos, nrm, tex)
                    gl.glFlush()
            quadrics.Groups.draw = one_by_one
            try:
                draw(q)
            finally:
                quadrics.Groups.draw = real
        else:
            draw(q)
            assert ctx.pending is not None and len(ctx.pending.batches) == 1
        results.append((ctx.image().copy(), ctx.state.normal))
    (a, na), (b, nb) = results
    assert (a[..., :3] != 0).any()
    np.testing.assert_array_equal(a, b)
    assert na == nb


def test_a_quadric_compiled_into_a_list_draws_the_same():
    images = []
    for listed in (False, True):
        softgl.Context(32, 32)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(40, 1, 0.5, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
        q = glu.gluNewQuadric()
        if listed:
            name = gl.glGenLists(1)
            gl.glNewList(name, gl.GL_COMPILE)
            glu.gluSphere(q, 1.5, 10, 8)
            gl.glEndList()
            gl.glCallList(name)
        else:
            glu.gluSphere(q, 1.5, 10, 8)
        images.append(softgl.context.current().image().copy())
    assert (images[0][..., :3] != 0).any()
    np.testing.assert_array_equal(images[0], images[1])


def test_the_queue_keeps_triangles_of_other_state_apart(px):
    quad(1, 1, 5, 5, (1, 0, 0))
    gl.glFlush()
    quad(6, 6, 10, 10, (0, 1, 0))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    quad(3, 3, 8, 8, (0, 0, 1))           # other fragment state: the queue runs first
    px.flush_pending()
    assert px.queued is not None and len(px.queued.parts) == 1
    gl.glDisable(gl.GL_BLEND)
    img = pixels(px)
    assert tuple(img[H - 4, 3, :3]) == (255, 0, 255)     # red + blue
    assert tuple(img[H - 7, 6, :3]) == (0, 255, 255)     # green + blue
    assert tuple(img[H - 2, 1, :3]) == (255, 0, 0)


# --- the background thread and processes -----------------------------------------------------

_INHERITED = []


def _inherited_image_sum(_):
    return int(_INHERITED[0].image().sum(dtype=np.int64))


def test_a_forked_child_sees_what_the_background_thread_drew_for_an_inherited_context():
    import multiprocessing as mp
    if "fork" not in mp.get_all_start_methods():
        pytest.skip("fork not available here")
    ctx = softgl.Context(64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(40, 1, 0.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    glu.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    from softgl import _parallel
    # (keeps the band threads busy past the fork)
    for band in range(2):
        _parallel.band_pool(2).submit(time.sleep, (0.5,))
    glu.gluSphere(glu.gluNewQuadric(), 1.5, 64, 40)        # 5,000 triangles: the thread's
    ctx.flush_pending()
    _INHERITED[:] = [ctx]
    try:
        with mp.get_context("fork").Pool(1) as pool:
            got = pool.map_async(_inherited_image_sum, [0]).get(timeout=60)
    finally:
        _INHERITED.clear()
    want = int(ctx.image().sum(dtype=np.int64))
    assert got == [want] and want > 500 * 255


@pytest.mark.parametrize("mode", ALL_TRIANGLE_MODES)
def test_kept_index_arrays_are_those_of_the_split_asked_for(mode):
    """The assembly keeps small index arrays by (mode, count, split): a clipped quad or quad
    strip is split along Mesa's clipping pipeline's diagonals, an unclipped one not, whichever
    was asked for first."""
    from softgl.primitive import assembly
    for n in (8, 10):
        for first in (False, True):
            assembly._cache.clear()
            assembly._triangles(mode, n, first)
            for clipped in (not first, first):
                got, prov = assembly._triangles(mode, n, clipped)
                want, wprov = assembly.triangles(mode, n, clipped)
                np.testing.assert_array_equal(got, want)
                np.testing.assert_array_equal(prov, wprov)


# --- batching across matrix and glMaterial changes (segments) ---------------------------------

_CUBE = [((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
         ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
         ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
         ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)))]

SEGMENT_CASES = ["lit", "unlit", "two-sided", "normalize", "rescale", "color material",
                 "singular", "smooth colours", "separate specular"]


def _objects(variant, flush_each, n=8):
    """n objects, each with its own matrix and material: GLU spheres and glBegin/glEnd cubes
    (with glFlush after each when ``flush_each``: every one drawn alone)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(45, 64 / 48, 0.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    glu.gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    if variant != "unlit":
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    if variant == "two-sided":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if variant == "normalize":
        gl.glEnable(gl.GL_NORMALIZE)
    if variant == "rescale":
        gl.glEnable(gl.GL_RESCALE_NORMAL)
    if variant == "color material":
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    if variant == "separate specular":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glColor3f(0.9, 0.6, 0.2)
    q = glu.gluNewQuadric()
    for i in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 0.7 * i, 0.4 * (i % 3) - 0.4, -0.2 * i)
        gl.glRotatef(25.0 * i, 1, 1, 0)
        scale = 0.5 + 0.1 * i
        gl.glScalef(scale, 0.0 if variant == "singular" and i % 3 == 1 else scale, scale)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.1 * i, 0.5, 0.9 - 0.1 * i, 1))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.1 * i, 0.3, 1))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10 + 10 * i)
        if i % 2 == 0:
            glu.gluSphere(q, 0.6, 10, 7)
        else:
            gl.glBegin(gl.GL_QUADS)
            for k, (nrm, face) in enumerate(_CUBE):
                gl.glNormal3f(*nrm)
                for v in face:
                    if variant == "smooth colours":
                        gl.glColor3f(0.2 + 0.2 * k, (v[0] + 1) / 2, (v[1] + 1) / 2)
                    gl.glVertex3f(*(0.5 * c for c in v))
            gl.glEnd()
        gl.glPopMatrix()
        if flush_each:
            gl.glFlush()


@pytest.mark.parametrize("variant", SEGMENT_CASES)
def test_draws_batched_across_matrices_and_materials_give_the_pixels_of_each_alone(variant):
    images = []
    for flush_each in (False, True):
        ctx = softgl.Context(64, 48)
        _objects(variant, flush_each)
        if not flush_each:
            assert ctx.pending is not None and ctx.pending.segments is not None and \
                len(ctx.pending.segments) > 1, "the objects were not batched"
        images.append((ctx.image().copy(), ctx.framebuffer.depth.copy()))
    (c0, d0), (c1, d1) = images
    assert (c0[..., :3] > 30).any()
    np.testing.assert_array_equal(c0, c1)
    np.testing.assert_array_equal(d0, d1)


@pytest.mark.parametrize("state", ["fog", "clip plane", "texture"])
def test_state_that_reads_the_matrices_draws_the_batch_before_the_next_matrix(state):
    """Fog (the eye depth), user clip planes (eye space) and texturing keep one matrix per
    batch: a primitive after a matrix change draws the batch first."""
    images = []
    for flush_each in (False, True):
        ctx = softgl.Context(64, 48)
        if state == "fog":
            gl.glEnable(gl.GL_FOG)
            gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
            gl.glFogf(gl.GL_FOG_START, 4.0)
            gl.glFogf(gl.GL_FOG_END, 9.0)
        elif state == "clip plane":
            gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0.3, 0, 0.2))
            gl.glEnable(gl.GL_CLIP_PLANE0)
        else:
            tex = np.random.default_rng(3).integers(0, 256, (8, 8, 4), dtype=np.uint8)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, tex)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glEnable(gl.GL_TEXTURE_GEN_S)
        _objects("lit", flush_each, n=5)
        if not flush_each:
            assert ctx.pending is not None and ctx.pending.segments is None
        images.append(ctx.image().copy())
    assert (images[0][..., :3] > 30).any()
    np.testing.assert_array_equal(images[0], images[1])


def test_a_matrix_error_is_raised_at_its_call_with_a_batch_pending():
    ctx = softgl.Context(32, 32)
    softgl.ERROR_CHECKING = False
    try:
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((-1, -1, 0), (1, -1, 0), (0, 1, 0)):
            gl.glVertex3f(*v)
        gl.glEnd()
        assert ctx.pending is not None
        gl.glPopMatrix()                        # the modelview stack holds one matrix
        assert gl.glGetError() == gl.GL_STACK_UNDERFLOW
    finally:
        softgl.ERROR_CHECKING = True
    assert ctx.image()[..., :3].any()


def test_normal_matrices_of_all_segments_are_those_of_each():
    from softgl.geometry.matrices import normal_matrix
    from softgl.vertex.stage import normal_matrices
    rng = np.random.default_rng(1)
    ms = rng.normal(size=(300, 4, 4)) * rng.choice([1e-8, 1.0, 1e8], size=(300, 1, 1))
    ms[0] = 0.0
    ms[1, 0, 0] = np.nan
    ms[2, 3] = ms[2, 2]                                   # singular
    ms[3, 1, 1] = np.inf
    ms[4] = np.eye(4)
    with np.errstate(all="ignore"):
        got = normal_matrices(ms)
        want = np.stack([normal_matrix(m, False, False)[0] for m in ms])
    assert got.tobytes() == want.tobytes()
    np.testing.assert_array_equal(got[0], np.eye(3))


def test_the_normal_matrix_kernel_stays_inside_its_arrays():
    from softgl.vertex.transform import _normal_matrices
    out = np.full((2, 3, 3), -7.0)
    _normal_matrices(np.eye(4)[None].repeat(5, 0), out)           # more matrices than rows
    np.testing.assert_array_equal(out, np.eye(3)[None].repeat(2, 0))
    out = np.full((3, 3, 3), -7.0)
    _normal_matrices(np.ones((3, 3, 3)), out)                      # not 4x4: nothing written
    assert (out == -7.0).all()


def test_the_vertex_kernel_ignores_segments_that_do_not_fit_its_arrays():
    from softgl.vertex import _kernels
    n = 4
    out = [np.full((n, 4), -7.0), np.full((n, 4), -7.0), np.full((n, 2), -7, np.int64),
           np.full(n, -7, np.int64), np.full((n, 4), -7.0)]
    mvp = np.eye(4, dtype=np.float32)[None].repeat(2, 0)
    for seg in (np.array([0], np.int64), np.array([0, 2], np.int64)):   # too short for 2
        _kernels.vertex_stage(np.ones((n, 4)), np.ones((1, 3)), np.ones((1, 4)), seg, mvp,
                              np.eye(4)[None].repeat(2, 0), np.eye(3)[None].repeat(2, 0),
                              np.zeros(2), np.zeros((2, 2, 17)), False,
                              np.ones(3, np.float32), np.zeros(3, np.float32), False, False,
                              np.zeros((8, 25)), 0, np.zeros(8), *out, np.zeros((0, 4)),
                              np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 6)), 0, 1)
    assert all((o == -7).all() for o in out)
    # segments past the rows are cut to them
    _kernels.vertex_stage(np.ones((n, 4)), np.ones((1, 3)), np.ones((1, 4)),
                          np.array([0, 2, 99], np.int64), mvp, np.eye(4)[None].repeat(2, 0),
                          np.eye(3)[None].repeat(2, 0), np.zeros(2), np.zeros((2, 2, 17)),
                          False, np.ones(3, np.float32), np.zeros(3, np.float32), False,
                          False, np.zeros((8, 25)), 0, np.zeros(8), *out, np.zeros((0, 4)),
                          np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 6)), 0, 1)
    np.testing.assert_array_equal(out[0], np.ones((n, 4)))


@pytest.mark.parametrize("variant", ["lit", "unlit", "color material", "smooth colours",
                                     "two-sided"])
def test_a_display_list_of_objects_is_batched_with_the_pixels_of_each_alone(variant):
    """glCallList replays its glBegin/glEnd pairs (a GLU sphere's groups, cubes) through the
    immediate-mode batching: consecutive primitives that share state are one batch (across
    the list's matrix and material calls), with the pixels of every one drawn alone."""
    images = []
    for listed in (False, True):
        ctx = softgl.Context(64, 48)
        if listed:
            name = gl.glGenLists(1)
            gl.glNewList(name, gl.GL_COMPILE)
            _objects(variant, False)
            gl.glEndList()
            gl.glCallList(name)
            if variant != "color material":
                assert ctx.pending is not None and len(ctx.pending.batches) > 1, \
                    "the list's primitives were not batched"
        else:
            _objects(variant, True)
        images.append((ctx.image().copy(), ctx.framebuffer.depth.copy()))
    (c0, d0), (c1, d1) = images
    assert (c0[..., :3] > 30).any()
    np.testing.assert_array_equal(c0, c1)
    np.testing.assert_array_equal(d0, d1)
