"""quatlearn._motion_scalar (tuples, pure Python) agrees with quatlearn.motion (batched)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quatlearn import _motion_scalar as scalar
from quatlearn import motion

RNG = np.random.default_rng(17)
QS = [tuple(q) for q in RNG.normal(size=(20, 4))] + [(1.0, 1e-300, 0.0, 0.0), (-2.0, 0.0, 0.0, 0.0),
                                                     (0.0, 0.0, 1.0, 0.0)]
RS = [tuple(r) for r in RNG.normal(size=(20, 3))] + [(1e-300, 0.0, 0.0), (0.0, 0.0, math.pi)]


@pytest.mark.parametrize("name, inputs", [("exp", QS), ("log", QS), ("to_rotvec", QS), ("from_rotvec", RS)])
def test_one_value_functions_agree(name, inputs):
    for value in inputs:
        ours = getattr(scalar, name)(value)
        assert isinstance(ours, tuple) and all(isinstance(c, float) for c in ours)
        assert np.allclose(ours, getattr(motion, name)(value), rtol=1e-15, atol=0)


@pytest.mark.parametrize("method", motion.METHODS)
@pytest.mark.parametrize("frame", motion.FRAMES)
def test_integrate_agrees(method, frame):
    omega = RNG.normal(size=(30, 3))
    dt = list(RNG.uniform(0.01, 2.0, 30))
    ours = scalar.integrate((1.0, 0.0, 0.0, 0.0), [tuple(w) for w in omega], dt, method=method, frame=frame)
    assert len(ours) == 31
    assert np.allclose(ours, motion.integrate([1, 0, 0, 0], omega, dt, method=method, frame=frame),
                       rtol=0, atol=1e-14)


def test_callable_rate_agrees():
    def rate(t):
        return (math.sin(t), 0.5, math.cos(3 * t))
    ours = scalar.integrate((1.0, 0.0, 0.0, 0.0), rate, 0.05, method="rk4", steps=20)
    assert np.allclose(ours, motion.integrate([1, 0, 0, 0], rate, 0.05, method="rk4", steps=20), atol=1e-15)


def test_rates_and_angular_velocity_agree():
    rpy, rates = (0.2, -0.4, 1.0), (0.3, 0.1, -0.2)
    for frame in motion.FRAMES:
        omega = scalar.rpy_rates_to_omega(rpy, rates, frame)
        assert np.allclose(omega, motion.rpy_rates_to_omega(rpy, rates, frame), rtol=1e-15)
        assert np.allclose(scalar.omega_to_rpy_rates(rpy, omega, frame), rates, rtol=1e-13)
        q1, q2 = QS[0], QS[1]
        assert np.allclose(scalar.angular_velocity(q1, q2, 0.1, frame),
                           motion.angular_velocity(q1, q2, 0.1, frame), rtol=1e-14)
    with pytest.warns(RuntimeWarning, match="gimbal lock"):
        assert all(math.isnan(c) for c in scalar.omega_to_rpy_rates((0, math.pi / 2, 0), (0, 0, 1)))


def test_errors_name_function_and_argument():
    with pytest.raises(ValueError, match=r"to_rotvec\(\): q must be non-zero"):
        scalar.to_rotvec((0, 0, 0, 0))
    with pytest.raises(ValueError, match=r"log\(\): q must be finite"):
        scalar.log((1, math.inf, 0, 0))
    with pytest.raises(ValueError, match=r"from_rotvec\(\): r must be a rotation vector \(x, y, z\); got None"):
        scalar.from_rotvec(None)
    with pytest.raises(ValueError, match=r"integrate\(\): dt\[1\] must be > 0"):
        scalar.integrate((1, 0, 0, 0), [(0, 0, 1)] * 2, [0.1, -0.1])


@pytest.mark.parametrize("call, message", [
    (lambda: scalar.angular_velocity((1, 0, 0, 0), (1, 0, 0, 0), 0.0), r"^angular_velocity\(\): dt must be > 0; got 0\.0$"),
    (lambda: scalar.angular_velocity((1, 0, 0, 0), (0, 0, 0, 0), 0.1), r"^angular_velocity\(\): q2 must be non-zero"),
    (lambda: scalar.rpy_rates_to_omega((1, 2), (0, 0, 0)),
     r"^rpy_rates_to_omega\(\): rpy must be angles \(roll, pitch, yaw\) of 3 numbers; got 2"),
    (lambda: scalar.omega_to_rpy_rates((0, 0, 0), (0, "a", 0)), r"^omega_to_rpy_rates\(\): omega must hold real numbers"),
    (lambda: scalar.integrate((1, 0, 0, 0), lambda t: (0, 0, 1), 0.1), r"give steps=T"),
    (lambda: scalar.integrate((1, 0, 0, 0), lambda t: (0, 0, math.nan if t > 0.15 else 1.0), 0.1, steps=3),
     r"^integrate\(\): omega\(0\.2\) must be finite \(no inf or NaN\); omega\(0\.2\)\[2\] is nan$"),
    (lambda: scalar.integrate((1, 0, 0, 0), [(0, 0, 1)], [0.1, 0.1]), r"dt has 2 steps, omega 1"),
])
def test_scalar_errors_use_the_shared_checks(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_both_layers_word_a_non_finite_argument_alike():
    with pytest.raises(ValueError, match=r"^from_rotvec\(\): r must be finite \(no inf or NaN\); r\[1\] is nan$"):
        scalar.from_rotvec((0.0, math.nan, 0.0))
    with pytest.raises(ValueError, match=r"^from_rotvec\(\): r must be finite \(no inf or NaN\); r\[1\] is \[0\.0, nan, 0\.0\]$"):
        motion.from_rotvec([[0.0, 0.0, 0.0], [0.0, math.nan, 0.0]])


def test_a_turn_beyond_half_pi_with_a_tiny_w_takes_the_wide_kernel():
    # w > 0 but far below |y|: scaled by |y|'s exponent, w underflows to 0 (the derived
    # kernel's atan(s/w) would divide by it); the accuracy benchmark's extreme scales found it
    q = (-5.294808183390112e-180, -1.0476417581997129e-200, -1.4666238584325314e+279, 5.928171525363584e-177)
    expected = motion.to_rotvec(q)
    assert np.allclose(scalar.to_rotvec(q), expected, rtol=1e-15, atol=0)
    assert abs(np.linalg.norm(expected) - math.pi) < 1e-15
    assert np.allclose(scalar.log(q), motion.log(q), rtol=1e-15, atol=0)


def test_a_negative_w_far_larger_than_v_is_a_turn_by_pi():
    # scaled to max |v| ∈ [1/2, 1), w overflows: −inf, whose atan2 is the limit π (the
    # batched layer gets the same from NumPy's ldexp); the accuracy benchmark found it
    q = (-1e300, 1e-300, -2e-300, 0.0)
    assert np.allclose(scalar.log(q), motion.log(q), rtol=1e-15, atol=0)
    assert np.allclose(scalar.to_rotvec(q), motion.to_rotvec(q), rtol=1e-15, atol=0)
    assert abs(scalar.log(q)[1] - math.pi / math.sqrt(5)) < 1e-15
