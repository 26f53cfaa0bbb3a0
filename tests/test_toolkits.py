"""pygame, glfw and Tk programs run unchanged through ``softgl run``.

The pygame and glfw programs of tests/programs are run on softgl and, in another process, on the
real toolkit with Mesa's GLX (llvmpipe) under Xvfb, driven by the same session logic
(tests.toolkit_capture), and compared frame by frame by the scene tests' criterion.  The event
paths are tested on their own: --keys, QUIT / window_should_close after the frames, programs that
ignore them, errors, outputs, and the keyboard and mouse under --window (xdotool under Xvfb).
"""
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

from tests import reference
from tests.glut_programs import ROOT, _env, load, program

MESA_CASES = [
    ("pygame_cube.py", 4, "LEFT,UP"),               # the tutorial cube, arrow keys move it
    ("pygame_lit.py", 8, "LEFT,+,l,s,UP,-"),        # lit, animated by get_ticks, keyboard
    ("pygame_stencil.py", 5, ""),                   # gl_set_attribute stencil, event.poll
    ("glfw_triangle.py", 4, ""),                    # the glfw README loop, get_time
    ("glfw_lit.py", 7, "LEFT,l,f,+,UP,ESC"),        # lit, key callback + get_key, ESC closes
    ("glfw_arrays.py", 5, "w,p,w"),                 # C-style names, vertex arrays, stencil
]


