"""Textured draws of small triangles drawn as a visibility pass, then their winning fragments
textured (softgl.raster.triangles._texels_after, raster._kernels.shade_visible_texels), and
textured draws handed to the band threads: the bytes of the one-pass kernel, on one thread and
on two, and a glTexSubImage after a draw never reaching that draw."""
import numpy as np
import pytest

import softgl
from softgl import gl, glu
from softgl.raster import _kernels
from softgl.raster import triangles

W, H = 160, 120
_TEXELS_AFTER = triangles._texels_after


def _texture(seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (16, 32, 3), dtype=np.uint8)


def _scene(tex, floor=False, after=None, env=gl.GL_MODULATE, filt=gl.GL_LINEAR):
    """Lit textured spheres (small triangles) in front of one another, optionally behind a big
    textured floor; ``after`` is called right after the spheres are drawn."""
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0.1, 0.2, 0.3, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(50, W / H, 0.5, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0)
    name = int(np.ravel(gl.glGenTextures(1))[0])
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    tex.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, filt)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)
    gl.glEnable(gl.GL_TEXTURE_2D)
    if floor:
        gl.glBegin(gl.GL_QUADS)
        for x, z, s, t in ((-20, 3, 0, 0), (20, 3, 9, 0), (20, -40, 9, 9), (-20, -40, 0, 9)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(x, -1, z)
        gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 0))
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    for x, z in ((-0.6, 0), (0.4, -0.6), (0.1, 0.5)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, z)
        gl.glRotatef(-70, 1, 0.3, 0)
        glu.gluSphere(q, 0.6, 24, 16)
        gl.glPopMatrix()
    if after is not None:
        after(name)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_TEXTURE_2D)
    out = np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                        np.uint8).reshape(H, W, 4).copy()
    gl.glDeleteTextures([name])
    return out


def _render(monkeypatch, threads, two_pass, **kw):
    monkeypatch.setenv("SOFTGL_THREADS", str(threads))
    taken = []
    real = triangles._texels_after

    def spy(d, verts, prims):
        ok = two_pass and real(d, verts, prims)
        taken.append(ok)
        return ok
    monkeypatch.setattr(triangles, "_texels_after", spy)
    ctx = softgl.Context(W, H)
    try:
        return _scene(**kw), taken
    finally:
        monkeypatch.setattr(triangles, "_texels_after", real)
        del ctx


@pytest.mark.parametrize("env,filt", [(gl.GL_MODULATE, gl.GL_LINEAR),
                                      (gl.GL_REPLACE, gl.GL_NEAREST),
                                      (gl.GL_DECAL, gl.GL_LINEAR)])
@pytest.mark.parametrize("threads", [1, 2])
def test_two_passes_give_the_one_pass_bytes(monkeypatch, threads, env, filt):
    tex = _texture(1)
    want, taken = _render(monkeypatch, 1, False, tex=tex, floor=True, env=env, filt=filt)
    assert taken and not any(taken)
    got, taken = _render(monkeypatch, threads, True, tex=tex, floor=True, env=env, filt=filt)
    assert sum(taken) == 3, "the spheres were not drawn in two passes: nothing was tested"
    textured = (want[..., :3] != want[0, 0, :3]).any(axis=2)
    assert textured.sum() > 0.3 * W * H                  # (not a blank frame)
    np.testing.assert_array_equal(got, want)


def test_a_big_textured_draw_keeps_the_one_pass_path(monkeypatch):
    got, taken = _render(monkeypatch, 2, True, tex=_texture(2), floor=True)
    assert taken[0] is False                     # the floor: two triangles, a big box
    assert _kernels.shade_visible_texels is not None


def test_tex_sub_image_after_a_draw_does_not_reach_it(monkeypatch):
    """The spheres are drawn on the band threads, held there until the texture has been
    overwritten (or for 0.2 s: glTexSubImage must wait for them), then the texture is
    overwritten: the spheres keep the texels they were drawn with."""
    import threading
    tex = _texture(3)
    written = threading.Event()
    real_run = triangles.run_part

    def held(kernel, args, part, parts):
        written.wait(0.2)
        real_run(kernel, args, part, parts)

    def overwrite(name):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 32, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                           np.zeros((16, 32, 3), np.uint8).tobytes())
        written.set()
    want, _ = _render(monkeypatch, 1, True, tex=tex, floor=True)
    monkeypatch.setattr(triangles, "run_part", held)
    got, taken = _render(monkeypatch, 2, True, tex=tex, floor=True, after=overwrite)
    assert sum(taken) == 3
    np.testing.assert_array_equal(got, want)


