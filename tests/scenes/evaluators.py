"""Scenes of the evaluators (5.1): the Red Book's bezcurve, bezsurf and bezmesh, and the other
map targets, mesh modes, rational maps, display lists and GL_EVAL_BIT."""
from . import scene
from .core import _clear

# the Red Book's control points (bezcurve.c, bezsurf.c / bezmesh.c)
CURVE = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]
SURFACE = [
    [[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
    [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
    [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
    [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]],
]


def _ortho(gl, w, h, s=5.0, depth=5.0):
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-s, s, -s * h / w, s * h / w, -depth, depth)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


@scene("eval_bezcurve", 200, 200)
def eval_bezcurve(gl, glu, w, h):
    """bezcurve.c: glEvalCoord1f in a line strip, the control points as points; then the same
    curve from glMapGrid1f / glEvalMesh1 (lines and points), coloured by a colour map."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, w, h)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(31):
        gl.glEvalCoord1f(i / 30.0)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for p in CURVE:
        gl.glVertex3fv(p)
    gl.glEnd()
    # the same curve, shifted, from the grid, with a colour map along it
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glTranslatef(0.5, -0.6, 0.0)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(24, 0.0, 1.0)
    gl.glLineWidth(2.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 24)
    gl.glTranslatef(0.0, -0.8, 0.0)
    gl.glPointSize(3.0)
    gl.glEvalMesh1(gl.GL_POINT, 4, 20)
    gl.glDisable(gl.GL_MAP1_COLOR_4)
    # a partial domain mapped onto another interval (u1 != 0), drawn with glEvalPoint1
    gl.glMap1d(gl.GL_MAP1_VERTEX_3, 2.0, 6.0, CURVE)
    gl.glMapGrid1d(10, 2.0, 6.0)
    gl.glColor3f(0.3, 0.8, 1.0)
    gl.glTranslatef(-0.5, 2.4, 0.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(11):
        gl.glEvalPoint1(i)
    gl.glEnd()


@scene("eval_bezsurf", 200, 200)
def eval_bezsurf(gl, glu, w, h):
    """bezsurf.c: a wireframe Bézier surface from glEvalCoord2f line strips, beside the same
    surface from glMapGrid2f / glEvalMesh2(GL_LINE) and (GL_POINT)."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, w, h, 4.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(-1.6, 1.2, 0.0)
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    for j in range(9):
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord2f(i / 30.0, j / 8.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord2f(j / 8.0, i / 30.0)
        gl.glEnd()
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.6, 1.2, 0.0)
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glColor3f(0.4, 1.0, 0.4)
    gl.glMapGrid2f(12, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_LINE, 0, 12, 0, 8)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -1.6, 0.0)
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glRotatef(60.0, 1.0, 0.3, 0.2)
    gl.glColor3f(1.0, 0.5, 0.2)
    gl.glPointSize(2.0)
    gl.glMapGrid2d(16, 0.0, 1.0, 16, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_POINT, 2, 14, 0, 16)
    gl.glPopMatrix()


def _bezmesh_lights(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)


@scene("eval_bezmesh_auto_normal", 240, 240)
def eval_bezmesh_auto_normal(gl, glu, w, h):
    """bezmesh.c: the lit surface, glEvalMesh2(GL_FILL) with GL_AUTO_NORMAL."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, w, h, 4.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    _bezmesh_lights(gl)
    gl.glPushMatrix()
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)
    gl.glPopMatrix()


@scene("eval_maps_rational_color_normal", 240, 180)
def eval_maps_rational_color_normal(gl, glu, w, h):
    """A rational (GL_MAP2_VERTEX_4) patch of unequal orders lit with auto normals; a patch with
    colour and normal maps (GL_MAP2_COLOR_4, GL_MAP2_NORMAL); a texture-coordinate map
    evaluated alongside (drawn untextured); a 1D normal map on lit lines."""
    _clear(gl, (0.05, 0.05, 0.1, 1))
    _ortho(gl, w, h, 4.0, 8.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    # 3 x 5 rational patch: weights vary, so the quotient-rule normal matters
    pts = []
    for i in range(3):
        row = []
        for j in range(5):
            wgt = 1.0 + 0.8 * ((i + j) % 2)
            x, y, z = -1.5 + 1.5 * i, -1.6 + 0.8 * j, 0.6 * ((i - 1) ** 2 - 0.5) * (j - 2)
            row.append([x * wgt, y * wgt, z * wgt, wgt])
        pts.append(row)
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0, 1, 0, 1, pts)
    gl.glEnable(gl.GL_MAP2_VERTEX_4)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(10, 0.0, 1.0, 14, 0.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(-1.9, 0.0, 0.0)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 10, 0, 14)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_MAP2_VERTEX_4)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    # colour and normal maps on a bilinear-by-cubic patch, colour material following the map
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0, 1, 0, 1,
               [[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 1]]])
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, 0, 1,
               [[[0, 0, 1], [0.5, 0, 1]], [[0, 0.6, 1], [-0.4, -0.4, 1]], [[0.3, 0.3, 1], [0, 0, 1]]])
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, [[[0, 0], [0, 1]], [[1, 0], [1, 1]]])
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    gl.glMapGrid2f(9, 0.0, 1.0, 9, 0.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(1.9, 0.2, 0.0)
    gl.glScalef(0.8, 0.8, 0.8)
    gl.glRotatef(-20.0, 1.0, 0.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 9, 0, 9)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    # the current colour and normal are what they were before the evaluations
    gl.glDisable(gl.GL_MAP2_COLOR_4)
    gl.glDisable(gl.GL_MAP2_NORMAL)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    # lit lines with a 1D normal map (the material set again: what colour material leaves
    # behind is another test's subject)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, [[-3.5, -2.2, 0], [0, -1.0, 0], [3.5, -2.2, 0]])
    gl.glMap1f(gl.GL_MAP1_NORMAL, 0.0, 1.0, [[-1, 0, 0.3], [0, 0, 1], [1, 0, 0.3]])
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_NORMAL)
    gl.glMapGrid1f(20, 0.0, 1.0)
    gl.glLineWidth(3.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 20)


@scene("eval_lists_and_attrib", 200, 160)
def eval_lists_and_attrib(gl, glu, w, h):
    """glMap / glMapGrid / glEvalMesh2 compiled into a display list and called twice (the mesh
    is evaluated when called, with the grid current then); glPushAttrib(GL_EVAL_BIT) restores
    the grid and the map enables; flat shading and culling of the evaluated strips."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, w, h, 4.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _bezmesh_lights(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEvalMesh2(gl.GL_FILL, 0, 6, 0, 6)
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(-1.9, 0.0, 0.0)
    gl.glScalef(0.8, 0.8, 0.8)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glMapGrid2f(14, 0.0, 1.0, 3, 0.0, 1.0)     # a finer grid for the second call only
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glPushMatrix()
    gl.glTranslatef(1.9, 0.0, 0.0)
    gl.glScalef(0.8, 0.8, 0.8)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glPopAttrib()                               # the 6 x 6 grid again
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.2, 0.9, 1.0)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -2.2, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glEvalMesh2(gl.GL_LINE, 0, 6, 0, 6)
    gl.glPopMatrix()


