"""How softgl's kernels use several cores, safely.

The kernels that are worth splitting (vertex_stage, draw_triangles, shade_visible) each take a
``part`` of ``parts``: vertex_stage a slice of the vertices, the raster kernels interleaved bands
of rows, so that no two parts write the same pixel and every pixel still sees its primitives in
order.  The kernels are compiled with ``nogil``: ``launch`` runs part 0 on the calling thread and
the others on a small pool of Python threads, all at once.

Why threads rather than Numba's ``prange``: on the 2-vCPU machines softgl is measured on, a
Python thread hand-off costs no more than a Numba workqueue launch (both wait for the OS to wake
a sleeping thread, 0.2 to 1 ms); the pool needs no second compiled copy of each kernel (which
cost about 10 s of a first run), no Numba threading layer (the workqueue one aborts when two
threads launch at once; GNU OpenMP is not fork-safe), and any number of user threads may render
at once, each on its own context.  After a fork the child starts a pool of its own.

``SOFTGL_THREADS`` caps the number of threads (default: the CPUs, at most 8).
"""
import os
import threading
from concurrent.futures import ThreadPoolExecutor

from ._jit import announce_compile

_CPUS = max(1, min(os.cpu_count() or 1, 8))     # (os.cpu_count reads sysfs: slow per draw)
_pool = None
_pool_lock = threading.Lock()


_background = None
_bands = []                              # the band threads (band_thread), one executor each


def _reset_after_fork():
    global _pool, _pool_lock, _background, _bands
    _pool = None                         # (executor, size): its threads did not survive the fork
    _pool_lock = threading.Lock()
    _background = None
    _bands = []


def _drain_before_fork():
    """Let the background and band threads finish what they were given, so that no context of
    a forked child waits for work those threads (which the child does not have) were to do."""
    for bg in [_background] + list(_bands):
        if bg is not None:
            try:
                bg.submit(int).result()
            except RuntimeError:                   # (shut down: nothing runs there)
                pass


if hasattr(os, "register_at_fork"):
    os.register_at_fork(before=_drain_before_fork, after_in_child=_reset_after_fork)


def thread_count():
    try:
        n = int(os.environ.get("SOFTGL_THREADS", "0"))
    except ValueError:
        n = 0
    return n if n > 0 else _CPUS


# A part handed to another thread waits 0.2 to 1 ms for it to wake (measured on a 2-vCPU VM), so
# work is split only when each part would take several times that.
PART_NS = 2_000_000


def parts_for(cost_ns):
    """How many parts a piece of work is worth, from an estimate of its serial time in
    nanoseconds: one per PART_NS, at most the threads."""
    if cost_ns < 2 * PART_NS:                # one part: no need to ask how many threads
        return 1
    return int(max(1, min(thread_count(), cost_ns // PART_NS)))


def _workers(n):
    """The pool, with at least n threads."""
    global _pool
    with _pool_lock:
        if _pool is None or _pool[1] < n:
            if _pool is not None:
                _pool[0].shutdown(wait=False)
            _pool = (ThreadPoolExecutor(n, thread_name_prefix="softgl"), n)
        return _pool[0]


def launch(kernel, args, parts):
    """Run ``kernel(*args, part, parts)`` for every part: part 0 here, the others at the same
    time on the pool; returns when all are done (re-raising the first failure)."""
    announce_compile(kernel)
    if parts <= 1:
        kernel(*args, 0, 1)
        return
    pool = _workers(parts - 1)
    others = [pool.submit(kernel, *args, p, parts) for p in range(1, parts)]
    try:
        kernel(*args, 0, parts)
    finally:
        for f in others:
            f.result()


def background(fn, *args):
    """Run ``fn(*args)`` on softgl's background thread - one thread, taking the work in the order
    it is given - and return its Future; None when softgl runs on one thread (SOFTGL_THREADS=1:
    the caller then runs it itself).  The raster queue runs there while the program goes on
    (softgl.raster.triangles)."""
    global _background
    if thread_count() <= 1:
        return None
    with _pool_lock:
        if _background is None:
            _background = ThreadPoolExecutor(1, thread_name_prefix="softgl-raster")
        return _background.submit(fn, *args)


def band_thread(b):
    """Band thread b: one thread taking its work in the order it is given.  The raster queue
    splits its launches there, band b of each on thread b (softgl.raster.triangles): the
    bands of a launch own disjoint rows, so each thread keeps primitive order for its rows
    alone, and no thread waits for another."""
    with _pool_lock:
        while len(_bands) <= b:
            _bands.append(ThreadPoolExecutor(1, thread_name_prefix=f"softgl-band{len(_bands)}"))
        return _bands[b]


def run_part(kernel, args, part, parts):
    """``kernel(*args, part, parts)`` for one part, here."""
    announce_compile(kernel)
    kernel(*args, part, parts)
