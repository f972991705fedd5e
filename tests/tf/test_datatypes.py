"""tf's free functions (transform_datatypes.h): quaternion helpers and message conversions."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from quatlearn import msgs, tf

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

angle = st.floats(-math.pi, math.pi, allow_nan=False)


def test_create_quaternion_from_rpy_is_set_rpy():
    q = tf.Quaternion()
    q.setRPY(0.2, 0.5, 1.0)
    assert tf.createQuaternionFromRPY(0.2, 0.5, 1.0) == q


@given(angle)
def test_create_quaternion_from_yaw_is_rotation_about_z(yaw):
    q = tf.createQuaternionFromYaw(yaw)
    assert tuple(q) == pytest.approx((0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)), abs=1e-15)


def test_create_identity_quaternion():
    assert tf.createIdentityQuaternion() == tf.Quaternion(0, 0, 0, 1)


@given(angle, angle, angle)
def test_quaternion_msg_from_roll_pitch_yaw_matches_scipy(roll, pitch, yaw):
    msg = tf.createQuaternionMsgFromRollPitchYaw(roll, pitch, yaw)
    expected = Rotation.from_euler("xyz", [roll, pitch, yaw]).as_quat()
    ours = np.array([msg.x, msg.y, msg.z, msg.w])
    assert np.allclose(ours, expected, atol=1e-12) or np.allclose(ours, -expected, atol=1e-12)


def test_create_quaternion_msg_from_rpy_is_slide_20_alias():
    assert tf.createQuaternionMsgFromRPY(0.2, 0.5, 1.0) == tf.createQuaternionMsgFromRollPitchYaw(
        0.2, 0.5, 1.0
    )
    assert "does not declare" in tf.createQuaternionMsgFromRPY.__doc__


def test_create_quaternion_msg_from_yaw():
    msg = tf.createQuaternionMsgFromYaw(math.pi / 2)
    assert isinstance(msg, msgs.Quaternion)
    assert (msg.x, msg.y, msg.z, msg.w) == pytest.approx((0, 0, math.sqrt(0.5), math.sqrt(0.5)))


@given(angle, st.floats(-1.5, 1.5), angle)
def test_get_yaw_of_quaternion_and_message(roll, pitch, yaw):
    q = tf.createQuaternionFromRPY(roll, pitch, yaw)
    for got in (tf.getYaw(q), tf.getYaw(tf.quaternionTFToMsg(q))):
        assert abs(math.remainder(got - yaw, 2 * math.pi)) < 1e-9  # −π and π are one yaw


def test_quaternion_msg_to_tf_unit_is_silent():
    msg = msgs.Quaternion(0.0, 0.0, 0.6, 0.8)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert tf.quaternionMsgToTF(msg) == tf.Quaternion(0, 0, 0.6, 0.8)


def test_quaternion_msg_to_tf_warns_and_normalizes_like_tf():
    with pytest.warns(UserWarning, match="MSG to TF: Quaternion Not Properly Normalized"):
        q = tf.quaternionMsgToTF(msgs.Quaternion(0, 0, 0, 2))
    assert q == tf.Quaternion(0, 0, 0, 1)


def test_quaternion_msg_to_tf_tolerance_is_tfs():
    """tf normalises only when |length² − 1| > 0.1: slide 16's rounded 0.707 stays as it is."""
    assert tf.QUATERNION_TOLERANCE == 0.1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        q = tf.quaternionMsgToTF(msgs.Quaternion(0, 0, 0.707, 0.707))
    assert q == tf.Quaternion(0, 0, 0.707, 0.707)


def test_quaternion_tf_to_msg_warns_and_normalizes_like_tf():
    with pytest.warns(UserWarning, match="TF to MSG: Quaternion Not Properly Normalized"):
        msg = tf.quaternionTFToMsg(tf.Quaternion(0, 0, 3, 4))
    assert (msg.x, msg.y, msg.z, msg.w) == pytest.approx((0, 0, 0.6, 0.8))


def test_conversions_fill_the_output_argument_like_cpp():
    q = tf.Quaternion()
    returned = tf.quaternionMsgToTF(msgs.Quaternion(0, 0, 0.6, 0.8), q)
    assert returned is q and q == tf.Quaternion(0, 0, 0.6, 0.8)
    msg = msgs.Quaternion()
    assert tf.quaternionTFToMsg(q, msg) is msg and msg == msgs.Quaternion(0, 0, 0.6, 0.8)
    v = tf.Vector3()
    assert tf.pointMsgToTF(msgs.Point(1, 2, 3), v) is v and v == tf.Vector3(1, 2, 3)
    pose = msgs.Pose()
    t = tf.Transform(tf.Quaternion(0, 0, 0.6, 0.8), tf.Vector3(1, 2, 3))
    assert tf.poseTFToMsg(t, pose) is pose and pose.position == msgs.Point(1, 2, 3)


