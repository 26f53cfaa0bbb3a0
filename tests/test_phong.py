"""Per-fragment shading: the Numba equation against the NumPy per-vertex one (its oracle), and
the visibility-pass fast path against the single pass."""
import numpy as np
import pytest

import softgl
from softgl import constants as C
from softgl.gl import *
from softgl.lighting import _equation, reference
from softgl.lighting import pack as lighting_pack
from softgl.state.lighting import Lighting


def random_lighting(rng, two_side, local, phong, cm_mode):
    lm = Lighting()
    enabled = {C.GL_LIGHT0 + i: bool(rng.random() < 0.7) for i in range(8)}
    for lt in lm.lights:
        lt.ambient, lt.diffuse, lt.specular = (tuple(rng.random(3)) + (1.0,) for _ in range(3))
        w = float(rng.random() < 0.6)
        lt.position = tuple(rng.normal(0, 2, 3)) + (w,)
        d = rng.normal(0, 1, 3)
        lt.spot_direction = tuple(d)
        lt.spot_cutoff = 180.0 if rng.random() < 0.4 else float(rng.uniform(5, 90))
        lt.spot_exponent = float(rng.uniform(0, 30))
        lt.attenuation = tuple(rng.uniform(0, 1, 3) + [0.5, 0, 0])
    for m in (lm.front, lm.back):
        m.ambient, m.diffuse, m.specular, m.emission = (tuple(rng.random(4) * 0.6) for _ in range(4))
        m.shininess = float(rng.choice([0.0, 1.0, 17.5, 128.0]))
    lm.model_ambient = tuple(rng.random(4) * 0.3)
    lm.two_side, lm.local_viewer = two_side, local
    lm.specular_model = C.GL_PHONG_SOFTGL if phong else C.GL_BLINN_SOFTGL
    if cm_mode is not None:
        lm.color_material_mode = cm_mode
        lm.color_material_face = C.GL_FRONT_AND_BACK
    return lm, enabled


@pytest.mark.parametrize("seed", range(12))
def test_fragment_equation_matches_the_vertex_equation(seed):
    rng = np.random.default_rng(seed)
    cm_modes = [None, C.GL_AMBIENT_AND_DIFFUSE, C.GL_DIFFUSE, C.GL_AMBIENT, C.GL_SPECULAR,
                C.GL_EMISSION]
    cm = cm_modes[seed % len(cm_modes)]
    lm, enabled = random_lighting(rng, two_side=seed % 2 == 0, local=seed % 3 == 0,
                                  phong=seed % 4 < 2, cm_mode=cm)
    n = 64
    pos = np.hstack([rng.normal(0, 2, (n, 3)), np.ones((n, 1))])
    normal = rng.normal(0, 1, (n, 3))
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    color = rng.random((n, 4))
    lights = lighting_pack.PackedLights(lm, enabled)
    mats = []
    for m, bit in ((lm.front, C.GL_FRONT), (lm.back, C.GL_BACK)):
        arr = reference.material_arrays(m, [], n, bit)
        if cm is not None:
            arr = reference.apply_color_material(arr, color, lm, bit)
        mats.append(arr)
    front, back = reference.light_vertices(pos, normal, mats[0], mats[1], lights)

    packed, count, model = lighting_pack.pack(lights)
    material = lighting_pack.packed_materials(lm.front, lm.back)
    if cm is not None:
        model = lighting_pack.with_color_material(model, lm)
    out = np.empty(4)
    for i in range(n):
        for is_back, expected in ((False, front[i]), (True, back[i])):
            _equation.shade(*pos[i, :3], *_equation.unit_normal(*normal[i]), *color[i], is_back,
                            packed, count, material, model, out)
            np.testing.assert_allclose(out, expected, atol=1e-9, err_msg=f"vertex {i} back={is_back}")


def lit_scene(fast_path):
    ctx = softgl.Context(64, 48)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    if not fast_path:
        glEnable(GL_ALPHA_TEST)                      # GL_ALWAYS: no effect, but no fast path
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -0.75, 0.75, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    glShadeModel(GL_PHONG_WIN)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_TRIANGLES)                            # two interpenetrating triangles, then a third
    for z0, z1, c in ((-2, -4, (1, 0, 0)), (-4, -2, (0, 1, 0)), (-3, -3, (0, 0, 1))):
        glNormal3f(*c)
        glVertex3f(-2, -1, z0); glVertex3f(2, -1, z1); glVertex3f(0, 1.5, (z0 + z1) / 2)
    glEnd()
    return ctx.image(), glReadPixels(0, 0, 64, 48, GL_DEPTH_COMPONENT, GL_FLOAT)


def test_visibility_pass_gives_the_single_pass_image():
    fast, fast_depth = lit_scene(True)
    slow, slow_depth = lit_scene(False)
    assert (fast[..., :3] > 0).any()
    np.testing.assert_array_equal(fast, slow)
    np.testing.assert_array_equal(fast_depth, slow_depth)


