"""Selection and feedback (glRenderMode, the name stack, gluPickMatrix, glFeedbackBuffer) against
Mesa: the same calls through PyOpenGL on OSMesa and through softgl give the same hit records
(integers of the selection buffer included) and the same feedback lists."""
import numpy as np
import pytest

import softgl
from softgl import gl as sgl, glu as sglu
from tests import reference


def run_mesa(fn, w=100, h=100):
    GL, GLU, osmesa = reference.mesa()
    from OpenGL import arrays
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((h, w, 4))
    try:
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
        return fn(GL, GLU, w, h)
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def run_softgl(fn, w=100, h=100):
    softgl.Context(w, h)
    return fn(sgl, sglu, w, h)


def _hits(records):
    return [(list(map(int, r.names)), r.near, r.far) for r in records]


# --- scenes: each returns plain Python data ------------------------------------------------

def squares_pick(G, U, w, h):
    """Red Book picksquare.c: a 3x3 board of squares named by row and column, picked with a
    5x5 pick region at several points (a corner shared by four squares among them)."""
    out = []
    for x, y in ((10, 10), (50, 50), (66, 33), (99, 99), (33, 66), (50, 0)):
        buf = G.glSelectBuffer(512)
        G.glRenderMode(G.GL_SELECT)
        G.glInitNames()
        G.glPushName(0)
        G.glMatrixMode(G.GL_PROJECTION)
        G.glPushMatrix()
        G.glLoadIdentity()
        U.gluPickMatrix(x, y, 5.0, 5.0, G.glGetIntegerv(G.GL_VIEWPORT))
        U.gluOrtho2D(0.0, 3.0, 0.0, 3.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glLoadIdentity()
        for i in range(3):
            G.glLoadName(i)
            for j in range(3):
                G.glPushName(j)
                G.glColor3f(i / 3.0, j / 3.0, 0.5)
                G.glRecti(i, j, i + 1, j + 1)
                G.glPopName()
        G.glMatrixMode(G.GL_PROJECTION)
        G.glPopMatrix()
        G.glFlush()
        hits = G.glRenderMode(G.GL_RENDER)
        out.append((_hits(hits), [int(v) for v in np.asarray(buf)[:40]]))
    return out


def _solids(G):
    """Tilted triangles, a quad crossing the near plane, lines and points at several depths."""
    G.glLoadName(1)
    G.glBegin(G.GL_TRIANGLES)
    G.glVertex3f(-1.5, -1.0, -0.5)
    G.glVertex3f(1.5, -0.8, 0.7)
    G.glVertex3f(0.2, 1.4, -1.3)
    G.glEnd()
    G.glLoadName(2)
    G.glPushName(20)
    G.glBegin(G.GL_QUADS)
    G.glVertex3f(-2.0, -0.3, 3.5)
    G.glVertex3f(2.0, -0.3, 3.5)
    G.glVertex3f(2.0, 0.4, -2.0)
    G.glVertex3f(-2.0, 0.4, -2.0)
    G.glEnd()
    G.glPopName()
    G.glLoadName(3)
    G.glBegin(G.GL_LINES)
    G.glVertex3f(-1.2, 0.9, 2.0)
    G.glVertex3f(1.3, -1.1, -2.5)
    G.glEnd()
    G.glLoadName(4)
    G.glBegin(G.GL_POINTS)
    for k in range(5):
        G.glVertex3f(-0.8 + 0.4 * k, 0.3 * k - 0.6, -1.0 + 0.5 * k)
    G.glEnd()
    G.glLoadName(5)
    G.glBegin(G.GL_TRIANGLE_FAN)
    G.glVertex3f(0.0, 0.0, 1.0)
    for k in range(7):
        a = k * 2 * np.pi / 6
        G.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), 0.4 * np.sin(3 * a))
    G.glEnd()


