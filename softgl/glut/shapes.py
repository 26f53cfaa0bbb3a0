"""GLUT's solids and wire shapes, tessellated as freeglut 3 tessellates them.

freeglut builds each shape's vertices and normals in single precision and draws them from client
arrays: polyhedra with glDrawArrays (triangles) or glDrawElements (faces split into triangles),
round shapes as one GL_TRIANGLE_STRIP per stack.  The same order, winding and float32 arithmetic
here give the same pixels.  Wire shapes are GL_LINE_LOOP per face, or line strips/loops along the
two parameter directions.
"""
import math

import numpy as np

from .. import constants as C
from .. import gl
from ._draw import draw_arrays as _draw
from .teapot import draw_teapot

f32 = np.float32


# --- polyhedra ------------------------------------------------------------------------------
# Vertex positions, faces (counter-clockwise seen from outside, in freeglut's order and with its
# first vertex) and one normal per face.

def _tetrahedron():
    r2, r6 = math.sqrt(2.0), math.sqrt(6.0)
    v = np.array([[1, 0, 0], [-1 / 3, 2 * r2 / 3, 0], [-1 / 3, -r2 / 3, r6 / 3],
                  [-1 / 3, -r2 / 3, -r6 / 3]], f32)
    faces = np.array([[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]])
    return v, faces, -v                      # each face's normal: minus the vertex it lacks


def _octahedron():
    v = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], f32)
    faces = np.array([[0, 1, 2], [0, 5, 1], [0, 2, 4], [0, 4, 5],
                      [3, 2, 1], [3, 1, 5], [3, 4, 2], [3, 5, 4]])
    c = v[faces].sum(axis=1)
    return v, faces, (c / np.linalg.norm(c, axis=1, keepdims=True)).astype(f32)


def _icosahedron():
    x, r = 1 / math.sqrt(5.0), 2 / math.sqrt(5.0)
    ring = lambda sx, degrees: [[sx, r * math.cos(math.radians(a)), r * math.sin(math.radians(a))]  # noqa: E731
                                for a in degrees]
    v = np.array([[1, 0, 0]] + ring(x, (0, 72, 144, 216, 288)) +
                 ring(-x, (180, 108, 36, -36, -108)) + [[-1, 0, 0]], f32)
    faces = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1],
                      [1, 8, 2], [2, 7, 3], [3, 6, 4], [4, 10, 5], [5, 9, 1],
                      [1, 9, 8], [2, 8, 7], [3, 7, 6], [4, 6, 10], [5, 10, 9],
                      [11, 9, 10], [11, 8, 9], [11, 7, 8], [11, 6, 7], [11, 10, 6]])
    a, b, c = (v[faces[:, i]].astype(np.float64) for i in range(3))
    return v, faces, np.cross(b - a, c - a).astype(f32)   # freeglut's are not unit length


def _dodecahedron():
    s, t = (math.sqrt(5.0) - 1) / 2, (math.sqrt(5.0) + 1) / 2
    v = np.array([[0, t, s], [-1, 1, 1], [-s, 0, t], [s, 0, t], [1, 1, 1],
                  [0, t, -s], [1, 1, -1], [s, 0, -t], [-s, 0, -t], [-1, 1, -1],
                  [0, -t, s], [1, -1, 1], [-1, -1, 1], [0, -t, -s], [-1, -1, -1],
                  [1, -1, -1], [t, -s, 0], [t, s, 0], [-t, s, 0], [-t, -s, 0]], f32)
    faces = np.array([[0, 1, 2, 3, 4], [5, 6, 7, 8, 9], [10, 11, 3, 2, 12], [13, 14, 8, 7, 15],
                      [3, 11, 16, 17, 4], [2, 1, 18, 19, 12], [7, 6, 17, 16, 15],
                      [8, 14, 19, 18, 9], [17, 6, 5, 0, 4], [16, 11, 10, 13, 15],
                      [18, 1, 0, 5, 9], [19, 14, 13, 10, 12]])
    c = v[faces].astype(np.float64).sum(axis=1)
    return v, faces, (c / np.linalg.norm(c, axis=1, keepdims=True)).astype(f32)


