"""tf's LinearMath classes against tf's own rules, the numeric core and scipy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

import quatlearn
from quatlearn import scalar, tf

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

component = st.floats(-1.0, 1.0, allow_nan=False)
angle = st.floats(-math.pi, math.pi, allow_nan=False)
coordinate = st.floats(-10.0, 10.0, allow_nan=False)


@st.composite
def xyzw(draw, unit: bool = True) -> tuple[float, float, float, float]:
    q = np.array(draw(st.tuples(component, component, component, component)))
    assume(np.linalg.norm(q) > 0.1)
    return tuple(q / np.linalg.norm(q)) if unit else tuple(q)


vectors = st.tuples(coordinate, coordinate, coordinate)


def same_rotation(p: tf.Quaternion, q: tf.Quaternion, tol: float = 1e-12) -> bool:
    a, b = np.array(tuple(p.normalized())), np.array(tuple(q.normalized()))
    return min(np.abs(a - b).max(), np.abs(a + b).max()) <= tol


def same_angles(a, b, tol: float = 1e-9) -> bool:
    """Equal as turns: −π and π are the same roll."""
    difference = np.asarray(a) - np.asarray(b)
    return bool(np.all(np.abs(np.angle(np.exp(1j * difference))) <= tol))


def rows(m: tf.Matrix3x3) -> np.ndarray:
    return np.array([list(m.getRow(i)) for i in range(3)])


def wxyz(q: tf.Quaternion) -> tuple[float, float, float, float]:
    x, y, z, w = q
    return (w, x, y, z)


# -- Vector3 -------------------------------------------------------------------------------


def test_vector3_accessors_are_methods():
    v = tf.Vector3(1, 2, 3)
    assert (v.x(), v.y(), v.z()) == (1.0, 2.0, 3.0)
    assert (v.getX(), v.getY(), v.getZ()) == (1.0, 2.0, 3.0)
    v.setX(4)
    v.setY(5)
    v.setZ(6)
    assert v == tf.Vector3(4, 5, 6)
    assert repr(v) == "Vector3(4.0, 5.0, 6.0)"


def test_vector3_default_is_zero():
    assert tf.Vector3() == tf.Vector3(0, 0, 0)


@given(vectors, vectors)
def test_vector3_dot_and_cross_match_numpy(a, b):
    va, vb = tf.Vector3(*a), tf.Vector3(*b)
    assert va.dot(vb) == pytest.approx(np.dot(a, b), abs=1e-12)
    assert np.allclose(tuple(va.cross(vb)), np.cross(a, b), atol=1e-12)


@given(vectors)
def test_vector3_length_and_normalize(a):
    v = tf.Vector3(*a)
    assume(np.linalg.norm(a) > 1e-6)
    assert v.length() == pytest.approx(np.linalg.norm(a))
    assert v.length2() == pytest.approx(np.dot(a, a))
    assert np.allclose(tuple(v.normalized()), np.array(a) / np.linalg.norm(a))
    assert v.normalize() is v
    assert v.length() == pytest.approx(1.0)


def test_vector3_angle_obtuse_and_right():
    assert tf.Vector3(1, 0, 0).angle(tf.Vector3(-1, 1, 0)) == pytest.approx(3 * math.pi / 4)
    assert tf.Vector3(0, 2, 0).angle(tf.Vector3(0, 0, 5)) == pytest.approx(math.pi / 2)
    assert tf.Vector3(1, 0, 0).angle(tf.Vector3(-3, 0, 0)) == pytest.approx(math.pi)


@given(vectors, vectors)
def test_vector3_angle_matches_tf_acos_formula(a, b):
    assume(np.linalg.norm(a) > 1e-3 and np.linalg.norm(b) > 1e-3)
    cosine = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
    assume(abs(cosine) < 0.999)
    assert tf.Vector3(*a).angle(tf.Vector3(*b)) == pytest.approx(math.acos(cosine), abs=1e-9)


@given(vectors, vectors, angle)
def test_vector3_rotate_matches_scipy(v, axis, theta):
    assume(np.linalg.norm(axis) > 1e-3)
    expected = Rotation.from_rotvec(theta * np.array(axis) / np.linalg.norm(axis)).apply(v)
    rotated = tf.Vector3(*v).rotate(tf.Vector3(*axis), theta)
    assert np.allclose(tuple(rotated), expected, atol=1e-9)


def test_vector3_arithmetic():
    a, b = tf.Vector3(1, 2, 3), tf.Vector3(4, 5, 6)
    assert a + b == tf.Vector3(5, 7, 9)
    assert b - a == tf.Vector3(3, 3, 3)
    assert -a == tf.Vector3(-1, -2, -3)
    assert a * 2 == 2 * a == tf.Vector3(2, 4, 6)
    assert b / 2 == tf.Vector3(2, 2.5, 3)


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: tf.Vector3("1", 0, 0), r"Vector3\(\): x must be a real number; got '1'"),
        (lambda: tf.Vector3(0, math.nan, 0), r"Vector3\(\): y must be finite; got nan"),
        (lambda: tf.Vector3(0, 0, math.inf), r"Vector3\(\): z must be finite"),
        (lambda: tf.Vector3().normalized(), r"Vector3.normalized\(\): the zero vector"),
        (lambda: tf.Vector3(1, 0, 0).angle(tf.Vector3()), r"Vector3.angle\(\): the zero vector"),
        (lambda: tf.Vector3(1, 0, 0) / 0, r"Vector3 /: division by zero"),
        (lambda: tf.Vector3(1, 0, 0).dot((1, 0, 0)), r"Vector3.dot\(\): v must be a tf Vector3"),
    ],
)
def test_vector3_bad_input_is_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        make()


# -- Quaternion ----------------------------------------------------------------------------


def test_quaternion_is_x_first():
    q = tf.Quaternion(1, 2, 3, 4)
    assert (q.x(), q.y(), q.z(), q.w()) == (1.0, 2.0, 3.0, 4.0)
    assert (q.getX(), q.getY(), q.getZ(), q.getW()) == (1.0, 2.0, 3.0, 4.0)
    assert tuple(q) == (1.0, 2.0, 3.0, 4.0)


def test_quaternion_default_is_identity():
    assert tf.Quaternion() == tf.Quaternion.getIdentity() == tf.Quaternion(0, 0, 0, 1)


def test_quaternion_three_number_constructor_is_refused():
    with pytest.raises(TypeError, match=r"deprecated.*Y, X, Z.*setRPY.*setEuler"):
        tf.Quaternion(0.1, 0.2, 0.3)


def test_quaternion_wrong_arity_is_type_error():
    with pytest.raises(TypeError, match=r"expected \(x, y, z, w\), \(axis, angle\) or \(\)"):
        tf.Quaternion(1, 2)


def test_quaternion_hamilton_units_in_tf_order():
    i, j, k = tf.Quaternion(1, 0, 0, 0), tf.Quaternion(0, 1, 0, 0), tf.Quaternion(0, 0, 1, 0)
    assert i * j == k
    assert j * i == -k
    assert i * i == tf.Quaternion(0, 0, 0, -1)


@given(xyzw(unit=False), xyzw(unit=False))
def test_quaternion_product_matches_core_and_scipy(p, q):
    product = tf.Quaternion(*p) * tf.Quaternion(*q)
    core = scalar.multiply(wxyz(tf.Quaternion(*p)), wxyz(tf.Quaternion(*q)))
    assert np.allclose(wxyz(product), core, atol=1e-15)
    expected = (Rotation.from_quat(p) * Rotation.from_quat(q)).as_quat()
    assert same_rotation(product, tf.Quaternion(*expected), tol=1e-9)


@given(angle, angle, angle)
def test_quaternion_set_rpy_matches_scipy_fixed_xyz(roll, pitch, yaw):
    q = tf.Quaternion()
    q.setRPY(roll, pitch, yaw)
    expected = Rotation.from_euler("xyz", [roll, pitch, yaw]).as_quat()
    assert same_rotation(q, tf.Quaternion(*expected), tol=1e-12)


@given(angle, angle, angle)
def test_quaternion_set_euler_is_tf_yxz(yaw, pitch, roll):
    q = tf.Quaternion()
    q.setEuler(yaw, pitch, roll)
    expected = Rotation.from_euler("YXZ", [yaw, pitch, roll]).as_quat()
    assert same_rotation(q, tf.Quaternion(*expected), tol=1e-12)


def test_quaternion_set_euler_matches_tf_formula():
    """tf's Quaternion::setEuler, its four half-angle products (tf/LinearMath/Quaternion.h)."""
    yaw, pitch, roll = 0.3, -0.7, 1.1
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    expected = (
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        sr * cp * cy - cr * sp * sy,
        cr * cp * cy + sr * sp * sy,
    )
    q = tf.Quaternion()
    q.setEuler(yaw, pitch, roll)
    assert np.allclose(tuple(q), expected, rtol=0, atol=1e-15)


