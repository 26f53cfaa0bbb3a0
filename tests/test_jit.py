"""softgl._jit: the functions only kernels call are compiled for kernels alone (no Python or C
wrappers, one copy per type signature, not per constant value), and still answer Python."""
import os
import subprocess
import sys
import time

import numpy as np
from numba.core import types

from softgl import _jit
from softgl._jit import _CalledFromKernels, helper, kernel, span_call


@helper
def _scaled(x, k):
    return x * k + 1


@span_call
def _fill(out, v):
    for i in range(out.shape[0]):
        out[i] = v


@kernel
def _uses_them(out):
    _fill(out, 7)
    return _scaled(2, 0) + _scaled(2, 1) + _scaled(2, 2) + _scaled(2.5, 3)


def test_a_kernel_compiles_a_helper_once_per_type_signature_not_per_constant():
    out = np.zeros(3, np.int64)
    assert _uses_them(out) == 1 + 3 + 5 + 8.5              # (compiled now or loaded)
    assert np.array_equal(out, [7, 7, 7])
    assert isinstance(_scaled, _CalledFromKernels) and isinstance(_fill, _CalledFromKernels)
    # what a kernel's typing asks for a call with the constants 0-3: one plain signature
    for k in range(4):
        _scaled.get_call_template((types.literal(k), types.int64), {})
    assert (types.int64, types.int64) in _scaled.signatures
    assert not any(isinstance(a, types.Literal) for sig in _scaled.signatures for a in sig)


def test_a_helper_called_from_python_runs_its_twin_and_gives_the_kernels_result():
    before = list(_scaled.signatures)
    assert _scaled(4, 5) == 21
    assert _scaled(0.5, 2) == 2.0
    out = np.zeros(2, np.int64)
    _fill(out, -3)
    assert np.array_equal(out, [-3, -3])
    # the calls compiled the twin (with the entry points Python needs), not the kernels' copy
    assert list(_scaled.signatures) == before
    assert _scaled._from_python.py_func.__qualname__ == "_scaled_from_python"


class _FakeCache:
    """A disk cache that has the signature from look ``hit_from`` on (never: None)."""
    _cache_file = None

    def __init__(self, hit_from=None):
        self.looks = 0
        self.hit_from = hit_from

    def load_overload(self, sig, target_context):
        self.looks += 1
        return "loaded" if self.hit_from is not None and self.looks >= self.hit_from else None


class _FakeDispatcher:
    def __init__(self, hit_from=None):
        self._cache = _FakeCache(hit_from)
        self.py_func = _scaled.py_func


def _held_elsewhere(path):
    """Can another process take the lock at ``path`` now?"""
    code = ("import fcntl, os, sys; fd = os.open(sys.argv[1], os.O_RDWR)\n"
            "try:\n    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB); print('free')\n"
            "except BlockingIOError:\n    print('held')")
    out = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True,
                         timeout=60)
    return out.stdout.strip() == "held"


def test_a_miss_of_the_cache_takes_the_signatures_lock_until_the_compile_is_done(
        tmp_path, monkeypatch):
    monkeypatch.setattr(_jit, "CACHE_DIR", str(tmp_path))
    d = _FakeDispatcher()
    _jit._compile_once(d)
    assert d._cache.load_overload(("sig",), None) is None          # ours to compile
    path = _jit._lock_path(d.py_func, ("sig",))
    assert d._held_locks and _held_elsewhere(path)
    while d._held_locks:                                           # (as _Dispatcher.compile)
        os.close(d._held_locks.pop())
    assert not _held_elsewhere(path)


def test_a_process_waits_for_the_one_compiling_the_signature_and_loads_its_work(
        tmp_path, monkeypatch):
    monkeypatch.setattr(_jit, "CACHE_DIR", str(tmp_path))
    d = _FakeDispatcher(hit_from=2)    # (what the holder saves, the first look is too early for)
    path = _jit._lock_path(d.py_func, ("sig",))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    # another process compiling it: holds the lock 0.6 s, then has saved it
    holder = subprocess.Popen([sys.executable, "-c",
                               "import fcntl, os, sys, time\n"
                               "fd = os.open(sys.argv[1], os.O_CREAT | os.O_RDWR)\n"
                               "fcntl.flock(fd, fcntl.LOCK_EX); print('held', flush=True)\n"
                               "time.sleep(0.6)", path], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    t = time.monotonic()
    _jit._compile_once(d)
    assert d._cache.load_overload(("sig",), None) == "loaded"      # looked again, after
    assert 0.3 <= time.monotonic() - t < 30                        # the holder was done
    assert d._cache.looks == 2 and not d._held_locks
    holder.wait(timeout=60)


def test_a_lock_not_had_in_time_is_given_up(tmp_path, monkeypatch):
    monkeypatch.setattr(_jit, "CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(_jit, "LOCK_WAIT_S", 0.2)
    path = _jit._lock_path(_scaled.py_func, ("sig",))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd = os.open(path, os.O_CREAT | os.O_RDWR)
    import fcntl
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        t = time.monotonic()
        assert _jit._take_lock(path) is None                     # (this process compiles)
        assert 0.2 <= time.monotonic() - t < 10
    finally:
        os.close(fd)


def test_the_variants_a_factory_makes_have_locks_of_their_own():
    # (draw_triangles and draw_triangles_textured: one name, the same signatures)
    from softgl.raster import _kernels
    sig = (types.int64,)
    paths = {_jit._lock_path(d.py_func, _jit._cache_key(d._cache, sig, d.targetctx))
             for d in (_kernels.draw_triangles, _kernels.draw_triangles_textured,
                       _kernels.draw_triangles_staged)}
    assert len(paths) == 3
