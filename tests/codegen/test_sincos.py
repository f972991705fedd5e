"""The Numba kernels' vectorisable sin/cos: within an ulp of mpmath on their domain, and
every row outside it (or inf/NaN) evaluated by math.sin/math.cos in the rare loop."""

from __future__ import annotations

import math
from pathlib import Path

import mpmath
import numpy as np
import pytest

from quatlearn.codegen import numba as numba_target
from quatlearn.codegen import sincos
from quatlearn.codegen._kernel import kernel

numba = pytest.importorskip("numba")

from quatlearn import _backend  # noqa: E402
from quatlearn._generated import batched_numba, scalar  # noqa: E402


@numba.njit(error_model="numpy")
def _both(x, s, c):
    for i in range(x.shape[0]):
        s[i] = batched_numba.sin_fast(x[i])
        c[i] = batched_numba.cos_fast(x[i])


def _points() -> np.ndarray:
    """Seeded random points over the domain and near zero, and the doubles nearest to the
    multiples of π/2 in it with their neighbours (where the reduction cancels most)."""
    rng = np.random.default_rng(20261217)
    with mpmath.workdps(40):
        multiples = [float(k * mpmath.pi / 2) for k in range(1, int(sincos.BOUND / (math.pi / 2)) + 1)]
    near = [np.nextafter(m, direction) for m in multiples for direction in (-np.inf, np.inf)]
    points = np.concatenate([
        rng.uniform(-sincos.BOUND, sincos.BOUND, 2000), rng.uniform(-4, 4, 2000),
        rng.uniform(-1e-6, 1e-6, 100), multiples, near, [0.0, -0.0, math.pi / 4, sincos.BOUND],
    ])
    return np.concatenate([points, -points])


def _ulps(value: float, exact: mpmath.mpf) -> float:
    return float(abs(mpmath.mpf(value) - exact)) / math.ulp(float(exact))


def test_fast_sin_and_cos_are_within_an_ulp_of_mpmath_over_the_domain():
    x = _points()
    s, c = np.empty_like(x), np.empty_like(x)
    _both(x, s, c)
    with mpmath.workdps(40):
        worst_sin = max(_ulps(v, mpmath.sin(mpmath.mpf(p))) for p, v in zip(x, s))
        worst_cos = max(_ulps(v, mpmath.cos(mpmath.mpf(p))) for p, v in zip(x, c))
    assert worst_sin <= sincos.ULPS and worst_cos <= sincos.ULPS, (worst_sin, worst_cos)
    assert s[x == 0].tolist() == [0.0] * int(np.sum(x == 0)) and np.all(c[x == 0] == 1.0)


def test_the_derived_fits_leave_the_error_to_rounding():
    sin_error, cos_error = sincos.bounds()
    assert 0 < sin_error < 2.0**-55 and 0 < cos_error < 2.0**-55  # an eighth of an ulp at most
    p1, p2, p3 = sincos.constants().half_pi
    with mpmath.workdps(60):
        assert abs(mpmath.mpf(p1) + p2 + p3 - mpmath.pi / 2) < mpmath.mpf(2) ** -115
    for part in (p1, p2):  # k·P exact for |k| < 2^20
        assert float(part) == math.ldexp(round(math.ldexp(math.frexp(part)[0], sincos.SPLIT_BITS)),
                                         math.frexp(part)[1] - sincos.SPLIT_BITS)


def test_every_sin_and_cos_argument_is_range_tested():
    arguments = numba_target.trig_arguments(kernel("from_rpy"))
    assert len(arguments) == 3
    text = Path(batched_numba.__file__).read_text(encoding="utf-8")  # codegen --check: emit()'s
    body = text[text.index("def from_rpy"):text.index("def to_rpy_regular")]
    assert body.count(f"<= {sincos.BOUND!r}") == 2 * 3  # in both loops' test
    ordinary, rare = body.split("if rare:")
    assert "sin_fast(" in ordinary and "sin(" not in ordinary.replace("sin_fast(", "")
    assert "sin_fast(" not in rare and "sin(" in rare


@pytest.mark.parametrize("parallel", [False, True])
def test_rows_beyond_the_domain_take_math_sin_and_cos(parallel):
    angles = np.array([[0.3, -1.2, 2.5], [2 * sincos.BOUND + 1.0, 0.5, -3 * sincos.BOUND],
                       [1e300, -7.0, 1.0], [-0.7, 2 * sincos.BOUND + 0.25, 0.1]])
    out = np.empty(4 * len(angles))
    compiled = _backend.numba_kernel("from_rpy", parallel)
    counts = compiled(*(np.ascontiguousarray(angles[:, k]) for k in range(3)), out)
    assert tuple(counts) == (0, 0)
    got = out.reshape(-1, 4)
    for row, angle in zip(got[1:], angles[1:]):  # the rare loop: the same formula as the scalar target
        assert tuple(row) == scalar.from_rpy(*angle)
    np.testing.assert_allclose(got[0], scalar.from_rpy(*angles[0]), rtol=0, atol=4e-16)
