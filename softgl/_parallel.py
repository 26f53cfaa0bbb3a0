"""How softgl's kernels use several cores, safely.

The serial kernels (draw_triangles, vertex_stage, shade_visible) each take a ``part`` of
``parts``; small parallel wrappers run the parts in a Numba ``prange``, which compiles the
serial body into a gufunc whose arrays are known not to alias - several times faster than the
same loop compiled alone.

Safety: Numba's portable "workqueue" threading layer is fork-safe (a forked GNU OpenMP runtime
hangs) but aborts the process when two threads enter parallel kernels at once, so softgl picks
it unless the user chose a layer (NUMBA_THREADING_LAYER) and serialises its own parallel
launches with one lock: any number of threads may render, each on its own context, and a
process pool may fork after rendering.  ``SOFTGL_THREADS`` caps the number of threads.
"""
import os
import threading

from numba.core import config as _numba_config

from ._jit import announce_compile

if not os.environ.get("NUMBA_THREADING_LAYER"):
    _numba_config.THREADING_LAYER = "workqueue"

launch_lock = threading.Lock()


def _reset_after_fork():
    global launch_lock
    launch_lock = threading.Lock()       # a lock held by another thread at fork stays held


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_reset_after_fork)


_CPUS = max(1, min(os.cpu_count() or 1, 8))     # (os.cpu_count reads sysfs: slow per draw)


def thread_count():
    try:
        n = int(os.environ.get("SOFTGL_THREADS", "0"))
    except ValueError:
        n = 0
    return n if n > 0 else _CPUS


# A parallel launch costs 0.2 to 1 ms (measured on a 2-vCPU VM: the workqueue's threads sleep
# between launches and must be woken), so work is split only when each part would take several
# times that.
PART_NS = 2_000_000


def parts_for(cost_ns):
    """How many parts a piece of work is worth, from an estimate of its serial time in
    nanoseconds: one per PART_NS, at most the threads."""
    return int(max(1, min(thread_count(), cost_ns // PART_NS)))


def launch(parallel_kernel, serial_kernel, args, parts):
    """Run ``kernel(*args, part, parts)`` for every part: one part directly, several through
    the prange wrapper under the launch lock."""
    if parts <= 1:
        announce_compile(serial_kernel)
        serial_kernel(*args, 0, 1)
        return
    announce_compile(parallel_kernel)
    with launch_lock:
        parallel_kernel(*args, parts)
