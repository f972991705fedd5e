"""exp, log, from_rotvec, to_rotvec against scipy's rotation vectors and numpy-quaternion's
exp/log, from θ = 1e-300 to exactly π; shapes, dtypes, out=, and the error messages."""

from __future__ import annotations

import math

import numpy as np
import pytest
import quaternion  # numpy-quaternion
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from quatlearn import motion

ANGLES = [1e-300, 1e-200, 1e-100, 1e-20, 1e-10, 1e-8, 1e-5, 0.0107, 0.0109, 0.0162, 0.1, 0.15, 0.152,
          1.0, 2.0, 3.0, np.pi - 1e-8, np.nextafter(np.pi, 0), np.pi]


def _axes(count, seed):
    axes = np.random.default_rng(seed).normal(size=(count, 3))
    return axes / np.linalg.norm(axes, axis=1, keepdims=True)


def _rotvecs():
    axes = _axes(8, 1)
    return np.array([a * t for t in ANGLES for a in axes])


def _close(a, b, rtol=4e-16, atol=0.0):
    scale = np.maximum(np.abs(a), np.abs(b))
    return np.all(np.abs(a - b) <= rtol * np.maximum(scale, np.linalg.norm(b, axis=-1, keepdims=True)) + atol)


def test_from_rotvec_matches_scipy():
    r = _rotvecs()
    ours = motion.from_rotvec(r)
    theirs = Rotation.from_rotvec(r).as_quat(scalar_first=True)
    assert _close(ours, theirs, rtol=1e-15)
    inside = np.sqrt(np.sum(r ** 2, axis=1)) <= np.pi       # as the kernel computes ‖r‖
    assert np.all(ours[inside, 0] >= 0) and np.all(ours[:, 0] >= -3e-16)


def test_to_rotvec_matches_scipy_and_inverts_from_rotvec():
    r = _rotvecs()
    q = Rotation.from_rotvec(r).as_quat(scalar_first=True)
    ours = motion.to_rotvec(q)
    theirs = Rotation.from_quat(q, scalar_first=True).as_rotvec()
    below_pi = np.linalg.norm(r, axis=1) < np.pi
    assert _close(ours[below_pi], theirs[below_pi], rtol=2e-15)
    assert _close(motion.to_rotvec(motion.from_rotvec(r[below_pi])), r[below_pi], rtol=2e-15)


def test_tiny_angles_keep_every_digit():
    for t in (1e-300, 1e-200, 5e-324 * 2**60):
        r = np.array([t, -t / 3, 2 * t])
        assert np.array_equal(motion.to_rotvec(motion.from_rotvec(r)), r)
        # and from a quaternion whose vector part squares to 0 in floats
        assert np.allclose(motion.to_rotvec([1.0, t / 2, 0.0, 0.0]), [t, 0, 0], rtol=1e-15, atol=0)


def test_angle_pi_exactly():
    q = np.array([0.0, 0.0, 1.0, 0.0])           # π about y
    assert np.allclose(motion.to_rotvec(q), [0, np.pi, 0], rtol=1e-16, atol=0)
    assert np.allclose(motion.to_rotvec(-q), [0, -np.pi, 0], rtol=1e-16, atol=0)  # w = −0: π about −y
    assert np.allclose(motion.from_rotvec([0, np.pi, 0]), [np.cos(np.pi / 2), 0, 1, 0], atol=1e-16)
    # just past π the canonical sign gives the shorter turn the other way
    beyond = motion.from_rotvec([0.0, 0.0, np.pi + 1e-6])
    assert np.allclose(motion.to_rotvec(beyond), [0, 0, -(np.pi - 1e-6)], rtol=1e-12)


def test_to_rotvec_is_not_acos():
    """2 acos(w) at θ = 1e-8 loses half the digits; atan2 keeps them."""
    r = np.array([1e-8, 0.0, 0.0])
    q = motion.from_rotvec(r)
    assert abs(2 * np.arccos(q[0]) - 1e-8) > 1e-9
    assert abs(motion.to_rotvec(q)[0] - 1e-8) <= 1e-24


def test_to_rotvec_ignores_positive_scale():
    r = _rotvecs()
    q = Rotation.from_rotvec(r[np.linalg.norm(r, axis=1) >= 1e-8]).as_quat(scalar_first=True)
    reference = motion.to_rotvec(q)
    for scale in (1e-290, 1e-20, 3.0, 1e300):   # the components stay normal floats
        assert _close(motion.to_rotvec(q * scale), reference, rtol=2e-15)


