"""Differential tests: every registered scene on Mesa (llvmpipe via OSMesa) and on softgl."""
import os

import pytest

from tests import reference
from tests.scenes import SCENES

OUT = os.path.join(os.path.dirname(__file__), "..", "test-output")


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(name, mesa):
    reference.check_scene(name, SCENES[name], OUT)
