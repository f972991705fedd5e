"""Euler angles in all 24 conventions, from composed elemental rotations (slide 13 generalised).

Slide 13 composes three rotations about fixed axes — roll about x, pitch about y, yaw about
z — into one quaternion. That is one of 24 ways to turn three angles into a rotation
(ROS's ``tf/transformations.py`` names them ``'sxyz'`` … ``'rzyz'``, see
:mod:`quatlearn._axes`). This derivation builds every one of them as a product of elemental
quaternions and proves that each is one of just two canonical products — Tait–Bryan
``q_z(a_k) q_y(a_j) q_x(a_i)`` (``'sxyz'``, slide 13) or proper Euler
``q_x(a_k) q_y(a_j) q_x(a_i)`` (``'sxyx'``) — with the axes relabelled, the angles negated
for an odd axis order and the first and last angles swapped for a rotating frame. The
rotation matrices and the way back from a matrix to the angles (with the gimbal-lock
branch) follow for the two canonical forms.

Results (what codegen consumes), all in the angle symbols ``a_i, a_j, a_k`` or the matrix
symbols ``m00 … m22``:

``quaternion_tait_bryan``, ``quaternion_proper``
    4×1 ``(w, x, y, z)`` of the canonical products;
``matrix_tait_bryan``, ``matrix_proper``
    3×3 rotation matrices of the same;
``angles_tait_bryan``, ``angles_proper``
    3×1 ``(a_i, a_j, a_k)`` from a canonical rotation matrix, away from gimbal lock;
``angles_tait_bryan_locked``, ``angles_proper_locked``
    3×1, the branch used at gimbal lock (``a_k`` set to 0);
``cos_tait_bryan``, ``sin_proper``
    scalars ``|cos a_j|`` and ``|sin a_j|`` read off the matrix: the gimbal-lock tests;
``tf_pitch_solutions``
    2×1, tf's two pitch solutions ``−asin m20`` and ``π + asin m20`` (``Matrix3x3.h``);
``tf_roll_yaw``
    2×1 ``(roll, yaw)`` given the matrix and one pitch ``a_j``, as tf divides by ``cos a_j``;
``tf_locked_down``, ``tf_locked_up``
    3×1 ``(roll, pitch, yaw)`` of tf's gimbal branches (``m20 = −1`` and ``m20 = +1``).
"""

from __future__ import annotations

import sympy as sp

from .._axes import AXES, Convention, convention
from . import slides
from ._core import Derivation, compare_expressions
from .quaternion import conjugate, hamilton, pure
from .symbols import axis_angle_symbols, matrix_symbols, quaternion_vector, rpy_symbols

__all__ = ["angle_symbols", "derive_euler_angles", "mapped_quaternion", "permutation_matrix"]

_AXIS_NAMES = "xyz"


def angle_symbols() -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
    """The three Euler angles ``a_i, a_j, a_k``, in the order ``transformations.py`` takes them."""
    return sp.symbols("a_i a_j a_k", real=True)


def permutation_matrix(conv: Convention) -> sp.Matrix:
    """``P`` with ``P e_x = e_i``, ``P e_y = e_j``, ``P e_z = e_k``: relabels the canonical axes."""
    matrix = sp.zeros(3, 3)
    for canonical, axis in enumerate((conv.i, conv.j, conv.k)):
        matrix[axis, canonical] = 1
    return matrix


def mapped_quaternion(canonical: sp.Matrix, conv: Convention, angles: tuple) -> sp.Matrix:
    """The canonical product, relabelled to ``conv``'s axes, at the angles ``(a_i, a_j, a_k)``.

    Swap first and last angle for a rotating frame; for odd parity negate all three angles
    and the vector part (``v → −P v`` is a rotation of the vector part when ``P`` is a
    reflection, so it preserves products).
    """
    first, second, third = angles
    if conv.frame:
        first, third = third, first
    sign = -1 if conv.parity else 1
    a_i, a_j, a_k = angle_symbols()
    q = canonical.subs(
        {a_i: sign * first, a_j: sign * second, a_k: sign * third}, simultaneous=True
    )
    out = [q[0], 0, 0, 0]
    for canonical_axis, axis in enumerate((conv.i, conv.j, conv.k)):
        out[1 + axis] = sign * q[1 + canonical_axis]
    return sp.Matrix(out)


