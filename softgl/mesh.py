"""Meshes from files: ``load(path)`` reads OBJ, STL, PLY, OFF, glTF / GLB (through trimesh) into
arrays; ``draw(mesh)`` submits them with client arrays and one glDrawElements.

    from softgl import mesh
    bunny = mesh.load("bunny.ply")         # Mesh: positions, normals, texcoords, indices
    mesh.draw(bunny)                       # smooth: the file's vertex normals (or computed ones)
    mesh.draw(bunny, smooth=False)         # flat: one normal per face, on unshared vertices

``view_scene`` is what ``softgl view`` renders: the mesh lit, framed from its bounding sphere,
optionally on a ground plane with its planar shadow.  Like ``softgl.demo`` it is written against
the GL namespace it is given, so the tests render it on Mesa too.
"""
import math
import os
from dataclasses import dataclass, field

import numpy as np
import trimesh

from . import gl as _softgl_gl
from . import plane_from_point_normal, shadow_matrix

FORMATS = (".obj", ".stl", ".ply", ".off", ".gltf", ".glb")


class MeshError(ValueError):
    """A mesh file that cannot be used: missing, unreadable, of an unknown format, or empty.
    The message is one line naming the file and the problem."""


@dataclass(eq=False)
class Mesh:
    """Indexed triangles as the arrays glVertexPointer / glNormalPointer / glDrawElements take.

    positions (N, 3) float32, normals (N, 3) float32 (unit length), texcoords (N, 2) float32 or
    None, indices (M, 3) uint32 (counter-clockwise front faces, as in the file)."""
    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    texcoords: np.ndarray = None
    name: str = ""
    _flat: tuple = field(default=None, repr=False)

    @property
    def triangles(self):
        return len(self.indices)

    def bounding_sphere(self):
        """(centre, radius): the centre of the bounding box and the distance from it to the
        farthest vertex (a sphere holding every vertex, close to the smallest one)."""
        lo, hi = self.positions.min(axis=0), self.positions.max(axis=0)
        centre = (lo.astype(np.float64) + hi) / 2
        radius = float(np.sqrt(((self.positions - centre) ** 2).sum(axis=1).max()))
        return centre, max(radius, 1e-6)

    def flat(self):
        """(positions, normals, indices, texcoords or None) with every triangle on its own three
        vertices, all carrying the face's normal: what flat shading by normals draws."""
        if self._flat is None:
            tri = self.positions[self.indices]                              # (M, 3, 3)
            n = face_normals(tri)
            uv = None if self.texcoords is None else \
                np.ascontiguousarray(self.texcoords[self.indices.reshape(-1)])
            self._flat = (np.ascontiguousarray(tri.reshape(-1, 3)),
                          np.ascontiguousarray(np.repeat(n, 3, axis=0)),
                          np.arange(3 * len(tri), dtype=np.uint32).reshape(-1, 3), uv)
        return self._flat


def face_normals(tri):
    """Unit normals of triangles (M, 3, 3), counter-clockwise front; a degenerate triangle gets
    (0, 0, 1) rather than a zero vector (which would light as NaN under GL_NORMALIZE)."""
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]).astype(np.float64)
    return _unit(n).astype(np.float32)


def vertex_normals(positions, indices):
    """Area-weighted average of the normals of the faces around each vertex (the unnormalised
    cross product is the face normal times twice its area)."""
    tri = positions[indices].astype(np.float64)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    flat_idx = indices.reshape(-1)
    per_corner = np.repeat(n, 3, axis=0)
    summed = np.stack([np.bincount(flat_idx, weights=per_corner[:, k], minlength=len(positions))
                       for k in range(3)], axis=1)
    return _unit(summed).astype(np.float32)


def _unit(v):
    length = np.sqrt((v * v).sum(axis=1))
    ok = length > 1e-30
    out = np.zeros_like(v)
    out[ok] = v[ok] / length[ok, None]
    out[~ok] = (0.0, 0.0, 1.0)
    return out


def _loaded_normals(geometry):
    # trimesh keeps normals that came from the file in its cache (its own exporters test the same
    # key); asking for .vertex_normals otherwise computes them, through SciPy when it is there.
    cache = getattr(geometry, "_cache", None)
    if cache is not None and "vertex_normals" in cache:
        n = np.asarray(geometry.vertex_normals, dtype=np.float64)
        if n.shape == geometry.vertices.shape and np.isfinite(n).all():
            return n
    return None


