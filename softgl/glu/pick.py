"""gluPickMatrix (GLU 1.3, 4.1): restrict drawing to a small region of the viewport, for
selection.  SGI's GLU (libutil/project.c) multiplies a translation and a scale, in float."""
from ..api._entry import as_float, as_vector
from ..api.matrix import glScalef, glTranslatef

__all__ = ["gluPickMatrix"]


def gluPickMatrix(x, y, delX, delY, viewport):
    """The region centred on window (x, y), delX by delY pixels, of ``viewport`` (x, y, w, h)
    is mapped onto the whole view volume; nothing happens when delX or delY is not positive."""
    x, y, dx, dy = (as_float(v, n) for v, n in ((x, "x"), (y, "y"), (delX, "delX"),
                                                 (delY, "delY")))
    vx, vy, vw, vh = (int(v) for v in as_vector(viewport, 4, "viewport"))
    if dx <= 0 or dy <= 0:
        return
    glTranslatef((vw - 2 * (x - vx)) / dx, (vh - 2 * (y - vy)) / dy, 0)
    glScalef(vw / dx, vh / dy, 1.0)
