"""A couple of hundred random GL call sequences (make fuzz runs 100,000); see tests/fuzz.py."""
import os

from tests.fuzz import make_test

test_random_call_sequences = make_test(int(os.environ.get("SOFTGL_FUZZ_CASES", "400")))


def test_regression_nan_vertex_then_state_call_inside_begin():
    """Found by the fuzz suite (a checker bug, kept as a case): glBegin, a NaN vertex, then a
    state call inside glBegin/glEnd - GL_INVALID_OPERATION, nothing else changes, nothing drawn."""
    import math
    from tests.fuzz import run_sequence
    from softgl import gl
    run_sequence([("glBegin", (gl.GL_POINTS,)), ("glVertex2f", (math.nan, math.nan)),
                  ("glEnable", (0,)), ("glEnd", ())])
