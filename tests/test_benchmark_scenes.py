"""The benchmark loads draw the same picture on softgl and Mesa (at a small size), so that the
speed suite compares equal work; and the tight per-fragment reference program draws what the
general one draws."""
import pytest

from benchmarks import scenes, tight_phong
from tests import reference

W, H = 320, 180


@pytest.mark.parametrize("name", ["many_draws", "fill_1080p", "shadows_720p", "clear_1080p",
                                  "textured_720p",
                                  "sphere_vga", "immediate"])
def test_benchmark_scene_matches_mesa(name, mesa):
    fn = getattr(scenes, name)
    ref = reference.render_mesa(fn, W, H)
    out = reference.render_softgl(fn, W, H)
    ok, frac, mean = reference.compare(ref, out)
    assert ok, f"{name}: {frac:.3%} of pixels off, mean {mean:.3f}/255"
    if name != "clear_1080p":
        assert (ref[..., :3] != ref[0, 0, :3]).any(), f"{name}: the reference is blank"


def test_the_tight_phong_program_draws_what_the_general_one_draws(mesa):
    def tight(gl, glu, w, h):
        scenes.phong_720p(gl, glu, w, h, per_fragment=tight_phong.per_fragment)

    def general(gl, glu, w, h):
        scenes.phong_720p(gl, glu, w, h, per_fragment=reference.per_fragment)
    a, b = reference.render_mesa(tight, W, H), reference.render_mesa(general, W, H)
    ok, frac, mean = reference.compare(a, b)
    assert ok and frac == 0.0, (frac, mean)
    assert (a[..., :3] != a[0, 0, :3]).any()
