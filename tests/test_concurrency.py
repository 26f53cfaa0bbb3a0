"""Threads and processes: each thread its own current context; pools with fork and spawn."""
import multiprocessing as mp
import threading

import numpy as np
import pytest

import softgl
from softgl import gl, glu
from benchmarks import scenes


def render(seed, w=160, h=120):
    """A lit sphere scene that uses the parallel kernels (enough triangles per draw)."""
    ctx = softgl.Context(w, h)
    gl.glClearColor(0.1 * seed, 0, 0, 1)
    scenes.sphere_vga(gl, glu, w, h)
    gl.glRotatef(10 * seed, 0, 1, 0)
    scenes.sphere_vga(gl, glu, w, h)
    return ctx.image()


def test_threads_rendering_at_once_match_sequential_renders():
    expected = [render(i) for i in range(4)]
    results = [None] * 4
    errors = []
    barrier = threading.Barrier(4)

    def work(i):
        try:
            barrier.wait()
            for _ in range(3):
                results[i] = render(i)
        except Exception as e:            # noqa: BLE001 - reported below
            errors.append(e)
    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not errors, errors
    for i in range(4):
        np.testing.assert_array_equal(results[i], expected[i])


def _child(seed):
    return render(seed).sum(dtype=np.int64)


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_process_pools_render(method):
    if method not in mp.get_all_start_methods():
        pytest.skip(f"{method} not available here")
    expected = [int(render(i).sum(dtype=np.int64)) for i in range(3)]   # the parent renders first
    with mp.get_context(method).Pool(2) as pool:
        got = pool.map(_child, range(3), chunksize=1)
    assert [int(g) for g in got] == expected
