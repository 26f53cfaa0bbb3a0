"""Display lists (5.4): glNewList / glEndList record, glCallList replays.

A list holds two kinds of entries: GL calls, kept with a copy of their arguments and replayed
through the same entry point (so errors arise on execution, as the spec says), and *batches*: the
vertices of a glBegin/glEnd pair or of a glDraw* call, gathered into arrays once when the list is
compiled and drawn as one batch each time it is called — never re-interpreted vertex by vertex.

The current colour, normal, texture and fog coordinates are list-relative: a vertex recorded before
any glColor in the list takes the colour current when the list is *called*.  While compiling, the current colour and
normal hold a NaN marker for "not set in this list"; vertices that carry it are filled in on
replay.  GL_COMPILE_AND_EXECUTE compiles, then calls the list at glEndList.
"""
import builtins

import numpy as np

from .. import constants as C
from .. import pipeline
from ..state.derived import CHANGED_ANY
from ..state.limits import MAX_LIST_NESTING
from .eval import evaluate_deferred
from .geometry import glColor4f
from ._entry import as_enum, as_int, entry, raise_deferred, reject

UNSET_COLOR = (float("nan"),) * 4
UNSET_NORMAL = (float("nan"),) * 3
UNSET_TEXCOORD = (float("nan"),) * 4
UNSET_FOG_COORD = float("nan")


def _same(a, b):
    return a is b or a == b


def _freeze(v):
    """A copy of an argument that later changes to the caller's object cannot reach."""
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, (list, tuple)):
        return tuple(_freeze(x) for x in v)
    if isinstance(v, (bytearray, memoryview)):
        return bytes(v)
    return v


class RecordedBatch:
    """The arrays of one recorded draw, and what replaying it does to the current state."""

    def __init__(self, batch, end_of_begin, final_color, final_normal, material_changes,
                 final_texcoords=None, final_fogcoord=None, evals=None):
        self.mode = batch.mode
        self.pos = np.ascontiguousarray(batch.pos_obj).copy()
        self.elements = None if batch.elements is None else batch.elements.copy()
        self.color, self.color_unset = self._split(batch.color)
        self.normal, self.normal_unset = self._split(batch.normal)
        # per unit: (coordinates, unset rows) of the units that have some, else None
        self.texcoord = None if batch.texcoord is None else [
            None if tc is None else self._split(tc) for tc in batch.texcoord]
        self.final_texcoords = final_texcoords    # {unit: (s, t, r, q)} set inside glBegin
        # glFogCoord inside glBegin: (values, unset rows), and the value it leaves current
        self.fogcoord = (None, None) if batch.fogcoord is None else \
            self._split(np.reshape(batch.fogcoord, (-1, 1)))
        self.final_fogcoord = final_fogcoord
        # glEvalCoord / glEvalPoint inside glBegin: (row, dims, point, args) of the placeholder
        # vertices, evaluated when the list is called (softgl.api.eval.evaluate_deferred)
        self.evals = evals
        self.end_of_begin = end_of_begin          # glEnd's effects apply after drawing
        self.final_color = final_color
        self.final_normal = final_normal
        self.material_changes = material_changes

    @staticmethod
    def _split(a):
        a = np.array(a, np.float64)
        unset = np.isnan(a[:, 0])
        if unset.all():
            return None, None                     # every vertex takes the current value
        return a, (unset if unset.any() else None)

    def _fill(self, a, unset, current):
        if a is None:
            return np.array([current], np.float64)
        if unset is None:
            return a
        a = a.copy()
        a[unset] = current
        return a

    def replay(self, ctx):
        st = ctx.state
        lm = st.lighting
        materials = None
        if self.material_changes:
            materials = ((lm.front.copy(), lm.back.copy()), self.material_changes)
        texcoord = None
        if self.texcoord is not None:
            units = st.texture.units
            texcoord = [None if tc is None or tc[0] is None else
                        self._fill(tc[0], tc[1], units[u].texcoord)
                        for u, tc in enumerate(self.texcoord)]
        fog, fog_unset = self.fogcoord
        fogcoord = None if fog is None else self._fill(fog, fog_unset, st.fog_coord)[:, 0]
        batch = pipeline.Batch(self.mode, self.pos, self._fill(self.color, self.color_unset, st.color),
                               self._fill(self.normal, self.normal_unset, st.normal), materials,
                               self.elements, texcoord, fogcoord=fogcoord)
        if self.evals:
            batch = evaluate_deferred(st, batch, self.evals)
            pipeline.draw(ctx, batch)
        elif self.end_of_begin:
            # a glBegin/glEnd pair: batched with the list's next primitives while the state
            # holds, as glEnd batches them (softgl.pipeline.Pending; a call of the list that
            # may change state draws the batch first, through its entry point)
            pipeline.submit_immediate(ctx, batch)
        else:
            pipeline.draw(ctx, batch)
        if not self.end_of_begin:
            return
        # the current values the list leaves, set here rather than through entry points: when
        # they reach the derived state (texture and fog coordinates, materials), the next draw
        # derives its state afresh (softgl.state.derived.derive); the current colour and
        # normal alone do not (but through GL_COLOR_MATERIAL)
        if self.final_fogcoord is not None or self.final_texcoords or self.material_changes \
                or st.enabled[C.GL_COLOR_MATERIAL]:
            ctx.changed |= CHANGED_ANY
        if self.final_fogcoord is not None:
            st.fog_coord = self.final_fogcoord
        for u, tc in (self.final_texcoords or {}).items():
            st.texture.units[u].texcoord = tc
        for _, face, update in self.material_changes or ():
            for m in lm.materials(face):
                for k, val in update.items():
                    setattr(m, k, val)
        if self.final_color is not None:
            st.color = self.final_color
        if self.final_normal is not None:
            st.normal = self.final_normal
        st.track_color_material()