@pytest.mark.parametrize("seed", range(6))
def test_vertex_kernel_matches_the_numpy_vertex_stage(seed):
    """The vertex kernel (the fast path) against the NumPy references it replaces."""
    from softgl import pipeline
    from softgl.state.derived import derive
    from softgl.vertex import outcodes, stage, viewport
    rng = np.random.default_rng(100 + seed)
    ctx = softgl.Context(8, 8)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -1, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0.2, -0.1, -5)
    glRotatef(30 * seed, 1, 2, 0.5)
    glScalef(1.0, 1.0 + 0.5 * seed, 0.7)
    glEnable(GL_LIGHTING)
    glEnable([GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DITHER][seed % 3])
    lm, enabled = random_lighting(rng, two_side=seed % 2 == 0, local=seed % 3 == 1,
                                  phong=seed % 2 == 1, cm_mode=[None, GL_DIFFUSE][seed % 2])
    ctx.state.lighting = lm
    ctx.state.enabled.update(enabled)
    ctx.state.enabled[GL_COLOR_MATERIAL] = seed % 2 == 1
    n = 200
    batch = pipeline.Batch(GL_TRIANGLES, np.hstack([rng.normal(0, 1, (n, 3)), np.ones((n, 1))]),
                           rng.random((n, 4)), rng.normal(0, 1, (n, 3)))
    d = derive(ctx)
    stage.run(d, batch, True, False)
    front, back = batch.front, batch.back
    stage.light_reference(d, batch)
    np.testing.assert_allclose(front, batch.front, atol=1e-6)
    if lm.two_side:
        np.testing.assert_allclose(back, batch.back, atol=1e-6)
    clip = clip_direct(ctx.state.clip_from_eye, ctx.state.eye_from_object, batch.pos_obj)
    np.testing.assert_array_equal(batch.pos_clip, clip)
    np.testing.assert_array_equal(batch.codes, outcodes.outcodes(clip))
    inside = batch.codes == 0
    np.testing.assert_array_equal(batch.win[inside],
                                  viewport.to_window(clip, ctx.state.viewport, ctx.state.depth_range)[inside])


def clip_direct(clip_from_eye, eye_from_object, pos_obj):
    """Object -> clip through the combined matrix in float32, as Mesa does (its vertex stage
    multiplies by one ModelViewProjection matrix in single precision), summed left to right."""
    from softgl.vertex.transform import clip_from_object_f32
    f32 = np.float32
    mvp = clip_from_object_f32(clip_from_eye, eye_from_object)
    v = pos_obj.astype(f32)
    clip = v[:, 0:1] * mvp[:, 0] + v[:, 1:2] * mvp[:, 1]
    clip = clip + v[:, 2:3] * mvp[:, 2]
    return clip + v[:, 3:4] * mvp[:, 3]


def textured_highlight(fast_path):
    """A lit quad facing a white light, textured white under GL_SEPARATE_SPECULAR_COLOR: the
    colour sum (diffuse 1 plus the highlight) exceeds 1, and the write must clamp it."""
    ctx = softgl.Context(32, 32)
    glEnable(GL_DEPTH_TEST)
    if not fast_path:
        glEnable(GL_ALPHA_TEST)                      # GL_ALWAYS: no effect, but no fast path
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 0))
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 1)
    glShadeModel(GL_PHONG_WIN)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 np.full((2, 2, 4), 255, np.uint8))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(x, y, 0)
    glEnd()
    return ctx.image()


def test_visibility_pass_clamps_a_colour_sum_above_one():
    fast, slow = textured_highlight(True), textured_highlight(False)
    assert (slow[..., :3] == 255).all()                  # saturated everywhere
    np.testing.assert_array_equal(fast, slow)


def overlapping_spheres(wait_each):
    """Eight small lit spheres overlapping in depth, per-fragment lit; each draw's two passes
    run on the band threads while the program goes on (raster.triangles._passes_behind) -
    unless ``wait_each`` finishes every draw first."""
    from softgl import glu
    from softgl.raster import bands
    ctx = softgl.Context(96, 72)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -0.75, 0.75, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 1, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    glShadeModel(GL_PHONG_WIN)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    q = glu.gluNewQuadric()
    handed_on = 0
    for k in range(8):
        glPushMatrix()
        glTranslatef(-1.2 + 0.35 * k, 0.2 * ((-1) ** k), -4 - 0.3 * k)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2 + 0.1 * k, 0.5, 0.9 - 0.1 * k, 1))
        glu.gluSphere(q, 0.6, 16, 12)
        glPopMatrix()
        glFlush() if wait_each else None
        handed_on += isinstance(ctx.inflight, bands.Bands)
    return ctx.image(), glReadPixels(0, 0, 96, 72, GL_DEPTH_COMPONENT, GL_FLOAT), handed_on


def test_shading_passes_overlapped_with_the_next_draw_give_the_image_drawn_in_turn():
    from softgl import _parallel
    img, depth, handed_on = overlapping_spheres(False)
    ref, ref_depth, _ = overlapping_spheres(True)
    if _parallel.thread_count() > 1:
        assert handed_on >= 4                          # the passes did run on the band thread
    assert len(np.unique(img[..., :3].reshape(-1, 3), axis=0)) > 50
    np.testing.assert_array_equal(img, ref)
    np.testing.assert_array_equal(depth, ref_depth)
