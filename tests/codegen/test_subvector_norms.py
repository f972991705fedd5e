"""The norm of a sub-vector is computed at its own scale: the rotation angle 2 atan2(‖v‖, w)
and axis v/‖v‖ of quaternions whose components differ wildly in magnitude, in every target,
against mpmath.

The range prologue scales a quaternion by its largest component, so ``w = 1`` with
``v = 1e-200`` is "in range" while ``‖v‖² = 1e-400`` underflows; the kernels compute such
norms at their own exact power-of-two scale below the range (``_kernel.robust_norms``).
"""

from __future__ import annotations

import ctypes
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import quatlearn
from quatlearn import _backend, scalar, tolerances
from quatlearn._generated import batched_numba, batched_numpy
from quatlearn._generated import scalar as generated
from quatlearn.codegen import GENERATED
from quatlearn.codegen._kernel import robust_norms

EPS = 2.0**-52
TINY = 2.0**-1074


def _component(exponents):
    """0, or ±m·2^e with m in [1, 2) and e drawn from ``exponents`` (subnormals included)."""
    nonzero = st.builds(lambda sign, m, e: sign * math.ldexp(m, e), st.sampled_from((1.0, -1.0)),
                        st.floats(1.0, 2.0, exclude_max=True), exponents)
    return st.one_of(st.just(0.0), nonzero)


#: w in ±[0.5, 1]; v components tiny (2^-1070 … 2^-500) or mixed with ordinary ones
tiny = _component(st.integers(-1070, -500))
mixed = _component(st.integers(-1070, 0))
quaternions = st.builds(
    lambda w, v, scale: tuple(math.ldexp(c, scale) for c in (w, *v)),
    st.floats(0.5, 1.0) | st.floats(-1.0, -0.5),
    st.tuples(tiny, tiny, tiny) | st.tuples(mixed, tiny, mixed),
    st.sampled_from((0, 0, -600, 600, -1000, 1000)),  # and the whole quaternion far from 1
)


def _reference(q):
    """(angle, axis) of q exactly as given, at 60 digits."""
    with mpmath.workdps(60):
        w, *v = (mpmath.mpf(c) for c in q)
        norm = mpmath.sqrt(sum(c * c for c in v))
        angle = 2 * mpmath.atan2(norm, w)
        axis = [c / norm for c in v] if norm else None
        return float(angle), axis and [float(c) for c in axis]


def _close(actual, expected) -> bool:
    """Within a few ulps (relative), or a few subnormal steps where the value is subnormal."""
    return abs(actual - expected) <= 4 * EPS * abs(expected) + 4 * TINY


def _assert_angle(actual, q):
    expected, _ = _reference(q)
    assert _close(float(actual), expected), (q, float(actual), expected)


def _assert_axis(actual, q):
    _, expected = _reference(q)
    assert all(_close(float(a), e) for a, e in zip(actual, expected)), (q, list(actual), expected)


@pytest.fixture(scope="module")
def c_angle(c_library):
    """``ql__rotation_angle`` and ``ql__rotation_axis`` of the header, through ctypes."""
    loaded = c_library("subnorm", '#include "quatlearn.h"\n'
                       "double angle(const double *q) { return ql__rotation_angle(q); }\n"
                       "void axis(const double *q, double *out) { ql__rotation_axis(q, out); }\n")
    loaded.angle.restype = ctypes.c_double
    pointer = ctypes.POINTER(ctypes.c_double)

    def run(q):
        q, out = np.array(q, dtype=float), np.empty(3)
        angle = loaded.angle(q.ctypes.data_as(pointer))
        loaded.axis(q.ctypes.data_as(pointer), out.ctypes.data_as(pointer))
        return angle, out

    return run


@settings(max_examples=60, deadline=None)
@given(quaternions)
def test_scalar_targets_angle_and_axis(q):
    _assert_angle(generated.rotation_angle(q), q)
    axis, angle = scalar.to_axis_angle(q)
    canonical = q if q[0] > 0 else tuple(-c for c in q)
    _assert_angle(angle, canonical)
    if any(q[1:]):
        _assert_axis(generated.rotation_axis(q), q)
        _assert_axis(axis, canonical)


