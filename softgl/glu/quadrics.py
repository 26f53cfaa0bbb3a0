"""GLU's quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) with GLU 1.3's tessellation.

SGI's GLU emits each quadric as glBegin/glEnd groups (quad strips, triangle fans, line strips,
points) with a glNormal before the vertices that need one.  Here each group is built as arrays
(positions, and normals where GLU would give one; NaN rows keep the previous normal), the groups
of a quadric are kept per shape (the arrays depend only on the parameters and the quadric's
settings), and drawn through softgl's immediate mode as one batch of primitives
(softgl.api.geometry.Groups), so the vertices, their order and the current normal afterwards are
the ones GLU's calls would leave.  The sine and cosine caches are single precision, as in GLU.
"""
import math

import numpy as np

from .. import constants as C
from ..api.geometry import Groups, glNormal3f

f32 = np.float32

GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021
GLU_ERROR = 100103
GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
CACHE_SIZE = 240                  # GLU caps slices and stacks at CACHE_SIZE - 1


class Quadric:
    def __init__(self):
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback = None

    def error(self, code):
        if self.error_callback is not None:
            self.error_callback(code)


def _sincos(angles):
    a = np.asarray(angles, np.float64).astype(f32).astype(np.float64)   # GLfloat angle
    return np.sin(a).astype(f32), np.cos(a).astype(f32)


def _group(out, mode, pos, normals=None, tex=None):
    """One glBegin(mode) ... glEnd() group, added to ``out``: pos (N, 3); normals (N, 3) float
    with NaN rows for "no glNormal before this vertex", or None for none at all; tex (N, 2): a
    glTexCoord2f before every vertex (gluQuadricTexture), or None."""
    out.append((mode, np.asarray(pos, np.float64),
                None if normals is None else np.asarray(normals, np.float64),
                None if tex is None else np.asarray(tex, np.float32).astype(np.float64)))


# The groups of the shapes drawn lately, by their parameters and the quadric's settings.
_CACHE_ENTRIES = 64
_CACHE_VERTICES = 1 << 16              # larger shapes are built at every call
_shapes = {}


def _draw(q, build, *params):
    """Draw the groups ``build(q, out, *params)`` makes, kept per shape."""
    # (the parameters' types too: a np.float32 radius is computed with in single precision)
    key = (build, params, tuple(map(type, params)), q.normals, q.texture, q.orientation,
           q.draw_style)
    try:
        shape = _shapes.get(key)
    except TypeError:                    # an unhashable parameter (a NumPy array): not kept
        key, shape = None, None
    if shape is None:
        groups = []
        build(q, groups, *params)
        shape = Groups(groups)
        if key is not None and len(shape.pos) <= _CACHE_VERTICES:
            if len(_shapes) >= _CACHE_ENTRIES:
                _shapes.clear()
            _shapes[key] = shape
    shape.draw()


def _interleave(a, b):
    """Rows a0, b0, a1, b1, ... (a quad strip's order)."""
    out = np.empty((2 * len(a),) + a.shape[1:], a.dtype)
    out[0::2], out[1::2] = a, b
    return out


def _frac(i, n):
    """GLU's (float) i / n: a float32 quotient."""
    return (np.asarray(i, np.float32) / f32(n)).astype(f32)


def _st(s, t):
    """(N, 2) texture coordinates from s and t (broadcast against each other)."""
    s, t = np.broadcast_arrays(np.asarray(s, f32), np.asarray(t, f32))
    return np.stack([s, t], 1)


def _disk_tex(radius, outer, s, c):
    """gluPartialDisk's coordinates on a ring of GLfloat ``radius``: texLow = radius / outer /
    2 (a GLfloat), then texLow * sin + 0.5 (in double, passed as a float)."""
    tex = f32(float(radius) / outer / 2)
    return _st((tex * s).astype(np.float64) + 0.5, (tex * c).astype(np.float64) + 0.5)


def _strip(high, low, n_high=None, n_low=None):
    """Interleave two rows of vertices (and their normals) as a quad strip's vertex order."""
    n = len(high)
    pos = np.empty((2 * n, 3))
    pos[0::2], pos[1::2] = high, low
    if n_high is None and n_low is None:
        return pos, None
    nrm = np.full((2 * n, 3), np.nan)
    if n_high is not None:
        nrm[0::2] = n_high
    if n_low is not None:
        nrm[1::2] = n_low
    return pos, nrm


def _valid_counts(q, slices, stacks, minimum_stacks=1):
    slices, stacks = min(int(slices), CACHE_SIZE - 1), int(stacks)
    if slices < 2 or stacks < minimum_stacks:
        q.error(GLU_INVALID_VALUE)
        return None
    return slices, stacks


