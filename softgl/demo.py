"""The lecture scene: what ``softgl demo`` (and ``make demo``) renders.

Objects with specular materials on a ground plane, a positional light and a spot light, the
light positions drawn as points, planar shadows stencilled (no pixel darkened twice), blended
and kept off the ground by polygon offset, and per-fragment Phong shading by default.

The scene is written against the GL namespace it is given (softgl's or PyOpenGL's), so the tests
render it on Mesa too; ``per_fragment`` and ``specular_model`` are the two softgl extensions it
uses (with the call that leaves per-fragment mode), as replaceable hooks.
"""
import numpy as np

from .geometry import shapes
from .geometry.shadow import plane_from_point_normal, shadow_matrix

SHADINGS = ("flat", "gouraud", "phong")
SPECULARS = ("blinn", "phong")
TERMS = ("all", "ambient", "diffuse", "specular")

LIGHT0 = (2.4, 3.3, 0.6, 1.0)                       # positional, casts the shadows
LIGHT1 = (-2.3, 2.9, 1.6, 1.0)                      # spot light
SPOT_TARGET = (-0.9, 0.0, 0.9)
GROUND_Y = 0.0

_MESHES = {}


def _mesh(name):
    if name not in _MESHES:
        p, n, t = {"sphere": lambda: shapes.sphere(0.8, 40, 20),
                   "torus": lambda: shapes.torus(0.7, 0.25, 40, 20),
                   "box": lambda: shapes.box(1.1, 1.1, 1.1),
                   "ground": lambda: shapes.grid(12.0, 24, GROUND_Y)}[name]()
        _MESHES[name] = (p.astype(np.float32), n.astype(np.float32), t.reshape(-1).astype(np.uint32))
    return _MESHES[name]


# (mesh, translation, rotation (angle, axis), diffuse, specular, shininess)
OBJECTS = [
    ("sphere", (-1.2, 0.8, 0.4), (0, (0, 1, 0)), (0.80, 0.18, 0.12, 1), (0.9, 0.9, 0.9, 1), 60.0),
    ("torus", (1.3, 0.95, -0.4), (60, (1, 0, 0.3)), (0.85, 0.65, 0.15, 1), (1.0, 0.9, 0.6, 1), 25.0),
    ("box", (0.4, 0.55, 1.7), (30, (0, 1, 0)), (0.20, 0.45, 0.85, 1), (0.5, 0.5, 0.6, 1), 12.0),
]


def default_per_fragment(gl):
    gl.glShadeModel(gl.GL_PHONG_WIN)


def default_fixed_function(gl):
    gl.glShadeModel(gl.GL_SMOOTH)


def default_specular_model(gl, phong):
    gl.glLightModeli(gl.GL_LIGHT_MODEL_SPECULAR_SOFTGL,
                     gl.GL_PHONG_SOFTGL if phong else gl.GL_BLINN_SOFTGL)


def _draw_mesh(gl, name):
    draw_arrays(gl, *_mesh(name))


def draw_arrays(gl, p, n, idx):
    """Draw indexed triangles from float32 positions and normals with client arrays."""
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, p)
    gl.glNormalPointer(gl.GL_FLOAT, 0, n)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def _material(gl, diffuse, specular, shininess, terms):
    zero = (0.0, 0.0, 0.0, diffuse[3])
    ambient = diffuse if terms in ("all", "ambient") else zero
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, ambient)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, diffuse if terms in ("all", "diffuse") else zero)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, specular if terms in ("all", "specular") else zero)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shininess)


def _objects(gl, lit, terms="all", shininess=None):
    for name, t, (angle, axis), diffuse, specular, shin in OBJECTS:
        gl.glPushMatrix()
        gl.glTranslatef(*t)
        gl.glRotatef(angle, *axis)
        if lit:
            _material(gl, diffuse, specular, shin if shininess is None else shininess, terms)
        _draw_mesh(gl, name)
        gl.glPopMatrix()


