"""The one jit decorator every kernel uses, where compiled kernels are cached, and the one-time
"compiling kernels" notice.

Kernels are compiled by Numba on first use and cached on disk, so only the first run on a
machine pays for compilation.  Numba keys its cache on the timestamp of the file that defines a
kernel, not on the files of the functions it inlines (the fragment operations live in another
module than the rasterizers), so softgl keeps its cache in a directory named after a hash of the
sources below its entry points: any change to the pipeline gives a fresh cache.  ``SOFTGL_CACHE_DIR`` overrides the base
directory (default: ``$XDG_CACHE_HOME/softgl`` or ``~/.cache/softgl``).
"""
import hashlib
import os
import sys
import threading
import time
import types as pytypes

try:
    import fcntl
except ImportError:          # (not POSIX: each process compiles what its cache lacks)
    fcntl = None

import numba
from numba.core import config as _numba_config
from numba.core import types
from numba.core.cpu import CPUTargetOptions
from numba.core.options import TargetOptions
from numba.core.registry import CPUDispatcher

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
_announced = False
_lock = threading.Lock()


# The layers above the pipeline: no kernel reads anything of theirs (layers point down), so an
# edit there keeps the compiled kernels.
_ENTRY_LAYERS = {"api", "glu", "glut", "toolkits", "gl.py", "run.py", "cli.py", "demo.py",
                 "viewer.py", "__main__.py", "_warm.py", "mesh.py", "batch.py", "lab.py", "explain"}


def _source_hash():
    h = hashlib.sha1()
    for root, dirs, files in os.walk(_PACKAGE_DIR):
        top = root == _PACKAGE_DIR
        dirs[:] = sorted(d for d in dirs if d != "__pycache__" and not (top and d in _ENTRY_LAYERS))
        for name in sorted(files):
            if name.endswith(".py") and not (top and name in _ENTRY_LAYERS):
                with open(os.path.join(root, name), "rb") as f:
                    h.update(name.encode() + f.read())
    return h.hexdigest()[:12]


def cache_dir():
    base = os.environ.get("SOFTGL_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "softgl")
    return os.path.join(base, f"kernels-{numba.__version__}-{_source_hash()}")


CACHE_DIR = cache_dir()


def _wide_vectors():
    """On a CPU with AVX-512, let LLVM vectorise with 512-bit registers: its tuning for these
    CPUs prefers 256-bit ones, and the span stages (softgl.fragment._spans) then run 25% slower
    (blending 1080p: 6.1 against 8.3 ms).  Set through Numba's CPU features before its first
    compilation, unless the user set them (NUMBA_CPU_FEATURES) or SOFTGL_VECTOR_BITS=256 asks
    for LLVM's choice.  The results are the same either way (no fast-math: the lanes compute
    what the scalar code computes)."""
    if os.environ.get("NUMBA_CPU_FEATURES") or _numba_config.CPU_FEATURES or \
            os.environ.get("SOFTGL_VECTOR_BITS") == "256":
        return
    try:
        import llvmlite.binding as llvm
        features = llvm.get_host_cpu_features()
        if not features.get("avx512f"):
            return
        flat = features.flatten() + ",-prefer-256-bit"
    except Exception:                                 # noqa: BLE001 - LLVM's own choice
        return
    os.environ["NUMBA_CPU_FEATURES"] = flat           # (Numba re-reads its settings from here)
    _numba_config.CPU_FEATURES = flat


_wide_vectors()


# --- one compilation per kernel and signature across the processes sharing the cache ----------
#
# Processes that start with the cache lacking the same kernels (the program and its helpers of
# softgl._warm, a batch's workers, a test suite's programs) would each compile them, on cores
# they share.  So on a miss of the disk cache a process takes a lock for that kernel and
# signature (a file under CACHE_DIR/.locks) before compiling, and looks in the cache again once
# it has it: a process that finds another compiling waits for it and loads its work.  A process
# takes the locks of a kernel and then of the functions it calls, so two never wait for each
# other (that would take a call cycle); a lock dies with its process, and one not had within
# LOCK_WAIT_S is given up (the process compiles anyway).  The first run of the lecture scene
# with a helper compiled lit_call, fragment and prepare twice at once before (5-6 s of each
# core).
LOCK_WAIT_S = 120.0


def _lock_path(fn, key):
    """The lock file of function ``fn`` under ``key``: its cache's index key for a signature
    (with the closure variables of a kernel a factory makes, so that its variants of one name
    and signature have locks of their own)."""
    key = hashlib.sha1(str(key).encode()).hexdigest()[:16]
    return os.path.join(CACHE_DIR, ".locks", f"{fn.__module__}.{fn.__qualname__}-{key}")


def _cache_key(cache, sig, target_context):
    try:
        return cache._index_key(sig, target_context.codegen())
    except Exception:                                 # noqa: BLE001 - another Numba's cache
        return sig


def _take_lock(path):
    """An open file holding an exclusive lock on ``path``, or None (no locks here, or not had
    within LOCK_WAIT_S)."""
    if fcntl is None:
        return None
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o644)
    except OSError:                                   # a read-only cache: no lock
        return None
    end = time.monotonic() + LOCK_WAIT_S
    while True:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return fd
        except BlockingIOError:
            if time.monotonic() > end:
                break
            time.sleep(0.01)
        except OSError:                               # a file system without locks
            break
    os.close(fd)
    return None


