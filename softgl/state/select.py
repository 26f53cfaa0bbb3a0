"""The render mode (5.2 selection, 5.3 feedback): GL_RENDER, GL_SELECT or GL_FEEDBACK, the name
stack and hit bookkeeping, the feedback buffer.  Mesa's semantics (main/feedback.c): records are
counted past the end of a buffer that is too small (glRenderMode then returns -1); a hit record
is written when the name stack changes or the mode ends while the hit flag is set.
"""
import numpy as np

from .. import constants as C

MAX_NAME_STACK_DEPTH = 64                 # GL_MAX_NAME_STACK_DEPTH, as Mesa

# glFeedbackBuffer's types -> (coordinates per vertex, colour, texture coordinates)
FEEDBACK_TYPES = {C.GL_2D: (2, False, False), C.GL_3D: (3, False, False),
                  C.GL_3D_COLOR: (3, True, False), C.GL_3D_COLOR_TEXTURE: (3, True, True),
                  C.GL_4D_COLOR_TEXTURE: (4, True, True)}

_F32_2_32 = np.float32(4294967295.0)      # (GLfloat) ~0u, which rounds to 2^32


def hit_depth(z):
    """A window depth in [0, 1] as Mesa writes it into a hit record: (GLuint)((GLfloat) ~0u * z)
    in single precision, whose 2^32 for z = 1.0 wraps to 0 as the x86-64 conversion does."""
    return int(np.float32(_F32_2_32 * np.float32(z))) & 0xFFFFFFFF


class RenderModeState:
    """GL_SELECT and GL_FEEDBACK state of one context (not part of any attribute group)."""

    def __init__(self):
        self.mode = C.GL_RENDER
        # selection
        self.select_buffer = None         # the caller's uint32 array
        self.select_size = 0
        self.select_count = 0             # values written (or that would have been)
        self.hits = 0
        self.names = []
        self.hit_flag = False
        self.hit_min, self.hit_max = 1.0, 0.0
        # feedback
        self.feedback_buffer = None       # the caller's float32 array
        self.feedback_size = 0
        self.feedback_type = C.GL_2D
        self.feedback_count = 0

    # --- selection -------------------------------------------------------------------------

    def _write_select(self, value):
        if self.select_count < self.select_size:
            self.select_buffer[self.select_count] = value
        self.select_count += 1

    def update_hit(self, zmin, zmax):
        """A primitive reached the recorder with window depths from zmin to zmax."""
        self.hit_flag = True
        self.hit_min = min(self.hit_min, zmin)
        self.hit_max = max(self.hit_max, zmax)

    def write_hit(self):
        """The hit record: name count, min and max depth, the names (Mesa's write_hit_record)."""
        self._write_select(len(self.names))
        self._write_select(hit_depth(self.hit_min))
        self._write_select(hit_depth(self.hit_max))
        for name in self.names:
            self._write_select(name)
        self.hits += 1
        self.reset_hit()

    def reset_hit(self):
        self.hit_flag = False
        self.hit_min, self.hit_max = 1.0, 0.0

    # --- feedback --------------------------------------------------------------------------

    def feedback(self, values):
        """Append tokens and values (a float sequence) to the feedback buffer, as far as it
        reaches; the count goes on past its end."""
        values = np.asarray(values, np.float32).reshape(-1)
        start = self.feedback_count
        room = max(0, min(self.feedback_size - start, values.size))
        if room:
            self.feedback_buffer[start:start + room] = values[:room]
        self.feedback_count += values.size


def of(st):
    """The render-mode state of raw state ``st``, made on first use."""
    rm = getattr(st, "render_mode_state", None)
    if rm is None:
        rm = st.render_mode_state = RenderModeState()
    return rm


def recording(st):
    """The render-mode state when GL_SELECT or GL_FEEDBACK is on (draws record, not draw)."""
    rm = getattr(st, "render_mode_state", None)
    return rm if rm is not None and rm.mode != C.GL_RENDER else None