def _cube():
    v = np.array([[.5, .5, .5], [-.5, .5, .5], [-.5, -.5, .5], [.5, -.5, .5],
                  [.5, -.5, -.5], [.5, .5, -.5], [-.5, .5, -.5], [-.5, -.5, -.5]], f32)
    faces = np.array([[0, 1, 2, 3], [0, 3, 4, 5], [0, 5, 6, 1],
                      [1, 6, 7, 2], [7, 4, 3, 2], [4, 7, 6, 5]])
    n = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], f32)
    return v, faces, n


# freeglut splits a quad as (0,1,2)(0,2,3) and a pentagon as (0,1,2)(0,2,4)(4,2,3).
_SPLIT = {4: np.array([0, 1, 2, 0, 2, 3]), 5: np.array([0, 1, 2, 0, 2, 4, 4, 2, 3])}


def _polyhedron(shape, wire, scale=1.0):
    v, faces, normals = shape()
    nf, per = faces.shape
    verts = (v[faces].reshape(-1, 3) * f32(scale)).astype(f32)   # each face its own vertices
    norms = np.repeat(normals, per, axis=0)
    if wire:
        _draw(verts, norms, C.GL_LINE_LOOP, count=per)
    elif per == 3:
        _draw(verts, norms, C.GL_TRIANGLES)
    else:
        idx = (np.arange(nf)[:, None] * per + _SPLIT[per][None, :]).reshape(1, -1)
        _draw(verts, norms, C.GL_TRIANGLES, parts=idx)


def glutSolidTetrahedron():
    _polyhedron(_tetrahedron, False)


def glutWireTetrahedron():
    _polyhedron(_tetrahedron, True)


def glutSolidOctahedron():
    _polyhedron(_octahedron, False)


def glutWireOctahedron():
    _polyhedron(_octahedron, True)


def glutSolidIcosahedron():
    _polyhedron(_icosahedron, False)


def glutWireIcosahedron():
    _polyhedron(_icosahedron, True)


def glutSolidDodecahedron():
    _polyhedron(_dodecahedron, False)


def glutWireDodecahedron():
    _polyhedron(_dodecahedron, True)


def glutSolidCube(size):
    _polyhedron(_cube, False, float(size))


def glutWireCube(size):
    _polyhedron(_cube, True, float(size))


# --- round shapes ---------------------------------------------------------------------------

def _circle(n, half=False):
    """freeglut's table of sin and cos around a circle (or half of one): |n| + 1 entries, the
    last repeating the first; a negative n runs the other way.  Single precision throughout."""
    size = abs(n)
    angle = f32((1 if half else 2) * f32(math.pi)) / f32(n if n != 0 else 1)
    i = np.arange(size + 1)
    a = (f32(angle) * i.astype(f32)).astype(f32).astype(np.float64)
    s, c = np.sin(a).astype(f32), np.cos(a).astype(f32)
    s[0], c[0] = 0, 1
    if half:
        s[size], c[size] = 0, -1
    else:
        s[size], c[size] = s[0], c[0]
    return s, c


def _ints(*values):
    return [int(v) for v in values]