def _rotation_matrix(q: sp.Matrix) -> sp.Matrix:
    """Columns ``q e q*`` for the unit vectors ``e`` (slide 10's sandwich, one axis at a time)."""
    columns = [
        hamilton(hamilton(q, pure(e)), conjugate(q))[1:, 0]
        for e in (sp.eye(3)[:, n] for n in range(3))
    ]
    return sp.Matrix.hstack(*columns)


def _half_angle_zero(expr: sp.Expr) -> sp.Expr:
    """Rewrite in ``c = cos(a/2)``, ``s = sin(a/2)`` and reduce modulo ``c² + s² = 1``."""
    substitutions: dict[sp.Expr, sp.Expr] = {}
    units = []
    for angle in angle_symbols():
        c, s = sp.Dummy(f"c_{angle}"), sp.Dummy(f"s_{angle}")
        substitutions.update(
            {
                sp.cos(angle): c**2 - s**2,
                sp.sin(angle): 2 * s * c,
                sp.cos(angle / 2): c,
                sp.sin(angle / 2): s,
            }
        )
        units.append((c, s))
    polynomial = sp.expand(sp.sympify(expr).subs(substitutions))
    generators = [g for pair in units for g in pair]
    _, remainder = sp.reduced(polynomial, [c**2 + s**2 - 1 for c, s in units], *generators)
    return sp.expand(remainder)


def _trig_zero(expr: sp.Expr) -> sp.Expr:
    return sp.simplify(sp.expand_trig(expr))


