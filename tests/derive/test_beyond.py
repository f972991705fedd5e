"""normalize, axis-angle-from-quaternion and slerp, pinned against numpy and scipy."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from quatlearn import derive
from quatlearn.derive.symbols import axis_angle_symbols, quaternion_symbols

transform = pytest.importorskip("scipy.spatial.transform")
Rotation, Slerp = transform.Rotation, transform.Slerp

Q = quaternion_symbols()
Q0, Q1 = quaternion_symbols("0"), quaternion_symbols("1")
T, OMEGA = sp.Symbol("t", real=True), sp.Symbol("Omega", real=True)


def _numeric(expr, symbols):
    function = sp.lambdify(symbols, expr, "numpy")
    return lambda *values: np.array(function(*values), dtype=float).ravel()


def _unit_quaternions(seed: int, count: int = 20) -> np.ndarray:
    q = np.random.default_rng(seed).normal(size=(count, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _names(expr) -> set[str]:
    return {str(s) for s in expr.free_symbols}


# -- normalize ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def normalize():
    return derive.get("normalize")


def test_normalize_contract_shapes_and_symbols(normalize):
    normalize.check()
    assert normalize.main == "normalized"
    assert normalize.result.shape == (4, 1)
    assert _names(normalize.result) == {"w", "x", "y", "z"}
    vector = normalize.results["vector_normalized"]
    assert vector.shape == (3, 1)
    assert _names(vector) == {"a_x", "a_y", "a_z"}


def test_normalize_matches_numpy(normalize):
    normalized = _numeric(normalize.result, Q)
    vector = _numeric(normalize.results["vector_normalized"], axis_angle_symbols()[0])
    rng = np.random.default_rng(20)
    for q in 5 * rng.normal(size=(20, 4)):
        np.testing.assert_allclose(normalized(*q), q / np.linalg.norm(q), atol=1e-14)
        np.testing.assert_allclose(vector(*q[1:]), q[1:] / np.linalg.norm(q[1:]), atol=1e-14)


# -- axis-angle-from-quaternion -------------------------------------------------------------


@pytest.fixture(scope="module")
def to_axis_angle():
    return derive.get("axis-angle-from-quaternion")


def test_axis_angle_from_quaternion_contract_shapes_and_symbols(to_axis_angle):
    to_axis_angle.check()
    assert to_axis_angle.main == "angle"
    assert not isinstance(to_axis_angle.result, sp.MatrixBase)
    assert _names(to_axis_angle.result) == {"w", "x", "y", "z"}
    assert to_axis_angle.results["axis"].shape == (3, 1)
    assert _names(to_axis_angle.results["axis"]) == {"x", "y", "z"}


def test_axis_angle_from_quaternion_matches_scipy_rotvec(to_axis_angle):
    angle = sp.lambdify(Q, to_axis_angle.result)
    axis = _numeric(to_axis_angle.results["axis"], Q)
    for q in _unit_quaternions(21):
        q = q * np.sign(q[0])  # scipy's rotation vector has angle in [0, π]
        expected = Rotation.from_quat(np.roll(q, -1)).as_rotvec()
        for scale in (1.0, 4.0, 0.01):
            np.testing.assert_allclose(
                angle(*(scale * q)) * axis(*(scale * q)), expected, atol=1e-12
            )


def test_axis_angle_from_quaternion_negative_w_is_the_long_way_round(to_axis_angle):
    angle = sp.lambdify(Q, to_axis_angle.result)
    axis = _numeric(to_axis_angle.results["axis"], Q)
    q = np.array([-0.6, 0.0, 0.8, 0.0])
    assert angle(*q) > np.pi
    np.testing.assert_allclose(
        Rotation.from_rotvec(angle(*q) * axis(*q)).as_matrix(),
        Rotation.from_quat(np.roll(q, -1)).as_matrix(),
        atol=1e-12,
    )


def test_axis_angle_from_quaternion_small_angle_keeps_precision(to_axis_angle):
    angle = sp.lambdify(Q, to_axis_angle.result)
    tiny = 1e-9
    q = np.array([np.cos(tiny / 2), np.sin(tiny / 2), 0.0, 0.0])
    assert angle(*q) == pytest.approx(tiny, rel=1e-12)
    assert 2 * np.arccos(q[0]) == 0.0  # what acos(w) would have returned


def test_axis_angle_from_quaternion_half_turn(to_axis_angle):
    angle = sp.lambdify(Q, to_axis_angle.result)
    axis = _numeric(to_axis_angle.results["axis"], Q)
    assert angle(0.0, 0.0, 0.0, 1.0) == pytest.approx(np.pi)
    np.testing.assert_allclose(axis(0.0, 0.0, 0.0, 1.0), [0, 0, 1])


def test_axis_angle_from_quaternion_round_trips_slide_9_symbolically(to_axis_angle):
    assert any(s.holds and "the angle is β" in s.text for s in to_axis_angle.steps)
    assert any(s.holds is False and "acos" in s.text for s in to_axis_angle.steps)


# -- slerp ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def slerp():
    return derive.get("slerp")


def test_slerp_contract_shapes_and_symbols(slerp):
    slerp.check()
    assert slerp.main == "slerp"
    assert slerp.result.shape == (4, 1)
    assert _names(slerp.result) == {str(s) for s in (*Q0, *Q1)} | {"t", "Omega"}
    assert _names(slerp.results["cos_omega"]) == {str(s) for s in (*Q0, *Q1)}


def test_slerp_matches_scipy_slerp(slerp):
    formula = _numeric(slerp.result, (*Q0, *Q1, T, OMEGA))
    cos_omega = sp.lambdify((*Q0, *Q1), slerp.results["cos_omega"])
    starts, ends = _unit_quaternions(22), _unit_quaternions(23)
    times = np.array([0.0, 0.25, 0.5, 0.9, 1.0])
    for q0, q1 in zip(starts, ends):
        if cos_omega(*q0, *q1) < 0:
            q1 = -q1  # the shortest path, as scipy takes it
        dot = cos_omega(*q0, *q1)
        assert dot == pytest.approx(q0 @ q1)
        omega = np.arccos(dot)
        expected = Slerp([0, 1], Rotation.from_quat(np.roll([q0, q1], -1, axis=1)))(times)
        for t, rotation in zip(times, expected):
            got = formula(*q0, *q1, t, omega)
            assert np.linalg.norm(got) == pytest.approx(1)
            np.testing.assert_allclose(
                Rotation.from_quat(np.roll(got, -1)).as_matrix(), rotation.as_matrix(), atol=1e-10
            )


def test_slerp_endpoints_and_midpoint_typed_here(slerp):
    formula = _numeric(slerp.result, (*Q0, *Q1, T, OMEGA))
    q0, q1 = np.array([1.0, 0, 0, 0]), np.array([np.cos(0.5), 0, 0, np.sin(0.5)])
    np.testing.assert_allclose(formula(*q0, *q1, 0.0, 0.5), q0, atol=1e-15)
    np.testing.assert_allclose(formula(*q0, *q1, 1.0, 0.5), q1, atol=1e-15)
    np.testing.assert_allclose(formula(*q0, *q1, 0.5, 0.5), [np.cos(0.25), 0, 0, np.sin(0.25)])


def test_slerp_explains_shortest_path_and_small_angles(slerp):
    proven = " | ".join(s.text for s in slerp.steps if s.holds)
    assert "shortest path" in proven
    assert any("Ω → 0" in s.text for s in slerp.steps)
