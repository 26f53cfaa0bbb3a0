"""Same pixels for texturing: render every texture scene (tests/scenes/texture.py, at its own
size and at a larger odd size, which puts more quads of each LOD band on screen) and the
textured-720p benchmark with softgl, and print one sha256 per image.

    python tools/texture_hashes.py > before.txt      # at one commit
    python tools/texture_hashes.py > after.txt       # at another; then diff the two files

(tools/same_pixels.py renders the registered scenes, the untextured benchmarks, the demo and
the GLUT programs; this covers the textured images it does not.)
"""
import hashlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("SOFTGL_QUIET", "1")

import numpy as np  # noqa: E402

import softgl  # noqa: E402
from softgl import gl, glu  # noqa: E402


def draw(fn, w, h):
    softgl.Context(w, h)
    fn(gl, glu, w, h)
    gl.glFinish()
    return np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                         np.uint8).reshape(h, w, 4)


def main():
    from benchmarks import scenes as bench
    from tests.scenes.texture import TEXTURE_SCENES

    jobs = []
    for name in sorted(TEXTURE_SCENES):
        fn = TEXTURE_SCENES[name]
        jobs.append((name, fn, *fn.size))
        jobs.append((name + "@401x301", fn, 401, 301))
    jobs.append(("bench-textured_720p", bench.textured_720p, 1280, 720))
    for name, fn, w, h in jobs:
        pixels = draw(fn, w, h)
        print(name, hashlib.sha256(np.ascontiguousarray(pixels).tobytes()).hexdigest(),
              flush=True)


if __name__ == "__main__":
    main()
