"""softgl explain (issue 14): the story of a pixel is true, the terms add up, bad input gets one
clear message.

For every differential scene (tests/scenes, the texture scenes included), at 50 pixels a seeded sampler picks among those
the scene drew on: the story's colour is glReadPixels', the last written fragment's result is
the pixel, each lighting point's sum is its terms' sum and its clamped value the clamp of it,
the vertices' clamped colours mixed by the story's weights (or the fragment's own, per fragment)
give the fragment's colour, and ctx.terms() adds up to the unblended lit image."""
import json
import os
import subprocess
import sys
import textwrap
import zlib

import numpy as np
import pytest

import softgl
from softgl import gl, glu
from softgl.explain import ExplainError, record
from softgl.explain.cli import dumps
from tests.scenes import SCENES
from tests.scenes.texture import TEXTURE_SCENES

PIXELS = 50
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def render(fn, w, h, record_=True):
    ctx = softgl.Context(w, h, accum=getattr(fn, "accum_bits", 0), record=record_)
    fn(gl, glu, w, h)
    gl.glFinish()
    return ctx


def sample(ctx, name, n=PIXELS):
    """n pixels the scene drew on (colour unlike the first clear's), by a seeded sampler."""
    img = ctx.framebuffer.color
    bg = img[0, 0]
    ys, xs = np.nonzero((img != bg).any(axis=-1))
    assert len(xs) >= n, f"{name}: only {len(xs)} pixels differ from the background"
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    pick = rng.choice(len(xs), n, replace=False)
    return [(int(xs[i]), int(ys[i])) for i in pick]


def check_point(p, where):
    total = np.add(p["emission"], p["global_ambient"])
    for lt in p["lights"]:
        k = lt["attenuation"] * lt["spot"]
        total = total + k * (np.add(np.add(lt["ambient"], lt["diffuse"]), lt["specular"]))
        assert ("N_dot_H" in lt) != ("R_dot_V" in lt), lt
    np.testing.assert_allclose(p["sum"][:3], total, atol=1e-5, err_msg=where)
    np.testing.assert_allclose(p["clamped"], np.clip(p["sum"], 0, 1), atol=1e-12, err_msg=where)


def check_story(story, read, where):
    s = story.to_dict()
    assert s["color"] == [int(v) for v in read], where
    written = [f for f in s["fragments"] if f["written"]]
    assert written, f"{where}: no fragment wrote the pixel"
    assert written[-1]["result"] == s["color"], f"{where}:\n{story}"
    for f in s["fragments"]:
        L = f["lighting"]
        if L is None:
            continue
        assert L["where"] in ("vertices", "fragment")
        for p in L["points"]:
            check_point(p, where)
        color = f["fog"]["before"] if "fog" in f else f["color"]
        if "texture" in f:
            color = f["texture"]["primary"]
        key = "primary" if "secondary" in f.get("texture", {}) else "clamped"
        if L["where"] == "fragment":
            assert f["shading"] == "phong"
            mixed = L["points"][0][key]
        else:
            assert len(L["weights"]) == len(L["points"])
            mixed = np.einsum("k,kc->c", L["weights"], [p[key] for p in L["points"]])
        np.testing.assert_allclose(mixed, color, atol=1 / 255, err_msg=f"{where}:\n{story}")
    for f in s["fragments"]:
        if "texture" in f:
            check_texture(f, f"{where}:\n{story}")
    json.dumps(s)                       # JSON-able as it is
    assert str(story).startswith(f"Pixel ({story.x}, {story.y})")
    return s


def check_texture(f, where):
    """The texture account adds up: each unit takes the colour the one before left, the last
    one's result (plus the secondary colour) is the fragment's colour before fog, and MODULATE
    and REPLACE of a colour texture do what they say with the texel the story names."""
    T = f["texture"]
    color = f["fog"]["before"] if "fog" in f else f["color"]
    prev = T["primary"]
    for u in T["units"]:
        np.testing.assert_allclose(u["before"], prev, atol=1e-6, err_msg=where)
        if u["base_format"] in ("GL_RGB", "GL_RGBA") and u["env"] == "GL_MODULATE":
            want = np.multiply(u["before"][:3], u["texel"][:3])
            np.testing.assert_allclose(u["after"][:3], want, atol=1e-6, err_msg=where)
        if u["base_format"] == "GL_RGBA" and u["env"] == "GL_REPLACE":
            assert u["after"] == u["texel"], where
        assert sum(lv[3] for lv in u["levels"]) == pytest.approx(1.0), where
        assert all(0 <= lv[0] and lv[1] >= 1 for lv in u["levels"]), where
        prev = u["after"]
    after = list(prev[:3] + np.asarray(T.get("secondary", [0, 0, 0]), np.float32)) + [prev[3]]
    np.testing.assert_allclose(after, T["after"], atol=1e-6, err_msg=where)
    np.testing.assert_allclose(T["after"], color, atol=1e-12, err_msg=where)