def _as_quaternions(q):
    return quaternion.as_quat_array(np.ascontiguousarray(q))


def test_exp_and_log_match_numpy_quaternion():
    rng = np.random.default_rng(7)
    q = np.concatenate([rng.normal(size=(200, 4)) * rng.uniform(0.1, 5, (200, 1)),
                        np.c_[rng.normal(size=(38, 1)), _rotvecs()[::4] / 2]])
    ours_exp = motion.exp(q)
    theirs_exp = quaternion.as_float_array(np.exp(_as_quaternions(q)))
    assert np.allclose(ours_exp, theirs_exp, rtol=1e-13, atol=1e-13 * np.abs(theirs_exp).max())
    ours_log = motion.log(q)
    theirs_log = quaternion.as_float_array(np.log(_as_quaternions(q)))
    # numpy-quaternion takes a w < 0 with a tiny v (|v| ≤ 1e-100 here) as a negative real
    # (π about x); ours keeps v's direction: π about v/|v|
    tiny = (q[:, 0] < 0) & (np.abs(q[:, 1:]).max(axis=1) < 1e-90)
    assert tiny.sum() >= 2
    assert np.allclose(ours_log[~tiny], theirs_log[~tiny], rtol=1e-13, atol=1e-15)
    assert np.allclose(ours_log[tiny, 0], theirs_log[tiny, 0], rtol=1e-15)
    axes = q[tiny, 1:] / np.linalg.norm(q[tiny, 1:] * 1e250, axis=1, keepdims=True) * 1e250
    assert np.allclose(ours_log[tiny, 1:], np.pi * axes, rtol=1e-15)


def test_log_of_minus_q_differs_and_negative_reals():
    q = np.array([0.6, 0.8, 0.0, 0.0])
    assert np.allclose(motion.log(q), [0, np.arctan2(0.8, 0.6), 0, 0])
    assert np.allclose(motion.log(-q), [0, -np.arctan2(0.8, -0.6), 0, 0])   # π − φ about −n
    assert np.allclose(motion.log([-2.0, 0, 0, 0]), [np.log(2), np.pi, 0, 0], rtol=1e-15)
    theirs = quaternion.as_float_array(np.log(quaternion.quaternion(-2, 0, 0, 0)))
    assert np.allclose(motion.log([-2.0, 0, 0, 0]), theirs, rtol=1e-15)


def test_log_real_part_at_extreme_scales():
    for scale in (1e-300, 1e300, 5e-324):
        assert np.isclose(motion.log([scale, 0, 0, 0])[0], np.log(scale), rtol=1e-15)


def _exact_log_norm(q) -> float:
    """½ log1p(‖q‖² − 1) with ‖q‖² − 1 an exact fraction (mpmath, 60 digits from there)."""
    from fractions import Fraction

    import mpmath

    d = sum(Fraction(float(c)) ** 2 for c in q) - 1
    with mpmath.workdps(60):
        return float(mpmath.log1p(mpmath.mpf(d.numerator) / d.denominator) / 2)


@settings(deadline=None, max_examples=300)
@given(st.lists(st.floats(-1, 1, allow_nan=False, allow_subnormal=False), min_size=4, max_size=4)
       .filter(lambda v: sum(c * c for c in v) > 0.01),
       st.one_of(st.just(0.0), st.floats(-30, -1).map(lambda e: 10.0 ** e), st.floats(-30, -1).map(lambda e: -10.0 ** e)))
def test_log_real_part_near_the_unit_sphere(components, drift):
    """ln‖q‖ for a rounded unit quaternion, and one drifted by a relative δ (10⁻³⁰…10⁻¹, an
    integrator's norm drift): ½ log(‖q‖²) loses every digit of a tiny ln‖q‖; here the error
    is within 2 ulps of the exact value (mpmath, 60 digits), batched and scalar alike."""
    from quatlearn import scalar

    q = np.array(components) / math.sqrt(math.fsum(c * c for c in components)) * (1.0 + drift)
    exact = _exact_log_norm(q)
    for real in (motion.log(q)[0], motion.log(q[None])[0, 0], scalar.log(q)[0]):
        assert abs(real - exact) <= 2 * np.spacing(abs(exact)) or real == exact == 0.0, (q.tolist(), real, exact)


