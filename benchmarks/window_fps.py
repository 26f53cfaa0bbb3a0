"""Interactive redraw: the frame rate of GLUT programs shown in a window, on softgl
(``softgl run --window``: Tk) and on Mesa + freeglut (llvmpipe through GLX), side by side on
one Xvfb display:

    python -m benchmarks.window_fps [--seconds S] [--only NAME ...]

Each program runs unmodified inside a small harness (this file, run as the program) that counts
the calls of its display callback: the frames after the first second (compiling, loading) over the
seconds they took.  A program that redraws only on events (the Red Book's) gets an idle
callback that posts a redisplay, so both sides redraw as fast as they can.  On softgl each
swapped frame is put in the window before the program goes on (none is dropped), so the frames
counted are frames shown.  Only timing is reported (no assertions).  Needs Xvfb and Debian's freeglut (make install-test installs them).
"""
import argparse
import json
import os
import runpy
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

PROGRAMS = [
    # name, program (relative to the repository or to the PyOpenGL-Demo package), what
    ("gears", "tests/programs/gears.py", "freeglut's gears (glxgears), 300x300, display lists"),
    ("teapots", "OpenGL_Demo/redbook/teapots.py",
     "the Red Book's teapots.c: 24 lit teapots, one material each, 500x600"),
    ("movelight", "OpenGL_Demo/redbook/movelight.py",
     "the Red Book's movelight.c: a lit torus under a light that moves with the mouse"),
]
WARMUP_S = 1.0


def _program_path(rel):
    path = os.path.join(ROOT, rel)
    if os.path.exists(path):
        return path
    try:
        import OpenGL_Demo
    except ImportError:
        return None
    path = os.path.join(os.path.dirname(os.path.dirname(OpenGL_Demo.__file__)), rel)
    return path if os.path.exists(path) else None


def harness():
    """Run as the program (FPS_TARGET, FPS_SECONDS, FPS_OUT in the environment): count the
    target's display callbacks and leave when the time is up, writing {frames, seconds} to
    FPS_OUT."""
    from OpenGL import GLUT
    target = os.environ["FPS_TARGET"]
    seconds = float(os.environ["FPS_SECONDS"])
    out = os.environ["FPS_OUT"]
    clock = {"start": None, "frames": 0, "t0": time.perf_counter()}

    def tick():
        now = time.perf_counter()
        if clock["start"] is None:
            if now - clock["t0"] >= WARMUP_S:
                clock["start"] = now
            return
        clock["frames"] += 1
        if now - clock["start"] >= seconds:
            with open(out, "w") as f:
                json.dump({"frames": clock["frames"], "seconds": now - clock["start"]}, f)
            os._exit(0)

    set_display = GLUT.glutDisplayFunc

    def counted_display(fn):
        def display(*args):
            fn(*args)
            tick()
        return set_display(display)

    idle = {"set": False}
    set_idle = GLUT.glutIdleFunc

    def tracked_idle(fn):
        idle["set"] = fn is not None
        return set_idle(fn)

    main_loop = GLUT.glutMainLoop

    def loop():
        if not idle["set"]:             # a program that redraws on events only: redraw always
            set_idle(GLUT.glutPostRedisplay)
        return main_loop()

    GLUT.glutDisplayFunc = counted_display
    GLUT.glutIdleFunc = tracked_idle
    GLUT.glutMainLoop = loop
    sys.argv = [target]
    sys.path.insert(0, os.path.dirname(target))
    runpy.run_path(target, run_name="__main__")


def _xvfb():
    exe = shutil.which("Xvfb")
    if exe is None:
        sys.exit("window_fps needs Xvfb (Debian package xvfb; make install-test installs it)")
    from softgl.toolkits.tk import start_xvfb
    proc, display = start_xvfb(exe, "1280x1024x24")
    if proc is None:
        sys.exit("Xvfb did not start")
    return proc, display


def _run(cmd, env, out, seconds):
    if os.path.exists(out):
        os.remove(out)
    try:
        r = subprocess.run(cmd, env=env, cwd=ROOT, capture_output=True, text=True,
                           timeout=seconds + 120)
    except subprocess.TimeoutExpired as e:
        tail = (e.stderr or b"").decode(errors="replace").strip().splitlines()[-3:]
        return None, "timed out " + " | ".join(tail)
    if not os.path.exists(out):
        tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
        return None, " | ".join(tail) or f"exit status {r.returncode}"
    with open(out) as f:
        res = json.load(f)
    return res["frames"] / res["seconds"], None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0, help="seconds timed per run (5)")
    ap.add_argument("--only", nargs="*", help="program names")
    a = ap.parse_args(argv)
    xvfb, display = _xvfb()
    tmp = tempfile.mkdtemp(prefix="softgl-fps-")
    me = os.path.abspath(__file__)
    try:
        print(f"{'program':<11} {'softgl --window':>16} {'Mesa + freeglut':>16}  ratio (fps)")
        for name, rel, what in PROGRAMS:
            if a.only and name not in a.only:
                continue
            prog = _program_path(rel)
            if prog is None:
                print(f"{name:<11} (not found: {rel})")
                continue
            base = dict(os.environ, DISPLAY=display, FPS_TARGET=prog, FPS_SECONDS=str(a.seconds),
                        SOFTGL_QUIET="1")
            base.pop("PYOPENGL_PLATFORM", None)
            out = os.path.join(tmp, name + ".json")
            soft, err_s = _run([sys.executable, "-m", "softgl", "run", "--window", me],
                               dict(base, FPS_OUT=out), out, a.seconds)
            mesa, err_m = _run([sys.executable, me],
                               dict(base, FPS_OUT=out, LIBGL_ALWAYS_SOFTWARE="1",
                                    PYOPENGL_PLATFORM="glx"), out, a.seconds)
            cell = lambda v, e: f"{v:12.1f} fps" if v else f"{'failed':>16}"    # noqa: E731
            ratio = f"{soft / mesa:.2f}" if soft and mesa else "-"
            print(f"{name:<11} {cell(soft, err_s)} {cell(mesa, err_m)}  {ratio}   {what}")
            for side, err in (("softgl", err_s), ("Mesa", err_m)):
                if err:
                    print(f"    {side}: {err}")
    finally:
        xvfb.terminate()
        xvfb.wait(10)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    if "FPS_TARGET" in os.environ:
        harness()
    else:
        main()
