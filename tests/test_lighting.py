"""The lighting equation against values worked by hand, and the lighting calls' errors."""
import math

import numpy as np
import pytest

import softgl
from softgl import pipeline
from softgl.gl import *
from softgl.state.derived import derive
from softgl.vertex import stage


def lit(setup, pos=(0, 0, 0), normal=(0, 0, 1), color=(1, 1, 1, 1), two_side_back=False):
    """Set up state with GL calls, then light one vertex: its (front, back) colours."""
    ctx = softgl.Context(4, 4)
    glEnable(GL_LIGHTING)
    setup()
    glColor4f(*color)              # the vertex's colour is the current one (colour material)
    batch = pipeline.Batch(GL_POINTS, np.array([[*pos, 1.0]]), np.array([color], float),
                           np.array([normal], float))
    stage.light_reference(derive(ctx), batch)
    return batch.front[0], (None if batch.back is None else batch.back[0])


def black_material(face=GL_FRONT_AND_BACK):
    for p in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION):
        glMaterialfv(face, p, (0, 0, 0, 1))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))


def close(a, b):
    np.testing.assert_allclose(a, b, atol=2e-7)


def test_defaults_give_global_ambient_times_material_ambient():
    # no light enabled: 0.2 * 0.2 = 0.04; alpha is the diffuse alpha
    front, _ = lit(lambda: None)
    close(front, [0.04, 0.04, 0.04, 1.0])


def test_emission_alone():
    def setup():
        black_material()
        glMaterialfv(GL_FRONT, GL_EMISSION, (0.25, 0.5, 0.75, 1))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 0.5))
    close(lit(setup)[0], [0.25, 0.5, 0.75, 0.5])


def test_light_ambient_alone_is_scaled_by_material_ambient():
    def setup():
        black_material()
        glEnable(GL_LIGHT1)
        glLightfv(GL_LIGHT1, GL_AMBIENT, (0.5, 0.4, 0.2, 1))
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.5, 1.0, 0.5, 1))
    close(lit(setup)[0], [0.25, 0.4, 0.1, 1])


def test_diffuse_is_lambert():
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, math.sin(math.radians(60)), 0.5, 0))  # 60 deg off n
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.6, 0.4, 1))
    close(lit(setup)[0], [0.4, 0.3, 0.2, 1])


def test_specular_blinn_uses_the_normalised_half_vector():
    # L at 60 deg from n in the yz plane, infinite viewer (0,0,1): H is 30 deg from n
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, math.sin(math.radians(60)), 0.5, 0))
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 4)
    expected = math.cos(math.radians(30)) ** 4
    close(lit(setup)[0], [expected] * 3 + [1])


def test_specular_phong_uses_the_reflected_vector():
    # R = 2 (n.L) n - L is 60 deg on the other side of n: R.V = cos 60
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, math.sin(math.radians(60)), 0.5, 0))
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 3)
        glLightModeli(GL_LIGHT_MODEL_SPECULAR_SOFTGL, GL_PHONG_SOFTGL)
    close(lit(setup)[0], [0.125] * 3 + [1])
    assert glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_SOFTGL) == GL_PHONG_SOFTGL


def test_no_highlight_when_the_light_is_behind():
    # n.L < 0 but n.H > 0: f_i = 0 removes the specular term; shininess 0 would give x^0 = 1
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 1, -0.2, 0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 0)
    close(lit(setup)[0], [0, 0, 0, 1])


def test_shininess_zero_gives_full_specular_when_facing():
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 1, 0.01, 0))
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    close(lit(setup)[0], [0.5, 0.5, 0.5, 1])


def test_attenuation():
    # light 2 units above the vertex: 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 2, 1))
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5)
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25)
        glLightfv(GL_LIGHT0, GL_AMBIENT, (0.3, 0.3, 0.3, 1))
        glMaterialfv(GL_FRONT, GL_AMBIENT, (1, 1, 1, 1))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.6, 0.6, 0.6, 1))
    v = (0.3 + 0.6) / 3                                  # ambient and diffuse both attenuated
    close(lit(setup)[0], [v, v, v, 1])


@pytest.mark.parametrize("angle, inside", [(29.0, True), (31.0, False)])
def test_spot_cone_edge_and_exponent(angle, inside):
    # the spot points straight down the -z axis from z = 1; the vertex sits `angle` off axis
    x = math.tan(math.radians(angle))

    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 1))
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0, 0, -1))
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30)
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2)
        glLightfv(GL_LIGHT0, GL_AMBIENT, (1, 1, 1, 1))
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
        glMaterialfv(GL_FRONT, GL_AMBIENT, (1, 1, 1, 1))
    v = math.cos(math.radians(angle)) ** 2 if inside else 0.0   # the spot scales ambient too
    close(lit(setup, pos=(x, 0, 0))[0], [v, v, v, 1])


def test_local_viewer_changes_the_half_vector():
    # vertex at (1, 0, -1), light straight above it along +z (directional), viewer at origin
    def setup(local):
        def s():
            black_material()
            glEnable(GL_LIGHT0)
            glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 0))
            glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
            glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
            glMaterialf(GL_FRONT, GL_SHININESS, 1)
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local)
        return s
    close(lit(setup(GL_FALSE), pos=(1, 0, -1))[0], [1, 1, 1, 1])      # H = n
    # local: V = normalize(-1, 0, 1), H = normalize(L + V) -> n.H = cos(22.5 deg)
    c = math.cos(math.radians(22.5))
    close(lit(setup(GL_TRUE), pos=(1, 0, -1))[0], [c, c, c, 1])


