"""softgl.gl: the OpenGL 1.x names with PyOpenGL's signatures (use as ``from softgl.gl import *``)."""
from .constants import *  # noqa: F401,F403
from .api.accum import *  # noqa: F401,F403
from .api.attrib import *  # noqa: F401,F403
from .api.buffers import *  # noqa: F401,F403
from .api.compat import *  # noqa: F401,F403
from .api.eval import *  # noqa: F401,F403
from .api.extensions import *  # noqa: F401,F403
from .api.geometry import *  # noqa: F401,F403
from .api.lighting import *  # noqa: F401,F403
from .api.lists import *  # noqa: F401,F403
from .api.matrix import *  # noqa: F401,F403
from .api.pixels import *  # noqa: F401,F403
from .api.query import *  # noqa: F401,F403
from .api.select import *  # noqa: F401,F403
from .api.state import *  # noqa: F401,F403
from .api.texture import *  # noqa: F401,F403
from .errors import GLError  # noqa: F401

from .api import accum as _ac, attrib as _a, buffers as _b, compat as _c, eval as _e, extensions as _x, geometry as _g, lighting as _l, lists as _li, matrix as _m, \
    pixels as _p, query as _q, select as _sel, state as _s, texture as _t

__all__ = sorted({n for mod in (_ac, _a, _b, _c, _e, _x, _g, _l, _li, _m, _p, _q, _sel, _s, _t) for n in vars(mod)
                  if n.startswith("gl") and callable(getattr(mod, n))}
                 | {n for n in globals() if n.startswith("GL_")} | {"GLError"})
