"""The current fog coordinate (glFogCoord: GL 1.4, EXT_fog_coord), and its values per vertex
between glBegin and glEnd.

Between glBegin and glEnd the first glFogCoord starts a per-vertex record, filled for the vertices
before it with the value they took; from then on each vertex appends the current value.  It rides
on the texture coordinates' mechanism in softgl.api.geometry (``st.imm_tex``: every vertex call
appends ``source.texcoord`` to each ``(coords, source)`` listed there), so immediate mode pays
nothing for it when no glFogCoord is made; glEnd hands ``st.imm_fog`` to the batch."""
from array import array

from ..context import current


class FogCoords(array):
    """The fog coordinates of the vertices since glBegin (doubles), and, as ``texcoord``, the
    current value as a 1-tuple: the record is its own source in ``st.imm_tex``."""


def set_fog_coord(ctx, value):
    """glFogCoord's effect: the current fog coordinate; between glBegin and glEnd it goes with
    the following vertices.  While a display list is compiled the call is recorded and the value
    kept too (as glTexCoord's is: softgl.api.lists), for the vertices after it in the list."""
    st = ctx.state
    if st.begin_mode is not None:
        if st.imm_fog is None:
            coords = FogCoords("d", (st.fog_coord,) * (len(st.imm_pos) // 4))
            st.imm_fog = coords
            st.imm_tex.append((coords, coords))
        st.imm_fog.texcoord = (value,)
    elif st.compiling is not None:
        st.compiling.record_call(st, _replay, (value,), {})
    st.fog_coord = value


def _replay(value):
    set_fog_coord(current(), value)
