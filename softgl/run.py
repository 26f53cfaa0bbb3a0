"""``softgl run PROGRAM.py``: run an unmodified PyOpenGL + GLUT program on softgl.

The program's ``OpenGL.GL``, ``OpenGL.GLU`` and ``OpenGL.GLUT`` imports are served by softgl
(modules placed in sys.modules before it runs), and its glutMainLoop is driven offscreen by
softgl.glut: the frames it renders are written as a PNG (the last), or a GIF / MP4 (all of them).
"""
import ctypes
import os
import runpy
import sys
import traceback
import types

import numpy as np

_SOFTGL_DIR = os.path.dirname(os.path.abspath(__file__))

# PyOpenGL's GL type names, for programs that build arrays or casts with them
_GL_TYPES = {
    "GLfloat": ctypes.c_float, "GLdouble": ctypes.c_double, "GLclampf": ctypes.c_float,
    "GLclampd": ctypes.c_double, "GLint": ctypes.c_int, "GLuint": ctypes.c_uint,
    "GLshort": ctypes.c_short, "GLushort": ctypes.c_ushort, "GLbyte": ctypes.c_byte,
    "GLubyte": ctypes.c_ubyte, "GLsizei": ctypes.c_int, "GLenum": ctypes.c_uint,
    "GLboolean": ctypes.c_ubyte, "GLbitfield": ctypes.c_uint, "GLvoid": None,
}


# ... and its fixed-size array types (GLfloat_3, GLint_4, ...), which programs build vectors with
_GL_TYPES.update({f"{name}_{n}": ctype * n for name, ctype in list(_GL_TYPES.items())
                  if ctype is not None for n in (2, 3, 4, 16)})


def _as_8_bit(s, encoding="utf-8"):
    return s if isinstance(s, bytes) else str(s).encode(encoding)


# PyOpenGL's small helper modules programs import besides GL, GLU and GLUT
_BYTES = {"as_8_bit": _as_8_bit, "bytes": bytes, "unicode": str, "integer_types": (int,),
          "long": int}


def _as_int(value):
    """PyOpenGL's OpenGL._scalar.as_int: a glGet answer (a number or a 1-element array) as an
    int."""
    return int(np.asarray(value).reshape(-1)[0])


def _end_abandoned_block():
    """PyOpenGL's OpenGL.error.end_abandoned_block: nothing to end on softgl."""


class NullFunctionError(RuntimeError):
    """PyOpenGL's error for a GL function the implementation lacks."""


def _module(name, sources, extra=None):
    m = types.ModuleType(name)
    names = set()
    for src in sources:
        public = getattr(src, "__all__", None) or [n for n in vars(src) if not n.startswith("_")]
        for n in public:
            setattr(m, n, getattr(src, n))
            names.add(n)
    for n, v in (extra or {}).items():
        setattr(m, n, v)
        names.add(n)
    m.__all__ = sorted(names)
    m.__softgl__ = True
    return m


def _package(name):
    m = _module(name, [])
    m.__path__ = []
    return m


class _NullFunction:
    """A GL function PyOpenGL has and softgl does not: false, as PyOpenGL's null functions are
    (programs test ``if not glCreateShader:``), and a NullFunctionError when called."""

    def __init__(self, name):
        self.__name__ = name

    def __bool__(self):
        return False

    def __call__(self, *args, **kw):
        raise NullFunctionError(f"{self.__name__} is not provided by softgl run: softgl is the"
                                " fixed-function pipeline of OpenGL 1.x")

    def __repr__(self):
        return f"<null function {self.__name__} (not provided by softgl)>"


_STDLIB_MODULES = ("ctypes", "os", "sys", "logging", "traceback")
_CTYPES_NAMES = {"int32_t": ctypes.c_int32, "int64_t": ctypes.c_int64, "size_t": ctypes.c_size_t,
                 "c_char_p": ctypes.c_char_p, "c_int": ctypes.c_int, "c_ubyte": ctypes.c_ubyte,
                 "c_void_p": ctypes.c_void_p, "sizeof": ctypes.sizeof,
                 "ArgumentError": ctypes.ArgumentError}


def _gl_ctype(name):
    """A ctypes type for one of PyOpenGL's GL type names softgl has no entry for."""
    low = name.lower()
    for key, ctype in (("uint64", ctypes.c_uint64), ("int64", ctypes.c_int64),
                       ("ptr", ctypes.c_ssize_t), ("half", ctypes.c_ushort),
                       ("fixed", ctypes.c_int32), ("char", ctypes.c_char),
                       ("ulong", ctypes.c_ulong)):
        if key in low:
            return ctype
    return ctypes.c_void_p


