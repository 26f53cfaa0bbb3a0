"""softgl._jit: the functions only kernels call are compiled for kernels alone (no Python or C
wrappers, one copy per type signature, not per constant value), and still answer Python."""
import numpy as np

from softgl._jit import _CalledFromKernels, helper, kernel, span_call


@helper
def _scaled(x, k):
    return x * k + 1


@span_call
def _fill(out, v):
    for i in range(out.shape[0]):
        out[i] = v


@kernel
def _uses_them(out):
    _fill(out, 7)
    return _scaled(2, 0) + _scaled(2, 1) + _scaled(2, 2) + _scaled(2.5, 3)


def test_a_kernel_compiles_a_helper_once_per_type_signature_not_per_constant():
    out = np.zeros(3, np.int64)
    assert _uses_them(out) == 1 + 3 + 5 + 8.5
    assert np.array_equal(out, [7, 7, 7])
    assert isinstance(_scaled, _CalledFromKernels) and isinstance(_fill, _CalledFromKernels)
    # (the constants 0, 1, 2 and 3 would otherwise give four literal signatures)
    assert sorted(str(sig) for sig in _scaled.signatures) == ["(float64, int64)",
                                                             "(int64, int64)"]
    assert len(_fill.signatures) == 1


def test_a_helper_called_from_python_runs_its_twin_and_gives_the_kernels_result():
    before = list(_scaled.signatures)
    assert _scaled(4, 5) == 21
    assert _scaled(0.5, 2) == 2.0
    out = np.zeros(2, np.int64)
    _fill(out, -3)
    assert np.array_equal(out, [-3, -3])
    # the calls compiled the twin (with the entry points Python needs), not the kernels' copy
    assert list(_scaled.signatures) == before
    assert _scaled._from_python.py_func.__qualname__ == "_scaled_from_python"
