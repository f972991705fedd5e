"""Slide 13 and back: roll-pitch-yaw to a quaternion, and a quaternion to roll-pitch-yaw.

Roll φ turns about x, pitch θ about y, yaw ψ about z, all about the fixed axes, so
``q = q_z(ψ) q_y(θ) q_x(φ)`` and ``R = R_z(ψ) R_y(θ) R_x(φ)``. The inverse uses ``atan2``
and ``asin`` on entries of the rotation matrix; at pitch ±90° (gimbal lock) only
φ ∓ ψ is determined, and quatlearn puts it all into roll.
"""

from __future__ import annotations

import random
from functools import partial

import sympy as sp

from . import get, slides
from ._core import Derivation, negligible
from .quaternion import hamilton, norm_squared, simplify_unit
from .symbols import axis_angle_symbols, matrix_symbols, quaternion_vector, rpy_symbols

#: Seed of the sample angles at which the round trip rpy → q → rpy is checked.
ROUND_TRIP_SEED = 13
_SAMPLES = 6


def _elemental(axis: tuple[int, int, int], angle: sp.Expr) -> sp.Matrix:
    """The axis-angle quaternion (slide 9) about a coordinate axis."""
    (ax, ay, az), beta = axis_angle_symbols()
    q = get("axis-angle").results["quaternion"]
    return q.subs({ax: axis[0], ay: axis[1], az: axis[2], beta: angle}, simultaneous=True)


def _matrix_of(q: sp.Matrix) -> sp.Matrix:
    """Slide 12's matrix (the rotation-matrix derivation's result) of the quaternion ``q``."""
    matrix = get("rotation-matrix").results["matrix"]
    return matrix.subs(dict(zip(quaternion_vector(), q)), simultaneous=True)


def _textbook_rotations() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """``R_x(φ), R_y(θ), R_z(ψ)``: the elemental rotations by their textbook definition."""
    phi, theta, psi = rpy_symbols()
    c, s = sp.cos, sp.sin
    return (
        sp.Matrix([[1, 0, 0], [0, c(phi), -s(phi)], [0, s(phi), c(phi)]]),
        sp.Matrix([[c(theta), 0, s(theta)], [0, 1, 0], [-s(theta), 0, c(theta)]]),
        sp.Matrix([[c(psi), -s(psi), 0], [s(psi), c(psi), 0], [0, 0, 1]]),
    )


def _is_trig_identity(expr: sp.Expr) -> sp.Expr:
    """Reduce a polynomial in sines and cosines of φ, θ, ψ and their halves to a normal form.

    Every angle is written in its half angle (``cos φ = c² − s²``, ``sin φ = 2 s c``), the
    half-angle sines and cosines become symbols, and the polynomial is reduced modulo
    ``c² + s² = 1`` for each angle: an identity reduces to 0.
    """
    halves = []
    rules = {}
    for angle in rpy_symbols():
        c, s = sp.symbols(f"c_{angle} s_{angle}", real=True)
        rules.update({sp.cos(angle): c**2 - s**2, sp.sin(angle): 2 * s * c})
        rules.update({sp.cos(angle / 2): c, sp.sin(angle / 2): s})
        halves.append((c, s))
    polynomial = sp.expand(expr.subs(rules))
    pythagoras = [c**2 + s**2 - 1 for c, s in halves]
    generators = [g for pair in halves for g in pair]
    return sp.reduced(polynomial, pythagoras, *generators, order="lex")[1]