def _pyopengl_name(name, kind, served, error_class):
    """softgl's value for a non-GL name that PyOpenGL's star import binds."""
    import importlib
    if kind.startswith("module:"):
        real = kind[len("module:"):]
        if real in _STDLIB_MODULES:
            return importlib.import_module(real)
        return served.get(real) or _module(real, [])
    if name in _CTYPES_NAMES:
        return _CTYPES_NAMES[name]
    if name in _GL_TYPES:
        return _GL_TYPES[name]
    if name.endswith(("Error", "error")) and kind == "type":
        return error_class
    if kind in ("PyCSimpleType", "PyCPointerType", "PyCArrayType"):
        return _gl_ctype(name)
    simple = {"bytes": bytes, "long": int, "unicode": str, "integer_types": (int,),
              "as_8_bit": _as_8_bit, "as_int": _as_int, "HAVE_FREEGLUT": True,
              "INITIALIZED": False, "GLUT_GUARD_CALLBACKS": False, "GLvoid": None,
              "buffer_offset": ctypes.c_void_p, "available": lambda *a: True,
              "ARRAY_TYPE_TO_CONSTANT": [], "Constant": int}
    if name in simple:
        return simple[name]
    return _NullFunction(name)


def _add_pyopengl_names(module, served, error_class):
    """Give a served module every public name PyOpenGL's star import binds (issue 16, item 7):
    PyOpenGL's value for a GL constant softgl lacks, a null function for a GL function,
    the module / ctypes type / helper for the others (``sys`` in OpenGL.GLUT, ``ctypes``, ...)."""
    from softgl.toolkits.pyopengl_names import NAMES
    table = NAMES[module.__name__]
    added = []
    for name, value in table["constants"].items():
        if not hasattr(module, name):
            setattr(module, name, value)
            added.append(name)
    for name in table["functions"]:
        if not hasattr(module, name):
            setattr(module, name, _NullFunction(name))
            added.append(name)
    for name, kind in table["other"].items():
        if not hasattr(module, name):
            setattr(module, name, _pyopengl_name(name, kind, served, error_class))
            added.append(name)
    module.__all__ = sorted(set(module.__all__) | set(added))


def install_pyopengl():
    """Put softgl's OpenGL, OpenGL.GL, OpenGL.GLU, OpenGL.GLUT and OpenGL.error in sys.modules
    (replacing PyOpenGL's for this process)."""
    import softgl
    from softgl import gl, glu, glut
    from softgl.api.texture import ARB_MULTITEXTURE
    from softgl.api import extensions
    from softgl.errors import GLError
    error = _module("OpenGL.error", [], {"GLError": GLError, "Error": GLError,
                                         "NullFunctionError": NullFunctionError,
                                         "end_abandoned_block": _end_abandoned_block})
    GL = _module("OpenGL.GL", [gl], {**_GL_TYPES, "as_8_bit": _as_8_bit})
    GLU = _module("OpenGL.GLU", [glu])
    GLUT = _module("OpenGL.GLUT", [glut], {"as_8_bit": _as_8_bit})
    constants = _module("OpenGL.constants", [], {**_GL_TYPES, **{
        n: getattr(gl, n) for n in ("GL_TRUE", "GL_FALSE", "GL_NONE")}})
    _bytes = _module("OpenGL._bytes", [], _BYTES)
    _scalar = _module("OpenGL._scalar", [], {"as_int": _as_int})
    raw = _module("OpenGL.raw", [])
    raw_gl = _module("OpenGL.raw.GL", [])
    raw_types = _module("OpenGL.raw.GL._types", [], _GL_TYPES)
    raw.__path__ = raw_gl.__path__ = []
    raw.GL, raw_gl._types = raw_gl, raw_types
    pkg = _module("OpenGL", [], {"GL": GL, "GLU": GLU, "GLUT": GLUT, "error": error,
                                 "constants": constants, "_bytes": _bytes,
                                 "_scalar": _scalar, "raw": raw,
                                 "ERROR_CHECKING": softgl.ERROR_CHECKING,
                                 "ERROR_LOGGING": False, "ERROR_ON_COPY": False,
                                 "CONTEXT_CHECKING": False, "FULL_LOGGING": False,
                                 "__version__": "3.1.10 (softgl)"})
    pkg.__path__ = []
    GL.__path__ = GLUT.__path__ = []              # packages, so their submodules resolve
    modules = {"OpenGL": pkg, "OpenGL.GL": GL, "OpenGL.GLU": GLU, "OpenGL.GLUT": GLUT,
               "OpenGL.error": error, "OpenGL.constants": constants, "OpenGL._bytes": _bytes,
               "OpenGL.GLUT.freeglut": GLUT, "OpenGL.GLUT.special": GLUT,
               "OpenGL.GLUT.fonts": GLUT, "OpenGL._scalar": _scalar, "OpenGL.raw": raw,
               "OpenGL.raw.GL": raw_gl, "OpenGL.raw.GL._types": raw_types}
    # GL_ARB_multitexture's names (glActiveTextureARB, GL_TEXTURE0_ARB, ...) for programs that
    # import OpenGL.GL.ARB.multitexture
    modules["OpenGL.GL.ARB.multitexture"] = _module("OpenGL.GL.ARB.multitexture", [],
                                                    ARB_MULTITEXTURE)
    modules["OpenGL.GL.ARB"] = _module("OpenGL.GL.ARB", [], {
        "multitexture": modules["OpenGL.GL.ARB.multitexture"]})
    modules["OpenGL.GL.ARB"].__path__ = []
    for m in (GL, GLU, GLUT):
        _add_pyopengl_names(m, modules, GLError)
    for ext in extensions.MODULES:                # OpenGL.GL.ARB.vertex_buffer_object & co.
        vendor, name = ext.split(".")
        if f"OpenGL.GL.{ext}" not in modules:
            modules[f"OpenGL.GL.{ext}"] = _module(f"OpenGL.GL.{ext}", [], extensions.names(ext, gl))
            setattr(modules.setdefault(f"OpenGL.GL.{vendor}", _package(f"OpenGL.GL.{vendor}")),
                    name, modules[f"OpenGL.GL.{ext}"])
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]                     # PyOpenGL's, if anything imported them
    sys.modules.update(modules)
    if not any(isinstance(f, _MissingOpenGL) for f in sys.meta_path):
        sys.meta_path.insert(0, _MissingOpenGL())


