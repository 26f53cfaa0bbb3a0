"""softgl's speed suite, side by side with Mesa (llvmpipe through OSMesa and PyOpenGL) in one run.

    python -m benchmarks [--frames N] [--only NAME ...] [--json PATH] [--no-memory]

Each benchmark renders the same calls on both, alternating frame by frame after one warm-up
frame each; a frame is the whole scene plus glFinish and glReadPixels.  Reports the median and
the minimum milliseconds per frame, the ratio softgl / Mesa (of the medians), and the peak
resident memory a fresh process adds to render two frames on each side (after its imports).  The
cold-start benchmark times a new process from its launch to its first PNG written, once with the
kernel cache empty, then five times with it warm (the median and the minimum), and reports how
long the process then takes to exit.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, ROOT)
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

BENCHMARKS = [
    # name, scene function, width, height, what
    ("sphere-vga", "sphere_vga", 640, 480, "65,536-triangle sphere, positional light, Gouraud"),
    ("phong-720p", "phong_720p", 1280, 720, "~100k triangles, 3 lights, per-fragment shading"),
    ("million", "million", 640, 480, "~1M small triangles in 16 spheres, Gouraud"),
    ("immediate", "immediate", 640, 480, "10,000 lit triangles through glBegin/glEnd"),
    ("many-draws", "many_draws", 640, 480,
     "~650 draws: 50 GLU spheres (a strip per stack) and 50 glBegin/glEnd cubes, each with its own material and matrix"),
    ("fill-1080p", "fill_1080p", 1920, 1080, "a lit floor and wall under 8 lights, then a blended full-window quad"),
    ("shadows-720p", "shadows_720p", 1280, 720, "stencilled, blended planar shadows of lit spheres on a ground"),
    ("clear-1080p", "clear_1080p", 1920, 1080, "glClear of colour, depth and stencil"),
    ("textured-720p", "textured_720p", 1280, 720,
     "a trilinear-mipmapped floor to the horizon and three lit textured GLU spheres"),
    ("phong-720p-tight", "phong_720p", 1280, 720,
     "phong-720p against a GLSL reference unrolled for its three lights (no loop, no branch on disabled lights)"),
]


class MesaTarget:
    """A persistent OSMesa context."""

    def __init__(self, w, h):
        from OpenGL import GL, GLU, arrays, osmesa
        self.GL, self.GLU, self.osmesa = GL, GLU, osmesa
        self.ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        self.buf = arrays.GLubyteArray.zeros((h, w, 4))
        self.w, self.h = w, h

    def frame(self, fn):
        GL = self.GL
        assert self.osmesa.OSMesaMakeCurrent(self.ctx, self.buf, GL.GL_UNSIGNED_BYTE, self.w, self.h)
        fn(GL, self.GLU, self.w, self.h)
        GL.glFinish()
        GL.glReadPixels(0, 0, self.w, self.h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)

    def close(self):
        self.osmesa.OSMesaDestroyContext(self.ctx)


class SoftglTarget:
    def __init__(self, w, h):
        import softgl
        from softgl import gl, glu
        self.gl, self.glu = gl, glu
        self.ctx = softgl.Context(w, h)
        self.w, self.h = w, h

    def frame(self, fn):
        gl = self.gl
        self.ctx.make_current()
        fn(gl, self.glu, self.w, self.h)
        gl.glFinish()
        gl.glReadPixels(0, 0, self.w, self.h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)

    def close(self):
        pass


def scene_for(func_name, backend):
    from benchmarks import scenes
    fn = getattr(scenes, func_name)
    if func_name == "phong_720p" and backend == "mesa":
        from tests.reference import per_fragment
        return lambda gl, glu, w, h: fn(gl, glu, w, h, per_fragment=per_fragment)
    return fn


def mesa_scene(name, func_name):
    """The Mesa side of benchmark ``name``: phong-720p-tight takes the tight reference program."""
    if name == "phong-720p-tight":
        from benchmarks import scenes, tight_phong
        return lambda gl, glu, w, h: scenes.phong_720p(gl, glu, w, h,
                                                        per_fragment=tight_phong.per_fragment)
    return scene_for(func_name, "mesa")


def time_pair(name, func_name, w, h, frames):
    mesa, soft = MesaTarget(w, h), SoftglTarget(w, h)
    fm, fs = mesa_scene(name, func_name), scene_for(func_name, "softgl")
    mesa.frame(fm)                                   # warm-up (shader compile, kernel compile)
    soft.frame(fs)
    tm, ts = [], []
    for _ in range(frames):
        t = time.perf_counter(); mesa.frame(fm); tm.append(time.perf_counter() - t)
        t = time.perf_counter(); soft.frame(fs); ts.append(time.perf_counter() - t)
    mesa.close()
    return [1000 * x for x in tm], [1000 * x for x in ts]


PEAK_SNIPPET = """
import os, resource, sys
sys.path.insert(0, {root!r})


def high_water_kb():
    # VmHWM is this process's own peak (ru_maxrss is inherited from the parent across exec)
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
from benchmarks.__main__ import MesaTarget, SoftglTarget, scene_for
backend, func, w, h = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
import numpy  # noqa: imported before the baseline on both sides
if backend == "mesa":
    import OpenGL.GL  # noqa
else:
    import softgl  # noqa
