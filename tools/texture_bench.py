"""Cost of texture sampling per pixel: a screen-filling quad (1280x720, one thread) drawn with a
256x256 RGB texture under GL_NEAREST, GL_LINEAR and GL_LINEAR_MIPMAP_LINEAR (about 1.5 texels
per pixel, so the trilinear quads blend two levels), minus the same quad untextured.

    SOFTGL_THREADS=1 python tools/texture_bench.py [--frames N]

Prints, per filter, the best frame time (CPU time of the thread: less moved by other load than
the wall clock) and the textured cost in ns per pixel.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("SOFTGL_QUIET", "1")

import numpy as np  # noqa: E402

import softgl  # noqa: E402
from softgl import gl, glu  # noqa: E402

W, H = 1280, 720
REPS = 1.5                      # texels per pixel along each axis


def setup():
    softgl.Context(W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    y, x = np.mgrid[0:256, 0:256]
    img = np.stack([(x * 7 + y) & 255, (y * 5) & 255, ((x ^ y) * 3) & 255], axis=2)
    tex = int(np.ravel(gl.glGenTextures(1))[0])
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 256, 256, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                          img.astype(np.uint8).tobytes())
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)


def frame(textured):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if textured:
        gl.glEnable(gl.GL_TEXTURE_2D)
    s1, t1 = W * REPS / 256, H * REPS / 256
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    for (x, y, s, t) in ((0, 0, 0, 0), (W, 0, s1, 0), (W, H, s1, t1), (0, H, 0, t1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glFinish()
    gl.glDisable(gl.GL_TEXTURE_2D)


def best(textured, frames):
    frame(textured)                                   # compile / warm
    times = []
    for _ in range(frames):
        t0 = time.thread_time()
        frame(textured)
        times.append(time.thread_time() - t0)
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=9)
    args = ap.parse_args()
    setup()
    base = best(False, args.frames)
    print(f"untextured {base * 1e3:7.2f} ms")
    for name, mn, mg in (("nearest", gl.GL_NEAREST, gl.GL_NEAREST),
                         ("bilinear", gl.GL_LINEAR, gl.GL_LINEAR),
                         ("trilinear", gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, mn)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mg)
        t = best(True, args.frames)
        print(f"{name:10s} {t * 1e3:7.2f} ms  {(t - base) * 1e9 / (W * H):6.1f} ns/pixel",
              flush=True)


if __name__ == "__main__":
    main()
