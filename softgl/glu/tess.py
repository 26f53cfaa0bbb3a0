"""GLU's polygon tessellator (gluNewTess & co.), following SGI's libtess step by step.

SGI's algorithm (``src/libtess`` of SGI / Mesa GLU), in the same stages and with the same
arithmetic, so that the triangles - and the fans, strips and lone triangles they are emitted as -
are the ones Mesa's GLU gives:

1. the contours become a half-edge mesh (``Mesh``: Guibas-Stolfi quad-edge notation, as
   ``mesh.c``);
2. the vertices are projected onto a plane perpendicular to the polygon normal (``normal.c``);
3. a sweep line moves across the vertices in lexicographic (s, t) order, keeping the edges it
   crosses in a dictionary ordered top to bottom; it splits edges at intersections (asking the
   combine callback for the new vertices), merges coincident vertices, and divides the plane into
   monotone regions, each marked inside or outside by the winding rule (``sweep.c``);
4. every inside region is triangulated (``tessmono.c``), or only the boundary kept
   (GLU_TESS_BOUNDARY_ONLY);
5. the triangles are emitted as the largest fans and strips found greedily, then the lone
   triangles in one GL_TRIANGLES group (``render.c``); with an edge-flag callback, triangles only.

A single contour that is convex as seen from its first vertex skips all of this and is emitted as
one fan (``__gl_renderCache``), as in SGI's code.  Python runs this per polygon, not per pixel.
"""
import numpy as np

from .. import constants as C

# --- GLU tessellator enums (glu.h) ----------------------------------------------------------
GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR = 100100, 100101, 100102, 100103
GLU_TESS_EDGE_FLAG, GLU_TESS_COMBINE = 100104, 100105
GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA = 100106, 100107, 100108
GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE_DATA = 100109, 100110, 100111
GLU_BEGIN, GLU_VERTEX, GLU_END, GLU_EDGE_FLAG = 100100, 100101, 100102, 100104
GLU_CW, GLU_CCW, GLU_INTERIOR, GLU_EXTERIOR, GLU_UNKNOWN = 100120, 100121, 100122, 100123, 100124
GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE = 100130, 100131, 100132
GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO = 100133, 100134
GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE = 100140, 100141, 100142
GLU_TESS_ERROR1, GLU_TESS_ERROR2, GLU_TESS_ERROR3, GLU_TESS_ERROR4 = 100151, 100152, 100153, 100154
GLU_TESS_ERROR5, GLU_TESS_ERROR6, GLU_TESS_ERROR7, GLU_TESS_ERROR8 = 100155, 100156, 100157, 100158
GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR = 100151, 100152
GLU_TESS_MISSING_END_POLYGON, GLU_TESS_MISSING_END_CONTOUR = 100153, 100154
GLU_TESS_COORD_TOO_LARGE, GLU_TESS_NEED_COMBINE_CALLBACK = 100155, 100156
GLU_TESS_MAX_COORD = 1.0e150
GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY = 100900, 100901, 100902

SENTINEL_COORD = 4 * GLU_TESS_MAX_COORD
TESS_MAX_CACHE = 100
_NO_DATA = object()          # a C NULL data pointer (PyOpenGL turns every Python object,
                             # None included, into a non-NULL pointer)
f32 = np.float32


# --- the mesh (mesh.c) ----------------------------------------------------------------------

class Vertex:
    __slots__ = ("next", "prev", "anEdge", "data", "coords", "s", "t", "pqHandle")

    def __init__(self):
        self.next = self.prev = self.anEdge = None
        self.data = None
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.pqHandle = 0


class Face:
    __slots__ = ("next", "prev", "anEdge", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self.anEdge = self.trail = None
        self.marked = self.inside = False


class HalfEdge:
    __slots__ = ("next", "Sym", "Onext", "Lnext", "Org", "Lface", "activeRegion", "winding",
                 "first")

    def __init__(self, first):
        self.next = self.Sym = self.Onext = self.Lnext = None
        self.Org = self.Lface = self.activeRegion = None
        self.winding = 0
        self.first = first        # the first half of its pair (C: the lower address)

    # mesh.h's derived navigation
    @property
    def Rface(self):
        return self.Sym.Lface

    @Rface.setter
    def Rface(self, f):
        self.Sym.Lface = f

    @property
    def Dst(self):
        return self.Sym.Org

    @Dst.setter
    def Dst(self, v):
        self.Sym.Org = v

    @property
    def Oprev(self):
        return self.Sym.Lnext

    @property
    def Lprev(self):
        return self.Onext.Sym

    @property
    def Dprev(self):
        return self.Lnext.Sym

    @property
    def Rprev(self):
        return self.Sym.Onext

    @property
    def Dnext(self):
        return self.Sym.Onext.Sym

    @property
    def Rnext(self):
        return self.Sym.Lnext.Sym


def _make_edge(eNext):
    e, eSym = HalfEdge(True), HalfEdge(False)
    if not eNext.first:
        eNext = eNext.Sym
    # insert in the circular doubly-linked list before eNext
    ePrev = eNext.Sym.next
    eSym.next = ePrev
    ePrev.Sym.next = e
    e.next = eNext
    eNext.Sym.next = eSym
    e.Sym, e.Onext, e.Lnext = eSym, e, eSym
    eSym.Sym, eSym.Onext, eSym.Lnext = e, eSym, e
    return e


def _splice(a, b):
    aOnext, bOnext = a.Onext, b.Onext
    aOnext.Sym.Lnext = b
    bOnext.Sym.Lnext = a
    a.Onext = bOnext
    b.Onext = aOnext


def _make_vertex(vNew, eOrig, vNext):
    vPrev = vNext.prev
    vNew.prev = vPrev
    vPrev.next = vNew
    vNew.next = vNext
    vNext.prev = vNew
    vNew.anEdge = eOrig
    vNew.data = None
    e = eOrig
    while True:
        e.Org = vNew
        e = e.Onext
        if e is eOrig:
            break


def _make_face(fNew, eOrig, fNext):
    fPrev = fNext.prev
    fNew.prev = fPrev
    fPrev.next = fNew
    fNew.next = fNext
    fNext.prev = fNew
    fNew.anEdge = eOrig
    fNew.trail = None
    fNew.marked = False
    fNew.inside = fNext.inside
    e = eOrig
    while True:
        e.Lface = fNew
        e = e.Lnext
        if e is eOrig:
            break


def _kill_edge(eDel):
    if not eDel.first:
        eDel = eDel.Sym
    eNext = eDel.next
    ePrev = eDel.Sym.next
    eNext.Sym.next = ePrev
    ePrev.Sym.next = eNext


def _kill_vertex(vDel, newOrg):
    eStart = e = vDel.anEdge
    while True:
        e.Org = newOrg
        e = e.Onext
        if e is eStart:
            break
    vPrev, vNext = vDel.prev, vDel.next
    vNext.prev = vPrev
    vPrev.next = vNext


def _kill_face(fDel, newLface):
    eStart = e = fDel.anEdge
    while True:
        e.Lface = newLface
        e = e.Lnext
        if e is eStart:
            break
    fPrev, fNext = fDel.prev, fDel.next
    fNext.prev = fPrev
    fPrev.next = fNext


class Mesh:
    def __init__(self):
        self.vHead = v = Vertex()
        self.fHead = f = Face()
        self.eHead = e = HalfEdge(True)
        self.eHeadSym = eSym = HalfEdge(False)
        v.next = v.prev = v
        f.next = f.prev = f
        e.next, e.Sym = e, eSym
        eSym.next, eSym.Sym = eSym, e

    def make_edge(self):
        """__gl_meshMakeEdge: one edge, two vertices and a loop."""
        e = _make_edge(self.eHead)
        _make_vertex(Vertex(), e, self.vHead)
        _make_vertex(Vertex(), e.Sym, self.vHead)
        _make_face(Face(), e, self.fHead)
        return e


def mesh_splice(eOrg, eDst):
    """__gl_meshSplice."""
    if eOrg is eDst:
        return
    joiningVertices = joiningLoops = False
    if eDst.Org is not eOrg.Org:
        joiningVertices = True
        _kill_vertex(eDst.Org, eOrg.Org)
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eDst, eOrg)
    if not joiningVertices:
        _make_vertex(Vertex(), eDst, eOrg.Org)
        eOrg.Org.anEdge = eOrg
    if not joiningLoops:
        _make_face(Face(), eDst, eOrg.Lface)
        eOrg.Lface.anEdge = eOrg


