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
_bands = {}                              # the band threads (band_pool): n -> the pool of n
_handed = set()                          # the Futures of the parts handed to them, not done


def _reset_after_fork():
    global _pool, _pool_lock, _background, _bands
    _pool = None                         # (executor, size): its threads did not survive the fork
    _pool_lock = threading.Lock()
    _background = None
    _bands = {}
    _handed.clear()


def _drain_before_fork():
    """Let the background and band threads finish what they were given, so that no context of
    a forked child waits for work those threads (which the child does not have) were to do."""
    if _background is not None:
        try:
            _background.submit(int).result()
        except RuntimeError:                       # (shut down: nothing runs there)
            pass
    for f in list(_handed):
        try:
            f.result()
        except BaseException:                      # noqa: BLE001 (its context's wait raises it)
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


def band_pool(n):
    """The band threads: ``n`` threads taking the parts of the launches handed on
    (softgl.raster.bands) in the order they are given, each part once those before it that
    write its rows are done (the parts wait for them themselves: first in, first out, a part
    only ever waits for parts another thread took earlier).  Whichever thread is free takes
    the next part, so that a thread the program's own Python keeps from its core does less."""
    with _pool_lock:
        if n not in _bands:
            _bands[n] = ThreadPoolExecutor(n, thread_name_prefix=f"softgl-band{n}")
        return _bands[n]


def hand_to_bands(n, fn, *args):
    """``fn(*args)`` on the pool of n band threads (band_pool), or on the whole-launch thread
    when n is 1 (band_pool(1): a launch not split, which waits for every earlier part, runs
    after the one before it on the same thread, not on whichever pool thread is woken); its
    Future, kept until done (a fork first waits for every part handed on)."""
    f = band_pool(n).submit(fn, *args)
    _handed.add(f)
    f.add_done_callback(_handed.discard)
    return f


def run_part(kernel, args, part, parts):
    """``kernel(*args, part, parts)`` for one part, here."""
    announce_compile(kernel)
    kernel(*args, part, parts)