def _phong_then_textured(monkeypatch, threads, two_pass):
    """A sphere lit per fragment, then textured spheres (small triangles) over it and beside
    it: the textured draws' shading passes must not see the triangle ids of the draw before."""
    monkeypatch.setenv("SOFTGL_THREADS", str(threads))
    monkeypatch.setattr(triangles, "_texels_after",
                        lambda d, v, p: two_pass and _TEXELS_AFTER(d, v, p))
    ctx = softgl.Context(W, H)
    try:
        gl.glViewport(0, 0, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(50, W / H, 0.5, 50)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        q = glu.gluNewQuadric()
        gl.glShadeModel(gl.GL_PHONG_WIN)
        gl.glPushMatrix()
        gl.glTranslatef(0.3, 0, -1.5)                  # (behind the textured ones)
        glu.gluSphere(q, 1.2, 24, 16)
        gl.glPopMatrix()
        gl.glShadeModel(gl.GL_SMOOTH)
        name = int(np.ravel(gl.glGenTextures(1))[0])
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 16, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, _texture(4).tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        glu.gluQuadricTexture(q, gl.GL_TRUE)
        for x in (-0.9, 0.5):
            gl.glPushMatrix()
            gl.glTranslatef(x, 0.2, 0)
            glu.gluSphere(q, 0.5, 24, 16)
            gl.glPopMatrix()
        return np.frombuffer(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                             np.uint8).reshape(H, W, 4).copy()
    finally:
        del ctx


@pytest.mark.parametrize("threads", [1, 2])
def test_a_per_fragment_draw_before_leaves_no_triangle_ids(monkeypatch, threads):
    want = _phong_then_textured(monkeypatch, 1, False)
    got = _phong_then_textured(monkeypatch, threads, True)
    assert len(np.unique(want.reshape(-1, 4), axis=0)) > 100
    np.testing.assert_array_equal(got, want)


def _wide_floor(monkeypatch, staged):
    """A trilinear floor to the horizon across a 700-pixel-wide window: its rows are spans
    longer than the staged kernel's chunks (raster._kernels.SPAN_CHUNK)."""
    monkeypatch.setenv("SOFTGL_THREADS", "1")
    if not staged:
        real = _kernels.triangle_kernel
        monkeypatch.setattr(_kernels, "triangle_kernel", lambda d, t, m, vl, fs: (
            _kernels.draw_triangles_textured if real(d, t, m, vl, fs) is
            _kernels.draw_triangles_staged else real(d, t, m, vl, fs)))
    w, h = 700, 90
    ctx = softgl.Context(w, h)
    try:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(40, w / h, 0.3, 100)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        glu.gluLookAt(0, 1, 3, 0, 0, -5, 0, 1, 0)
        name = int(np.ravel(gl.glGenTextures(1))[0])
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 32, 16, gl.GL_RGB,
                              gl.GL_UNSIGNED_BYTE, _texture(5).tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER,
                           gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for x, z, s, t in ((-30, 3, 0, 0), (30, 3, 40, 0), (30, -60, 40, 40), (-30, -60, 0, 40)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(x, 0, z)
        gl.glEnd()
        return np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                             np.uint8).reshape(h, w, 4).copy()
    finally:
        del ctx


def test_long_spans_by_chunks_give_the_per_fragment_bytes(monkeypatch):
    want = _wide_floor(monkeypatch, False)
    monkeypatch.undo()
    got = _wide_floor(monkeypatch, True)
    assert (want[..., :3].sum(axis=2) > 0).sum() > 0.4 * want.shape[0] * want.shape[1]
    assert _kernels.SPAN_CHUNK < 700
    np.testing.assert_array_equal(got, want)


def test_at_most_max_behind_launches_are_handed_on(monkeypatch):
    """Each handed-on launch holds its vertices and planes until it has run: with
    bands.MAX_BEHIND of them not done, the next waits for the oldest first."""
    from softgl.raster import bands
    monkeypatch.setenv("SOFTGL_THREADS", "2")
    counts = []
    ctx = softgl.Context(W, H)
    try:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glShadeModel(gl.GL_PHONG_WIN)
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(50, W / H, 0.5, 50)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        q = glu.gluNewQuadric()
        for k in range(3 * bands.MAX_BEHIND):
            gl.glPushMatrix()
            gl.glTranslatef(-0.8 + 0.15 * k, 0, -3)
            glu.gluSphere(q, 0.3, 12, 8)
            gl.glPopMatrix()
            gl.glShadeModel(gl.GL_PHONG_WIN)        # (a state call: draws the pending batch)
            counts.append(ctx.inflight.count if ctx.inflight is not None else 0)
        assert max(counts) == bands.MAX_BEHIND
        assert counts[-1] == bands.MAX_BEHIND        # (a window of the newest, not drained)
    finally:
        del ctx