def _parts(loaded):
    """The triangle meshes of what trimesh loaded, each with its scene transform applied."""
    if isinstance(loaded, trimesh.Trimesh):
        return [(loaded, None)]
    if isinstance(loaded, trimesh.Scene):
        parts = []
        for node in loaded.graph.nodes_geometry:
            transform, name = loaded.graph[node]
            g = loaded.geometry.get(name)
            if isinstance(g, trimesh.Trimesh):
                parts.append((g, np.asarray(transform, dtype=np.float64)))
        return parts
    return []                                   # a point cloud or a path: no triangles


def load(path):
    """Read a mesh file (OBJ, STL, PLY, OFF, glTF, GLB) into a Mesh.  A scene's meshes are
    joined with their node transforms applied.  Raises MeshError with a one-line message."""
    path = os.fspath(path)
    name = os.path.basename(path)
    if not os.path.isfile(path):
        raise MeshError(f"no such mesh file: {path}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise MeshError(f"cannot read {name}: unsupported format {ext or '(no suffix)'!r}"
                        f" (softgl reads {', '.join(f[1:].upper() for f in FORMATS)})")
    try:
        loaded = trimesh.load(path, process=True)
    except Exception as e:                      # noqa: BLE001 - trimesh raises many kinds
        reason = " ".join(str(e).split()) or type(e).__name__
        raise MeshError(f"cannot read {name}: not a readable {ext[1:].upper()} file ({reason})") \
            from None
    positions, normals, texcoords, indices, offset = [], [], [], [], 0
    parts = _parts(loaded)
    for g, transform in parts:
        v = np.asarray(g.vertices, dtype=np.float64)
        f = np.asarray(g.faces, dtype=np.int64).reshape(-1, 3)
        if len(f) == 0:
            continue
        n = _loaded_normals(g)
        if transform is not None:
            v = v @ transform[:3, :3].T + transform[:3, 3]
            if n is not None:                   # normals go by the inverse transpose
                n = n @ np.linalg.inv(transform[:3, :3])
        uv = getattr(getattr(g, "visual", None), "uv", None)
        uv = np.asarray(uv, dtype=np.float32) if uv is not None and len(uv) == len(v) else None
        positions.append(v)
        normals.append(n)
        texcoords.append(uv)
        indices.append(f + offset)
        offset += len(v)
    if not indices:
        raise MeshError(f"{name} has no triangles" + (
            " (a point cloud or lines only)" if parts == [] and loaded is not None else ""))
    p = np.concatenate(positions)
    idx = np.concatenate(indices)
    if not np.isfinite(p).all():
        raise MeshError(f"{name} has vertex coordinates that are not finite numbers")
    if idx.max() >= len(p) or idx.min() < 0:
        raise MeshError(f"{name} has faces that index past its {len(p)} vertices")
    if len(p) >= 2 ** 32:
        raise MeshError(f"{name} has more vertices than 32-bit indices can address")
    idx = idx.astype(np.uint32)
    p32 = p.astype(np.float32)
    if all(n is not None for n in normals):
        n = _unit(np.concatenate(normals)).astype(np.float32)
    else:
        n = vertex_normals(p32, idx)
    uv = (np.concatenate(texcoords).astype(np.float32)
          if all(t is not None for t in texcoords) else None)
    return Mesh(np.ascontiguousarray(p32), np.ascontiguousarray(n), np.ascontiguousarray(idx),
                uv, name)


def draw(mesh, smooth=True, gl=_softgl_gl):
    """Draw ``mesh`` with client arrays and glDrawElements in the current context.  smooth:
    the vertex normals; otherwise each face's own normal on unshared vertices (flat).  The
    texture coordinates go with them when the mesh has some.  The client array state is left
    as it was."""
    if smooth:
        p, n, idx, uv = mesh.positions, mesh.normals, mesh.indices, mesh.texcoords
    else:
        p, n, idx, uv = mesh.flat()
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    try:
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, p)
        gl.glNormalPointer(gl.GL_FLOAT, 0, n)
        if uv is not None:
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    finally:
        gl.glPopClientAttrib()


# --- softgl view: the mesh lit and framed -----------------------------------------------------

SHADINGS = ("flat", "gouraud", "phong")
FOV_Y = 30.0                    # degrees
_VIEW_AZIMUTH, _VIEW_ELEVATION = math.radians(30.0), math.radians(22.0)


def _per_fragment(gl):
    gl.glShadeModel(gl.GL_PHONG_WIN)


def _fixed_function(gl):
    gl.glShadeModel(gl.GL_SMOOTH)


