"""softgl.mesh: files through trimesh into arrays, drawn with glDrawElements; ``softgl view``.

tests/data holds one small mesh per format (written by trimesh 5: an icosphere of 80 triangles
as OBJ with normals and as GLB, a 1 x 0.6 x 0.4 box as binary STL, a 16 x 8 torus as binary
PLY, an 8 x 8 capsule as OFF, a tetrahedron as glTF with embedded buffers), quad_uv.obj (two
triangles written by hand, with texture coordinates and normals), and bad files: empty.obj
(vertices, no faces), truncated.ply (a header promising 300 vertices and 2 bytes), model.fbx.
"""
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import softgl
from softgl import gl, glu, mesh
from tests import reference

DATA = os.path.join(os.path.dirname(__file__), "data")
GOOD = {  # file: (vertices, triangles, bounding-sphere radius)
    "icosphere.obj": (42, 80, 1.0), "icosphere.glb": (42, 80, 1.0),
    "box.stl": (8, 12, float(np.linalg.norm([0.5, 0.3, 0.2]))),
    "torus.ply": (128, 256, 0.95), "capsule.off": (66, 128, 0.9),
    "tetrahedron.gltf": (4, 4, float(np.sqrt(0.75))),
}


def data(name):
    return os.path.join(DATA, name)


@pytest.mark.parametrize("name", sorted(GOOD))
def test_each_format_loads_into_arrays(name):
    m = mesh.load(data(name))
    nv, nt, radius = GOOD[name]
    assert m.positions.shape == (nv, 3) and m.positions.dtype == np.float32
    assert m.normals.shape == (nv, 3) and m.normals.dtype == np.float32
    assert m.indices.shape == (nt, 3) and m.indices.dtype == np.uint32
    assert m.indices.max() == nv - 1
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-5)
    assert m.bounding_sphere()[1] == pytest.approx(radius, rel=1e-5)
    # closed shapes wound counter-clockwise outwards (positive volume), and the vertex normals
    # agree with the faces they belong to
    tri = m.positions[m.indices].astype(np.float64)
    assert np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() > 0
    corner_sum = m.normals[m.indices].sum(axis=1)
    assert (np.einsum("ij,ij->i", corner_sum, mesh.face_normals(tri)) > 0).all()


def test_obj_with_texcoords_and_normals_gives_exact_arrays():
    m = mesh.load(data("quad_uv.obj"))
    order = np.lexsort(m.positions.T[::-1])          # trimesh may reorder; compare by position
    np.testing.assert_array_equal(m.positions[order], [[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0]])
    np.testing.assert_array_equal(m.texcoords[order], [[0, 0], [0, 1], [1, 0], [1, 1]])
    np.testing.assert_array_equal(m.normals, np.tile([0, 0, 1], (4, 1)))
    tris = {tuple(map(tuple, m.positions[t])) for t in m.indices}
    assert tris == {((0, 0, 0), (1, 0, 0), (1, 1, 0)), ((0, 0, 0), (1, 1, 0), (0, 1, 0))}


def test_vertex_normals_are_area_weighted_and_flat_is_per_face():
    # two triangles folded along the x axis: one in z = 0 (area 1/2), one in y = 0 (area 2)
    p = np.float32([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 2], [2, 0, 0]])
    idx = np.uint32([[0, 1, 2], [0, 3, 4]])
    n = mesh.vertex_normals(p, idx)
    shared = np.array([0.0, 4.0, 1.0]) / np.sqrt(17.0)
    np.testing.assert_allclose(n[0], shared, rtol=1e-6)
    np.testing.assert_allclose(n[1], [0, 0, 1])
    np.testing.assert_allclose(n[3], [0, 1, 0])
    uv = np.float32([[0, 0], [1, 0], [0, 1], [0.5, 0.5], [1, 1]])
    fp, fn, fi, fuv = mesh.Mesh(p, n, idx, uv).flat()
    np.testing.assert_array_equal(fp, p[[0, 1, 2, 0, 3, 4]])
    np.testing.assert_array_equal(fuv, uv[[0, 1, 2, 0, 3, 4]])
    np.testing.assert_array_equal(fn, [[0, 0, 1]] * 3 + [[0, 1, 0]] * 3)
    np.testing.assert_array_equal(fi, [[0, 1, 2], [3, 4, 5]])


def test_a_degenerate_face_gets_a_unit_normal_not_nan():
    p = np.float32([[0, 0, 0], [1, 0, 0], [2, 0, 0]])
    n = mesh.face_normals(p[None])
    np.testing.assert_array_equal(n, [[0, 0, 1]])