def test_point_and_vector3_round_trip():
    assert tf.pointTFToMsg(tf.pointMsgToTF(msgs.Point(1, 2, 3))) == msgs.Point(1, 2, 3)
    assert tf.vector3TFToMsg(tf.vector3MsgToTF(msgs.Vector3(4, 5, 6))) == msgs.Vector3(4, 5, 6)
    assert tf.Point is tf.Vector3 and tf.Pose is tf.Transform


@given(angle, angle, angle)
def test_pose_round_trip(roll, pitch, yaw):
    orientation = tf.createQuaternionMsgFromRollPitchYaw(roll, pitch, yaw)
    pose = msgs.Pose(msgs.Point(1, -2, 3), orientation)
    back = tf.poseTFToMsg(tf.poseMsgToTF(pose))
    assert back.position == pose.position
    ours = np.array(
        [back.orientation.x, back.orientation.y, back.orientation.z, back.orientation.w]
    )
    expected = np.array([orientation.x, orientation.y, orientation.z, orientation.w])
    assert np.allclose(ours, expected, atol=1e-12) or np.allclose(ours, -expected, atol=1e-12)


def test_pose_msg_to_tf_applies_the_pose():
    pose = msgs.Pose(msgs.Point(1, 0, 0), tf.createQuaternionMsgFromYaw(math.pi / 2))
    moved = tf.poseMsgToTF(pose) * tf.Vector3(1, 0, 0)
    assert np.allclose(tuple(moved), (1, 1, 0), atol=1e-15)


def test_transform_msg_round_trip():
    msg = msgs.Transform(msgs.Vector3(1, 2, 3), msgs.Quaternion(0, 0, 0.6, 0.8))
    back = tf.transformTFToMsg(tf.transformMsgToTF(msg))
    assert back.translation == msg.translation
    assert (back.rotation.z, back.rotation.w) == pytest.approx((0.6, 0.8))


def test_pose_with_ros1_default_orientation_is_value_error():
    with pytest.raises(
        ValueError, match=r"poseMsgToTF\(\): the orientation is the zero quaternion"
    ):
        tf.poseMsgToTF(msgs.Pose())


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: tf.quaternionMsgToTF((0, 0, 0, 1)), r"msg must be a geometry_msgs/Quaternion"),
        (lambda: tf.pointMsgToTF(msgs.Vector3()), r"msg must be a geometry_msgs/Point"),
        (lambda: tf.quaternionTFToMsg(msgs.Quaternion()), r"bt must be a tf Quaternion"),
        (lambda: tf.getYaw((0, 0, 0, 1)), r"getYaw\(\): q must be a tf Quaternion"),
        (lambda: tf.createQuaternionFromRPY(0, "1", 0), r"pitch must be a real number"),
        (lambda: tf.createQuaternionFromYaw(math.nan), r"yaw must be finite"),
    ],
)
def test_bad_input_is_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


ISSUE_NAMES = {
    tf.Vector3: "x y z getX getY getZ setX setY setZ dot cross length length2 normalized "
    "normalize angle rotate __add__ __sub__ __mul__ __truediv__",
    tf.Quaternion: "x y z w setRPY setRotation getAngle getAxis length length2 normalize "
    "normalized inverse dot angle angleShortestPath slerp getIdentity __mul__ __add__ "
    "__sub__ __truediv__ __eq__",
    tf.Matrix3x3: "getRPY setRPY getRotation inverse transpose getRow __mul__",
    tf.Transform: "setOrigin setRotation getOrigin getRotation getBasis setIdentity "
    "getIdentity inverse __mul__",
}
FREE_FUNCTIONS = (
    "createQuaternionFromYaw createQuaternionFromRPY createIdentityQuaternion "
    "createQuaternionMsgFromYaw createQuaternionMsgFromRollPitchYaw createQuaternionMsgFromRPY "
    "getYaw quatRotate quaternionMsgToTF quaternionTFToMsg pointMsgToTF pointTFToMsg "
    "poseMsgToTF poseTFToMsg vector3MsgToTF vector3TFToMsg"
)


@pytest.mark.parametrize("cls", list(ISSUE_NAMES), ids=lambda cls: cls.__name__)
def test_every_tf_method_name_exists(cls):
    assert [
        name for name in ISSUE_NAMES[cls].split() if not callable(getattr(cls, name, None))
    ] == []


def test_every_tf_free_function_exists_and_is_exported():
    assert [name for name in FREE_FUNCTIONS.split() if name not in tf.__all__] == []
    assert all(callable(getattr(tf, name)) for name in FREE_FUNCTIONS.split())
