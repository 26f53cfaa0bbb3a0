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
