"""Texture mapping scenes (3.8): every filter, wrap mode, environment mode and base format,
texgen, the texture matrix, mipmaps, copy-to-texture, 1D textures, two units, separate
specular, per-fragment shading with a texture, and an odd framebuffer height."""
import math

import numpy as np

from tests.reference import _compile, _is_softgl, per_fragment, PHONG_FRAGMENT, PHONG_VERTEX

from .core import perspective
from .lighting import _material


TEXTURE_SCENES = {}
"""These scenes, by name, apart from tests.scenes.SCENES: tests/test_texture_scenes.py compares
them with Mesa, tests/test_explain.py explains them as it does the registered scenes."""


def scene(name, width=160, height=120):
    def register(fn):
        fn.size = (width, height)
        TEXTURE_SCENES[name] = fn
        return fn
    return register


def _view(gl, glu, w, h, eye=(0, 1.5, 4), fovy=45, far=60):
    perspective(gl, glu, w, h, fovy, 0.3, far)
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)
    gl.glClearColor(0.1, 0.12, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)


def _flat_view(gl, w, h):
    """Window coordinates: x, y in pixels."""
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.1, 0.12, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def checker(n=8, a=(230, 60, 40), b=(40, 200, 90), channels=3, cell=1):
    """(n, n, channels) uint8: a checkerboard of cells ``cell`` texels wide, with a gradient in
    the last channel so that every texel differs from its neighbours."""
    y, x = np.mgrid[0:n, 0:n]
    odd = ((x // cell + y // cell) % 2).astype(bool)
    img = np.where(odd[..., None], np.array(b), np.array(a)).astype(np.int64)
    img = np.concatenate([img, np.full((n, n, 1), 255)], axis=2)[..., :max(channels, 3)]
    img[..., -1] = (img[..., -1] + 9 * x + 5 * y) % 256
    if channels < 3:
        img = np.stack([img[..., 0], (40 + 11 * x + 23 * y) % 256], axis=2)[..., :channels]
    return np.ascontiguousarray(img.astype(np.uint8))


def _texture(gl, img, min_filter=None, mag_filter=None, wrap=None, target=None,
             internal=None):
    target = gl.GL_TEXTURE_2D if target is None else target
    name = gl.glGenTextures(1)
    gl.glBindTexture(target, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    channels = img.shape[2] if img.ndim == 3 else 1
    fmt = {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[channels]
    internal = fmt if internal is None else internal
    if target == gl.GL_TEXTURE_1D:
        gl.glTexImage1D(target, 0, internal, img.shape[1], 0, fmt, gl.GL_UNSIGNED_BYTE,
                        img.tobytes())
    else:
        gl.glTexImage2D(target, 0, internal, img.shape[1], img.shape[0], 0, fmt,
                        gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER,
                       gl.GL_LINEAR if min_filter is None else min_filter)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_LINEAR if mag_filter is None else mag_filter)
    if wrap is not None:
        gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, wrap)
    gl.glEnable(target)
    return name


def _quad(gl, corners, coords, colors=None):
    """One GL_QUADS quad: corners (4, 3), texcoords (4, 2 or 4), optional colours (4, 3|4)."""
    gl.glBegin(gl.GL_QUADS)
    for i in range(4):
        if colors is not None:
            gl.glColor4f(*(tuple(colors[i]) + (1.0,))[:4])
        tc = coords[i]
        if len(tc) == 4:
            gl.glTexCoord4f(*tc)
        else:
            gl.glTexCoord2f(*tc)
        gl.glVertex3f(*corners[i])
    gl.glEnd()


def _rect(gl, x0, y0, x1, y1, s0=0, t0=0, s1=1, t1=1, colors=None):
    _quad(gl, [(x0, y0, 0), (x1, y0, 0), (x1, y1, 0), (x0, y1, 0)],
          [(s0, t0), (s1, t0), (s1, t1), (s0, t1)], colors)


def _floor(gl, size=6.0, n=6, y=-0.5, reps=6.0):
    """A floor of n x n quads in strips, texture repeating ``reps`` times across it."""
    step = 2 * size / n
    for j in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(n + 1):
            x = -size + i * step
            for jj in (j + 1, j):
                z = -size + jj * step
                gl.glTexCoord2f(i / n * reps, jj / n * reps)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


def _mip_levels(gl, size, colors, min_filter):
    """A texture whose levels are uploaded one by one (glTexImage2D per level), each a checker
    of two tints of that level's colour, down to 1x1."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    level, n = 0, size
    while n >= 1:
        c = np.array(colors[level % len(colors)])
        img = checker(n, tuple(c), tuple((c * 0.6).astype(int)), cell=max(n // 8, 1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, n, n, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, img.tobytes())
        level, n = level + 1, n // 2
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


_LEVEL_COLORS = [(250, 60, 50), (60, 220, 60), (60, 90, 250), (240, 230, 40), (230, 60, 230),
                 (50, 230, 230), (250, 150, 40), (150, 150, 150), (255, 255, 255)]


# --- filters and wraps --------------------------------------------------------------------

@scene("tex_nearest_repeat_floor")
def tex_nearest_repeat_floor(gl, glu, w, h):
    _view(gl, glu, w, h, eye=(0.3, 1.2, 3))
    _texture(gl, checker(8), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT)
    gl.glColor3f(1, 1, 1)
    _floor(gl, reps=3.0)


@scene("tex_linear_wraps")
def tex_linear_wraps(gl, glu, w, h):
    """Bilinear filtering, magnified, under REPEAT, CLAMP_TO_EDGE, GL_CLAMP (border colour
    blended in: llvmpipe's float path) and MIRRORED_REPEAT, coordinates -0.75 .. 1.75."""
    _flat_view(gl, w, h)
    img = checker(4, channels=4)
    for k, wrap in enumerate((gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP,
                              gl.GL_MIRRORED_REPEAT)):
        _texture(gl, img, gl.GL_LINEAR, gl.GL_LINEAR, wrap)
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.9, 0.8, 0.1, 1.0))
        x0, y0 = (k % 2) * w / 2 + 4, (k // 2) * h / 2 + 3
        _rect(gl, x0, y0, x0 + w / 2 - 8, y0 + h / 2 - 6, -0.75, -0.75, 1.75, 1.75)


@scene("tex_nearest_wraps_npot")
def tex_nearest_wraps_npot(gl, glu, w, h):
    """Nearest filtering on a 5x3 (non-power-of-two) texture under every wrap, rotated."""
    _flat_view(gl, w, h)
    y, x = np.mgrid[0:3, 0:5]
    img = np.stack([40 + 50 * x, 30 + 100 * y, (200 - 37 * x * y) % 256], 2).astype(np.uint8)
    for k, wrap in enumerate((gl.GL_REPEAT, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP,
                              gl.GL_MIRRORED_REPEAT)):
        _texture(gl, img, gl.GL_NEAREST, gl.GL_NEAREST, wrap)
        cx, cy = (k % 2) * w / 2 + w / 4, (k // 2) * h / 2 + h / 4
        r = min(w, h) / 4 - 4
        a = 0.3 + k * 0.4
        corners = [(cx + r * math.cos(a + i * math.pi / 2), cy + r * math.sin(a + i * math.pi / 2),
                    0) for i in range(4)]
        _quad(gl, corners, [(-1.3, -0.6), (2.2, -0.6), (2.2, 1.9), (-1.3, 1.9)])


@scene("tex_two_texels_stretched", 512, 64)
def tex_two_texels_stretched(gl, glu, w, h):
    """A 2x1 texture over 512 pixels: s * W * 256 lands on x + 0.5 exactly at every pixel
    (llvmpipe rounds the 8-bit coordinate half to even)."""
    _flat_view(gl, w, h)
    img = np.array([[[20, 200, 90], [230, 40, 160]]], np.uint8)
    _texture(gl, img, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE)
    _rect(gl, 0, 0, w, h)


# --- mipmaps ------------------------------------------------------------------------------

@scene("tex_mipmap_filters_floor", 200, 150)
def tex_mipmap_filters_floor(gl, glu, w, h):
    """Four floors to the horizon, one per mipmap filter, levels of distinct colours given by
    glTexImage2D level by level (level of detail per 2x2 quad, fast_log2 for the linear ones)."""
    filters = (gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_LINEAR_MIPMAP_NEAREST,
               gl.GL_NEAREST_MIPMAP_LINEAR, gl.GL_LINEAR_MIPMAP_LINEAR)
    for k, f in enumerate(filters):
        gl.glViewport((k % 2) * w // 2, (k // 2) * h // 2, w // 2, h // 2)
        gl.glScissor((k % 2) * w // 2, (k // 2) * h // 2, w // 2, h // 2)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50, w / h, 0.2, 60)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(0, 0.6, 2, 0, 0, -4, 0, 1, 0)
        gl.glClearColor(0.1, 0.1, 0.2, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _mip_levels(gl, 32, _LEVEL_COLORS, f)
        gl.glColor3f(1, 1, 1)
        _floor(gl, size=20, n=4, y=-0.3, reps=40)


@scene("tex_mipmap_lod_bands", 256, 64)
def tex_mipmap_lod_bands(gl, glu, w, h):
    """Quads whose texel/pixel ratio is exactly 1.05, 1.1, 1.25, 1.41, 1.415, 1.5, 2.5 and 3.3
    with two solid mip levels: the min/mag switch at c = 0, llvmpipe's fast_log2 and the
    rounding of the nearest level."""
    _flat_view(gl, w, h)
    ratios = (1.05, 1.1, 1.25, 1.41, 1.415, 1.5, 2.5, 3.3)
    for row, (mag, minf) in enumerate(((gl.GL_LINEAR, gl.GL_LINEAR_MIPMAP_LINEAR),
                                       (gl.GL_LINEAR, gl.GL_NEAREST_MIPMAP_NEAREST))):
        name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        size, level = 64, 0
        while size >= 1:
            c = (250, 20, 20) if level % 2 == 0 else (20, 20, 250)
            img = np.empty((size, size, 3), np.uint8)
            img[:] = c
            gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, size, size, 0, gl.GL_RGB,
                            gl.GL_UNSIGNED_BYTE, img.tobytes())
            size, level = size // 2, level + 1
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, minf)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag)
        gl.glEnable(gl.GL_TEXTURE_2D)
        for k, r in enumerate(ratios):
            x0, y0 = k * 32, row * 32
            s = 32 * r / 64                       # 32 pixels cover 32 r texels
            _rect(gl, x0, y0, x0 + 32, y0 + 32, 0, 0, s, s)


@scene("tex_glu_mipmaps_npot", 200, 150)
def tex_glu_mipmaps_npot(gl, glu, w, h):
    """gluBuild2DMipmaps on a 7x5 RGB and a 100x60 RGBA image (non-power-of-two: GLU's box
    filter to 8x4 / 128x64, then its halvings), trilinear on receding planes."""
    _view(gl, glu, w, h, eye=(0, 1.0, 3))
    y, x = np.mgrid[0:5, 0:7]
    small = np.stack([30 * x + 40, 50 * y + 20, (x * y * 19) % 256], 2).astype(np.uint8)
    y, x = np.mgrid[0:60, 0:100]
    big = np.stack([(x * 5) % 256, (y * 7) % 256, ((x // 10 + y // 10) % 2) * 200 + 30,
                    np.full_like(x, 255)], 2).astype(np.uint8)
    for k, img in enumerate((small, big)):
        name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        fmt = gl.GL_RGB if img.shape[2] == 3 else gl.GL_RGBA
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, img.shape[2], img.shape[1], img.shape[0], fmt,
                              gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        x0 = -3.0 if k == 0 else 0.05
        _quad(gl, [(x0, -0.5, 1.5), (x0 + 2.95, -0.5, 1.5), (x0 + 2.95, -0.5, -20),
                   (x0, -0.5, -20)], [(0, 0), (3, 0), (3, 25), (0, 25)])


@scene("tex_odd_height", 160, 121)
def tex_odd_height(gl, glu, w, h):
    """A receding plane, trilinear, on a framebuffer of odd height: llvmpipe's 2x2 quads are
    aligned on rows counted from the top."""
    _view(gl, glu, w, h, eye=(0.2, 0.7, 2.5))
    _mip_levels(gl, 64, _LEVEL_COLORS, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glColor3f(1, 1, 1)
    _floor(gl, size=15, n=3, y=-0.4, reps=30)


# --- environment and formats --------------------------------------------------------------

@scene("tex_env_formats", 240, 144)
def tex_env_formats(gl, glu, w, h):
    """Every base format (A, L, LA, I, RGB, RGBA) under every environment mode (MODULATE,
    DECAL, BLEND, REPLACE, ADD) on vertex colours, blended by the result's alpha."""
    _flat_view(gl, w, h)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    rgba = checker(4, channels=4)
    rgba[..., 3] = np.array([[40, 120, 200, 255]] * 4, np.uint8)
    lum = rgba[..., 0].copy()
    formats = [(gl.GL_ALPHA, gl.GL_ALPHA, rgba[..., 3].copy()), (gl.GL_LUMINANCE, None, lum),
               (gl.GL_LUMINANCE_ALPHA, None, np.stack([lum, rgba[..., 3]], 2)),
               (gl.GL_INTENSITY, gl.GL_LUMINANCE, lum), (gl.GL_RGB, None, rgba[..., :3].copy()),
               (gl.GL_RGBA, None, rgba)]
    modes = (gl.GL_MODULATE, gl.GL_DECAL, gl.GL_BLEND, gl.GL_REPLACE, gl.GL_ADD)
    cw, ch = w / len(formats), h / len(modes)
    for i, (internal, fmt, img) in enumerate(formats):
        name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        channels = img.shape[2] if img.ndim == 3 else 1
        fmt = fmt or {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB,
                      4: gl.GL_RGBA}[channels]
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 4, 4, 0, fmt, gl.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(img).tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        for j, mode in enumerate(modes):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
            gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.7, 0.6))
            x0, y0 = i * cw + 1.3, j * ch + 1.2    # (texel edges off the pixel centres)
            gl.glBegin(gl.GL_QUADS)
            for (px, py, s, t, col) in ((x0, y0, 0, 0, (1, 0.3, 0.2, 0.9)),
                                        (x0 + cw - 2, y0, 1, 0, (0.2, 1, 0.4, 0.5)),
                                        (x0 + cw - 2, y0 + ch - 2, 1, 1, (0.3, 0.4, 1, 1)),
                                        (x0, y0 + ch - 2, 0, 1, (0.9, 0.9, 0.2, 0.7))):
                gl.glColor4f(*col)
                gl.glTexCoord2f(s, t)
                gl.glVertex2f(px, py)
            gl.glEnd()


@scene("tex_sized_formats")
def tex_sized_formats(gl, glu, w, h):
    """Sized internal formats llvmpipe stores with fewer bits (GL_RGBA4, GL_RGB5, GL_R3_G3_B2)
    and wider ones that take its float path (GL_RGB16), bilinear."""
    _flat_view(gl, w, h)
    y, x = np.mgrid[0:8, 0:8]
    img = np.stack([x * 33, y * 35, (x * y * 7) % 256, 255 - x * 20], 2).astype(np.uint8)
    for k, internal in enumerate((gl.GL_RGBA4, gl.GL_RGB5, gl.GL_R3_G3_B2, gl.GL_RGB16)):
        _texture(gl, img, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT, internal=internal)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        x0, y0 = (k % 2) * w / 2 + 2, (k // 2) * h / 2 + 2
        _rect(gl, x0, y0, x0 + w / 2 - 4, y0 + h / 2 - 4, 0, 0, 1.3, 1.1)


# --- coordinates: texgen, the texture matrix, projective coordinates -----------------------

@scene("tex_texgen_linear", 200, 150)
def tex_texgen_linear(gl, glu, w, h):
    """GL_OBJECT_LINEAR on one sphere, GL_EYE_LINEAR (its planes taken under the modelview of
    the glTexGen call) on another, lit, MODULATE."""
    _view(gl, glu, w, h, eye=(0, 1, 4.5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 0))
    _material(gl, (0.9, 0.9, 0.9, 1))
    _texture(gl, checker(8), gl.GL_LINEAR, gl.GL_NEAREST, gl.GL_REPEAT)
    q = glu.gluNewQuadric()
    for k, mode in enumerate((gl.GL_OBJECT_LINEAR, gl.GL_EYE_LINEAR)):
        gl.glPushMatrix()
        gl.glTranslatef(-1.1 + 2.2 * k, 0, 0)
        gl.glRotatef(30 + 40 * k, 0.3, 1, 0.2)
        plane_s, plane_t = (1.5, 0.3, 0.0, 0.2), (0.0, 0.8, 1.2, 0.1)
        for coord, gen, plane in ((gl.GL_S, gl.GL_TEXTURE_GEN_S, plane_s),
                                  (gl.GL_T, gl.GL_TEXTURE_GEN_T, plane_t)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE if mode == gl.GL_OBJECT_LINEAR
                          else gl.GL_EYE_PLANE, plane)
            gl.glEnable(gen)
        glu.gluSphere(q, 0.9, 24, 16)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(q)


@scene("tex_sphere_map", 160, 160)
def tex_sphere_map(gl, glu, w, h):
    """GL_SPHERE_MAP on a lit sphere and a torus-like ring of quads, with GL_NORMALIZE."""
    _view(gl, glu, w, h, eye=(0, 0.5, 4))
    y, x = np.mgrid[0:32, 0:32]
    env = np.stack([x * 8, y * 8, ((x // 4 + y // 4) % 2) * 180 + 40], 2).astype(np.uint8)
    _texture(gl, env, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 32, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    env.tobytes())
    for coord, gen in ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T)):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gen)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    q = glu.gluNewQuadric()
    gl.glPushMatrix()
    gl.glTranslatef(-0.6, 0, 0)
    gl.glScalef(1.2, 1.2, 1.2)
    glu.gluSphere(q, 0.7, 32, 20)
    gl.glPopMatrix()
    gl.glTranslatef(1.0, 0, 0)
    gl.glRotatef(60, 1, 0, 0)
    glu.gluCylinder(q, 0.6, 0.3, 1.0, 20, 4)
    glu.gluDeleteQuadric(q)


@scene("tex_matrix_projective")
def tex_matrix_projective(gl, glu, w, h):
    """The GL_TEXTURE matrix (rotate, scale, translate) on one quad; projective coordinates
    (q != 1, divided per pixel) on another, through glTexCoord4f."""
    _flat_view(gl, w, h)
    _texture(gl, checker(8), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.5, 0)
    gl.glRotatef(25, 0, 0, 1)
    gl.glScalef(1.7, 1.2, 1)
    gl.glTranslatef(-0.5, -0.5, 0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _rect(gl, 4, 4, w / 2 - 4, h - 4)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    x0, x1 = w / 2 + 4, w - 4
    _quad(gl, [(x0, 4, 0), (x1, 4, 0), (x1, h - 4, 0), (x0, h - 4, 0)],
          [(0, 0, 0, 1), (3 * 0.3, 0, 0, 0.3), (3 * 0.3, 2 * 0.3, 0, 0.3), (0, 2, 0, 1)])


@scene("tex_1d")
def tex_1d(gl, glu, w, h):
    """1D textures: a 16-texel strip, nearest on a fan, linear with mipmaps (GL_GENERATE_MIPMAP)
    under object-linear texgen on a strip of quads."""
    _view(gl, glu, w, h, eye=(0, 0.5, 3.5))
    x = np.arange(16)
    strip = np.stack([(x * 16) % 256, 255 - x * 15, ((x % 4) * 80)], 1)[None].astype(np.uint8)
    _texture(gl, strip, gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, target=gl.GL_TEXTURE_1D)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glTexCoord1f(0.5)
    gl.glVertex3f(-0.8, 0.2, 0)
    for k in range(9):
        a = k * math.pi / 8
        gl.glTexCoord1f(k / 8 * 1.5)
        gl.glVertex3f(-0.8 + 0.9 * math.cos(a), 0.2 + 0.9 * math.sin(a), 0)
    gl.glEnd()
    _texture(gl, strip, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT,
             target=gl.GL_TEXTURE_1D)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    strip.tobytes())
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.7, 0, 2.0, 0))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(9):
        z = -k * 2.0
        gl.glVertex3f(0.1, -0.6, z)
        gl.glVertex3f(1.6, -0.6, z)
    gl.glEnd()


# --- copy to texture, two units, lighting ---------------------------------------------------

@scene("tex_copy_to_texture")
def tex_copy_to_texture(gl, glu, w, h):
    """glCopyTexImage2D from the colour buffer (and glCopyTexSubImage2D over part of it), then
    the copy drawn on a rotated quad."""
    _flat_view(gl, w, h)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.2, 0.1)
    gl.glVertex2f(2, 2)
    gl.glColor3f(0.1, 1, 0.3)
    gl.glVertex2f(62, 10)
    gl.glColor3f(0.2, 0.3, 1)
    gl.glVertex2f(20, 60)
    gl.glEnd()
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 64, 64, 0)
    gl.glColor3f(1, 1, 0)
    gl.glRectf(0, 0, 16, 16)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 40, 40, 0, 0, 16, 16)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTranslatef(110, 60, 0)
    gl.glRotatef(20, 0, 0, 1)
    _rect(gl, -45, -45, 45, 45, -0.2, -0.2, 1.2, 1.2)


def _multi_tex_coord(gl, unit, s, t):
    gl.glMultiTexCoord2f(unit, s, t)


@scene("tex_two_units", 200, 150)
def tex_two_units(gl, glu, w, h):
    """Two texture units: unit 0 a checker (MODULATE), unit 1 a luminance light map (ADD, then
    MODULATE on a second quad), their coordinates from glMultiTexCoord2f and from a texture
    coordinate array per unit (glClientActiveTexture)."""
    _view(gl, glu, w, h, eye=(0, 1.5, 3.5))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _texture(gl, checker(8), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_NEAREST, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    checker(8).tobytes())
    gl.glActiveTexture(gl.GL_TEXTURE1)
    y, x = np.mgrid[0:16, 0:16]
    light = (255 * np.exp(-((x - 7.5) ** 2 + (y - 7.5) ** 2) / 30)).astype(np.uint8)[..., None]
    _texture(gl, light, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    gl.glColor3f(0.8, 0.7, 0.6)
    gl.glBegin(gl.GL_QUADS)
    for (x, z) in ((-2, 1), (0, 1), (0, -2), (-2, -2)):
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, (x + 2) * 1.5, (z + 2) * 1.5)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, (x + 2) / 2, (z + 2) / 3)
        gl.glVertex3f(x, -0.5, z)
    gl.glEnd()
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    pos = np.array([[0.1, -0.5, 1], [2, -0.5, 1], [2, -0.5, -2], [0.1, -0.5, -2]], np.float32)
    tc0 = np.array([[0, 0], [3, 0], [3, 4.5], [0, 4.5]], np.float32)
    tc1 = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    for unit, tc in ((gl.GL_TEXTURE0, tc0), (gl.GL_TEXTURE1, tc1)):
        gl.glClientActiveTexture(unit)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, tc)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    for unit in (gl.GL_TEXTURE1, gl.GL_TEXTURE0):
        gl.glClientActiveTexture(unit)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def _lit_spheres(gl, glu, separate):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-2, 3, 4, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    _material(gl, (0.8, 0.8, 0.8, 1), (0.9, 0.9, 0.9, 1), 25)
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    for k, x in enumerate((-1.05, 1.05)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, 0)
        gl.glRotatef(-90, 1, 0, 0)
        gl.glRotatef(30 * k, 0, 0, 1)
        glu.gluSphere(q, 0.95, 28, 18)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(q)