def test_two_sided_uses_the_back_material_and_the_negated_normal():
    def setup():
        black_material()
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, -1, 0))           # behind the front face
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0, 0.5, 0, 0.25))
    front, back = lit(setup)
    close(front, [0, 0, 0, 1])
    close(back, [0, 0.5, 0, 0.25])


def test_color_material_replaces_the_named_property():
    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glColorMaterial(GL_FRONT, GL_DIFFUSE)
        glEnable(GL_COLOR_MATERIAL)
    close(lit(setup, color=(0.2, 0.4, 0.6, 0.8))[0], [0.2, 0.4, 0.6, 0.8])
    # the material tracks the current colour, and keeps it once GL_COLOR_MATERIAL is off
    glColor4f(0.1, 0.2, 0.3, 0.4)
    glDisable(GL_COLOR_MATERIAL)
    glColor4f(1, 1, 1, 1)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.1, 0.2, 0.3, 0.4])


@pytest.mark.parametrize("mode, scale, axis, expected", [
    (None, (2, 2, 2), 2, 0.5),                 # the normal shrinks with the inverse transpose
    (GL_RESCALE_NORMAL, (2, 2, 2), 2, 1.0),    # rescale undoes a uniform scale
    (GL_NORMALIZE, (2, 2, 2), 2, 1.0),
    (None, (4, 1, 1), 0, 0.25),
    (GL_RESCALE_NORMAL, (4, 1, 1), 0, 0.25),   # rescale uses the inverse's third row: factor 1
    (GL_NORMALIZE, (4, 1, 1), 0, 1.0),         # normalize fixes any scale
    (GL_RESCALE_NORMAL, (1, 1, 4), 2, 1.0),    # ... and rescale this one: factor 4
])
def test_normal_treatments(mode, scale, axis, expected):
    # white diffuse light along the normal's axis: the colour is |n_eye| (clamped)
    n = [0.0, 0.0, 0.0]
    n[axis] = 1.0

    def setup():
        black_material()
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, n + [0.0])
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
        glScalef(*scale)
        if mode is not None:
            glEnable(mode)
    v = min(expected, 1.0)
    close(lit(setup, normal=n)[0], [v, v, v, 1])


def test_light_position_uses_the_modelview_of_the_call():
    softgl.Context(2, 2)
    glTranslatef(1, 2, 3)
    glRotatef(90, 0, 0, 1)
    glLightfv(GL_LIGHT3, GL_POSITION, (1, 0, 0, 1))
    glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, (1, 0, 0))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT3, GL_POSITION), [1, 3, 3, 1], atol=1e-6)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION), [0, 1, 0], atol=1e-6)


@pytest.mark.parametrize("call", [
    (glLightf, GL_LIGHT0, GL_SPOT_CUTOFF, 91), (glLightf, GL_LIGHT0, GL_SPOT_CUTOFF, -1),
    (glLightf, GL_LIGHT0, GL_SPOT_EXPONENT, 129), (glLightf, GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.5),
    (glMaterialf, GL_FRONT, GL_SHININESS, 128.5), (glMaterialf, GL_BACK, GL_SHININESS, -1),
])
def test_out_of_range_values_are_invalid_value_and_change_nothing(ctx, call):
    fn, target, pname, value = call
    get = glGetLightfv if fn is glLightf else glGetMaterialfv
    before = np.copy(get(target, pname))
    with pytest.raises(softgl.GLError) as e:
        fn(target, pname, value)
    assert e.value.err == GL_INVALID_VALUE
    np.testing.assert_array_equal(get(target, pname), before)


def test_spot_cutoff_180_is_valid(ctx):
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90)
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180)
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 180


def test_bad_enums(ctx):
    for call in ((glLightf, GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10), (glLightf, GL_LIGHT0, GL_AMBIENT, 1),
                 (glLightfv, GL_LIGHT0, GL_SHININESS, (1,)), (glMaterialfv, GL_LEFT, GL_AMBIENT, (1, 1, 1, 1)),
                 (glGetMaterialfv, GL_FRONT_AND_BACK, GL_AMBIENT), (glColorMaterial, GL_FRONT, GL_POSITION),
                 (glLightModeli, GL_LIGHT_MODEL_SPECULAR_SOFTGL, GL_LESS)):
        with pytest.raises(softgl.GLError) as e:
            call[0](*call[1:])
        assert e.value.err == GL_INVALID_ENUM, call


def test_glmaterial_between_begin_end_applies_to_following_vertices(ctx):
    glBegin(GL_POINTS)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))      # allowed
    with pytest.raises(softgl.GLError) as e:
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 0, 0, 1))          # not allowed
    assert e.value.err == GL_INVALID_OPERATION
    with pytest.raises(softgl.GLError) as e:
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
    assert e.value.err == GL_INVALID_OPERATION
    glEnd()
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.5, 0.5, 0.5, 1])
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [1, 1, 1, 1])


def test_material_changes_inside_begin_end_are_per_vertex():
    ctx = softgl.Context(3, 1)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 3, 0, 1, -1, 1)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (1, 1, 1, 1))
    glBegin(GL_POINTS)
    for x, amb in ((0.5, (1, 0, 0, 1)), (1.5, (0, 1, 0, 1)), (2.5, (0, 0, 1, 1))):
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb)
        glVertex2f(x, 0.5)
    glEnd()
    np.testing.assert_array_equal(ctx.image()[0, :, :3], [[255, 0, 0], [0, 255, 0], [0, 0, 255]])