def _modelview():
    """A rotation about (1, 0.4, 0) by 25 degrees after a translation by -4 in z, as float32
    values loaded as they are: glRotatef's own float arithmetic differs from Mesa's in the
    last bit (softgl.api.matrix), and the hit depths would follow."""
    axis = np.array([1.0, 0.4, 0.0]) / np.hypot(1.0, 0.4)
    a = np.radians(25.0)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + np.sin(a) * k + (1 - np.cos(a)) * k @ k
    m[2, 3] = -4.0
    return m.T.astype(np.float32).reshape(-1)            # column-major


_MODELVIEW = _modelview()


def perspective_pick(G, U, w, h):
    """3D picking through gluPerspective: the pick region clips tilted primitives, so the hit
    depths are those of the clipped pieces; with culling and a glDepthRange too."""
    out = []
    for cull, depth_range in ((False, (0.0, 1.0)), (True, (0.2, 0.7))):
        # pick sizes whose scale and translation are exact in float: softgl's glScalef and
        # glTranslatef keep doubles where Mesa rounds to float (softgl.api.matrix)
        for x, y, size in ((50, 50, 4), (30, 62, 2), (71, 40, 4), (50, 75, 8), (5, 95, 2)):
            G.glSelectBuffer(256)
            G.glRenderMode(G.GL_SELECT)
            G.glInitNames()
            G.glPushName(0)
            G.glDepthRange(*depth_range)
            if cull:
                G.glEnable(G.GL_CULL_FACE)
            G.glMatrixMode(G.GL_PROJECTION)
            G.glLoadIdentity()
            U.gluPickMatrix(x, y, size, size, (0, 0, w, h))
            U.gluPerspective(50.0, w / h, 1.0, 8.0)
            G.glMatrixMode(G.GL_MODELVIEW)
            G.glLoadMatrixf(_MODELVIEW)
            _solids(G)
            G.glDisable(G.GL_CULL_FACE)
            out.append(_hits(G.glRenderMode(G.GL_RENDER)))
    return out


def whole_view(G, U, w, h):
    """Selection without a pick matrix (Red Book select.c): hits for what lies in the view
    volume, clipped by near and far; a hit written by glInitNames and by glRenderMode."""
    G.glSelectBuffer(128)
    G.glRenderMode(G.GL_SELECT)
    G.glMatrixMode(G.GL_PROJECTION)
    G.glLoadIdentity()
    G.glOrtho(0.0, 5.0, 0.0, 5.0, 0.0, 10.0)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glLoadIdentity()
    G.glInitNames()
    G.glPushName(0)
    for name, (x0, y0, z0), (x1, y1, z1) in ((1, (2, 2, 0), (3, 3, -1)), (2, (1, 1, -12),
                                                                            (4, 4, -5)),
                                             (3, (6, 1, -1), (7, 2, -2)), (4, (1, 4, 1),
                                                                           (3, 6, -11))):
        G.glLoadName(name)
        G.glBegin(G.GL_TRIANGLES)
        G.glVertex3f(x0, y0, z0)
        G.glVertex3f(x1, y0, (z0 + z1) / 2)
        G.glVertex3f((x0 + x1) / 2, y1, z1)
        G.glEnd()
    G.glLoadName(9)
    G.glBegin(G.GL_POINTS)
    G.glVertex3f(2.5, 2.5, -10.0)                    # on the far plane: depth 1.0
    G.glEnd()
    G.glInitNames()
    G.glPushName(7)
    G.glBegin(G.GL_POINTS)
    G.glVertex3f(2.5, 2.5, -2.5)
    G.glEnd()
    return _hits(G.glRenderMode(G.GL_RENDER))


def overflow(G, U, w, h):
    """A selection buffer too small: PyOpenGL raises GLError(GL_STACK_OVERFLOW); the part that
    fits is in the buffer."""
    buf = G.glSelectBuffer(6)
    G.glRenderMode(G.GL_SELECT)
    G.glInitNames()
    for name in (5, 6, 7):
        G.glPushName(name)
        G.glBegin(G.GL_POINTS)
        G.glVertex2f(0.0, 0.0)
        G.glEnd()
    try:
        G.glRenderMode(G.GL_RENDER)
        raised = None
    except Exception as e:
        raised = getattr(e, "err", None)
    return raised, [int(v) for v in np.asarray(buf)]


