"""Beyond the slides: normalising, the axis and angle of a quaternion, and slerp.

``normalize`` divides by slide 7's magnitude; ``axis-angle-from-quaternion`` inverts
slide 9 with ``atan2`` (robust for small angles, half turns and non-unit q); ``slerp``
interpolates along the great arc, ``q0 (q0⁻¹ q1)^t``, in closed form.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import sympy as sp

from . import get
from ._core import Derivation, negligible
from .quaternion import conjugate, hamilton, norm_squared, simplify_unit
from .symbols import axis_angle_symbols, quaternion_vector

#: Half-angles (in units of π) at which the angle round trip is checked to 50 digits.
_ROUND_TRIP_BETAS = (
    sp.Rational(1, 1000),
    sp.Rational(1, 3),
    sp.Rational(1, 2),
    sp.Rational(999, 1000),
)
#: Exact unit quaternions (Pythagorean quadruples) for the slerp sample checks.
_SLERP_ENDS = (
    (sp.Rational(4, 5), sp.Rational(1, 5), sp.Rational(-2, 5), sp.Rational(2, 5)),
    (sp.Rational(2, 7), sp.Rational(6, 7), sp.Rational(0), sp.Rational(3, 7)),
)


def _simplify_after(rules: list[tuple[sp.Expr, sp.Expr]]) -> Callable[[sp.Expr], sp.Expr]:
    """A claim simplifier: substitute ``rules`` in order (say a_z² = 1 − a_x² − a_y²), then simplify."""
    return lambda expr: sp.simplify(expr.subs(rules))


def _numerator_on_unit(expr: sp.Expr, q: sp.Matrix) -> sp.Expr:
    """A claim simplifier: the numerator of ``expr``, reduced modulo ``‖q‖² = 1``, simplified."""
    return sp.simplify(simplify_unit(sp.numer(sp.together(expr)), q))


def _evaluated(expr: sp.Expr) -> sp.Expr:
    """A claim simplifier for limits shown unevaluated: evaluate them, then simplify."""
    return sp.simplify(expr.doit())


def derive_normalize() -> Derivation:
    """``q / ‖q‖`` and ``a / ‖a‖`` are unit length (beyond the slides)."""
    d = Derivation("normalize", "Normalising a quaternion or an axis", slides=())
    q = d.given("a non-zero quaternion", quaternion_vector())
    magnitude = d.given("its magnitude (slide 7)", get("inverse").results["norm"])
    normalized = d.step("divide every component by the magnitude", q / magnitude)
    d.claim("the result has magnitude 1", norm_squared(normalized), 1)
    k = sp.Symbol("k", positive=True)
    d.claim(
        "k q normalises to the same unit quaternion for every k > 0",
        normalized.subs({c: k * c for c in q}, simultaneous=True),
        normalized,
    )
    d.claim(
        "normalising twice changes nothing",
        normalized.subs(dict(zip(q, normalized)), simultaneous=True),
        normalized,
    )
    axis = d.given(
        "a non-zero axis a (slide 8 needs it unit length)", sp.Matrix(axis_angle_symbols()[0])
    )
    vector_normalized = d.step("divide it by its length", axis / sp.sqrt(norm_squared(axis)))
    d.claim("the result has length 1", norm_squared(vector_normalized), 1)
    return d.conclude(
        "normalized", {"normalized": normalized, "vector_normalized": vector_normalized}
    )


def derive_axis_angle_from_quaternion() -> Derivation:
    """The axis and angle of a quaternion: slide 9 inverted with atan2 (beyond the slides)."""
    d = Derivation(
        "axis-angle-from-quaternion", "From a quaternion back to an axis and an angle", slides=()
    )
    q = quaternion_vector()
    w, x, y, z = q
    (ax, ay, az), beta = axis_angle_symbols()
    forward = d.given("slide 9: a unit axis a turned by β", get("axis-angle").results["quaternion"])
    vector = sp.Matrix(forward[1:])
    d.claim(
        "the vector part has length² sin²(β/2) for a unit axis",
        norm_squared(vector).subs(az**2, 1 - ax**2 - ay**2),
        sp.sin(beta / 2) ** 2,
    )
    length = sp.sqrt(x**2 + y**2 + z**2)
    angle = d.step(
        "for β in [0, 2π], sin(β/2) ≥ 0: so sin(β/2) = ‖(x, y, z)‖, cos(β/2) = w and "
        "β = 2 atan2(‖(x, y, z)‖, w)",
        2 * sp.atan2(length, w),
        why="atan2 needs only the ratio, so a non-unit q gives the same angle",
    )
    axis = d.step(
        "the axis is the vector part, divided by its length", sp.Matrix([x, y, z]) / length
    )
    # Round trip, symbolically: write S = sin(β/2) > 0 (β in (0, 2π)) and C = cos(β/2).
    sine, cosine = sp.Symbol("S", positive=True), sp.Symbol("C", real=True)
    on_unit_axis = _simplify_after([(az**2, 1 - ax**2 - ay**2), (cosine**2, 1 - sine**2)])
    half = d.step(
        "round trip: take q = (C, S a) with S = sin(β/2) > 0, C = cos(β/2), a a unit axis",
        sp.Matrix([cosine, sine * ax, sine * ay, sine * az]),
    )
    at_half = dict(zip(q, half))
    recovered = angle.subs(at_half) / 2
    d.claim(
        "the recovered half angle has cosine C",
        sp.cos(recovered),
        cosine,
        why="cos atan2(u, v) = v / √(u² + v²), and S² + C² = 1",
        simplify=on_unit_axis,
    )
    d.claim(
        "and sine S; atan2 of a positive S lies in (0, π), as β/2 does: the angle is β",
        sp.sin(recovered),
        sine,
        simplify=on_unit_axis,
    )
    d.claim(
        "the recovered axis is a",
        axis.subs(at_half),
        sp.Matrix([ax, ay, az]),
        simplify=on_unit_axis,
    )
    x_axis = {ax: 1, ay: 0, az: 0}
    for turns in _ROUND_TRIP_BETAS:
        sample = forward.subs({**x_axis, beta: turns * sp.pi})
        d.claim(
            f"round trip at β = {turns}·π, to 50 digits",
            angle.subs(dict(zip(q, sample))).evalf(50),
            turns * sp.pi,
            simplify=negligible,
        )
    k = sp.Symbol("k", positive=True)
    d.claim(
        "k q has the same angle for every k > 0",
        sp.tan(angle.subs({c: k * c for c in q}, simultaneous=True) / 2),
        sp.tan(angle / 2),
    )
    d.claim("a half turn, w = 0, gives exactly π", angle.subs(dict(zip(q, (0, 2, 3, 6)))), sp.pi)
    epsilon = sp.Symbol("epsilon", positive=True)
    d.claim(
        "why not acos(w): near the identity acos(1 − ε) ≈ √(2ε), so a rounding error ε in w "
        "becomes an error √(2ε) in the angle",
        sp.Limit(sp.acos(1 - epsilon) / sp.sqrt(2 * epsilon), epsilon, 0),
        1,
        simplify=_evaluated,
    )
    d.refute(
        "and acos(w) needs ‖q‖ = 1: for q = 2 (the identity, scaled) 2 acos(2) is not an angle",
        2 * sp.acos(2),
        angle.subs(dict(zip(q, (2, 0, 0, 0)))),
    )
    d.claim("while 2 atan2(0, 2) = 0", angle.subs(dict(zip(q, (2, 0, 0, 0)))), 0)
    return d.conclude("angle", {"angle": angle, "axis": axis})


def derive_slerp() -> Derivation:
    """Spherical linear interpolation ``q0 (q0⁻¹ q1)^t`` in closed form (beyond the slides)."""
    d = Derivation("slerp", "Spherical linear interpolation (slerp)", slides=())
    q0, q1 = quaternion_vector("0"), quaternion_vector("1")
    t, omega = sp.Symbol("t", real=True), sp.Symbol("Omega", real=True)
    (ax, ay, az), beta = axis_angle_symbols()
    one = sp.Matrix([1, 0, 0, 0])
    d.given(
        "unit quaternions q0, q1 and a fraction t; q(t) = q0 (q0⁻¹ q1)^t", sp.Matrix.hstack(q0, q1)
    )
    relative = d.step(
        "the relative rotation r = q0⁻¹ q1 = q0* q1 (unit q0)", hamilton(conjugate(q0), q1)
    )
    cos_omega = (q0.T * q1)[0]
    d.claim("its real part is the dot product q0 · q1 =: cos Ω", relative[0], cos_omega)
    d.claim(
        "‖r‖² = ‖q0‖² ‖q1‖², so r is a unit quaternion",
        norm_squared(relative),
        norm_squared(q0) * norm_squared(q1),
    )
    polar = d.step(
        "so r = cos Ω + sin Ω a for a unit axis a: slide 9 with β = 2Ω",
        get("axis-angle").results["quaternion"].subs(beta, 2 * omega),
    )
    power = d.step(
        "r^t turns about the same axis by t times the angle", polar.subs(omega, t * omega)
    )
    d.claim(
        "consistent with the product: r² = r r (t = 2)",
        hamilton(polar, polar),
        power.subs(t, 2),
        simplify=_simplify_after([(az**2, 1 - ax**2 - ay**2)]),
    )
    d.claim(
        "its vector part: sin(tΩ) a = sin(tΩ) (r − cos Ω) / sin Ω",
        power - sp.cos(t * omega) * one,
        sp.sin(t * omega) * (polar - sp.cos(omega) * one) / sp.sin(omega),
        why="sin Ω a is the vector part of r",
    )
    d.claim(
        "so r^t = (sin((1 − t)Ω) + sin(tΩ) r) / sin Ω",
        power,
        (sp.sin((1 - t) * omega) * one + sp.sin(t * omega) * polar) / sp.sin(omega),
        why="sin((1 − t)Ω) = sin Ω cos tΩ − cos Ω sin tΩ",
    )
    r_t = (sp.sin((1 - t) * omega) * one + sp.sin(t * omega) * relative) / sp.sin(omega)
    d.step("the same with r = q0* q1 written out", r_t)
    product = d.step("multiply on the left by q0", hamilton(q0, r_t))
    slerp = (sp.sin((1 - t) * omega) * q0 + sp.sin(t * omega) * q1) / sp.sin(omega)
    d.claim(
        "q0 q0* = 1 for unit q0: q(t) = (sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω",
        product,
        slerp,
        why="w0² + x0² + y0² + z0² = 1",
        simplify=partial(_numerator_on_unit, q=q0),
    )
    d.claim("q(0) = q0", slerp.subs(t, 0), q0)
    d.claim("q(1) = q1", slerp.subs(t, 1), q1)
    a, b = sp.sin((1 - t) * omega), sp.sin(t * omega)
    d.claim(
        "‖q(t)‖² sin²Ω = a² ‖q0‖² + b² ‖q1‖² + 2ab q0 · q1 with a = sin((1 − t)Ω), b = sin(tΩ)",
        norm_squared(slerp) * sp.sin(omega) ** 2,
        a**2 * norm_squared(q0) + b**2 * norm_squared(q1) + 2 * a * b * cos_omega,
    )
    d.claim(
        "for unit inputs with q0 · q1 = cos Ω that is sin²Ω: q(t) is a unit quaternion",
        a**2 + b**2 + 2 * a * b * sp.cos(omega),
        sp.sin(omega) ** 2,
    )
    d.claim(
        "q0 · q(t) = (a ‖q0‖² + b q0 · q1) / sin Ω",
        (q0.T * slerp)[0],
        (a * norm_squared(q0) + b * cos_omega) / sp.sin(omega),
    )
    d.claim(
        "= cos(tΩ) for unit inputs: the angle from q0 grows evenly with t",
        (a + b * sp.cos(omega)) / sp.sin(omega),
        sp.cos(t * omega),
    )
    start, end = (sp.Matrix(e) for e in _SLERP_ENDS)
    at_ends = {**dict(zip(q0, start)), **dict(zip(q1, end)), omega: sp.acos((start.T * end)[0])}
    for fraction in (sp.Rational(1, 3), sp.Rational(4, 5)):
        d.claim(
            f"at exact unit quaternions and t = {fraction}: ‖q(t)‖ = 1 to 50 digits",
            norm_squared(slerp.subs({**at_ends, t: fraction})).evalf(50),
            1,
            simplify=negligible,
        )
    rotation = get("rotation-matrix").results["matrix"]
    q = quaternion_vector()
    d.claim(
        "shortest path: −q1 is the same rotation as q1 (R(−q) = R(q))",
        rotation.subs({c: -c for c in q}, simultaneous=True),
        rotation,
    )
    d.claim(
        "and flips the sign of cos Ω: when q0 · q1 < 0, slerp to −q1 instead, so Ω ≤ π/2 "
        "and the turn 2Ω from q0 is at most half a turn",
        (q0.T * (-q1))[0],
        -cos_omega,
    )
    small_angle = d.step(
        "small angles: as Ω → 0, sin Ω in the denominator loses precision; take the limit",
        slerp.applyfunc(lambda e: sp.simplify(sp.limit(e, omega, 0))),
    )
    d.claim(
        "it is the straight line (1 − t) q0 + t q1 (numeric code switches to it, then normalises)",
        small_angle,
        (1 - t) * q0 + t * q1,
    )
    chord, sum_ = norm_squared(q0 - q1), norm_squared(q0 + q1)
    d.claim(
        "‖q0 − q1‖² = ‖q0‖² + ‖q1‖² − 2 q0 · q1",
        chord,
        norm_squared(q0) + norm_squared(q1) - 2 * cos_omega,
    )
    d.claim(
        "so for unit inputs ‖q0 − q1‖² = 2 − 2 cos Ω = 4 sin²(Ω/2) and ‖q0 + q1‖² = 4 cos²(Ω/2)",
        sp.Matrix([2 - 2 * sp.cos(omega), 2 + 2 * sp.cos(omega)]),
        sp.Matrix([4 * sp.sin(omega / 2) ** 2, 4 * sp.cos(omega / 2) ** 2]),
    )
    angle = d.step(
        "hence Ω = 2 atan2(‖q0 − q1‖, ‖q0 + q1‖) in [0, π]: unlike acos(q0 · q1) it never "
        "leaves its domain when rounding pushes the dot product past 1, and it keeps full "
        "precision at small Ω",
        2 * sp.atan2(sp.sqrt(chord), sp.sqrt(sum_)),
    )
    d.claim(
        "check at exact unit quaternions: cos Ω equals the dot product to 50 digits",
        sp.cos(angle.subs(at_ends)).evalf(50),
        cos_omega.subs(at_ends).evalf(50),
        simplify=negligible,
    )
    return d.conclude(
        "slerp",
        {"slerp": slerp, "cos_omega": cos_omega, "omega": angle, "small_angle": small_angle},
    )


def derive_uniform_rotation() -> Derivation:
    """Shoemake's uniformly random unit quaternion from three uniform numbers (beyond the slides)."""
    d = Derivation("uniform-rotation", "A uniformly random rotation (Shoemake)", slides=())
    u0, u1, u2 = sp.symbols("u0 u1 u2", real=True)
    d.given("three independent numbers u0, u1, u2, uniform in [0, 1]", sp.Matrix([u0, u1, u2]))
    radii = d.step(
        "split the unit 4-sphere into two circles of radii √(1 − u0) and √u0",
        sp.Matrix([sp.sqrt(1 - u0), sp.sqrt(u0)]),
    )
    angles = d.step("and turn around each circle by a uniform angle", 2 * sp.pi * sp.Matrix([u1, u2]))
    q = d.step(
        "the quaternion (x, y, z, w) = (r1 sin θ1, r1 cos θ1, r2 sin θ2, r2 cos θ2)",
        sp.Matrix([
            radii[0] * sp.sin(angles[0]), radii[0] * sp.cos(angles[0]),
            radii[1] * sp.sin(angles[1]), radii[1] * sp.cos(angles[1]),
        ]),
    )
    d.claim("it is a unit quaternion", norm_squared(q), 1)
    jacobian = q.jacobian(sp.Matrix([u0, u1, u2]))
    density = d.step(
        "the volume the map sweeps per unit of (u0, u1, u2): √det(JᵀJ) of its Jacobian J",
        sp.sqrt(sp.simplify((jacobian.T * jacobian).det())),
    )
    d.claim(
        "it is the same everywhere (2π², the whole 3-sphere's area, over a unit cube), so "
        "uniform (u0, u1, u2) give uniformly distributed rotations",
        density, 2 * sp.pi**2,
    )
    return d.conclude("quaternion_xyzw", {"quaternion_xyzw": q})