def _compile_once(dispatcher):
    """Make ``dispatcher`` take the lock of a signature its disk cache lacks, and look again
    once it has it; its compile (_Dispatcher.compile) lets the lock go when done."""
    cache = getattr(dispatcher, "_cache", None)
    load = getattr(cache, "load_overload", None)
    if load is None or not hasattr(cache, "_cache_file"):       # (not cached: nothing shared)
        return
    held = dispatcher._held_locks = []

    def load_overload(sig, target_context):
        cres = load(sig, target_context)
        if cres is not None:
            return cres
        fd = _take_lock(_lock_path(dispatcher.py_func, _cache_key(cache, sig, target_context)))
        if fd is None:
            return None
        cres = load(sig, target_context)                 # compiled meanwhile by the holder?
        if cres is not None:
            os.close(fd)
            return cres
        held.append(fd)                                  # ours to compile (and save)
        return None

    cache.load_overload = load_overload


class _Dispatcher(CPUDispatcher):
    """softgl's dispatcher: Numba's, compiling what the disk cache lacks once across processes
    (_compile_once)."""

    def compile(self, sig):
        held = self.__dict__.get("_held_locks")
        n = len(held) if held is not None else 0
        try:
            return super().compile(sig)
        finally:
            while held is not None and len(held) > n:    # the locks this call took
                os.close(held.pop())                     # (after the cache was written)


def _cached(**options):
    def decorate(fn):
        # Numba picks a function's cache directory when caching is enabled, i.e. here; point it
        # at softgl's directory for this decoration only, leaving the user's own settings alone.
        saved = _numba_config.CACHE_DIR
        _numba_config.CACHE_DIR = CACHE_DIR
        try:
            # error_model="numpy": IEEE results for a division by zero instead of a check and a
            # Python exception at every division (the kernels guard their divisors themselves)
            d = numba.njit(cache=True, nogil=True, error_model="numpy", **options)(fn)
        finally:
            _numba_config.CACHE_DIR = saved
        d.__class__ = _Dispatcher
        _compile_once(d)
        return d
    return decorate


kernel = _cached()
"""Decorator for scalar Numba kernels (no context objects, only arrays and scalars)."""


