"""softgl.lab: the lighting lecture as a live notebook widget.

    from softgl.lab import Lab
    Lab()                        # in a Jupyter cell: the image and its controls
    Lab(mesh="bunny.ply")        # a loaded mesh among the objects

Sliders and pickers for the light (position, positional or directional, colour, attenuation, spot
direction, cutoff and exponent), a second light, the material (ambient, diffuse, specular,
emission, shininess), flat / Gouraud / Phong shading (GL_PHONG_WIN) and the Blinn / Phong
highlight (GL_LIGHT_MODEL_SPECULAR_SOFTGL), GL_NORMALIZE (with an object scale to show what it
repairs), two-sided lighting (with a cut-away to show the inside), planar shadows, and the
object.  Every change redraws the 640x360 image; the time it took is shown under it.

The scene is ``lab_scene``, written against the GL namespace it is given (as softgl.demo is), so
the tests render it on Mesa too.  ``explain``: a function ``explain(lab) -> {label: (H, W, 4)
uint8 image}`` whose images are shown in a row under the main one after every redraw: the hook
for the term images of ``softgl explain`` (``lab.render(**overrides)`` renders the scene with
some parameters changed, for such a function's use).
"""
import io
import time

import numpy as np
from PIL import Image, ImageColor

from . import Context, plane_from_point_normal, shadow_matrix
from . import gl as _gl
from . import glu as _glu
from . import glut as _glut
from . import mesh as _mesh

try:
    import ipywidgets as widgets
except ImportError as e:                               # softgl's notebook extra
    raise ImportError("softgl.lab needs ipywidgets: pip install 'softgl[notebook]'"
                      " (or pip install ipywidgets)") from e

OBJECTS = ("sphere", "teapot", "torus")
SHADINGS = ("flat", "gouraud", "phong")
HIGHLIGHTS = ("blinn", "phong")
GROUND_Y = -1.0
LIGHT2 = (-3.0, 2.5, 2.0, 1.0)                         # the second light: warm, from the left

DEFAULTS = {
    "object": "sphere", "turn": 20.0, "scale": 1.0,
    "light_x": 2.0, "light_y": 3.0, "light_z": 2.0, "light_w": 1.0,
    "light_color": "#ffffff", "light_ambient": "#0d0d0d",
    "constant": 1.0, "linear": 0.0, "quadratic": 0.0,
    "spot": False, "spot_x": -0.5, "spot_y": -0.75, "spot_z": -0.5,
    "spot_cutoff": 25.0, "spot_exponent": 8.0,
    "light2": False,
    "ambient": "#33261a", "diffuse": "#cc6633", "specular": "#e6e6e6", "emission": "#000000",
    "shininess": 40.0,
    "shading": "phong", "highlight": "blinn",
    "normalize": True, "two_sided": False, "cutaway": False, "shadows": True,
}


def rgba(colour, alpha=1.0):
    """'#rrggbb' (or a CSS colour name the picker gives) -> (r, g, b, alpha) in 0..1."""
    r, g, b = ImageColor.getrgb(colour)[:3]
    return (r / 255.0, g / 255.0, b / 255.0, alpha)


def _ground(n=16):
    s = np.linspace(-4.0, 4.0, 2 * n + 1, dtype=np.float32)
    gx, gz = np.meshgrid(s, s)
    p = np.stack([gx, np.full_like(gx, GROUND_Y), gz], axis=-1).reshape(-1, 3)
    k = 2 * n + 1
    i, j = np.meshgrid(np.arange(2 * n), np.arange(2 * n), indexing="ij")
    a = (i * k + j).reshape(-1)
    idx = np.stack([a, a + k, a + k + 1, a, a + k + 1, a + 1], axis=1).reshape(-1, 3)
    return _mesh.Mesh(p, np.tile(np.float32([0, 1, 0]), (len(p), 1)), idx.astype(np.uint32),
                      name="ground")


GROUND = _ground()


def _per_fragment(gl):
    gl.glShadeModel(gl.GL_PHONG_WIN)


def _fixed_function(gl):
    gl.glShadeModel(gl.GL_SMOOTH)


def _specular_model(gl, phong):
    gl.glLightModeli(gl.GL_LIGHT_MODEL_SPECULAR_SOFTGL,
                     gl.GL_PHONG_SOFTGL if phong else gl.GL_BLINN_SOFTGL)


