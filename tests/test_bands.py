"""The band threads' scheduler (softgl.raster.bands, softgl._parallel.BandPool): launches handed
on run in parts - a part per thread or per fine band, or whole - each part after every earlier
part on its rows, taken by whichever band thread is free or by the thread waiting for them; no
more threads run parts than SOFTGL_THREADS (one fewer while nobody waits); and the pixels of
split launches are those of one thread."""
import threading
import time

import numpy as np
import pytest

import softgl
from softgl import gl
from softgl.raster import bands, triangles


class _Ctx:
    inflight = None


def _fine_bands_of(part, parts, fine):
    return [k for k in range(fine) if k % parts == part]


def test_each_fine_band_sees_its_parts_in_launch_order_and_never_two_at_once(monkeypatch):
    monkeypatch.setenv("SOFTGL_THREADS", "2")
    fine = bands.fine_bands()
    assert fine == 2 * bands.FINE
    log = []
    lock = threading.Lock()

    def kernel(launch, delay, part, parts):
        t0 = time.perf_counter()
        time.sleep(delay)
        with lock:
            log.append((launch, part, parts, t0, time.perf_counter(), threading.get_ident()))

    ctx = _Ctx()
    rng = np.random.default_rng(5)
    plan = [(i, [1, 2, fine][int(rng.integers(3))]) for i in range(24)]
    for launch, parts in plan:
        # (uneven parts, so that the free thread takes the next one out of band order)
        delays = [0.004 * float(rng.random()) for _ in range(parts)]
        bands.behind(ctx, lambda launch, part, parts, d=delays: kernel(launch, d[part], part,
                                                                      parts),
                     (launch,), parts, run=lambda k, a, part, parts: k(*a, part, parts))
    ctx.inflight.result()
    me = threading.get_ident()
    assert len(log) == sum(p for _, p in plan)
    for k in range(fine):
        runs = sorted((t0, t1, launch) for launch, part, parts, t0, t1, _ in log
                      if k in _fine_bands_of(part, parts, fine))
        assert [launch for _, _, launch in runs] == [i for i, _ in plan]     # launch order
        assert all(a[1] <= b[0] for a, b in zip(runs, runs[1:]))            # one at a time
    threads = {thread for *_, thread in log}
    assert len(threads) == 2 and me in threads    # the band thread, and this one while waiting


def test_no_more_threads_run_parts_than_softgl_threads_and_one_fewer_while_none_waits():
    from softgl._parallel import BandPool
    pool = BandPool(2)                              # (SOFTGL_THREADS=3)
    lock = threading.Lock()
    running, peaks, threads = [0], [], set()

    def part(delay):
        with lock:
            running[0] += 1
            peaks.append(running[0])
            threads.add(threading.get_ident())
        time.sleep(delay)
        with lock:
            running[0] -= 1

    parts = [pool.submit(part, (0.01,)) for _ in range(12)]
    time.sleep(0.08)                                # nobody waits: the two workers alone
    assert max(peaks) == 2 and threading.get_ident() not in threads
    parts.append(pool.submit(part, (0.01,)))
    parts += [pool.submit(part, (0.01,)) for _ in range(12)]
    parts[-1].result()                              # this thread helps while it waits
    pool.drain()
    assert all(p.done for p in parts) and len(peaks) == 25
    assert max(peaks) <= 3 and threading.get_ident() in threads


def test_a_part_runs_after_those_before_it_and_a_waiting_thread_runs_the_ready_ones():
    from softgl._parallel import BandPool
    pool = BandPool(1)
    order = []
    started, release = threading.Event(), threading.Event()

    def blocker():
        started.set()
        release.wait(10)
        order.append("first")

    first = pool.submit(blocker, ())
    assert started.wait(10)                         # (the worker has it)
    after = pool.submit(lambda: order.append("after"), (), before=(first,))
    free = pool.submit(lambda: order.append(("free", threading.get_ident())), ())
    free.result()               # "after" waits for "first": this thread runs "free" past it
    assert order == [("free", threading.get_ident())] and not after.done
    release.set()
    after.result()
    assert order[1:] == ["first", "after"]
    failed = pool.submit(lambda: 1 / 0, ())
    dependent = pool.submit(lambda: order.append("ran"), (), before=(failed,))
    with pytest.raises(ZeroDivisionError):
        dependent.result()                          # (the failure of the part it waited for)
    assert "ran" not in order