class _CalledFromKernels(_Dispatcher):
    """The dispatcher of a function that kernels call (the inlined helpers, the span stages),
    compiled for them alone, which makes a first run's compilation shorter (the lecture scene
    in one process, alternating: 44-48 against 55-62 s with the first point, then 36-39 against
    39-41 s with the second):

    - without the wrappers that let Python and C call the compiled function (Numba generates
      and optimises both for every signature, and a kernel that calls the function, inlined or
      not, uses neither);
    - for the plain types of its arguments, never a constant's literal type: a helper called
      with the constants 0-3 is compiled once, not four times (LLVM propagates the constant
      into the inlined copy all the same);
    - called from Python (softgl.explain replays helpers, the tests check them), it runs a twin
      compiled with the wrappers under its own name, cached alike, on the first such call:
      the function itself has no entry point Python could call."""

    def get_call_template(self, args, kws):
        return super().get_call_template(tuple(types.unliteral(a) for a in args),
                                         {k: types.unliteral(v) for k, v in kws.items()})

    def __call__(self, *args, **kws):
        twin = self.__dict__.get("_from_python")
        if twin is None:
            fn = self.py_func
            copy = pytypes.FunctionType(fn.__code__, fn.__globals__, fn.__name__,
                                        fn.__defaults__, fn.__closure__)
            copy.__qualname__ = fn.__qualname__ + "_from_python"      # (its own cache files)
            copy.__module__ = fn.__module__
            copy.__doc__ = fn.__doc__
            twin = self._from_python = _cached(**self._python_options)(copy)
        return twin(*args, **kws)


def _called_from_kernels(**options):
    """_cached for the functions only kernels call (_CalledFromKernels)."""
    compile_for_kernels = _cached(no_cpython_wrapper=True, no_cfunc_wrapper=True, **options)

    def decorate(fn):
        d = compile_for_kernels(fn)
        d.__class__ = _CalledFromKernels
        d._python_options = options
        return d
    return decorate


helper = _called_from_kernels(forceinline=True, _nrt=False)
"""Decorator for the helpers kernels call per pixel or per vertex: LLVM inlines them, since a
call that passes arrays costs more than the work of a small helper.  Without Numba's reference
counting (they may not allocate, slice or return arrays): inlined, a helper that counts
references still increments and decrements each array argument at every call, atomically, and
two band threads passing the same buffers (the framebuffer, the draw's tables) contend for each
count's cache line - a third of shadows-720p's kernel time went there."""

allocating_helper = _called_from_kernels(forceinline=True)
"""The same for the few inlined helpers that allocate an array (once per kernel call)."""

span_helper = _called_from_kernels(forceinline=True, _nrt=False)
"""Decorator for the inlined helpers that take arrays and run per span or per fragment
(softgl.fragment._spans): without Numba's reference counting, which otherwise costs an atomic
increment and decrement of every array argument at every call - more than the work of a short
span.  They may not allocate, slice or return arrays."""

span_call = _called_from_kernels(_nrt=False)
"""The same for the span stages called (not inlined) by the raster kernels: one compiled copy
serves them all."""

# Numba's "noalias" flag, which its njit options do not expose: every pointer argument of the
# compiled function is declared noalias to LLVM.
if not hasattr(CPUTargetOptions, "noalias"):
    CPUTargetOptions.noalias = TargetOptions.Mapping("noalias")

noalias_kernel = _cached(noalias=True)
"""``kernel`` for a kernel no two of whose arrays share memory where it writes one (arrays only
read may be the same): LLVM then keeps what it reads in registers across its writes instead of
loading it again, and vectorises loops with gathers."""

noalias_span_call = _called_from_kernels(_nrt=False, noalias=True)
"""``span_call`` under the same promise."""


def _cache_is_cold(dispatcher):
    """True when the dispatcher has no compiled or cached signature yet."""
    if getattr(dispatcher, "signatures", True):        # compiled here (or not a dispatcher)
        return False
    try:
        return not dispatcher._cache._cache_file._load_index()
    except Exception:
        return True


_loaded = set()          # ids of the dispatchers seen with a signature loaded: not asked again


def announce_compile(*dispatchers):
    """Before calling kernels: tell the user, once per process, when one of them is about to be
    compiled because the disk cache does not have it yet (the first run on a machine).  Costs
    a set lookup per kernel once each is loaded (asking a dispatcher for its signatures hashes
    their Numba types: tens of microseconds)."""
    global _announced
    if _announced:
        return
    todo = [d for d in dispatchers if id(d) not in _loaded]
    if not todo or os.environ.get("SOFTGL_QUIET"):
        return
    if all(getattr(d, "signatures", True) for d in todo):          # already loaded here
        _loaded.update(id(d) for d in todo)
        return
    with _lock:
        if not _announced and any(_cache_is_cold(d) for d in dispatchers):
            print("softgl: compiling kernels, first run only (15-30 s) ...", file=sys.stderr,
                  flush=True)
            _announced = True
