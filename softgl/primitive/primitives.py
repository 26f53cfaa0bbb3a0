"""What assembly hands to clipping and rasterization: primitives of one kind over the vertex
stage's per-vertex arrays (softgl.vertex.stage.Vertices)."""
TRIANGLES, LINES, POINTS = "triangles", "lines", "points"


class Primitives:
    """Primitives of one kind, in order: ``index`` (P, 3) triangles, (P, 2) segments or (P,)
    points as rows of ``verts``; ``provoking`` (P,) their provoking vertices; for lines,
    ``resets`` (P,) where the stipple counter restarts; ``polygon``: culling, polygon offset
    and polygon stipple apply (not to the triangles lines are drawn as, nor to the edges and
    points of glPolygonMode)."""

    def __init__(self, kind, index, provoking, verts, resets=None, polygon=True):
        self.kind, self.index, self.provoking, self.verts = kind, index, provoking, verts
        self.resets, self.polygon = resets, polygon
