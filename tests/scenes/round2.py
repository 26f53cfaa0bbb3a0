"""Issue 16's small cases against Mesa: colour material left unchanged (bug 5), quads under
mixed polygon modes (bug 6), a mesh drawn from buffer objects."""
import numpy as np

from . import scene


@scene("bug6_mixed_polygon_modes", 160, 120)
def mixed_polygon_modes(gl, glu, w, h):
    """Front faces outlined, back faces filled: Mesa's unfilled stage splits each quad as
    (v0, v1, v3) + (v1, v2, v3), which shows in the smooth colours of the filled back faces."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_QUADS)
    for x0, ccw in ((10, False), (85, True), (40, False)):
        y0 = 10 if x0 != 40 else 65
        corners = [(x0, y0), (x0 + 60, y0 + 5), (x0 + 55, y0 + 45), (x0 + 5, y0 + 40)]
        if not ccw:
            corners = corners[::-1]
        for (x, y), c in zip(corners, ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1))):
            gl.glColor3f(*c)
            gl.glVertex2f(x, y)
    gl.glEnd()


def _torus(rings=18, sides=12, r0=0.62, r1=0.27):
    u = np.linspace(0, 2 * np.pi, rings, endpoint=False)
    v = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    normal = np.stack([np.cos(vv) * np.cos(uu), np.cos(vv) * np.sin(uu), np.sin(vv)], -1)
    centre = np.stack([r0 * np.cos(uu), r0 * np.sin(uu), np.zeros_like(uu)], -1)
    pos = centre + r1 * normal
    i, j = np.meshgrid(np.arange(rings), np.arange(sides), indexing="ij")
    a = i * sides + j
    b = ((i + 1) % rings) * sides + j
    c = ((i + 1) % rings) * sides + (j + 1) % sides
    d = i * sides + (j + 1) % sides
    tris = np.stack([a, b, c, a, c, d], -1).reshape(-1, 3)
    color = np.stack([0.5 + 0.5 * np.cos(uu), 0.5 + 0.5 * np.sin(vv), 0.6 + 0 * uu, 1 + 0 * uu],
                     -1)
    return (pos.reshape(-1, 3).astype(np.float32), normal.reshape(-1, 3).astype(np.float32),
            (color.reshape(-1, 4) * 255).astype(np.uint8), tris.astype(np.uint16))


@scene("vbo_mesh", 200, 150)
def vbo_mesh(gl, glu, w, h):
    """A lit torus from buffer objects: positions and normals interleaved in one array buffer
    (stride 24), colours after 16 bytes of padding in another, indices at an offset of an
    element array buffer; part of the colours rewritten by glBufferSubData after
    glColorPointer, part of the positions through glMapBuffer."""
    import ctypes
    pos, normal, color, tris = _torus()
    inter = np.hstack([pos, normal]).astype(np.float32)
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40, w / h, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0, -2.2, 2.0, 0, 0, 0, 0, 0, 1)
    names = gl.glGenBuffers(3)
    vbo, cbo, ebo = (int(n) for n in names)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, inter.nbytes, inter, gl.GL_STATIC_DRAW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 24, None)
    gl.glNormalPointer(gl.GL_FLOAT, 24, ctypes.c_void_p(12))
    # the first vertices moved up through a mapped buffer
    ptr = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    lifted = inter[:30].copy()
    lifted[:, 2] += 0.25
    ctypes.memmove(ptr, lifted.ctypes.data, lifted.nbytes)
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, cbo)
    padded = np.concatenate([np.zeros(16, np.uint8), color.reshape(-1)])
    gl.glBufferData(gl.GL_ARRAY_BUFFER, padded.nbytes, padded, gl.GL_DYNAMIC_DRAW)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(16))
    red = np.tile(np.array([255, 40, 40, 255], np.uint8), 40)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 16 + 4 * 50, red.nbytes, red)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ebo)
    idx = np.concatenate([np.zeros(6, np.uint16), tris.reshape(-1)])
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glDrawElements(gl.GL_TRIANGLES, tris.size - 60, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(12))
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDeleteBuffers(3, names)


@scene("bug5_color_material_unchanged", 200, 100)
def color_material_unchanged(gl, glu, w, h):
    """Red Book colormat.c's start: diffuse 0.5 set by glMaterial, then glColorMaterial and
    glEnable(GL_COLOR_MATERIAL) with the current colour still (1, 1, 1, 1).  Mesa commits the
    pending glMaterial after the enable's colour, so the first sphere is lit with 0.5; the
    second sphere calls glColor with the current colour inside glBegin/glEnd, which Mesa sends
    per vertex (diffuse 1); the third follows a changed glColor."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-3, 3, -1.5, 1.5, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 25.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    q = glu.gluNewQuadric()
    gl.glTranslatef(-2, 0, 0)
    glu.gluSphere(q, 0.9, 24, 12)
    gl.glTranslatef(2, 0, 0)
    gl.glBegin(gl.GL_TRIANGLE_FAN)                   # a lit disc, glColor equal to current
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex3f(0, 0, 0)
    for k in range(25):
        a = k * 2 * np.pi / 24
        gl.glNormal3f(0.6 * np.cos(a), 0.6 * np.sin(a), 0.8)
        gl.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), 0)
    gl.glEnd()
    gl.glTranslatef(2, 0, 0)
    gl.glColor4f(0.2, 0.6, 0.3, 1.0)
    glu.gluSphere(q, 0.9, 24, 12)
    glu.gluDeleteQuadric(q)
