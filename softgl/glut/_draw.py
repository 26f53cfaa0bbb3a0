"""How freeglut draws its shapes: from client arrays, with glDrawArrays or glDrawElements."""
import numpy as np

from .. import constants as C
from .. import gl

f32 = np.float32


def draw_arrays(vertices, normals, mode, parts=None, count=None, texcoords=None):
    """Draw ``vertices``/``normals`` (float32 (N, 3)) from client arrays, as freeglut does:
    glDrawArrays over everything (parts None), or glDrawElements of each row of ``parts``;
    with ``texcoords`` ((N, 2)) a texture-coordinate array too, on the client-active unit
    (fghDrawGeometrySolid11, for the teapot)."""
    gl.glEnableClientState(C.GL_VERTEX_ARRAY)
    gl.glEnableClientState(C.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, C.GL_FLOAT, 0, np.ascontiguousarray(vertices, f32))
    gl.glNormalPointer(C.GL_FLOAT, 0, np.ascontiguousarray(normals, f32))
    if texcoords is not None:
        gl.glEnableClientState(C.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, C.GL_FLOAT, 0, np.ascontiguousarray(texcoords, f32))
    try:
        if parts is None:
            if count is None:
                gl.glDrawArrays(mode, 0, len(vertices))
            else:
                for first in range(0, len(vertices), count):
                    gl.glDrawArrays(mode, first, count)
        else:
            for row in np.atleast_2d(parts):
                gl.glDrawElements(mode, len(row), C.GL_UNSIGNED_SHORT, row.astype(np.uint16))
    finally:
        gl.glDisableClientState(C.GL_VERTEX_ARRAY)
        gl.glDisableClientState(C.GL_NORMAL_ARRAY)
        if texcoords is not None:
            gl.glDisableClientState(C.GL_TEXTURE_COORD_ARRAY)