def derive_rpy_to_quaternion() -> Derivation:
    """``q = q_z(ψ) q_y(θ) q_x(φ)`` expanded into slide 13's four formulas."""
    d = Derivation("rpy-to-quaternion", "Roll, pitch and yaw to a quaternion", slides=(13,))
    phi, theta, psi = rpy_symbols()
    q_x = d.step("roll: turn by φ about x, slide 9 with a = (1, 0, 0)", _elemental((1, 0, 0), phi))
    q_y = d.step("pitch: turn by θ about y, a = (0, 1, 0)", _elemental((0, 1, 0), theta))
    q_z = d.step("yaw: turn by ψ about z, a = (0, 0, 1)", _elemental((0, 0, 1), psi))
    inner = d.step(
        "about fixed axes, roll acts first: q_y(θ) q_x(φ)",
        hamilton(q_y, q_x),
        why="the rightmost factor of a sandwich acts first",
    )
    q = d.step("then yaw: q_z(ψ) q_y(θ) q_x(φ)", hamilton(q_z, inner))
    d.claim("these are slide 13's four formulas", q, slides.slide_13_rpy())
    elementals = []
    for name, factor, textbook in zip(("x", "y", "z"), (q_x, q_y, q_z), _textbook_rotations()):
        matrix = d.step(
            f"the rotation matrix of q_{name}, with cos² − sin² = cos and 2 sin cos = sin "
            "of the double angle",
            _matrix_of(factor).applyfunc(sp.simplify),
        )
        d.claim(f"it is the elemental rotation R_{name}", matrix, textbook)
        elementals.append(matrix)
    p, r = quaternion_vector("1"), quaternion_vector("2")
    d.claim(
        "the matrix of a product is the product of the matrices: R(p r) = R(p) R(r)",
        _matrix_of(hamilton(p, r)),
        _matrix_of(p) * _matrix_of(r),
    )
    r_x, r_y, r_z = elementals
    d.claim(
        "so the matrix of q is R_z(ψ) R_y(θ) R_x(φ)",
        _matrix_of(q),
        r_z * r_y * r_x,
        why="half angles, then sin² + cos² = 1",
        simplify=_is_trig_identity,
    )
    return d.conclude("quaternion", {"quaternion": q}, slide_formula=slides.slide_13_rpy())


def _principal_angles(rng: random.Random) -> tuple[sp.Rational, sp.Rational, sp.Rational]:
    """Exact rational (φ, θ, ψ) with φ, ψ in (−3, 3) ⊂ (−π, π) and θ in (−1.5, 1.5)."""
    return (
        sp.Rational(rng.randint(-3000, 3000), 1000),
        sp.Rational(rng.randint(-1500, 1500), 1000),
        sp.Rational(rng.randint(-3000, 3000), 1000),
    )