def _sphere(radius, slices, stacks, wire):
    slices, stacks = _ints(slices, stacks)
    if slices <= 0 or stacks < 2:
        return
    r = f32(radius)
    s1, c1 = _circle(-slices)
    s2, c2 = _circle(stacks, half=True)
    x = (c1[None, :slices] * s2[1:stacks, None]).reshape(-1)
    y = (s1[None, :slices] * s2[1:stacks, None]).reshape(-1)
    z = np.repeat(c2[1:stacks], slices)
    ring = np.stack([x, y, z], axis=1).astype(f32)
    normals = np.vstack([[[0, 0, 1]], ring, [[0, 0, -1]]]).astype(f32)
    verts = np.vstack([[[0, 0, r]], ring * r, [[0, 0, -r]]]).astype(f32)
    nvert = len(verts)
    j = np.arange(slices)
    if wire:
        stack_loops = 1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]
        slice_strips = np.hstack([np.zeros((slices, 1), int),
                                  1 + j[:, None] + np.arange(stacks - 1)[None, :] * slices,
                                  np.full((slices, 1), nvert - 1)])
        _draw(verts, normals, C.GL_LINE_STRIP, parts=slice_strips)
        _draw(verts, normals, C.GL_LINE_LOOP, parts=stack_loops)
        return
    strips = []
    top = np.empty(2 * (slices + 1), int)
    top[0::2], top[1::2] = np.append(j + 1, 1), 0
    strips.append(top)
    for i in range(stacks - 2):
        off = 1 + i * slices
        s = np.empty(2 * (slices + 1), int)
        s[0::2], s[1::2] = np.append(off + j + slices, off + slices), np.append(off + j, off)
        strips.append(s)
    off = 1 + (stacks - 2) * slices
    bottom = np.empty(2 * (slices + 1), int)
    bottom[0::2], bottom[1::2] = nvert - 1, np.append(off + j, off)
    strips.append(bottom)
    _draw(verts, normals, C.GL_TRIANGLE_STRIP, parts=np.array(strips))


def glutSolidSphere(radius, slices, stacks):
    _sphere(radius, slices, stacks, False)


def glutWireSphere(radius, slices, stacks):
    _sphere(radius, slices, stacks, True)


def _rings(s, c, radius, z, slices):
    return np.stack([c[:slices] * radius, s[:slices] * radius, np.full(slices, z, f32)], axis=1)


def _strip(a, b):
    """Indices of a triangle strip zig-zagging a[0], b[0], a[1], b[1], ... closed at the end."""
    s = np.empty(2 * (len(a) + 1), int)
    s[0::2], s[1::2] = np.append(a, a[0]), np.append(b, b[0])
    return s


