"""softgl.lab: every control, set as a notebook user sets it (the widget's value), redraws the
image and sets the GL state it names; the redraw time at 640x360; the scene against Mesa; the
explain hook."""
import io
import os
import statistics

import numpy as np
import pytest
from PIL import Image

from softgl import gl, lab as lab_module, mesh
from softgl.lab import DEFAULTS, Lab, lab_scene
from tests import reference

DATA = os.path.join(os.path.dirname(__file__), "data")


@pytest.fixture(scope="module")
def lab():
    return Lab(mesh=os.path.join(DATA, "torus.ply"))


@pytest.fixture(autouse=True)
def defaults(lab):
    yield
    for name, value in DEFAULTS.items():          # every test starts from the defaults
        lab.controls[name].value = value


def shown(lab):
    with Image.open(io.BytesIO(lab.image.value)) as im:
        return np.asarray(im.convert("RGB"))


def light(name):
    return tuple(np.round(np.atleast_1d(gl.glGetLightfv(gl.GL_LIGHT0, name)), 5))


def front(name):
    return tuple(np.round(np.atleast_1d(gl.glGetMaterialfv(gl.GL_FRONT, name)), 5))


# control, value, the GL state it must leave (None: only the picture is checked)
CONTROLS = [
    ("light_x", -3.0, None), ("light_y", 1.5, None), ("light_z", -1.0, None),
    ("light_w", 0.0, None),
    ("light_color", "#ff0000", lambda: light(gl.GL_DIFFUSE) == (1, 0, 0, 1) ==
     light(gl.GL_SPECULAR)),
    ("light_ambient", "#808080", lambda: light(gl.GL_AMBIENT) == (0.50196, 0.50196, 0.50196, 1)),
    ("constant", 1.8, lambda: light(gl.GL_CONSTANT_ATTENUATION) == (np.float32(1.8),)),
    ("linear", 0.3, lambda: light(gl.GL_LINEAR_ATTENUATION) == (np.float32(0.3),)),
    ("quadratic", 0.2, lambda: light(gl.GL_QUADRATIC_ATTENUATION) == (np.float32(0.2),)),
    ("spot", True, lambda: light(gl.GL_SPOT_CUTOFF) == (25.0,)),
    ("light2", True, lambda: gl.glIsEnabled(gl.GL_LIGHT1)),
    ("ambient", "#ffffff", lambda: front(gl.GL_AMBIENT) == (1, 1, 1, 1)),
    ("diffuse", "#00ff00", lambda: front(gl.GL_DIFFUSE) == (0, 1, 0, 1)),
    ("specular", "#000000", lambda: front(gl.GL_SPECULAR) == (0, 0, 0, 1)),
    ("emission", "#404040", lambda: front(gl.GL_EMISSION) == (0.25098, 0.25098, 0.25098, 1)),
    ("shininess", 5.0, lambda: front(gl.GL_SHININESS) == (5.0,)),
    ("shading", "flat", lambda: gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_FLAT),
    ("shading", "gouraud", lambda: gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH),
    ("highlight", "phong", lambda: gl.glGetIntegerv(gl.GL_LIGHT_MODEL_SPECULAR_SOFTGL) ==
     gl.GL_PHONG_SOFTGL),
    ("scale", 1.5, None),
    ("shadows", False, None),
    ("cutaway", True, None),
    ("object", "teapot", None), ("object", "torus", None), ("object", "torus.ply", None),
]


@pytest.mark.parametrize("name, value, state", CONTROLS, ids=[f"{c[0]}={c[1]}" for c in CONTROLS])
def test_setting_a_control_redraws_and_sets_its_state(lab, name, value, state):
    before = shown(lab)
    lab.controls[name].value = value                  # what the widget does when it is moved
    assert lab.params[name] == value
    after = shown(lab)
    assert (np.abs(after.astype(int) - before).max(axis=2) > 8).mean() > 0.001, \
        f"{name}={value!r} did not change the picture"
    lab.context.make_current()
    if state is not None:
        assert state(), f"{name}={value!r} did not reach the GL state"
    assert lab.status.value.startswith("redraw ")


