"""Differential tests: every registered scene on Mesa (llvmpipe via OSMesa) and on softgl."""
import os

import pytest

from tests import reference
from tests.scenes import SCENES

OUT = os.path.join(os.path.dirname(__file__), "..", "test-output")


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(name, mesa):
    fn = SCENES[name]
    w, h = fn.size
    ref = reference.render_mesa(fn, w, h)
    out = reference.render_softgl(fn, w, h)
    ok, frac, mean = reference.compare(ref, out)
    if not ok:
        paths = reference.save_diff(os.path.join(OUT, name), ref, out)
        pytest.fail(f"{name}: {frac:.3%} of pixels differ by more than 2/255 (limit 0.5%), mean "
                    f"difference {mean:.3f}/255 (limit 0.5); images: {', '.join(paths)}")
    assert (ref[..., :3] != ref[0, 0, :3]).any(), f"{name}: the reference image is blank"
