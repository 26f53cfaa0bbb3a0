"""`softgl demo` end to end in a subprocess."""
import os
import subprocess
import sys

import pytest
import numpy as np
from PIL import Image


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "softgl", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_demo_writes_a_png_of_the_requested_size(tmp_path):
    out = tmp_path / "demo.png"
    r = run("demo", "--size", "160x90", "--output", str(out))
    assert r.returncode == 0, r.stderr
    assert f"wrote {out}" in r.stdout
    with Image.open(out) as im:
        assert im.format == "PNG" and im.size == (160, 90)
        pixels = np.asarray(im.convert("RGB")).reshape(-1, 3)
        assert len(np.unique(pixels, axis=0)) > 20      # a scene, not a blank image


@pytest.mark.parametrize("options", [("--shading", "flat"), ("--shading", "gouraud", "--specular", "phong"),
                                     ("--compare",)])
def test_demo_options(tmp_path, options):
    out = tmp_path / "x.png"
    r = run("demo", "--size", "240x150", "--output", str(out), *options)
    assert r.returncode == 0, r.stderr
    with Image.open(out) as im:
        assert im.size == (240, 150)


def test_the_comparison_sheet_has_a_texture_row():
    """Its last row: the ground's texture nearest, linear, trilinear (mipmapped), then
    modulate, decal, replace; each tile of it a different image of the lecture scene."""
    import softgl
    from softgl import gl, glu
    from softgl.demo import comparison_rows, ground_levels, lecture_scene
    row = comparison_rows()[-1]
    assert [label for label, _ in row] == ["nearest filter", "linear filter",
                                           "trilinear (mipmaps)", "modulate env", "decal env",
                                           "replace env"]
    images = []
    for _, options in row:
        ctx = softgl.Context(160, 90)
        lecture_scene(gl, glu, 160, 90, **options)
        images.append(ctx.image()[..., :3].astype(int))
    ctx = softgl.Context(160, 90)
    lecture_scene(gl, glu, 160, 90, texture_filter="none")
    untextured = ctx.image()[..., :3].astype(int)
    for i in range(len(images)):
        assert (np.abs(images[i] - untextured).max(axis=-1) > 8).mean() > 0.2   # the ground
        for j in range(i):
            if row[i][1] != {"texture_env": "modulate"} or row[j][1] != {"texture_filter": "trilinear"}:
                assert (images[i] != images[j]).any(axis=-1).mean() > 0.01, (row[i][0], row[j][0])
    assert (images[2] == images[3]).all()      # trilinear and modulate are the default both
    levels = ground_levels()
    assert [lv.shape for lv in levels] == [(64 >> k, 64 >> k, 4) for k in range(7)]
    assert (levels[1][0, 0].astype(int) * 4 - levels[0][:2, :2].reshape(4, 4).sum(0)).max() <= 2


def test_console_script_is_installed(tmp_path):
    import shutil
    exe = shutil.which("softgl") or os.path.join(os.path.dirname(sys.executable), "softgl")
    r = subprocess.run([exe, "demo", "--size", "64x48", "--output", str(tmp_path / "c.png")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("args, message", [
    (("demo", "--shading", "toon"), "invalid choice"), (("demo", "--specular", "x"), "invalid choice"),
    (("demo", "--size", "0x10"), "size"), (("demo", "--size", "big"), "size"),
    (("demo", "--output", "/nonexistent-dir/x.png"), "cannot write"),
    (("demo", "--bogus"), "unrecognized"), (("fly",), "invalid choice"),
])
def test_bad_options_give_one_line_and_nonzero_exit(args, message):
    r = run(*args)
    assert r.returncode != 0
    assert message in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


# --- softgl run's defaults: never silent --------------------------------------------------------

PROGRAMS = os.path.join(os.path.dirname(__file__), "programs")


def run_program(*args, cwd):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([sys.executable, "-m", "softgl", "run", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=300, env=dict(env, SOFTGL_QUIET="1"))


def test_run_without_output_writes_program_png_here_and_says_so(tmp_path):
    r = run_program(os.path.join(PROGRAMS, "gears.py"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stderr.strip() == "wrote gears.png (300x300, 1 frame)"
    with Image.open(tmp_path / "gears.png") as im:
        assert im.size == (300, 300)
        assert len(np.unique(np.asarray(im.convert("RGB")).reshape(-1, 3), axis=0)) > 20


def test_softgl_options_after_the_program_are_the_programs_and_softgl_says_so_once(tmp_path):
    r = run_program(os.path.join(PROGRAMS, "gears.py"), "--output", "g.png", "--frames=3",
                    cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.strip().splitlines()
    assert lines[0] == ("softgl: --output --frames=3 after gears.py go to the program; softgl's"
                        " options come before it (softgl run --output ... gears.py)")
    assert sum("go to the program" in line for line in lines) == 1
    assert lines[-1] == "wrote gears.png (300x300, 1 frame)"     # the default, one frame
    assert sorted(os.listdir(tmp_path)) == ["gears.png"]


def test_run_of_a_program_without_a_window_says_nothing_was_written(tmp_path):
    prog = tmp_path / "quiet.py"
    prog.write_text("print('no window')\n")
    r = run_program(str(prog), cwd=tmp_path)
    assert r.returncode == 1
    assert "quiet.py created no window: nothing written" in r.stderr
    assert sorted(os.listdir(tmp_path)) == ["quiet.py"]


def test_a_failed_run_does_not_claim_an_earlier_file(tmp_path):
    (tmp_path / "raises.png").write_bytes(b"an earlier run's")
    r = run_program("--frames", "3", os.path.join(PROGRAMS, "raises.py"), cwd=tmp_path)
    assert r.returncode == 1
    assert "wrote" not in r.stderr and "KeyError" in r.stderr
    assert (tmp_path / "raises.png").read_bytes() == b"an earlier run's"
