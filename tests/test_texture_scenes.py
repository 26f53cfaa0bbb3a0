"""Differential tests of texture mapping (issue 12): every scene of tests/scenes/texture.py on
Mesa (llvmpipe via OSMesa) and on softgl, by the project's criterion; plus what a textured
draw must not do to untextured ones."""
import os

import numpy as np
import pytest

from tests import reference
from tests.scenes.texture import TEXTURE_SCENES

OUT = os.path.join(os.path.dirname(__file__), "..", "test-output")


@pytest.mark.parametrize("name", sorted(TEXTURE_SCENES))
def test_texture_scene_matches_mesa(name, mesa):
    reference.check_scene(name, TEXTURE_SCENES[name], OUT)


def test_texturing_changes_the_image():
    """Each scene drawn with GL_TEXTURE_1D/2D never enabled must differ from the scene: the
    comparisons above cannot pass on untextured pixels."""
    import softgl
    from softgl import gl, glu

    for name in ("tex_nearest_repeat_floor", "tex_env_formats", "tex_mipmap_filters_floor"):
        fn = TEXTURE_SCENES[name]
        w, h = fn.size
        textured = reference.render_softgl(fn, w, h)
        softgl.Context(w, h)
        enable = gl.glEnable

        def no_textures(cap):
            if cap not in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D):
                enable(cap)
        gl.glEnable = no_textures
        try:
            fn(gl, glu, w, h)
        finally:
            gl.glEnable = enable
        plain = np.frombuffer(gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
                              np.uint8).reshape(h, w, 4)
        frac = (np.abs(plain[..., :3].astype(int) - textured[..., :3]).max(-1) > 2).mean()
        assert frac > 0.2, f"{name}: only {frac:.1%} of pixels change with textures"