@scene("tex_separate_specular", 200, 120)
def tex_separate_specular(gl, glu, w, h):
    """Lit textured spheres (gluQuadricTexture) with GL_SEPARATE_SPECULAR_COLOR: the highlight
    added after MODULATE, white on a dark texture."""
    _view(gl, glu, w, h, eye=(0, 0.5, 4))
    _texture(gl, checker(16, (90, 30, 20), (20, 60, 110), cell=2), gl.GL_LINEAR_MIPMAP_LINEAR,
             gl.GL_LINEAR, gl.GL_REPEAT)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 16, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                          checker(16, (90, 30, 20), (20, 60, 110), cell=2).tobytes())
    _lit_spheres(gl, glu, True)


@scene("tex_single_color_lit", 200, 120)
def tex_single_color_lit(gl, glu, w, h):
    """The same with GL_SINGLE_COLOR: the texture modulates the highlight too."""
    _view(gl, glu, w, h, eye=(0, 0.5, 4))
    _texture(gl, checker(16, (200, 90, 50), (50, 150, 220), cell=2), gl.GL_LINEAR,
             gl.GL_LINEAR, gl.GL_REPEAT)
    _lit_spheres(gl, glu, False)


TEXTURED_PHONG_VERTEX = PHONG_VERTEX.replace(
    "gl_Position = ftransform();",
    "gl_TexCoord[0] = gl_MultiTexCoord0;\n    gl_Position = ftransform();")