class _MissingOpenGL:
    """Import finder: a part of PyOpenGL softgl does not provide is a clear ImportError."""

    def find_spec(self, name, path=None, target=None):
        if (name == "OpenGL" or name.startswith("OpenGL.")) and name not in sys.modules:
            what = ("shaders and extensions" if ".GL." in name + "." else "this module")
            raise ImportError(f"softgl run does not provide {name}: softgl is the fixed-function"
                              f" pipeline of OpenGL 1.x (no {what})", name=name)
        return None


class FrameSink:
    """Collects the frames of a run: keeps the last, streams all of them to a GIF or MP4."""

    def __init__(self, output, frames, fps, progress=True):
        self.output = output
        self.kind = os.path.splitext(output)[1].lower() if output else None
        self.expected = frames
        self.fps = fps
        self.progress = progress and self.kind in (".gif", ".mp4")
        self.last = None
        self.count = 0
        self._writer = None
        self._shape = None
        # an animation is written beside its destination and renamed when complete
        self._partial = f"{output}.part{os.path.splitext(output)[1]}" if output else None

    def __call__(self, index, image):
        self.last = image                   # (a copy already: its RGB is taken when written)
        self.count += 1
        if self.kind in (".gif", ".mp4"):
            self._write(np.ascontiguousarray(image[..., :3]))
        if self.progress:
            n = max(self.expected, self.count)
            done = int(30 * self.count / n)
            print(f"\rsoftgl: frame {self.count}/{n} [{'#' * done}{'.' * (30 - done)}]",
                  end="", file=sys.stderr, flush=True)

    def _write(self, rgb):
        if self._writer is None:
            import imageio.v2 as imageio
            if self.kind == ".gif":
                self._writer = imageio.get_writer(self._partial, mode="I",
                                                  duration=1000.0 / self.fps, loop=0)
            else:
                self._writer = imageio.get_writer(self._partial, fps=self.fps, codec="libx264",
                                                  quality=8, macro_block_size=1,
                                                  pixelformat="yuv420p")
            h, w = rgb.shape[:2]
            if self.kind == ".mp4":              # yuv420p needs even dimensions
                h, w = h + h % 2, w + w % 2
            self._shape = (h, w)
        # every frame of an animation has the first one's size: a resized window's frames are
        # cropped or padded (at the top and right) to it
        h, w = self._shape
        rgb = rgb[:h, :w]
        if rgb.shape[:2] != (h, w):
            rgb = np.pad(rgb, ((0, h - rgb.shape[0]), (0, w - rgb.shape[1]), (0, 0)), mode="edge")
        self._writer.append_data(np.ascontiguousarray(rgb))

    @property
    def shape(self):
        """(height, width) of what is written: the animation's frames, or the last frame."""
        return self._shape or (self.last.shape[:2] if self.last is not None else (0, 0))

    def discard(self):
        """After a failed or interrupted run: no output file (a half-written animation is
        removed)."""
        if self._writer is not None:
            try:
                self._writer.close()
            finally:
                self._writer = None
                if os.path.exists(self._partial):
                    os.remove(self._partial)
        if self.progress and self.count:
            print(file=sys.stderr)

    def close(self):
        if self.progress and self.count:
            print(file=sys.stderr)
        if self._writer is not None:
            self._writer.close()
            self._writer = None
            os.replace(self._partial, self.output)
        elif self.kind is not None and self.last is not None:
            from PIL import Image
            Image.fromarray(np.ascontiguousarray(self.last[..., :3])).save(self.output)