fn = scene_for(func, backend)
base = high_water_kb()
t = (MesaTarget if backend == "mesa" else SoftglTarget)(w, h)
t.frame(fn); t.frame(fn)
print(high_water_kb() - base)
"""


def peak_mb(backend, func_name, w, h):
    r = subprocess.run([sys.executable, "-c", PEAK_SNIPPET.format(root=ROOT), backend, func_name,
                        str(w), str(h)], capture_output=True, text=True, timeout=900,
                       env={**os.environ, "SOFTGL_QUIET": "1"})
    if r.returncode != 0:
        return None
    return int(r.stdout.strip().splitlines()[-1]) / 1024.0


COLD_SNIPPET = """
import time
import softgl
from softgl import gl, glu
from softgl.demo import lecture_scene
ctx = softgl.Context(640, 480)
lecture_scene(gl, glu, 640, 480)
ctx.save({out!r})
print(time.time())
"""


WARM_STARTS = 5


def cold_start(cache_dir, out):
    """Milliseconds from launching a new process to its first PNG written (the wall clock the
    child reads right after writing it); the interpreter's exit afterwards is not counted.
    Also returns the milliseconds the process took to exit after that."""
    env = {**os.environ, "SOFTGL_CACHE_DIR": cache_dir, "SOFTGL_QUIET": "1"}
    launched = time.time()
    r = subprocess.run([sys.executable, "-c", COLD_SNIPPET.format(out=out)], env=env,
                       capture_output=True, text=True, timeout=900)
    exited = time.time()
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    written = float(r.stdout.strip().splitlines()[-1])
    return (written - launched) * 1000, (exited - written) * 1000


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    import numba
    import numpy
    from OpenGL import GL
    mesa = "?"
    try:
        t = MesaTarget(4, 4)
        assert t.osmesa.OSMesaMakeCurrent(t.ctx, t.buf, GL.GL_UNSIGNED_BYTE, 4, 4)
        mesa = GL.glGetString(GL.GL_VERSION).decode() + ", " + GL.glGetString(GL.GL_RENDERER).decode()
        t.close()
    except Exception:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": numpy.__version__, "numba": numba.__version__, "mesa": mesa}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=21)
    ap.add_argument("--only", nargs="*", default=None, help="benchmark names to run")
    ap.add_argument("--json", default=os.path.join(HERE, "results.json"))
    ap.add_argument("--no-memory", action="store_true", help="skip the peak-memory processes")
    args = ap.parse_args(argv)
    if args.frames < 5:
        ap.error("at least 5 frames")
    info = machine()
    print(f"machine: {info['cpu']}, {info['cores']} cores; Mesa {info['mesa']}")
    rows = []
    header = f"{'benchmark':14s} {'Mesa ms (med/min)':>18s} {'softgl ms (med/min)':>20s} {'ratio':>6s} {'peak MB Mesa/softgl':>20s}"
    print(header)
    for name, func, w, h, what in BENCHMARKS:
        if args.only and name not in args.only:
            continue
        tm, ts = time_pair(name, func, w, h, args.frames)
        row = {"benchmark": name, "what": what, "size": f"{w}x{h}", "frames": args.frames,
               "mesa_ms_median": statistics.median(tm), "mesa_ms_min": min(tm),
               "softgl_ms_median": statistics.median(ts), "softgl_ms_min": min(ts)}
        row["ratio"] = row["softgl_ms_median"] / row["mesa_ms_median"]
        if not args.no_memory:
            row["mesa_peak_mb"] = peak_mb("mesa", func, w, h)
            row["softgl_peak_mb"] = peak_mb("softgl", func, w, h)
        rows.append(row)
        mem = "" if args.no_memory else f"{row['mesa_peak_mb'] or 0:9.0f} / {row['softgl_peak_mb'] or 0:.0f}"
        print(f"{name:14s} {row['mesa_ms_median']:9.1f} /{row['mesa_ms_min']:7.1f} "
              f"{row['softgl_ms_median']:10.1f} /{row['softgl_ms_min']:7.1f} {row['ratio']:6.2f} {mem:>20s}",
              flush=True)
    if not args.only or "cold-start" in args.only:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "cold.png")
            empty, _ = cold_start(os.path.join(tmp, "cache"), out)
            # one process start is one noisy sample: the warm start is the median of five
            runs = [cold_start(os.path.join(tmp, "cache"), out) for _ in range(WARM_STARTS)]
        warms = [w for w, _ in runs]
        warm, exit_ms = statistics.median(warms), statistics.median(e for _, e in runs)
        rows.append({"benchmark": "cold-start", "what": "new process: launch to first PNG written (640x480 lecture scene)",
                     "warm_cache_ms": warm, "warm_cache_ms_min": min(warms), "warm_starts": len(warms),
                     "exit_after_png_ms": exit_ms, "empty_cache_ms": empty})
        print(f"{'cold-start':14s} warm cache {warm:.0f} ms (median of {len(warms)}; min"
              f" {min(warms):.0f}; then {exit_ms:.0f} ms to exit), empty cache {empty:.0f} ms")
    if not args.only or "batch" in args.only:          # softgl.batch: all cores against one
        from benchmarks.batch import speedup
        rows.append(speedup())
    with open(args.json, "w") as f:
        json.dump({"machine": info, "date": time.strftime("%Y-%m-%d"), "results": rows}, f, indent=2)
    print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