TEXTURED_PHONG_FRAGMENT = PHONG_FRAGMENT.replace(
    "uniform bool u_light_on[8];", "uniform bool u_light_on[8];\nuniform sampler2D u_texture;"
).replace("gl_FragColor = clamp(vec4(c, dif.a), 0.0, 1.0);",
          "gl_FragColor = clamp(vec4(c, dif.a), 0.0, 1.0)"
          " * texture2DProj(u_texture, gl_TexCoord[0]);")


def _textured_per_fragment(gl):
    """Per-fragment lighting with a MODULATE texture: GL_PHONG_WIN on softgl; on Mesa the
    tests' Phong program with the texture multiplied in."""
    if not _is_softgl(gl):
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, _compile(gl, gl.GL_VERTEX_SHADER, TEXTURED_PHONG_VERTEX))
        gl.glAttachShader(prog, _compile(gl, gl.GL_FRAGMENT_SHADER, TEXTURED_PHONG_FRAGMENT))
        gl.glLinkProgram(prog)
        if not gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            raise RuntimeError(gl.glGetProgramInfoLog(prog).decode())
        gl.glUseProgram(prog)
        gl.glUniform1i(gl.glGetUniformLocation(prog, "u_texture"), 0)
    per_fragment(gl)


@scene("tex_phong_textured", 200, 150)
def tex_phong_textured(gl, glu, w, h):
    """Per-fragment (Phong) shading with a texture: a coarse floor and a sphere, MODULATE."""
    _view(gl, glu, w, h, eye=(0, 1.6, 3.5))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.5, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    _material(gl, (0.9, 0.9, 0.9, 1), (0.6, 0.6, 0.6, 1), 30)
    _texture(gl, checker(8), gl.GL_LINEAR, gl.GL_NEAREST, gl.GL_REPEAT)
    _textured_per_fragment(gl)
    gl.glNormal3f(0, 1, 0)
    _floor(gl, size=2.5, n=2, y=-0.6, reps=4)
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    gl.glTranslatef(0, 0.1, 0)
    gl.glRotatef(-90, 1, 0, 0)
    glu.gluSphere(q, 0.6, 10, 8)
    glu.gluDeleteQuadric(q)