def derive_euler_angles() -> Derivation:
    """Every axis convention as a product of elemental rotations, reduced to two canonical forms."""
    d = Derivation("euler-angles", "Euler angles in all 24 axis conventions", slides=(13,))
    a_i, a_j, a_k = angles = angle_symbols()
    (ax, ay, az), beta = axis_angle_symbols()
    rotation = d.given(
        "a rotation by β about the unit axis a (slide 9)", slides.slide_9_axis_angle()
    )

    def elemental(axis: int, angle: sp.Expr) -> sp.Matrix:
        unit = [int(axis == n) for n in range(3)]
        return rotation.subs(
            {ax: unit[0], ay: unit[1], az: unit[2], beta: angle}, simultaneous=True
        )

    alpha = sp.Symbol("alpha", real=True)
    q_A, q_B, q_C = (sp.Function(f"q_{axis}", commutative=False) for axis in "ABC")
    d.step(
        "the elemental rotations q_x(α), q_y(α), q_z(α): a = (1,0,0), (0,1,0), (0,0,1)",
        sp.Matrix.hstack(*(elemental(axis, alpha) for axis in range(3))),
    )
    d.step(
        "static frame 'sABC': a_i about A, then a_j about B, then a_k about C, all fixed axes; "
        "a later rotation multiplies on the left (P → q P q*)",
        q_C(a_k) * q_B(a_j) * q_A(a_i),
    )
    q_a, q_b = elemental(0, a_i), elemental(1, a_j)
    d.claim(
        "rotating frame: turning by a_j about the moved axis is q_A q_B q_A*, applied after q_A, "
        "so the product is q_A q_B (shown for A = x, B = y)",
        hamilton(hamilton(hamilton(q_a, q_b), conjugate(q_a)), q_a),
        hamilton(q_a, q_b),
        why="q_A* q_A = 1 for a unit quaternion",
        simplify=_half_angle_zero,
    )
    d.step(
        "so a rotating-frame sequence 'rABC' is q_A(a_i) q_B(a_j) q_C(a_k): the static "
        "sequence 'sCBA' with the first and last angles swapped",
        q_A(a_i) * q_B(a_j) * q_C(a_k),
    )

    tait_bryan = d.step(
        "canonical Tait–Bryan 'sxyz': q_z(a_k) q_y(a_j) q_x(a_i)",
        hamilton(hamilton(elemental(2, a_k), elemental(1, a_j)), elemental(0, a_i)),
    )
    phi, theta, psi = rpy_symbols()
    rpy = {a_i: phi, a_j: theta, a_k: psi}
    d.claim(
        "with roll φ, pitch θ, yaw ψ for a_i, a_j, a_k this is slide 13's formula",
        tait_bryan.subs(rpy, simultaneous=True),
        slides.slide_13_rpy(),
        simplify=sp.expand,
    )
    proper = d.step(
        "canonical proper Euler 'sxyx': q_x(a_k) q_y(a_j) q_x(a_i)",
        hamilton(hamilton(elemental(0, a_k), elemental(1, a_j)), elemental(0, a_i)),
    )

    for name in AXES:
        conv = convention(name)
        axes = [_AXIS_NAMES.index(letter) for letter in name[1:]]
        factors = [elemental(axis, angle) for axis, angle in zip(axes, angles)]
        if name[0] == "s":
            factors.reverse()
        direct = hamilton(hamilton(factors[0], factors[1]), factors[2])
        canonical = proper if conv.repetition else tait_bryan
        d.claim(
            f"'{name}' is the canonical {'proper Euler' if conv.repetition else 'Tait–Bryan'} "
            f"product on axes ({_AXIS_NAMES[conv.i]}, {_AXIS_NAMES[conv.j]}, "
            f"{_AXIS_NAMES[conv.k]})"
            + (", angles and vector part negated (odd order)" if conv.parity else "")
            + (", first and last angles swapped (rotating frame)" if conv.frame else ""),
            direct,
            mapped_quaternion(canonical, conv, angles),
            simplify=sp.expand,
        )

    q = quaternion_vector()
    rotation_of_q = d.step(
        "the rotation matrix of any q, column by column: q e q*", _rotation_matrix(q)
    )
    for first in range(3):
        for parity in (0, 1):
            conv = convention((first, parity, 0, 0))
            permutation = permutation_matrix(conv)
            sign = -1 if parity else 1
            relabelled = sp.Matrix([q[0], *(sign * permutation * q[1:, 0])])
            d.claim(
                f"relabelling x, y, z as {_AXIS_NAMES[conv.i]}, {_AXIS_NAMES[conv.j]}, "
                f"{_AXIS_NAMES[conv.k]} turns the matrix into P R P^T",
                _rotation_matrix(relabelled),
                permutation * rotation_of_q * permutation.T,
                simplify=sp.expand,
            )

    elemental_matrix = [
        _rotation_matrix(elemental(axis, alpha)).applyfunc(sp.trigsimp) for axis in range(3)
    ]
    d.step(
        "the elemental rotation matrices R_x(α), R_y(α), R_z(α)",
        sp.Matrix.hstack(*elemental_matrix),
    )

    def elemental_at(axis: int, angle: sp.Expr) -> sp.Matrix:
        return elemental_matrix[axis].subs(alpha, angle)

    matrix_tait_bryan = d.step(
        "the Tait–Bryan matrix R_z(a_k) R_y(a_j) R_x(a_i)",
        elemental_at(2, a_k) * elemental_at(1, a_j) * elemental_at(0, a_i),
    )
    d.claim(
        "it is the rotation matrix of the Tait–Bryan quaternion",
        matrix_tait_bryan,
        _rotation_matrix(tait_bryan),
        simplify=_half_angle_zero,
    )
    matrix_proper = d.step(
        "the proper Euler matrix R_x(a_k) R_y(a_j) R_x(a_i)",
        elemental_at(0, a_k) * elemental_at(1, a_j) * elemental_at(0, a_i),
    )
    d.claim(
        "it is the rotation matrix of the proper Euler quaternion",
        matrix_proper,
        _rotation_matrix(proper),
        simplify=_half_angle_zero,
    )

    m = matrix_symbols()
    back_tait_bryan = _back_from_tait_bryan(d, matrix_tait_bryan, m)
    back_proper = _back_from_proper(d, matrix_proper, m)
    tf_route = _tf_route(d, matrix_tait_bryan, m)

    return d.conclude(
        "quaternion_tait_bryan",
        {
            "quaternion_tait_bryan": tait_bryan,
            "quaternion_proper": proper,
            "matrix_tait_bryan": matrix_tait_bryan,
            "matrix_proper": matrix_proper,
            **back_tait_bryan,
            **back_proper,
            **tf_route,
        },
        slide_formula=slides.slide_13_rpy(),
        comparer=lambda derived, printed: compare_expressions(
            derived.subs(rpy, simultaneous=True), printed
        ),
    )