def capture(side, prog, frames, keys, out, display=None, timeout=300):
    cmd = [sys.executable, "-m", "tests.toolkit_capture", "--side", side, "--frames",
           str(frames), "--keys", keys, "--output", out, prog]
    extra = {"SDL_AUDIODRIVER": "dummy"}
    if display is not None:
        extra.update(DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
    env = _env(**extra)
    if display is None:
        env.pop("DISPLAY", None)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    return np.load(out)["frames"], r


@pytest.mark.parametrize("name,frames,keys", MESA_CASES,
                         ids=[f"{n[:-3]}-{k or 'nokeys'}-{f}" for n, f, k in MESA_CASES])
def test_program_matches_the_real_toolkit_on_mesa_frame_by_frame(name, frames, keys, xdisplay,
                                                                  tmp_path):
    ours, r_ours = capture("softgl", program(name), frames, keys, str(tmp_path / "softgl.npz"))
    theirs, r_theirs = capture("mesa", program(name), frames, keys, str(tmp_path / "mesa.npz"),
                               xdisplay)
    assert len(ours) == len(theirs) >= 1, (len(ours), len(theirs))
    assert ours.shape == theirs.shape
    report = []
    for i, (a, b) in enumerate(zip(ours, theirs)):
        assert (b.reshape(-1, 3).std(axis=0) > 0).any(), f"Mesa's frame {i} is blank"
        ok, frac, mean = reference.compare(b, a)
        report.append(f"frame {i}: {frac:.3%} off, mean {mean:.3f}/255")
        if not ok:
            reference.save_diff(str(tmp_path / f"diff{i}"), b, a)
        assert ok, f"{name} keys={keys!r} " + "; ".join(report) + f" (images in {tmp_path})"
    assert not np.array_equal(ours[0], ours[-1]), "the program's frames do not change"
    print(f"{name}: " + "; ".join(report))
    # what the programs print (gl_get_attribute's buffer sizes, frame counts) agrees too
    strip = [line for line in r_ours.stdout.splitlines() if not line.startswith(("pygame ",
                                                                                 "Hello "))]
    assert strip == [line for line in r_theirs.stdout.splitlines()
                     if not line.startswith(("pygame ", "Hello "))]


# --- softgl run, headless ------------------------------------------------------------------------
def softgl(*args, timeout=300):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["SDL_AUDIODRIVER"] = "dummy"
    r = subprocess.run([sys.executable, "-m", "softgl", "run", *args], capture_output=True,
                       text=True, timeout=timeout, cwd=ROOT, env=env)
    r.lines = [line for line in r.stdout.splitlines()
               if not line.startswith(("pygame ", "Hello from the pygame"))]
    return r


def test_pygame_keys_arrive_as_keydown_keyup_then_quit(tmp_path):
    out = str(tmp_path / "ev.png")
    r = softgl("--frames", "5", "--keys", "a,A,LEFT", "--output", out,
               program("pygame_events.py"))
    assert r.returncode == 0, r.stderr
    assert r.lines == ["keydown 97 'a' False", "keyup 97", "keydown 97 'A' True", "keyup 97",
                       "keydown 1073741904 '' False", "keyup 1073741904", "quit"]
    assert "5 frames" in r.stderr
    img = load(out)
    assert img.shape == (150, 200, 3)
    assert tuple(img[75, 100]) == (255, 255, 0) and tuple(img[5, 5]) == (0, 0, 0)


def test_pygame_program_that_ignores_quit_ends_after_its_frames(tmp_path):
    prog = tmp_path / "forever.py"
    prog.write_text(
        "import pygame\nfrom OpenGL.GL import *\npygame.init()\n"
        "pygame.display.set_mode((64, 48), pygame.OPENGL | pygame.DOUBLEBUF)\nn = 0\n"
        "while True:\n    pygame.event.get()\n    n += 1\n"
        "    glClearColor(n / 10.0, 0, 0, 1)\n    glClear(GL_COLOR_BUFFER_BIT)\n"
        "    pygame.display.flip()\n    print('flip', n, pygame.time.get_ticks(), flush=True)\n")
    out = str(tmp_path / "f.png")
    r = softgl("--frames", "3", "--fps", "20", "--output", out, str(prog))
    assert r.returncode == 0, r.stderr
    assert r.lines == ["flip 1 50", "flip 2 100", "flip 3 150"]   # the virtual clock, 20 fps
    assert "3 frames" in r.stderr
    assert tuple(load(out)[0, 0]) == (76, 0, 0)                     # frame 3: 0.3 red


def test_pygame_without_opengl_is_left_to_pygame(tmp_path):
    prog = tmp_path / "plain.py"
    prog.write_text(
        "import pygame\npygame.init()\nscreen = pygame.display.set_mode((40, 30))\n"
        "screen.fill((10, 20, 30))\npygame.display.flip()\n"
        "print('pixel', tuple(screen.get_at((5, 5)))[:3], pygame.display.get_driver())\n")
    r = softgl(str(prog))
    assert r.lines == ["pixel (10, 20, 30) dummy"]          # real pygame, on SDL's dummy driver
    assert "created no window" in r.stderr                 # no GL display: no frame from softgl


def test_pygame_gif_with_progress_and_size_override(tmp_path):
    import imageio.v2 as imageio
    out = str(tmp_path / "cube.gif")
    r = softgl("--frames", "4", "--size", "160x120", "--output", out, program("pygame_cube.py"))
    assert r.returncode == 0, r.stderr
    frames = imageio.mimread(out)
    assert len(frames) == 4 and frames[0].shape[:2] == (120, 160)
    assert not np.array_equal(frames[0], frames[3])
    assert "frame 4/4" in r.stderr


def test_pygame_program_error_has_its_own_traceback_and_no_output(tmp_path):
    prog = tmp_path / "broken.py"
    prog.write_text(
        "import pygame\nfrom OpenGL.GL import *\npygame.init()\n"
        "pygame.display.set_mode((32, 32), pygame.OPENGL)\n"
        "def draw(n):\n    if n == 2:\n        raise ValueError('bad frame')\n"
        "    glClear(GL_COLOR_BUFFER_BIT)\n"
        "for n in range(5):\n    pygame.event.get()\n    draw(n)\n    pygame.display.flip()\n")
    out = str(tmp_path / "never.gif")
    r = softgl("--frames", "5", "--output", out, str(prog))
    assert r.returncode == 1
    assert "ValueError: bad frame" in r.stderr and 'broken.py", line 7, in draw' in r.stderr
    assert "softgl" + os.sep not in r.stderr
    assert not os.listdir(tmp_path) == [] and not os.path.exists(out)
    assert not any(p.endswith(".part.gif") for p in os.listdir(tmp_path))


def test_glfw_keys_reach_the_callbacks_and_the_window_closes_after_the_frames(tmp_path):
    out = str(tmp_path / "ev.png")
    r = softgl("--frames", "5", "--keys", "a,A,LEFT", "--output", out, program("glfw_events.py"))
    assert r.returncode == 0, r.stderr
    assert r.lines == ["key 65 1 0", "char a", "key 65 0 0", "key 65 1 1", "char A",
                       "key 65 0 1", "key 263 1 0", "key 263 0 0", "closed"]
    assert "5 frames" in r.stderr
    assert tuple(load(out)[75, 100]) == (0, 255, 255)


def test_glfw_program_that_ignores_should_close_ends_after_its_frames(tmp_path):
    prog = tmp_path / "forever.py"
    prog.write_text(
        "import glfw\nfrom OpenGL.GL import *\nglfw.init()\n"
        "glfw.window_hint(glfw.DEPTH_BITS, 16)\n"
        "w = glfw.create_window(64, 48, 'forever', None, None)\nglfw.make_context_current(w)\n"
        "print('depth', glGetIntegerv(GL_DEPTH_BITS) > 0, glfw.get_framebuffer_size(w))\n"
        "while True:\n    glClear(GL_COLOR_BUFFER_BIT)\n    glfw.swap_buffers(w)\n"
        "    glfw.poll_events()\n"
        "    print('t', round(glfw.get_time(), 3), glfw.window_should_close(w), flush=True)\n")
    r = softgl("--frames", "2", "--fps", "10", "--output", str(tmp_path / "g.png"), str(prog))
    assert r.returncode == 0, r.stderr
    assert r.lines == ["depth True (64, 48)", "t 0.1 0", "t 0.2 1"]


def test_tk_keys_reach_the_bindings_and_mainloop_returns_after_the_frames(tmp_path):
    out = str(tmp_path / "tk.png")
    r = softgl("--frames", "4", "--keys", "a,A,LEFT", "--output", out, program("tk_events.py"))
    assert r.returncode == 0, r.stderr
    assert r.lines == ["key a 'a'", "key A 'A'", "key Left ''", "after mainloop"]
    img = load(out)
    assert img.shape == (150, 200, 3) and tuple(img[75, 100]) == (255, 0, 255)


def test_tk_togl_widget_keeps_its_camera_and_background(tmp_path):
    out = str(tmp_path / "togl.png")
    r = softgl("--frames", "2", "--keys", "r", "--output", out, program("tk_togl.py"))
    assert r.returncode == 0, r.stderr
    img = load(out)
    assert img.shape == (240, 300, 3)
    assert tuple(img[2, 2]) == (153, 26, 26)              # set_background(0.6, 0.1, 0.1)
    centre = img[120, 150].astype(int)                    # the lit sphere, basic_lighting
    assert centre[2] > centre[0] + 40


def test_tk_pyopengltk_animates_on_the_virtual_clock_and_escape_ends_the_loop(tmp_path):
    frames, r = capture("softgl", program("tk_pyopengltk.py"), 5, "l,LEFT,ESC",
                        str(tmp_path / "a.npz"))
    assert len(frames) == 3                                # ESC destroyed the window
    again, _ = capture("softgl", program("tk_pyopengltk.py"), 3, "l,LEFT",
                       str(tmp_path / "b.npz"))
    assert np.array_equal(frames, again)                   # reproducible, frame for frame
    assert not np.array_equal(frames[0], frames[1])        # the light went off
    def flat_pixels(frame):                 # pixels of the most common colour but the background
        colours, counts = np.unique(frame.reshape(-1, 3), axis=0, return_counts=True)
        return np.sort(counts)[-2]
    assert flat_pixels(frames[1]) > 10 * flat_pixels(frames[0])   # unlit: flat colours


def test_tk_glframe_after_timers_run_on_the_virtual_clock(tmp_path):
    frames, _ = capture("softgl", program("tk_glframe.py"), 8, "", str(tmp_path / "g.npz"))
    assert len(frames) == 8
    # the colour changes every 100 ms (an after timer, at 100, 200 ms), the square turns every
    # 30 ms (startAnimation); at t = 100 ms (frame 3) the animation's timer is due first
    hues = [int(np.argmax(f[100, 90:150].astype(int).sum(axis=0))) for f in frames]
    assert hues == [0, 0, 0, 0, 1, 1, 1, 2], hues
    assert all(not np.array_equal(a, b) for a, b in zip(frames, frames[1:]))   # it turns


def test_tk_callback_error_is_the_programs_traceback(tmp_path):
    prog = tmp_path / "tkbroken.py"
    prog.write_text(
        "import tkinter\nfrom OpenGL.Tk import GLFrame\n"
        "class Broken(GLFrame):\n    def redraw(self):\n        raise KeyError('no such key')\n"
        "root = tkinter.Tk()\nBroken(root, width=40, height=30).pack()\nroot.mainloop()\n")
    out = str(tmp_path / "never.png")
    r = softgl("--frames", "2", "--output", out, str(prog))
    assert r.returncode == 1
    assert "KeyError: 'no such key'" in r.stderr and 'tkbroken.py", line 5, in redraw' in r.stderr
    assert not os.path.exists(out)


# --- --window, under Xvfb ------------------------------------------------------------------------
@pytest.fixture
def xdotool():
    if shutil.which("xdotool") is None:
        if os.environ.get("CI"):
            pytest.fail("the --window tests need xdotool in CI (Debian package xdotool)")
        pytest.skip("xdotool is not installed")


def _x(display, *args, check=True):
    return subprocess.run(["xdotool", *args], env=_env(DISPLAY=display), capture_output=True,
                          text=True, timeout=60, check=check)


def _window_of(display, proc, title, timeout=120):
    """The X window of ``proc``, once mapped: by its title (Tk's), or by _NET_WM_PID (SDL's,
    whose title xdotool does not see)."""
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            pytest.fail(f"softgl run --window exited early: {proc.communicate()[1]}")
        how = ["--name", title] if title else ["--pid", str(proc.pid)]
        r = _x(display, "search", "--onlyvisible", *how, check=False)
        if r.returncode == 0 and r.stdout.split():
            wid = r.stdout.split()[-1]
            _x(display, "windowfocus", "--sync", wid)
            return wid
        time.sleep(0.3)
    proc.kill()
    pytest.fail("the window never appeared")


@pytest.mark.parametrize("name,title,expect", [
    ("pygame_events.py", None, ["keydown 97 'a' False", "mousedown 1 50 40", "drag",
                                "mouseup 1 80 60"]),
    ("glfw_events.py", "glfw events", ["key 65 1 0", "char a", "button 0 1 50 40", "drag",
                                       "button 0 0 80 60", "closed"]),
    ("tk_events.py", "tk events", ["key a 'a'", "press 1 50 40", "drag", "after mainloop"]),
])
def test_window_keys_and_mouse_reach_the_program(name, title, expect, xdisplay, xdotool,
                                                 tmp_path):
    out = str(tmp_path / "last.png")
    proc = subprocess.Popen([sys.executable, "-m", "softgl", "run", "--window", "--output", out,
                             program(name)], env=_env(DISPLAY=xdisplay, SDL_AUDIODRIVER="dummy"),
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wid = _window_of(xdisplay, proc, title)
        time.sleep(0.5)
        _x(xdisplay, "key", "a")
        _x(xdisplay, "mousemove", "--window", wid, "50", "40")
        _x(xdisplay, "mousedown", "1")
        _x(xdisplay, "mousemove", "--window", wid, "65", "50")
        _x(xdisplay, "mousemove", "--window", wid, "80", "60")
        _x(xdisplay, "mouseup", "1")
        time.sleep(1.0)
        _x(xdisplay, "windowfocus", "--sync", wid)
        _x(xdisplay, "key", "q")
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, stderr
    lines = [line for line in stdout.splitlines() if line.split()[0] in
             ("keydown", "key", "char", "mousedown", "mouseup", "button", "press", "drag",
              "closed", "after")]
    got = ["drag" if line.startswith("drag ") else line for line in lines]
    assert [line for line in got if line in expect] == expect, lines
    img = load(out)
    assert img.shape == (150, 200, 3)
    assert img[40, 50].max() == 255 and img[5, 190].max() == 0   # the square moved to (50, 40)


# --- the served PyOpenGL modules bind PyOpenGL's names (issue 16, item 7) -------------------------
_STAR_NAMES = (
    "import json, sys\nout = {}\n"
    "for m in ('OpenGL.GL', 'OpenGL.GLU', 'OpenGL.GLUT'):\n"
    "    ns = {}\n    exec('from %s import *' % m, ns)\n"
    "    out[m] = sorted(n for n in ns if n != '__builtins__')\n"
    "print('NAMES', json.dumps(out))\n")


def _names(stdout):
    import json
    line = next(line for line in stdout.splitlines() if line.startswith("NAMES "))
    return json.loads(line[len("NAMES "):])


def test_star_imports_bind_every_name_pyopengl_binds(tmp_path, mesa):
    prog = tmp_path / "names.py"
    prog.write_text(_STAR_NAMES)
    real = subprocess.run([sys.executable, str(prog)], capture_output=True, text=True, cwd=ROOT,
                          env=_env(PYOPENGL_PLATFORM="osmesa"), timeout=300)
    assert real.returncode == 0, real.stderr
    r = softgl(str(prog))
    assert "Traceback" not in r.stderr, r.stderr
    theirs, ours = _names(real.stdout), _names(r.stdout)
    for module in theirs:
        missing = sorted(set(theirs[module]) - set(ours[module]))
        assert not missing, f"{module} lacks {len(missing)} of PyOpenGL's names: {missing[:20]}"


def test_star_imported_helpers_behave_as_pyopengl_s(tmp_path):
    prog = tmp_path / "helpers.py"
    prog.write_text(
        "from sys import argv\nfrom OpenGL.GL import *\nfrom OpenGL.GLU import *\n"
        "from OpenGL.GLUT import *\n"
        "print('sys', sys.argv is argv, os.sep == '/', ctypes.sizeof(GLint))\n"
        "print('null', bool(glCreateShader), GL_VERTEX_SHADER, GL_FRAGMENT_SHADER)\n"
        "try:\n    glCreateShader(GL_VERTEX_SHADER)\n"
        "except error.NullFunctionError as e:\n    print('raised', type(e).__name__)\n"
        "print('glu', GLU_TESS_WINDING_ODD, bool(gluNewTess) in (True, False))\n")
    r = softgl(str(prog))
    assert "Traceback" not in r.stderr, r.stderr
    assert r.lines == ["sys True True 4", "null False 35633 35632", "raised NullFunctionError",
                       "glu 100130 True"]