def test_log_real_part_of_unit_reals_and_axes_is_zero():
    for q in ([1.0, 0, 0, 0], [-1.0, 0, 0, 0], [0, 0, 0, 1.0], [0.5, 0.5, 0.5, -0.5]):
        assert motion.log(q)[0] == 0.0
    # 0.6 and 0.8 are not exact in binary: 0.6² + 0.8² = 1 + 4.44e-17, ln‖q‖ = 2.22e-17
    assert motion.log([0.6, 0.8, 0, 0])[0] == pytest.approx(_exact_log_norm([0.6, 0.8, 0, 0]), rel=1e-15)
    assert _exact_log_norm([0.6, 0.8, 0, 0]) == pytest.approx(2.220446049250313e-17, rel=1e-15)


def test_exp_log_small_vector_parts():
    for t in (1e-300, 1e-12, 0.01, 0.0657, 0.066):
        q = np.array([0.5, t, -t, 0.5 * t])
        assert np.allclose(motion.log(motion.exp(q)), q, rtol=2e-15, atol=0)


finite = st.floats(-50, 50, allow_nan=False, allow_infinity=False)


@settings(deadline=None, max_examples=200)
@given(st.tuples(st.floats(-5, 5), *[st.floats(-1.7, 1.7)] * 3)
       .filter(lambda q: 0 < math.hypot(*q) and math.hypot(*q[1:]) < 3.1))
def test_exp_of_log_is_q(q):
    q = np.array(q)
    back = motion.exp(motion.log(q))
    # atol: relative to the largest component, and a few of the smallest subnormal's steps, which
    # is all a subnormal q (hypothesis found 2.2e-313) can be rounded to
    assert np.allclose(back, q, rtol=1e-12, atol=1e-12 * np.abs(q).max() + 4 * 5e-324)


@settings(deadline=None, max_examples=200)
@given(st.tuples(finite, finite, finite).filter(lambda r: np.linalg.norm(r) < np.pi - 1e-9))
def test_to_rotvec_of_from_rotvec_is_r(r):
    r = np.array(r)
    assert np.allclose(motion.to_rotvec(motion.from_rotvec(r)), r, rtol=1e-12, atol=1e-13)


def test_shapes_dtypes_and_out():
    r = np.zeros((2, 5, 3), np.float32)
    q = motion.from_rotvec(r)
    assert q.shape == (2, 5, 4) and q.dtype == np.float32
    assert motion.to_rotvec(q).dtype == np.float32
    assert motion.log([1, 0, 0, 0]).dtype == np.float64
    out = np.empty((2, 5, 4), np.float32)
    assert motion.from_rotvec(r, out=out) is out
    with pytest.raises(ValueError, match=r"from_rotvec\(\): out must be an ndarray of shape \(2, 5, 4\)"):
        motion.from_rotvec(r, out=np.empty((2, 5, 4)))
    out.flags.writeable = False
    with pytest.raises(ValueError, match=r"from_rotvec\(\): out must be writeable"):
        motion.from_rotvec(r, out=out)


@pytest.mark.parametrize("call, message", [
    (lambda: motion.to_rotvec([1.0, 0.0, 0.0]), r"to_rotvec\(\): q must have shape \(\.\.\., 4\), \(w, x, y, z\) order; got \(3,\)"),
    (lambda: motion.to_rotvec([[1, 0, 0, 0], [0, 0, 0, 0]]),
     r"to_rotvec\(\): q must be non-zero; q\[1\] is \[0\.0, 0\.0, 0\.0, 0\.0\]"),
    (lambda: motion.log([[1, 0, 0, 0], [1, np.nan, 0, 0]]),
     r"log\(\): q must be finite \(no inf or NaN\); q\[1\] is \[1\.0, nan, 0\.0, 0\.0\]"),
    (lambda: motion.exp([[1, 0, 0, np.inf]]), r"exp\(\): q must be finite .*q\[0\] is"),
    (lambda: motion.from_rotvec("abc"), r"from_rotvec\(\): r must hold real numbers"),
])
def test_bad_input_names_argument_and_index(call, message):
    with pytest.raises(ValueError, match=message):
        call()