def camera(mesh, width, height):
    """(eye, centre, near, far) that frame the mesh's bounding sphere in a FOV_Y perspective of
    this aspect ratio, seen from a three-quarter view above."""
    centre, radius = mesh.bounding_sphere()
    half = math.radians(FOV_Y) / 2
    half_narrow = math.atan(math.tan(half) * min(1.0, width / height))
    distance = radius / math.sin(half_narrow) * 1.08       # a margin around the sphere
    direction = np.array([math.sin(_VIEW_AZIMUTH) * math.cos(_VIEW_ELEVATION),
                          math.sin(_VIEW_ELEVATION),
                          math.cos(_VIEW_AZIMUTH) * math.cos(_VIEW_ELEVATION)])
    eye = centre + distance * direction
    return eye, centre, distance * 0.05, distance + 5 * radius


def _ground(centre, radius, y, n=16):
    """A square grid of (2n)^2 quads as triangles, 3 radii each side of the centre, facing +y."""
    s = np.linspace(-3 * radius, 3 * radius, 2 * n + 1)
    gx, gz = np.meshgrid(s + centre[0], s + centre[2])
    p = np.stack([gx, np.full_like(gx, y), gz], axis=-1).reshape(-1, 3).astype(np.float32)
    k = 2 * n + 1
    i, j = np.meshgrid(np.arange(2 * n), np.arange(2 * n), indexing="ij")
    a = (i * k + j).reshape(-1)
    quads = np.stack([a, a + k, a + k + 1, a, a + k + 1, a + 1], axis=1)   # CCW seen from +y
    normals = np.tile(np.float32([0, 1, 0]), (len(p), 1))
    return Mesh(p, normals, quads.reshape(-1, 3).astype(np.uint32), name="ground")


def view_scene(gl, glu, mesh, width, height, shading="gouraud", angle=0.0, shadow=False,
               per_fragment=_per_fragment, fixed_function=_fixed_function):
    """Render ``mesh`` lit and framed into the current context: turned by ``angle`` degrees
    about the vertical axis through its centre; with ``shadow`` on a ground plane at its lowest
    point, with its planar shadow (the README's stencil recipe)."""
    if shading not in SHADINGS:
        raise ValueError(f"shading must be one of {SHADINGS}, got {shading!r}")
    centre, radius = mesh.bounding_sphere()
    eye, target, near, far = camera(mesh, width, height)
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.11, 0.12, 0.15, 1.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_CULL_FACE)               # open meshes show their insides
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(FOV_Y, width / height, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, *target, 0.0, 1.0, 0.0)

    # a key light above, to the right of and in front of the object, and a little fill
    light = (centre[0] + 1.6 * radius, centre[1] + 3.2 * radius, centre[2] + 2.2 * radius, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)      # back faces of open meshes
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.16, 0.16, 0.18, 1.0))
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.9, 0.86, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-0.6, 0.3, 0.7, 0.0))  # directional fill
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.22, 0.24, 0.3, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    for face in (gl.GL_FRONT, gl.GL_BACK):
        gl.glMaterialfv(face, gl.GL_SPECULAR, (0.45, 0.45, 0.45, 1.0))
        gl.glMaterialf(face, gl.GL_SHININESS, 40.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.70, 0.73, 0.80, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.80, 0.55, 0.45, 1.0))

    def turned(draw_it):
        gl.glPushMatrix()
        gl.glTranslatef(*centre)
        gl.glRotatef(angle, 0.0, 1.0, 0.0)
        gl.glTranslatef(*(-centre))
        draw_it()
        gl.glPopMatrix()

    gl.glShadeModel(gl.GL_FLAT if shading == "flat" else gl.GL_SMOOTH)
    if shading == "phong":
        per_fragment(gl)
    ground_y = float(mesh.positions[:, 1].min())
    if shadow:                                  # 1. the ground marks its pixels with 1
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.52, 0.53, 0.5, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.1, 0.1, 0.1, 1.0))
        draw(_ground(centre, radius, ground_y), True, gl)
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.45, 0.45, 0.45, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.70, 0.73, 0.80, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.80, 0.55, 0.45, 1.0))
    turned(lambda: draw(mesh, shading != "flat", gl))           # 2. the object, lit
    if shadow:                                  # 3. its shadow, darkening each pixel once
        if shading == "phong":
            fixed_function(gl)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_ZERO)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(-1.0, -1.0)
        gl.glColor4f(0.0, 0.0, 0.0, 0.5)
        gl.glPushMatrix()
        gl.glMultMatrixf(shadow_matrix(plane_from_point_normal((0, ground_y, 0), (0, 1, 0)), light))
        turned(lambda: draw(mesh, True, gl))
        gl.glPopMatrix()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glEnable(gl.GL_LIGHTING)
    if shading == "phong":
        fixed_function(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
