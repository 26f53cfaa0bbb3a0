"""Scenes of the fog coordinate as the fog source (GL 1.4 glFogCoord, EXT_fog_coord):
glFog(GL_FOG_COORD_SRC, GL_FOG_COORD) with per-vertex and current coordinates, arrays, display
lists, lines and points, and the switch back to GL_FRAGMENT_DEPTH."""
import numpy as np

from . import scene
from .core import _clear, perspective
from .lighting import sphere as _sphere


def _fog(gl, mode=None, start=0.0, end=1.0, density=0.8, color=(0.6, 0.3, 0.0, 1.0)):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR if mode is None else mode)
    gl.glFogfv(gl.GL_FOG_COLOR, color)
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)
    gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)


def _room(gl):
    """NeHe lesson 41's volumetric-fog room: walls fogged by coordinates 1 at the back, 0 at
    the front, colours per vertex."""
    walls = [((-2.5, -2.5, -15), (2.5, -2.5, -15), (2.5, 2.5, -15), (-2.5, 2.5, -15), 1, 1, 1, 1),
             ((-2.5, -2.5, -15), (2.5, -2.5, -15), (2.5, -2.5, 15), (-2.5, -2.5, 15), 1, 1, 0, 0),
             ((-2.5, 2.5, -15), (2.5, 2.5, -15), (2.5, 2.5, 15), (-2.5, 2.5, 15), 1, 1, 0, 0),
             ((2.5, -2.5, 15), (2.5, 2.5, 15), (2.5, 2.5, -15), (2.5, -2.5, -15), 0, 0, 1, 1),
             ((-2.5, -2.5, 15), (-2.5, 2.5, 15), (-2.5, 2.5, -15), (-2.5, -2.5, -15), 0, 0, 1, 1)]
    for k, (a, b, c, d, fa, fb, fc, fd) in enumerate(walls):
        gl.glBegin(gl.GL_QUADS)
        for v, f, col in ((a, fa, (0.9, 0.9, 0.9)), (b, fb, (0.5, 0.8, 0.9)),
                          (c, fc, (0.9, 0.5, 0.3)), (d, fd, (0.4, 0.9, 0.4))):
            gl.glColor3f(*col)
            gl.glFogCoordf(f)
            gl.glVertex3f(*v)
        gl.glEnd()


@scene("fog_coord_room")
def fog_coord_room(gl, glu, w, h):
    """Linear fog from per-vertex coordinates, lesson-41 style, then EXP and EXP2 patches with
    coordinates below 0 (fogged by |c|) and beyond the end (all fog colour)."""
    _clear(gl, (0.0, 0.0, 0.0, 1.0))
    perspective(gl, glu, w, h, 45, 0.1, 100)
    _fog(gl)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
    gl.glTranslatef(0, 0, -19)
    gl.glRotatef(20, 0, 1, 0)
    _room(gl)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -6)
    for k, mode in enumerate((gl.GL_EXP, gl.GL_EXP2)):
        gl.glFogi(gl.GL_FOG_MODE, mode)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(7):
            x = -2.2 + 0.7 * i
            gl.glColor3f(0.2, 0.4 + 0.08 * i, 1.0)
            gl.glFogCoordf(-3.0 + 1.0 * i)                 # -3 .. 3: |c| fogs both ends
            gl.glVertex3f(x, -1.6 + 0.9 * k, 0)
            gl.glFogCoordf(0.5 * i)
            gl.glVertex3f(x, -1.0 + 0.9 * k, 0)
        gl.glEnd()


@scene("fog_coord_current")
def fog_coord_current(gl, glu, w, h):
    """The current fog coordinate, set outside glBegin, for lit spheres, lines and points
    (one value for every vertex); glPushAttrib(GL_FOG_BIT) and the return to fog by depth."""
    _clear(gl, (0.2, 0.2, 0.25, 1))
    perspective(gl, glu, w, h, 50, 1, 40)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
    _fog(gl, start=1.0, end=9.0, color=(0.2, 0.2, 0.25, 1))
    for k, c in enumerate((0.0, 3.0, -6.0, 12.0)):
        gl.glFogCoordf(c)
        gl.glLoadIdentity()
        gl.glTranslatef(-2.4 + 1.6 * k, 0.9, -6.0)
        _sphere(gl, 0.7, 14, 10)
    gl.glPushAttrib(gl.GL_FOG_BIT)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FRAGMENT_DEPTH)   # by depth again: far ones fade
    for k in range(3):
        gl.glLoadIdentity()
        gl.glTranslatef(-2.0 + 2.0 * k, -0.6, -3.0 - 2.5 * k)
        _sphere(gl, 0.5, 12, 8)
    gl.glPopAttrib()                                        # the fog coordinate source back
    gl.glDisable(gl.GL_LIGHTING)
    gl.glLoadIdentity()
    gl.glLineWidth(2)
    gl.glPointSize(3)
    gl.glFogCoordf(4.0)
    gl.glColor3f(1, 1, 0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-3, -2.2, -6)
    gl.glVertex3f(3, -2.2, -6)
    gl.glFogCoordf(0.0)                                     # a fog coordinate per vertex
    gl.glVertex3f(-3, -1.8, -6)
    gl.glFogCoordf(9.0)
    gl.glVertex3f(3, -1.8, -6)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    for i in range(12):
        gl.glFogCoordf(0.8 * i)
        gl.glVertex3f(-3 + 0.5 * i, -2.6, -6)
    gl.glEnd()


