"""Matrix stacks: glMatrixMode, load/mult, push/pop, and the transforms of 2.11.2."""
import functools
import math

import numpy as np

from .. import constants as C
from ..geometry import matrices as M
from ._entry import as_enum, as_float, as_vector, entry, reject


def _quietly(f):
    """``f`` under np.errstate(all="ignore"): NaN / inf matrices are the user's to make.  NumPy
    2's errstate decorator (a token per call: thread-safe) costs 0.5 us less per call than a
    with-block - a glTranslate / glRotate costs 3 to 4; NumPy 1's keeps its state on the
    instance, so there the with-block."""
    if int(np.__version__.split(".")[0]) >= 2:
        return np.errstate(all="ignore")(f)

    @functools.wraps(f)
    def quiet(*args):
        with np.errstate(all="ignore"):
            return f(*args)
    return quiet


@_quietly
def _mult(ctx, m):
    st = ctx.state
    stack = st.stacks[st.matrix_mode].stack      # (the current stack's list: top is [-1])
    stack[-1] = stack[-1] @ m


@entry
def glMatrixMode(ctx, mode):
    mode = as_enum(mode, "mode")
    if mode not in ctx.state.stacks:
        reject(C.GL_INVALID_ENUM)
    ctx.state.matrix_mode = mode


@entry
def glLoadIdentity(ctx):
    ctx.state.current_stack.top = np.eye(4)


@entry
def glLoadMatrixf(ctx, m):
    # (a copy, in the view's memory order: the matrix must not follow the caller's array)
    ctx.state.current_stack.top = np.array(M.from_gl(as_vector(m, 16, "matrix")), order="K")


@entry
def glMultMatrixf(ctx, m):
    _mult(ctx, M.from_gl(as_vector(m, 16, "matrix")))


glLoadMatrixd = glLoadMatrixf
glMultMatrixd = glMultMatrixf


@entry
def glLoadTransposeMatrixf(ctx, m):
    ctx.state.current_stack.top = as_vector(m, 16, "matrix").reshape(4, 4).copy()


@entry
def glMultTransposeMatrixf(ctx, m):
    _mult(ctx, as_vector(m, 16, "matrix").reshape(4, 4).copy())


glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf


@entry
def glPushMatrix(ctx):
    st = ctx.state
    stack = st.stacks[st.matrix_mode]
    matrices = stack.stack
    if len(matrices) >= stack.max_depth:
        reject(C.GL_STACK_OVERFLOW)
    # (the matrices are never written in place - each call stores a new array - so the
    # pushed copy can be the same array)
    matrices.append(matrices[-1])


@entry
def glPopMatrix(ctx):
    st = ctx.state
    matrices = st.stacks[st.matrix_mode].stack
    if len(matrices) <= 1:
        reject(C.GL_STACK_UNDERFLOW)
    matrices.pop()


@entry
def glTranslatef(ctx, x, y, z):
    if type(x) is not float or type(y) is not float or type(z) is not float:
        x, y, z = as_float(x), as_float(y), as_float(z)
    _mult(ctx, M.translate(x, y, z))


@entry
def glScalef(ctx, x, y, z):
    _mult(ctx, M.scale(as_float(x), as_float(y), as_float(z)))


# glRotate's matrices by their (angle, x, y, z): programs rotate by the same angles frame after
# frame (each object its own), and a lookup costs a fifth of building the matrix.  The arrays
# are shared: no call writes a matrix in place.
_ROTATIONS = {}
_ROTATIONS_KEPT = 1024


@entry
def glRotatef(ctx, angle, x, y, z):
    a, x, y, z = as_float(angle), as_float(x), as_float(y), as_float(z)
    key = (a, x, y, z)
    if not (a and x and y and z):              # a zero's sign reaches the matrix's zeros
        key += (math.copysign(1.0, a), math.copysign(1.0, x), math.copysign(1.0, y),
                math.copysign(1.0, z))
    m = _ROTATIONS.get(key)
    if m is None:
        m = M.rotate(a, x, y, z)
        if len(_ROTATIONS) >= _ROTATIONS_KEPT:
            _ROTATIONS.clear()
        _ROTATIONS[key] = m
    _mult(ctx, m)


glTranslated, glScaled, glRotated = glTranslatef, glScalef, glRotatef


@entry
def glFrustum(ctx, left, right, bottom, top, zNear, zFar):
    l, r, b, t, n, f = (as_float(v) for v in (left, right, bottom, top, zNear, zFar))
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        reject(C.GL_INVALID_VALUE)
    _mult(ctx, M.frustum(l, r, b, t, n, f))


@entry
def glOrtho(ctx, left, right, bottom, top, zNear, zFar):
    l, r, b, t, n, f = (as_float(v) for v in (left, right, bottom, top, zNear, zFar))
    if l == r or b == t or n == f:
        reject(C.GL_INVALID_VALUE)
    _mult(ctx, M.ortho(l, r, b, t, n, f))
