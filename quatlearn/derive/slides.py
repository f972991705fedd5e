"""The formulas exactly as the slides print them — transcribed once, never derived.

Derivations compare their results against these, so a derivation is checked against
the slide, not against itself. Where a slide is wrong (slide 7's inverse), the wrong
formula is transcribed as printed; the derivation shows it failing.

Each constant is a function so that nothing is built at import time.
"""

from __future__ import annotations

import sympy as sp

from .symbols import (
    axis_angle_symbols,
    point_symbols,
    quaternion_symbols,
    rpy_symbols,
)

#: Slide 4, "Multiplication Identities", as printed (pairs of units → product).
SLIDE_4_IDENTITIES = {
    ("i", "j"): "k",
    ("j", "k"): "i",
    ("k", "i"): "j",
    ("j", "i"): "-k",
    ("k", "j"): "-i",
    ("i", "k"): "-j",
}

#: Slide 3's axioms (the slide says only "all equal sqrt(-1)"; each squares to −1).
SLIDE_3_SQUARES = {("i", "i"): "-1", ("j", "j"): "-1", ("k", "k"): "-1"}


def slide_5_example() -> sp.Matrix:
    """Slide 5: ``(w1 + x1 i)(w2 + y2 j) = w1 w2 + x1 w2 i + w1 y2 j + x1 y2 k``."""
    w1, x1, _, _ = quaternion_symbols("1")
    w2, _, y2, _ = quaternion_symbols("2")
    return sp.Matrix([w1 * w2, x1 * w2, w1 * y2, x1 * y2])


def slide_6_matrix() -> sp.Matrix:
    """Slide 6: the 4×4 matrix of ``q1`` with ``(w3, x3, y3, z3) = M (w2, x2, y2, z2)``."""
    w1, x1, y1, z1 = quaternion_symbols("1")
    return sp.Matrix(
        [
            [w1, -x1, -y1, -z1],
            [x1, w1, -z1, y1],
            [y1, z1, w1, -x1],
            [z1, -y1, x1, w1],
        ]
    )


def slide_6_example() -> tuple[sp.Matrix, sp.Matrix]:
    """Slide 6, second equation: the matrix and column of the slide-5 example, as printed.

    Note the slide keeps ``x1`` entries in rows 3–4 (``y1 = z1 = 0`` leaves them there).
    """
    w1, x1, _, _ = quaternion_symbols("1")
    w2, _, y2, _ = quaternion_symbols("2")
    matrix = sp.Matrix(
        [
            [w1, -x1, 0, 0],
            [x1, w1, 0, 0],
            [0, 0, w1, -x1],
            [0, 0, x1, w1],
        ]
    )
    return matrix, sp.Matrix([w2, 0, y2, 0])


def slide_7_conjugate() -> sp.Matrix:
    """Slide 7: ``q* = w − x i − y j − z k``."""
    w, x, y, z = quaternion_symbols()
    return sp.Matrix([w, -x, -y, -z])


def slide_7_magnitude() -> sp.Expr:
    """Slide 7: ``‖q‖ = sqrt(w² + x² + y² + z²)``."""
    w, x, y, z = quaternion_symbols()
    return sp.sqrt(w**2 + x**2 + y**2 + z**2)


def slide_7_inverse() -> sp.Matrix:
    """Slide 7 as printed: ``q⁻¹ = q* / ‖q‖`` — wrong unless ‖q‖ = 1 (see the inverse derivation)."""
    return slide_7_conjugate() / slide_7_magnitude()


def slide_9_axis_angle() -> sp.Matrix:
    """Slide 9: ``(cos(β/2), a_x sin(β/2), a_y sin(β/2), a_z sin(β/2))``."""
    (ax, ay, az), beta = axis_angle_symbols()
    half = beta / 2
    return sp.Matrix([sp.cos(half), ax * sp.sin(half), ay * sp.sin(half), az * sp.sin(half)])


def slide_11_factors() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """Slide 11: ``P_B = [matrix of q] [matrix of P_A] [column of q*]``, as printed."""
    w, x, y, z = quaternion_symbols()
    xa, ya, za = point_symbols()
    q_matrix = sp.Matrix([[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]])
    p_matrix = sp.Matrix(
        [[0, -xa, -ya, -za], [xa, 0, -za, ya], [ya, za, 0, -xa], [za, -ya, xa, 0]]
    )
    return q_matrix, p_matrix, sp.Matrix([w, -x, -y, -z])


def slide_12_rotation_matrix() -> sp.Matrix:
    """Slide 12: the equivalent rotation matrix ``R_q``, as printed."""
    w, x, y, z = quaternion_symbols()
    return sp.Matrix(
        [
            [w**2 + x**2 - y**2 - z**2, 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), w**2 - x**2 + y**2 - z**2, 2 * (-w * x + y * z)],
            [2 * (x * z - w * y), 2 * (w * x + y * z), w**2 - x**2 - y**2 + z**2],
        ]
    )


def slide_13_rpy() -> sp.Matrix:
    """Slide 13: ``(w, x, y, z)`` from roll φ, pitch θ, yaw ψ, as printed."""
    phi, theta, psi = rpy_symbols()
    cf, sf = sp.cos(phi / 2), sp.sin(phi / 2)
    ct, st = sp.cos(theta / 2), sp.sin(theta / 2)
    cp, sp_ = sp.cos(psi / 2), sp.sin(psi / 2)
    return sp.Matrix(
        [
            cf * ct * cp + sf * st * sp_,
            sf * ct * cp - cf * st * sp_,
            cf * st * cp + sf * ct * sp_,
            cf * ct * sp_ - sf * st * cp,
        ]
    )


#: Slide 16: yaw 90° written out as ``w = z = 0.707`` and ``tf::Quaternion(0, 0, 0.707, 0.707)``.
SLIDE_16_YAW_90_XYZW = (0.0, 0.0, 0.707, 0.707)
#: Slide 17 and 20: ``createQuaternionFromRPY(0.2, 0.5, 1.0)``.
SLIDE_17_RPY = (0.2, 0.5, 1.0)
#: Slide 15: ``transform.setOrigin(tf::Vector3(1, 0, 0))``, ``tf::Quaternion(0, 0, 0, 1)``.
SLIDE_15_ORIGIN = (1.0, 0.0, 0.0)
SLIDE_15_IDENTITY_XYZW = (0.0, 0.0, 0.0, 1.0)
#: Slide 19: what ``rosmsg show geometry_msgs/Pose`` prints (the slide types ``rosmmsg``).
SLIDE_19_POSE = """geometry_msgs/Point position
  float64 x
  float64 y
  float64 z
geometry_msgs/Quaternion orientation
  float64 x
  float64 y
  float64 z
  float64 w"""
