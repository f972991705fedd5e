"""Public checks of set 03 (slides 8–10): rotation quaternions and rotating points.

References: ``scalar.from_axis_angle``, ``scalar.rotate``, the batched ``numeric.rotate``
and the ``axis-angle`` and ``point-rotation`` derivations. Rotations are checked with
non-unit quaternions too: ``rotate`` divides by ``‖q‖²``, so ``2 q`` rotates as ``q`` does.
"""

from __future__ import annotations

import math

from quatlearn import derive, numeric, scalar
from quatlearn.derive.symbols import axis_angle_symbols, quaternion_symbols
from quatlearn.grading import feedback
from quatlearn.grading.check import Case, ExpressionCheck, FunctionCheck
from quatlearn.grading.equivalence import Domain

HALF_PI = math.pi / 2


def from_axis_angle_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    return FunctionCheck(
        f"from_axis_angle — {name}", "from_axis_angle", scalar.from_axis_angle, cases,
        points=points, returns="a tuple (w, x, y, z)",
        mistakes=(feedback.full_angle(scalar.from_axis_angle, (1,)),
                  feedback.degrees_in(scalar.from_axis_angle, (1,)),
                  feedback.xyzw_out(scalar.from_axis_angle)),
    )


def rotate_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    return FunctionCheck(
        f"rotate — {name}", "rotate", scalar.rotate, cases, points=points,
        returns="a tuple (x, y, z)",
        mistakes=(feedback.swapped_sandwich(), feedback.unnormalised_rotation()),
    )


def rotate_points_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    return FunctionCheck(
        f"rotate_points — {name}", "rotate_points", numeric.rotate, cases, points=points,
        returns="an array of shape (N, 3)",
        mistakes=(feedback.mistake("swapped-sandwich",
                                   lambda q, p: numeric.rotate(numeric.conjugate(q), p)),),
    )


def _rotation_quaternion():
    return derive.get("axis-angle").results["quaternion"]


def _full_angle():
    _, beta = axis_angle_symbols()
    return _rotation_quaternion().subs(beta, 2 * beta)


def _rotated_x():
    return derive.get("point-rotation").results["rotated"][1]


def _rotated_x_other_way():
    _, x, y, z = quaternion_symbols()
    return _rotated_x().xreplace({x: -x, y: -y, z: -z})


def checks() -> list:
    import numpy as np

    yaw90 = scalar.from_axis_angle((0.0, 0.0, 1.0), HALF_PI)
    return [
        ExpressionCheck(
            "ROTATION_QUATERNION — angle beta about the unit axis a (slide 8)",
            "ROTATION_QUATERNION", _rotation_quaternion, points=2,
            returns="tuple (w, x, y, z) in a_x, a_y, a_z, beta",
            domain=Domain(unit=(("a_x", "a_y", "a_z"),), angles=("beta",)),
            mistakes=(feedback.mistake("full-angle", _full_angle),),
        ),
        from_axis_angle_check("90° about z (slide 16), 180° about x, 0°, non-unit axes", [
            Case(((0.0, 0.0, 1.0), HALF_PI), "yaw 90°"),
            Case(((1.0, 0.0, 0.0), math.pi), "180° about x"),
            Case(((0.0, 1.0, 0.0), 0.0), "no rotation"),
            Case(((0.0, 0.0, 2.0), HALF_PI), "axis of length 2"),
            Case(((1.0, 1.0, 1.0), 2 * math.pi / 3), "120° about (1, 1, 1)"),
        ], 2),
        rotate_check("turns of 90° and 180°, and a non-unit q", [
            Case((yaw90, (1.0, 0.0, 0.0)), "yaw 90°: x → y"),
            Case(((0.0, 1.0, 0.0, 0.0), (0.0, 1.0, 0.0)), "180° about x"),
            Case(((1.0, 0.0, 0.0, 0.0), (1.0, 2.0, 3.0)), "identity"),
            Case((tuple(2 * c for c in yaw90), (1.0, 2.0, 3.0)), "2 q rotates as q"),
            Case(((1.0, 2.0, 3.0, 4.0), (0.5, -1.0, 2.0)), "non-unit q"),
        ], 2),
        rotate_points_check("four points at once", [
            Case((yaw90, np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [1.0, 2.0, 3.0]])),
                 "yaw 90°"),
            Case(((1.0, 2.0, 3.0, 4.0), np.array([[0.5, -1.0, 2.0]])), "one point, non-unit q"),
        ], 1),
        ExpressionCheck(
            "ROTATED_X — x component of q P q* for a unit q (slide 10)", "ROTATED_X", _rotated_x,
            points=1, returns="x component of P_B",
            domain=Domain(unit=(("w", "x", "y", "z"),)),
            mistakes=(feedback.mistake("swapped-sandwich", _rotated_x_other_way),),
        ),
    ]