def cylinder(q, base, top, height, slices, stacks):
    counts = _valid_counts(q, slices, stacks)
    if counts is None or base < 0 or top < 0 or height < 0:
        if counts is not None:
            q.error(GLU_INVALID_VALUE)
        return
    slices, stacks = counts
    delta = f32(base - top)
    length = f32(math.sqrt(float(delta) * float(delta) + height * height))
    if length == 0:
        q.error(GLU_INVALID_VALUE)
        return
    _draw(q, _cylinder, base, top, height, slices, stacks)


def _cylinder(q, out, base, top, height, slices, stacks):
    delta = f32(base - top)
    length = f32(math.sqrt(float(delta) * float(delta) + height * height))
    z_normal = f32(delta / length)
    xy_ratio = f32(height / length)
    sign = f32(1 if q.orientation == GLU_OUTSIDE else -1)
    i = np.arange(slices + 1) % slices
    s, c = _sincos(2 * math.pi * np.arange(slices) / slices)
    s, c = s[i], c[i]
    s3, c3 = _sincos(2 * math.pi * (np.arange(slices) - 0.5) / slices)
    s3, c3 = s3[i], c3[i]
    smooth = np.stack([sign * xy_ratio * s, sign * xy_ratio * c, np.full(slices + 1, z_normal)], 1)
    flat = np.stack([sign * xy_ratio * s3, sign * xy_ratio * c3, np.full(slices + 1, z_normal)], 1)
    face_n = {GLU_SMOOTH: smooth, GLU_FLAT: flat}.get(q.normals)

    def ring(j):
        z = f32(j * height / stacks)
        r = f32(base - float(delta) * float(f32(j / stacks)))
        return np.stack([r * s, r * c, np.full(slices + 1, z)], 1)

    # gluQuadricTexture: (1 - i / slices, j / stacks)
    tex_s = (f32(1) - _frac(np.arange(slices + 1), slices)).astype(f32)

    def ring_tex(j):
        return _st(tex_s, _frac(j, stacks)) if q.texture else None

    style = q.draw_style
    if style == GLU_FILL:
        for j in range(stacks):
            lo, hi = ring(j), ring(j + 1)
            # a glNormal before each pair: the same normal for both vertices
            outside = q.orientation == GLU_OUTSIDE
            first, second = (lo, hi) if outside else (hi, lo)
            pos, nrm = _strip(first, second, face_n, None if face_n is None else face_n)
            tex = None
            if q.texture:
                tex = _interleave(*((ring_tex(j), ring_tex(j + 1)) if outside else
                                    (ring_tex(j + 1), ring_tex(j))))
            _group(out, C.GL_QUAD_STRIP, pos, nrm, tex)
    elif style == GLU_POINT:
        n_pt = None if q.normals == GLU_NONE else smooth[:slices]
        pos = np.stack([ring(j)[:slices] for j in range(stacks + 1)], 1).reshape(-1, 3)
        nrm = None
        if n_pt is not None:
            nrm = np.full((slices, stacks + 1, 3), np.nan)
            nrm[:, 0] = n_pt
            nrm = nrm.reshape(-1, 3)
        tex = None
        if q.texture:
            tex = np.stack([ring_tex(j)[:slices] for j in range(stacks + 1)], 1).reshape(-1, 2)
        _group(out, C.GL_POINTS, pos, nrm, tex)
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        line_n = {GLU_SMOOTH: smooth, GLU_FLAT: flat}.get(q.normals)
        rings = (list(range(1, stacks)) if style == GLU_LINE else []) + [0, stacks]
        for j in rings:
            _group(out, C.GL_LINE_STRIP, ring(j), line_n, ring_tex(j))
        for k in range(slices):
            pos = np.stack([ring(j)[k] for j in range(stacks + 1)])
            nrm = None
            if q.normals != GLU_NONE:
                nrm = np.full((stacks + 1, 3), np.nan)
                nrm[0] = (smooth[k, 0], smooth[k, 1], 0.0)
            tex = _st(tex_s[k], _frac(np.arange(stacks + 1), stacks)) if q.texture else None
            _group(out, C.GL_LINE_STRIP, pos, nrm, tex)


