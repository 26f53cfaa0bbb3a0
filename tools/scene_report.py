"""Print the differential figures (bad-pixel fraction, mean difference) of every scene."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

from tests import reference  # noqa: E402
from tests.scenes import SCENES  # noqa: E402

for name in sorted(SCENES):
    fn = SCENES[name]
    ref = reference.render_mesa(fn, *fn.size)
    out = reference.render_softgl(fn, *fn.size)
    ok, frac, mean = reference.compare(ref, out)
    exact = float((ref[..., :3] == out[..., :3]).all(axis=-1).mean())
    print(f"{name:32s} {'ok  ' if ok else 'FAIL'} bad {frac:7.3%}  mean {mean:6.3f}/255  exact {exact:7.2%}")
