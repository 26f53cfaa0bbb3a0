"""Running GLUT programs both ways for the tests: on softgl (``softgl run``) and on Mesa with
freeglut (tests.glut_capture under Xvfb), each in its own process, comparing the last frame."""
import os
import shutil
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROGRAMS = os.path.join(ROOT, "tests", "programs")


class XvfbUnavailable(Exception):
    pass


class Xvfb:
    """An X server on a free display number, for freeglut's windows."""

    def __init__(self):
        exe = shutil.which("Xvfb")
        if exe is None:
            raise XvfbUnavailable("Xvfb is not installed (Debian package xvfb)")
        r, w = os.pipe()
        self.proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", "1280x1024x24",
                                      "-nolisten", "tcp"], pass_fds=(w,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        with os.fdopen(r) as f:
            number = f.readline().strip()
        if not number:
            self.proc.kill()
            raise XvfbUnavailable("Xvfb did not start")
        self.display = f":{number}"

    def close(self):
        self.proc.terminate()
        self.proc.wait(10)


def _env(**extra):
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)          # the tests' own OSMesa choice is not for these
    env.update(extra)
    return env


def program(name):
    return os.path.join(PROGRAMS, name)


def run_softgl(prog, out, keys="", frames=1, extra=(), timeout=300):
    cmd = [sys.executable, "-m", "softgl", "run", "--frames", str(frames), "--output", out]
    if keys:
        cmd += ["--keys", keys]
    return subprocess.run(cmd + list(extra) + [prog], capture_output=True, text=True,
                          timeout=timeout, env=_env(), cwd=ROOT)


def run_mesa(prog, out, display, keys="", frames=1, timeout=300):
    cmd = [sys.executable, "-m", "tests.glut_capture", "--frames", str(frames), "--output", out]
    if keys:
        cmd += ["--keys", keys]
    return subprocess.run(cmd + [prog], capture_output=True, text=True, timeout=timeout,
                          env=_env(DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1",
                                   PYOPENGL_PLATFORM="glx"), cwd=ROOT)


def load(path):
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB"))