@given(vectors, angle)
def test_quaternion_set_rotation_divides_by_axis_length(axis, theta):
    assume(np.linalg.norm(axis) > 1e-3)
    q = tf.Quaternion(tf.Vector3(*axis), theta)
    expected = Rotation.from_rotvec(theta * np.array(axis) / np.linalg.norm(axis)).as_quat()
    assert np.allclose(tuple(q), expected, atol=1e-12) or np.allclose(tuple(q), -expected)
    assert q.w() == pytest.approx(math.cos(theta / 2))


def test_quaternion_set_rotation_zero_axis_is_value_error():
    with pytest.raises(ValueError, match=r"Quaternion.setRotation\(\): the zero axis"):
        tf.Quaternion(tf.Vector3(0, 0, 0), 1.0)


def test_inverse_is_tf_conjugate_not_true_inverse():
    q = tf.Quaternion(0, 0, 0.707, 0.707)  # slide 16: not unit
    assert q.inverse() == tf.Quaternion(-0.0, -0.0, -0.707, 0.707)
    product = q * q.inverse()
    assert tuple(product) == pytest.approx((0, 0, 0, q.length2()))
    true_inverse = quatlearn.inverse(wxyz(q))
    assert not np.allclose(true_inverse, wxyz(q.inverse()))
    assert np.allclose(scalar.multiply(wxyz(q), tuple(true_inverse)), (1, 0, 0, 0))