def mesh_delete(eDel):
    """__gl_meshDelete."""
    eDelSym = eDel.Sym
    joiningLoops = False
    if eDel.Lface is not eDel.Rface:
        joiningLoops = True
        _kill_face(eDel.Lface, eDel.Rface)
    if eDel.Onext is eDel:
        _kill_vertex(eDel.Org, None)
    else:
        eDel.Rface.anEdge = eDel.Oprev
        eDel.Org.anEdge = eDel.Onext
        _splice(eDel, eDel.Oprev)
        if not joiningLoops:
            _make_face(Face(), eDel, eDel.Lface)
    if eDelSym.Onext is eDelSym:
        _kill_vertex(eDelSym.Org, None)
        _kill_face(eDelSym.Lface, None)
    else:
        eDel.Lface.anEdge = eDelSym.Oprev
        eDelSym.Org.anEdge = eDelSym.Onext
        _splice(eDelSym, eDelSym.Oprev)
    _kill_edge(eDel)


def mesh_add_edge_vertex(eOrg):
    """__gl_meshAddEdgeVertex."""
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    _splice(eNew, eOrg.Lnext)
    eNew.Org = eOrg.Dst
    _make_vertex(Vertex(), eNewSym, eNew.Org)
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    return eNew


def mesh_split_edge(eOrg):
    """__gl_meshSplitEdge."""
    eNew = mesh_add_edge_vertex(eOrg).Sym
    _splice(eOrg.Sym, eOrg.Sym.Oprev)
    _splice(eOrg.Sym, eNew)
    eOrg.Dst = eNew.Org
    eNew.Dst.anEdge = eNew.Sym
    eNew.Rface = eOrg.Rface
    eNew.winding = eOrg.winding
    eNew.Sym.winding = eOrg.Sym.winding
    return eNew


def mesh_connect(eOrg, eDst):
    """__gl_meshConnect."""
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    joiningLoops = False
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eNew, eOrg.Lnext)
    _splice(eNewSym, eDst)
    eNew.Org = eOrg.Dst
    eNewSym.Org = eDst.Org
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    eOrg.Lface.anEdge = eNewSym
    if not joiningLoops:
        _make_face(Face(), eNew, eOrg.Lface)
    return eNew


# --- geometry (geom.c) ----------------------------------------------------------------------

def vert_eq(u, v):
    return u.s == v.s and u.t == v.t


def vert_leq(u, v):
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def trans_leq(u, v):
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def edge_eval(u, v, w):
    gapL, gapR = v.s - u.s, w.s - v.s
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.t - u.t) + (u.t - w.t) * (gapL / (gapL + gapR))
        return (v.t - w.t) + (w.t - u.t) * (gapR / (gapL + gapR))
    return 0.0


def edge_sign(u, v, w):
    gapL, gapR = v.s - u.s, w.s - v.s
    if gapL + gapR > 0:
        return (v.t - w.t) * gapL + (v.t - u.t) * gapR
    return 0.0


def trans_eval(u, v, w):
    gapL, gapR = v.t - u.t, w.t - v.t
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.s - u.s) + (u.s - w.s) * (gapL / (gapL + gapR))
        return (v.s - w.s) + (w.s - u.s) * (gapR / (gapL + gapR))
    return 0.0


def trans_sign(u, v, w):
    gapL, gapR = v.t - u.t, w.t - v.t
    if gapL + gapR > 0:
        return (v.s - w.s) * gapL + (v.s - u.s) * gapR
    return 0.0


def edge_goes_left(e):
    return vert_leq(e.Dst, e.Org)


def edge_goes_right(e):
    return vert_leq(e.Org, e.Dst)


def _l1dist(u, v):
    return abs(u.s - v.s) + abs(u.t - v.t)


def _interpolate(a, x, b, y):
    a = 0.0 if a < 0 else a
    b = 0.0 if b < 0 else b
    if a <= b:
        return (x + y) / 2 if b == 0 else x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def edge_intersect(o1, d1, o2, d2, v):
    """__gl_edgeIntersect: the intersection of (o1, d1) and (o2, d2) into v.s, v.t."""
    if not vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not vert_leq(o1, o2):
        o1, o2, d1, d2 = o2, o1, d2, d1
    if not vert_leq(o2, d1):
        v.s = (o2.s + d1.s) / 2
    elif vert_leq(d1, d2):
        z1, z2 = edge_eval(o1, o2, d1), edge_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d1.s)
    else:
        z1, z2 = edge_sign(o1, o2, d1), -edge_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d2.s)

    if not trans_leq(o1, d1):
        o1, d1 = d1, o1
    if not trans_leq(o2, d2):
        o2, d2 = d2, o2
    if not trans_leq(o1, o2):
        o1, o2, d1, d2 = o2, o1, d2, d1
    if not trans_leq(o2, d1):
        v.t = (o2.t + d1.t) / 2
    elif trans_leq(d1, d2):
        z1, z2 = trans_eval(o1, o2, d1), trans_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d1.t)
    else:
        z1, z2 = trans_sign(o1, o2, d1), -trans_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d2.t)


# --- the priority queue of sweep events (priorityq.c, priorityq-heap.c) -------------------------

