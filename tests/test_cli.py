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