@settings(max_examples=25, deadline=None)
@given(st.lists(quaternions, min_size=1, max_size=8))
def test_batched_targets_angle_and_axis(rows):
    q = np.array(rows)
    moving = np.ascontiguousarray(q[np.any(q[:, 1:] != 0, axis=1)])
    numpy_angle, numpy_axis = np.empty(len(q)), np.empty((len(moving), 3))
    uncompiled = np.empty(len(q))
    # as quatlearn._batched calls the kernels: the NumPy target evaluates both sides of the
    # range test (one overflows where the other is taken), uncompiled Numba on NumPy scalars
    with np.errstate(over="ignore", under="ignore"):
        batched_numpy.rotation_angle(q, numpy_angle)
        batched_numpy.rotation_axis(moving, numpy_axis)
        # (its axis loop divides by zero on Python floats, where compiled numba gets inf)
        batched_numba.rotation_angle(q.reshape(-1), uncompiled)
    results = [(numpy_angle, numpy_axis), (uncompiled, ())]
    for parallel in (False, True):
        angle, axis = np.empty(len(q)), np.empty((len(moving), 3))
        _backend.numba_kernel("rotation_angle", parallel)(q.reshape(-1), angle)
        _backend.numba_kernel("rotation_axis", parallel)(moving.reshape(-1), axis.reshape(-1))
        results.append((angle, axis))
    for angle, axis in results:
        for row, value in zip(rows, angle):
            _assert_angle(value, row)
            assert value == generated.rotation_angle(row), "every target computes the same bits"
        for row, value in zip(moving, axis):
            _assert_axis(value, tuple(row))
    axis, angle = quatlearn.to_axis_angle(q)  # the public API: canonical sign first
    for row, a, b in zip(rows, angle, axis):
        canonical = row if row[0] > 0 else tuple(-c for c in row)
        _assert_angle(a, canonical)
        if any(row[1:]):
            _assert_axis(b, canonical)


@settings(max_examples=40, deadline=None)
@given(quaternions)
def test_c_header_angle_and_axis(c_angle, q):
    angle, axis = c_angle(q)
    _assert_angle(angle, q)
    assert angle == generated.rotation_angle(q), "every target computes the same bits"
    if any(q[1:]):
        _assert_axis(axis, q)


def test_a_part_s_norm_is_rescued_exactly_below_the_range_and_plain_inside():
    w, x, y, z = sp.symbols("w x y z", real=True)
    rescued = robust_norms(2 * sp.atan2(sp.sqrt(x**2 + y**2 + z**2), w))
    (norm,) = rescued.atoms(sp.Piecewise)
    (plain, condition), (scaled, _) = norm.args
    assert plain == sp.sqrt(x**2 + y**2 + z**2) and isinstance(condition, sp.GreaterThan)
    assert condition.lhs == x**2 + y**2 + z**2 and float(condition.rhs) == tolerances.SCALE_BELOW
    assert robust_norms(sp.sqrt(x + 1)) == sp.sqrt(x + 1)  # not a sum of squares
    for v in ((3e-200, 4e-200, 0.0), (TINY, 0.0, 0.0), (1e-300, 1e-310, 0.0)):
        at = {x: v[0], y: v[1], z: v[2]}
        assert float(scaled.xreplace(at)) == pytest.approx(math.hypot(*v), rel=EPS, abs=0)
    assert "else (2.4099198651028841177e-181*sqrt(" in (GENERATED / "scalar.py").read_text(encoding="utf-8")
    assert generated.rotation_angle((1.0, 1e-200, 0.0, 0.0)) == 2e-200
    axis, angle = scalar.to_axis_angle((1.0, 0.0, -1e-300, 0.0))
    assert angle == 2e-300 and axis == pytest.approx((0.0, -1.0, 0.0), rel=EPS, abs=0)
