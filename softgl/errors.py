"""GL errors: softgl.GLError mirrors PyOpenGL's OpenGL.error.GLError."""
from . import constants as C

DESCRIPTIONS = {
    C.GL_INVALID_ENUM: b"invalid enumerant",
    C.GL_INVALID_VALUE: b"invalid value",
    C.GL_INVALID_OPERATION: b"invalid operation",
    C.GL_STACK_OVERFLOW: b"stack overflow",
    C.GL_STACK_UNDERFLOW: b"stack underflow",
    C.GL_OUT_OF_MEMORY: b"out of memory",
}


class GLError(Exception):
    """A GL error raised by a call, with PyOpenGL's fields.

    err: the GL error code; description: its text (bytes, as PyOpenGL's gluErrorString);
    baseOperation: the gl* function; cArguments: the arguments it was called with.
    """

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None,
                 pyArgs=None, cArgs=None, description=None):
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = description if description is not None else DESCRIPTIONS.get(err)
        super().__init__(str(self))

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return (f"GLError(\n\terr = {self.err},\n\tdescription = {self.description!r},\n"
                f"\tbaseOperation = {name},\n\tcArguments = {self.cArguments}\n)")

    __repr__ = __str__


class NoContextError(RuntimeError):
    """A gl* call was made with no current softgl context in this thread."""


class _Reject(Exception):
    """Internal: an entry point found misuse; carries the GL error code to record."""

    def __init__(self, code):
        self.code = code