class _Heap:
    """priorityq-heap.c: a binary heap with handles (for the intersection vertices)."""

    def __init__(self):
        self.size = 0
        self.nodes = [0, 1]            # nodes[i] = handle; nodes[1] = 1 so Minimum() is None
        self.keys = [None, None]       # handles -> key
        self.hnode = [0, 0]            # handles -> node
        self.freeList = 0
        self.initialized = False

    def _float_down(self, curr):
        n, h, keys = self.nodes, self.hnode, self.keys
        hCurr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and vert_leq(keys[n[child + 1]], keys[n[child]]):
                child += 1
            if child > self.size or vert_leq(keys[hCurr], keys[n[child]]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = n[child]
            h[n[curr]] = curr
            curr = child

    def _float_up(self, curr):
        n, h, keys = self.nodes, self.hnode, self.keys
        hCurr = n[curr]
        while True:
            parent = curr >> 1
            hParent = n[parent]
            if parent == 0 or vert_leq(keys[hParent], keys[hCurr]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hParent
            h[hParent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def _ensure(self, i):
        while len(self.nodes) <= i:
            self.nodes.append(0)
        while len(self.keys) <= i:
            self.keys.append(None)
            self.hnode.append(0)

    def insert(self, key):
        self.size += 1
        curr = self.size
        self._ensure(curr + 1)
        if self.freeList == 0:
            free = curr
        else:
            free = self.freeList
            self.freeList = self.hnode[free]
        self.nodes[curr] = free
        self.hnode[free] = curr
        self.keys[free] = key
        if self.initialized:
            self._float_up(curr)
        return free

    def is_empty(self):
        return self.size == 0

    def minimum(self):
        return self.keys[self.nodes[1]]

    def extract_min(self):
        n, h = self.nodes, self.hnode
        hMin = n[1]
        key = self.keys[hMin]
        if self.size > 0:
            n[1] = n[self.size]
            h[n[1]] = 1
            self.keys[hMin] = None
            h[hMin] = self.freeList
            self.freeList = hMin
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return key

    def delete(self, hCurr):
        n, h = self.nodes, self.hnode
        curr = h[hCurr]
        n[curr] = n[self.size]
        h[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or vert_leq(self.keys[n[curr >> 1]], self.keys[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        self.keys[hCurr] = None
        h[hCurr] = self.freeList
        self.freeList = hCurr


class _PriorityQ:
    """priorityq.c: the initial vertices sorted once (SGI's randomised quicksort, fixed seed),
    the vertices created later in a heap."""

    def __init__(self):
        self.heap = _Heap()
        self.keys = []
        self.order = []
        self.size = 0
        self.initialized = False

    def insert(self, key):
        if self.initialized:
            return self.heap.insert(key)
        self.keys.append(key)
        self.size = len(self.keys)
        return -len(self.keys)                # negative handles index the sorted array

    def init(self):
        keys = self.keys
        order = list(range(len(keys)))        # indices into keys, sorted in descending order
        seed = 2016473283
        stack = [(0, len(order) - 1)]

        def gt(a, b):
            return not vert_leq(keys[a], keys[b])

        def lt(a, b):
            return not vert_leq(keys[b], keys[a])
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & 0xFFFFFFFFFFFFFFFF
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i, j = p - 1, r + 1
                while True:
                    i += 1
                    while gt(order[i], piv):
                        i += 1
                    j -= 1
                    while lt(order[j], piv):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]      # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):                     # insertion sort small lists
                piv = order[i]
                j = i
                while j > p and lt(order[j - 1], piv):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.size = len(order)
        self.initialized = True
        self.heap.init()

    def _top(self):
        return self.keys[self.order[self.size - 1]]

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        sortMin = self._top()
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if vert_leq(heapMin, sortMin):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and self._top() is None):
                break
        return sortMin

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sortMin = self._top()
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if vert_leq(heapMin, sortMin):
                return heapMin
        return sortMin

    def delete(self, handle):
        if handle >= 0:
            self.heap.delete(handle)
            return
        self.keys[-(handle + 1)] = None
        while self.size > 0 and self._top() is None:
            self.size -= 1


# --- the sweep (sweep.c) --------------------------------------------------------------------

class _DictNode:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self


class ActiveRegion:
    __slots__ = ("eUp", "nodeUp", "windingNumber", "inside", "sentinel", "dirty",
                 "fixUpperEdge")

    def __init__(self, eUp=None):
        self.eUp = eUp
        self.nodeUp = None
        self.windingNumber = 0
        self.inside = self.sentinel = self.dirty = self.fixUpperEdge = False


def _region_below(r):
    return r.nodeUp.prev.key


def _region_above(r):
    return r.nodeUp.next.key


def _add_winding(eDst, eSrc):
    eDst.winding += eSrc.winding
    eDst.Sym.winding += eSrc.Sym.winding


class _Sweep:
    """__gl_computeInterior and its helpers, for one polygon."""

    def __init__(self, tess):
        self.tess = tess
        self.mesh = tess.mesh
        self.event = None
        self.head = _DictNode(None)
        self.pq = None

    # the edge dictionary (dict.c, a sorted list)
    def edge_leq(self, reg1, reg2):
        event = self.event
        e1, e2 = reg1.eUp, reg2.eUp
        if e1.Dst is event:
            if e2.Dst is event:
                if vert_leq(e1.Org, e2.Org):
                    return edge_sign(e2.Dst, e1.Org, e2.Org) <= 0
                return edge_sign(e1.Dst, e2.Org, e1.Org) >= 0
            return edge_sign(e2.Dst, event, e2.Org) <= 0
        if e2.Dst is event:
            return edge_sign(e1.Dst, event, e1.Org) >= 0
        t1 = edge_eval(e1.Dst, event, e1.Org)
        t2 = edge_eval(e2.Dst, event, e2.Org)
        return t1 >= t2

    def dict_insert_before(self, node, key):
        while True:
            node = node.prev
            if node.key is None or self.edge_leq(node.key, key):
                break
        new = _DictNode(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    @staticmethod
    def dict_delete(node):
        node.next.prev = node.prev
        node.prev.next = node.next

    def dict_search(self, key):
        node = self.head
        while True:
            node = node.next
            if node.key is None or self.edge_leq(key, node.key):
                return node

    # regions
    def delete_region(self, reg):
        reg.eUp.activeRegion = None
        self.dict_delete(reg.nodeUp)

    @staticmethod
    def fix_upper_edge(reg, newEdge):
        mesh_delete(reg.eUp)
        reg.fixUpperEdge = False
        reg.eUp = newEdge
        newEdge.activeRegion = reg

    def top_left_region(self, reg):
        org = reg.eUp.Org
        while True:
            reg = _region_above(reg)
            if reg.eUp.Org is not org:
                break
        if reg.fixUpperEdge:
            e = mesh_connect(_region_below(reg).eUp.Sym, reg.eUp.Lnext)
            self.fix_upper_edge(reg, e)
            reg = _region_above(reg)
        return reg

    @staticmethod
    def top_right_region(reg):
        dst = reg.eUp.Dst
        while True:
            reg = _region_above(reg)
            if reg.eUp.Dst is not dst:
                return reg

    def add_region_below(self, regAbove, eNewUp):
        regNew = ActiveRegion(eNewUp)
        regNew.nodeUp = self.dict_insert_before(regAbove.nodeUp, regNew)
        eNewUp.activeRegion = regNew
        return regNew

    def is_winding_inside(self, n):
        rule = self.tess.winding_rule
        if rule == GLU_TESS_WINDING_ODD:
            return bool(n & 1)
        if rule == GLU_TESS_WINDING_NONZERO:
            return n != 0
        if rule == GLU_TESS_WINDING_POSITIVE:
            return n > 0
        if rule == GLU_TESS_WINDING_NEGATIVE:
            return n < 0
        return n >= 2 or n <= -2

    def compute_winding(self, reg):
        reg.windingNumber = _region_above(reg).windingNumber + reg.eUp.winding
        reg.inside = self.is_winding_inside(reg.windingNumber)

    def finish_region(self, reg):
        e = reg.eUp
        f = e.Lface
        f.inside = reg.inside
        f.anEdge = e
        self.delete_region(reg)

    def finish_left_regions(self, regFirst, regLast):
        regPrev = regFirst
        ePrev = regFirst.eUp
        while regPrev is not regLast:
            regPrev.fixUpperEdge = False
            reg = _region_below(regPrev)
            e = reg.eUp
            if e.Org is not ePrev.Org:
                if not reg.fixUpperEdge:
                    self.finish_region(regPrev)
                    break
                e = mesh_connect(ePrev.Lprev, e.Sym)
                self.fix_upper_edge(reg, e)
            if ePrev.Onext is not e:
                mesh_splice(e.Oprev, e)
                mesh_splice(ePrev, e)
            self.finish_region(regPrev)
            ePrev = reg.eUp
            regPrev = reg
        return ePrev

    def add_right_edges(self, regUp, eFirst, eLast, eTopLeft, cleanUp):
        e = eFirst
        while True:
            self.add_region_below(regUp, e.Sym)
            e = e.Onext
            if e is eLast:
                break
        if eTopLeft is None:
            eTopLeft = _region_below(regUp).eUp.Rprev
        regPrev = regUp
        ePrev = eTopLeft
        firstTime = True
        while True:
            reg = _region_below(regPrev)
            e = reg.eUp.Sym
            if e.Org is not ePrev.Org:
                break
            if e.Onext is not ePrev:
                mesh_splice(e.Oprev, e)
                mesh_splice(ePrev.Oprev, e)
            reg.windingNumber = regPrev.windingNumber - e.winding
            reg.inside = self.is_winding_inside(reg.windingNumber)
            regPrev.dirty = True
            if not firstTime and self.check_for_right_splice(regPrev):
                _add_winding(e, ePrev)
                self.delete_region(regPrev)
                mesh_delete(ePrev)
            firstTime = False
            regPrev = reg
            ePrev = e
        regPrev.dirty = True
        if cleanUp:
            self.walk_dirty_regions(regPrev)

    # combine
    def call_combine(self, isect, data, weights, needed):
        coords = np.array(isect.coords, np.float64)
        isect.data = self.tess._combine(coords, data, np.array(weights, f32))
        if isect.data is _NO_DATA:
            if not needed:
                isect.data = data[0]
            elif not self.tess.fatal_error:
                self.tess._error(GLU_TESS_NEED_COMBINE_CALLBACK)
                self.tess.fatal_error = True

    def splice_merge_vertices(self, e1, e2):
        data = [e1.Org.data, e2.Org.data, _NO_DATA, _NO_DATA]
        self.call_combine(e1.Org, data, [0.5, 0.5, 0.0, 0.0], False)
        mesh_splice(e1, e2)

    @staticmethod
    def vertex_weights(isect, org, dst, weights, k):
        t1, t2 = _l1dist(org, isect), _l1dist(dst, isect)
        total = t1 + t2
        w0 = f32(0.5 * t2 / total) if total else f32("nan")
        w1 = f32(0.5 * t1 / total) if total else f32("nan")
        weights[k], weights[k + 1] = w0, w1
        w0, w1 = float(w0), float(w1)
        for i in range(3):
            isect.coords[i] += w0 * org.coords[i] + w1 * dst.coords[i]

    def get_intersect_data(self, isect, orgUp, dstUp, orgLo, dstLo):
        data = [orgUp.data, dstUp.data, orgLo.data, dstLo.data]
        weights = [f32(0)] * 4
        isect.coords = [0.0, 0.0, 0.0]
        self.vertex_weights(isect, orgUp, dstUp, weights, 0)
        self.vertex_weights(isect, orgLo, dstLo, weights, 2)
        self.call_combine(isect, data, weights, True)

    def check_for_right_splice(self, regUp):
        regLo = _region_below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        if vert_leq(eUp.Org, eLo.Org):
            if edge_sign(eLo.Dst, eUp.Org, eLo.Org) > 0:
                return False
            if not vert_eq(eUp.Org, eLo.Org):
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp, eLo.Oprev)
                regUp.dirty = regLo.dirty = True
            elif eUp.Org is not eLo.Org:
                self.pq.delete(eUp.Org.pqHandle)
                self.splice_merge_vertices(eLo.Oprev, eUp)
        else:
            if edge_sign(eUp.Dst, eLo.Org, eUp.Org) < 0:
                return False
            regUp.dirty = True
            above = _region_above(regUp)
            if above is not None:
                above.dirty = True
            mesh_split_edge(eUp.Sym)
            mesh_splice(eLo.Oprev, eUp)
        return True

    def check_for_left_splice(self, regUp):
        regLo = _region_below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        if vert_leq(eUp.Dst, eLo.Dst):
            if edge_sign(eUp.Dst, eLo.Dst, eUp.Org) < 0:
                return False
            regUp.dirty = True
            above = _region_above(regUp)
            if above is not None:
                above.dirty = True
            e = mesh_split_edge(eUp)
            mesh_splice(eLo.Sym, e)
            e.Lface.inside = regUp.inside
        else:
            if edge_sign(eLo.Dst, eUp.Dst, eLo.Org) > 0:
                return False
            regUp.dirty = regLo.dirty = True
            e = mesh_split_edge(eLo)
            mesh_splice(eUp.Lnext, eLo.Sym)
            e.Rface.inside = regUp.inside
        return True

    def check_for_intersect(self, regUp):
        regLo = _region_below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        orgUp, orgLo, dstUp, dstLo = eUp.Org, eLo.Org, eUp.Dst, eLo.Dst
        event = self.event
        if orgUp is orgLo:
            return False
        tMinUp = min(orgUp.t, dstUp.t)
        tMaxLo = max(orgLo.t, dstLo.t)
        if tMinUp > tMaxLo:
            return False
        if vert_leq(orgUp, orgLo):
            if edge_sign(dstLo, orgUp, orgLo) > 0:
                return False
        elif edge_sign(dstUp, orgLo, orgUp) < 0:
            return False

        isect = Vertex()
        edge_intersect(dstUp, orgUp, dstLo, orgLo, isect)
        if vert_leq(isect, event):
            isect.s, isect.t = event.s, event.t
        orgMin = orgUp if vert_leq(orgUp, orgLo) else orgLo
        if vert_leq(orgMin, isect):
            isect.s, isect.t = orgMin.s, orgMin.t

        if vert_eq(isect, orgUp) or vert_eq(isect, orgLo):
            self.check_for_right_splice(regUp)
            return False

        if (not vert_eq(dstUp, event) and edge_sign(dstUp, event, isect) >= 0) or \
                (not vert_eq(dstLo, event) and edge_sign(dstLo, event, isect) <= 0):
            if dstLo is event:
                mesh_split_edge(eUp.Sym)
                mesh_splice(eLo.Sym, eUp)
                regUp = self.top_left_region(regUp)
                eUp = _region_below(regUp).eUp
                self.finish_left_regions(_region_below(regUp), regLo)
                self.add_right_edges(regUp, eUp.Oprev, eUp, eUp, True)
                return True
            if dstUp is event:
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp.Lnext, eLo.Oprev)
                regLo = regUp
                regUp = self.top_right_region(regUp)
                e = _region_below(regUp).eUp.Rprev
                regLo.eUp = eLo.Oprev
                eLo = self.finish_left_regions(regLo, None)
                self.add_right_edges(regUp, eLo.Onext, eUp.Rprev, e, True)
                return True
            if edge_sign(dstUp, event, isect) >= 0:
                _region_above(regUp).dirty = regUp.dirty = True
                mesh_split_edge(eUp.Sym)
                eUp.Org.s, eUp.Org.t = event.s, event.t
            if edge_sign(dstLo, event, isect) <= 0:
                regUp.dirty = regLo.dirty = True
                mesh_split_edge(eLo.Sym)
                eLo.Org.s, eLo.Org.t = event.s, event.t
            return False

        # general case: split both edges, splice into the new vertex
        mesh_split_edge(eUp.Sym)
        mesh_split_edge(eLo.Sym)
        mesh_splice(eLo.Oprev, eUp)
        eUp.Org.s, eUp.Org.t = isect.s, isect.t
        eUp.Org.pqHandle = self.pq.insert(eUp.Org)
        self.get_intersect_data(eUp.Org, orgUp, dstUp, orgLo, dstLo)
        _region_above(regUp).dirty = regUp.dirty = regLo.dirty = True
        return False

    def walk_dirty_regions(self, regUp):
        regLo = _region_below(regUp)
        while True:
            while regLo.dirty:
                regUp = regLo
                regLo = _region_below(regLo)
            if not regUp.dirty:
                regLo = regUp
                regUp = _region_above(regUp)
                if regUp is None or not regUp.dirty:
                    return
            regUp.dirty = False
            eUp, eLo = regUp.eUp, regLo.eUp
            if eUp.Dst is not eLo.Dst:
                if self.check_for_left_splice(regUp):
                    if regLo.fixUpperEdge:
                        self.delete_region(regLo)
                        mesh_delete(eLo)
                        regLo = _region_below(regUp)
                        eLo = regLo.eUp
                    elif regUp.fixUpperEdge:
                        self.delete_region(regUp)
                        mesh_delete(eUp)
                        regUp = _region_above(regLo)
                        eUp = regUp.eUp
            if eUp.Org is not eLo.Org:
                if eUp.Dst is not eLo.Dst and not regUp.fixUpperEdge and \
                        not regLo.fixUpperEdge and (eUp.Dst is self.event or
                                                    eLo.Dst is self.event):
                    if self.check_for_intersect(regUp):
                        return
                else:
                    self.check_for_right_splice(regUp)
            if eUp.Org is eLo.Org and eUp.Dst is eLo.Dst:
                _add_winding(eLo, eUp)
                self.delete_region(regUp)
                mesh_delete(eUp)
                regUp = _region_above(regLo)

    def connect_right_vertex(self, regUp, eBottomLeft):
        eTopLeft = eBottomLeft.Onext
        regLo = _region_below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        degenerate = False
        if eUp.Dst is not eLo.Dst:
            self.check_for_intersect(regUp)
        if vert_eq(eUp.Org, self.event):
            mesh_splice(eTopLeft.Oprev, eUp)
            regUp = self.top_left_region(regUp)
            eTopLeft = _region_below(regUp).eUp
            self.finish_left_regions(_region_below(regUp), regLo)
            degenerate = True
        if vert_eq(eLo.Org, self.event):
            mesh_splice(eBottomLeft, eLo.Oprev)
            eBottomLeft = self.finish_left_regions(regLo, None)
            degenerate = True
        if degenerate:
            self.add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)
            return
        eNew = eLo.Oprev if vert_leq(eLo.Org, eUp.Org) else eUp
        eNew = mesh_connect(eBottomLeft.Lprev, eNew)
        self.add_right_edges(regUp, eNew, eNew.Onext, eNew.Onext, False)
        eNew.Sym.activeRegion.fixUpperEdge = True
        self.walk_dirty_regions(regUp)

    def connect_left_degenerate(self, regUp, vEvent):
        e = regUp.eUp
        if vert_eq(e.Org, vEvent):
            self.splice_merge_vertices(e, vEvent.anEdge)        # (TOLERANCE_NONZERO only)
            return
        if not vert_eq(e.Dst, vEvent):
            mesh_split_edge(e.Sym)
            if regUp.fixUpperEdge:
                mesh_delete(e.Onext)
                regUp.fixUpperEdge = False
            mesh_splice(vEvent.anEdge, e)
            self.sweep_event(vEvent)
            return
        regUp = self.top_right_region(regUp)                   # (TOLERANCE_NONZERO only)
        reg = _region_below(regUp)
        eTopRight = reg.eUp.Sym
        eTopLeft = eLast = eTopRight.Onext
        if reg.fixUpperEdge:
            self.delete_region(reg)
            mesh_delete(eTopRight)
            eTopRight = eTopLeft.Oprev
        mesh_splice(vEvent.anEdge, eTopRight)
        if not edge_goes_left(eTopLeft):
            eTopLeft = None
        self.add_right_edges(regUp, eTopRight.Onext, eLast, eTopLeft, True)

    def connect_left_vertex(self, vEvent):
        tmp = ActiveRegion(vEvent.anEdge.Sym)
        regUp = self.dict_search(tmp).key
        if regUp is None:
            return
        regLo = _region_below(regUp)
        if regLo is None:
            return
        eUp, eLo = regUp.eUp, regLo.eUp
        if edge_sign(eUp.Dst, vEvent, eUp.Org) == 0:
            self.connect_left_degenerate(regUp, vEvent)
            return
        reg = regUp if vert_leq(eLo.Dst, eUp.Dst) else regLo
        if regUp.inside or reg.fixUpperEdge:
            if reg is regUp:
                eNew = mesh_connect(vEvent.anEdge.Sym, eUp.Lnext)
            else:
                eNew = mesh_connect(eLo.Dnext, vEvent.anEdge).Sym
            if reg.fixUpperEdge:
                self.fix_upper_edge(reg, eNew)
            else:
                self.compute_winding(self.add_region_below(regUp, eNew))
            self.sweep_event(vEvent)
        else:
            self.add_right_edges(regUp, vEvent.anEdge, vEvent.anEdge, None, True)

    def sweep_event(self, vEvent):
        self.event = vEvent
        e = vEvent.anEdge
        while e.activeRegion is None:
            e = e.Onext
            if e is vEvent.anEdge:
                self.connect_left_vertex(vEvent)
                return
        regUp = self.top_left_region(e.activeRegion)
        reg = _region_below(regUp)
        eTopLeft = reg.eUp
        eBottomLeft = self.finish_left_regions(reg, None)
        if eBottomLeft.Onext is eTopLeft:
            self.connect_right_vertex(regUp, eBottomLeft)
        else:
            self.add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)

    def add_sentinel(self, t):
        e = self.mesh.make_edge()
        e.Org.s, e.Org.t = SENTINEL_COORD, t
        e.Dst.s, e.Dst.t = -SENTINEL_COORD, t
        self.event = e.Dst
        reg = ActiveRegion(e)
        reg.sentinel = True
        reg.nodeUp = self.dict_insert_before(self.head, reg)

    def remove_degenerate_edges(self):
        eHead = self.mesh.eHead
        e = eHead.next
        while e is not eHead:
            eNext = e.next
            eLnext = e.Lnext
            if vert_eq(e.Org, e.Dst) and e.Lnext.Lnext is not e:
                self.splice_merge_vertices(eLnext, e)
                mesh_delete(e)
                e = eLnext
                eLnext = e.Lnext
            if eLnext.Lnext is e:
                if eLnext is not e:
                    if eLnext is eNext or eLnext is eNext.Sym:
                        eNext = eNext.next
                    mesh_delete(eLnext)
                if e is eNext or e is eNext.Sym:
                    eNext = eNext.next
                mesh_delete(e)
            e = eNext

    def remove_degenerate_faces(self):
        fHead = self.mesh.fHead
        f = fHead.next
        while f is not fHead:
            fNext = f.next
            e = f.anEdge
            if e.Lnext.Lnext is e:
                _add_winding(e.Onext, e)
                mesh_delete(e)
            f = fNext

    def compute_interior(self):
        self.tess.fatal_error = False
        self.remove_degenerate_edges()
        pq = self.pq = _PriorityQ()
        vHead = self.mesh.vHead
        v = vHead.next
        while v is not vHead:
            v.pqHandle = pq.insert(v)
            v = v.next
        pq.init()
        self.add_sentinel(-SENTINEL_COORD)
        self.add_sentinel(SENTINEL_COORD)
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                vNext = pq.minimum()
                if vNext is None or not vert_eq(vNext, v):
                    break
                vNext = pq.extract_min()
                self.splice_merge_vertices(v.anEdge, vNext.anEdge)
            self.sweep_event(v)
        # the dictionary holds only the sentinels (and at most one fixable edge) now
        while self.head.next.key is not None:
            self.delete_region(self.head.next.key)
        self.remove_degenerate_faces()


# --- the monotone regions' triangulation (tessmono.c) --------------------------------------------

def tessellate_mono_region(face):
    up = face.anEdge
    while vert_leq(up.Dst, up.Org):
        up = up.Lprev
    while vert_leq(up.Org, up.Dst):
        up = up.Lnext
    lo = up.Lprev
    while up.Lnext is not lo:
        if vert_leq(up.Dst, lo.Org):
            while lo.Lnext is not up and (edge_goes_left(lo.Lnext) or
                                          edge_sign(lo.Org, lo.Dst, lo.Lnext.Dst) <= 0):
                lo = mesh_connect(lo.Lnext, lo).Sym
            lo = lo.Lprev
        else:
            while lo.Lnext is not up and (edge_goes_right(up.Lprev) or
                                          edge_sign(up.Dst, up.Org, up.Lprev.Org) >= 0):
                up = mesh_connect(up, up.Lprev).Sym
            up = up.Lnext
    while lo.Lnext.Lnext is not up:
        lo = mesh_connect(lo.Lnext, lo).Sym


def tessellate_interior(mesh):
    f = mesh.fHead.next
    while f is not mesh.fHead:
        nxt = f.next
        if f.inside:
            tessellate_mono_region(f)
        f = nxt


def set_winding_number(mesh, value, keep_only_boundary):
    e = mesh.eHead.next
    while e is not mesh.eHead:
        eNext = e.next
        if e.Rface.inside != e.Lface.inside:
            e.winding = value if e.Lface.inside else -value
        elif not keep_only_boundary:
            e.winding = 0
        else:
            mesh_delete(e)
        e = eNext


# --- normal and projection (normal.c) -------------------------------------------------------

def _long_axis(v):
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _vertices(mesh):
    v = mesh.vHead.next
    while v is not mesh.vHead:
        yield v
        v = v.next


def _compute_normal(mesh):
    maxVal = [-2 * GLU_TESS_MAX_COORD] * 3
    minVal = [2 * GLU_TESS_MAX_COORD] * 3
    maxVert, minVert = [None] * 3, [None] * 3
    for v in _vertices(mesh):
        for i in range(3):
            c = v.coords[i]
            if c < minVal[i]:
                minVal[i], minVert[i] = c, v
            if c > maxVal[i]:
                maxVal[i], maxVert[i] = c, v
    i = 0
    if maxVal[1] - minVal[1] > maxVal[0] - minVal[0]:
        i = 1
    if maxVal[2] - minVal[2] > maxVal[i] - minVal[i]:
        i = 2
    if minVal[i] >= maxVal[i]:
        return [0.0, 0.0, 1.0]
    maxLen2 = 0.0
    norm = [0.0, 0.0, 0.0]
    v1, v2 = minVert[i], maxVert[i]
    d1 = [v1.coords[k] - v2.coords[k] for k in range(3)]
    for v in _vertices(mesh):
        d2 = [v.coords[k] - v2.coords[k] for k in range(3)]
        tNorm = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                 d1[0] * d2[1] - d1[1] * d2[0]]
        tLen2 = tNorm[0] * tNorm[0] + tNorm[1] * tNorm[1] + tNorm[2] * tNorm[2]
        if tLen2 > maxLen2:
            maxLen2, norm = tLen2, tNorm
    if maxLen2 <= 0:
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _check_orientation(tess):
    mesh = tess.mesh
    area = 0.0
    f = mesh.fHead.next
    while f is not mesh.fHead:
        e = f.anEdge
        if e.winding > 0:
            while True:
                area += (e.Org.s - e.Dst.s) * (e.Org.t + e.Dst.t)
                e = e.Lnext
                if e is f.anEdge:
                    break
        f = f.next
    if area < 0:
        for v in _vertices(mesh):
            v.t = -v.t


