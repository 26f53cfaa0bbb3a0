"""How softgl's kernels use several cores, safely.

The kernels that are worth splitting (vertex_stage, draw_triangles, shade_visible) each take a
``part`` of ``parts``: vertex_stage a slice of the vertices, the raster kernels interleaved bands
of rows, so that no two parts write the same pixel and every pixel still sees its primitives in
order.  The kernels are compiled with ``nogil``: ``launch`` runs part 0 on the calling thread and
the others on a small pool of Python threads, all at once; the raster launches handed on while
the program draws on (softgl.raster.bands) run on the band threads (band_pool), one fewer than
the threads, and on the program's thread while it waits for them.

Why threads rather than Numba's ``prange``: on the 2-vCPU machines softgl is measured on, a
Python thread hand-off costs no more than a Numba workqueue launch (both wait for the OS to wake
a sleeping thread, 0.2 to 1 ms); the pool needs no second compiled copy of each kernel (which
cost about 10 s of a first run), no Numba threading layer (the workqueue one aborts when two
threads launch at once; GNU OpenMP is not fork-safe), and any number of user threads may render
at once, each on its own context.  After a fork the child starts a pool of its own.

``SOFTGL_THREADS`` caps the number of threads (default: the CPUs, at most 8).
"""
import atexit
import os
import sys
import threading
from collections import deque
from concurrent.futures import ThreadPoolExecutor

from ._jit import announce_compile

_CPUS = max(1, min(os.cpu_count() or 1, 8))     # (os.cpu_count reads sysfs: slow per draw)
_pool = None
_pool_lock = threading.Lock()


_background = None
_bands = {}                              # the band threads (band_pool): thread count -> BandPool


def _reset_after_fork():
    global _pool, _pool_lock, _background, _bands
    _pool = None                         # (executor, size): its threads did not survive the fork
    _pool_lock = threading.Lock()
    _background = None
    _bands = {}


def _drain_before_fork():
    """Let the background and band threads finish what they were given, so that no context of
    a forked child waits for work those threads (which the child does not have) were to do."""
    if _background is not None:
        try:
            _background.submit(int).result()
        except RuntimeError:                       # (shut down: nothing runs there)
            pass
    for pool in list(_bands.values()):
        pool.drain()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(before=_drain_before_fork, after_in_child=_reset_after_fork)
# The band threads are daemons (a program that never waits for its pixels still exits); what
# they were given is drawn before the interpreter tears down the arrays they write.
atexit.register(_drain_before_fork)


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


# Python's switch interval once band threads run: a band thread woken for a part (or at its end)
# waits for the GIL this long at most while the program's thread runs Python (Python's default
# is 5 ms, more than a small launch's pixels).  Measured in one process, frames alternating
# between the two settings (50 each, 2 vCPUs): many-draws 0.82-0.87 of its time at 5 ms;
# shadows-720p, textured-720p, sphere-vga, phong-720p, million, immediate and fill-1080p
# 0.98-1.02.
SWITCH_S = 1e-4


def band_pool(threads):
    """The band threads for ``threads`` threads in all (softgl.raster.bands): a BandPool of
    threads - 1 workers, the thread that waits for their work being the last."""
    with _pool_lock:
        if threads not in _bands:
            _bands[threads] = BandPool(max(threads - 1, 1))
        return _bands[threads]


class Part:
    """A piece of work handed to a BandPool: ``fn(*args)`` once every Part ``before`` it is
    done (when one of those failed, it fails with that error, unrun)."""

    __slots__ = ("pool", "fn", "args", "before", "done", "error")

    def __init__(self, pool, fn, args, before):
        self.pool, self.fn, self.args, self.before = pool, fn, args, before
        self.done = False
        self.error = None

    def ready(self):
        for p in self.before:
            if not p.done:
                return False
        return True

    def result(self):
        """Wait until done (running parts that are ready meanwhile); re-raise its failure."""
        self.pool.wait(self)
        if self.error is not None:
            raise self.error


class BandPool:
    """Worker threads taking Parts in the order given, each once those before it are done (the
    first ready one); a thread that waits for a part (Part.result) runs ready ones itself
    meanwhile.

    With threads - 1 workers, no more threads want a core than there are cores: the program's
    thread while it draws on, or itself helping once it waits for the pixels.  A woken thread
    on a 2-vCPU VM waited up to a scheduler slice (0.2 to 1+ ms) for the third one's core.
    A part is taken only when the parts before it are done, by the thread that finished the
    last of them when it is free (a chain of launches that each wait for the one before run on
    one thread, none woken for each).  Starting the first worker lowers Python's switch
    interval to SWITCH_S, so that a woken worker gets the GIL soon while the program runs
    Python."""

    def __init__(self, workers):
        self.workers = workers
        self.cond = threading.Condition(threading.Lock())
        self.queue = deque()
        self.busy = 0                   # parts taken and not done
        self.started = 0

    def submit(self, fn, args, before=()):
        part = Part(self, fn, args, before)
        with self.cond:
            self.queue.append(part)
            if self.started < self.workers:
                if not self.started and sys.getswitchinterval() > SWITCH_S:
                    sys.setswitchinterval(SWITCH_S)    # (a smaller one the program set stays)
                self.started += 1
                threading.Thread(target=self._work, name=f"softgl-band-{self.started}",
                                 daemon=True).start()
            self.cond.notify()
        return part

    def _take(self):
        """The first ready part in the queue (the lock held), else None.  (A part that waits
        for one in progress may be passed by a later one on other rows: each part's ``before``
        holds the last part before it on each of its rows, so a ready part's rows are done.)"""
        queue = self.queue
        for i, part in enumerate(queue):
            if part.ready():
                del queue[i]
                self.busy += 1
                return part
        return None

    def _run(self, part):
        error = None
        for p in part.before:
            if p.error is not None:
                error = p.error
                break
        if error is None:
            try:
                part.fn(*part.args)
            except BaseException as e:              # noqa: BLE001 (raised by its result())
                error = e
        with self.cond:
            self.busy -= 1
            part.error = error
            part.done = True
            part.before = ()                        # (what it waited for may be let go)
            self.cond.notify_all()

    def _help_until(self, finished):
        """Run ready parts on this thread, waiting for one when none is, until ``finished()``
        (asked with the lock held) is true."""
        while True:
            with self.cond:
                while not finished():
                    ready = self._take()
                    if ready is not None:
                        break
                    self.cond.wait()
                else:
                    return
            self._run(ready)

    def _work(self):
        self._help_until(lambda: False)

    def wait(self, part):
        """Return once ``part`` is done, running the ready parts here meanwhile."""
        self._help_until(lambda: part.done)

    def drain(self):
        """Wait until every part given so far is done (running the ready ones here)."""
        self._help_until(lambda: not self.queue and not self.busy)


def run_part(kernel, args, part, parts):
    """``kernel(*args, part, parts)`` for one part, here."""
    announce_compile(kernel)
    kernel(*args, part, parts)
