"""``softgl run`` end to end, in a subprocess as a user runs it: outputs, keys, exits, errors."""
import os
import subprocess
import sys

import numpy as np
import pytest

from softgl.gl import GL_CURRENT_RASTER_POSITION, glGetFloatv, glWindowPos2i

from tests.glut_programs import ROOT, load, program, run_softgl


def softgl(*args, timeout=300):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([sys.executable, "-m", "softgl", *args], capture_output=True,
                          text=True, timeout=timeout, cwd=ROOT, env=env)


def test_png_is_the_last_frame_and_keys_reach_the_callbacks(tmp_path):
    still, turned = str(tmp_path / "still.png"), str(tmp_path / "turned.png")
    assert run_softgl(program("gears.py"), still).returncode == 0
    r = run_softgl(program("gears.py"), turned, keys="z,z,z")      # rotate the view about z
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stderr and "4 frames" in r.stderr
    a, b = load(still), load(turned)
    assert a.shape == b.shape == (300, 300, 3)
    assert (a != b).any(axis=2).mean() > 0.05          # the keys changed the picture


def test_gif_has_every_frame_and_the_animation_moves(tmp_path):
    import imageio.v2 as imageio
    out = str(tmp_path / "gears.gif")
    r = run_softgl(program("gears.py"), out, frames=5)
    assert r.returncode == 0, r.stderr
    frames = imageio.mimread(out)
    assert len(frames) == 5
    assert not np.array_equal(frames[0], frames[4])     # the idle callback turned the gears
    assert "frame 5/5" in r.stderr                      # the progress bar


def test_mp4_with_an_odd_size_override(tmp_path):
    import imageio.v2 as imageio
    out = str(tmp_path / "gears.mp4")
    r = run_softgl(program("gears.py"), out, frames=4, extra=["--size", "201x149"])
    assert r.returncode == 0, r.stderr
    reader = imageio.get_reader(out)
    assert sum(1 for _ in reader) == 4
    assert reader.get_meta_data()["size"] == (202, 150)   # padded to even for yuv420p


def test_timer_program_runs_on_the_virtual_clock_and_leaves_the_main_loop(tmp_path):
    out = str(tmp_path / "timer.png")
    r = run_softgl(program("timer.py"), out, frames=20)
    assert r.returncode == 0, r.stderr
    times = [int(line.split()[-1]) for line in r.stdout.splitlines() if line.startswith("frame at")]
    assert times == [0, 100, 200, 300, 400, 500]        # one frame per 100 ms timer tick
    assert r.stdout.rstrip().endswith("after the main loop")   # glutMainLoop returned
    assert "6 frames" in r.stderr


def test_program_exiting_from_its_keyboard_callback_keeps_its_last_frame(tmp_path):
    out = str(tmp_path / "gears.png")
    r = run_softgl(program("gears.py"), out, keys="z,ESC,z", frames=5)
    assert r.returncode == 0, r.stderr
    assert "2 frames" in r.stderr                       # the frame before ESC was the last
    assert load(out).shape == (300, 300, 3)


def test_program_error_is_reported_with_its_own_traceback(tmp_path):
    out = str(tmp_path / "never.png")
    r = run_softgl(program("raises.py"), out, frames=3)
    assert r.returncode == 1
    assert "KeyError: 'no such key'" in r.stderr
    assert 'raises.py", line 11, in broken_helper' in r.stderr
    # only the program's frames: none from softgl's package (a clone's own directory may be
    # called softgl too, so the package directory is named, not the word) or from runpy
    for package in {os.path.dirname(sys.modules["softgl"].__file__), os.path.join(ROOT, "softgl")}:
        assert package + os.sep not in r.stderr
    assert "runpy" not in r.stderr
    assert not os.path.exists(out)                       # nothing half-written