def partial_disk(q, inner, outer, slices, loops, start, sweep):
    slices, loops = min(int(slices), CACHE_SIZE - 1), int(loops)
    if slices < 2 or loops < 1 or outer <= 0 or inner < 0 or inner > outer:
        q.error(GLU_INVALID_VALUE)
        return
    sweep = 360.0 if sweep < -360.0 or sweep > 360.0 else sweep
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    if q.normals != GLU_NONE:
        glNormal3f(0.0, 0.0, 1.0 if q.orientation == GLU_OUTSIDE else -1.0)
    _draw(q, _partial_disk, inner, outer, slices, loops, start, sweep)


def _partial_disk(q, out, inner, outer, slices, loops, start, sweep):
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = f32(outer - inner)
    angles = start / 180.0 * math.pi + (math.pi * sweep / 180.0) * np.arange(slices + 1) / slices
    s, c = _sincos(angles)
    if full:
        s[slices], c[slices] = s[0], c[0]

    def radius(j):
        return f32(outer - float(delta) * float(f32(j / loops)))

    def ring(r, idx=slice(None)):
        return np.stack([r * s[idx], r * c[idx], np.zeros_like(s[idx])], 1)

    def tex(r, idx=slice(None)):
        return _disk_tex(r, outer, s[idx], c[idx]) if q.texture else None

    def radial(k):
        """Vertices (and coordinates) of the line from the outer to the inner radius at k."""
        pos = np.stack([ring(radius(j))[k] for j in range(loops + 1)])
        return pos, (np.stack([tex(radius(j))[k] for j in range(loops + 1)]) if q.texture
                     else None)

    style = q.draw_style
    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            r = radius(loops - 1)
            rim, rim_tex = ring(r), tex(r)
            if q.orientation == GLU_OUTSIDE:
                rim = rim[::-1]
                rim_tex = None if rim_tex is None else rim_tex[::-1]
            _group(out, C.GL_TRIANGLE_FAN, np.vstack([[[0, 0, 0]], rim]), None,
                   None if rim_tex is None else np.vstack([[[0.5, 0.5]], rim_tex]))
        else:
            finish = loops
        for j in range(finish):
            lo, hi = ring(radius(j)), ring(radius(j + 1))
            t_lo, t_hi = tex(radius(j)), tex(radius(j + 1))
            outside = q.orientation == GLU_OUTSIDE
            first, second = (lo, hi) if outside else (hi, lo)
            t = None if t_lo is None else (_interleave(t_lo, t_hi) if outside else
                                           _interleave(t_hi, t_lo))
            _group(out, C.GL_QUAD_STRIP, _strip(first, second)[0], None, t)
    elif style == GLU_POINT:
        pts = [ring(radius(j), slice(0, slices2)) for j in range(loops + 1)]
        t = None
        if q.texture:
            t = np.stack([tex(radius(j), slice(0, slices2)) for j in range(loops + 1)],
                         1).reshape(-1, 2)
        _group(out, C.GL_POINTS, np.stack(pts, 1).reshape(-1, 3), None, t)
    elif style == GLU_LINE:
        if inner == outer:
            t = _st((s / f32(2)).astype(np.float64) + 0.5,
                    (c / f32(2)).astype(np.float64) + 0.5) if q.texture else None
            _group(out, C.GL_LINE_STRIP, ring(f32(inner)), None, t)
            return
        for j in range(loops + 1):
            _group(out, C.GL_LINE_STRIP, ring(radius(j)), None, tex(radius(j)))
        for k in range(slices2):
            _group(out, C.GL_LINE_STRIP, *radial(k))
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for k in (0, slices):
                _group(out, C.GL_LINE_STRIP, *radial(k))
        for j in (0, loops):
            _group(out, C.GL_LINE_STRIP, ring(radius(j)), None, tex(radius(j)))
            if inner == outer:
                break