class Compiling:
    """The list being compiled between glNewList and glEndList."""

    def __init__(self, st, name, mode):
        self.name, self.mode = name, mode
        self.ops = []
        lm = st.lighting
        self.saved = (st.color, st.normal, lm.front.copy(), lm.back.copy())
        st.color, st.normal = UNSET_COLOR, UNSET_NORMAL
        units = st.texture.units
        self.saved_texcoords = [unit.texcoord for unit in units]
        for unit in units:
            unit.texcoord = UNSET_TEXCOORD
        self.saved_fog_coord, st.fog_coord = st.fog_coord, UNSET_FOG_COORD
        self.emitted_color, self.emitted_normal = UNSET_COLOR, UNSET_NORMAL
        self.begin_color = self.begin_normal = None
        self.evals = []

    def flush_current(self, st):
        """Record the glColor / glNormal calls made since the last entry, as one of each."""
        if not _same(st.color, self.emitted_color) and not _same(st.color, UNSET_COLOR):
            self.ops.append(("color", st.color))
            self.emitted_color = st.color
        if not _same(st.normal, self.emitted_normal) and not _same(st.normal, UNSET_NORMAL):
            self.ops.append(("normal", st.normal))
            self.emitted_normal = st.normal

    def record_call(self, st, fn, args, kwargs):
        self.flush_current(st)
        self.ops.append(("call", fn, tuple(_freeze(a) for a in args),
                         {k: _freeze(v) for k, v in kwargs.items()}))

    def begin(self, st):
        self.flush_current(st)
        self.begin_color, self.begin_normal = st.color, st.normal
        self.begin_texcoords = [unit.texcoord for unit in st.texture.units]
        self.begin_fog_coord = st.fog_coord
        self.evals = []

    def defer_eval(self, row, dims, point, args):
        """A glEvalCoord / glEvalPoint between glBegin and glEnd: vertex ``row`` of the batch
        being compiled is a placeholder, evaluated when the list is called."""
        self.evals.append((row, dims, point, tuple(args)))

    def record_batch(self, st, batch, end_of_begin=False, material_changes=None):
        if not end_of_begin:
            self.flush_current(st)
            self.ops.append(("batch", RecordedBatch(batch, False, None, None, None)))
            return
        final_color = None if _same(st.color, self.begin_color) else st.color
        final_normal = None if _same(st.normal, self.begin_normal) else st.normal
        final_texcoords = {u: unit.texcoord for u, unit in enumerate(st.texture.units)
                           if not _same(unit.texcoord, self.begin_texcoords[u])}
        final_fogcoord = None if _same(st.fog_coord, self.begin_fog_coord) else st.fog_coord
        self.ops.append(("batch", RecordedBatch(batch, True, final_color, final_normal,
                                                material_changes, final_texcoords,
                                                final_fogcoord, self.evals)))
        self.evals = []
        if final_color is not None:
            self.emitted_color = st.color
        if final_normal is not None:
            self.emitted_normal = st.normal

    def finish(self, st):
        self.flush_current(st)
        lm = st.lighting
        st.color, st.normal, lm.front, lm.back = self.saved
        for unit, tc in zip(st.texture.units, self.saved_texcoords):
            unit.texcoord = tc
        st.fog_coord = self.saved_fog_coord
        return self.ops


