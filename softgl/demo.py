"""The lecture scene: what ``softgl demo`` (and ``make demo``) renders.

Objects with specular materials on a ground plane, a positional light and a spot light, the
light positions drawn as points, planar shadows stencilled (no pixel darkened twice), blended
and kept off the ground by polygon offset, and per-fragment Phong shading by default.  The
ground is tiled with a mipmapped texture (trilinear filtering and GL_MODULATE by default; the
filter and environment mode are options, and ``softgl demo --compare`` shows them side by side).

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
FILTERS = ("trilinear", "linear", "nearest", "none")    # the ground's texture ("none": untextured)
ENVS = ("modulate", "decal", "replace")
TEXTURE_SIZE = 64                                   # texels; levels 64x64 down to 1x1
TEXTURE_REPEAT = 3.0                                # world units per repeat of the texture

LIGHT0 = (2.4, 3.3, 0.6, 1.0)                       # positional, casts the shadows
LIGHT1 = (-2.3, 2.9, 1.6, 1.0)                      # spot light
SPOT_TARGET = (-0.9, 0.0, 0.9)
GROUND_Y = 0.0

_MESHES = {}


def ground_levels(size=TEXTURE_SIZE):
    """The ground's texture, every mipmap level: a list of (n, n, 4) uint8 RGBA images from
    size x size down to 1x1.  Level 0 is 4 x 4 stone tiles with a fine grain, the grout between
    them alpha 0.25 (GL_DECAL shows the lit ground there); each further level the 2 x 2 box
    average of the one above, rounded."""
    n = size // 4                                    # texels per tile
    rng = np.random.default_rng(7)
    shade = rng.uniform(0.75, 1.0, (4, 4))           # one shade per tile
    ij = np.arange(size)
    tile = shade[(ij // n)[:, None], (ij // n)[None, :]]
    grain = rng.uniform(0.85, 1.0, (size, size))
    base = np.array([225.0, 205.0, 170.0])           # sandstone
    rgb = base * (tile * grain)[..., None]
    grout = ((ij % n) < 2)[:, None] | ((ij % n) < 2)[None, :]
    rgb[grout] = (70.0, 66.0, 62.0)
    alpha = np.where(grout, 64.0, 255.0)[..., None]
    img = np.rint(np.concatenate([rgb, alpha], -1)).astype(np.uint8)
    levels = [img]
    while img.shape[0] > 1:
        s16 = img.astype(np.uint16)
        img = ((s16[0::2, 0::2] + s16[1::2, 0::2] + s16[0::2, 1::2] + s16[1::2, 1::2] + 2)
               // 4).astype(np.uint8)
        levels.append(img)
    return levels


def ground_texture(gl, texture_filter="trilinear", env="modulate"):
    """A new texture object with the ground's levels (ground_levels), bound and enabled, its
    filters by ``texture_filter`` (FILTERS) and the environment mode ``env`` (ENVS).  Returns
    its name."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for level, img in enumerate(ground_levels()):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, img.shape[1], img.shape[0], 0,
                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    min_filter, mag_filter = {"trilinear": (gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR),
                              "linear": (gl.GL_LINEAR, gl.GL_LINEAR),
                              "nearest": (gl.GL_NEAREST, gl.GL_NEAREST)}[texture_filter]
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE,
                 {"modulate": gl.GL_MODULATE, "decal": gl.GL_DECAL, "replace": gl.GL_REPLACE}[env])
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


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


def _ground_texcoords():
    if "ground_st" not in _MESHES:
        p = _mesh("ground")[0]
        _MESHES["ground_st"] = np.ascontiguousarray(p[:, [0, 2]] / np.float32(TEXTURE_REPEAT))
    return _MESHES["ground_st"]


def draw_arrays(gl, p, n, idx, st=None):
    """Draw indexed triangles from float32 positions and normals (and texture coordinates
    ``st``, (N, 2) float32) with client arrays."""
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, p)
    gl.glNormalPointer(gl.GL_FLOAT, 0, n)
    if st is not None:
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, st)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)
    if st is not None:
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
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
                  shininess=None, texture_filter="trilinear", texture_env="modulate",
                  per_fragment=default_per_fragment,
                  specular_model=default_specular_model, fixed_function=default_fixed_function):
    """Render the lecture scene into the current context (viewport = the whole window).

    ``texture_filter`` (FILTERS) and ``texture_env`` (ENVS): the ground's texture.
    ``per_fragment`` is called again once the ground's texture is on and once it is off (a
    hook that lights per fragment in a shader program can follow it)."""
    if shading not in SHADINGS or specular not in SPECULARS or terms not in TERMS:
        raise ValueError(f"shading must be one of {SHADINGS}, specular one of {SPECULARS}")
    if texture_filter not in FILTERS or texture_env not in ENVS:
        raise ValueError(f"texture_filter must be one of {FILTERS}, texture_env one of {ENVS}")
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

    # 1. the ground, marking its pixels with stencil 1; textured, the texture's alpha (the
    #    grout) kept out of the framebuffer's
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    p, n, idx = _mesh("ground")
    if texture_filter == "none":
        _material(gl, (0.55, 0.58, 0.62, 1.0), (0.25, 0.25, 0.25, 1.0), 8.0, terms)
        draw_arrays(gl, p, n, idx)
    else:
        texture = ground_texture(gl, texture_filter, texture_env)
        if shading == "phong":
            per_fragment(gl)
        _material(gl, (0.85, 0.85, 0.85, 1.0), (0.25, 0.25, 0.25, 1.0), 8.0, terms)
        gl.glColorMask(True, True, True, False)
        draw_arrays(gl, p, n, idx, _ground_texcoords())
        gl.glColorMask(True, True, True, True)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glDeleteTextures([texture])
        if shading == "phong":
            per_fragment(gl)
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


def comparison_rows():
    """The comparison sheet's rows: lists of (label, lecture_scene options)."""
    return [
        [(f"{s} shading", dict(shading=s)) for s in SHADINGS],
        [(f"{m.capitalize()} n={n:g}", dict(specular=m, shininess=n))
         for n in (5, 20, 80) for m in SPECULARS],
        [(f"{t} only" if t != "all" else "all terms", dict(terms=t)) for t in TERMS],
        [("trilinear (mipmaps)" if f == "trilinear" else f"{f} filter", dict(texture_filter=f))
         for f in ("nearest", "linear", "trilinear")] +
        [(f"{e} env", dict(texture_env=e)) for e in ENVS],
    ]


def comparison_sheet(width=1280, height=720):
    """One labelled image of ``width`` x ``height`` with the lecture's comparisons: flat /
    Gouraud / Phong shading; Blinn and Phong highlights at several shininess values; the ambient,
    diffuse and specular terms alone; the ground's texture filtered nearest, linear and
    trilinear (mipmapped), and its environment modes modulate, decal and replace.  Returns an
    (H, W, 4) uint8 array."""
    from PIL import Image, ImageDraw, ImageFont

    from . import Context, gl, glu

    rows = comparison_rows()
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
