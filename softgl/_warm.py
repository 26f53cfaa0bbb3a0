"""The first run's compilation on more than one core.

Numba compiles one kernel at a time per process (it holds a global compiler lock), so a first
run on a machine, with the kernel cache empty, compiles for 20-30 s on one core.  When a context
is created and the cache lacks kernels of the list below, softgl starts helper processes
(``python -c "from softgl._warm import run; ..."``, at a lower priority) that compile that list, in the reverse order
of a first run, into the same disk cache: Numba looks in the cache before compiling a
signature, so what a helper has compiled the program loads instead, and the two meet in the
middle.  A helper ends with the process that started it.

The list (``_warm_kernels.pkl``, written by tools/record_kernels.py) holds the kernels the
lecture scene (softgl demo) compiles, called from Python, in the order it compiles them:
(module, attribute, argument types, first).  Entries marked ``first`` (FIRST: large kernels
the program needs early, inside the first raster kernel it compiles) the first helper compiles
before anything else.  A kernel (or a function it calls) that one process is compiling, the
other waits for and loads, rather than compiling it too (softgl._jit's lock per kernel and
signature).  An entry the code no longer has is skipped; a stale signature costs a helper's
time, never a result.  ``SOFTGL_NO_WARM=1`` turns the helpers off.
"""
import importlib
import os
import pickle
import subprocess
import sys

from ._jit import CACHE_DIR, _cache_is_cold

LIST_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_warm_kernels.pkl")
_CHILD_ENV = "SOFTGL_WARM_CHILD"
_started = False
# the kernels the first helper compiles first (module, attribute): the program needs them inside
# the first raster kernel it compiles, and waits for them there
FIRST = {("softgl.fragment._texture", "texture_span"), ("softgl.fragment._spans", "operations")}
_CHILD = "from softgl._warm import run; run({}, {}, {})      # softgl._warm"


def load_list(path=None):
    """[(module, attribute, argument types)] from ``path`` (default: SOFTGL_WARM_LIST, else
    the list shipped with softgl), or [] when it is missing or unreadable (another Numba's
    types, say)."""
    path = path or os.environ.get("SOFTGL_WARM_LIST") or LIST_PATH
    try:
        with open(path, "rb") as f:
            entries = pickle.load(f)
    except Exception:                                # noqa: BLE001 - no list: no helpers
        return []
    return [(e[0], e[1], e[2], bool(e[3]) if len(e) > 3 else False) for e in entries
            if isinstance(e, tuple) and len(e) in (3, 4)]


def _dispatcher(module, attr):
    try:
        d = getattr(importlib.import_module(module), attr)
    except Exception:                                # noqa: BLE001 - gone from the code
        return None
    return d if hasattr(d, "compile") and hasattr(d, "_cache") else None


def helpers_for(cpus):
    """How many helper processes a machine of ``cpus`` cores gets: the cores but one, at most
    three (more split a list of some thirty kernels for little)."""
    return max(1, min(3, (cpus or 2) - 1))


def maybe_start():
    """Start the helpers once per process, when the cache lacks kernels of the list (the first
    run after an install or an upgrade).  Never in a helper, nor with SOFTGL_NO_WARM set."""
    global _started
    if _started:
        return
    _started = True
    if os.environ.get("SOFTGL_NO_WARM") or os.environ.get(_CHILD_ENV):
        return
    entries = load_list()
    if not entries:
        return
    dispatchers = {(m, a): _dispatcher(m, a) for m, a, _, _ in entries}
    if not any(d is not None and _cache_is_cold(d) for d in dispatchers.values()):
        return
    if not _claim():
        return
    count = helpers_for(os.cpu_count())
    env = dict(os.environ, **{_CHILD_ENV: "1"})
    for part in range(count):
        try:
            subprocess.Popen([sys.executable, "-c", _CHILD.format(part, count, os.getpid())],
                             env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, close_fds=True)
        except OSError:                              # no interpreter to start: no helpers
            return


def _claim():
    """One set of helpers per cache directory at a time (several processes may start cold at
    once: a test suite, a batch's workers): a lock file naming the process that started them,
    taken over when that process is gone."""
    os.makedirs(CACHE_DIR, exist_ok=True)
    path = os.path.join(CACHE_DIR, ".warm-owner")
    for _ in range(2):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            try:
                with open(path) as f:
                    owner = int(f.read().strip() or 0)
                if owner > 0 and _alive(owner):
                    return False
                os.remove(path)                      # a dead owner's: take it over
            except (OSError, ValueError):
                return False
            continue
        except OSError:                              # a read-only cache: no helpers
            return False
        with os.fdopen(fd, "w") as f:
            f.write(str(os.getpid()))
        return True
    return False


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _end_with_parent(parent):
    """Linux: the kernel ends this process when its parent ends (PR_SET_PDEATHSIG); elsewhere
    the loop checks between kernels."""
    try:
        import ctypes
        import signal
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGTERM), 0, 0, 0)      # PR_SET_PDEATHSIG
    except Exception:                                    # noqa: BLE001 - not Linux
        pass
    if not _alive(parent):
        sys.exit(0)


def run(part, count, parent):
    """A helper: compile every count-th entry of the reversed list, starting at ``part``."""
    _end_with_parent(parent)
    try:
        os.nice(int(os.environ.get("SOFTGL_WARM_NICE", "10")))
    except (AttributeError, OSError):
        pass
    listed = load_list()
    first = [e for e in listed if e[3]] if part == 0 else []
    for module, attr, sig, _ in first + [e for e in listed if not e[3]][::-1][part::count]:
        if not _alive(parent):
            return
        d = _dispatcher(module, attr)
        try:
            if d is not None:
                d.compile(sig)         # (loads it instead when the cache has it by now)
        except Exception:              # noqa: BLE001 - a stale signature: the program compiles
            pass
