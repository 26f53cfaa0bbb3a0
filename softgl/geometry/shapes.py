"""Meshes as NumPy arrays (positions, normals, triangle indices) for the demo and benchmarks.
Every mesh winds its triangles counter-clockwise seen from the side its normals point to."""
import numpy as np


def _outward(pos, nrm, tris):
    """Flip the triangles whose winding disagrees with their vertex normals."""
    a, b, c = pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]]
    facing = np.einsum("ij,ij->i", np.cross(b - a, c - a), nrm[tris].sum(axis=1))
    tris = tris.copy()
    flip = facing < 0
    tris[flip, 1], tris[flip, 2] = tris[flip, 2], tris[flip, 1].copy()
    return tris


def sphere(radius=1.0, slices=32, stacks=16):
    """UV sphere: (V, 3) positions, (V, 3) unit normals, (T, 3) uint32 counter-clockwise."""
    theta = np.linspace(0, np.pi, stacks + 1)[:, None]
    phi = np.linspace(0, 2 * np.pi, slices + 1)[None, :]
    n = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta) * np.ones_like(phi),
                  -np.sin(theta) * np.sin(phi)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    a = (i * (slices + 1) + j).reshape(-1)
    b, c, d = a + slices + 1, a + slices + 2, a + 1
    tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return n * radius, n.copy(), tris.astype(np.uint32)


def torus(major=1.0, minor=0.35, rings=32, sides=16):
    u = np.linspace(0, 2 * np.pi, rings + 1)[:, None]
    v = np.linspace(0, 2 * np.pi, sides + 1)[None, :]
    n = np.stack([np.cos(v) * np.cos(u), np.sin(v) * np.ones_like(u), -np.cos(v) * np.sin(u)], -1)
    centre = np.stack([np.cos(u) * major, np.zeros_like(u), -np.sin(u) * major], -1)
    p = centre + minor * n
    i, j = np.meshgrid(np.arange(rings), np.arange(sides), indexing="ij")
    a = (i * (sides + 1) + j).reshape(-1)
    b, c, d = a + sides + 1, a + sides + 2, a + 1
    tris = np.concatenate([np.stack([a, d, c], 1), np.stack([a, c, b], 1)])
    p, n = p.reshape(-1, 3), n.reshape(-1, 3)
    return p, n, _outward(p, n, tris).astype(np.uint32)


def box(sx=1.0, sy=1.0, sz=1.0):
    """An axis-aligned box centred on the origin, flat normals per face."""
    pos, nrm, tris = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, v = [k for k in range(3) if k != axis]
            if sign < 0:
                u, v = v, u
            corners = []
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis], p[u], p[v] = sign, du, dv
                corners.append(p)
            base = len(pos)
            pos += corners
            nrm += [n] * 4
            tris += [[base, base + 1, base + 2], [base, base + 2, base + 3]]
    pos, nrm = np.array(pos) * [sx / 2, sy / 2, sz / 2], np.array(nrm)
    return pos, nrm, _outward(pos, nrm, np.array(tris)).astype(np.uint32)


def grid(size=8.0, n=16, y=0.0):
    """A square floor of n x n quads (as triangles) facing +y."""
    t = np.linspace(-size / 2, size / 2, n + 1)
    x, z = np.meshgrid(t, t, indexing="xy")
    pos = np.stack([x, np.full_like(x, y), z], -1).reshape(-1, 3)
    nrm = np.tile([0.0, 1.0, 0.0], (len(pos), 1))
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).reshape(-1)
    b, c, d = a + n + 1, a + n + 2, a + 1
    tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return pos, nrm, tris.astype(np.uint32)