def test_spot_controls_and_normalize_and_two_sided(lab):
    lab.controls["spot"].value = True
    for name, value, query in (("spot_cutoff", 12.0, gl.GL_SPOT_CUTOFF),
                               ("spot_exponent", 60.0, gl.GL_SPOT_EXPONENT)):
        before = shown(lab)
        lab.controls[name].value = value
        lab.context.make_current()
        assert light(query) == (value,)
        assert not np.array_equal(before, shown(lab))
    before = shown(lab)
    lab.controls["spot_y"].value = -0.2                # the cone swings towards the horizon
    assert not np.array_equal(before, shown(lab))
    # GL_NORMALIZE: with the object scaled, normals are rescaled only when it is on (per
    # vertex: the per-fragment path normalises the interpolated normal whatever the state)
    lab.controls["spot"].value = False
    lab.controls["shading"].value = "gouraud"
    lab.controls["scale"].value = 0.6
    on = shown(lab)
    lab.controls["normalize"].value = False
    lab.context.make_current()
    assert not gl.glIsEnabled(gl.GL_NORMALIZE)
    assert not np.array_equal(on, shown(lab))
    # the turn (of a teapot: a sphere looks the same turned)
    lab.controls["object"].value = "teapot"
    before = shown(lab)
    lab.controls["turn"].value = 90.0
    assert not np.array_equal(before, shown(lab))
    lab.controls["object"].value = "sphere"
    # two-sided lighting shows in the cut-away's inside
    lab.controls["cutaway"].value = True
    one = shown(lab)
    lab.controls["two_sided"].value = True
    lab.context.make_current()
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    assert not np.array_equal(one, shown(lab))


def test_each_shading_model_redraws_and_reports_its_time(lab):
    """The redraw time is measured by the lab (and reported in the README from the benchmark
    suite's figures), never asserted here: the suite shares its cores."""
    assert (lab.width, lab.height) == (640, 360)
    images = []
    for shading in ("flat", "gouraud", "phong"):
        lab.controls["shading"].value = shading
        ms = lab.redraw()
        assert ms > 0
        images.append(shown(lab))
    assert not np.array_equal(images[0], images[1]) and not np.array_equal(images[1], images[2])


@pytest.mark.parametrize("changes", [
    {}, {"shading": "gouraud", "spot": True, "light2": True},
    {"shading": "flat", "light_w": 0.0, "shadows": False},
    {"shading": "phong", "highlight": "phong", "spot": True, "spot_exponent": 2.0,
     "light2": True, "linear": 0.2},
    # (the cut-away per vertex only: the GLSL program that is Mesa's per-fragment reference
    # writes no gl_ClipVertex, so Mesa clips everything it draws while a clip plane is on)
    {"shading": "gouraud", "cutaway": True, "two_sided": True, "emission": "#202020"},
], ids=["defaults", "spot+second", "flat-directional", "phong-highlight-spot", "cutaway-two-sided"])
def test_lab_scene_matches_mesa(mesa, tmp_path, changes):
    ico = mesh.load(os.path.join(DATA, "icosphere.obj"))
    p = {**DEFAULTS, **changes}

    def scene(GL, GLU, w, h):
        lab_scene(GL, GLU, p, w, h, lambda g: mesh.draw(ico, p["shading"] != "flat", g),
                  per_fragment=reference.per_fragment, fixed_function=reference.fixed_function,
                  specular_model=reference.specular_model)

    w, h = 256, 144
    ref = reference.render_mesa(scene, w, h)
    out = reference.render_softgl(scene, w, h)
    assert len(np.unique(out[..., :3].reshape(-1, 3), axis=0)) > 20      # a lit scene, not blank
    ok, frac, mean = reference.compare(ref, out)
    if not ok:
        reference.save_diff(str(tmp_path / "lab"), ref, out)
    assert ok, f"{frac:.2%} of pixels off, mean {mean:.3f}/255 (see {tmp_path})"


def test_explain_hook_shows_a_row_of_term_images():
    black = "#000000"

    def terms(lab):
        return {"ambient": lab.render(diffuse=black, specular=black),
                "diffuse": lab.render(ambient=black, specular=black),
                "specular": lab.render(ambient=black, diffuse=black)}
    lab = Lab(160, 90, explain=terms)
    labels = [box.children[1].value for box in lab.terms.children]
    assert labels == ["ambient", "diffuse", "specular"]
    images = [np.asarray(Image.open(io.BytesIO(box.children[0].value)).convert("RGB"))
              for box in lab.terms.children]
    full = shown(lab).astype(int)
    assert all(im.shape == (90, 160, 3) for im in images)
    assert (sum(im.astype(int) for im in images) >= full - 12).all()   # the sum is the whole
    assert not np.array_equal(images[0], images[1])
    lab.controls["diffuse"].value = "#0000ff"
    assert not np.array_equal(images[1], np.asarray(Image.open(io.BytesIO(
        lab.terms.children[1].children[0].value)).convert("RGB")))     # redrawn with the lab


def test_lab_shows_as_a_widget_and_rejects_unknown_parameters(lab):
    bundle = lab._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    with pytest.raises(KeyError, match="unknown lab parameters: colour"):
        lab.render(colour="#fff")
    assert lab_module.rgba("#ff8000") == (1.0, 128 / 255, 0.0, 1.0)
