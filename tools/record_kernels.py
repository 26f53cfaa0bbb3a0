"""Write softgl/_warm_kernels.pkl: the kernels the lecture scene compiles on a first run, called
from Python, in the order it compiles them (the list softgl._warm's helper processes compile
from its other end), and before them those of softgl._warm.FIRST, compiled inside others.  Renders the scene in a new process with an empty kernel cache (20-30 s).

    python tools/record_kernels.py [--check]

``--check`` compares with the list on disk instead of writing it (exit status 1 when they
differ).  Run it after changing a kernel's arguments.
"""
import argparse
import os
import pickle
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

RECORD = r"""
import os, pickle, sys
sys.path.insert(0, {root!r})
from numba.core import event
depth = []
seen = []

import softgl._warm as warm
first = {{}}

class Listener(event.Listener):
    def on_start(self, ev):
        depth.append(ev.data["dispatcher"])
        if len(depth) == 1:
            seen.append((ev.data["dispatcher"], tuple(ev.data["args"])))
        else:
            first.setdefault(id(ev.data["dispatcher"]), (ev.data["dispatcher"],
                                                          tuple(ev.data["args"])))

    def on_end(self, ev):
        depth.pop()

event.register("numba:compile", Listener())
import softgl
from softgl import gl, glu
from softgl.demo import lecture_scene
ctx = softgl.Context(640, 480)
lecture_scene(gl, glu, 640, 480)
gl.glFinish()
names = {{}}
for name, mod in list(sys.modules.items()):
    if name.startswith("softgl"):
        for attr, value in list(vars(mod).items()):
            names.setdefault(id(value), (name, attr))
entries = []
for d, sig in list(first.values()):   # the FIRST kernels (compiled inside others), in order
    where = (d.py_func.__module__, d.py_func.__name__)
    if where in warm.FIRST and getattr(sys.modules[where[0]], where[1], None) is d:
        entries.append((where[0], where[1], sig, True))
for d, sig in seen:
    where = names.get(id(d))
    if where is None:
        print("not found at module level:", d, file=sys.stderr)
        continue
    if (where[0], where[1], sig, False) not in entries:
        entries.append((where[0], where[1], sig, False))
with open({out!r}, "wb") as f:
    pickle.dump(entries, f)
"""


def record():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "list.pkl")
        env = dict(os.environ, SOFTGL_CACHE_DIR=os.path.join(tmp, "cache"), SOFTGL_NO_WARM="1",
                   SOFTGL_QUIET="1")
        subprocess.run([sys.executable, "-c", RECORD.format(root=ROOT, out=out)], env=env,
                       check=True)
        with open(out, "rb") as f:
            return pickle.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    from softgl import _warm
    entries = record()
    if a.check:
        same = entries == _warm.load_list()
        print("the list is current" if same else "the list differs: run tools/record_kernels.py")
        sys.exit(0 if same else 1)
    with open(_warm.LIST_PATH, "wb") as f:
        pickle.dump(entries, f)
    for m, attr, sig, first in entries:
        print(f"{m}.{attr}  ({len(sig)} arguments){'  first' if first else ''}")
    print(f"{len(entries)} kernels -> {os.path.relpath(_warm.LIST_PATH, ROOT)}")


if __name__ == "__main__":
    main()