def _grid(n=9):
    """An n x n grid of vertices in [-1, 1]^2, its fog coordinates and triangle indices."""
    t = np.linspace(-1, 1, n)
    x, y = np.meshgrid(t, t)
    pos = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1).astype(np.float32)
    fog = (4.0 * (x * x + y * y)).ravel().astype(np.float32)
    color = np.stack([0.5 + 0.5 * x.ravel(), 0.5 + 0.5 * y.ravel(), np.full(n * n, 0.8)], 1)
    idx = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            idx += [a, a + 1, a + n + 1, a, a + n + 1, a + n]
    return pos, fog, color.astype(np.float32), np.array(idx, np.uint16)


@scene("fog_coord_arrays")
def fog_coord_arrays(gl, glu, w, h):
    """glFogCoordPointer with glDrawElements (floats), glDrawArrays (doubles, a stride), a
    buffer object offset, and glArrayElement."""
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    _fog(gl, start=0.0, end=8.0, color=(0.9, 0.9, 0.9, 1))
    pos, fog, color, idx = _grid()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, color)
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, fog)
    gl.glTranslatef(-1.2, 0.6, -5)
    gl.glScalef(0.55, 0.55, 1)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_SHORT, idx)
    # doubles with a stride: every other value of an interleaved (fog, padding) array
    fog2 = np.zeros((len(fog), 2), np.float64)
    fog2[:, 0] = 8.0 - fog
    gl.glFogCoordPointer(gl.GL_DOUBLE, 16, fog2)
    gl.glLoadIdentity()
    gl.glTranslatef(1.2, 0.6, -5)
    gl.glScalef(0.55, 0.55, 1)
    gl.glDrawArrays(gl.GL_POINTS, 0, len(pos))
    gl.glPointSize(4)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 18)           # the first two rows, as a strip
    # the fog coordinates from a buffer object
    buf = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, fog[::-1].copy().nbytes, fog[::-1].copy(),
                    gl.GL_STATIC_DRAW)
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, None)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glLoadIdentity()
    gl.glTranslatef(-1.2, -0.7, -5)
    gl.glScalef(0.55, 0.55, 1)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_SHORT, idx)
    # glArrayElement: the fog coordinate array element becomes the current fog coordinate
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, fog)
    gl.glLoadIdentity()
    gl.glTranslatef(1.2, -0.7, -5)
    gl.glScalef(0.55, 0.55, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in idx[:60]:
        gl.glArrayElement(int(i))
    gl.glEnd()
    gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDeleteBuffers(1, [buf])


@scene("fog_coord_lists")
def fog_coord_lists(gl, glu, w, h):
    """Fog coordinates in display lists: a glBegin whose first vertices take the coordinate
    current when the list is called, one set outside glBegin inside the list, and the value a
    list leaves current."""
    _clear(gl)
    perspective(gl, glu, w, h, 45, 1, 20)
    _fog(gl, start=0.0, end=6.0, color=(0.1, 0.6, 0.2, 1))
    strip = gl.glGenLists(2)
    gl.glNewList(strip, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(6):
        if i == 3:
            gl.glFogCoordf(5.0)                      # the first 6 vertices: current at the call
        gl.glColor3f(1.0, 0.3 + 0.1 * i, 0.2)
        gl.glVertex3f(-1 + 0.4 * i, -0.3, 0)
        gl.glVertex3f(-1 + 0.4 * i, 0.3, 0)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(strip + 1, gl.GL_COMPILE)
    gl.glFogCoordf(2.5)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.5, 1.0)
    gl.glVertex3f(-0.8, -0.3, 0)
    gl.glVertex3f(0.8, -0.3, 0)
    gl.glFogCoordf(0.0)
    gl.glVertex3f(0.0, 0.4, 0)
    gl.glEnd()
    gl.glEndList()
    gl.glFogCoordf(1.0)
    for k, c in enumerate((0.0, 4.0)):
        gl.glFogCoordf(c)
        gl.glLoadIdentity()
        gl.glTranslatef(-1.1 + 2.2 * k, 0.8, -5)
        gl.glCallList(strip)
        gl.glTranslatef(0, -0.9, 0)
        gl.glBegin(gl.GL_QUADS)                      # the value the strip list left: 5
        gl.glColor3f(1, 1, 1)
        for x, y in ((-0.9, -0.2), (0.9, -0.2), (0.9, 0.2), (-0.9, 0.2)):
            gl.glVertex3f(x, y, 0)
        gl.glEnd()
    gl.glLoadIdentity()
    gl.glTranslatef(0, -1.3, -5)
    gl.glCallList(strip + 1)
    gl.glTranslatef(0, -0.6, 0)
    gl.glScalef(0.5, 0.5, 1)
    # (not right after strip + 1: Mesa then fills the first vertices with 2.5, the value of the
    # glFogCoord that list makes outside glBegin, though it leaves 0 current - glGet says so)
    gl.glFogCoordf(1.5)
    gl.glCallList(strip)
    gl.glDeleteLists(strip, 2)
