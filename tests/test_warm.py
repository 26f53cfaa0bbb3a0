"""The first run's helper processes (softgl._warm): the shipped list names the kernels and
signatures the lecture scene compiles, a cold context starts the helpers (once per cache, never
with SOFTGL_NO_WARM), a helper compiles its entries into the cache, and ends with its parent."""
import os
import pickle
import subprocess
import sys
import time

import softgl
from softgl import _warm, gl, glu
from softgl.demo import lecture_scene

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_the_list_is_what_the_lecture_scene_compiles():
    entries = _warm.load_list()
    assert len(entries) >= 5
    names = {(m, a) for m, a, _, _ in entries}
    assert ("softgl.raster._kernels", "draw_triangles") in names
    assert ("softgl.raster._kernels", "draw_triangles_textured") in names
    softgl.Context(64, 48)
    lecture_scene(gl, glu, 64, 48)
    gl.glFinish()
    assert {(m, a) for m, a, _, first in entries if first} == _warm.FIRST
    for module, attr, sig, first in entries:
        d = _warm._dispatcher(module, attr)
        assert d is not None, f"{module}.{attr} is not a kernel any more: run tools/record_kernels.py"
        if first:      # compiled inside another kernel (loaded whole from the cache): as a call
            d.compile(sig)
        assert tuple(sig) in d.overloads, \
            f"{module}.{attr} is called with other argument types now: run tools/record_kernels.py"


def test_helpers_for_the_cores():
    assert [_warm.helpers_for(n) for n in (None, 1, 2, 4, 16)] == [1, 1, 1, 3, 3]


def _child(code, cache, **env):
    e = dict(os.environ, SOFTGL_CACHE_DIR=str(cache), SOFTGL_QUIET="1", **env)
    e.pop("SOFTGL_NO_WARM", None)
    e.update(env)
    return subprocess.Popen([sys.executable, "-c", code], env=e, cwd=ROOT,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)


def _is_helper(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return b"softgl._warm" in f.read()
    except OSError:
        return False


def _helpers_of(pid):
    """The helper processes whose parent is ``pid`` (from /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit() and _is_helper(entry):
            try:
                with open(f"/proc/{entry}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                continue
            if ppid == pid:
                found.append(int(entry))
    return found


def _wait(cond, seconds=30):
    end = time.time() + seconds
    while time.time() < end:
        if cond():
            return True
        time.sleep(0.1)
    return False


HOLD = "import softgl, sys; softgl.Context(8, 8); print('ready', flush=True); sys.stdin.read()"


def test_a_cold_context_starts_a_helper_that_ends_with_it(tmp_path):
    p = _child(HOLD, tmp_path)
    try:
        assert p.stdout.readline().strip() == "ready"
        assert _wait(lambda: _helpers_of(p.pid)), "no helper started"
        helpers = _helpers_of(p.pid)
        owner = [f for f in tmp_path.rglob(".warm-owner")]
        assert owner and owner[0].read_text() == str(p.pid)
        # a second cold process on the same cache starts none
        q = _child(HOLD, tmp_path)
        try:
            assert q.stdout.readline().strip() == "ready"
            time.sleep(1.0)
            assert _helpers_of(q.pid) == []
        finally:
            q.kill()
            q.wait()
    finally:
        p.kill()
        p.wait()
    assert _wait(lambda: not any(_is_helper(h) for h in helpers)), "a helper outlived its parent"


def test_no_helper_with_softgl_no_warm(tmp_path):
    p = _child(HOLD, tmp_path, SOFTGL_NO_WARM="1")
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(1.0)
        assert _helpers_of(p.pid) == []
    finally:
        p.kill()
        p.wait()


def test_a_helper_compiles_its_entries_into_the_cache(tmp_path):
    from numba import types
    listed = tmp_path / "list.pkl"          # one small kernel, a float argument
    listed.write_bytes(pickle.dumps([("softgl.fragment._kernels", "unorm8", (types.float64,),
                                      False)]))
    cache = tmp_path / "cache"
    env = dict(os.environ, SOFTGL_CACHE_DIR=str(cache), SOFTGL_WARM_LIST=str(listed),
               SOFTGL_WARM_CHILD="1")
    subprocess.run([sys.executable, "-c", _warm._CHILD.format(0, 1, os.getpid())], env=env,
                   cwd=ROOT, check=True, timeout=300)
    index = [f.name for f in cache.rglob("*.nbi")]
    assert any(".unorm8-" in name for name in index), index
    # and the kernel then loads from the cache in a new process, without compiling
    code = ("import softgl, numpy as np; from softgl.fragment import _kernels as k; "
            "from numba.core import event; seen = []; "
            "event.register('numba:compile', type('L', (event.Listener,), "
            "{'on_start': lambda s, e: seen.append(1), 'on_end': lambda s, e: None})()); "
            "k.unorm8(0.5); print(len(seen))")
    out = subprocess.run([sys.executable, "-c", code], env=dict(env, SOFTGL_NO_WARM="1"),
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.stdout.strip() == "0", out.stderr