@scene("eval_coords_in_lists", 200, 160)
def eval_coords_in_lists(gl, glu, w, h):
    """glEvalCoord / glEvalPoint between glBegin and glEnd inside display lists, evaluated when
    the list is called: the map is loaded after the list is compiled and changed between calls
    (a colour map on for one call, GL_AUTO_NORMAL lit for another, the grid changed for
    glEvalPoint), plain glVertex calls mixed in, and a call with no vertex map enabled (its
    evaluations draw nothing; the glVertex calls still do)."""
    _clear(gl, (0, 0, 0, 1))
    _ortho(gl, w, h, 4.0)
    curve = gl.glGenLists(3)
    strip, surf = curve + 1, curve + 2
    gl.glNewList(curve, gl.GL_COMPILE)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glVertex3f(-4.0, -4.5, 0.0)                # a plain vertex first
    for i in range(21):
        gl.glEvalCoord1f(i / 20.0)
    gl.glVertex3f(4.0, -4.5, 0.0)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(strip, gl.GL_COMPILE)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(0, 11):
        gl.glEvalPoint1(i)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(surf, gl.GL_COMPILE)
    for j in range(6):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(7):
            gl.glEvalCoord2f(i / 6.0, j / 6.0)
            gl.glEvalCoord2f(i / 6.0, (j + 1) / 6.0)
        gl.glEnd()
    gl.glEndList()
    gl.glLineWidth(2.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 1.6, 0.0)
    gl.glCallList(curve)                          # no map enabled yet: the two plain vertices
    gl.glPopMatrix()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glPushMatrix()
    gl.glScalef(0.45, 0.45, 1.0)
    gl.glTranslatef(-4.5, 3.5, 0.0)
    gl.glCallList(curve)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glTranslatef(9.0, 0.0, 0.0)
    gl.glCallList(curve)                          # coloured by the map now
    gl.glDisable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(10, 0.0, 1.0)
    gl.glTranslatef(-9.0, -3.0, 0.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glCallList(strip)
    gl.glMapGrid1f(20, 0.0, 1.0)                  # half the curve from the same indices
    gl.glTranslatef(9.0, 0.0, 0.0)
    gl.glCallList(strip)
    gl.glPopMatrix()
    gl.glEnable(gl.GL_DEPTH_TEST)
    _bezmesh_lights(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, SURFACE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -1.6, 0.0)
    gl.glScalef(0.6, 0.6, 0.6)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)
    gl.glCallList(surf)
    gl.glPopMatrix()
