"""Slide 13 and its inverse: pinned against scipy's extrinsic 'xyz' Euler angles."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from quatlearn import derive
from quatlearn.derive import slides
from quatlearn.derive.symbols import quaternion_symbols, rpy_symbols

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

Q = quaternion_symbols()
RPY = rpy_symbols()


def _numeric(expr, symbols):
    function = sp.lambdify(symbols, expr, "numpy")
    return lambda *values: np.array(function(*values), dtype=float).ravel()


def _principal_angles(seed: int, count: int = 30) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [
            rng.uniform(-np.pi, np.pi, count),
            rng.uniform(-np.pi / 2, np.pi / 2, count),
            rng.uniform(-np.pi, np.pi, count),
        ]
    )


def _scipy_wxyz(angles) -> np.ndarray:
    """scipy's lowercase 'xyz' is extrinsic: roll, pitch, yaw about the fixed axes."""
    return np.roll(Rotation.from_euler("xyz", angles).as_quat(), 1)


def _wrap(angle: float) -> float:
    return (angle + np.pi) % (2 * np.pi) - np.pi


def _names(expr) -> set[str]:
    return {str(s) for s in expr.free_symbols}


@pytest.fixture(scope="module")
def to_q():
    return derive.get("rpy-to-quaternion")


@pytest.fixture(scope="module")
def to_rpy():
    return derive.get("quaternion-to-rpy")


# -- rpy-to-quaternion ----------------------------------------------------------------------


def test_rpy_to_quaternion_check_passes(to_q):
    to_q.check()
    assert to_q.slides == (13,)
    assert to_q.result.shape == (4, 1)
    assert _names(to_q.result) == {"phi", "theta", "psi"}


def test_rpy_to_quaternion_expands_to_slide_13(to_q):
    assert (to_q.result - slides.slide_13_rpy()).applyfunc(sp.expand) == sp.zeros(4, 1)


def test_rpy_to_quaternion_matches_scipy_extrinsic_xyz(to_q):
    quaternion = _numeric(to_q.result, RPY)
    for angles in _principal_angles(13):
        expected = _scipy_wxyz(angles)
        got = quaternion(*angles)
        np.testing.assert_allclose(got * np.sign(got @ expected), expected, atol=1e-12)


def test_rpy_to_quaternion_slide_16_yaw_90(to_q):
    x, y, z, w = slides.SLIDE_16_YAW_90_XYZW
    got = _numeric(to_q.result, RPY)(0.0, 0.0, np.pi / 2)
    np.testing.assert_allclose(got, [w, x, y, z], atol=1e-3)  # the slide rounds to 0.707


def test_rpy_to_quaternion_proves_matrix_is_rz_ry_rx(to_q):
    assert any(s.holds and "R_z(ψ) R_y(θ) R_x(φ)" in s.text for s in to_q.steps)


# -- quaternion-to-rpy ----------------------------------------------------------------------


def test_quaternion_to_rpy_contract_shapes_and_symbols(to_rpy):
    to_rpy.check()
    assert to_rpy.slides == ()
    assert to_rpy.main == "rpy"
    for key in ("rpy", "rpy_any_norm", "gimbal_north", "gimbal_south"):
        assert to_rpy.results[key].shape == (3, 1), key
    for key in ("rpy", "rpy_any_norm", "pitch_sine"):
        assert _names(to_rpy.results[key]) == {"w", "x", "y", "z"}, key
    assert not isinstance(to_rpy.results["pitch_sine"], sp.MatrixBase)
    assert _names(to_rpy.results["gimbal_north"]) == {"w", "x"}


def test_quaternion_to_rpy_is_the_atan2_asin_formula_typed_here(to_rpy):
    w, x, y, z = Q
    typed = sp.Matrix(
        [
            sp.atan2(2 * (w * x + y * z), 1 - 2 * (x**2 + y**2)),
            sp.asin(2 * (w * y - x * z)),
            sp.atan2(2 * (w * z + x * y), 1 - 2 * (y**2 + z**2)),
        ]
    )
    assert sp.simplify(to_rpy.result - typed) == sp.zeros(3, 1)


def test_quaternion_to_rpy_round_trip_through_scipy(to_rpy):
    rpy = _numeric(to_rpy.result, Q)
    any_norm = _numeric(to_rpy.results["rpy_any_norm"], Q)
    for angles in _principal_angles(14):
        q = _scipy_wxyz(angles)
        np.testing.assert_allclose(rpy(*q), angles, atol=1e-10)
        np.testing.assert_allclose(any_norm(*(3.0 * q)), angles, atol=1e-10)
        np.testing.assert_allclose(any_norm(*(-0.2 * q)), angles, atol=1e-10)


def test_quaternion_to_rpy_matches_scipy_as_euler(to_rpy):
    rpy = _numeric(to_rpy.result, Q)
    q = np.random.default_rng(15).normal(size=(20, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    for one in q:
        expected = Rotation.from_quat(np.roll(one, -1)).as_euler("xyz")
        np.testing.assert_allclose(rpy(*one), expected, atol=1e-10)


def test_pitch_sine_is_sin_theta_for_any_norm(to_rpy):
    pitch_sine = sp.lambdify(Q, to_rpy.results["pitch_sine"])
    for angles in _principal_angles(16, count=10):
        q = 1.7 * _scipy_wxyz(angles)
        assert pitch_sine(*q) == pytest.approx(np.sin(angles[1]), abs=1e-12)


def test_pitch_sine_is_exactly_one_at_gimbal_lock(to_rpy, to_q):
    phi, theta, psi = RPY
    q = to_q.result.subs({phi: sp.Rational(1, 3), theta: sp.pi / 2, psi: sp.Rational(-1, 2)})
    sine = to_rpy.results["pitch_sine"].subs(dict(zip(Q, q)))
    assert sp.simplify(sine) == 1


@pytest.mark.parametrize(
    ("key", "pitch", "combined"),
    [
        ("gimbal_north", np.pi / 2, lambda f, p: f - p),
        ("gimbal_south", -np.pi / 2, lambda f, p: f + p),
    ],
)
def test_gimbal_lock_puts_everything_into_roll(to_rpy, key, pitch, combined):
    angles_of = _numeric(to_rpy.results[key], Q)
    rng = np.random.default_rng(17)
    for roll, yaw in rng.uniform(-np.pi / 2, np.pi / 2, size=(10, 2)):
        q = _scipy_wxyz([roll, pitch, yaw])
        angles = angles_of(*q)
        assert angles[1] == pytest.approx(pitch) and angles[2] == 0
        assert _wrap(angles[0] - combined(roll, yaw)) == pytest.approx(0, abs=1e-12)
        np.testing.assert_allclose(
            Rotation.from_euler("xyz", angles).as_matrix(),
            Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix(),
            atol=1e-12,
        )


def test_quaternion_to_rpy_checks_round_trip_and_explains_gimbal_lock(to_rpy):
    texts = [s.text for s in to_rpy.steps]
    assert sum("round trip" in t and "50 digits" in t for t in texts) >= 5
    assert any("gimbal lock" in t for t in texts)
