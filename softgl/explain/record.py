"""The log a ``softgl.Context(w, h, record=True)`` keeps: everything that changed its pixels since
the frame began, in order, with where in the user's program each call was made.

The hooks (each one attribute test when nothing records):

    pipeline.draw           ctx.recorder.draw(d, batch)      the derived Draw and the batch
    api/state.py glClear    ctx.recorder.clear(box, mask)
    raster/pixel_rects.py   ctx.recorder.pixels(...), .stencil(...)   glDrawPixels, glBitmap,
                                                                       glCopyPixels
    api/accum.py            ctx.recorder.overwrite(box, "glAccum(GL_RETURN)")

A Draw is immutable once derived, and a batch's arrays are fresh copies the api made (client
arrays are gathered, immediate-mode arrays handed over), so the log keeps references; only the
live lighting object a Draw points to is snapshotted (its colour-material settings), and the
texels of a textured draw (glTexSubImage writes a texture's texels in place): one copy per
texture content, shared by the draws that sample it unchanged.

A frame starts at a glClear of the colour buffer over the whole window: the buffers as that
clear left them become the frame's base, and the log restarts.  Memory stays bounded: when the
log of one frame holds more than ``LIMIT`` bytes of vertex data, the buffers as they are become
the base and older entries are dropped (the story then starts there).
"""
import copy
import os
import sys
import weakref

import numpy as np

from .. import constants as C
from ..fragment.texture import PackedTextures
from . import replay, terms

_SOFTGL_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# softgl's own scenes: their lines are the "user's" lines of the built-in demo and viewer
_SCENE_FILES = {os.path.join(_SOFTGL_DIR, f) for f in ("demo.py", "mesh.py", "lab.py")}
LIVE = weakref.WeakSet()           # every recorder (softgl explain finds a frame's context)
LIMIT = 256 << 20                  # bytes of recorded vertex data kept per frame
_WRAPPERS = {"gl_call", "wrapper", "rp", "rpv", "wp", "wpv"}


def _library(filename):
    return filename.startswith(_SOFTGL_DIR) and filename not in _SCENE_FILES


def where(depth=2):
    """(call, through, source, stack) of the GL call being executed: the outermost gl*/glu*/glut*
    function the user's code called (``call``), the innermost gl* entry point under it
    (``through``: the one that drew), the user's ``file:line`` and the user's frames
    ((file:line, function), innermost first)."""
    f = sys._getframe(depth)
    names = []
    while f is not None and _library(f.f_code.co_filename):
        name = f.f_code.co_name
        if name.startswith("gl") and name not in _WRAPPERS:
            names.append(name)
        f = f.f_back
    source = _line(f) if f is not None else None
    call = names[-1] if names else None
    through = names[0] if names else None
    stack = []                           # the user's frames above it, for the report
    while f is not None and len(stack) < 4 and not _library(f.f_code.co_filename) and \
            os.path.basename(f.f_code.co_filename) != "runpy.py":
        stack.append((_line(f), f.f_code.co_name))
        f = f.f_back
    return call, through, source, tuple(stack)


def _line(f):
    path = f.f_code.co_filename
    rel = os.path.relpath(path) if not path.startswith("<") else path
    return f"{path if rel.startswith('..') else rel}:{f.f_lineno}"


class Entry:
    """One thing that wrote pixels: ``kind`` ("draw", "clear", "pixels", "stencil",
    "overwrite"), its GL call and the user's source line, and what replaying it needs."""

    def __init__(self, kind, **fields):
        self.kind = kind
        self.number = 0
        self.__dict__.update(fields)


class Frame:
    """A frame's record: the base buffers (colour, depth, stencil as the frame began), the
    entries since, the final buffers and the buffer kinds."""

    def __init__(self, recorder, final):
        self.base = recorder.base
        self.entries = list(recorder.entries)
        self.width, self.height = recorder.width, recorder.height
        self.bits = recorder.bits
        self.color, self.depth, self.stencil = final
        self.dropped = recorder.dropped
        self.cache = {}                              # replay geometry per entry

    def pixel(self, x, y):
        return self.color[y, x].copy(), int(self.depth[y, x]), int(self.stencil[y, x])