@pytest.mark.parametrize("name", sorted({**SCENES, **TEXTURE_SCENES}))
def test_the_story_of_sampled_pixels_is_true(name):
    fn = SCENES.get(name) or TEXTURE_SCENES[name]
    w, h = fn.size
    ctx = render(fn, w, h)
    data = gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    read = np.frombuffer(data, np.uint8).reshape(h, w, 4)
    lit = 0
    for x, y in sample(ctx, name):
        s = check_story(ctx.explain(x, y), read[y, x], f"{name} ({x}, {y})")
        lit += any(f["lighting"] is not None for f in s["fragments"])
    terms = ctx.terms()
    assert terms.exact.sum() <= terms.covered.sum()
    if terms.covered.any():
        total = np.clip(sum(terms.values()), 0, 1)
        diff = np.abs(total - terms.lit).max(axis=-1)[terms.exact]
        assert diff.max() <= 1 / 255, f"{name}: terms add up within {diff.max() * 255:.2f}/255"
        assert terms.exact.sum() >= 0.05 * terms.covered.sum()
    else:
        assert lit == 0, f"{name}: lit fragments, but no lit pixel in the term images"


def test_a_lit_triangle_exactly():
    """One triangle facing a white directional light along z, material diffuse 0.5, ambient
    0.2 under the default global ambient 0.2, specular 1 with shininess 0: N.L = 1, N.H = 1."""
    ctx = softgl.Context(32, 32, record=True)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.25, 0.25, 0.25, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.25, 0.125, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0, 0, 1)
    for v in ((-1, -1), (1, -1), (0, 1)):
        gl.glVertex2f(*v)
    gl.glEnd()
    s = ctx.explain(16, 12).to_dict()
    assert list(s) == ["pixel", "color", "fragments"]
    clear, tri = s["fragments"]
    assert clear["primitive"] == "clear" and clear["result"] == [0, 0, 0, 255]
    assert list(tri) == ["draw", "call", "source", "primitive", "index", "shading", "depth",
                         "tests", "written", "color", "result", "lighting"]
    assert tri["call"] == "glEnd" and tri["source"].endswith("test_explain.py:%d" % (
        test_a_lit_triangle_exactly.__code__.co_firstlineno + 16))
    assert (tri["primitive"], tri["index"], tri["shading"], tri["written"]) == \
        ("triangle", 0, "smooth", True)
    assert tri["tests"] == {"scissor": True, "alpha": True, "stencil": True, "depth": True}
    assert tri["depth"] == pytest.approx(0.5)
    L = tri["lighting"]
    assert L["where"] == "vertices" and len(L["points"]) == 3
    assert sum(L["weights"]) == pytest.approx(1.0)
    p = L["points"][0]
    assert p["normal"] == [0.0, 0.0, 1.0] and p["emission"] == [0.0, 0.0, 0.0]
    assert p["global_ambient"] == pytest.approx([0.04, 0.04, 0.04])
    (lt,) = p["lights"]
    assert lt["light"] == 0 and lt["distance"] is None
    assert (lt["attenuation"], lt["spot"], lt["N_dot_L"], lt["N_dot_H"]) == (1, 1, 1, 1)
    assert lt["ambient"] == pytest.approx([0.0, 0.0, 0.0])
    assert lt["diffuse"] == pytest.approx([0.5, 0.25, 0.125])
    assert lt["specular"] == pytest.approx([0.25, 0.25, 0.25])
    assert p["sum"] == pytest.approx([0.79, 0.54, 0.415, 1.0])
    assert tri["color"] == pytest.approx([0.79, 0.54, 0.415, 1.0], abs=1e-6)
    assert tri["result"] == s["color"] == [201, 138, 106, 255]
    text = str(ctx.explain(16, 12))
    assert "light 0 (directional): no attenuation" in text and "N.L 1.000" in text


def test_spot_cutoff_and_the_phong_specular_model():
    ctx = softgl.Context(40, 40, record=True)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_SPECULAR_SOFTGL, gl.GL_PHONG_SOFTGL)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0, 0, 2, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0, 0, -1))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 20.0)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 0, 1)
    for v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(*v)
    gl.glEnd()
    inside = ctx.explain(20, 20).to_dict()["fragments"][-1]
    outside = ctx.explain(2, 2).to_dict()["fragments"][-1]
    assert inside["shading"] == outside["shading"] == "phong"
    lin = inside["lighting"]["points"][0]["lights"][0]
    lout = outside["lighting"]["points"][0]["lights"][0]
    assert lin["light"] == 1 and "R_dot_V" in lin and "N_dot_H" not in lin
    assert lin["spot"] == pytest.approx(1.0, abs=1e-3) and lout["spot"] == 0.0
    assert lin["distance"] == pytest.approx(2.0, abs=0.05)
    assert "outside the 20.0 deg cutoff" in str(ctx.explain(2, 2))


