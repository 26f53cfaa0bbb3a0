"""The benchmark scenes: functions of the GL namespace, as the differential tests use."""
import numpy as np

from softgl.demo import draw_arrays as _draw_arrays
from softgl.geometry import shapes

_CACHE = {}


def _sphere_arrays(slices, stacks, radius=1.0):
    key = ("sphere", slices, stacks, radius)
    if key not in _CACHE:
        p, n, t = shapes.sphere(radius, slices, stacks)
        _CACHE[key] = (p.astype(np.float32), n.astype(np.float32), t.reshape(-1).astype(np.uint32))
    return _CACHE[key]


def _camera(gl, glu, w, h, eye=(0, 0.5, 3.2), fovy=45):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(0.1, 0.1, 0.12, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, w / h, 0.5, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)


def sphere_vga(gl, glu, w, h):
    """65,536 triangles (256 x 128 sphere), one positional light, Gouraud, specular, no culling."""
    _camera(gl, glu, w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 40)
    _draw_arrays(gl, *_sphere_arrays(256, 128))


def million(gl, glu, w, h):
    """About a million small triangles: 16 spheres of 65,536, one directional light, Gouraud."""
    _camera(gl, glu, w, h, eye=(0, 0, 9), fovy=40)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    p, n, idx = _sphere_arrays(256, 128, 0.9)
    for i in range(16):
        gl.glPushMatrix()
        gl.glTranslatef(-3 + 2 * (i % 4), -3 + 2 * (i // 4), 0)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.3 + 0.04 * i, 0.5, 0.9 - 0.04 * i, 1))
        _draw_arrays(gl, p, n, idx)
        gl.glPopMatrix()


def immediate(gl, glu, w, h):
    """10,000 lit triangles through glBegin / glNormal3f / glVertex3f / glEnd."""
    _camera(gl, glu, w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
    if "immediate" not in _CACHE:                  # Python floats, prepared once
        p, n, idx = _sphere_arrays(100, 50)
        idx = idx[:30000]
        _CACHE["immediate"] = (p[idx].tolist(), n[idx].tolist())
    pl, nl = _CACHE["immediate"]
    glNormal3f, glVertex3f = gl.glNormal3f, gl.glVertex3f
    gl.glBegin(gl.GL_TRIANGLES)
    for (nx, ny, nz), (x, y, z) in zip(nl, pl):
        glNormal3f(nx, ny, nz)
        glVertex3f(x, y, z)
    gl.glEnd()


def phong_720p(gl, glu, w, h, per_fragment=None):
    """About 100,000 triangles (a floor and 25 spheres), an attenuated point light, a spot light
    and a directional light, per-fragment shading."""
    _camera(gl, glu, w, h, eye=(0, 5, 9), fovy=45)
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(3):
        gl.glEnable(gl.GL_LIGHT0 + i)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 3, 0, 1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.2)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-3, 4, 2, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0.5, -1, -0.3))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 5)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.9, 0.7, 0.4, 1))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1, 1, 0.5, 0))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_DIFFUSE, (0.3, 0.3, 0.4, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30)
    if per_fragment is not None:
        per_fragment(gl)
    else:
        gl.glShadeModel(gl.GL_PHONG_WIN)
    key = "floor"
    if key not in _CACHE:
        fp, fn, ft = shapes.grid(14, 100, -1.0)       # 20,000 triangles
        _CACHE[key] = (fp.astype(np.float32), fn.astype(np.float32), ft.reshape(-1).astype(np.uint32))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1))
    _draw_arrays(gl, *_CACHE[key])
    p, n, idx = _sphere_arrays(40, 40, 0.45)            # 3,200 triangles each
    for i in range(25):
        gl.glPushMatrix()
        gl.glTranslatef(-4 + 2 * (i % 5), -0.5, -4 + 2 * (i // 5))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2 + 0.03 * i, 0.4, 0.9 - 0.03 * i, 1))
        _draw_arrays(gl, p, n, idx)
        gl.glPopMatrix()


def many_draws(gl, glu, w, h):
    """About 650 small draws: a 10 x 10 grid of lit GLU spheres (16 x 12: one strip per stack)
    and glBegin/glEnd cubes, each with its own glMaterial and matrix."""
    _camera(gl, glu, w, h, eye=(0, 0, 14), fovy=45)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 3, 4, 1))
    key = ("quadric", glu.__name__)
    if key not in _CACHE:
        _CACHE[key] = glu.gluNewQuadric()
    quadric = _CACHE[key]
    for i in range(100):
        gl.glPushMatrix()
        gl.glTranslatef(-4.5 + i % 10, -4.5 + i // 10, 0)
        gl.glRotatef(7.0 * i, 1, 1, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.008 * i, 0.5, 0.9 - 0.008 * i, 1))
        if i % 2 == 0:
            glu.gluSphere(quadric, 0.4, 16, 12)
        else:
            _cube(gl, 0.3)
        gl.glPopMatrix()


def _cube(gl, s):
    gl.glBegin(gl.GL_QUADS)
    for n, quad in _CUBE_FACES:
        gl.glNormal3f(*n)
        for v in quad:
            gl.glVertex3f(v[0] * s, v[1] * s, v[2] * s)
    gl.glEnd()


