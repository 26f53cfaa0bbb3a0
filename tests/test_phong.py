"""Per-fragment shading: the Numba equation against the NumPy per-vertex one (its oracle), and
the visibility-pass fast path against the single pass."""
import numpy as np
import pytest

import softgl
from softgl import constants as C
from softgl.fragment import _shading, shading
from softgl.gl import *
from softgl.state.lighting import Lighting
from softgl.vertex import lighting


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
    lights = lighting.PackedLights(lm, enabled)
    mats = []
    for m, bit in ((lm.front, C.GL_FRONT), (lm.back, C.GL_BACK)):
        arr = lighting.material_arrays(m, [], n, bit)
        if cm is not None:
            arr = lighting.apply_color_material(arr, color, lm, bit)
        mats.append(arr)
    front, back = lighting.light_vertices(pos, normal, mats[0], mats[1], lights)

    packed, count, material, model = shading.pack(lm, lights, (lm.front, lm.back))
    model[7], model[8] = shading.color_material_bits(lm, cm is not None)
    out = np.empty(4)
    for i in range(n):
        for is_back, expected in ((False, front[i]), (True, back[i])):
            _shading.shade(*pos[i, :3], *normal[i], *color[i], is_back, packed, count, material,
                           model, out, True)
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