def test_a_failing_part_fails_the_wait_and_those_after_it_on_its_rows(monkeypatch):
    monkeypatch.setenv("SOFTGL_THREADS", "2")
    ran = []

    def run(kernel, args, part, parts):
        if args[0] == 0 and part == 1:
            raise RuntimeError("part 1 of launch 0")
        ran.append((args[0], part, parts))

    ctx = _Ctx()
    bands.behind(ctx, None, (0,), 2, run=run)
    bands.behind(ctx, None, (1,), 2, run=run)
    with pytest.raises(RuntimeError, match="part 1 of launch 0"):
        ctx.inflight.result()
    assert (0, 0, 2) in ran and (1, 0, 2) in ran and (1, 1, 2) not in ran


def test_handed_parts_splits_large_triangles_per_fine_band(monkeypatch):
    monkeypatch.setenv("SOFTGL_THREADS", "2")
    fine = bands.fine_bands()
    assert triangles.handed_parts(False, 2, 10 ** 6) == 1
    assert triangles.handed_parts(True, 2, 10 ** 6) == fine            # a floor
    assert triangles.handed_parts(True, 3072, 53_000) == 2             # a GLU sphere
    assert triangles.handed_parts(True, 40, 20_000) == 2               # a gear at 300x300


def _big_and_small(threads, monkeypatch):
    """Large blended triangles, small ones over them, then large ones again (a part per fine
    band and a part per thread, interleaved on the same rows)."""
    monkeypatch.setenv("SOFTGL_THREADS", str(threads))
    handed = []
    real = triangles.behind

    def behind(ctx, kernel, args, parts, run=None):
        handed.append(parts)
        real(ctx, kernel, args, parts, run)

    monkeypatch.setattr(triangles, "behind", behind)
    ctx = softgl.Context(320, 240)
    gl.glClearColor(0.2, 0.1, 0.3, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    rng = np.random.default_rng(3)
    for layer in range(6):
        # (another blend function each layer: a launch of its own, handed on as the next comes)
        gl.glBlendFunc(gl.GL_SRC_ALPHA if layer % 2 else gl.GL_ONE, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glBegin(gl.GL_TRIANGLES)
        if layer % 2 == 0:                           # two large triangles
            for _ in range(2):
                for _ in range(3):
                    gl.glColor4f(*rng.random(3), 0.6)
                    gl.glVertex2f(*(rng.random(2) * 2.4 - 1.2))
        else:                                        # many small ones
            for _ in range(5000):
                x, y = rng.random(2) * 2 - 1
                gl.glColor4f(*rng.random(3), 0.5)
                for dx, dy in ((0, 0), (0.05, 0), (0, 0.05)):
                    gl.glVertex2f(x + dx, y + dy)
        gl.glEnd()
    image = ctx.image().copy()
    del ctx
    return image, handed


def test_split_launches_give_the_pixels_of_one_thread(monkeypatch):
    one, _ = _big_and_small(1, monkeypatch)
    two, handed = _big_and_small(2, monkeypatch)
    assert bands.fine_bands() in handed and 2 in handed            # both kinds of split
    assert (one[..., :3] != one[0, 0, :3]).any(axis=2).mean() > 0.5       # a drawn picture
    np.testing.assert_array_equal(one, two)


def test_starting_band_threads_lowers_the_switch_interval_unless_the_program_set_a_lower_one():
    import sys
    from softgl import _parallel
    saved = sys.getswitchinterval()
    try:
        sys.setswitchinterval(0.005)
        _parallel.BandPool(1).submit(int, ()).result()
        assert sys.getswitchinterval() == pytest.approx(_parallel.SWITCH_S)
        sys.setswitchinterval(_parallel.SWITCH_S / 2)
        _parallel.BandPool(1).submit(int, ()).result()
        assert sys.getswitchinterval() == pytest.approx(_parallel.SWITCH_S / 2)
    finally:
        sys.setswitchinterval(saved)