def project_polygon(tess):
    norm = list(tess.normal)
    computed = False
    if norm == [0.0, 0.0, 0.0]:
        norm = _compute_normal(tess.mesh)
        computed = True
    i = _long_axis(norm)
    sUnit, tUnit = [0.0] * 3, [0.0] * 3
    sUnit[(i + 1) % 3] = 1.0                 # S_UNIT_X, S_UNIT_Y = 1, 0
    sUnit[(i + 2) % 3] = 0.0
    tUnit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    tUnit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    for v in _vertices(tess.mesh):
        c = v.coords
        v.s = c[0] * sUnit[0] + c[1] * sUnit[1] + c[2] * sUnit[2]
        v.t = c[0] * tUnit[0] + c[1] * tUnit[1] + c[2] * tUnit[2]
    if computed:
        _check_orientation(tess)


# --- the tessellator object (tess.c) and its output (render.c) --------------------------------

T_DORMANT, T_IN_POLYGON, T_IN_CONTOUR = 0, 1, 2


class Tessellator:
    """A GLUtesselator: the state machine, the callbacks and the rendering of the result."""

    def __init__(self):
        self.state = T_DORMANT
        self.normal = (0.0, 0.0, 0.0)
        self.tolerance = 0.0
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.callbacks = {}
        self.polygon_data = _NO_DATA
        self.mesh = None
        self.last_edge = None
        self.cache = []
        self.empty_cache = False
        self.fatal_error = False

    # callbacks: the _DATA form, when set, is the one called (CALL_*_OR_*_DATA); what PyOpenGL
    # hands a Python callback is reproduced: a NULL polygon data reaches it as None, except that
    # GLU_TESS_VERTEX_DATA then gets only the vertex
    def _poly(self):
        return None if self.polygon_data is _NO_DATA else self.polygon_data

    def _call(self, which, which_data, *args):
        f = self.callbacks.get(which_data)
        if f is not None:
            if which_data == GLU_TESS_VERTEX_DATA and self.polygon_data is _NO_DATA:
                return f(*args)
            return f(*args, self._poly())
        f = self.callbacks.get(which)
        if f is not None:
            return f(*args)

    def _error(self, code):
        self._call(GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, code)

    def _begin(self, mode):
        self._call(GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, mode)

    def _vertex(self, data):
        self._call(GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, None if data is _NO_DATA else data)

    def _end(self):
        self._call(GLU_TESS_END, GLU_TESS_END_DATA)

    def _edge_flag(self, flag):
        self._call(GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA, C.GL_TRUE if flag else C.GL_FALSE)

    def _combine(self, coords, data, weights):
        f = self.callbacks.get(GLU_TESS_COMBINE_DATA)
        vd = [None if d is _NO_DATA else d for d in data]
        if f is not None:
            return f(coords, vd, weights, self._poly())
        f = self.callbacks.get(GLU_TESS_COMBINE)
        if f is not None:
            return f(coords, vd, weights)
        return _NO_DATA

    @property
    def flag_boundary(self):
        return GLU_TESS_EDGE_FLAG in self.callbacks or GLU_TESS_EDGE_FLAG_DATA in self.callbacks

    def _renders(self):
        return any(w in self.callbacks for w in (
            GLU_TESS_BEGIN, GLU_TESS_END, GLU_TESS_VERTEX, GLU_TESS_EDGE_FLAG,
            GLU_TESS_BEGIN_DATA, GLU_TESS_END_DATA, GLU_TESS_VERTEX_DATA,
            GLU_TESS_EDGE_FLAG_DATA))

    # state machine
    def require(self, state):
        while self.state != state:
            if self.state < state:
                if self.state == T_DORMANT:
                    self._error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(_NO_DATA)
                elif self.state == T_IN_POLYGON:
                    self._error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            else:
                if self.state == T_IN_CONTOUR:
                    self._error(GLU_TESS_MISSING_END_CONTOUR)
                    self.end_contour()
                elif self.state == T_IN_POLYGON:
                    self._error(GLU_TESS_MISSING_END_POLYGON)
                    self.state = T_DORMANT           # MakeDormant
                    self.last_edge = None
                    self.mesh = None

    def begin_polygon(self, data):
        self.require(T_DORMANT)
        self.state = T_IN_POLYGON
        self.cache = []
        self.empty_cache = False
        self.mesh = None
        self.polygon_data = data

    def begin_contour(self):
        self.require(T_IN_POLYGON)
        self.state = T_IN_CONTOUR
        self.last_edge = None
        if self.cache:
            self.empty_cache = True

    def end_contour(self):
        self.require(T_IN_CONTOUR)
        self.state = T_IN_POLYGON

    def _add_vertex(self, coords, data):
        e = self.last_edge
        if e is None:
            e = self.mesh.make_edge()
            mesh_splice(e, e.Sym)
        else:
            mesh_split_edge(e)
            e = e.Lnext
        e.Org.data = data
        e.Org.coords = list(coords)
        e.winding = 1
        e.Sym.winding = -1
        self.last_edge = e

    def _empty_cache(self):
        self.mesh = Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.empty_cache = False

    def vertex(self, coords, data):
        self.require(T_IN_CONTOUR)
        if self.empty_cache:
            self._empty_cache()
            self.last_edge = None
        clamped = []
        too_large = False
        for x in coords:
            if x < -GLU_TESS_MAX_COORD:
                x, too_large = -GLU_TESS_MAX_COORD, True
            if x > GLU_TESS_MAX_COORD:
                x, too_large = GLU_TESS_MAX_COORD, True
            clamped.append(x)
        if too_large:
            self._error(GLU_TESS_COORD_TOO_LARGE)
        if self.mesh is None:
            if len(self.cache) < TESS_MAX_CACHE:
                self.cache.append((clamped, data))
                return
            self._empty_cache()
        self._add_vertex(clamped, data)

    def end_polygon(self):
        self.require(T_IN_POLYGON)
        self.state = T_DORMANT
        if self.mesh is None:
            if not self.flag_boundary and self._render_cache():
                self.polygon_data = _NO_DATA
                return
            self._empty_cache()
        project_polygon(self)
        _Sweep(self).compute_interior()
        mesh = self.mesh
        if not self.fatal_error:
            if self.boundary_only:
                set_winding_number(mesh, 1, True)
            else:
                tessellate_interior(mesh)
            if self._renders():
                if self.boundary_only:
                    self._render_boundary(mesh)
                else:
                    self._render_mesh(mesh)
        self.mesh = None
        self.polygon_data = _NO_DATA

    # render.c
    def _render_mesh(self, mesh):
        self.lonely = None
        f = mesh.fHead.next
        while f is not mesh.fHead:
            f.marked = False
            f = f.next
        f = mesh.fHead.next
        while f is not mesh.fHead:
            if f.inside and not f.marked:
                self._render_maximum_face_group(f)
            f = f.next
        if self.lonely is not None:
            self._render_lonely_triangles(self.lonely)
            self.lonely = None

    def _render_maximum_face_group(self, fOrig):
        e = fOrig.anEdge
        best = (1, e, self._render_triangle)
        if not self.flag_boundary:
            for cand in (_maximum_fan(e), _maximum_fan(e.Lnext), _maximum_fan(e.Lprev)):
                if cand[0] > best[0]:
                    best = (cand[0], cand[1], self._render_fan)
            for cand in (_maximum_strip(e), _maximum_strip(e.Lnext), _maximum_strip(e.Lprev)):
                if cand[0] > best[0]:
                    best = (cand[0], cand[1], self._render_strip)
        size, eStart, render = best
        render(eStart, size)

    def _render_triangle(self, e, size):
        f = e.Lface
        f.trail = self.lonely
        self.lonely = f
        f.marked = True

    def _render_lonely_triangles(self, f):
        edge_state = -1
        self._begin(C.GL_TRIANGLES)
        while f is not None:
            e = f.anEdge
            while True:
                if self.flag_boundary:
                    new_state = not e.Rface.inside
                    if edge_state != new_state:
                        edge_state = new_state
                        self._edge_flag(edge_state)
                self._vertex(e.Org.data)
                e = e.Lnext
                if e is f.anEdge:
                    break
            f = f.trail
        self._end()

    def _render_fan(self, e, size):
        self._begin(C.GL_TRIANGLE_FAN)
        self._vertex(e.Org.data)
        self._vertex(e.Dst.data)
        while not _marked(e.Lface):
            e.Lface.marked = True
            e = e.Onext
            self._vertex(e.Dst.data)
        self._end()

    def _render_strip(self, e, size):
        self._begin(C.GL_TRIANGLE_STRIP)
        self._vertex(e.Org.data)
        self._vertex(e.Dst.data)
        while not _marked(e.Lface):
            e.Lface.marked = True
            e = e.Dprev
            self._vertex(e.Org.data)
            if _marked(e.Lface):
                break
            e.Lface.marked = True
            e = e.Onext
            self._vertex(e.Dst.data)
        self._end()

    def _render_boundary(self, mesh):
        f = mesh.fHead.next
        while f is not mesh.fHead:
            if f.inside:
                self._begin(C.GL_LINE_LOOP)
                e = f.anEdge
                while True:
                    self._vertex(e.Org.data)
                    e = e.Lnext
                    if e is f.anEdge:
                        break
                self._end()
            f = f.next

    def _cache_normal(self, norm, check):
        """render.c's ComputeNormal over the cached single contour."""
        cache = self.cache
        v0 = cache[0][0]
        sign = 0
        if not check:
            norm[0] = norm[1] = norm[2] = 0.0
        vc = cache[1][0]
        xc, yc, zc = vc[0] - v0[0], vc[1] - v0[1], vc[2] - v0[2]
        for vc, _ in cache[2:]:
            xp, yp, zp = xc, yc, zc
            xc, yc, zc = vc[0] - v0[0], vc[1] - v0[1], vc[2] - v0[2]
            n = (yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc)
            dot = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2]
            if not check:
                if dot >= 0:
                    norm[0] += n[0]
                    norm[1] += n[1]
                    norm[2] += n[2]
                else:
                    norm[0] -= n[0]
                    norm[1] -= n[1]
                    norm[2] -= n[2]
            elif dot != 0:
                if dot > 0:
                    if sign < 0:
                        return 2
                    sign = 1
                else:
                    if sign > 0:
                        return 2
                    sign = -1
        return sign

    def _render_cache(self):
        """__gl_renderCache: one contour convex from its first vertex -> one fan."""
        cache = self.cache
        if len(cache) < 3:
            return True
        norm = list(self.normal)
        if norm == [0.0, 0.0, 0.0]:
            self._cache_normal(norm, False)
        sign = self._cache_normal(norm, True)
        if sign == 2:
            return False
        if sign == 0:
            return True
        rule = self.winding_rule
        if rule == GLU_TESS_WINDING_POSITIVE and sign < 0:
            return True
        if rule == GLU_TESS_WINDING_NEGATIVE and sign > 0:
            return True
        if rule == GLU_TESS_WINDING_ABS_GEQ_TWO:
            return True
        self._begin(C.GL_LINE_LOOP if self.boundary_only else
                    C.GL_TRIANGLE_FAN if len(cache) > 3 else C.GL_TRIANGLES)
        self._vertex(cache[0][1])
        rest = cache[1:] if sign > 0 else cache[:0:-1]
        for _, data in rest:
            self._vertex(data)
        self._end()
        return True