@given(xyzw())
def test_inverse_is_true_inverse_for_unit_quaternions(q):
    assert np.allclose(
        quatlearn.inverse(wxyz(tf.Quaternion(*q))), wxyz(tf.Quaternion(*q).inverse())
    )


@given(xyzw(unit=False))
def test_quaternion_length_normalize(q):
    tq = tf.Quaternion(*q)
    assert tq.length2() == pytest.approx(np.dot(q, q))
    assert tq.length() == pytest.approx(np.linalg.norm(q))
    assert tq.normalized().length() == pytest.approx(1.0)
    assert tq.normalize() is tq
    assert tq.length() == pytest.approx(1.0)


@given(xyzw(), xyzw())
def test_quaternion_angle_is_tf_half_angle(p, q):
    tp, tq = tf.Quaternion(*p), tf.Quaternion(*q)
    cosine = np.dot(p, q)
    assume(abs(cosine) < 0.999)
    assert tp.dot(tq) == pytest.approx(cosine)
    assert tp.angle(tq) == pytest.approx(math.acos(cosine), abs=1e-9)
    shortest = 2 * math.acos(abs(cosine))
    assert tp.angleShortestPath(tq) == pytest.approx(shortest, abs=1e-9)
    relative = Rotation.from_quat(p).inv() * Rotation.from_quat(q)
    assert tp.angleShortestPath(tq) == pytest.approx(relative.magnitude(), abs=1e-9)


def test_quaternion_angle_of_opposite_signs():
    q = tf.createQuaternionFromRPY(0.1, 0.2, 0.3)
    assert q.angleShortestPath(-q) == pytest.approx(0.0, abs=1e-7)
    assert q.angle(-q) == pytest.approx(math.pi)