def execute(ctx, name):
    st = ctx.state
    ops = ctx.lists.get(name)
    if ops is None or st.list_depth >= MAX_LIST_NESTING:
        return
    st.list_depth += 1
    try:
        for op in ops:
            kind = op[0]
            if kind == "call":
                op[1](*op[2], **op[3])
            elif kind == "batch":
                op[1].replay(ctx)
            elif kind == "color":
                glColor4f(*op[1])
            else:
                st.normal = op[1]
    finally:
        st.list_depth -= 1
    if st.list_depth == 0:
        raise_deferred(ctx)


# --- entry points -----------------------------------------------------------------------

@entry
def glNewList(ctx, list, mode):
    name, mode = as_int(list, "list"), as_enum(mode, "mode")
    st = ctx.state
    if name == 0:
        reject(C.GL_INVALID_VALUE)
    if mode not in (C.GL_COMPILE, C.GL_COMPILE_AND_EXECUTE):
        reject(C.GL_INVALID_ENUM)
    if st.compiling is not None:
        reject(C.GL_INVALID_OPERATION)
    st.compiling = Compiling(st, name, mode)


@entry
def glEndList(ctx):
    st = ctx.state
    if st.compiling is None:
        reject(C.GL_INVALID_OPERATION)
    comp = st.compiling
    ops = comp.finish(st)
    st.compiling = None
    ctx.lists[comp.name] = ops
    if comp.mode == C.GL_COMPILE_AND_EXECUTE:
        execute(ctx, comp.name)


@entry
def glCallList(ctx, list):
    execute(ctx, as_int(list, "list"))


_LIST_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
               C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
               C.GL_FLOAT: np.float32}


def _list_names(args):
    """glCallLists(lists) (PyOpenGL's form: a sequence, string or bytes) or
    glCallLists(n, type, lists) -> int64 array of offsets."""
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, str):
            lists = lists.encode("latin-1")
        if isinstance(lists, (bytes, bytearray)):
            return np.frombuffer(bytes(lists), np.uint8).astype(np.int64)
        return np.asarray(lists).reshape(-1).astype(np.int64)
    if len(args) != 3:
        raise TypeError("glCallLists takes (lists) or (n, type, lists)")
    n, gltype, lists = as_int(args[0], "n"), as_enum(args[1], "type"), args[2]
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    if gltype not in _LIST_TYPES:
        reject(C.GL_INVALID_ENUM)
    if isinstance(lists, str):
        lists = lists.encode("latin-1")
    if isinstance(lists, (bytes, bytearray, memoryview)):
        a = np.frombuffer(bytes(lists), _LIST_TYPES[gltype])
    else:
        a = np.asarray(lists).reshape(-1).astype(_LIST_TYPES[gltype])
    if a.size < n:
        raise ValueError(f"glCallLists: n is {n} but only {a.size} names were given")
    return a[:n].astype(np.int64)


@entry
def glCallLists(ctx, *args):
    names = _list_names(args)
    base = ctx.state.list_base
    for name in names.tolist():
        execute(ctx, base + name)


@entry
def glListBase(ctx, base):
    ctx.state.list_base = as_int(base, "base")


@entry
def glGenLists(ctx, range):
    n = as_int(range, "range")
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    if n == 0:
        return 0
    used = ctx.lists
    first = 1
    while any(first + i in used for i in builtins.range(n)):
        first = max(k for k in used if first <= k < first + n) + 1
    for i in builtins.range(n):
        used[first + i] = []                   # reserved: an empty list
    return first


@entry
def glDeleteLists(ctx, list, range):
    first, n = as_int(list, "list"), as_int(range, "range")
    if n < 0:
        reject(C.GL_INVALID_VALUE)
    for name in builtins.range(first, first + n):
        ctx.lists.pop(name, None)


@entry
def glIsList(ctx, list):
    return C.GL_TRUE if as_int(list, "list") in ctx.lists else C.GL_FALSE
