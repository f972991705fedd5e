"""Slides 8–12 and Shepperd's method: each result pinned against scipy or a formula typed here."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from quatlearn import derive
from quatlearn.derive.symbols import (
    axis_angle_symbols,
    matrix_symbols,
    point_symbols,
    quaternion_symbols,
)

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

Q = quaternion_symbols()
POINT = point_symbols()
AXIS, BETA = axis_angle_symbols()
M = tuple(matrix_symbols())


def _numeric(expr, symbols):
    function = sp.lambdify(symbols, expr, "numpy")
    return lambda *values: np.array(function(*values), dtype=float)


def _unit_quaternions(seed: int, count: int = 20) -> np.ndarray:
    q = np.random.default_rng(seed).normal(size=(count, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _xyzw(q: np.ndarray) -> np.ndarray:
    return np.roll(q, -1)


def _names(expr) -> set[str]:
    return {str(s) for s in expr.free_symbols}


# -- axis-angle -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def axis_angle():
    return derive.get("axis-angle")


def test_axis_angle_check_passes(axis_angle):
    axis_angle.check()
    assert axis_angle.slides == (8, 9)


def test_axis_angle_contract_shapes_and_symbols(axis_angle):
    for key in ("quaternion", "quaternion_any_axis"):
        value = axis_angle.results[key]
        assert value.shape == (4, 1)
        assert _names(value) == {"a_x", "a_y", "a_z", "beta"}
    assert axis_angle.main == "quaternion"


def test_axis_angle_is_half_angle_formula_typed_here(axis_angle):
    (ax, ay, az), beta = AXIS, BETA
    half = beta / 2
    typed = sp.Matrix([sp.cos(half), ax * sp.sin(half), ay * sp.sin(half), az * sp.sin(half)])
    assert sp.simplify(axis_angle.result - typed) == sp.zeros(4, 1)


def test_axis_angle_matches_scipy_rotvec(axis_angle):
    rng = np.random.default_rng(8)
    quaternion = _numeric(axis_angle.result, (*AXIS, BETA))
    any_axis = _numeric(axis_angle.results["quaternion_any_axis"], (*AXIS, BETA))
    for _ in range(20):
        axis = rng.normal(size=3)
        unit = axis / np.linalg.norm(axis)
        angle = rng.uniform(0, np.pi)
        expected = np.roll(Rotation.from_rotvec(angle * unit).as_quat(), 1)
        np.testing.assert_allclose(quaternion(*unit, angle).ravel(), expected, atol=1e-12)
        np.testing.assert_allclose(any_axis(*(3.7 * axis), angle).ravel(), expected, atol=1e-12)


def test_axis_angle_proves_unit_norm(axis_angle):
    proven = [s.text for s in axis_angle.steps if s.holds]
    assert any("unit quaternion" in text for text in proven)


# -- point-rotation -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def point_rotation():
    return derive.get("point-rotation")


def test_point_rotation_contract_shapes_and_symbols(point_rotation):
    point_rotation.check()
    assert point_rotation.result.shape == (4, 1)
    assert point_rotation.results["rotated_any_norm"].shape == (3, 1)
    for value in point_rotation.results.values():
        assert _names(value) == {"w", "x", "y", "z", "x_A", "y_A", "z_A"}


def test_point_rotation_real_part_zero_for_any_q(point_rotation):
    assert sp.expand(point_rotation.result[0]) == 0


def test_point_rotation_matches_scipy_apply(point_rotation):
    rotated = _numeric(point_rotation.result, (*Q, *POINT))
    any_norm = _numeric(point_rotation.results["rotated_any_norm"], (*Q, *POINT))
    vectors = np.random.default_rng(10).normal(size=(20, 3))
    for q, v in zip(_unit_quaternions(10), vectors):
        expected = Rotation.from_quat(_xyzw(q)).apply(v)
        np.testing.assert_allclose(rotated(*q, *v).ravel()[1:], expected, atol=1e-12)
        np.testing.assert_allclose(any_norm(*(2.5 * q), *v).ravel(), expected, atol=1e-12)


def test_point_rotation_non_unit_sandwich_with_conjugate_scales(point_rotation):
    rotated = _numeric(point_rotation.result, (*Q, *POINT))
    q, v = np.array([2.0, 0.0, 0.0, 0.0]), np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(rotated(*q, *v).ravel()[1:], 4 * v)


# -- rotation-matrix ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def rotation_matrix():
    return derive.get("rotation-matrix")


def test_rotation_matrix_contract_shapes_and_symbols(rotation_matrix):
    rotation_matrix.check()
    assert rotation_matrix.main == "matrix"
    for key in ("matrix", "matrix_any_norm", "matrix_unit"):
        assert rotation_matrix.results[key].shape == (3, 3)
        assert _names(rotation_matrix.results[key]) == {"w", "x", "y", "z"}


def test_rotation_matrix_homogeneous_diagonal_as_slide_12(rotation_matrix):
    w, x, y, z = Q
    diagonal = [rotation_matrix.result[n, n] for n in range(3)]
    assert [sp.expand(e) for e in diagonal] == [
        w**2 + x**2 - y**2 - z**2,
        w**2 - x**2 + y**2 - z**2,
        w**2 - x**2 - y**2 + z**2,
    ]


def test_rotation_matrix_unit_form_typed_here(rotation_matrix):
    w, x, y, z = Q
    typed = sp.Matrix(
        [
            [1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)],
        ]
    )
    assert (rotation_matrix.results["matrix_unit"] - typed).applyfunc(sp.expand) == sp.zeros(3)


def test_rotation_matrix_matches_scipy_at_random_unit_quaternions(rotation_matrix):
    forms = {key: _numeric(value, Q) for key, value in rotation_matrix.results.items()}
    for q in _unit_quaternions(11):
        expected = Rotation.from_quat(_xyzw(q)).as_matrix()
        for key in ("matrix", "matrix_any_norm", "matrix_unit"):
            np.testing.assert_allclose(forms[key](*q), expected, atol=1e-12, err_msg=key)
        np.testing.assert_allclose(forms["matrix_any_norm"](*(0.3 * q)), expected, atol=1e-12)
        np.testing.assert_allclose(forms["matrix"](*(2 * q)), 4 * expected, atol=1e-12)


def test_rotation_matrix_proves_orthogonality_and_determinant(rotation_matrix):
    proven = " | ".join(s.text for s in rotation_matrix.steps if s.holds)
    assert "Rᵀ R = I" in proven and "det R = 1" in proven


# -- matrix-to-quaternion -------------------------------------------------------------------


@pytest.fixture(scope="module")
def shepperd():
    return derive.get("matrix-to-quaternion")


@pytest.fixture(scope="module")
def branches(shepperd):
    return {c: _numeric(shepperd.results[f"branch_{c}"], M) for c in "wxyz"}


def test_shepperd_contract_shapes_and_symbols(shepperd):
    shepperd.check()
    assert shepperd.slides == ()
    matrix = shepperd.results["branches"]
    assert matrix.shape == (4, 4)
    for column, c in enumerate("wxyz"):
        branch = shepperd.results[f"branch_{c}"]
        assert branch.shape == (4, 1)
        assert matrix[:, column] == branch
        assert _names(branch) <= {str(m) for m in M}


def test_shepperd_w_branch_is_textbook_formula(shepperd):
    m = matrix_symbols()
    s = 2 * sp.sqrt(1 + m[0, 0] + m[1, 1] + m[2, 2])
    typed = sp.Matrix(
        [s / 4, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    )
    assert sp.simplify(shepperd.results["branch_w"] - typed) == sp.zeros(4, 1)


def test_shepperd_branch_of_largest_component_inverts_scipy_matrix(branches):
    for q in _unit_quaternions(12, count=40):
        largest = int(np.argmax(np.abs(q)))
        q = q * np.sign(q[largest])
        matrix = Rotation.from_quat(_xyzw(q)).as_matrix()
        back = branches["wxyz"[largest]](*matrix.ravel()).ravel()
        np.testing.assert_allclose(back, q, atol=1e-12)


def test_shepperd_all_branches_agree_up_to_sign_on_a_generic_rotation(branches):
    q = np.array([0.5, -0.5, 0.5, 0.5])
    matrix = Rotation.from_quat(_xyzw(q)).as_matrix().ravel()
    for c in "wxyz":
        back = branches[c](*matrix).ravel()
        np.testing.assert_allclose(back * np.sign(back @ q), q, atol=1e-12)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_shepperd_half_turn_about_coordinate_axis(branches, axis):
    rotvec = {"x": [np.pi, 0, 0], "y": [0, np.pi, 0], "z": [0, 0, np.pi]}[axis]
    matrix = Rotation.from_rotvec(rotvec).as_matrix()
    expected = {"x": [0, 1, 0, 0], "y": [0, 0, 1, 0], "z": [0, 0, 0, 1]}[axis]
    np.testing.assert_allclose(branches[axis](*matrix.ravel()).ravel(), expected, atol=1e-12)
    assert 1 + np.trace(matrix) == pytest.approx(0, abs=1e-12)  # the w-branch's s would be 0


def test_shepperd_half_turn_about_oblique_axis(branches):
    axis = np.array([2.0, -3.0, 6.0]) / 7
    matrix = Rotation.from_rotvec(np.pi * axis).as_matrix()
    back = branches["z"](*matrix.ravel()).ravel()
    np.testing.assert_allclose(back, [0, *axis], atol=1e-12)


def test_shepperd_derives_the_ten_relations(shepperd):
    proven = {s.text for s in shepperd.steps if s.holds}
    for product in ("4w²", "4x²", "4y²", "4z²", "4wx", "4wy", "4wz", "4xy", "4xz", "4yz"):
        assert any(text.endswith(f"= {product}") for text in proven), product
