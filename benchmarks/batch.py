"""The batch benchmark: a 64-frame turntable through softgl.batch on every core against one.

    python -m benchmarks.batch [--frames 64] [--size 640x480]

Each frame is softgl view's scene (a 20,000-triangle torus, per-fragment Phong, a ground plane
with its planar shadow) turned by 360/frames degrees.  Both runs use softgl.batch's default
process pool (one worker, then one per core), started and warmed up (every worker has loaded the
kernels) before the clock starts, so the figure is the steady-state speed-up of the rendering;
the pools' start-up is reported apart.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import numpy as np  # noqa: E402
import trimesh  # noqa: E402

from softgl import batch, gl, glu, mesh  # noqa: E402

FRAMES = 64
SIZE = (640, 480)
_TORUS = None


def torus():
    global _TORUS
    if _TORUS is None:
        t = trimesh.creation.torus(0.7, 0.25, major_sections=100, minor_sections=100)
        p = np.asarray(t.vertices, np.float32)
        idx = np.asarray(t.faces, np.uint32)
        _TORUS = mesh.Mesh(p, mesh.vertex_normals(p, idx), idx, name="torus")
    return _TORUS


def turntable_frame(item):
    i, frames, w, h = item
    mesh.view_scene(gl, glu, torus(), w, h, "phong", angle=360.0 * i / frames, shadow=True)


def _timed(workers, frames, size):
    start = time.perf_counter()
    pool = batch.default_executor(workers)
    warm = [(0, 1, 32, 24)] * (4 * workers)          # every worker loads the kernels
    batch.render(turntable_frame, warm, size=(32, 24), executor=pool, progress=False)
    started = time.perf_counter()
    try:
        images = batch.render(turntable_frame, [(i, frames, *size) for i in range(frames)],
                              size=size, executor=pool, progress=False)
    finally:
        pool.shutdown()
    done = time.perf_counter()
    assert len(images) == frames and not np.array_equal(images[0], images[1])
    return done - started, started - start, images


def speedup(frames=FRAMES, size=SIZE, report=print):
    cores = batch._cores()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    one, one_start, ref = _timed(1, frames, size)
    every, every_start, images = _timed(cores, frames, size)
    same = all(np.array_equal(a, b) for a, b in zip(ref, images))
    row = {"benchmark": "batch", "what": f"{frames}-frame turntable ({size[0]}x{size[1]},"
           " 20k-triangle torus, Phong, planar shadow) through softgl.batch",
           "frames": frames, "cores": cores, "one_core_s": one, "all_cores_s": every,
           "speedup": one / every, "pool_start_s_one": one_start,
           "pool_start_s_all": every_start, "same_images": same, "load_average_before": load}
    report(f"{'batch':14s} {frames} frames: 1 worker {one:.2f} s ({1000 * one / frames:.0f}"
           f" ms/frame), {cores} workers {every:.2f} s: speed-up {one / every:.2f}x"
           f" (pool start {one_start:.1f} / {every_start:.1f} s; same images: {same}; load"
           f" average {load:.1f} before)")
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m benchmarks.batch", description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=FRAMES)
    ap.add_argument("--size", default=f"{SIZE[0]}x{SIZE[1]}")
    args = ap.parse_args(argv)
    w, h = (int(v) for v in args.size.split("x"))
    speedup(args.frames, (w, h))


if __name__ == "__main__":
    main()