def _draw_round(verts, normals, slices, stacks, wire, loops, top_cap):
    """Draw a cone or cylinder laid out as freeglut lays them out: vertex 0 the bottom centre,
    a ring of ``slices`` for the bottom cap, stacks + 1 rings up the side, and for a cylinder
    (``top_cap``) a ring and the centre of the top.  Wire: ``loops`` side rings as line loops
    and the slices as lines; solid: one triangle strip per ring of the side and per cap."""
    verts, normals = verts.astype(f32), normals.astype(f32)
    j = np.arange(slices)
    if wire:
        stack_loops = 1 + (np.arange(loops)[:, None] + 1) * slices + j[None, :]
        lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1).reshape(1, -1)
        _draw(verts, normals, C.GL_LINES, parts=lines)
        _draw(verts, normals, C.GL_LINE_LOOP, parts=stack_loops)
        return
    strips = [_strip(np.zeros(slices, int), j + 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        strips.append(_strip(off + j, off + j + slices))
    if top_cap:
        off = 1 + (stacks + 2) * slices
        strips.append(_strip(off + j, np.full(slices, len(verts) - 1)))
    _draw(verts, normals, C.GL_TRIANGLE_STRIP, parts=np.array(strips))


def _cone(base, height, slices, stacks, wire):
    slices, stacks = _ints(slices, stacks)
    if slices <= 0 or stacks < 1:
        return
    base, height = f32(base), f32(height)
    z_step = f32(height / f32(stacks))
    r_step = f32(base / f32(stacks))
    hyp = math.sqrt(float(height) * float(height) + float(base) * float(base))
    cosn, sinn = f32(float(height) / hyp), f32(float(base) / hyp)
    s, c = _circle(-slices)
    verts = [np.zeros((1, 3), f32), _rings(s, c, base, f32(0), slices)]
    normals = [np.array([[0, 0, -1]], f32), np.tile(np.array([0, 0, -1], f32), (slices, 1))]
    z, r = f32(0), base
    side_n = np.stack([c[:slices] * cosn, s[:slices] * cosn, np.full(slices, sinn, f32)], axis=1)
    for _ in range(stacks + 1):
        verts.append(_rings(s, c, r, z, slices))
        normals.append(side_n)
        z = f32(z + z_step)
        r = f32(r - r_step)
    _draw_round(np.vstack(verts), np.vstack(normals), slices, stacks, wire, stacks, False)


def glutSolidCone(base, height, slices, stacks):
    _cone(base, height, slices, stacks, False)


def glutWireCone(base, height, slices, stacks):
    _cone(base, height, slices, stacks, True)


def _cylinder(radius, height, slices, stacks, wire):
    slices, stacks = _ints(slices, stacks)
    if slices <= 0 or stacks < 1:
        return
    radius, height = f32(radius), f32(height)
    z_step = f32(height / f32(stacks))
    s, c = _circle(-slices)
    side_n = np.stack([c[:slices], s[:slices], np.zeros(slices, f32)], axis=1)
    verts = [np.zeros((1, 3), f32), _rings(s, c, radius, f32(0), slices)]
    normals = [np.array([[0, 0, -1]], f32), np.tile(np.array([0, 0, -1], f32), (slices, 1))]
    z = f32(0)
    for _ in range(stacks + 1):
        verts.append(_rings(s, c, radius, z, slices))
        normals.append(side_n)
        z = f32(z + z_step)
    z = f32(z - z_step)
    verts += [_rings(s, c, radius, z, slices), np.array([[0, 0, height]], f32)]
    normals += [np.tile(np.array([0, 0, 1], f32), (slices, 1)), np.array([[0, 0, 1]], f32)]
    _draw_round(np.vstack(verts), np.vstack(normals), slices, stacks, wire, stacks + 1, True)


def glutSolidCylinder(radius, height, slices, stacks):
    _cylinder(radius, height, slices, stacks, False)


def glutWireCylinder(radius, height, slices, stacks):
    _cylinder(radius, height, slices, stacks, True)


def _torus(inner, outer, sides, rings, wire):
    sides, rings = _ints(sides, rings)
    if sides < 2 or rings < 2:
        return
    ir, orad = f32(inner), f32(outer)
    spsi, cpsi = _circle(rings)
    sphi, cphi = _circle(-sides)
    cpsi, spsi = cpsi[:rings, None], spsi[:rings, None]
    cphi, sphi = cphi[None, :sides], sphi[None, :sides]
    tube = (orad + cphi * ir).astype(f32)
    verts = np.stack([cpsi * tube, spsi * tube, np.broadcast_to(sphi * ir, (rings, sides))],
                     axis=2).reshape(-1, 3).astype(f32)
    normals = np.stack([cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, (rings, sides))],
                       axis=2).reshape(-1, 3).astype(f32)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]     # [ring, side]
    if wire:
        _draw(verts, normals, C.GL_LINE_LOOP, parts=grid)
        _draw(verts, normals, C.GL_LINE_LOOP, parts=grid.T)
        return
    strips = []
    for i in range(sides):
        ioff = 1 if i < sides - 1 else -i
        strips.append(_strip(grid[:, i], grid[:, i] + ioff))
    _draw(verts, normals, C.GL_TRIANGLE_STRIP, parts=np.array(strips))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _torus(innerRadius, outerRadius, nsides, rings, False)


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _torus(innerRadius, outerRadius, nsides, rings, True)


def glutSolidTeapot(size):
    draw_teapot(float(size), False)


def glutWireTeapot(size):
    draw_teapot(float(size), True)