def _feedback_geometry(G):
    G.glBegin(G.GL_LINE_STRIP)
    G.glVertex2f(30.0, 30.0)
    for i in range(8):
        G.glColor3f(i / 8.0, 0.0, 1.0 - i / 8.0)
        G.glVertex2f(50.0 + i * 7.0, 50.0 + (i % 3) * 9.0)
    G.glEnd()
    G.glBegin(G.GL_POINTS)
    G.glVertex3f(-100.0, -100.0, -100.0)             # outside: nothing
    G.glEnd()
    G.glPassThrough(1.0)
    G.glBegin(G.GL_POINTS)
    G.glVertex3f(50.0, 50.0, 0.0)
    G.glEnd()
    G.glPassThrough(2.0)
    G.glBegin(G.GL_QUADS)
    G.glColor3f(1.0, 0.0, 0.0)
    G.glVertex3f(10.0, 10.0, 0.5)
    G.glColor3f(0.0, 1.0, 0.0)
    G.glVertex3f(40.0, 12.0, -0.5)
    G.glColor3f(0.0, 0.0, 1.0)
    G.glVertex3f(38.0, 45.0, 0.0)
    G.glVertex3f(12.0, 40.0, 0.25)
    G.glEnd()
    G.glBegin(G.GL_TRIANGLES)                        # crosses the right edge: clipped
    G.glVertex3f(80.0, 80.0, 0.0)
    G.glVertex3f(140.0, 90.0, 0.3)
    G.glVertex3f(90.0, 98.0, -0.3)
    G.glEnd()
    G.glBegin(G.GL_LINES)                            # leaves through the top
    G.glVertex3f(20.0, 90.0, 0.0)
    G.glVertex3f(25.0, 130.0, 0.9)
    G.glEnd()


def feedback(G, U, w, h):
    """Red Book feedback.c, extended: every feedback type, passthrough tokens, clipping."""
    out = []
    for typ in (G.GL_2D, G.GL_3D, G.GL_3D_COLOR, G.GL_3D_COLOR_TEXTURE, G.GL_4D_COLOR_TEXTURE):
        G.glMatrixMode(G.GL_PROJECTION)
        G.glLoadIdentity()
        G.glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glLoadIdentity()
        G.glTranslatef(0.0, 0.0, -0.5)
        G.glColor3f(1.0, 1.0, 1.0)
        G.glFeedbackBuffer(1024, typ)
        G.glRenderMode(G.GL_FEEDBACK)
        _feedback_geometry(G)
        records = G.glRenderMode(G.GL_RENDER)
        out.append(_plain_feedback(records))
    # perspective, smooth colours, a polygon mode
    G.glMatrixMode(G.GL_PROJECTION)
    G.glLoadIdentity()
    U.gluPerspective(60.0, 1.0, 1.0, 10.0)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glLoadIdentity()
    G.glTranslatef(0.0, 0.0, -3.0)
    G.glFeedbackBuffer(1024, G.GL_4D_COLOR_TEXTURE)
    G.glRenderMode(G.GL_FEEDBACK)
    G.glBegin(G.GL_TRIANGLE_STRIP)
    for k in range(6):
        G.glColor3f(k / 5.0, 1.0 - k / 5.0, 0.5)
        G.glVertex3f(-1.0 + 0.4 * k, -0.5 + (k % 2), -0.3 * k)
    G.glEnd()
    # GL_POINT: the vertices that start the polygon's edges
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_POINT)
    G.glBegin(G.GL_POLYGON)
    for k in range(5):
        a = k * 2 * np.pi / 5
        G.glVertex3f(0.6 * np.cos(a), 0.6 * np.sin(a), 0.2)
    G.glEnd()
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_FILL)
    out.append(_plain_feedback(G.glRenderMode(G.GL_RENDER)))
    # GL_LINE: each mode's edges in the order of Mesa's unfilled stage (every triangle of the
    # split from its closing edge; a GL_LINE_RESET_TOKEN at each triangle, but only at the first
    # of a quad or a polygon), back faces in GL_LINE too, a clipped quad strip
    G.glMatrixMode(G.GL_PROJECTION)
    G.glLoadIdentity()
    G.glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glLoadIdentity()
    G.glFeedbackBuffer(4096, G.GL_3D_COLOR)
    G.glRenderMode(G.GL_FEEDBACK)
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_LINE)
    for mode, verts in _LINE_MODE_PRIMITIVES:
        G.glPassThrough(float(getattr(G, mode)))
        G.glBegin(getattr(G, mode))
        for k, (x, y) in enumerate(verts):
            G.glColor3f(k / 8.0, 1.0 - k / 8.0, 0.5)
            G.glVertex2f(x, y)
        G.glEnd()
    # front and back faces in different modes: triangle by triangle, as Mesa passes them on
    for front, back in ((G.GL_LINE, G.GL_POINT), (G.GL_FILL, G.GL_LINE)):
        G.glPolygonMode(G.GL_FRONT, front)
        G.glPolygonMode(G.GL_BACK, back)
        G.glBegin(G.GL_TRIANGLES)
        for v in [(10, 10), (20, 10), (15, 20), (30, 10), (35, 20), (40, 10), (50, 10),
                  (60, 10), (55, 20)]:
            G.glVertex2f(*v)
        G.glEnd()
        G.glPassThrough(9.0)
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_FILL)
    out.append(_plain_feedback(G.glRenderMode(G.GL_RENDER)))
    return out