def derive_quaternion_to_rpy() -> Derivation:
    """Roll, pitch, yaw from a quaternion, with atan2 and asin; gimbal lock (beyond the slides)."""
    d = Derivation("quaternion-to-rpy", "From a quaternion back to roll, pitch and yaw", slides=())
    phi, theta, psi = rpy_symbols()
    q = quaternion_vector()
    w, x, _, _ = q
    unit = partial(simplify_unit, q=q)
    r_x, r_y, r_z = _textbook_rotations()
    r = d.given("the rotation matrix of roll, pitch, yaw", (r_z * r_y * r_x).applyfunc(sp.expand))
    d.claim("R20 = −sin θ", r[2, 0], -sp.sin(theta))
    d.claim("R21 / R22 = tan φ", r[2, 1] / r[2, 2], sp.tan(phi))
    d.claim("R10 / R00 = tan ψ", r[1, 0] / r[0, 0], sp.tan(psi))
    m = matrix_symbols()
    by_matrix = d.step(
        "for θ in (−π/2, π/2) cos θ > 0, so atan2 of sin·cos θ and cos·cos θ returns the angle "
        "in (−π, π], and asin the pitch",
        sp.Matrix([sp.atan2(m[2, 1], m[2, 2]), sp.asin(-m[2, 0]), sp.atan2(m[1, 0], m[0, 0])]),
        why="atan2(k a, k b) = atan2(a, b) for k > 0",
    )
    results = get("rotation-matrix").results
    rpy = d.step(
        "put in the matrix of a unit quaternion (w² + x² + y² + z² = 1)",
        by_matrix.subs(dict(zip(m, results["matrix_unit"]))),
    )
    homogeneous, any_norm = results["matrix"], results["matrix_any_norm"]
    pitch_sine = d.step(
        "for any non-zero q, sin θ = −R20 of the matrix divided by ‖q‖²",
        sp.factor(-any_norm[2, 0]),
    )
    rpy_any_norm = d.step(
        "atan2 ignores the common factor ‖q‖² > 0: take the undivided matrix of slide 12",
        sp.Matrix(
            [
                sp.atan2(homogeneous[2, 1], homogeneous[2, 2]),
                sp.asin(pitch_sine),
                sp.atan2(homogeneous[1, 0], homogeneous[0, 0]),
            ]
        ),
    )
    d.claim(
        "for a unit q both forms have the same arguments",
        sp.Matrix([homogeneous[2, 2], homogeneous[0, 0], pitch_sine * norm_squared(q)]),
        sp.Matrix(
            [
                results["matrix_unit"][2, 2],
                results["matrix_unit"][0, 0],
                -results["matrix_unit"][2, 0],
            ]
        ),
        simplify=unit,
    )
    d.claim(
        "1 − sin²θ = ((w − y)² + (x + z)²)((w + y)² + (x − z)²) / ‖q‖⁴ ≥ 0: asin is defined",
        1 - pitch_sine**2,
        ((w - q[2]) ** 2 + (x + q[3]) ** 2)
        * ((w + q[2]) ** 2 + (x - q[3]) ** 2)
        / norm_squared(q) ** 2,
        why="so sin θ = ±1 exactly when w = ±y and x = ∓z (numeric code clamps rounding)",
    )
    slide_13 = get("rpy-to-quaternion").result
    rng = random.Random(ROUND_TRIP_SEED)
    for _ in range(_SAMPLES):
        angles = _principal_angles(rng)
        at = dict(zip((phi, theta, psi), angles))
        sample = slide_13.subs(at).evalf(60)
        back = rpy.subs(dict(zip(q, sample)), simultaneous=True)
        d.claim(
            f"round trip at (φ, θ, ψ) = {angles}: slide 13 to 60 digits, then back, equal to 50 digits",
            back.evalf(50),
            sp.Matrix(angles),
            simplify=negligible,
        )
    scaled = rpy_any_norm.subs(dict(zip(q, 3 * slide_13.subs(at).evalf(60))), simultaneous=True)
    d.claim(
        f"the any-norm form recovers {angles} from 3 q as well",
        scaled.evalf(50),
        sp.Matrix(angles),
        simplify=negligible,
    )
    # Gimbal lock.
    locked = d.step(
        "gimbal lock: at θ = π/2 the matrix has R21 = R22 = 0 and R00 = R10 = 0, "
        "so both atan2 become atan2(0, 0): roll and yaw turn about the same line",
        r.subs(theta, sp.pi / 2).applyfunc(sp.simplify),
    )
    d.claim(
        "only φ − ψ is left in it: R(φ, π/2, ψ) = R(φ − ψ, π/2, 0)",
        locked,
        locked.subs({phi: phi - psi, psi: 0}, simultaneous=True),
    )
    gimbal = {}
    delta = sp.Symbol("delta", real=True)
    for key, pitch, label, combined, sign in (
        ("gimbal_north", sp.pi / 2, "π/2", "φ − ψ", 1),
        ("gimbal_south", -sp.pi / 2, "−π/2", "φ + ψ", -1),
    ):
        at_lock = d.step(f"slide 13 at θ = {label}", slide_13.subs(theta, pitch))
        d.claim(
            f"q depends only on {combined}: with φ = δ {'+' if sign > 0 else '−'} ψ, ∂q/∂ψ = 0",
            at_lock.subs(phi, delta + sign * psi).diff(psi),
            sp.zeros(4, 1),
        )
        yaw_zero = d.step("so choose ψ = 0 and put the whole turn into roll", at_lock.subs(psi, 0))
        d.claim("there x / w = tan(φ/2)", yaw_zero[1] / yaw_zero[0], sp.tan(phi / 2))
        angles = d.step(
            "w = cos(φ/2)/√2 > 0 for φ in (−π, π), so φ/2 = atan2(x, w)",
            sp.Matrix([2 * sp.atan2(x, w), pitch, 0]),
        )
        locked_q = {q[2]: sign * w, q[3]: -sign * x}
        back = slide_13.subs(dict(zip((phi, theta, psi), angles)), simultaneous=True)
        d.claim(
            f"these angles give back every unit q at θ = {label} (y = {'' if sign > 0 else '−'}w, "
            f"z = {'−' if sign > 0 else ''}x, so w² + x² = 1/2)",
            back,
            q.subs(locked_q),
            simplify=lambda e: sp.simplify(e.subs(x**2, sp.Rational(1, 2) - w**2)),
        )
        gimbal[key] = angles
    d.step(
        "in words: pitching by ±90° swings the roll axis onto the yaw axis, so a roll and an "
        "opposite yaw (or, at −90°, a roll and an equal yaw) cancel; one angle is lost, and "
        "to_rpy sets yaw to 0 when the pitch sine reaches ±1",
        sp.Eq(sp.Abs(pitch_sine), 1),
    )
    return d.conclude(
        "rpy",
        {
            "rpy": rpy,
            "rpy_any_norm": rpy_any_norm,
            "pitch_sine": pitch_sine,
            **gimbal,
        },
    )