def _back_from_tait_bryan(d: Derivation, matrix: sp.Matrix, m: sp.Matrix) -> dict[str, sp.Expr]:
    """Read ``a_i, a_j, a_k`` off ``R_z(a_k) R_y(a_j) R_x(a_i)``; the branch at cos a_j = 0."""
    a_i, a_j, a_k = angle_symbols()
    d.claim("the bottom-left entry is −sin a_j", matrix[2, 0], -sp.sin(a_j))
    d.claim(
        "the rest of the bottom row is cos a_j (sin a_i, cos a_i)",
        sp.Matrix([matrix[2, 1], matrix[2, 2]]),
        sp.cos(a_j) * sp.Matrix([sp.sin(a_i), sp.cos(a_i)]),
    )
    d.claim(
        "the first column's top two entries are cos a_j (cos a_k, sin a_k)",
        sp.Matrix([matrix[0, 0], matrix[1, 0]]),
        sp.cos(a_j) * sp.Matrix([sp.cos(a_k), sp.sin(a_k)]),
    )
    d.claim(
        "so sqrt(m00² + m10²) = |cos a_j|",
        matrix[0, 0] ** 2 + matrix[1, 0] ** 2,
        sp.cos(a_j) ** 2,
    )
    cos_j = sp.sqrt(m[0, 0] ** 2 + m[1, 0] ** 2)
    regular = d.step(
        "for |a_j| < π/2 (cos a_j > 0) atan2 returns each angle",
        sp.Matrix(
            [sp.atan2(m[2, 1], m[2, 2]), sp.atan2(-m[2, 0], cos_j), sp.atan2(m[1, 0], m[0, 0])]
        ),
        why="atan2(r sin t, r cos t) = t for r > 0 and −π < t ≤ π",
    )
    d.claim(
        "at a_j = π/2 the bottom row's pair vanishes: gimbal lock",
        sp.Matrix([matrix[2, 1], matrix[2, 2]]).subs(a_j, sp.pi / 2),
        sp.zeros(2, 1),
    )
    for pitch, combined in ((sp.pi / 2, a_i - a_k), (-sp.pi / 2, a_i + a_k)):
        d.claim(
            f"at a_j = {pitch}, (−m12, m11) = (sin, cos) of {combined}: only that combination "
            "is determined",
            sp.Matrix([-matrix[1, 2], matrix[1, 1]]).subs(a_j, pitch),
            sp.Matrix([sp.sin(combined), sp.cos(combined)]),
            simplify=_trig_zero,
        )
    locked = d.step(
        "at gimbal lock put a_k = 0 and read a_i from the middle row",
        sp.Matrix([sp.atan2(-m[1, 2], m[1, 1]), sp.atan2(-m[2, 0], cos_j), 0]),
    )
    return {
        "angles_tait_bryan": regular,
        "angles_tait_bryan_locked": locked,
        "cos_tait_bryan": cos_j,
    }