def test_bad_pixels_and_contexts_get_one_clear_message():
    ctx = softgl.Context(20, 10, record=True)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for x, y in ((20, 0), (0, 10), (-1, 3)):
        with pytest.raises(ExplainError, match=r"outside the 20x10 window"):
            ctx.explain(x, y)
    with pytest.raises(ExplainError, match="must be an int"):
        ctx.explain(1.5, 2)
    plain = softgl.Context(20, 10)
    assert plain.recorder is None
    with pytest.raises(RuntimeError, match=r"record=True"):
        plain.explain(1, 1)
    with pytest.raises(RuntimeError, match=r"record=True"):
        plain.terms()
    with pytest.raises(TypeError, match="record must be True or False"):
        softgl.Context(4, 4, record="yes")


def test_recording_changes_no_pixel_and_stays_bounded(monkeypatch):
    from softgl.demo import lecture_scene
    images = []
    for rec in (False, True):
        ctx = softgl.Context(160, 90, record=rec)
        lecture_scene(gl, glu, 160, 90)
        images.append(ctx.image())
    assert (images[0] == images[1]).all()
    assert [e.kind for e in ctx.recorder.entries][:2] == ["clear", "draw"]
    monkeypatch.setattr(record, "LIMIT", 20000)      # a few draws' worth of vertex data
    lecture_scene(gl, glu, 160, 90)
    assert ctx.recorder.nbytes <= 20000 or len(ctx.recorder.entries) == 1
    story = ctx.explain(60, 40)
    assert story.dropped > 0 and "dropped to keep its memory bounded" in str(story)
    assert story.consistent


def test_frames_restart_at_a_whole_colour_clear_and_resize():
    ctx = softgl.Context(30, 30, record=True)
    for _ in range(3):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()
    assert [e.kind for e in ctx.recorder.entries] == ["clear", "draw"]
    assert [e.number for e in ctx.recorder.entries] == [1, 2]
    ctx.resize(20, 20)
    with pytest.raises(ExplainError, match="20x20"):
        ctx.explain(25, 5)
    assert ctx.explain(10, 10).fragments == []


def test_save_terms_writes_a_labelled_sheet(tmp_path):
    from PIL import Image
    from softgl.demo import lecture_scene
    ctx = softgl.Context(128, 72, record=True)
    lecture_scene(gl, glu, 128, 72)
    terms = ctx.terms()
    assert list(terms)[:2] == ["emission", "global ambient"]
    assert {"light 0 diffuse", "light 1 specular"} <= set(terms)
    assert all(img.shape == (72, 128, 3) for img in terms.values())
    assert terms["emission"].max() == 0 and terms["light 0 diffuse"].max() > 0.3
    path = ctx.save_terms(str(tmp_path / "terms.png"))
    sheet = Image.open(path)
    assert sheet.size[0] >= 4 * 128 // 2 and np.asarray(sheet).std() > 10


def test_the_json_printer_keeps_the_form():
    s = {"pixel": [1, 2], "color": [3, 4, 5, 6], "fragments": [{"lighting": None,
                                                                "weights": [0.5, -1e-05]}]}
    assert json.loads(dumps(s)) == s
    assert '"pixel": [1, 2]' in dumps(s)


# --- the command line ----------------------------------------------------------------------

PROGRAM = textwrap.dedent("""
    from OpenGL.GL import *
    from OpenGL.GLUT import *
    frames = [0]
    def display():
        glClearColor(0.1, 0.2, 0.3, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
        glBegin(GL_TRIANGLES)
        glNormal3f(0, 0, 1)
        glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1)
        glEnd()
        glutSwapBuffers()
        frames[0] += 1
        print("frame", frames[0])
        if frames[0] == 2:
            glutLeaveMainLoop()
    glutInit()
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
    glutInitWindowSize(64, 48)
    glutCreateWindow(b"explain me")
    glutDisplayFunc(display)
    glutIdleFunc(glutPostRedisplay)
    glutMainLoop()
""")


def softgl_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "softgl", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=600)