def sphere(q, radius, slices, stacks):
    slices, stacks = min(int(slices), CACHE_SIZE - 1), min(int(stacks), CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0:
        q.error(GLU_INVALID_VALUE)
        return
    _draw(q, _sphere, radius, slices, stacks)


def _sphere(q, out, radius, slices, stacks):
    outside = q.orientation == GLU_OUTSIDE
    sign = f32(1 if outside else -1)
    ia = np.arange(slices + 1) % slices
    s1a, c1a = (v[ia] for v in _sincos(2 * math.pi * np.arange(slices) / slices))
    s3a, c3a = (v[ia] for v in _sincos(2 * math.pi * (np.arange(slices) - 0.5) / slices))
    sb, cb = _sincos(math.pi * np.arange(stacks + 1) / stacks)
    s2b, c2b = sign * sb, sign * cb
    s1b, c1b = (f32(radius) * sb).astype(f32), (f32(radius) * cb).astype(f32)
    s1b[0] = s1b[stacks] = 0
    s3b, c3b = _sincos(math.pi * (np.arange(stacks + 1) - 0.5) / stacks)
    s3b, c3b = sign * s3b, sign * c3b
    smooth, flat = q.normals == GLU_SMOOTH, q.normals == GLU_FLAT

    def ring(j):
        return np.stack([s1b[j] * s1a, s1b[j] * c1a, np.full(slices + 1, c1b[j])], 1)

    def normals(sa, ca, st, ct):
        return np.stack([sa * st, ca * st, np.full(len(sa), ct)], 1)

    tex_s = (f32(1) - _frac(np.arange(slices + 1), slices)).astype(f32)

    def sphere_tex(j):
        return _st(tex_s, f32(1) - _frac(j, stacks))

    style = q.draw_style
    if style == GLU_FILL:
        start, finish = (1, stacks - 1) if not q.texture else (0, stacks)
        if not q.texture:
            for apex_z, j, st3, reverse in ((f32(radius), 1, 1, outside),
                                            (-f32(radius), stacks - 1, stacks, not outside)):
                rim = ring(j)
                order = np.arange(slices, -1, -1) if reverse else np.arange(slices + 1)
                nrm = np.full((slices + 2, 3), np.nan)
                if smooth:
                    # the apex normal: GLU indexes its slice cache with 0 and with stacks
                    js = 0 if j == 1 else stacks
                    k = min(js, slices)
                    nrm[0] = (s1a[k] * s2b[js], c1a[k] * s2b[js], c2b[js])
                    st, ct = s2b[j], c2b[j]
                    nrm[1:] = normals(s1a[order], c1a[order], st, ct)
                elif flat:
                    st, ct = s3b[st3], c3b[st3]
                    if reverse:
                        # GLU sets no normal before the first rim vertex of a reversed fan
                        k = order[1:]
                        nrm[2:] = normals(s3a[k + 1], c3a[k + 1], st, ct)
                    else:
                        nrm[1:] = normals(s3a[order], c3a[order], st, ct)
                pos = np.vstack([[[0, 0, apex_z]], rim[order]])
                _group(out, C.GL_TRIANGLE_FAN, pos, nrm if (smooth or flat) else None)
        for j in range(start, finish):
            hi, lo = ring(j + 1), ring(j)
            tex = None
            if q.texture:             # (1 - i / slices, 1 - j / stacks) at ring j
                t_hi, t_lo = sphere_tex(j + 1), sphere_tex(j)
                tex = _interleave(t_hi, t_lo) if outside else _interleave(t_lo, t_hi)
            n_first = n_second = None
            if smooth:
                j3, j4 = (j + 1, j) if outside else (j, j + 1)
                n_first = normals(s1a, c1a, s2b[j3], c2b[j3])
                n_second = normals(s1a, c1a, s2b[j4], c2b[j4])
            elif flat:
                n_second = normals(s3a, c3a, s3b[j + 1], c3b[j + 1])
            first, second = (hi, lo) if outside else (lo, hi)
            pos, nrm = _strip(first, second, n_first, n_second)
            _group(out, C.GL_QUAD_STRIP, pos, nrm, tex)
    elif style == GLU_POINT:
        pos = np.vstack([ring(j)[:slices] for j in range(stacks + 1)])
        nrm = None
        if smooth or flat:
            nrm = np.vstack([normals(s1a[:slices], c1a[:slices], s2b[j], c2b[j])
                             for j in range(stacks + 1)])
        tex = np.vstack([sphere_tex(j)[:slices] for j in range(stacks + 1)]) if q.texture \
            else None
        _group(out, C.GL_POINTS, pos, nrm, tex)
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            nrm = None
            if smooth:
                nrm = normals(s1a, c1a, s2b[j], c2b[j])
            elif flat:
                nrm = normals(s3a, c3a, s2b[j], c2b[j])
            _group(out, C.GL_LINE_STRIP, ring(j), nrm, sphere_tex(j) if q.texture else None)
        for k in range(slices):
            pos = np.stack([s1a[k] * s1b, c1a[k] * s1b, c1b], 1)
            nrm = None
            if smooth:
                nrm = np.stack([s1a[k] * s2b, c1a[k] * s2b, c2b], 1)
            elif flat:
                nrm = np.stack([s1a[k] * s3b, c1a[k] * s3b, c3b], 1)
            tex = _st(tex_s[k], f32(1) - _frac(np.arange(stacks + 1), stacks)) if q.texture \
                else None
            _group(out, C.GL_LINE_STRIP, pos, nrm, tex)