@given(xyzw())
def test_get_angle_and_axis_match_tf_on_unit_quaternions(q):
    tq = tf.Quaternion(*q)
    assume(1 - tq.w() ** 2 > 1e-6)
    assert tq.getAngle() == pytest.approx(2 * math.acos(tq.w()), abs=1e-9)
    s = math.sqrt(1 - tq.w() ** 2)
    assert np.allclose(tuple(tq.getAxis()), np.array(q[:3]) / s, atol=1e-9)


def test_get_axis_of_identity_is_x():
    assert tf.Quaternion().getAxis() == tf.Vector3(1, 0, 0)
    assert tf.Quaternion().getAngle() == 0.0


@given(xyzw(), xyzw(), st.floats(0.0, 1.0))
def test_slerp_matches_scipy_and_takes_shortest_path(p, q, t):
    tp, tq = tf.Quaternion(*p), tf.Quaternion(*q)
    assume(tp.angleShortestPath(tq) > 1e-6)
    assume(abs(tp.dot(tq)) > 1e-6)  # at 180° both ways round are shortest
    ours = tp.slerp(tq, t)
    expected = Rotation.from_quat(p) * Rotation.from_rotvec(
        t * (Rotation.from_quat(p).inv() * Rotation.from_quat(q)).as_rotvec()
    )
    assert same_rotation(ours, tf.Quaternion(*expected.as_quat()), tol=1e-9)
    assert ours == tp.slerp(-tq, t)


def test_slerp_end_points_follow_tf():
    p = tf.createQuaternionFromRPY(0.1, 0.2, 0.3)
    q = -tf.createQuaternionFromRPY(1.0, -0.5, 2.0)
    assert p.dot(q) < 0
    assert np.allclose(tuple(p.slerp(q, 0.0)), tuple(p))
    assert np.allclose(tuple(p.slerp(q, 1.0)), tuple(-q))  # tf interpolates towards −q
    assert p.slerp(p, 0.5) == p  # angle exactly 0: tf returns *this


def test_quaternion_arithmetic_and_equality():
    a, b = tf.Quaternion(1, 2, 3, 4), tf.Quaternion(0.5, 0.5, 0.5, 0.5)
    assert a + b == tf.Quaternion(1.5, 2.5, 3.5, 4.5)
    assert a - b == tf.Quaternion(0.5, 1.5, 2.5, 3.5)
    assert a * 2 == 2 * a == tf.Quaternion(2, 4, 6, 8)
    assert a / 2 == tf.Quaternion(0.5, 1, 1.5, 2)
    assert a != -a  # tf compares components, not rotations


def test_quaternion_times_vector_is_tf_pure_product():
    q, v = tf.createQuaternionFromRPY(0.1, 0.2, 0.3), tf.Vector3(1, 2, 3)
    assert q * v == q * tf.Quaternion(1, 2, 3, 0)
    assert v * q == tf.Quaternion(1, 2, 3, 0) * q


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: tf.Quaternion(0, 0, 0, math.nan), r"Quaternion\(\): w must be finite"),
        (lambda: tf.Quaternion("x", 0, 0, 1), r"Quaternion\(\): x must be a real number"),
        (lambda: tf.Quaternion(0, 0, 0, 0).normalized(), r"the zero quaternion is not a rotation"),
        (lambda: tf.Quaternion(0, 0, 0, 0).getAngle(), r"Quaternion.getAngle\(\): the zero"),
        (lambda: tf.Quaternion().angle(tf.Quaternion(0, 0, 0, 0)), r"Quaternion.angle\(\)"),
        (lambda: tf.Quaternion().setRPY(0, None, 0), r"setRPY\(\): pitch must be a real number"),
        (lambda: tf.Quaternion() / 0, r"Quaternion /: division by zero"),
        (lambda: tf.Quaternion().slerp(tf.Quaternion(), math.nan), r"slerp\(\): t must be finite"),
    ],
)
def test_quaternion_bad_input_is_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        make()


# -- quatRotate ----------------------------------------------------------------------------


