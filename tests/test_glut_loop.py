"""The GLUT main loop as freeglut 3.4 runs it, and windows whose buffers come from the display
mode.  Each program of tests/programs runs three ways: ``softgl run``; on Mesa + freeglut
driven frame by frame by softgl.glut's loop (tests.glut_capture); and, where its frames do not
depend on real time, on freeglut's own glutMainLoop (tests.glut_capture --freeglut-loop)."""
import subprocess
import sys

import numpy as np
import pytest

from softgl import gl, glut
from softgl.glut import window as glut_window
from softgl.gl import (GL_ACCUM_RED_BITS, GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, glFlush,
                       glGetIntegerv)

from tests import reference
from tests.glut_programs import ROOT, _env, load, program

PY = sys.executable


def _softgl(name, out, frames, args=(), timeout=300):
    cmd = [PY, "-m", "softgl", "run", "--frames", str(frames), "--output", out, program(name)]
    return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=timeout,
                          env=_env(), cwd=ROOT)


def _mesa(name, out, display, frames, args=(), freeglut_loop=False, timeout=300):
    cmd = [PY, "-m", "tests.glut_capture", "--frames", str(frames), "--output", out]
    if freeglut_loop:
        cmd.append("--freeglut-loop")
    return subprocess.run(cmd + [program(name)] + list(args), capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT,
                          env=_env(DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1",
                                   PYOPENGL_PLATFORM="glx"))


def _same_picture(ref_path, out_path, tmp_path, what):
    a, b = load(out_path), load(ref_path)
    assert a.shape == b.shape, what
    assert (b.reshape(-1, 3).std(axis=0) > 0).any(), f"{what}: the reference frame is blank"
    ok, frac, mean = reference.compare(b, a)
    if not ok:
        reference.save_diff(str(tmp_path / what.replace(" ", "_")), b[::-1], a[::-1])
    assert ok, f"{what}: {frac:.3%} of pixels off by > 2/255, mean {mean:.3f}/255 ({tmp_path})"
    return frac, mean


def _three_ways(name, frames, xdisplay, tmp_path, args=(), freeglut_frames=None):
    """Run ``name`` on softgl, on the capture driver and on freeglut's loop; the three results
    (subprocess.CompletedProcess) and the PNGs, after checking that the runs succeeded."""
    paths = {k: str(tmp_path / f"{k}.png") for k in ("softgl", "driver", "freeglut")}
    ours = _softgl(name, paths["softgl"], frames, args)
    assert ours.returncode == 0, ours.stderr
    driver = _mesa(name, paths["driver"], xdisplay, frames, args)
    assert driver.returncode == 0, driver.stderr
    real = _mesa(name, paths["freeglut"], xdisplay, freeglut_frames or frames, args,
                 freeglut_loop=True)
    assert real.returncode == 0, real.stderr
    return (ours, driver, real), paths


