"""tf's free functions from ``tf/transform_datatypes.h``: quaternion helpers and message conversion.

C++ returns results through reference arguments (``tf::quaternionMsgToTF(msg, q)``); here
every conversion returns its result, and also fills the optional second argument when
one is given, so both ``q = quaternionMsgToTF(msg)`` and the C++ form work.
"""

from __future__ import annotations

import warnings

from .. import msgs
from ._linearmath import Matrix3x3, Quaternion, Transform, Vector3, _is

__all__ = [
    "QUATERNION_TOLERANCE",
    "createQuaternionFromYaw",
    "createQuaternionFromRPY",
    "createIdentityQuaternion",
    "createQuaternionMsgFromYaw",
    "createQuaternionMsgFromRollPitchYaw",
    "createQuaternionMsgFromRPY",
    "getYaw",
    "quaternionMsgToTF",
    "quaternionTFToMsg",
    "pointMsgToTF",
    "pointTFToMsg",
    "vector3MsgToTF",
    "vector3TFToMsg",
    "poseMsgToTF",
    "poseTFToMsg",
    "transformMsgToTF",
    "transformTFToMsg",
]

#: tf warns and normalises when ``|q.length2() − 1|`` exceeds this (``transform_datatypes.h``)
QUATERNION_TOLERANCE = 0.1


def createQuaternionFromRPY(roll: float, pitch: float, yaw: float) -> Quaternion:
    """``q.setRPY(roll, pitch, yaw)``: fixed axes x, y, z (slides 13 and 17)."""
    q = Quaternion()
    q.setRPY(roll, pitch, yaw)
    return q


def createQuaternionFromYaw(yaw: float) -> Quaternion:
    """``setRPY(0, 0, yaw)`` (slide 16: ``createQuaternionFromYaw(M_PI / 2)``)."""
    return createQuaternionFromRPY(0.0, 0.0, yaw)


def createIdentityQuaternion() -> Quaternion:
    return createQuaternionFromRPY(0.0, 0.0, 0.0)


def createQuaternionMsgFromRollPitchYaw(roll: float, pitch: float, yaw: float) -> msgs.Quaternion:
    """A ``geometry_msgs/Quaternion`` from fixed-axis roll, pitch, yaw (tf's name for it)."""
    return quaternionTFToMsg(createQuaternionFromRPY(roll, pitch, yaw))


def createQuaternionMsgFromRPY(roll: float, pitch: float, yaw: float) -> msgs.Quaternion:
    """Slide 20's name for :func:`createQuaternionMsgFromRollPitchYaw`.

    ROS 1 tf's ``transform_datatypes.h`` does not declare ``createQuaternionMsgFromRPY``
    (only ``createQuaternionMsgFromRollPitchYaw``), so slide 20's second line does not
    compile against tf; quatlearn accepts it so that the slide's code runs.
    """
    return createQuaternionMsgFromRollPitchYaw(roll, pitch, yaw)


def createQuaternionMsgFromYaw(yaw: float) -> msgs.Quaternion:
    """A ``geometry_msgs/Quaternion`` for a pure yaw (slide 20)."""
    return quaternionTFToMsg(createQuaternionFromYaw(yaw))


def getYaw(q: Quaternion | msgs.Quaternion) -> float:
    """The yaw of ``Matrix3x3(q).getRPY()``, tf's gimbal rules included; takes messages too."""
    if isinstance(q, msgs.Quaternion):
        q = quaternionMsgToTF(q)
    return Matrix3x3(_is(q, Quaternion, "getYaw()", "q")).getRPY()[2]


def quaternionMsgToTF(msg: msgs.Quaternion, bt: Quaternion | None = None) -> Quaternion:
    """The message as a tf Quaternion; warns and normalises when it is far from unit, as tf does."""
    _message(msg, msgs.Quaternion, "quaternionMsgToTF()")
    q = Quaternion(msg.x, msg.y, msg.z, msg.w)
    if abs(q.length2() - 1) > QUATERNION_TOLERANCE:
        warnings.warn("MSG to TF: Quaternion Not Properly Normalized", stacklevel=2)
        q.normalize()
    return _fill_quaternion(q, bt, "quaternionMsgToTF()")


def quaternionTFToMsg(bt: Quaternion, msg: msgs.Quaternion | None = None) -> msgs.Quaternion:
    """The tf Quaternion as a message; warns and normalises when it is far from unit, as tf does."""
    _is(bt, Quaternion, "quaternionTFToMsg()", "bt")
    if abs(bt.length2() - 1) > QUATERNION_TOLERANCE:
        warnings.warn("TF to MSG: Quaternion Not Properly Normalized", stacklevel=2)
        bt = bt.normalized()
    return _fill_message(msgs.Quaternion(*bt), msg, "quaternionTFToMsg()")


