"""PyOpenGL's convenience names (glColor, glVertex, glRotate, glLight, ...), so that classic
programs run.

PyOpenGL adds type-generic wrappers to the GL namespace: ``glColor(*args)`` picks glColor3/4
from the argument count, ``glRotate`` is glRotated, and so on.
"""
import numpy as np

from .. import constants as C
from . import geometry, lighting, matrix, pixels, query, state


def _by_count(name, table):
    def call(*args):
        if len(args) == 1 and isinstance(args[0], (list, tuple, np.ndarray)):
            args = tuple(np.asarray(args[0]).reshape(-1))
        f = table.get(len(args))
        if f is None:
            raise TypeError(f"{name} takes {', '.join(map(str, sorted(table)))} values,"
                            f" got {len(args)}")
        return f(*args)
    call.__name__ = call.__qualname__ = name
    return call


g = vars(geometry)
glColor = _by_count("glColor", {3: g["glColor3d"], 4: g["glColor4d"]})
glVertex = _by_count("glVertex", {2: g["glVertex2d"], 3: g["glVertex3d"], 4: g["glVertex4d"]})
glNormal = _by_count("glNormal", {3: g["glNormal3d"]})
glTexCoord = _by_count("glTexCoord", {n: g[f"glTexCoord{n}d"] for n in (1, 2, 3, 4)})
glRasterPos = _by_count("glRasterPos", {n: vars(pixels)[f"glRasterPos{n}d"] for n in (2, 3, 4)})
glRect = geometry.glRectd
glRotate = matrix.glRotated
glTranslate = matrix.glTranslated
glScale = matrix.glScaled
glMultMatrix = matrix.glMultMatrixd
glLoadMatrix = matrix.glLoadMatrixd
glLight = lighting.glLightfv
glMaterial = lighting.glMaterialfv
glFog = state.glFogfv


def glColorPointerd(pointer):
    a = np.asarray(pointer, dtype=np.float64)
    geometry.glColorPointer(a.shape[-1] if a.ndim > 1 else 4, C.GL_DOUBLE, 0, a)


def _read_pixels_as(gltype, name):
    def read(x, y, width, height, format):
        return query.glReadPixels(x, y, width, height, format, gltype)
    read.__name__ = read.__qualname__ = name
    read.__doc__ = f"PyOpenGL's typed glReadPixels: the type {name[12:]}."
    return read


glReadPixelsf = _read_pixels_as(C.GL_FLOAT, "glReadPixelsf")
glReadPixelsub = _read_pixels_as(C.GL_UNSIGNED_BYTE, "glReadPixelsub")
glReadPixelsui = _read_pixels_as(C.GL_UNSIGNED_INT, "glReadPixelsui")
glReadPixelsus = _read_pixels_as(C.GL_UNSIGNED_SHORT, "glReadPixelsus")