@given(xyzw(), vectors)
def test_quat_rotate_matches_core_for_unit_quaternions(q, v):
    rotated = tf.quatRotate(tf.Quaternion(*q), tf.Vector3(*v))
    assert np.allclose(tuple(rotated), scalar.rotate(wxyz(tf.Quaternion(*q)), v), atol=1e-9)


def test_quat_rotate_scales_by_length2_like_tf():
    q = tf.Quaternion(0, 0, 1, 1)  # 90° about z, length² 2
    assert tf.quatRotate(q, tf.Vector3(1, 0, 0)) == tf.Vector3(0, 2, 0)
    assert np.allclose(scalar.rotate(wxyz(q), (1, 0, 0)), (0, 1, 0))


# -- Matrix3x3 -----------------------------------------------------------------------------


@given(xyzw(unit=False))
def test_matrix_from_quaternion_divides_by_length2(q):
    m = rows(tf.Matrix3x3(tf.Quaternion(*q)))
    assert np.allclose(m, Rotation.from_quat(q).as_matrix(), atol=1e-12)
    assert np.allclose(m, scalar.to_matrix(wxyz(tf.Quaternion(*q))), atol=1e-15)
    assert np.allclose(m @ m.T, np.eye(3), atol=1e-12)


def test_matrix_from_nine_numbers_is_row_major():
    m = tf.Matrix3x3(1, 2, 3, 4, 5, 6, 7, 8, 9)
    assert m.getRow(1) == m[1] == tf.Vector3(4, 5, 6)
    assert m.getColumn(2) == tf.Vector3(3, 6, 9)
    assert m.transpose().getRow(0) == tf.Vector3(1, 4, 7)


@given(angle, angle, angle)
def test_matrix_set_rpy_matches_scipy(roll, pitch, yaw):
    m = tf.Matrix3x3()
    m.setRPY(roll, pitch, yaw)
    assert np.allclose(
        rows(m), Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix(), atol=1e-12
    )
    other = tf.Matrix3x3()
    other.setEulerYPR(yaw, pitch, roll)
    assert other == m


@given(angle, st.floats(-1.5, 1.5), angle)
def test_get_rpy_matches_scipy_away_from_gimbal_lock(roll, pitch, yaw):
    m = tf.Matrix3x3()
    m.setRPY(roll, pitch, yaw)
    assert same_angles(m.getRPY(), (roll, pitch, yaw))
    assert same_angles(m.getRPY(), Rotation.from_matrix(rows(m)).as_euler("xyz"))
    assert m.getEulerYPR() == m.getRPY()[::-1]


@given(angle, st.floats(-1.5, 1.5), angle)
def test_get_rpy_second_solution_is_the_same_rotation(roll, pitch, yaw):
    m = tf.Matrix3x3()
    m.setRPY(roll, pitch, yaw)
    r2, p2, y2 = m.getRPY(solution_number=2)
    assert p2 == pytest.approx(math.pi - pitch, abs=1e-9)
    again = tf.Matrix3x3()
    again.setRPY(r2, p2, y2)
    assert np.allclose(rows(again), rows(m), atol=1e-9)


def test_get_rpy_solution_number_must_be_1_or_2():
    with pytest.raises(ValueError, match=r"solution_number must be 1 or 2; got 3"):
        tf.Matrix3x3().getRPY(3)


@pytest.mark.parametrize(
    "corner",
    [
        (0.5, 0.5, 0.5, -0.5),
        (0.5, 0.5, 0.5, 0.5),
        (0.5, -0.5, 0.5, 0.5),
        (0.5, 0.5, -0.5, 0.5),
        (-0.5, 0.5, 0.5, 0.5),
    ],
)
def test_tf_corner_cases_survive_rpy_round_trip(corner):
    """tf/test/quaternion.cpp's testQuatRPY: via the quaternion and via the matrix, 1e-5."""
    baseline = tf.Quaternion(*corner).normalized()
    roll, pitch, yaw = tf.Matrix3x3(baseline).getRPY()
    q = tf.Quaternion()
    q.setRPY(roll, pitch, yaw)
    assert q.angleShortestPath(baseline) == pytest.approx(0.0, abs=1e-5)
    m = tf.Matrix3x3()
    m.setRPY(roll, pitch, yaw)
    assert m.getRotation().angleShortestPath(baseline) == pytest.approx(0.0, abs=1e-5)