def test_draw_restores_the_client_arrays_and_draws_every_triangle():
    m = mesh.load(data("quad_uv.obj"))
    softgl.Context(4, 4)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1, 0.5, 0)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)        # the caller's state, left alone
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    for smooth in (True, False):
        mesh.draw(m, smooth=smooth)
        img = softgl.current_context().image()
        assert (img[..., :3] == (255, 128, 0)).all()  # the square covers the whole 4x4 window
        assert not gl.glIsEnabled(gl.GL_VERTEX_ARRAY) and not gl.glIsEnabled(gl.GL_NORMAL_ARRAY)
        assert not gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)     # (quad_uv has texcoords)
    assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("name, shading, shadow", [
    ("torus.ply", "gouraud", False), ("torus.ply", "flat", True), ("icosphere.obj", "phong", True),
    ("box.stl", "gouraud", True), ("capsule.off", "phong", False),
    ("tetrahedron.gltf", "flat", False), ("icosphere.glb", "gouraud", True),
])
def test_view_scene_matches_mesa(mesa, tmp_path, name, shading, shadow):
    m = mesh.load(data(name))

    def scene(GL, GLU, w, h):
        mesh.view_scene(GL, GLU, m, w, h, shading, angle=35.0, shadow=shadow,
                        per_fragment=reference.per_fragment,
                        fixed_function=reference.fixed_function)

    w, h = 200, 150
    ref = reference.render_mesa(scene, w, h)
    out = reference.render_softgl(scene, w, h)
    clear = np.all(out[..., :3] == np.round(np.multiply((0.11, 0.12, 0.15), 255)), axis=-1)
    assert 0.05 < clear.mean() < 0.95                   # the mesh (and ground) framed, not blank
    colours = len(np.unique(out[..., :3].reshape(-1, 3), axis=0))
    assert colours > (30 if shading != "flat" or shadow else 1)     # lit, not flat paint
    ok, frac, mean = reference.compare(ref, out)
    if not ok:
        reference.save_diff(str(tmp_path / name), ref, out)
    assert ok, f"{name} {shading}: {frac:.2%} pixels off, mean {mean:.3f}/255 (see {tmp_path})"


def test_view_frames_the_mesh_whatever_its_size_and_place():
    base = mesh.load(data("icosphere.obj"))
    images = []
    for scale, offset in ((1.0, 0.0), (250.0, -1000.0)):
        m = mesh.Mesh(base.positions * scale + offset, base.normals, base.indices)
        softgl.Context(120, 90)
        mesh.view_scene(gl, glu, m, 120, 90, "gouraud")
        images.append(softgl.current_context().image())
    np.testing.assert_array_equal(images[0] == images[0][0, 0], images[1] == images[1][0, 0])


# --- softgl view on the command line ----------------------------------------------------------

def view(*args, cwd=None):
    env = dict(os.environ, SOFTGL_QUIET="1")
    return subprocess.run([sys.executable, "-m", "softgl", "view", *args], capture_output=True,
                          text=True, timeout=300, cwd=cwd, env=env)


@pytest.mark.parametrize("name", sorted(GOOD))
def test_view_writes_a_png_of_each_format(tmp_path, name):
    out = tmp_path / "out.png"
    r = view(data(name), "--output", str(out), "--size", "160x120", "--shadow")
    assert r.returncode == 0, r.stderr
    assert f"wrote {out} (160x120, {GOOD[name][1]:,} triangles" in r.stdout
    with Image.open(out) as im:
        assert im.size == (160, 120)
        assert len(np.unique(np.asarray(im.convert("RGB")).reshape(-1, 3), axis=0)) > 30


def test_view_without_output_writes_mesh_png_in_the_current_folder(tmp_path):
    r = view(data("box.stl"), "--size", "64x48", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "wrote box.png" in r.stdout and (tmp_path / "box.png").exists()


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_turntable_writes_every_frame_with_a_progress_bar(tmp_path, suffix):
    import imageio.v2 as imageio
    out = tmp_path / f"turn{suffix}"
    r = view(data("torus.ply"), "--output", str(out), "--turntable", "6", "--size", "96x64",
             "--shading", "flat")
    assert r.returncode == 0, r.stderr
    assert "frame 6/6" in r.stderr
    frames = [np.asarray(f)[..., :3] for f in imageio.get_reader(str(out))]
    assert len(frames) == 6
    assert not np.array_equal(frames[0], frames[1])       # it turns
    assert sorted(os.listdir(tmp_path)) == [out.name]      # no temporary file left


@pytest.mark.parametrize("args, message", [
    (("missing.obj",), "no such mesh file: missing.obj"),
    ((data("empty.obj"),), "empty.obj has no triangles"),
    ((data("truncated.ply"),), "cannot read truncated.ply: not a readable PLY file"),
    ((data("model.fbx"),), "cannot read model.fbx: unsupported format '.fbx'"),
    ((data("box.stl"), "--turntable", "4"), "--turntable writes every frame"),
    ((data("box.stl"), "--output", "x.jpg"), "--output must end in .png, .gif or .mp4"),
    ((data("box.stl"), "--shading", "toon"), "invalid choice"),
])
def test_bad_input_gives_one_line_exit_2_and_no_file(tmp_path, args, message):
    r = view(*args, cwd=tmp_path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert message in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert os.listdir(tmp_path) == []


def test_zero_byte_file_is_one_line_too(tmp_path):
    (tmp_path / "nothing.stl").write_bytes(b"")
    r = view(str(tmp_path / "nothing.stl"), cwd=tmp_path)
    assert r.returncode == 2 and "nothing.stl" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert os.listdir(tmp_path) == ["nothing.stl"]


def test_a_million_triangle_mesh_renders_in_seconds(tmp_path):
    import trimesh
    big = trimesh.creation.torus(0.7, 0.25, major_sections=1000, minor_sections=500)
    assert len(big.faces) == 1_000_000
    big.export(str(tmp_path / "million.ply"))
    r = view(str(tmp_path / "million.ply"), "--output", str(tmp_path / "m.png"), "--shadow")
    assert r.returncode == 0, r.stderr
    assert "1,000,000 triangles" in r.stdout
    rendered = float(r.stdout.split("rendered in ")[1].split()[0])
    assert rendered < 10.0, r.stdout                  # about 0.4-0.9 s on a shared 2-core VM