def _marked(f):
    return not f.inside or f.marked


def _maximum_fan(eOrig):
    size = 0
    trail = []
    e = eOrig
    while not _marked(e.Lface):
        trail.append(e.Lface)
        e.Lface.marked = True
        size += 1
        e = e.Onext
    e = eOrig
    while not _marked(e.Rface):
        trail.append(e.Rface)
        e.Rface.marked = True
        size += 1
        e = e.Oprev
    for f in trail:
        f.marked = False
    return size, e


def _maximum_strip(eOrig):
    headSize = tailSize = 0
    trail = []

    def add(f):
        trail.append(f)
        f.marked = True
    e = eOrig
    while not _marked(e.Lface):
        add(e.Lface)
        tailSize += 1
        e = e.Dprev
        if _marked(e.Lface):
            break
        add(e.Lface)
        tailSize += 1
        e = e.Onext
    eTail = e
    e = eOrig
    while not _marked(e.Rface):
        add(e.Rface)
        headSize += 1
        e = e.Oprev
        if _marked(e.Rface):
            break
        add(e.Rface)
        headSize += 1
        e = e.Dnext
    eHead = e
    size = tailSize + headSize
    if tailSize % 2 == 0:
        start = eTail.Sym
    elif headSize % 2 == 0:
        start = eHead
    else:
        size -= 1
        start = eHead.Onext
    for f in trail:
        f.marked = False
    return size, start


