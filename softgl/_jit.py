"""The one jit decorator every kernel uses, and the one-time "compiling kernels" notice.

Kernels are compiled by Numba on first use and cached on disk (``cache=True``), so only the very
first run of a machine pays for compilation.  ``announce_compile`` prints a single line the first
time a kernel is about to be compiled in a process whose cache is cold.
"""
import os
import sys
import threading

import numba

_announced = False
_lock = threading.Lock()

kernel = numba.njit(cache=True, nogil=True, fastmath=False)
"""Decorator for scalar Numba kernels (no context objects, only arrays and scalars)."""

kernel_parallel = numba.njit(cache=True, nogil=True, parallel=True)


def _cache_is_cold(dispatcher):
    """True when the dispatcher has no compiled or cached signature yet."""
    if dispatcher.signatures:
        return False
    try:
        cache = dispatcher._cache
        index = cache._cache_file._load_index()
        return not index
    except Exception:
        return True


def announce_compile(*dispatchers):
    """Tell the user once per process that kernels are being compiled (first run only)."""
    global _announced
    if _announced or os.environ.get("SOFTGL_QUIET"):
        return
    with _lock:
        if _announced:
            return
        if any(_cache_is_cold(d) for d in dispatchers):
            print("softgl: compiling kernels, first run only ...", file=sys.stderr, flush=True)
        _announced = True
