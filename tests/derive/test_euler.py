"""The euler-angles derivation: 24 conventions, slide 13 as 'sxyz', the way back from a matrix."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from quatlearn import derive
from quatlearn._axes import AXES, convention
from quatlearn.derive.euler import angle_symbols, mapped_quaternion, permutation_matrix
from quatlearn.derive.slides import slide_13_rpy
from quatlearn.derive.symbols import matrix_symbols, rpy_symbols

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation


@pytest.fixture(scope="module")
def euler():
    return derive.get("euler-angles")


def _numeric(expr, symbols):
    return sp.lambdify(symbols, expr, "numpy")


def test_registered_after_quaternion_to_rpy():
    names = derive.names()
    assert names.index("quaternion-to-rpy") < names.index("euler-angles") < names.index("slerp")


def test_check_against_slide_13(euler):
    euler.check()
    phi, theta, psi = rpy_symbols()
    a_i, a_j, a_k = angle_symbols()
    sxyz = euler.results["quaternion_tait_bryan"].subs({a_i: phi, a_j: theta, a_k: psi})
    assert sp.expand(sxyz - slide_13_rpy()) == sp.zeros(4, 1)


def test_results_have_the_documented_shapes(euler):
    shapes = {name: value.shape for name, value in euler.results.items() if value.is_Matrix}
    assert shapes == {
        "quaternion_tait_bryan": (4, 1),
        "quaternion_proper": (4, 1),
        "matrix_tait_bryan": (3, 3),
        "matrix_proper": (3, 3),
        "angles_tait_bryan": (3, 1),
        "angles_tait_bryan_locked": (3, 1),
        "angles_proper": (3, 1),
        "angles_proper_locked": (3, 1),
        "tf_pitch_solutions": (2, 1),
        "tf_roll_yaw": (2, 1),
        "tf_locked_down": (3, 1),
        "tf_locked_up": (3, 1),
    }


def test_every_convention_has_a_proven_claim(euler):
    proven = [step.text for step in euler.steps if step.holds]
    for name in AXES:
        assert any(text.startswith(f"'{name}' is the canonical") for text in proven)


@pytest.mark.parametrize("name", list(AXES))
def test_mapped_quaternion_matches_scipy(euler, name):
    """scipy: lower-case axes are extrinsic (static frame), upper-case intrinsic (rotating)."""
    conv = convention(name)
    canonical = euler.results["quaternion_proper" if conv.repetition else "quaternion_tait_bryan"]
    angles = angle_symbols()
    q = _numeric(mapped_quaternion(canonical, conv, angles), angles)
    seq = name[1:] if name[0] == "s" else name[1:].upper()
    rng = np.random.default_rng(13)
    for ai, aj, ak in rng.uniform(-np.pi, np.pi, size=(20, 3)):
        w, x, y, z = np.ravel(q(ai, aj, ak))
        expected = Rotation.from_euler(seq, [ai, aj, ak]).as_quat()  # x, y, z, w
        ours = np.array([x, y, z, w])
        assert np.allclose(ours, expected) or np.allclose(ours, -expected)


def test_wrong_convention_table_entry_would_fail(euler):
    """The per-convention claims test the table: a wrong parity gives a different product."""
    angles = angle_symbols()
    canonical = euler.results["quaternion_tait_bryan"]
    right = mapped_quaternion(canonical, convention("sxzy"), angles)
    wrong = mapped_quaternion(canonical, convention("sxyz")._replace(j=2, k=1), angles)
    assert sp.expand(right - wrong) != sp.zeros(4, 1)


def test_matrix_angles_round_trip_tait_bryan(euler):
    angles = angle_symbols()
    m = matrix_symbols()
    matrix = _numeric(euler.results["matrix_tait_bryan"], angles)
    back = _numeric(euler.results["angles_tait_bryan"], list(m))
    for ai, aj, ak in [(0.2, 0.5, 1.0), (-3.0, -1.5, 3.1), (1.0, 1.4, -2.0)]:
        assert np.allclose(np.ravel(back(*np.ravel(matrix(ai, aj, ak)))), [ai, aj, ak])


def test_matrix_angles_round_trip_proper(euler):
    angles = angle_symbols()
    m = matrix_symbols()
    matrix = _numeric(euler.results["matrix_proper"], angles)
    back = _numeric(euler.results["angles_proper"], list(m))
    for ai, aj, ak in [(0.2, 0.5, 1.0), (-3.0, 3.0, 3.1), (1.0, 0.1, -2.0)]:
        assert np.allclose(np.ravel(back(*np.ravel(matrix(ai, aj, ak)))), [ai, aj, ak])


def test_locked_branch_keeps_the_rotation(euler):
    angles = angle_symbols()
    m = matrix_symbols()
    matrix = _numeric(euler.results["matrix_tait_bryan"], angles)
    locked = _numeric(euler.results["angles_tait_bryan_locked"], list(m))
    for pitch in (np.pi / 2, -np.pi / 2):
        original = np.asarray(matrix(0.3, pitch, -0.4), dtype=float)
        again = np.asarray(matrix(*np.ravel(locked(*original.ravel()))), dtype=float)
        assert np.allclose(original, again)


def test_gimbal_tests_are_scalars(euler):
    m = matrix_symbols()
    assert euler.results["cos_tait_bryan"] == sp.sqrt(m[0, 0] ** 2 + m[1, 0] ** 2)
    assert euler.results["sin_proper"] == sp.sqrt(m[0, 1] ** 2 + m[0, 2] ** 2)


def test_permutation_matrix_relabels_axes():
    p = permutation_matrix(convention("syzx"))
    assert p * sp.Matrix([1, 0, 0]) == sp.Matrix([0, 1, 0])
    assert p.det() == 1
    assert permutation_matrix(convention("syxz")).det() == -1
