"""softgl: the OpenGL fixed-function pipeline in Python, offscreen, on any CPU.

    import softgl
    from softgl.gl import *
    from softgl.glu import *
    ctx = softgl.Context(640, 480)      # becomes current
    ...
    ctx.save("out.png")
"""
from .context import Context, current_or_none as current_context
from .errors import GLError, NoContextError
from .geometry.shadow import plane_from_point_normal, shadow_matrix
from . import explain as _explain  # noqa: E402,F401  (Context(record=True): softgl.explain)

ERROR_CHECKING = True
"""As PyOpenGL's OpenGL.ERROR_CHECKING: when true a GL error raises GLError at the call;
when false it is only recorded for glGetError."""

__version__ = "0.1.0"
__all__ = ["Context", "GLError", "NoContextError", "ERROR_CHECKING", "current_context",
           "plane_from_point_normal", "shadow_matrix"]
