"""A couple of hundred random GL call sequences (make fuzz runs 100,000); see tests/fuzz.py."""
import os

from tests.fuzz import make_test

test_random_call_sequences = make_test(int(os.environ.get("SOFTGL_FUZZ_CASES", "400")))