class Recorder:
    """The draw log of one context (``ctx.recorder``)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.entries = []
        self.count = 0
        self.dropped = 0             # entries dropped to keep memory bounded
        self.nbytes = 0
        self._frame = None
        self._rebase()
        LIVE.add(self)

    # --- the frame ----------------------------------------------------------------------
    def _rebase(self, bounded=False):
        """The buffers as they are become the base; the log restarts (``bounded``: to keep
        the memory bounded, within a frame, which the story then says)."""
        fb = self.ctx.framebuffer
        self._fb = fb
        self.width, self.height = fb.width, fb.height
        self.bits = dict(depth_bits=fb.depth_bits, stencil_bits=fb.stencil_bits,
                         alpha_bits=fb.alpha_bits, accum_bits=0)
        self.base = (fb.color.copy(), fb.depth.copy(), fb.stencil.copy())
        self.dropped = self.dropped + len(self.entries) if bounded else 0
        self.entries = []
        self.nbytes = 0
        self._texels = {}            # id(live texels) -> (live array, its copy at the last draw)

    def _snapshot(self, d):
        """d, or with textures a copy of it whose textures hold copies of the texels as they
        are now; and the bytes newly copied."""
        t = d.textures
        if t is None:
            return d, 0
        copies, nbytes = [], 0
        for k, live in enumerate(t.texels):
            if k >= t.n:
                copies.append(live)                  # unused slots: the shared dummy
                continue
            seen = self._texels.get(id(live))
            if seen is not None and seen[0] is live and np.array_equal(seen[1], live):
                copies.append(seen[1])
                continue
            snap = live.copy()
            self._texels[id(live)] = (live, snap)
            copies.append(snap)
            nbytes += snap.nbytes
        d = copy.copy(d)
        d.textures = PackedTextures(list(t.units), t.tu.copy(), t.tf.copy(), tuple(copies))
        return d, nbytes

    def _add(self, entry, nbytes=0):
        if self.ctx.framebuffer is not self._fb:         # resized: new buffers, new story
            self._rebase()
        if self.nbytes + nbytes > LIMIT:
            self._rebase(bounded=True)
        self.count += 1
        entry.number = self.count
        self.entries.append(entry)
        self.nbytes += nbytes
        self._frame = None

    def frame(self, copy_final=False):
        """The record of the frame so far (``copy_final``: with copies of the final buffers,
        to explain after the context has drawn on)."""
        fb = self.ctx.framebuffer
        if fb is not self._fb:
            self._rebase()
        if copy_final:
            return Frame(self, (fb.color.copy(), fb.depth.copy(), fb.stencil.copy()))
        if self._frame is None:
            self._frame = Frame(self, (fb.color, fb.depth, fb.stencil))
        return self._frame

    # --- the hooks ----------------------------------------------------------------------
    def draw(self, d, batch):
        rm = getattr(self.ctx.state, "render_mode_state", None)
        if d.empty or (rm is not None and rm.mode != C.GL_RENDER):
            return                       # draws nothing (GL_SELECT / GL_FEEDBACK record)
        call, through, source, stack = where()
        lighting = None
        lights = ()
        if d.lit:
            lm = d.lighting
            lighting = copy.copy(lm)                    # what a later glLight* may change
            lighting.front, lighting.back = lm.front.copy(), lm.back.copy()
            en = self.ctx.state.enabled
            lights = tuple(i for i in range(len(lm.lights)) if en[C.GL_LIGHT0 + i])
        b = copy.copy(batch)           # its inputs (the stages set fields on the original)
        nbytes = sum(a.nbytes for a in (batch.pos_obj, batch.color, batch.normal,
                                        batch.elements) if a is not None)
        nbytes += sum(a.nbytes for a in (batch.texcoord or ()) if a is not None)
        if self.ctx.framebuffer is not self._fb:         # (as _add: texels copied after)
            self._rebase()
        d, texel_bytes = self._snapshot(d)
        nbytes += texel_bytes
        self._add(Entry("draw", call=call, through=through, source=source, stack=stack, d=d, batch=b,
                        lighting=lighting, lights=lights), nbytes)

    def clear(self, box, mask):
        """glClear of ``box`` (x0, y0, x1, y1) with ``mask``, after the buffers were cleared:
        a colour clear of the whole window starts a frame."""
        st = self.ctx.state
        fields = dict(
            color=st.clear_color if mask & C.GL_COLOR_BUFFER_BIT else None,
            color_mask=tuple(st.color_mask),
            depth=st.clear_depth if (mask & C.GL_DEPTH_BUFFER_BIT and st.depth_mask) else None,
            stencil=st.clear_stencil if mask & C.GL_STENCIL_BUFFER_BIT else None,
            stencil_writemask=st.stencil_writemask)
        call, through, source, stack = where()
        fb = self.ctx.framebuffer
        whole = tuple(box) == (0, 0, fb.width, fb.height)
        starts = bool(mask & C.GL_COLOR_BUFFER_BIT) and whole
        if starts:
            self._rebase()
            self.count = 0                   # draws are numbered within their frame
        self._add(Entry("clear", call=call or "glClear", through=through, source=source, stack=stack,
                        box=tuple(box), fields=fields, in_base=starts))

    def pixels(self, xs, ys, rgba, z, rect, fs, fsf):
        """Fragments of a pixel rectangle or bitmap at (xs, ys), colours rgba (N or 1, 4),
        depths z (N or 1,), in the clip rectangle ``rect`` with the fragment state fs, fsf."""
        call, through, source, stack = where()
        rgba = np.atleast_2d(np.asarray(rgba, np.float64))
        z = np.atleast_1d(np.asarray(z, np.float64))
        self._add(Entry("pixels", call=call, through=through, source=source, stack=stack,
                        xs=np.asarray(xs), ys=np.asarray(ys), rgba=rgba, z=z,
                        rect=np.array(rect), fs=fs, fsf=fsf),
                  rgba.nbytes + z.nbytes + np.asarray(xs).nbytes * 2)

    def stencil(self, xs, ys, values, rect, writemask):
        """Stencil indices written straight into the buffer (glDrawPixels / glCopyPixels of
        GL_STENCIL)."""
        call, through, source, stack = where()
        self._add(Entry("stencil", call=call, through=through, source=source, stack=stack,
                        xs=np.asarray(xs), ys=np.asarray(ys), values=np.asarray(values),
                        rect=np.array(rect), writemask=int(writemask) & 0xFF))

    def overwrite(self, box, what):
        """The colour buffer in ``box`` (x0, y0, x1, y1) was written by ``what`` (glAccum's
        GL_RETURN): its new contents."""
        call, through, source, stack = where()
        x0, y0, x1, y1 = box
        block = self.ctx.framebuffer.color[y0:y1, x0:x1].copy()
        self._add(Entry("overwrite", call=call or what, through=through, source=source, stack=stack,
                        what=what, box=tuple(box), block=block), block.nbytes)

    # --- explaining -----------------------------------------------------------------------
    def explain(self, x, y):
        """The story of window pixel (x, y) (softgl.explain.story.Story)."""
        return replay.explain(self.frame(), x, y)

    def terms(self):
        """The term images of the frame so far (softgl.explain.terms.term_images)."""
        return terms.term_images(self.frame())

    def save_sheet(self, images, path):
        return terms.save_sheet(images, path)