_LINE_MODE_PRIMITIVES = [
    ("GL_TRIANGLES", [(10, 10), (20, 10), (15, 20), (30, 10), (35, 20), (40, 10)]),   # 2nd: back
    ("GL_QUADS", [(10, 30), (20, 30), (20, 40), (10, 40), (30, 30), (30, 40), (40, 40), (40, 30)]),
    ("GL_POLYGON", [(50, 50), (60, 50), (65, 58), (55, 65), (45, 58)]),
    ("GL_TRIANGLE_STRIP", [(10, 70), (10, 80), (20, 70), (20, 80), (30, 70)]),
    ("GL_TRIANGLE_FAN", [(70, 70), (80, 70), (80, 80), (70, 80)]),
    ("GL_QUAD_STRIP", [(60, 10), (60, 20), (70, 10), (70, 20), (80, 10), (80, 20)]),
    ("GL_QUAD_STRIP", [(85, 40), (85, 50), (95, 40), (95, 50), (110, 40), (110, 50)]),  # clipped
]


def pixel_rectangles(G, U, w, h):
    """glDrawPixels, glCopyPixels and glBitmap in GL_FEEDBACK (their tokens with the raster
    position, in three buffer types; a zero-width glDrawPixels and glBitmap still record, a
    zero-width glCopyPixels does not; nothing for an invalid raster position; glWindowPos) and
    in GL_SELECT (a valid raster position is a hit, the rectangles are not); nothing drawn."""
    out = []
    for typ in (G.GL_2D, G.GL_3D_COLOR_TEXTURE, G.GL_4D_COLOR_TEXTURE):
        G.glMatrixMode(G.GL_PROJECTION)
        G.glLoadIdentity()
        G.glOrtho(0, 100, 0, 100, -1, 1)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glLoadIdentity()
        G.glFeedbackBuffer(1024, typ)
        G.glRenderMode(G.GL_FEEDBACK)
        G.glColor3f(0.2, 0.4, 0.6)
        G.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
        G.glRasterPos3f(10, 20, 0.5)
        G.glPassThrough(1)
        G.glDrawPixels(2, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE, b"\xff" * 16)
        G.glPassThrough(2)
        G.glDrawPixels(0, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, b"")
        G.glPassThrough(3)
        G.glCopyPixels(0, 0, 4, 4, G.GL_COLOR)
        G.glPassThrough(4)
        G.glCopyPixels(0, 0, 0, 4, G.GL_COLOR)
        G.glPassThrough(5)
        G.glBitmap(8, 1, 0, 0, 5, 3, b"\xff")
        G.glBitmap(0, 0, 0, 0, 5, 3, None)
        G.glBitmap(8, 1, 0, 0, 5, 3, b"\xff")          # the raster position moved on
        G.glPassThrough(6)
        G.glColor3f(1, 0, 0)
        G.glRasterPos3f(200, 20, 0.5)                     # invalid
        G.glDrawPixels(2, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE, b"\xff" * 16)
        G.glBitmap(8, 1, 0, 0, 5, 3, b"\xff")
        G.glCopyPixels(0, 0, 4, 4, G.GL_COLOR)
        G.glPassThrough(7)
        G.glWindowPos2f(30, 40)
        G.glDrawPixels(1, 1, G.GL_DEPTH_COMPONENT, G.GL_FLOAT, np.zeros(1, np.float32))
        out.append(_plain_feedback(G.glRenderMode(G.GL_RENDER)))
    G.glSelectBuffer(64)
    G.glRenderMode(G.GL_SELECT)
    G.glInitNames()
    G.glPushName(1)
    G.glRasterPos3f(10, 20, 0.5)
    for name, call in ((2, lambda: G.glDrawPixels(2, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE,
                                                  b"\xff" * 16)),
                       (3, lambda: G.glBitmap(8, 1, 0, 0, 5, 3, b"\xff")),
                       (4, lambda: G.glCopyPixels(0, 0, 4, 4, G.GL_COLOR)),
                       (5, lambda: G.glRasterPos3f(200, 20, 0.5)),
                       (6, lambda: G.glWindowPos3f(1, 2, 0.25)), (7, lambda: None)):
        G.glLoadName(name)
        call()
    out.append(_hits(G.glRenderMode(G.GL_RENDER)))
    img = G.glReadPixels(0, 0, w, h, G.GL_RGBA, G.GL_UNSIGNED_BYTE)
    out.append(int(np.frombuffer(img, np.uint8).sum()))
    return out


