"""Regenerate softgl/constants.py from the registry values PyOpenGL carries (dev tool only)."""
import importlib
from OpenGL import constant

names = {}
for mod in ["GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5"]:
    m = importlib.import_module("OpenGL.raw.GL.VERSION." + mod)
    for k, v in vars(m).items():
        if k.startswith("GL_") and isinstance(v, constant.Constant) and k not in ("GL_TRUE", "GL_FALSE"):
            names.setdefault(k, int(v))
for k, v in sorted(names.items(), key=lambda kv: (kv[1], kv[0])):
    print(f"{k} = 0x{v:X}")
