"""``softgl run --window`` under Xvfb, driven by synthetic X events (xdotool): keys, special
keys, mouse buttons, motion and resizing reach the program's callbacks; the window closes when
the program exits."""
import os
import shutil
import subprocess
import sys
import time

import pytest

from tests.glut_programs import ROOT, _env, load, program


@pytest.fixture
def xdotool():
    exe = shutil.which("xdotool")
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("the --window tests need xdotool in CI (Debian package xdotool)")
        pytest.skip("xdotool is not installed")
    return exe


def _x(display, *args, check=True, timeout=60):
    return subprocess.run(["xdotool", *args], env=_env(DISPLAY=display), capture_output=True,
                          text=True, timeout=timeout, check=check)


def _start(display, prog, out):
    return subprocess.Popen([sys.executable, "-m", "softgl", "run", "--window", "--output", out,
                             prog], env=_env(DISPLAY=display), cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _window(display, name, proc, timeout=120):
    """The X window id of the program's window, once it is mapped (the first run may compile)."""
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            pytest.fail(f"softgl run --window exited early: {proc.communicate()[1]}")
        r = _x(display, "search", "--onlyvisible", "--name", name, check=False)
        if r.returncode == 0 and r.stdout.split():
            wid = r.stdout.split()[0]
            _x(display, "windowfocus", "--sync", wid)
            return wid
        time.sleep(0.3)
    proc.kill()
    pytest.fail("the window never appeared")


def test_keys_mouse_and_resize_reach_the_callbacks(xdisplay, xdotool, tmp_path):
    out = str(tmp_path / "last.png")
    proc = _start(xdisplay, program("events.py"), out)
    wid = _window(xdisplay, "events", proc)
    _x(xdisplay, "key", "a", "Left", "F1")
    _x(xdisplay, "mousemove", "--window", wid, "50", "40")
    _x(xdisplay, "mousedown", "1")
    _x(xdisplay, "mousemove", "--window", wid, "80", "60")
    _x(xdisplay, "mouseup", "1")
    _x(xdisplay, "windowsize", wid, "260", "180")
    time.sleep(1.0)
    _x(xdisplay, "key", "q")
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 0, stderr
    lines = stdout.splitlines()
    assert lines[0] == "reshape 200 150"
    assert "key a" in lines and "special 100" in lines and "special 1" in lines
    assert "mouse 0 0 50 40" in lines and "mouse 0 1 80 60" in lines
    assert any(line.startswith("motion ") for line in lines)
    assert "reshape 260 180" in lines
    assert lines[-1] == "key q"
    assert load(out).shape == (180, 260, 3)              # the last frame, at the new size


def test_gears_turn_live_and_escape_quits(xdisplay, xdotool, tmp_path):
    out = str(tmp_path / "gears.png")
    proc = _start(xdisplay, program("gears.py"), out)
    _window(xdisplay, "Gears", proc)
    time.sleep(1.0)
    _x(xdisplay, "key", "Escape")
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 0, stderr
    frames = int(stderr.split("(300x300, ")[1].split()[0])
    assert frames > 5                                     # the idle callback kept redrawing


def test_a_colour_buffer_is_shown_top_row_first_and_without_its_alpha(xdisplay):
    # the window shows a frame from the colour buffer itself (bottom row first, RGBA): the photo
    # holds its rows the other way up and its RGB, alpha ignored; a new size makes a new photo
    import numpy as np
    tk = pytest.importorskip("tkinter")
    from softgl.viewer import _present
    root = tk.Tk(screenName=xdisplay)
    try:
        view = tk.Label(root)
        view.pack()
        holder, photos = {}, []
        color = np.zeros((3, 2, 4), np.uint8)            # 2x3, bottom row first
        color[..., 3] = 7                                # alpha, not shown
        color[0, :, 0] = 200                             # the bottom row: red
        color[2, 1] = (10, 20, 30, 0)                    # the top row's right pixel
        for _ in range(2):                               # a new photo, then a paste into it
            _present(view, holder, color, bottom_up=True)
            photo = holder["photo"]
            rgb = lambda x, y: tuple(int(v) for v in root.tk.splitlist(         # noqa: E731
                root.tk.call(str(photo), "get", x, y)))
            assert (photo.width(), photo.height()) == (2, 3)
            assert rgb(1, 0) == (10, 20, 30) and rgb(0, 0) == (0, 0, 0)
            assert rgb(0, 2) == (200, 0, 0) and rgb(1, 2) == (200, 0, 0)
            photos.append(photo)
        assert photos[0] is photos[1]
        _present(view, holder, np.ascontiguousarray(color[:2]), bottom_up=True)
        assert holder["photo"] is not photos[0] and holder["photo"].height() == 2
        assert [int(v) for v in root.tk.splitlist(root.tk.call(str(holder["photo"]), "get", 0,
                                                                1))] == [200, 0, 0]
    finally:
        root.destroy()