def _back_from_proper(d: Derivation, matrix: sp.Matrix, m: sp.Matrix) -> dict[str, sp.Expr]:
    """Read ``a_i, a_j, a_k`` off ``R_x(a_k) R_y(a_j) R_x(a_i)``; the branch at sin a_j = 0."""
    a_i, a_j, a_k = angle_symbols()
    d.claim("the top-left entry is cos a_j", matrix[0, 0], sp.cos(a_j))
    d.claim(
        "the rest of the top row is sin a_j (sin a_i, cos a_i)",
        sp.Matrix([matrix[0, 1], matrix[0, 2]]),
        sp.sin(a_j) * sp.Matrix([sp.sin(a_i), sp.cos(a_i)]),
    )
    d.claim(
        "the rest of the first column is sin a_j (sin a_k, −cos a_k)",
        sp.Matrix([matrix[1, 0], matrix[2, 0]]),
        sp.sin(a_j) * sp.Matrix([sp.sin(a_k), -sp.cos(a_k)]),
    )
    d.claim(
        "so sqrt(m01² + m02²) = |sin a_j|",
        matrix[0, 1] ** 2 + matrix[0, 2] ** 2,
        sp.sin(a_j) ** 2,
    )
    sin_j = sp.sqrt(m[0, 1] ** 2 + m[0, 2] ** 2)
    regular = d.step(
        "for 0 < a_j < π (sin a_j > 0) atan2 returns each angle",
        sp.Matrix(
            [sp.atan2(m[0, 1], m[0, 2]), sp.atan2(sin_j, m[0, 0]), sp.atan2(m[1, 0], -m[2, 0])]
        ),
        why="atan2(r sin t, r cos t) = t for r > 0 and −π < t ≤ π",
    )
    for pitch, combined in ((0, a_i + a_k), (sp.pi, a_i - a_k)):
        d.claim(
            f"at a_j = {pitch}, (−m12, m11) = (sin, cos) of {combined}: gimbal lock",
            sp.Matrix([-matrix[1, 2], matrix[1, 1]]).subs(a_j, pitch),
            sp.Matrix([sp.sin(combined), sp.cos(combined)]),
            simplify=_trig_zero,
        )
    locked = d.step(
        "at gimbal lock put a_k = 0 and read a_i from the middle row",
        sp.Matrix([sp.atan2(-m[1, 2], m[1, 1]), sp.atan2(sin_j, m[0, 0]), 0]),
    )
    return {"angles_proper": regular, "angles_proper_locked": locked, "sin_proper": sin_j}


def _tf_route(d: Derivation, matrix: sp.Matrix, m: sp.Matrix) -> dict[str, sp.Matrix]:
    """tf's ``Matrix3x3::getEulerYPR`` (tf/LinearMath/Matrix3x3.h): asin, two solutions, row 0."""
    a_i, a_j, a_k = angle_symbols()
    pitches = d.step(
        "tf's route: the two pitches whose sine is −m20 (tf's solution 1 and solution 2)",
        sp.Matrix([-sp.asin(m[2, 0]), sp.pi + sp.asin(m[2, 0])]),
    )
    d.claim("both have sine −m20", pitches.applyfunc(sp.sin), sp.Matrix([-m[2, 0], -m[2, 0]]))
    roll_yaw = d.step(
        "tf divides the bottom row and the first column by cos a_j (negative for solution 2)",
        sp.Matrix(
            [
                sp.atan2(m[2, 1] / sp.cos(a_j), m[2, 2] / sp.cos(a_j)),
                sp.atan2(m[1, 0] / sp.cos(a_j), m[0, 0] / sp.cos(a_j)),
            ]
        ),
        why="both entries of each pair share the factor cos a_j, so atan2 sees (sin, cos)",
    )
    for pitch, signs, combined in ((sp.pi / 2, 1, a_i - a_k), (-sp.pi / 2, -1, a_i + a_k)):
        d.claim(
            f"tf at gimbal lock, a_j = {pitch}: {'' if signs > 0 else '−'}(m01, m02) = "
            f"(sin, cos) of {combined}",
            signs * sp.Matrix([matrix[0, 1], matrix[0, 2]]).subs(a_j, pitch),
            sp.Matrix([sp.sin(combined), sp.cos(combined)]),
            simplify=_trig_zero,
        )
    return {
        "tf_pitch_solutions": pitches,
        "tf_roll_yaw": roll_yaw,
        "tf_locked_down": d.step(
            "tf with m20 = −1 ('gimbal locked down'): yaw 0, pitch π/2",
            sp.Matrix([sp.atan2(m[0, 1], m[0, 2]), sp.pi / 2, 0]),
        ),
        "tf_locked_up": d.step(
            "tf with m20 = +1 ('gimbal locked up'): yaw 0, pitch −π/2",
            sp.Matrix([sp.atan2(-m[0, 1], -m[0, 2]), -sp.pi / 2, 0]),
        ),
    }
