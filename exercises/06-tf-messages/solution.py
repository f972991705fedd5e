# quatlearn exercise: 06-tf-messages
# A reference submission: scores full marks.
import math

import sympy as sp

from quatlearn import msgs, tf

psi = sp.symbols("psi")
w, x, y, z = sp.symbols("w x y z")


def yaw_quaternion(yaw):
    return tf.Quaternion(0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


YAW_QUATERNION_XYZW = (0, 0, sp.sin(psi / 2), sp.cos(psi / 2))


def _about(axis, angle):
    s = math.sin(angle / 2)
    return tf.Quaternion(axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def rpy_message(roll, pitch, yaw):
    q = _about((0, 0, 1), yaw) * _about((0, 1, 0), pitch) * _about((1, 0, 0), roll)
    return msgs.Quaternion(x=q.x(), y=q.y(), z=q.z(), w=q.w())


def transform_point(pose, point):
    moved = tf.poseMsgToTF(pose) * tf.Vector3(*point)
    return (moved.x(), moved.y(), moved.z())


def yaw_of(msg):
    return math.atan2(2 * (msg.w * msg.z + msg.x * msg.y), 1 - 2 * (msg.y**2 + msg.z**2))


YAW_FORMULA = sp.atan2(2 * (w * z + x * y), 1 - 2 * (y**2 + z**2))