def pointMsgToTF(msg: msgs.Point, bt: Vector3 | None = None) -> Vector3:
    """tf has no Point class: ``tf::Point`` is a ``tf::Vector3``."""
    _message(msg, msgs.Point, "pointMsgToTF()")
    return _fill_vector(Vector3(msg.x, msg.y, msg.z), bt, "pointMsgToTF()")


def pointTFToMsg(bt: Vector3, msg: msgs.Point | None = None) -> msgs.Point:
    _is(bt, Vector3, "pointTFToMsg()", "bt")
    return _fill_message(msgs.Point(*bt), msg, "pointTFToMsg()")


def vector3MsgToTF(msg: msgs.Vector3, bt: Vector3 | None = None) -> Vector3:
    _message(msg, msgs.Vector3, "vector3MsgToTF()")
    return _fill_vector(Vector3(msg.x, msg.y, msg.z), bt, "vector3MsgToTF()")


def vector3TFToMsg(bt: Vector3, msg: msgs.Vector3 | None = None) -> msgs.Vector3:
    _is(bt, Vector3, "vector3TFToMsg()", "bt")
    return _fill_message(msgs.Vector3(*bt), msg, "vector3TFToMsg()")


def poseMsgToTF(msg: msgs.Pose, bt: Transform | None = None) -> Transform:
    """A ``tf::Pose`` (which is a ``tf::Transform``) from a Pose message.

    As in tf, the orientation is not normalised (the matrix divides by its length²);
    ROS 1's default orientation ``(0, 0, 0, 0)`` is not a rotation and is an error here.
    """
    _message(msg, msgs.Pose, "poseMsgToTF()")
    return _fill_transform(
        _transform(msg.orientation, msg.position, "poseMsgToTF()"), bt, "poseMsgToTF()"
    )


def poseTFToMsg(bt: Transform, msg: msgs.Pose | None = None) -> msgs.Pose:
    _is(bt, Transform, "poseTFToMsg()", "bt")
    pose = msgs.Pose(pointTFToMsg(bt.getOrigin()), quaternionTFToMsg(bt.getRotation()))
    return _fill_message(pose, msg, "poseTFToMsg()")


def transformMsgToTF(msg: msgs.Transform, bt: Transform | None = None) -> Transform:
    _message(msg, msgs.Transform, "transformMsgToTF()")
    return _fill_transform(
        _transform(msg.rotation, msg.translation, "transformMsgToTF()"), bt, "transformMsgToTF()"
    )


def transformTFToMsg(bt: Transform, msg: msgs.Transform | None = None) -> msgs.Transform:
    _is(bt, Transform, "transformTFToMsg()", "bt")
    transform = msgs.Transform(vector3TFToMsg(bt.getOrigin()), quaternionTFToMsg(bt.getRotation()))
    return _fill_message(transform, msg, "transformTFToMsg()")


def _transform(rotation: msgs.Quaternion, origin, where: str) -> Transform:
    q = Quaternion(rotation.x, rotation.y, rotation.z, rotation.w)
    if not any(q):
        raise ValueError(
            f"{where}: the orientation is the zero quaternion (ROS 1's default), not a "
            "rotation; set w = 1 for the identity"
        )
    return Transform(q, Vector3(origin.x, origin.y, origin.z))


def _message(msg, cls: type, where: str) -> None:
    if not isinstance(msg, cls):
        raise ValueError(f"{where}: msg must be a {cls._type} message; got {msg!r}")


def _fill_message(value, out, where: str):
    if out is None:
        return value
    _message(out, type(value), where)
    for name, field_value in vars(value).items():
        setattr(out, name, field_value)
    return out


def _fill_quaternion(q: Quaternion, out: Quaternion | None, where: str) -> Quaternion:
    if out is None:
        return q
    _is(out, Quaternion, where, "bt").setValue(*q)
    return out


def _fill_vector(v: Vector3, out: Vector3 | None, where: str) -> Vector3:
    if out is None:
        return v
    _is(out, Vector3, where, "bt").setValue(*v)
    return out


def _fill_transform(t: Transform, out: Transform | None, where: str) -> Transform:
    if out is None:
        return t
    _is(out, Transform, where, "bt")
    out.setBasis(t.getBasis())
    out.setOrigin(t.getOrigin())
    return out