def lecture_scene(gl, glu, width, height, shading="phong", specular="blinn", terms="all",
                  shininess=None, per_fragment=default_per_fragment,
                  specular_model=default_specular_model, fixed_function=default_fixed_function):
    """Render the lecture scene into the current context (viewport = the whole window)."""
    if shading not in SHADINGS or specular not in SPECULARS or terms not in TERMS:
        raise ValueError(f"shading must be one of {SHADINGS}, specular one of {SPECULARS}")
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.06, 0.07, 0.10, 1.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(38.0, width / height, 0.5, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(4.8, 3.6, 6.8, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0)

    # lights, in world coordinates (set under the view transform)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.12, 0.12, 0.14, 1.0))
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.85, 0.85, 0.80, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.02)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, LIGHT1)
    spot = np.subtract(SPOT_TARGET, LIGHT1[:3])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, tuple(spot / np.linalg.norm(spot)))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 20.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 12.0)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.9, 0.7, 0.4, 1.0))

    if shading == "flat":
        gl.glShadeModel(gl.GL_FLAT)
    elif shading == "gouraud":
        gl.glShadeModel(gl.GL_SMOOTH)
    else:
        specular_model(gl, specular == "phong")     # before per_fragment: it may read the state
        per_fragment(gl)
    if shading != "phong":
        specular_model(gl, specular == "phong")

    # 1. the ground, marking its pixels with stencil 1
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _material(gl, (0.55, 0.58, 0.62, 1.0), (0.25, 0.25, 0.25, 1.0), 8.0, terms)
    _draw_mesh(gl, "ground")
    gl.glDisable(gl.GL_STENCIL_TEST)

    # 2. the objects
    _objects(gl, True, terms, shininess)

    # 3. their shadows: flattened onto the ground from LIGHT0, blended once per pixel
    #    (stencil 1 -> 0 on first darkening), pulled in front of the ground by polygon offset
    if shading == "phong":
        fixed_function(gl)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(-1.0, -1.0)
    gl.glDisable(gl.GL_CULL_FACE)                   # the flattened mesh has both windings
    gl.glColor4f(0.0, 0.0, 0.0, 0.55)
    gl.glPushMatrix()
    gl.glMultMatrixf(shadow_matrix(plane_from_point_normal((0, GROUND_Y, 0), (0, 1, 0)), LIGHT0))
    _objects(gl, False)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_STENCIL_TEST)

    # 4. the lights themselves, as points (as the lecture draws them)
    gl.glPointSize(9.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 1.0, 0.85)
    gl.glVertex3f(*LIGHT0[:3])
    gl.glColor3f(1.0, 0.7, 0.35)
    gl.glVertex3f(*LIGHT1[:3])
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glShadeModel(gl.GL_SMOOTH)


def comparison_sheet(width=1280, height=720):
    """One labelled image of ``width`` x ``height`` with the lecture's comparisons: flat /
    Gouraud / Phong shading; Blinn and Phong highlights at several shininess values; the ambient,
    diffuse and specular terms alone.  Returns an (H, W, 4) uint8 array."""
    from PIL import Image, ImageDraw, ImageFont

    from . import Context, gl, glu

    rows = [
        [(f"{s} shading", dict(shading=s)) for s in SHADINGS],
        [(f"{m.capitalize()} n={n:g}", dict(specular=m, shininess=n))
         for n in (5, 20, 80) for m in SPECULARS],
        [(f"{t} only" if t != "all" else "all terms", dict(terms=t)) for t in TERMS],
    ]
    cols = max(len(r) for r in rows)
    label_h = max(14, height // 40)
    tile_w = max(16, width // cols)
    tile_h = max(16, (height - label_h * len(rows)) // len(rows))
    sheet = Image.new("RGBA", (width, height), (20, 22, 28, 255))
    draw = ImageDraw.Draw(sheet)
    try:
        font = ImageFont.load_default(size=max(10, label_h - 3))
    except TypeError:                                # Pillow < 10.1: fixed-size bitmap font
        font = ImageFont.load_default()
    for r, row in enumerate(rows):
        offset = (cols - len(row)) * tile_w // 2     # centre shorter rows
        for c, (label, options) in enumerate(row):
            ctx = Context(tile_w, tile_h)
            lecture_scene(gl, glu, tile_w, tile_h, **options)
            x, y = offset + c * tile_w, r * (tile_h + label_h)
            sheet.paste(Image.fromarray(ctx.image()), (x, y + label_h))
            draw.text((x + 4, y + 1), label, fill=(235, 235, 235, 255), font=font)
    return np.asarray(sheet)
