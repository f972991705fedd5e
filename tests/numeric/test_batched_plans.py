"""The batched short path: checks remembered per call shape still hold on every call.

``quatlearn._batched.apply`` checks a call shape once and calls the compiled kernel
directly afterwards; these tests repeat calls of one shape with bad values, other
layouts and other dtypes to show that nothing checked on the first call is skipped later.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import quatlearn as ql
from quatlearn import _backend, _batched

RNG = np.random.default_rng(7)


def _unit(n: int, dtype=np.float64) -> np.ndarray:
    q = RNG.standard_normal((n, 4))
    return (q / np.linalg.norm(q, axis=-1, keepdims=True)).astype(dtype)


@pytest.fixture(autouse=True)
def _numba():
    if _backend.name() != "numba":
        pytest.skip("the short path is numba's")


def test_a_repeated_call_shape_still_refuses_nan_and_zero_rows():
    p, q = _unit(5), _unit(5)
    good = ql.multiply(p, q)
    assert np.array_equal(ql.multiply(p, q), good)  # the plan is remembered now
    p[3, 2] = math.nan
    with pytest.raises(ValueError, match=r"^multiply\(\): p must be finite \(no inf or NaN\); p\[3\] is"):
        ql.multiply(p, q)
    ql.inverse(q)
    q[1] = 0
    with pytest.raises(ValueError, match=r"^inverse\(\): q must be non-zero; q\[1\] is zero"):
        ql.inverse(q)


def test_the_same_shapes_in_other_layouts_and_dtypes_give_the_same_results():
    p, q = _unit(6), _unit(6)
    want = ql.multiply(p, q)
    readonly = p.copy()
    readonly.flags.writeable = False
    assert np.array_equal(ql.multiply(readonly, q), want)
    assert np.array_equal(ql.multiply(np.asfortranarray(p), q), want)
    assert np.array_equal(ql.multiply(p[::-1], q[::-1]), want[::-1])
    single = ql.multiply(p.astype(np.float32), q.astype(np.float32))
    assert single.dtype == np.float32
    np.testing.assert_allclose(single, want, atol=1e-6)
    assert ql.multiply(p.astype(np.float32), q).dtype == np.float64  # mixed: float64


def test_out_is_checked_on_every_call():
    p, q = _unit(4), _unit(4)
    out = np.empty((4, 4))
    assert ql.multiply(p, q, out=out) is out
    with pytest.raises(ValueError, match=r"out must be an ndarray of shape \(4, 4\) and dtype float64"):
        ql.multiply(p, q, out=np.empty((4, 4), np.float32))
    readonly = np.empty((4, 4))
    readonly.flags.writeable = False
    with pytest.raises(ValueError, match=r"out must be writeable"):
        ql.multiply(p, q, out=readonly)
    strided = np.zeros((4, 8))[:, ::2]
    assert ql.multiply(p, q, out=strided) is strided
    assert np.array_equal(strided, ql.multiply(p, q))


def test_shapes_are_checked_on_every_call_shape():
    ql.rotate(_unit(3), np.ones((3, 3)))
    with pytest.raises(ValueError, match=r"^rotate\(\): v must have shape \(\.\.\., 3\)"):
        ql.rotate(_unit(3), np.ones((3, 4)))
    with pytest.raises(ValueError, match=r"^rotate\(\): shapes do not broadcast"):
        ql.rotate(_unit(3), np.ones((2, 3)))


def test_single_quaternions_and_subclasses_give_plain_arrays():
    p, q = _unit(1)[0], _unit(1)[0]
    assert ql.multiply(p, q).shape == (4,)
    assert ql.norm(p).shape == ()

    class Tagged(np.ndarray):
        pass

    result = ql.multiply(p.view(Tagged), q)
    assert type(result) is np.ndarray and np.array_equal(result, ql.multiply(p, q))


def test_the_plan_cache_stays_bounded():
    for n in range(1, _batched._MAX_PLANS + 40):
        ql.conjugate(np.ones((n, 4)))
    assert len(_batched._PLANS) <= _batched._MAX_PLANS


def test_large_batches_use_the_parallel_kernel_small_ones_the_serial_one():
    def entry(n):
        ql.conjugate(np.ones((n, 4)))
        plan = _batched._PLANS[("conjugate", None, np.ndarray, (n, 4), np.dtype(np.float64))]
        return plan.entry

    threshold = _backend.PARALLEL_THRESHOLD
    serial = _backend.numba_kernel("conjugate", False).overloads.values()
    parallel = _backend.numba_kernel("conjugate", True).overloads.values()
    assert entry(threshold - 1) in [o.entry_point for o in serial]
    assert entry(threshold) in [o.entry_point for o in parallel]