# --- primitives, quadrics, lists and arrays -------------------------------------------------

@scene("tex_points_lines_modes", 200, 150)
def tex_points_lines_modes(gl, glu, w, h):
    """Textured points (size 3), lines (width 2) and polygons in GL_LINE / GL_POINT mode."""
    _flat_view(gl, w, h)
    _texture(gl, checker(8), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT)
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)
    for k in range(40):
        gl.glTexCoord2f(k / 13.0, k / 7.0)
        gl.glVertex2f(6 + (k % 10) * 9, 6 + (k // 10) * 9)
    gl.glEnd()
    gl.glLineWidth(2)
    gl.glBegin(gl.GL_LINE_STRIP)
    for k in range(12):
        gl.glTexCoord2f(k / 3.0, 0.3 + k / 11.0)
        gl.glVertex2f(100 + 8 * k, 10 + 30 * (k % 2))
    gl.glEnd()
    gl.glLineWidth(1)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _rect(gl, 10, 60, 90, 140, 0, 0, 2, 2)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(4)
    _rect(gl, 110, 60, 190, 140, 0.1, 0.2, 2.3, 1.9)


@scene("tex_quadrics", 200, 150)
def tex_quadrics(gl, glu, w, h):
    """gluQuadricTexture on every quadric: sphere, cylinder, disk, partial disk (filled), a
    sphere in GLU_LINE style and a cylinder seen from inside (GLU_INSIDE)."""
    _view(gl, glu, w, h, eye=(0, 2.5, 5))
    _texture(gl, checker(8), gl.GL_LINEAR, gl.GL_NEAREST, gl.GL_REPEAT)
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    placements = [(-2.2, 0.6), (-0.7, 0.6), (0.8, 0.6), (2.2, 0.6), (-1.4, -1.2), (1.2, -1.2)]
    for k, (x, z) in enumerate(placements):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0, z)
        gl.glRotatef(-70, 1, 0, 0)
        if k == 0:
            glu.gluSphere(q, 0.6, 16, 10)
        elif k == 1:
            glu.gluCylinder(q, 0.5, 0.3, 0.9, 14, 3)
        elif k == 2:
            glu.gluDisk(q, 0.2, 0.6, 14, 3)
        elif k == 3:
            glu.gluPartialDisk(q, 0.0, 0.6, 12, 2, 30, 250)
        elif k == 4:
            glu.gluQuadricDrawStyle(q, glu.GLU_LINE)
            glu.gluSphere(q, 0.7, 12, 8)
            glu.gluQuadricDrawStyle(q, glu.GLU_FILL)
        else:
            glu.gluQuadricOrientation(q, glu.GLU_INSIDE)
            glu.gluCylinder(q, 0.7, 0.7, 0.8, 16, 2)
            glu.gluQuadricOrientation(q, glu.GLU_OUTSIDE)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(q)


@scene("tex_lists_and_arrays", 200, 150)
def tex_lists_and_arrays(gl, glu, w, h):
    """Texture coordinates from glInterleavedArrays (GL_T2F_V3F, GL_T2F_C4UB_V3F), from
    glDrawElements with a short texture coordinate array of ints, and in display lists (list-
    relative: a glTexCoord before the list call reaches the vertices the list leaves
    without one)."""
    _flat_view(gl, w, h)
    _texture(gl, checker(8), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT)
    data = np.array([[0, 0, 5, 5, 0], [1.5, 0, 60, 5, 0], [1.5, 1.5, 60, 60, 0],
                     [0, 1.5, 5, 60, 0]], np.float32)
    gl.glInterleavedArrays(gl.GL_T2F_V3F, 0, data)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    pos = np.array([[70, 5], [130, 5], [130, 60], [70, 60]], np.float64)
    tc = np.array([[0, 0], [2, 0], [2, 3], [0, 3]], np.int32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_DOUBLE, 0, pos)
    gl.glTexCoordPointer(2, gl.GL_INT, 0, tc)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT,
                      np.array([0, 1, 2, 0, 2, 3], np.uint32))
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(140, 5)                       # the texcoord current at glCallList
    gl.glTexCoord2f(1.0, 0.0)
    gl.glVertex2f(195, 5)
    gl.glTexCoord2f(0.5, 1.2)
    gl.glVertex2f(170, 60)
    gl.glEnd()
    gl.glTexCoord2f(0.3, 0.9)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(10, 80)
    gl.glVertex2f(60, 80)
    gl.glTexCoord2f(2.0, 2.0)
    gl.glVertex2f(60, 140)
    gl.glVertex2f(10, 140)
    gl.glEnd()
    gl.glEndList()
    gl.glTexCoord2f(0.1, 0.2)
    gl.glCallList(lst)
    gl.glTranslatef(90, 0, 0)
    gl.glTexCoord2f(0.7, 0.1)
    gl.glCallList(lst)
    gl.glTranslatef(-90, 0, 0)
    gl.glBegin(gl.GL_TRIANGLES)                 # after the list: its last glTexCoord
    gl.glVertex2f(110, 80)
    gl.glVertex2f(190, 90)
    gl.glVertex2f(150, 145)
    gl.glEnd()