_CUBE_FACES = [
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
    ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
    ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
]


def fill_1080p(gl, glu, w, h):
    """A few large Gouraud-lit triangles (a floor and a wall of 2 quads each) under 8 lights,
    then a blended quad over the whole window: fill rate."""
    _camera(gl, glu, w, h, eye=(0, 1.5, 4), fovy=60)
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(8):
        gl.glEnable(gl.GL_LIGHT0 + i)
        a = i * 0.785
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION, (3 * np.cos(a), 1.5, 3 * np.sin(a) - 1, 1))
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_DIFFUSE, (0.15 + 0.1 * (i % 3), 0.15, 0.12, 1))
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_SPECULAR, (0.3, 0.3, 0.3, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 1, 0)
    for x, z in ((-6, 3), (6, 3), (6, -6), (-6, -6)):
        gl.glVertex3f(x, -1, z)
    gl.glNormal3f(0, 0, 1)
    for x, y in ((-6, -1), (6, -1), (6, 5), (-6, 5)):
        gl.glVertex3f(x, y, -6)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor4f(0.2, 0.3, 0.8, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)


def shadows_720p(gl, glu, w, h):
    """Stencilled planar shadows: the ground writes the stencil, the objects' projected shadows
    are blended where it is set (each pixel once), then the lit objects."""
    from softgl.geometry.shadow import plane_from_point_normal, shadow_matrix
    _camera(gl, glu, w, h, eye=(0, 3, 6), fovy=45)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    light = (2.0, 5.0, 3.0, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
    p, n, idx = _sphere_arrays(48, 24, 0.6)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.6, 0.55, 1))
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 1, 0)
    for x, z in ((-5, 5), (5, 5), (5, -5), (-5, -5)):
        gl.glVertex3f(x, -1, z)
    gl.glEnd()
    objects = [(-1.5, -0.4, 0), (0, -0.4, -1), (1.5, -0.4, 0.5)]
    # the shadows: where the ground is and no shadow yet (stencil 1 -> 2), blended darker
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0, 0, 0, 0.5)
    m = shadow_matrix(plane_from_point_normal((0, -0.999, 0), (0, 1, 0)), light)
    for x, y, z in objects:
        gl.glPushMatrix()
        gl.glMultMatrixf(m)
        gl.glTranslatef(x, y, z)
        _draw_arrays(gl, p, n, idx)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    for i, (x, y, z) in enumerate(objects):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, z)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.3 + 0.2 * i, 0.2, 1))
        _draw_arrays(gl, p, n, idx)
        gl.glPopMatrix()


def clear_1080p(gl, glu, w, h):
    """glClear of colour, depth and stencil alone."""
    gl.glClearColor(0.1, 0.2, 0.3, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


_TEXTURES = {}


def _floor_image(n=256):
    if "floor_image" not in _CACHE:
        y, x = np.mgrid[0:n, 0:n]
        tile = ((x // 32 + y // 32) % 2).astype(np.float64)
        grain = np.sin(x * 0.37) * np.cos(y * 0.23) * 0.5 + 0.5
        img = np.stack([90 + 120 * tile + 30 * grain, 80 + 60 * tile + 50 * grain,
                        60 + 40 * grain + 20 * (1 - tile)], axis=2)
        _CACHE["floor_image"] = np.clip(img, 0, 255).astype(np.uint8).tobytes()
    return _CACHE["floor_image"]


def _textures(gl, glu):
    """The floor's mipmapped texture (gluBuild2DMipmaps, 256x256) and the spheres' 64x32 one,
    made once per context (the benchmark times drawing, not uploads)."""
    names = _TEXTURES.get(gl.__name__)
    if names is not None and all(gl.glIsTexture(t) for t in names):
        return names
    names = [int(t) for t in np.ravel(gl.glGenTextures(2))]
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 256, 256, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                          _floor_image())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    y, x = np.mgrid[0:32, 0:64]
    bands = np.stack([120 + 100 * ((x // 8) % 2), 100 + 120 * ((y // 8) % 2),
                      np.full_like(x, 200)], axis=2).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 64, 32, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    bands.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    _TEXTURES[gl.__name__] = names
    return names


def textured_720p(gl, glu, w, h):
    """A trilinear-mipmapped floor to the horizon (gluBuild2DMipmaps, MODULATE) and three lit
    textured spheres (gluSphere with gluQuadricTexture, 48 x 32)."""
    _camera(gl, glu, w, h, eye=(0, 1.2, 4), fovy=55)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(55, w / h, 0.3, 200)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    floor, ball = _textures(gl, glu)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, floor)
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    for (x, z, s, t) in ((-100, 4, 0, 0), (100, 4, 100, 0), (100, -100, 100, 52),
                         (-100, -100, 0, 52)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1, z)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2, 4, 3, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30)
    gl.glBindTexture(gl.GL_TEXTURE_2D, ball)
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, gl.GL_TRUE)
    for x, z in ((-1.6, -0.5), (0, -1.5), (1.6, -0.5)):
        gl.glPushMatrix()
        gl.glTranslatef(x, -0.2, z)
        gl.glRotatef(-90, 1, 0, 0)
        glu.gluSphere(q, 0.8, 48, 32)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(q)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_TEXTURE_2D)