def test_pixel_rectangles_feedback_and_selection_match_mesa(mesa):
    ref = run_mesa(pixel_rectangles)
    out = run_softgl(pixel_rectangles)
    assert len(ref) == len(out) == 5
    for a, b in zip(ref[:3], out[:3]):
        assert sum(r[0] == sgl.GL_DRAW_PIXEL_TOKEN for r in a) == 3       # not an empty answer
        _close(a, b, 0)
    assert ref[3] == out[3] and len(ref[3]) == 2
    assert ref[4] == out[4] == 0                       # nothing drawn


def _plain_feedback(records):
    def v(x):
        return None if x is None else [float(c) for c in x]
    out = []
    for rec in records:
        token = int(rec[0])
        items = []
        for item in rec[1:]:
            if hasattr(item, "vertex"):
                items.append((v(item.vertex), v(item.color), v(item.texture)))
            else:
                items.append(float(item))
        out.append((token, items))
    return out


def _close(a, b, tol):
    """Feedback lists equal, floats within ``tol``."""
    assert len(a) == len(b), (len(a), len(b))
    for ra, rb in zip(a, b):
        assert ra[0] == rb[0], (ra, rb)
        assert len(ra[1]) == len(rb[1]), (ra, rb)
        for ia, ib in zip(ra[1], rb[1]):
            if isinstance(ia, float):
                assert ia == pytest.approx(ib, abs=tol)
                continue
            for ca, cb in zip(ia, ib):
                assert (ca is None) == (cb is None)
                if ca is not None:
                    np.testing.assert_allclose(ca, cb, atol=tol, rtol=0)


@pytest.mark.parametrize("fn", [squares_pick, perspective_pick, whole_view, overflow],
                         ids=lambda f: f.__name__)
def test_selection_matches_mesa(fn, mesa):
    ref = run_mesa(fn)
    out = run_softgl(fn)
    assert ref == out
    assert any(ref if not isinstance(ref, tuple) else ref[1])      # not an empty answer


def test_feedback_matches_mesa(mesa):
    ref = run_mesa(feedback)
    out = run_softgl(feedback)
    assert len(ref) == len(out)
    for a, b in zip(ref, out):
        assert a, "empty feedback"
        _close(a, b, 1e-4)


