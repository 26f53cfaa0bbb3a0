"""Render many images at once: over all the cores of this machine, or on a Dask cluster.

    from softgl import batch
    from softgl.gl import *

    def frame(angle):                      # draws into the current context
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        ...
    images = batch.render(frame, range(0, 360, 5), size=(640, 480))   # (H, W, 4) uint8 each

``fn(item)`` runs in a worker with a fresh current context of ``size`` (default GL state, no
display lists, buffers of zeros: nothing leaks from one item to the next).  It returns None
(the context's image comes back) or a path (the image is written there, as PNG or whatever
Pillow makes of the suffix, under a temporary name renamed when complete, and the path comes
back: a batch of thousands need not hold its images in memory).

``executor``: any ``concurrent.futures.Executor`` (a thread pool works too: contexts are per
thread), a Dask ``distributed.Client`` (its ``get_executor()`` is used) or the executor it gives.
The default is a process pool with a worker per core, started with ``spawn`` (no fork of a
process that runs threads) and each worker's draws kept to one thread (SOFTGL_THREADS=1), since
the workers already fill the cores.  A worker process lives for the whole batch, so softgl's
compiled kernels are loaded once per worker, not per item.  ``fn`` travels by cloudpickle, so a
function defined in a notebook or a lambda works in worker processes too.

A failing item is reported on stderr as it fails (its index and the exception) and the others go
on; at the end ``BatchError`` carries every failing index with its traceback, and the results of
the others (``.results``, None where an item failed).
"""
import concurrent.futures as cf
import multiprocessing
import os
import sys
import tempfile
import threading
import traceback

import cloudpickle
from PIL import Image
from tqdm.auto import tqdm

from . import Context

__all__ = ["render", "BatchError", "default_executor"]


class BatchError(RuntimeError):
    """Some items failed.  ``failures``: {index: traceback text}; ``results``: the list render
    would have returned, with None at the failed indices."""

    def __init__(self, failures, results):
        self.failures = dict(sorted(failures.items()))
        self.results = results
        n = len(self.failures)
        details = "\n".join(f"--- item {i} ---\n{tb.rstrip()}" for i, tb in self.failures.items())
        super().__init__(f"{n} of {len(results)} item{'s' * (len(results) != 1)} failed"
                         f" (indices {', '.join(map(str, self.failures))}); the other results"
                         f" are in .results\n{details}")


# --- the worker side --------------------------------------------------------------------------

_worker = threading.local()         # per worker thread: the functions it has unpickled


def _init_pool_worker():
    # the pool already has a process per core: one thread per process's draws
    os.environ.setdefault("SOFTGL_THREADS", "1")


def _function(payload):
    cache = getattr(_worker, "functions", None)
    if cache is None:
        cache = _worker.functions = {}
    fn = cache.get(payload)
    if fn is None:
        fn = cache[payload] = cloudpickle.loads(payload)
    return fn


def _render_item(payload, index, item, width, height):
    """Run one item in a worker: (True, image or path) or (False, traceback text)."""
    try:
        fn = _function(payload)
        ctx = Context(width, height)                 # fresh, and current in this thread
        target = fn(item)
        ctx.make_current()
        image = ctx.image()
        if target is None:
            return True, image
        if not isinstance(target, (str, os.PathLike)):
            raise TypeError(f"fn must return None (to get the image back) or a path to write"
                            f" the image to, not {type(target).__name__}")
        return True, _write(image, os.fspath(target))
    except BaseException:                            # noqa: B902 - reported, never lost
        return False, traceback.format_exc()


def _write(image, path):
    """Write under a temporary name beside ``path``, then rename: never a half-written file."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    stem, suffix = os.path.splitext(os.path.basename(path))
    fd, partial = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".part{suffix or '.png'}",
                                   dir=folder)
    os.close(fd)
    try:
        pil = Image.fromarray(image, "RGBA")
        if suffix.lower() in (".jpg", ".jpeg", ".bmp"):      # formats without alpha
            pil = pil.convert("RGB")
        pil.save(partial)                                    # the format from the suffix
        os.replace(partial, path)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    return path


# --- the caller's side ------------------------------------------------------------------------

def default_executor(workers=None):
    """A process pool with ``workers`` processes (default: one per core this process may use)."""
    if workers is None:
        workers = _cores()
    return cf.ProcessPoolExecutor(max_workers=max(1, workers),
                                  mp_context=multiprocessing.get_context("spawn"),
                                  initializer=_init_pool_worker)


def _is_dask_client(obj):
    cls = type(obj)
    return cls.__name__ == "Client" and cls.__module__.startswith("distributed") and \
        hasattr(obj, "get_executor")


def _as_executor(executor):
    if _is_dask_client(executor):
        return executor.get_executor(pure=False)     # every item runs, even two equal ones
    if isinstance(executor, cf.Executor):
        return executor
    raise TypeError("executor must be a concurrent.futures.Executor or a dask distributed.Client,"
                    f" not {type(executor).__name__}")


def _check_size(size):
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise TypeError(f"size must be (width, height), got {size!r}") from None
    if width < 1 or height < 1:
        raise ValueError(f"size must be at least 1x1, got {width}x{height}")
    return width, height


def render(fn, items, size=(640, 480), executor=None, progress=True):
    """``fn(item)`` for every item, each with a fresh current context of ``size``; returns the
    images (H, W, 4 uint8, top row first), or the paths fn returned, in the order of ``items``.
    Raises BatchError when items failed (after every item has run)."""
    items = list(items)
    width, height = _check_size(size)
    payload = cloudpickle.dumps(fn)
    if not items:
        return []
    own = executor is None
    pool = default_executor(min(len(items), _cores())) if own else _as_executor(executor)
    results, failures = [None] * len(items), {}
    futures = {}
    try:
        for i, item in enumerate(items):
            futures[pool.submit(_render_item, payload, i, item, width, height)] = i
        with tqdm(total=len(items), desc="softgl batch", unit="image", disable=not progress,
                  file=sys.stderr) as bar:
            for future in cf.as_completed(futures):
                i = futures[future]
                try:
                    ok, value = future.result()
                except BaseException as e:           # the worker died, or the item never ran
                    if isinstance(e, KeyboardInterrupt):
                        raise
                    ok, value = False, "".join(traceback.format_exception(e))
                if ok:
                    results[i] = value
                else:
                    failures[i] = value
                    last = value.strip().splitlines()[-1] if value.strip() else "failed"
                    bar.write(f"softgl.batch: item {i} failed: {last}", file=sys.stderr)
                bar.update()
    except BaseException:
        for future in futures:
            future.cancel()
        raise
    finally:
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    if failures:
        raise BatchError(failures, results)
    return results


def _cores():
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else \
        (os.cpu_count() or 1)