def lab_scene(gl, glu, p, width, height, draw_object, per_fragment=_per_fragment,
              fixed_function=_fixed_function, specular_model=_specular_model):
    """Render the lab's scene for the parameters ``p`` (DEFAULTS' keys) into the current
    context; ``draw_object(gl)`` draws the object, about the size of a unit sphere."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.09, 0.10, 0.13, 1.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_CULL_FACE)                       # the cut-away shows the back faces
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, width / height, 0.5, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 2.0, 6.0, 0.0, -0.2, 0.0, 0.0, 1.0, 0.0)

    # the lights, in world coordinates (set under the view transform)
    light = (p["light_x"], p["light_y"], p["light_z"], p["light_w"])
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if p["two_sided"] else gl.GL_FALSE)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, rgba(p["light_ambient"]))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, rgba(p["light_color"]))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, rgba(p["light_color"]))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, p["constant"])
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, p["linear"])
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, p["quadratic"])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (p["spot_x"], p["spot_y"], p["spot_z"]))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, p["spot_cutoff"] if p["spot"] else 180.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, p["spot_exponent"])
    if p["light2"]:
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, LIGHT2)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.55, 0.4, 0.25, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.55, 0.4, 0.25, 1.0))
    else:
        gl.glDisable(gl.GL_LIGHT1)
    (gl.glEnable if p["normalize"] else gl.glDisable)(gl.GL_NORMALIZE)

    def material(ambient, diffuse, specular, emission, shininess):
        face = gl.GL_FRONT_AND_BACK
        gl.glMaterialfv(face, gl.GL_AMBIENT, ambient)
        gl.glMaterialfv(face, gl.GL_DIFFUSE, diffuse)
        gl.glMaterialfv(face, gl.GL_SPECULAR, specular)
        gl.glMaterialfv(face, gl.GL_EMISSION, emission)
        gl.glMaterialf(face, gl.GL_SHININESS, shininess)

    def placed(draw):
        gl.glPushMatrix()
        gl.glRotatef(p["turn"], 0.0, 1.0, 0.0)
        gl.glScalef(p["scale"], p["scale"], p["scale"])   # scales the normals too: GL_NORMALIZE
        draw(gl)
        gl.glPopMatrix()

    specular_model(gl, p["highlight"] == "phong")
    gl.glShadeModel(gl.GL_FLAT if p["shading"] == "flat" else gl.GL_SMOOTH)
    if p["shading"] == "phong":
        per_fragment(gl)

    # 1. the ground (marking its pixels with stencil 1 for the shadow)
    if p["shadows"]:
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    material((0.25, 0.25, 0.25, 1), (0.55, 0.56, 0.58, 1), (0.1, 0.1, 0.1, 1), (0, 0, 0, 1), 8.0)
    _mesh.draw(GROUND, True, gl)
    gl.glDisable(gl.GL_STENCIL_TEST)

    # 2. the object, cut open towards the viewer by a clip plane (in world coordinates, set
    #    under the view transform) when asked
    material(rgba(p["ambient"]), rgba(p["diffuse"]), rgba(p["specular"]), rgba(p["emission"]),
             p["shininess"])
    if p["cutaway"]:
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, 0.0, -1.0, 0.15))   # keeps z <= 0.15
        gl.glEnable(gl.GL_CLIP_PLANE0)
    placed(draw_object)
    if p["shading"] == "phong":
        fixed_function(gl)

    # 3. the shadow: the object flattened onto the ground from light 0, darkening each ground
    #    pixel once (stencil 1 -> 0), pulled in front of the ground by polygon offset
    gl.glDisable(gl.GL_LIGHTING)
    if p["shadows"]:
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(-1.0, -1.0)
        gl.glColor4f(0.0, 0.0, 0.0, 0.5)
        gl.glPushMatrix()
        gl.glMultMatrixf(shadow_matrix(plane_from_point_normal((0, GROUND_Y, 0), (0, 1, 0)), light))
        placed(draw_object)
        gl.glPopMatrix()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glDisable(gl.GL_CLIP_PLANE0)

    # 4. the light (a positional one) as a point, and its spot direction as a line
    if p["light_w"] != 0:
        gl.glPointSize(8.0)
        gl.glColor3f(*rgba(p["light_color"])[:3])
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(*light[:3])
        gl.glEnd()
        gl.glPointSize(1.0)
        if p["spot"]:
            d = np.array([p["spot_x"], p["spot_y"], p["spot_z"]], dtype=np.float64)
            d = d / max(np.linalg.norm(d), 1e-9)
            gl.glBegin(gl.GL_LINES)
            gl.glVertex3f(*light[:3])
            gl.glVertex3f(*(np.array(light[:3]) + 0.8 * d))
            gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)


def _slider(lo, hi, step, description, value):
    return widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                               continuous_update=True, readout_format=".2f",
                               style={"description_width": "7em"})


class Lab:
    """The lighting lab: ``lab.widget`` (shown when the Lab is the value of a cell),
    ``lab.controls`` (name -> widget; setting a widget's value redraws), ``lab.params`` (the
    current values), ``lab.context`` (the softgl context drawn into), ``lab.redraw()`` (returns
    the milliseconds it took; ``lab.last_ms``)."""

    def __init__(self, width=640, height=360, mesh=None, explain=None, image_format="png"):
        if image_format not in ("jpeg", "png"):
            raise ValueError(f"image_format must be 'jpeg' or 'png', got {image_format!r}")
        self.width, self.height = int(width), int(height)
        self.context = Context(self.width, self.height)
        self.explain = explain
        self.image_format = image_format
        self.mesh = None
        objects = list(OBJECTS)
        if mesh is not None:
            self.mesh = mesh if isinstance(mesh, _mesh.Mesh) else _mesh.load(mesh)
            objects.append(self.mesh.name or "mesh")
        self._objects = objects
        self.params = dict(DEFAULTS)
        self.last_ms = None
        self.controls = self._make_controls()
        self.image = widgets.Image(format=image_format, width=self.width, height=self.height)
        self.terms = widgets.HBox([])
        self.status = widgets.Label()
        for name, w in self.controls.items():
            w.observe(self._changed, names="value")
        self.widget = widgets.HBox([widgets.VBox([self.image, self.terms, self.status]),
                                    self._layout()])
        self.redraw()

    # --- the controls ---
    def _make_controls(self):
        p = self.params
        c = {
            "object": widgets.Dropdown(options=self._objects, value=p["object"],
                                       description="object"),
            "turn": _slider(-180, 180, 1, "turn", p["turn"]),
            "scale": _slider(0.3, 2.0, 0.05, "scale", p["scale"]),
            "light_x": _slider(-5, 5, 0.1, "x", p["light_x"]),
            "light_y": _slider(-5, 5, 0.1, "y", p["light_y"]),
            "light_z": _slider(-5, 5, 0.1, "z", p["light_z"]),
            "light_w": widgets.ToggleButtons(options=[("positional", 1.0), ("directional", 0.0)],
                                             value=p["light_w"], description="w"),
            "light_color": widgets.ColorPicker(value=p["light_color"], description="colour"),
            "light_ambient": widgets.ColorPicker(value=p["light_ambient"], description="ambient"),
            "constant": _slider(0, 2, 0.05, "constant", p["constant"]),
            "linear": _slider(0, 1, 0.01, "linear", p["linear"]),
            "quadratic": _slider(0, 1, 0.01, "quadratic", p["quadratic"]),
            "spot": widgets.Checkbox(value=p["spot"], description="spot light"),
            "spot_x": _slider(-1, 1, 0.05, "direction x", p["spot_x"]),
            "spot_y": _slider(-1, 1, 0.05, "direction y", p["spot_y"]),
            "spot_z": _slider(-1, 1, 0.05, "direction z", p["spot_z"]),
            "spot_cutoff": _slider(0, 90, 1, "cutoff", p["spot_cutoff"]),
            "spot_exponent": _slider(0, 128, 1, "exponent", p["spot_exponent"]),
            "light2": widgets.Checkbox(value=p["light2"], description="second light"),
            "ambient": widgets.ColorPicker(value=p["ambient"], description="ambient"),
            "diffuse": widgets.ColorPicker(value=p["diffuse"], description="diffuse"),
            "specular": widgets.ColorPicker(value=p["specular"], description="specular"),
            "emission": widgets.ColorPicker(value=p["emission"], description="emission"),
            "shininess": _slider(0, 128, 1, "shininess", p["shininess"]),
            "shading": widgets.ToggleButtons(options=list(SHADINGS), value=p["shading"],
                                             description="shading"),
            "highlight": widgets.ToggleButtons(options=list(HIGHLIGHTS), value=p["highlight"],
                                               description="highlight"),
            "normalize": widgets.Checkbox(value=p["normalize"], description="GL_NORMALIZE"),
            "two_sided": widgets.Checkbox(value=p["two_sided"], description="two-sided"),
            "cutaway": widgets.Checkbox(value=p["cutaway"], description="cut away"),
            "shadows": widgets.Checkbox(value=p["shadows"], description="planar shadow"),
        }
        return c

    def _layout(self):
        c = self.controls

        def box(*names):
            return widgets.VBox([c[n] for n in names])
        tabs = widgets.Tab(children=[
            box("light_x", "light_y", "light_z", "light_w", "light_color", "light_ambient",
                "light2"),
            box("constant", "linear", "quadratic", "spot", "spot_x", "spot_y", "spot_z",
                "spot_cutoff", "spot_exponent"),
            box("ambient", "diffuse", "specular", "emission", "shininess"),
            box("shading", "highlight", "normalize", "two_sided", "shadows"),
            box("object", "turn", "scale", "cutaway"),
        ])
        for i, title in enumerate(("light", "attenuation & spot", "material", "shading",
                                   "object")):
            tabs.set_title(i, title)
        return tabs

    def _changed(self, change):
        name = next(n for n, w in self.controls.items() if w is change["owner"])
        self.params[name] = change["new"]
        self.redraw()

    # --- drawing ---
    def _draw_object(self, gl):
        name = self.params["object"]
        if name == "sphere":
            _glut.glutSolidSphere(1.0, 48, 24)
        elif name == "teapot":
            _glut.glutSolidTeapot(0.8)
        elif name == "torus":
            _glut.glutSolidTorus(0.3, 0.75, 32, 48)
        else:                                            # the loaded mesh, in a unit sphere
            centre, radius = self.mesh.bounding_sphere()
            gl.glPushMatrix()
            gl.glScalef(1.0 / radius, 1.0 / radius, 1.0 / radius)
            gl.glTranslatef(*(-centre))
            _mesh.draw(self.mesh, self.params["shading"] != "flat", gl)
            gl.glPopMatrix()

    def render(self, **overrides):
        """The scene for the current parameters (with ``overrides``) as an (H, W, 4) uint8
        array; the lab's context stays current."""
        unknown = set(overrides) - set(DEFAULTS)
        if unknown:
            raise KeyError(f"unknown lab parameters: {', '.join(sorted(unknown))}")
        saved = self.params
        self.params = {**saved, **overrides}
        try:
            self.context.make_current()
            lab_scene(_gl, _glu, self.params, self.width, self.height, self._draw_object)
            _gl.glFinish()
            return self.context.image()
        finally:
            self.params = saved

    def _encode(self, image):
        buf = io.BytesIO()
        rgb = Image.fromarray(np.ascontiguousarray(image[..., :3]))
        if self.image_format == "jpeg":
            rgb.save(buf, format="JPEG", quality=92)
        else:
            rgb.save(buf, format="PNG", compress_level=1)
        return buf.getvalue()

    def redraw(self):
        """Render, encode and show the image (and the explain hook's images); returns the
        milliseconds it took."""
        start = time.perf_counter()
        self.image.value = self._encode(self.render())
        self.last_ms = (time.perf_counter() - start) * 1000
        if self.explain is not None:
            images = self.explain(self)
            self.terms.children = [widgets.VBox([
                widgets.Image(value=self._encode(img), format=self.image_format,
                              width=img.shape[1], height=img.shape[0]),
                widgets.Label(label)]) for label, img in images.items()]
        self.status.value = f"redraw {self.last_ms:.0f} ms ({self.width}x{self.height})"
        return self.last_ms

    def _repr_mimebundle_(self, **kwargs):            # a Lab as a cell's value shows its widget
        return self.widget._repr_mimebundle_(**kwargs)