def test_errors_and_queries_as_mesa(ctx):
    """The error sequence measured on Mesa 22.3 (OSMesa, PyOpenGL with error checking off)."""
    softgl.ERROR_CHECKING = False
    G = sgl
    assert G.glRenderMode(G.GL_SELECT) == 0                   # no buffer: an error ...
    assert G.glGetError() == G.GL_INVALID_OPERATION
    assert G.glGetIntegerv(G.GL_RENDER_MODE) == G.GL_SELECT    # ... and the mode changes
    G.glRenderMode(G.GL_RENDER)
    G.glRenderMode(0x1234)
    assert G.glGetError() == G.GL_INVALID_ENUM
    G.glSelectBuffer(-1)
    assert G.glGetError() == G.GL_INVALID_VALUE
    buf = G.glSelectBuffer(8)
    G.glLoadName(3)                                           # ignored outside GL_SELECT
    G.glPopName()
    assert G.glGetError() == G.GL_NO_ERROR
    G.glRenderMode(G.GL_SELECT)
    G.glSelectBuffer(8)
    assert G.glGetError() == G.GL_INVALID_OPERATION
    G.glLoadName(3)
    assert G.glGetError() == G.GL_INVALID_OPERATION
    G.glPopName()
    assert G.glGetError() == G.GL_STACK_UNDERFLOW
    for i in range(65):
        G.glPushName(i)
    assert G.glGetError() == G.GL_STACK_OVERFLOW
    assert G.glGetIntegerv(G.GL_NAME_STACK_DEPTH) == 64
    assert G.glGetIntegerv(G.GL_MAX_NAME_STACK_DEPTH) == 64
    assert G.glGetIntegerv(G.GL_SELECTION_BUFFER_SIZE) == 8
    G.glBegin(G.GL_POINTS)
    G.glVertex2f(0, 0)
    G.glEnd()
    with pytest.raises(softgl.GLError) as e:                  # PyOpenGL's overflow report
        G.glRenderMode(G.GL_RENDER)
    assert e.value.err == G.GL_STACK_OVERFLOW
    assert list(buf) == [64, 2147483648, 2147483648, 0, 1, 2, 3, 4]
    assert G.glGetIntegerv(G.GL_NAME_STACK_DEPTH) == 0
    G.glFeedbackBuffer(4, 0x1234)
    assert G.glGetError() == G.GL_INVALID_ENUM
    G.glFeedbackBuffer(-1, G.GL_2D)
    assert G.glGetError() == G.GL_INVALID_VALUE
    fb = G.glFeedbackBuffer(4, G.GL_3D)
    assert (G.glGetIntegerv(G.GL_FEEDBACK_BUFFER_SIZE),
            G.glGetIntegerv(G.GL_FEEDBACK_BUFFER_TYPE)) == (4, G.GL_3D)
    G.glRenderMode(G.GL_FEEDBACK)
    G.glFeedbackBuffer(4, G.GL_3D)
    assert G.glGetError() == G.GL_INVALID_OPERATION
    for t in (1.0, 2.0, 3.0):
        G.glPassThrough(t)
    with pytest.raises(softgl.GLError):
        G.glRenderMode(G.GL_SELECT)
    assert list(fb) == [1792.0, 1.0, 1792.0, 2.0]
    G.glInitNames()
    G.glPushName(9)
    G.glBegin(G.GL_POINTS)
    G.glVertex2f(0, 0)
    G.glEnd()
    G.glNewList(1, G.GL_COMPILE)                              # glPassThrough is compiled
    G.glPassThrough(5)
    G.glEndList()
    hits = G.glRenderMode(G.GL_FEEDBACK)
    assert [(h.names, h.near, h.far) for h in hits] == [([9], 0.5000000001164153,
                                                           0.5000000001164153)]
    G.glCallList(1)
    assert G.glRenderMode(G.GL_RENDER) == [(G.GL_PASS_THROUGH_TOKEN, 5.0)]
    assert G.glGetError() == G.GL_NO_ERROR
    # a draw in GL_SELECT / GL_FEEDBACK leaves the colour buffer alone
    assert not ctx.image()[..., :3].any()