@pytest.mark.parametrize("args, message", [
    (["run", "--keys", "a,NOPE", program("gears.py")], "unknown key 'NOPE'"),
    (["run", "--output", "x.jpg", program("gears.py")], "must end in .png, .gif or .mp4"),
    (["run", "--frames", "0", program("gears.py")], "expected a positive integer"),
    (["run", "missing_program.py"], "no such program"),
    (["run", "--output", "/no/such/folder/x.png", program("gears.py")], "does not exist"),
    (["run", "--window", program("gears.py")], "needs a display"),
])
def test_bad_command_lines_give_one_line_and_exit_2(args, message):
    r = softgl(*args)
    assert r.returncode == 2
    assert message in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_program_arguments_reach_sys_argv(tmp_path):
    prog = tmp_path / "args.py"
    prog.write_text("import sys\nprint('ARGS', sys.argv[1:])\n")
    r = softgl("run", str(prog), "--flag", "value")
    assert "ARGS ['--flag', 'value']" in r.stdout


def test_pyopengl_helpers_are_served_and_missing_parts_say_so(tmp_path):
    prog = tmp_path / "helpers.py"
    prog.write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nfrom OpenGL.constants import GLfloat\n"
        "from OpenGL._bytes import as_8_bit\n"
        "print('OK', GLfloat_3(1, 2, 3)[2], as_8_bit('z'), GLfloat.__name__)\n"
        "import OpenGL.GL.shaders\n")
    r = softgl("run", str(prog))
    assert "OK 3.0 b'z' c_float" in r.stdout
    assert r.returncode == 1
    assert "softgl run does not provide OpenGL.GL.shaders" in r.stderr


def test_a_program_with_its_own_loop_ends_after_the_frames(tmp_path):
    prog = tmp_path / "own_loop.py"
    prog.write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nn = [0]\n"
        "def display():\n    n[0] += 1\n    glClearColor(n[0] / 10.0, 0, 0, 1)\n"
        "    glClear(GL_COLOR_BUFFER_BIT)\n"
        "glutInit()\nglutCreateWindow('own loop')\nglutDisplayFunc(display)\n"
        "glutVisibilityFunc(lambda s: print('visible', s))\n"
        "while True:\n    glutPostRedisplay()\n    glutMainLoopEvent()\n")
    out = str(tmp_path / "own.png")
    r = softgl("run", "--frames", "4", "--output", out, str(prog))
    assert r.returncode == 0, r.stderr
    assert "visible 1" in r.stdout                      # GLUT_VISIBLE when first shown
    assert tuple(load(out)[0, 0]) == (102, 0, 0)        # the fourth frame: 0.4 red


def test_frames_of_a_resized_window_keep_the_animations_size(tmp_path):
    import imageio.v2 as imageio
    prog = tmp_path / "resize.py"
    prog.write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nn = [0]\n"
        "def display():\n    glClearColor(0, 0.1 * n[0], 0, 1)\n    glClear(GL_COLOR_BUFFER_BIT)\n"
        "def idle():\n    n[0] += 1\n    if n[0] == 2:\n        glutReshapeWindow(100, 80)\n"
        "    glutPostRedisplay()\n"
        "glutInit()\nglutInitWindowSize(64, 48)\nglutCreateWindow('r')\nglutDisplayFunc(display)\n"
        "glutIdleFunc(idle)\nglutMainLoop()\n")
    out = str(tmp_path / "r.gif")
    r = softgl("run", "--frames", "5", "--output", out, str(prog))
    assert r.returncode == 0, r.stderr
    frames = imageio.mimread(out)
    assert len(frames) == 5 and all(f.shape[:2] == (48, 64) for f in frames)
    assert not os.path.exists(out + ".part.gif")


def test_glut_text_advances_by_freeglut_metrics(ctx):
    from softgl import glut
    ctx.make_current()
    glWindowPos2i(0, 0)
    glut.glutBitmapString(glut.GLUT_BITMAP_HELVETICA_18, b"Hello, GLUT")
    assert glGetFloatv(GL_CURRENT_RASTER_POSITION)[0] == 101     # as freeglut 3.4 measures it
    assert glut.glutBitmapLength(glut.GLUT_BITMAP_TIMES_ROMAN_24, "W") == 23
    assert glut.glutBitmapHeight(glut.GLUT_BITMAP_9_BY_15) == 16
    assert glut.glutBitmapWidth(glut.GLUT_BITMAP_8_BY_13, "i") == 8