def test_get_rpy_exact_gimbal_lock_sets_yaw_zero():
    for pitch, combined in ((math.pi / 2, 0.3 - 0.2), (-math.pi / 2, 0.3 + 0.2)):
        m = tf.Matrix3x3()
        m.setRPY(0.3, pitch, 0.2)
        assert abs(m.getRow(2).x()) == 1.0
        roll, got_pitch, yaw = m.getRPY()
        assert (roll, got_pitch, yaw) == pytest.approx((combined, pitch, 0.0), abs=1e-12)
        assert type(yaw) is float
        again = tf.Matrix3x3()
        again.setRPY(roll, got_pitch, yaw)
        assert np.allclose(rows(again), rows(m), atol=1e-12)


def test_get_rpy_near_gimbal_lock_pitfall_and_robust_core():
    """tf takes its gimbal branch only at |m20| == 1 exactly (Matrix3x3.h, getEulerYPR).

    Slide 17's roll 0.2 and yaw 1.0 with pitch 90°: the matrix built from the quaternion
    has m20 a rounding error short of −1, tf's regular branch divides rounding noise by
    cos(pitch) ≈ 1e-8, and the round trip is off by degrees. ``quatlearn.to_rpy`` (the
    core, robust half-angle formulas) gets the rotation back to 1e-12.
    """
    worst_tf, worst_core, hair_short = 0.0, 0.0, 0
    for roll in (0.1, 0.2, 0.3, 0.5, 1.0):
        for yaw in (0.1, 0.2, 0.3, 0.5, 1.0):
            q = tf.createQuaternionFromRPY(roll, math.pi / 2, yaw)
            m = tf.Matrix3x3(q)
            if abs(m.getRow(2).x()) != 1.0:
                hair_short += 1
            back = tf.createQuaternionFromRPY(*m.getRPY())
            worst_tf = max(worst_tf, back.angleShortestPath(q))
            core = tf.createQuaternionFromRPY(*quatlearn.to_rpy(wxyz(q)))
            worst_core = max(worst_core, core.angleShortestPath(q))
    assert hair_short > 0
    assert math.degrees(worst_tf) > 1.0
    assert worst_core < 1e-12


def test_get_rotation_uses_tf_branch_and_sign():
    q = tf.Quaternion(0.1, -0.7, 0.2, -0.5).normalized()  # w < 0
    m = tf.Matrix3x3(q)
    got = m.getRotation()
    assert same_rotation(got, q)
    assert got.w() > 0  # trace > 0: the w branch, w positive
    half_turn = tf.Matrix3x3(tf.Quaternion(0.0, -1.0, 0.0, 0.0))
    assert half_turn.getRotation() == tf.Quaternion(0, 1, 0, 0)  # y branch, y positive
    out = tf.Quaternion()
    assert m.getRotation(out) == out == got


@given(xyzw())
def test_get_rotation_round_trip(q):
    tq = tf.Quaternion(*q)
    assert same_rotation(tf.Matrix3x3(tq).getRotation(), tq, tol=1e-12)


@given(xyzw(), xyzw(), vectors)
def test_matrix_products(p, q, v):
    mp, mq = tf.Matrix3x3(tf.Quaternion(*p)), tf.Matrix3x3(tf.Quaternion(*q))
    assert np.allclose(rows(mp * mq), rows(mp) @ rows(mq), atol=1e-12)
    assert np.allclose(tuple(mp * tf.Vector3(*v)), rows(mp) @ np.array(v), atol=1e-9)
    assert np.allclose(rows(mp * mq), rows(tf.Matrix3x3(tf.Quaternion(*p) * tf.Quaternion(*q))))


