"""Where a textured-720p frame goes: the whole frame, its floor alone and the spheres (the
difference), each also with GL_TEXTURE_2D never enabled (in parentheses), in CPU time of the
calling thread (run with SOFTGL_THREADS=1), best of N frames.

    SOFTGL_THREADS=1 python tools/texture_frame_split.py [--frames N]
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("SOFTGL_QUIET", "1")

import softgl  # noqa: E402
from softgl import gl, glu  # noqa: E402
from benchmarks import scenes  # noqa: E402

W, H = 1280, 720


def best(fn, frames):
    fn()
    times = []
    for _ in range(frames):
        t0 = time.thread_time()
        fn()
        times.append(time.thread_time() - t0)
    return min(times) * 1e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=7)
    args = ap.parse_args()
    softgl.Context(W, H)

    def whole():
        scenes.textured_720p(gl, glu, W, H)
        gl.glFinish()

    def without(name):
        real = getattr(glu, name)
        def run():
            setattr(glu, name, lambda *a, **k: None)
            try:
                whole()
            finally:
                setattr(glu, name, real)
        return run

    def untextured(fn):
        def run():
            enable = gl.glEnable
            gl.glEnable = lambda cap: None if cap == gl.GL_TEXTURE_2D else enable(cap)
            try:
                fn()
            finally:
                gl.glEnable = enable
        return run

    t = best(whole, args.frames)
    t_floor = best(without("gluSphere"), args.frames)
    t_plain = best(untextured(whole), args.frames)
    t_plain_floor = best(untextured(without("gluSphere")), args.frames)
    print(f"frame {t:6.1f} ms (untextured {t_plain:6.1f})   floor {t_floor:6.1f} "
          f"({t_plain_floor:6.1f})   spheres {t - t_floor:6.1f} ({t_plain - t_plain_floor:6.1f})")


if __name__ == "__main__":
    main()