def test_softgl_explain_a_glut_program(tmp_path):
    prog = tmp_path / "tri.py"
    prog.write_text(PROGRAM)
    r = softgl_cli("explain", "--pixel", "32,20", "--frames", "2", "--json", "--terms",
                   str(tmp_path / "t.png"), str(prog))
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)                          # the program's prints went to stderr
    assert "frame 2" in r.stderr and s["pixel"] == [32, 20]
    clear, tri = s["fragments"]
    assert clear["call"] == "glClear" and clear["source"].endswith("tri.py:7")
    assert tri["call"] == "glEnd" and tri["source"].endswith("tri.py:12")
    assert tri["result"] == s["color"] and tri["lighting"]["where"] == "vertices"
    assert (tmp_path / "t.png").stat().st_size > 0
    r = softgl_cli("explain", "--pixel", "32,20", str(prog))
    assert r.returncode == 0 and r.stdout.startswith("Pixel (32, 20) of the 64x48 window")
    for args, message in ((("--pixel", "64,3"), "outside the 64x48 window"),
                          (("--pixel", "3,3", "--frames", "3"), "made 2 frames: there is no frame 3"),
                          (("--pixel", "3"), "a pixel is X,Y")):
        r = softgl_cli("explain", *args, str(prog))
        assert r.returncode == 2 and message in r.stderr, r.stderr
        ours = [line for line in r.stderr.splitlines() if not line.startswith("frame ")]
        assert ours == [f"softgl: error: {ours[0][15:]}"], r.stderr       # one line


def test_softgl_demo_explain():
    r = softgl_cli("demo", "--size", "320x180", "--explain", "100,60")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("Pixel (100, 60) of the 320x180 window")
    assert "glDrawElements at" in r.stdout and "demo.py" in r.stdout
    r = softgl_cli("demo", "--explain", "1280,0")
    assert r.returncode == 2 and "outside the 1280x720 window" in r.stderr


def _mip_texture():
    """A 4x4 RGBA texture whose levels are red (4x4), green (2x2) and blue (1x1), sampled
    GL_NEAREST_MIPMAP_NEAREST / GL_NEAREST under GL_REPLACE."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    for level, (n, rgba) in enumerate(((4, (255, 0, 0, 255)), (2, (0, 255, 0, 255)),
                                       (1, (0, 0, 255, 255)))):
        img = np.tile(np.array(rgba, np.uint8), (n, n, 1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, n, n, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


def _textured_square(x0, y0, x1, y1):
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x0 + s * (x1 - x0), y0 + t * (y1 - y0))
    gl.glEnd()


def test_the_texture_term_exactly():
    """A 4x4-texel square drawn 2 pixels wide: 2 texels per pixel, rho^2 = 4, level of detail
    1: the 2x2 level (green).  Drawn 8 pixels wide: half a texel per pixel, magnified, the base
    level (red).  A glTexSubImage2D afterwards changes neither the story nor the pixel's
    consistency: the record holds the texels as they were at the draw."""
    ctx = softgl.Context(16, 16, record=True)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 16, 0, 16, -1, 1)
    tex = _mip_texture()
    _textured_square(0, 0, 2, 2)
    _textured_square(4, 4, 12, 12)
    blue = np.tile(np.array((0, 0, 255, 255), np.uint8), (4, 4, 1))
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, blue)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 1, 0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, blue)
    _textured_square(13, 13, 15, 15)     # the texture as it is now: level 1 is blue
    gl.glFinish()
    small, big, late = ctx.explain(1, 1), ctx.explain(8, 8), ctx.explain(14, 14)
    assert small.color == [0, 255, 0, 255] and big.color == [255, 0, 0, 255]
    assert late.color == [0, 0, 255, 255]
    assert small.consistent and big.consistent and late.consistent
    u = small.to_dict()["fragments"][-1]["texture"]["units"][0]
    assert (u["lod"], u["minified"], u["filter"]) == (1.0, True, "GL_NEAREST_MIPMAP_NEAREST")
    assert u["levels"] == [[1, 2, 2, 1.0]] and u["texel"] == [0.0, 1.0, 0.0, 1.0]
    assert u["env"] == "GL_REPLACE" and u["after"] == [0.0, 1.0, 0.0, 1.0]
    u = big.to_dict()["fragments"][-1]["texture"]["units"][0]
    assert (u["lod"], u["minified"], u["filter"]) == (-1.0, False, "GL_NEAREST")
    assert u["levels"] == [[0, 4, 4, 1.0]] and u["texel"] == [1.0, 0.0, 0.0, 1.0]
    assert u["st"] == [0.5625, 0.5625]                 # pixel centre 8.5 of the span 4..12
    text = str(big)
    assert "magnified; GL_NEAREST in level 0 (4x4) gives the texel" in text
    assert "(255, 0, 0, 255)/255" in text and "GL_REPLACE" in text
    gl.glDeleteTextures([tex])
    assert ctx.explain(8, 8).color == [255, 0, 0, 255] and ctx.explain(8, 8).consistent