def test_matrix_inverse_and_singular():
    m = tf.Matrix3x3(2, 0, 0, 0, 4, 0, 1, 0, 1)
    assert np.allclose(rows(m.inverse()), np.linalg.inv(rows(m)))
    with pytest.raises(ValueError, match=r"Matrix3x3.inverse\(\): the matrix is singular"):
        tf.Matrix3x3(1, 2, 3, 2, 4, 6, 0, 0, 1).inverse()


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: tf.Matrix3x3(tf.Quaternion(0, 0, 0, 0)), r"setRotation\(\): the zero quaternion"),
        (lambda: tf.Matrix3x3(*[0.0] * 8, math.nan), r"setValue\(\): entry 8 must be finite"),
        (lambda: tf.Matrix3x3().getRow(3), r"getRow\(\): i must be 0, 1 or 2; got 3"),
        (lambda: tf.Matrix3x3() * 2, r"Matrix3x3 \*: the right operand must be a tf Matrix3x3"),
    ],
)
def test_matrix_bad_input_is_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        make()


# -- Transform -----------------------------------------------------------------------------


def transform(q, origin) -> tf.Transform:
    return tf.Transform(tf.Quaternion(*q), tf.Vector3(*origin))


@given(xyzw(), vectors, vectors)
def test_transform_applies_rotation_then_translation(q, origin, v):
    t = transform(q, origin)
    expected = Rotation.from_quat(q).apply(v) + np.array(origin)
    assert np.allclose(tuple(t * tf.Vector3(*v)), expected, atol=1e-9)
    assert t(tf.Vector3(*v)) == t * tf.Vector3(*v)


@given(xyzw(), vectors, xyzw(), vectors, vectors)
def test_transform_composition_and_inverse(q1, o1, q2, o2, v):
    t1, t2, point = transform(q1, o1), transform(q2, o2), tf.Vector3(*v)
    assert np.allclose(tuple((t1 * t2) * point), tuple(t1 * (t2 * point)), atol=1e-9)
    assert np.allclose(tuple(t1.inverse() * (t1 * point)), v, atol=1e-9)
    assert np.allclose(
        tuple(t1.inverseTimes(t2) * point), tuple(t1.inverse() * (t2 * point)), atol=1e-9
    )
    product = tf.Transform()
    product.mult(t1, t2)
    assert product == t1 * t2


def test_transform_times_quaternion_rotates_it():
    t = transform(tf.createQuaternionFromYaw(0.5), (1, 2, 3))
    q = tf.createQuaternionFromRPY(0.1, 0.2, 0.3)
    assert t * q == t.getRotation() * q


def test_transform_identity_and_setters():
    t = transform(tf.createQuaternionFromYaw(0.5), (1, 2, 3))
    assert t.getOrigin() == tf.Vector3(1, 2, 3)
    assert same_rotation(t.getRotation(), tf.createQuaternionFromYaw(0.5))
    t.setIdentity()
    assert t == tf.Transform.getIdentity() == tf.Transform()
    t.setBasis(tf.Matrix3x3(tf.createQuaternionFromYaw(0.5)))
    assert same_rotation(t.getRotation(), tf.createQuaternionFromYaw(0.5))


def test_transform_get_origin_is_a_reference_setters_store_copies():
    t = tf.Transform()
    t.getOrigin().setX(2.0)  # tf returns a reference: this changes t
    assert t.getOrigin() == tf.Vector3(2, 0, 0)
    basis = t.getBasis()
    t.setRotation(tf.createQuaternionFromYaw(1.0))
    assert basis == tf.Matrix3x3.getIdentity()  # taken before: keeps its value


@pytest.mark.parametrize(
    "make, message",
    [
        (
            lambda: tf.Transform().setOrigin(tf.Quaternion()),
            r"setOrigin\(\): origin must be a tf Vector3",
        ),
        (
            lambda: tf.Transform().setRotation(tf.Vector3()),
            r"setRotation\(\): q must be a tf Quaternion",
        ),
        (lambda: tf.Transform(tf.Quaternion(0, 0, 0, 0)), r"the zero quaternion is not a rotation"),
        (lambda: tf.Transform() * 3, r"Transform \*: the right operand must be a tf Transform"),
    ],
)
def test_transform_bad_input_is_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        make()
