"""A couple of hundred random GL call sequences (make fuzz runs 100,000); see tests/fuzz.py."""
import os
import subprocess
import sys

from tests.fuzz import make_test
from tests.glut_programs import ROOT

test_random_call_sequences = make_test(int(os.environ.get("SOFTGL_FUZZ_CASES", "400")))


def test_regression_nan_vertex_then_state_call_inside_begin():
    """Found by the fuzz suite (a checker bug, kept as a case): glBegin, a NaN vertex, then a
    state call inside glBegin/glEnd - GL_INVALID_OPERATION, nothing else changes, nothing drawn."""
    import math
    from tests.fuzz import run_sequence
    from softgl import gl
    run_sequence([("glBegin", (gl.GL_POINTS,)), ("glVertex2f", (math.nan, math.nan)),
                  ("glEnable", (0,)), ("glEnd", ())])


# Run in the bounds-checked process: every differential scene, drawn as its test draws it.
_SCENES = """
import sys
import numpy as np
import softgl
from softgl import gl, glu
from tests.scenes import SCENES
for name in sorted(SCENES):
    fn = SCENES[name]
    w, h = fn.size
    softgl.Context(w, h, **({"accum": fn.accum_bits} if getattr(fn, "accum_bits", 0) else {}))
    fn(gl, glu, w, h)
    gl.glFinish()
    gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
print(f"{len(SCENES)} scenes drawn")
"""


def test_kernels_stay_inside_their_arrays(tmp_path):
    """Numba does not check bounds, so a kernel that indexes past an array corrupts memory
    silently.  Every differential scene (full-window draws of every feature, textures
    included), then the fuzz sequences, untextured and textured, run once more in a process
    whose kernels are compiled with Numba's bounds checks (NUMBA_BOUNDSCHECK=1, into a cache of
    their own): any access outside an array is then an IndexError, which fails the scene or
    the sequence (the fuzz lets only GLError, TypeError and ValueError through)."""
    env = dict(os.environ, NUMBA_BOUNDSCHECK="1", SOFTGL_CACHE_DIR=str(tmp_path / "cache"),
               SOFTGL_NO_WARM="1", SOFTGL_QUIET="1")
    probe = subprocess.run([sys.executable, "-c", "import numba; print(numba.config.BOUNDSCHECK)"],
                           env=env, capture_output=True, text=True, timeout=120)
    assert probe.stdout.strip() == "1", probe.stderr     # (the checks are really on)
    r = subprocess.run([sys.executable, "-c", _SCENES], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=1800)
    assert r.returncode == 0 and "scenes drawn" in r.stdout, r.stderr[-4000:]
    cases = os.environ.get("SOFTGL_BOUNDS_CASES", "1500")
    for extra in ([], ["--textured"]):
        r = subprocess.run([sys.executable, "-m", "tests.fuzz", "--cases", cases, *extra],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=1800)
        assert r.returncode == 0 and f"{cases} passed, 0 failed" in r.stdout, \
            (extra, r.stdout[-2000:], r.stderr[-4000:])
