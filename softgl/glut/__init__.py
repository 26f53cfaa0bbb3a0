"""softgl.glut: GLUT (freeglut 3's API) over softgl, offscreen.  ``from softgl.glut import *``.

Windows are offscreen contexts; ``glutMainLoop`` runs the frames ``softgl run`` asks for (one
by default) on a virtual clock, or shows them live with ``softgl run --window``.
"""
from .api import *  # noqa: F401,F403
from .constants import *  # noqa: F401,F403
from .fonts import *  # noqa: F401,F403
from .shapes import *  # noqa: F401,F403
from . import api as _api, constants as _constants, fonts as _fonts, shapes as _shapes

__all__ = sorted({n for mod in (_api, _fonts, _shapes) for n in vars(mod)
                  if n.startswith("glut")} |
                 {n for n in vars(_constants) if n.startswith("GLUT_")} |
                 {n for n in vars(_fonts) if n.startswith("GLUT_")})