def _centre(path):
    img = load(path)
    return img[img.shape[0] // 2, img.shape[1] // 2].tolist()


# --- bug 1: timers due before the first frame -------------------------------------------------

def test_timers_due_before_the_first_frame_fire_before_freeglut_first_displays(xdisplay,
                                                                               tmp_path):
    (ours, driver, real), paths = _three_ways("first_timer.py", 1, xdisplay, tmp_path)
    # the 0 ms timer turned the rectangle green before the first display (red on the old loop)
    for side in ("softgl", "driver", "freeglut"):
        assert _centre(paths[side])[1] > 150, side
    _same_picture(paths["freeglut"], paths["softgl"], tmp_path, "first frame vs freeglut")
    _same_picture(paths["driver"], paths["softgl"], tmp_path, "first frame vs driver")


def test_callbacks_run_in_freeglut_s_order(xdisplay, tmp_path):
    (ours, driver, real), paths = _three_ways("first_timer.py", 4, xdisplay, tmp_path)
    expected = ["reshape 120 90", "visibility 1", "timer 1", "timer 2", "display 1", "idle 1",
                "display 2", "idle 2", "display 3", "idle 3", "display 4"]
    assert real.stdout.splitlines() == expected          # freeglut 3.4's own main loop
    assert ours.stdout.splitlines() == expected
    assert driver.stdout.splitlines() == expected
    _same_picture(paths["freeglut"], paths["softgl"], tmp_path, "fourth frame vs freeglut")


# --- bug 2: a self-re-arming 0 ms timer -------------------------------------------------------

def test_self_rearming_zero_ms_timer_runs_once_a_pass_and_ends(xdisplay, tmp_path):
    # freeglut fires all eight ticks in its first pass (they are due within one millisecond);
    # on the virtual clock each re-armed tick waits for the next pass.  Both end yellow.
    (ours, driver, real), paths = _three_ways("rearm.py", 12, xdisplay, tmp_path,
                                              freeglut_frames=1)
    assert ours.stdout.splitlines() == [f"display after {k} ticks" for k in range(1, 9)]
    assert driver.stdout == ours.stdout
    for _ in range(2):       # (freeglut's pass takes more than a millisecond on a busy machine)
        if real.stdout.splitlines() == ["display after 8 ticks"]:
            break
        real = _mesa("rearm.py", paths["freeglut"], xdisplay, 1, (), freeglut_loop=True)
        assert real.returncode == 0, real.stderr
    assert real.stdout.splitlines() == ["display after 8 ticks"]
    assert "12 frames" in ours.stderr
    _same_picture(paths["freeglut"], paths["softgl"], tmp_path, "rearm vs freeglut")
    _same_picture(paths["driver"], paths["softgl"], tmp_path, "rearm vs driver")


def test_timer_rearming_itself_forever_does_not_hang_the_clock():
    _headless(frames=5)
    ticks = []

    def tick(value):
        ticks.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
        glut.glutPostRedisplay()
        glut.glutTimerFunc(0, tick, value + 1)
    shown = _window(lambda: glut.glutSwapBuffers())
    glut.glutTimerFunc(0, tick, 0)
    glut.glutMainLoop()
    assert ticks == [0, 33, 66, 100, 133]         # one tick a pass, on the frames' clock
    assert len(shown) == 5


def test_timers_armed_by_timers_wait_for_the_next_pass_in_due_order():
    _headless(frames=3)
    order = []

    def timer(value):
        order.append((value, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        if value == "a":
            glut.glutTimerFunc(0, timer, "c")      # due now, but armed during the check
    _window(lambda: None)
    glut.glutTimerFunc(5, timer, "b")
    glut.glutTimerFunc(0, timer, "a")
    glut.glutMainLoop()
    assert order == [("a", 0), ("c", 33), ("b", 33)]   # next pass: c (due at 0) before b (5)


# --- bug 3: a display callback that never returns ---------------------------------------------

@pytest.mark.parametrize("args", [(), ("single",)], ids=["swap", "single-glflush"])
def test_display_that_never_returns_ends_after_the_frames(args, xdisplay, tmp_path):
    (ours, driver, real), paths = _three_ways("endless.py", 4, xdisplay, tmp_path, args)
    assert "4 frames" in ours.stderr
    angles = [line.split()[-1] for line in ours.stdout.splitlines()]
    assert angles == ["0.0", "15.0", "30.0", "45.0", "60.0"]   # the fifth swap ended it
    assert real.stdout.splitlines()[-1].endswith("45.0")      # freeglut's fourth frame
    _same_picture(paths["freeglut"], paths["softgl"], tmp_path, "endless vs freeglut")
    _same_picture(paths["driver"], paths["softgl"], tmp_path, "endless vs driver")


def test_every_swap_is_a_frame_and_the_clock_moves_with_them():
    _headless(frames=3)
    seen = []

    def display():
        for _ in range(5):
            seen.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
            glut.glutSwapBuffers()
    frames = _window(display, mode=glut.GLUT_DOUBLE | glut.GLUT_RGB)
    glut.glutMainLoop()                             # returns: the fourth swap ended the loop
    assert seen == [0, 33, 66, 100] and len(frames) == 3


def test_glflush_is_a_frame_only_in_a_single_buffered_window():
    for mode, expected in ((glut.GLUT_SINGLE, 2), (glut.GLUT_DOUBLE, 1)):
        _headless(frames=4)

        def display():
            glFlush()
            glFlush()
        frames = _window(display, mode=mode | glut.GLUT_RGB)
        glut_window.state.frame_limit = None
        glut_window.state.run_pass(idle=False)
        assert len(frames) == expected, mode


# --- bug 4: buffers come from the display mode -----------------------------------------------

def _headless(frames):
    glut_window.state.reset()
    cfg = glut_window.config
    cfg.frames, cfg.keys, cfg.size, cfg.fps, cfg.driver, cfg.managed = frames, [], None, 30.0, \
        None, False
    cfg.on_frame = None


def _window(display, mode=glut.GLUT_DOUBLE | glut.GLUT_RGB, size=(8, 6)):
    frames = []
    glut_window.config.on_frame = lambda i, img: frames.append(img)
    glut.glutInitDisplayMode(mode)
    glut.glutInitWindowSize(*size)
    glut.glutCreateWindow(b"t")
    glut.glutDisplayFunc(display)
    return frames


@pytest.mark.parametrize("mode, bits", [
    (glut.GLUT_RGB, (0, 0, 0, 0)),
    (glut.GLUT_RGB | glut.GLUT_DEPTH, (24, 0, 0, 0)),
    (glut.GLUT_RGB | glut.GLUT_STENCIL, (24, 8, 0, 0)),      # Mesa pairs stencil with depth
    (glut.GLUT_RGBA | glut.GLUT_ALPHA, (0, 0, 8, 0)),
    (glut.GLUT_RGB | glut.GLUT_ACCUM, (0, 0, 0, 16)),
    (glut.GLUT_RGBA | glut.GLUT_DEPTH | glut.GLUT_STENCIL | glut.GLUT_ALPHA | glut.GLUT_ACCUM,
     (24, 8, 8, 16)),
])
def test_window_buffers_follow_the_display_mode(mode, bits):
    _headless(1)
    glut.glutInitDisplayMode(mode)
    glut.glutCreateWindow(b"modes")
    assert tuple(int(glGetIntegerv(p)) for p in (GL_DEPTH_BITS, GL_STENCIL_BITS, GL_ALPHA_BITS,
                                                 GL_ACCUM_RED_BITS)) == bits
    assert tuple(glut.glutGet(q) for q in (
        glut.GLUT_WINDOW_DEPTH_SIZE, glut.GLUT_WINDOW_STENCIL_SIZE, glut.GLUT_WINDOW_ALPHA_SIZE,
        glut.GLUT_WINDOW_ACCUM_ALPHA_SIZE)) == bits
    assert glut.glutGet(glut.GLUT_WINDOW_BUFFER_SIZE) == 24 + bits[2]
    glut.glutReshapeWindow(20, 10)                 # a resize keeps the buffers
    assert int(glGetIntegerv(GL_DEPTH_BITS)) == bits[0]


@pytest.mark.parametrize("text, mode", [
    ("rgba double depth>=16 stencil", glut.GLUT_DOUBLE | glut.GLUT_DEPTH | glut.GLUT_STENCIL),
    ("rgb alpha acc", glut.GLUT_ALPHA | glut.GLUT_ACCUM),
    ("single rgb", glut.GLUT_SINGLE),
])
def test_display_string_sets_the_mode_as_freeglut_reads_it(text, mode):
    _headless(1)
    glut.glutInitDisplayString(text)
    assert glut.glutGet(glut.GLUT_INIT_DISPLAY_MODE) == mode


BUFFER_MODES = ["", "depth", "stencil", "alpha", "accum", "depth stencil alpha accum"]


@pytest.mark.parametrize("words", BUFFER_MODES, ids=[w.replace(" ", "+") or "none"
                                                     for w in BUFFER_MODES])
def test_buffers_gl_and_glut_report_match_mesa_and_freeglut(words, xdisplay, tmp_path):
    args = words.split()
    ours = _softgl("buffers.py", str(tmp_path / "s.png"), 1, args)
    assert ours.returncode == 0, ours.stderr
    theirs = _mesa("buffers.py", str(tmp_path / "m.png"), xdisplay, 1, args)
    assert theirs.returncode == 0, theirs.stderr
    if words == "depth":
        # Mesa's GLX gives GLUT_DEPTH alone a 32-bit depth buffer; softgl's is 24-bit
        theirs_out = theirs.stdout.replace(": 32 ", ": 24 ")
        assert theirs_out != theirs.stdout
    else:
        theirs_out = theirs.stdout
    assert ours.stdout == theirs_out


@pytest.mark.parametrize("words", [pytest.param(w, id=w.replace(" ", "+") or "none")
                                   for w in BUFFER_MODES])
def test_missing_buffers_pass_their_tests_as_in_mesa(words, xdisplay, tmp_path):
    # without a depth buffer the depth test passes and writes nothing, without a stencil
    # buffer the stencil test passes, without an alpha buffer destination alpha is 1
    args = words.split()
    ours, theirs = str(tmp_path / "softgl.png"), str(tmp_path / "mesa.png")
    r = _softgl("buffers.py", ours, 1, args)
    assert r.returncode == 0, r.stderr
    m = _mesa("buffers.py", theirs, xdisplay, 1, args)
    assert m.returncode == 0, m.stderr
    _same_picture(theirs, ours, tmp_path, f"buffers {words or 'none'}")


# --- the accumulation buffer in a GLUT window ---------------------------------------------

@pytest.mark.parametrize("args", [(), ("alpha",)], ids=["rgb", "rgba"])
def test_accum_motion_blur_matches_mesa_and_freeglut(args, xdisplay, tmp_path):
    ours, theirs = str(tmp_path / "softgl.png"), str(tmp_path / "mesa.png")
    r = _softgl("accum_blur.py", ours, 8, args)
    assert r.returncode == 0, r.stderr
    m = _mesa("accum_blur.py", theirs, xdisplay, 8, args)
    assert m.returncode == 0, m.stderr
    img = load(theirs)
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 8     # a trail of fading bars
    _same_picture(theirs, ours, tmp_path, f"accum blur {args}")


def test_on_present_sees_each_swapped_picture_before_the_frame_hook():
    # softgl run --window shows a frame from the colour buffer at the swap (config.on_present):
    # the picture swapped, even when the display callback draws on after the swap
    _headless(frames=2)
    seen = []
    glut_window.config.on_present = lambda w: seen.append(
        ("present", w.context.framebuffer.color[0, 0, :3].tolist()))
    shades = iter([0.2, 0.6])

    def display():
        gl.glClearColor(next(shades), 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
        gl.glClearColor(1.0, 1.0, 1.0, 1.0)      # after the swap: not in the frame
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutPostRedisplay()
    frames = _window(display)
    glut_window.config.on_frame = lambda i, img: (seen.append(("frame", img[0, 0, :3].tolist())),
                                                  frames.append(img))
    try:
        glut.glutMainLoop()
    finally:
        glut_window.config.on_present = None
    assert seen == [("present", [51, 0, 0]), ("frame", [51, 0, 0]),
                    ("present", [153, 0, 0]), ("frame", [153, 0, 0])]
