"""The slides' tf and message examples (slides 15–20), in Python, with tf's numbers."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import sympy as sp

from quatlearn import msgs, tf
from quatlearn.derive.slides import (
    SLIDE_15_IDENTITY_XYZW,
    SLIDE_15_ORIGIN,
    SLIDE_16_YAW_90_XYZW,
    SLIDE_17_RPY,
    slide_13_rpy,
)
from quatlearn.derive.symbols import rpy_symbols

#: The C++ of slides 15, 16, 17 and 20, exactly as printed.
SLIDE_CPP = """\
// Declare a tf::Transform class instance
tf::Transform transform;

// Set the translation to 1 meter in x
transform.setOrigin(tf::Vector3(1, 0, 0));

// Set rotation to identity
transform.setRotation(tf::Quaternion(0, 0, 0, 1));
identity = transform.getBasis();

transform.setRotation(tf::Quaternion(0, 0, 0.707, 0.707));
yaw_direct = transform.getBasis();

transform.setRotation(tf::createQuaternionFromYaw(M_PI / 2));
yaw_function = transform.getBasis();

transform.setRotation(tf::createQuaternionFromRPY(0.2, 0.5, 1.0));

// Declare quaternion message structure
geometry_msgs::Quaternion q;

// Set a yaw angle
q = tf::createQuaternionMsgFromYaw(M_PI / 2);
q_yaw = q;

// Set arbitrary RPY angles
q = tf::createQuaternionMsgFromRPY(0.2, 0.5, 1.0);
"""


def cpp_to_python(cpp: str) -> str:
    """Four mechanical rules: comments, namespaces, declarations, semicolons."""
    python = []
    for line in cpp.splitlines():
        line = line.replace("//", "#").replace("::", ".").rstrip(";")
        declaration = re.fullmatch(r"([\w.]+) (\w+)", line)
        python.append(f"{declaration[2]} = {declaration[1]}()" if declaration else line)
    return "\n".join(python)


def slide_13(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """Slide 13's printed formula, x-first."""
    w, x, y, z = sp.lambdify(rpy_symbols(), list(slide_13_rpy()))(roll, pitch, yaw)
    return (x, y, z, w)


def test_slide_cpp_runs_almost_verbatim():
    namespace = {"tf": tf, "geometry_msgs": msgs, "M_PI": math.pi}
    exec(cpp_to_python(SLIDE_CPP), namespace)
    transform, q = namespace["transform"], namespace["q"]
    assert namespace["identity"] == tf.Matrix3x3.getIdentity()
    assert transform.getOrigin() == tf.Vector3(*SLIDE_15_ORIGIN)
    yaw_90 = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    for name in ("yaw_direct", "yaw_function"):
        rows = [list(namespace[name].getRow(i)) for i in range(3)]
        assert np.allclose(rows, yaw_90, atol=1e-15)
    assert np.allclose(tuple(transform.getRotation()), slide_13(*SLIDE_17_RPY))
    assert isinstance(q, msgs.Quaternion)
    assert np.allclose((q.x, q.y, q.z, q.w), slide_13(*SLIDE_17_RPY))
    assert np.allclose((namespace["q_yaw"].z, namespace["q_yaw"].w), (math.sqrt(0.5),) * 2)


def test_slide_15_identity_transform_moves_by_origin():
    transform = tf.Transform()
    transform.setOrigin(tf.Vector3(*SLIDE_15_ORIGIN))
    transform.setRotation(tf.Quaternion(*SLIDE_15_IDENTITY_XYZW))
    assert transform * tf.Vector3(0, 2, 3) == tf.Vector3(1, 2, 3)
    assert transform.getRotation() == tf.Quaternion(0, 0, 0, 1)


def test_slide_16_rounded_quaternion_is_not_unit():
    q = tf.Quaternion(*SLIDE_16_YAW_90_XYZW)
    assert q.length2() == pytest.approx(2 * 0.707**2)
    assert q.length2() != 1.0


def test_slide_16_rounded_quaternion_still_gives_exact_rotation():
    """tf's setRotation divides by length2: 0.707 is rounded, the rotation is exact."""
    transform = tf.Transform()
    transform.setRotation(tf.Quaternion(*SLIDE_16_YAW_90_XYZW))
    assert transform * tf.Vector3(1, 0, 0) == tf.Vector3(0, 1, 0)
    assert transform.getRotation().length() == pytest.approx(1.0, abs=1e-15)


def test_slide_16_both_ways_agree():
    by_hand = tf.Transform(tf.Quaternion(*SLIDE_16_YAW_90_XYZW))
    by_function = tf.Transform(tf.createQuaternionFromYaw(math.pi / 2))
    for v in (tf.Vector3(1, 0, 0), tf.Vector3(0.3, -2, 5)):
        assert np.allclose(tuple(by_hand * v), tuple(by_function * v), atol=1e-15)
    q = tf.createQuaternionFromYaw(math.pi / 2)
    assert np.allclose(tuple(q), (0, 0, math.sqrt(0.5), math.sqrt(0.5)), atol=1e-16)
    # the slide's rounded numbers are 1.5e-4 away from the exact quaternion
    assert abs(q.w() - 0.707) == pytest.approx(1.0678e-4, rel=1e-3)


def test_slide_17_rpy_matches_slide_13_formula():
    q = tf.createQuaternionFromRPY(*SLIDE_17_RPY)
    assert np.allclose(tuple(q), slide_13(*SLIDE_17_RPY), rtol=0, atol=1e-15)
    assert np.allclose(
        tuple(q), (-0.0331307929908195, 0.2624074721750047, 0.4405251158074932, 0.8578941026987645)
    )


def test_slide_17_get_rpy_gives_the_angles_back():
    roll, pitch, yaw = tf.Matrix3x3(tf.createQuaternionFromRPY(*SLIDE_17_RPY)).getRPY()
    assert (roll, pitch, yaw) == pytest.approx(SLIDE_17_RPY, abs=1e-14)


def test_slide_20_messages():
    q = msgs.Quaternion()
    q = tf.createQuaternionMsgFromYaw(math.pi / 2)
    assert (q.x, q.y) == (0.0, 0.0)
    assert (q.z, q.w) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    q = tf.createQuaternionMsgFromRPY(*SLIDE_17_RPY)
    assert (q.x, q.y, q.z, q.w) == pytest.approx(slide_13(*SLIDE_17_RPY), abs=1e-15)
    assert q == tf.createQuaternionMsgFromRollPitchYaw(*SLIDE_17_RPY)


def test_slide_20_message_prints_as_rostopic_echo():
    text = msgs.to_yaml(tf.createQuaternionMsgFromYaw(math.pi / 2))
    assert text == "x: 0.0\ny: 0.0\nz: 0.7071067811865475\nw: 0.7071067811865476"