# --- the GLU entry points, with PyOpenGL's signatures ------------------------------------------

_CALLBACKS = (GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR, GLU_TESS_EDGE_FLAG,
              GLU_TESS_COMBINE, GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA,
              GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE_DATA)
_RULES = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
          GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO)


def _tess(t, what):
    if not isinstance(t, Tessellator):
        raise TypeError(f"{what} needs a tessellator from gluNewTess(), got {type(t).__name__}")
    return t


def gluNewTess():
    return Tessellator()


def gluDeleteTess(tess):
    _tess(tess, "gluDeleteTess").require(T_DORMANT)


def gluTessCallback(tess, which, function):
    """Set (or, with None, clear) a callback.  The _DATA forms receive the polygon data given to
    gluTessBeginPolygon as their last argument; the combine callbacks return the new vertex's
    data.  As in PyOpenGL, an unknown ``which`` is a ValueError."""
    t = _tess(tess, "gluTessCallback")
    if which not in _CALLBACKS:
        raise ValueError(f"gluTessCallback: no tessellator callback {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"gluTessCallback: the callback must be callable, got {function!r}")
    if function is None:
        t.callbacks.pop(which, None)
    else:
        t.callbacks[which] = function


def gluTessProperty(tess, which, value):
    t = _tess(tess, "gluTessProperty")
    value = float(value)
    if which == GLU_TESS_TOLERANCE:
        if 0.0 <= value <= 1.0:
            t.tolerance = value
            return
    elif which == GLU_TESS_WINDING_RULE:
        if value == int(value):
            if int(value) in _RULES:
                t.winding_rule = int(value)
                return
            # SGI's tess.c falls through from an unknown integer rule into
            # GLU_TESS_BOUNDARY_ONLY (a missing break), without an error; so does Mesa's GLU
            t.boundary_only = value != 0
            return
    elif which == GLU_TESS_BOUNDARY_ONLY:
        t.boundary_only = value != 0
        return
    else:
        t._error(GLU_INVALID_ENUM)
        return
    t._error(GLU_INVALID_VALUE)


def gluGetTessProperty(tess, which, data=None):
    t = _tess(tess, "gluGetTessProperty")
    if which == GLU_TESS_TOLERANCE:
        return t.tolerance
    if which == GLU_TESS_WINDING_RULE:
        return float(t.winding_rule)
    if which == GLU_TESS_BOUNDARY_ONLY:
        return float(t.boundary_only)
    t._error(GLU_INVALID_ENUM)
    return 0.0


def gluTessNormal(tess, valueX, valueY, valueZ):
    _tess(tess, "gluTessNormal").normal = (float(valueX), float(valueY), float(valueZ))


def gluTessBeginPolygon(tess, data=None):
    _tess(tess, "gluTessBeginPolygon").begin_polygon(data)


def gluTessBeginContour(tess):
    _tess(tess, "gluTessBeginContour").begin_contour()


def gluTessEndContour(tess):
    _tess(tess, "gluTessEndContour").end_contour()


def gluTessVertex(tess, location, data=None):
    """Add a vertex at ``location`` (3 numbers); ``data`` is what the vertex callback receives
    for it (often the location itself, for glVertex3dv)."""
    t = _tess(tess, "gluTessVertex")
    loc = np.asarray(location, np.float64).reshape(-1)
    if loc.size != 3:
        raise ValueError(f"gluTessVertex needs 3 doubles for the location, got {location!r}")
    t.vertex(loc.tolist(), data)


def gluTessEndPolygon(tess):
    _tess(tess, "gluTessEndPolygon").end_polygon()


# GLU 1.0's interface
def gluBeginPolygon(tess):
    t = _tess(tess, "gluBeginPolygon")
    t.begin_polygon(_NO_DATA)
    t.begin_contour()


def gluNextContour(tess, type):
    t = _tess(tess, "gluNextContour")
    t.end_contour()
    t.begin_contour()


def gluEndPolygon(tess):
    t = _tess(tess, "gluEndPolygon")
    t.end_contour()
    t.end_polygon()


__all__ = ["gluNewTess", "gluDeleteTess", "gluTessCallback", "gluTessProperty",
           "gluGetTessProperty", "gluTessNormal", "gluTessBeginPolygon", "gluTessBeginContour",
           "gluTessVertex", "gluTessEndContour", "gluTessEndPolygon", "gluBeginPolygon",
           "gluNextContour", "gluEndPolygon"] + \
    [n for n in dir() if n.startswith("GLU_") and n not in ("GLU_INVALID_ENUM",
                                                             "GLU_INVALID_VALUE",
                                                             "GLU_OUT_OF_MEMORY")]
