"""softgl.batch: images in order from a process pool, a thread pool and a Dask LocalCluster; fresh
state per item; failures reported with their index and traceback, the other results kept."""
import concurrent.futures as cf
import os

import distributed
import numpy as np
import pytest
from PIL import Image

import softgl
from softgl import batch, gl, glu
from softgl.glut import glutSolidTorus

SIZE = (64, 48)


def frame(angle):
    """A lit torus turned by ``angle``: every angle gives a different image."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(40, SIZE[0] / SIZE[1], 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    glu.gluLookAt(0, 1, 4, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glRotatef(angle, 1, 0.3, 0)
    glutSolidTorus(0.3, 0.9, 12, 24)


def here_and_now(items):
    """The reference: each item drawn in this process on a fresh context."""
    out = []
    for item in items:
        ctx = softgl.Context(*SIZE)
        frame(item)
        out.append(ctx.image())
    return out


def fails_on_three(angle):
    if angle == 3 * 15:
        raise ValueError(f"no frame at {angle} degrees")
    frame(angle)


def expects_a_fresh_context(item):
    # an earlier item in the same worker left lighting on and a display list behind
    assert not gl.glIsEnabled(gl.GL_LIGHTING), "state leaked from an earlier item"
    assert not gl.glIsList(1), "a display list leaked from an earlier item"
    assert softgl.current_context().image().max() == 0, "pixels leaked from an earlier item"
    frame(item)
    gl.glNewList(gl.glGenLists(1), gl.GL_COMPILE)
    gl.glEndList()


def to_file(folder):
    def write(angle):
        frame(angle)
        return os.path.join(folder, f"{angle:03d}-{os.getpid()}.png")
    return write


ANGLES = [15 * i for i in range(8)]


@pytest.fixture(scope="module")
def expected():
    return here_and_now(ANGLES)


def assert_same(images, expected):
    assert len(images) == len(expected)
    for i, (a, b) in enumerate(zip(images, expected)):
        assert a.shape == (SIZE[1], SIZE[0], 4) and a.dtype == np.uint8
        np.testing.assert_array_equal(a, b, err_msg=f"item {i}")
    assert not np.array_equal(expected[0], expected[1])     # the items differ: order is checked


def test_default_pool_returns_the_images_in_order(expected):
    assert_same(batch.render(frame, ANGLES, size=SIZE, progress=False), expected)


def test_a_lambda_and_a_thread_pool_work_too(expected):
    with cf.ThreadPoolExecutor(2) as pool:
        images = batch.render(lambda a: frame(a), ANGLES, size=SIZE, executor=pool,
                              progress=False)
    assert_same(images, expected)


def test_every_item_gets_a_fresh_context_in_a_reused_worker():
    with cf.ProcessPoolExecutor(1) as pool:          # one worker runs all four items
        images = batch.render(expects_a_fresh_context, [0, 30, 60, 90], size=SIZE,
                              executor=pool, progress=False)
    assert len(images) == 4


def test_a_failing_item_is_reported_with_index_and_traceback_and_the_rest_kept(expected, capfd):
    with pytest.raises(batch.BatchError) as info:
        batch.render(fails_on_three, ANGLES, size=SIZE)
    err = info.value
    assert list(err.failures) == [3]
    tb = err.failures[3]
    assert "Traceback" in tb and "in fails_on_three" in tb
    assert "ValueError: no frame at 45 degrees" in tb
    assert "1 of 8 items failed (indices 3)" in str(err) and tb.strip() in str(err)
    assert err.results[3] is None
    assert_same([r for i, r in enumerate(err.results) if i != 3],
                [e for i, e in enumerate(expected) if i != 3])
    stderr = capfd.readouterr().err
    assert "softgl.batch: item 3 failed: ValueError: no frame at 45 degrees" in stderr
    assert "8/8" in stderr                                      # the tqdm bar ran to the end


def test_fn_returning_a_path_writes_the_image_there(tmp_path, expected):
    paths = batch.render(to_file(str(tmp_path)), ANGLES, size=SIZE, progress=False)
    assert [os.path.basename(p)[:3] for p in paths] == [f"{a:03d}" for a in ANGLES]
    for p, e in zip(paths, expected):
        with Image.open(p) as im:
            np.testing.assert_array_equal(np.asarray(im), e)
    pids = {os.path.basename(p)[4:-4] for p in paths}
    assert 1 <= len(pids) <= os.cpu_count()                    # workers are reused across items
    assert sorted(os.listdir(tmp_path)) == sorted(os.path.basename(p) for p in paths)


def test_bad_arguments_are_clear():
    with pytest.raises(TypeError, match="executor must be"):
        batch.render(frame, [1], executor="four cores")
    with pytest.raises(ValueError, match="at least 1x1"):
        batch.render(frame, [1], size=(0, 10))
    assert batch.render(frame, [], size=SIZE) == []


@pytest.fixture(scope="module")
def dask_client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, host="127.0.0.1") as cluster, \
            distributed.Client(cluster) as client:
        yield client


def test_dask_client_directly_and_through_its_executor(dask_client, expected):
    assert_same(batch.render(frame, ANGLES, size=SIZE, executor=dask_client, progress=False),
                expected)
    workers = dask_client.run(os.getpid)
    assert len(set(workers.values())) == 2 and os.getpid() not in workers.values()
    with dask_client.get_executor() as executor:
        assert_same(batch.render(frame, ANGLES[:3], size=SIZE, executor=executor,
                                 progress=False), expected[:3])


def test_dask_failure_keeps_the_others(dask_client):
    with pytest.raises(batch.BatchError) as info:
        batch.render(fails_on_three, ANGLES, size=SIZE, executor=dask_client, progress=False)
    assert list(info.value.failures) == [3]
    assert "ValueError: no frame at 45 degrees" in info.value.failures[3]
    assert sum(r is not None for r in info.value.results) == 7