def _program_traceback(exc):
    """The traceback of ``exc`` without softgl's and runpy's own frames."""
    tb = traceback.extract_tb(exc.__traceback__)
    keep = [f for f in tb if not os.path.abspath(f.filename).startswith(_SOFTGL_DIR)
            and os.path.basename(f.filename) != "runpy.py" and "frozen runpy" not in f.filename]
    lines = ["Traceback (most recent call last):\n"] + traceback.format_list(keep or tb)
    lines += traceback.format_exception_only(type(exc), exc)
    return "".join(lines)


def serve_toolkits(session):
    """Install the import hook that serves pygame, glfw and Tk for ``session``; returns it
    (and the servers, for what they made)."""
    from softgl import toolkits
    from softgl.toolkits import glfw as tk_glfw, pygame as tk_pygame, tk as tk_tk
    pygame_server, pygame_patches = tk_pygame.hook_entries(session)
    glfw_server, glfw_patches = tk_glfw.hook_entries(session)
    tk_server, tk_patches, tk_served, tk_paths = tk_tk.hook_entries(session)
    hook = toolkits.ImportHook({**pygame_patches, **glfw_patches, **tk_patches}, tk_served,
                               tk_paths)
    toolkits.install_hook(hook)
    return hook, (pygame_server, glfw_server, tk_server)


def _last_image(servers):
    """What a toolkit program's GL display shows, when it swapped no frame."""
    pygame_server, glfw_server, tk_server = servers
    if pygame_server.display is not None:
        return pygame_server.display.image()
    if glfw_server.windows:
        return glfw_server.windows[0].context.image()
    if tk_server.contexts and tk_server.contexts[0].context is not None:
        return tk_server.contexts[0].context.image()
    return None


def run(program, args=(), frames=1, output=None, size=None, keys=(), fps=30.0, window=False,
        progress=True, on_frame=None):
    """Run ``program`` (a path) as __main__ with ``args``; returns (exit status, FrameSink).
    ``on_frame(index, image)``, if given, also sees every frame."""
    from softgl.glut import window as glut_window
    from softgl.toolkits import FramesDone, Session, remove_hook
    cfg = glut_window.config
    sink = FrameSink(output, max(frames, len(keys) + 1), fps, progress)

    def frame(index, image):
        sink(index, image)
        if on_frame is not None:
            on_frame(index, image)
    cfg.frames, cfg.keys, cfg.size, cfg.fps = frames, list(keys), size, fps
    # a GLUT window shown live with nothing to write keeps no copy of its frames (the window
    # shows them from its colour buffer)
    cfg.on_frame = frame if output or on_frame is not None or not window else None
    cfg.managed = True
    if window:
        from softgl import viewer
        cfg.driver = viewer.run_window
    glut_window.state.reset()
    install_pyopengl()
    session = Session(frames, keys, size, fps, frame, window)
    hook, servers = serve_toolkits(session)
    old_argv, old_path = sys.argv, list(sys.path)
    sys.argv = [program, *args]
    sys.path.insert(0, os.path.dirname(os.path.abspath(program)))
    status = 0
    try:
        runpy.run_path(program, run_name="__main__")
    except SystemExit as e:                     # sys.exit() in the program: a clean end
        code = e.code
        status = code if isinstance(code, int) else (0 if code is None else 1)
        if not isinstance(code, (int, type(None))):
            print(code, file=sys.stderr)
    except (glut_window.LeaveMainLoop, FramesDone):
        pass
    except KeyboardInterrupt:
        sink.discard()
        raise
    except BaseException as e:                  # noqa: B902 - the program's own error
        sink.discard()
        print(_program_traceback(e), end="", file=sys.stderr)
        return 1, sink
    finally:
        sys.argv, sys.path[:] = old_argv, old_path
        cfg.driver, cfg.managed = None, False
        remove_hook(hook)
    if sink.count == 0:
        # the program drew without a main loop or a swap (or exited first): keep what its
        # window shows
        st = glut_window.state
        image = st.windows[min(st.windows)].context.image() if st.windows else \
            _last_image(servers)
        if image is not None:
            sink(0, image)
    sink.close()
    return status, sink
