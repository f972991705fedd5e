"""The classic quaternion mistakes: a model of each wrong answer and the sentence that names it.

A check lists the mistakes a student is likely to make on it. When an answer fails, the
check compares it with each mistake's model; if the answer matches the model on every case
it failed, the student is told the misconception, not just "wrong":

    >>> from quatlearn import scalar
    >>> m = swapped_product(scalar.multiply)
    >>> m.model((0, 1, 0, 0), (0, 0, 1, 0))          # what q2 q1 gives for i j
    (0, 0, 0, -1)

Numeric models take the check's arguments and are built from quatlearn's public API (no
formula is typed here). Symbolic models are zero-argument callables returning the wrong
sympy expression, built from the derivations by the exercise set.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

__all__ = [
    "MESSAGES",
    "Mistake",
    "acos_angle",
    "conjugate_as_inverse",
    "degrees_in",
    "degrees_out",
    "degrees_per_second",
    "exp_full_angle",
    "full_angle",
    "log_no_small_angle_branch",
    "missing_half_rate",
    "mistake",
    "naive_trace",
    "no_small_angle_branch",
    "norm_not_squared",
    "norm_squared",
    "omega_wrong_frame",
    "pure_yaw_shortcut",
    "read_transposed",
    "roll_yaw_swapped_out",
    "rotvec_half_angle",
    "rotvec_not_canonical",
    "rpy_wrong_order",
    "sandwich_over_norm",
    "squares_plus_one",
    "swapped_product",
    "swapped_sandwich",
    "swapped_unnormalised_sandwich",
    "transposed",
    "unclamped_asin",
    "unnormalised_axis",
    "unnormalised_euler",
    "unnormalised_matrix",
    "unnormalised_rotation",
    "wxyz_out",
    "xyzw_out",
    "xyzw_throughout",
    "ypr_order",
]

#: mistake name -> the sentence a student reads
MESSAGES = {
    "swapped-product": (
        "terms right, order q2·q1: the quaternion product is not commutative, so "
        "q1 q2 ≠ q2 q1 (slide 5)"
    ),
    "swapped-sandwich": (
        "you computed q⁻¹ P q (q* P q for a unit q), which rotates the other way; the rotation "
        "is P_B = q P_A q⁻¹ (slide 10) — the product is not commutative"
    ),
    "norm-not-squared": (
        "you divided by ‖q‖; the inverse is q*/‖q‖² (slide 7 prints q*/‖q‖, which is "
        "right only when ‖q‖ = 1)"
    ),
    "conjugate-as-inverse": (
        "you used the conjugate q* as the inverse; that holds only for unit quaternions — "
        "for a non-unit q, q⁻¹ = q*/‖q‖² (slide 7)"
    ),
    "full-angle": (
        "you used the full angle; a rotation quaternion uses the half angle, "
        "cos(β/2) + sin(β/2)·a (slide 8)"
    ),
    "degrees": (
        "the angles are in radians; your answer treats them as degrees "
        "(no math.radians / math.degrees is needed)"
    ),
    "xyzw-order": (
        "components in (x, y, z, w) order; the slides and quatlearn write (w, x, y, z), "
        "w first (tf and ROS messages are the ones that put w last)"
    ),
    "wxyz-order": (
        "components in (w, x, y, z) order; tf::Quaternion and geometry_msgs/Quaternion "
        "take (x, y, z, w), w last"
    ),
    "transposed": (
        "you gave the transpose Rᵀ, which is the inverse rotation (the matrix of q* P q, not "
        "q P q*); check the signs of the w terms against slide 12"
    ),
    "norm-squared": (
        "you returned ‖q‖²; the magnitude ‖q‖ is its square root (slide 7)"
    ),
    "translate-then-rotate": (
        "you translated first; tf's Transform rotates first and then translates, "
        "p' = R p + t (slides 14–15)"
    ),
    "rpy-order": (
        "the factors are composed in the wrong order: q = q_z(yaw) q_y(pitch) q_x(roll) "
        "(slide 13, tf's setRPY), not q_x q_y q_z"
    ),
    "not-divided-by-norm-squared": (
        "your result is ‖q‖² times the right one: q P q* (and slide 12's matrix) assume "
        "‖q‖ = 1; for any other q divide by ‖q‖² — q⁻¹ = q*/‖q‖² (slide 7) — or normalise q first"
    ),
    "swapped-unnormalised-sandwich": (
        "two slips at once: q* P q rotates the other way (the rotation is q P q⁻¹, slide 10), "
        "and q* is the inverse only of a unit q (q⁻¹ = q*/‖q‖², slide 7)"
    ),
    "transposed-product-matrix": (
        "your matrix is the transpose of slide 6's: its first column is q1 = (w1, x1, y1, z1) "
        "and its first row (w1, −x1, −y1, −z1); the transpose is the matrix of q1* q2"
    ),
    "unnormalised-axis": (
        "the axis must be a unit vector (slide 8): divide it by its length before using it; "
        "with an axis of any other length the quaternion is not unit length, not a rotation "
        "quaternion"
    ),
    "ypr-order": (
        "the arguments are (roll, pitch, yaw), in that order (slide 13, tf's setRPY(roll, "
        "pitch, yaw)); your code reads them as (yaw, pitch, roll), so roll and yaw are swapped"
    ),
    "roll-yaw-swapped": (
        "you returned (yaw, pitch, roll); return (roll, pitch, yaw), roll (about x) first"
    ),
    "unclamped-asin": (
        "math.asin failed at pitch ±90°: rounding makes its argument come out a hair beyond ±1 "
        "(±1.0000000000000002) exactly at gimbal lock; clamp it to [−1, 1] before asin"
    ),
    "naive-trace": (
        "you used the trace formula w = √(1 + trace)/2 and divided by 4w for every matrix: it "
        "divides by zero at 180° and loses digits close to 180°; start from the largest of "
        "4w², 4x², 4y², 4z² (Shepperd's method, notebook 04)"
    ),
    "squares-plus-one": (
        "your w component has + signs: each unit squares to −1 (i² = j² = k² = −1; slide 3's "
        "\"equal to √−1\" means exactly that), so w = w1 w2 − x1 x2 − y1 y2 − z1 z2"
    ),
    "read-transposed": (
        "you read the matrix transposed, so your quaternion is the inverse rotation (x, y, z "
        "have the wrong sign relative to w): 4wx is m[2][1] − m[1][2] (slide 12's R), not "
        "m[1][2] − m[2][1]"
    ),
    "pure-yaw-shortcut": (
        "2·atan2(z, w) is the yaw of a pure yaw rotation only (x = y = 0); for a general "
        "rotation it is the angle of the z part alone — the yaw is atan2(2(wz + xy), "
        "1 − 2(y² + z²)) (slide 13)"
    ),
    "missing-half": (
        "a factor ½ is missing: q̇ = ½ q (0, ω), and turning at ω for Δt is the increment "
        "exp(ω Δt/2) = (cos(θ/2), sin(θ/2) n) with θ = ‖ω‖Δt — without the ½ the attitude "
        "turns twice as fast as ω (`quatlearn derive kinematics`)"
    ),
    "omega-wrong-frame": (
        "the product is on the wrong side: a gyroscope measures ω in the body's own axes, so "
        "q̇ = ½ q (0, ω) and q_{k+1} = q_k exp(ω Δt/2), ω on the right; ½ (0, ω) q is the rule "
        "for ω given in the fixed (world) axes (`quatlearn derive kinematics`)"
    ),
    "exp-full-angle": (
        "you used the full angle: the rotation vector r turns by θ = ‖r‖, and its quaternion "
        "is exp(r/2) = (cos(θ/2), sin(θ/2) r/θ); (cos θ, sin θ r/θ) is exp(r), a turn by 2θ "
        "(`quatlearn derive exp-map`)"
    ),
    "degrees-per-second": (
        "the gyro rates are in rad/s; your answer treats them as degrees per second "
        "(no math.radians is needed)"
    ),
    "unnormalised-euler": (
        "you took Euler steps q + ½ Δt q (0, ω): each one multiplies ‖q‖² by 1 + (‖ω‖Δt/2)², "
        "so the attitudes stop being unit quaternions (and lag behind the true turn); the "
        "exact step q_k exp(ω Δt/2) is a product of unit quaternions and stays unit "
        "(`quatlearn derive integration`; renormalising Euler fixes the length, not the error)"
    ),
    "no-small-angle-branch": (
        "sin(θ/2)/θ is 0/0 at θ = 0, and θ = √(r·r) underflows to 0 for ‖r‖ below about "
        "1e-154 even when r ≠ 0: below a small angle use the series "
        "sin(θ/2)/θ = ½ − θ²/48 + θ⁴/3840 (the exp map's small-angle branch, `quatlearn derive "
        "exp-map`), which has no division"
    ),
    "acos-angle": (
        "θ = 2·acos(w) loses the small angles: acos is ill-conditioned at w = 1 (its slope "
        "−1/√(1 − w²) is unbounded), so the rounding of w alone (about 1e-16) costs a relative "
        "error of about 4e-16/θ² — 4e-5 at θ = 1e-6 — and below θ ≈ 2e-8 w rounds to exactly 1 "
        "and θ comes out 0; use θ = 2·atan2(‖v‖, w), accurate to an ulp at every angle "
        "(`quatlearn derive log-map`)"
    ),
    "log-no-small-angle-branch": (
        "θ/‖v‖ is 0/0 at the identity, and ‖v‖ = √(v·v) underflows to 0 for ‖v‖ below about "
        "1e-154 even when v ≠ 0: below a small ‖v‖ use the limit 2·atan2(s, w)/s = "
        "(2/w)(1 − t²/3 + …), t = s/w, so r = 2v/w there (the log map's small-angle branch, "
        "`quatlearn derive log-map`), which has no division by ‖v‖"
    ),
    "rotvec-not-canonical": (
        "q and −q are the same rotation, and you kept the sign with w < 0: its angle "
        "2·atan2(‖v‖, w) is more than π. The canonical rotation vector takes the sign with "
        "w ≥ 0 (negate q first when w < 0), so that θ is in [0, π] (`quatlearn derive log-map`)"
    ),
    "rotvec-half-angle": (
        "you returned log q = (θ/2) n, half the rotation vector: q = (cos(θ/2), sin(θ/2) n) "
        "holds the half angle, so r = 2 log q = θ n with θ = 2·atan2(‖v‖, w) "
        "(`quatlearn derive log-map`)"
    ),
}


@dataclass(frozen=True)
class Mistake:
    """A named misconception, what it produces (``model``) and what to tell the student."""

    name: str
    message: str
    model: Callable


def mistake(name: str, model: Callable, message: str | None = None) -> Mistake:
    """The catalogued mistake ``name`` with its standard message (or ``message``)."""
    return Mistake(name, message or MESSAGES[name], model)


def _sandwich(q, v):
    from quatlearn import scalar

    product = scalar.multiply(scalar.multiply(q, (0.0, *v)), scalar.conjugate(q))
    return tuple(product[1:])


def swapped_product(reference: Callable) -> Mistake:
    """``reference(q, p)`` where ``reference(p, q)`` was asked for."""
    return mistake("swapped-product", lambda p, q, *rest: reference(q, p, *rest))


def norm_not_squared() -> Mistake:
    """The slide-7 erratum: ``q*/‖q‖`` (which is ``normalize(conjugate(q))``)."""
    from quatlearn import scalar

    return mistake("norm-not-squared", lambda q: scalar.normalize(scalar.conjugate(q)))


def conjugate_as_inverse() -> Mistake:
    """``q*`` returned as the inverse of a non-unit ``q``."""
    from quatlearn import scalar

    return mistake("conjugate-as-inverse", lambda q: scalar.conjugate(q))


def unnormalised_rotation() -> Mistake:
    """``q v q*`` for a non-unit ``q`` (the vector comes out scaled by ‖q‖²)."""
    return mistake("not-divided-by-norm-squared", _sandwich)


def swapped_unnormalised_sandwich() -> Mistake:
    """``q* v q`` for a non-unit ``q``: rotated the other way and scaled by ‖q‖²."""
    from quatlearn import scalar

    def model(q, v):
        return tuple(scalar.norm(q) ** 2 * c for c in scalar.rotate(scalar.conjugate(q), v))

    return mistake("swapped-unnormalised-sandwich", model)


def unnormalised_matrix() -> Mistake:
    """The matrix of ``v ↦ q v q*`` without the division by ‖q‖²."""

    def model(q):
        columns = [_sandwich(q, axis) for axis in ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0))]
        return tuple(tuple(column[row] for column in columns) for row in range(3))

    return mistake("not-divided-by-norm-squared", model)


def full_angle(reference: Callable, angles: tuple[int, ...]) -> Mistake:
    """``reference`` with the angle arguments at positions ``angles`` doubled (β for β/2)."""

    def model(*args):
        return reference(*(2 * a if i in angles else a for i, a in enumerate(args)))

    return mistake("full-angle", model)


def degrees_in(reference: Callable, angles: tuple[int, ...]) -> Mistake:
    """``reference`` as if the radian arguments at ``angles`` had been given in degrees."""

    def model(*args):
        return reference(*(math.radians(a) if i in angles else a for i, a in enumerate(args)))

    return mistake("degrees", model)


def degrees_out(reference: Callable, pick: Callable | None = None) -> Mistake:
    """``reference`` with its angle output(s) in degrees; ``pick`` maps the output to the
    angles (default: every number)."""

    def model(*args):
        result = reference(*args)
        if pick is not None:
            return pick(result, math.degrees)
        if isinstance(result, (tuple, list)):
            return tuple(math.degrees(a) for a in result)
        return math.degrees(result)

    return mistake("degrees", model)


def xyzw_out(reference: Callable) -> Mistake:
    """``reference``'s quaternion returned as ``(x, y, z, w)``."""

    def model(*args):
        w, x, y, z = reference(*args)
        return (x, y, z, w)

    return mistake("xyzw-order", model)


def xyzw_throughout(reference: Callable, quaternions: tuple[int, ...] = (0, 1)) -> Mistake:
    """Code written for ``(x, y, z, w)``: reads the quaternion arguments at ``quaternions``
    and returns its quaternion in that order."""

    def model(*args):
        read = [(a[3], a[0], a[1], a[2]) if i in quaternions else a for i, a in enumerate(args)]
        w, x, y, z = reference(*read)
        return (x, y, z, w)

    return mistake("xyzw-order", model)


def swapped_sandwich() -> Mistake:
    """``q* v q`` where ``q v q⁻¹`` was asked for: the rotation the other way."""
    from quatlearn import scalar

    return mistake("swapped-sandwich", lambda q, v: scalar.rotate(scalar.conjugate(q), v))


def transposed(reference: Callable, name: str = "transposed") -> Mistake:
    """The transpose of the square matrix ``reference`` gives."""

    def model(*args):
        rows = reference(*args)
        return tuple(tuple(row[c] for row in rows) for c in range(len(rows)))

    return mistake(name, model)


def unnormalised_axis() -> Mistake:
    """``(cos β/2, sin β/2 · a)`` with the axis ``a`` used as given, not normalised."""
    from quatlearn import scalar

    def model(axis, angle):
        w, *vector = scalar.from_axis_angle(axis, angle)
        length = math.sqrt(sum(a * a for a in axis))
        return (w, *(length * c for c in vector))

    return mistake("unnormalised-axis", model)


def ypr_order(reference: Callable) -> Mistake:
    """``reference(yaw, pitch, roll)`` where ``reference(roll, pitch, yaw)`` was asked for."""
    return mistake("ypr-order", lambda roll, pitch, yaw: reference(yaw, pitch, roll))


def roll_yaw_swapped_out(reference: Callable) -> Mistake:
    """``reference``'s ``(roll, pitch, yaw)`` returned as ``(yaw, pitch, roll)``."""

    def model(*args):
        roll, pitch, yaw = reference(*args)
        return (yaw, pitch, roll)

    return mistake("roll-yaw-swapped", model)


def unclamped_asin(reference: Callable) -> Mistake:
    """``reference``'s angles, except that ``math.asin`` raises at exact gimbal lock (where
    ``reference``'s pitch is exactly ±π/2), as an unclamped textbook formula does."""

    def model(*args):
        roll, pitch, yaw = reference(*args)
        if abs(pitch) == math.pi / 2:
            raise ValueError("math domain error")
        return (roll, pitch, yaw)

    return mistake("unclamped-asin", model)


def naive_trace() -> Mistake:
    """Shepperd's w branch (``w = √(1 + trace)/2``, the rest over ``4w``) for every matrix."""
    from quatlearn._generated import scalar as formulas

    return mistake("naive-trace", formulas.from_matrix_w)


def norm_squared() -> Mistake:
    """``‖q‖²`` returned as the magnitude."""
    from quatlearn import scalar

    return mistake("norm-squared", lambda q: scalar.norm(q) ** 2)


def wxyz_out(reference: Callable) -> Mistake:
    """An ``(x, y, z, w)`` result returned as ``(w, x, y, z)`` (the tf-layer mistake)."""

    def model(*args):
        x, y, z, w = reference(*args)
        return (w, x, y, z)

    return mistake("wxyz-order", model)


def rpy_wrong_order() -> Mistake:
    """``q_x(roll) q_y(pitch) q_z(yaw)`` instead of ``q_z(yaw) q_y(pitch) q_x(roll)``."""
    from quatlearn import scalar

    def model(roll, pitch, yaw):
        qx = scalar.from_axis_angle((1.0, 0.0, 0.0), roll)
        qy = scalar.from_axis_angle((0.0, 1.0, 0.0), pitch)
        qz = scalar.from_axis_angle((0.0, 0.0, 1.0), yaw)
        return scalar.multiply(scalar.multiply(qx, qy), qz)

    return mistake("rpy-order", model)


def squares_plus_one() -> Mistake:
    """The product with ``i² = j² = k² = +1``: its w is ``w1 w2 + x1 x2 + y1 y2 + z1 z2``
    (the w of ``p q*``), its vector part right."""
    from quatlearn import scalar

    def model(p, q):
        return (scalar.multiply(p, scalar.conjugate(q))[0], *scalar.multiply(p, q)[1:])

    return mistake("squares-plus-one", model)


def sandwich_over_norm() -> Mistake:
    """``q v q*/‖q‖``, the rotation with slide 7's ``q⁻¹ = q*/‖q‖``: ``‖q‖`` times the
    rotated vector."""
    from quatlearn import scalar

    return mistake("norm-not-squared",
                   lambda q, v: tuple(scalar.norm(q) * c for c in scalar.rotate(q, v)))


def read_transposed(reference: Callable) -> Mistake:
    """``reference`` of the transpose of its matrix argument (for ``from_matrix``: the
    inverse rotation)."""
    return mistake("read-transposed", lambda m: reference(tuple(zip(*m))))


def pure_yaw_shortcut(reference: Callable) -> Mistake:
    """``reference`` (a yaw of a quaternion message) of the rotation's z part alone, the unit
    quaternion along ``(w, 0, 0, z)``: what ``2·atan2(z, w)`` gives."""
    from quatlearn import tf

    return mistake("pure-yaw-shortcut",
                   lambda msg: reference(tf.Quaternion(0.0, 0.0, msg.z, msg.w).normalized()))


# -- orientation over time: the exp map and integrating angular rates --------------------------


def _scaled_rates(rates, factor: float) -> list[tuple[float, ...]]:
    """Each 3-vector of the sequence ``rates`` times ``factor``."""
    return [tuple(factor * float(c) for c in rate) for rate in rates]


def _with_rates(reference: Callable, position: int, factor: float) -> Callable:
    """``reference`` with its sequence of angular rates (argument ``position``) scaled."""

    def model(*args):
        return reference(*(_scaled_rates(a, factor) if i == position else a
                           for i, a in enumerate(args)))

    return model


def missing_half_rate(reference: Callable, position: int) -> Mistake:
    """``reference`` with the angular rates at ``position`` doubled: what ``q (0, ω)`` for
    ``½ q (0, ω)`` (or the increment ``exp(ω Δt)`` for ``exp(ω Δt/2)``) integrates to."""
    return mistake("missing-half", _with_rates(reference, position, 2.0))


def degrees_per_second(reference: Callable, position: int) -> Mistake:
    """``reference`` as if the rad/s rates at ``position`` had been given in degrees per second."""
    return mistake("degrees-per-second", _with_rates(reference, position, math.pi / 180))


def omega_wrong_frame(reference: Callable) -> Mistake:
    """``reference(..., frame="world")`` where the body-frame answer was asked for: the
    increment multiplied on the left, ``exp(ω Δt/2) q``."""
    return mistake("omega-wrong-frame", lambda *args: reference(*args, frame="world"))


def unnormalised_euler(integrate: Callable) -> Mistake:
    """``integrate(..., method="euler")``: first-order steps ``q + ½ Δt q (0, ω)``, never
    renormalised (their length grows by ``√(1 + (‖ω‖Δt/2)²)`` a step)."""
    return mistake("unnormalised-euler", lambda *args: integrate(*args, method="euler"))


def exp_full_angle(reference: Callable) -> Mistake:
    """``reference(2 r)`` for the rotation vector ``r``: ``(cos θ, sin θ r/θ)``, the full angle."""
    return mistake("exp-full-angle", lambda r: reference(tuple(2.0 * float(c) for c in r)))


def no_small_angle_branch(reference: Callable, hypot: bool = False) -> Mistake:
    """``reference(r)``, except that it raises where the angle computed as ``√(r·r)`` is 0 — at
    ``r = 0`` and wherever every ``r_i²`` underflows (``‖r‖ ≲ 1e-162``), as ``sin(θ/2)/θ``
    with no small-angle branch does; ``hypot=True``: the angle from ``math.hypot``, which
    underflows only at ``r = 0``. Elsewhere ``sin(θ/2)/θ`` is as accurate as the branch, even
    at θ = 1e-12, so the model is right there."""

    def model(r):
        values = [float(c) for c in r]
        theta = math.hypot(*values) if hypot else math.sqrt(sum(c * c for c in values))
        if theta == 0:
            raise ZeroDivisionError("float division by zero")
        return reference(r)

    return mistake("no-small-angle-branch", model)


# -- the log map: quaternion to rotation vector ------------------------------------------------


def _canonical_w(q) -> float:
    """``|w|``: the real part of the sign of ``q`` with w ≥ 0."""
    return abs(float(q[0]))


def acos_angle(reference: Callable, axis: str = "normalised") -> Mistake:
    """``reference(q)`` (the canonical rotation vector) with its angle from ``2·acos(w)``
    (w ≥ 0). ``axis="normalised"``: that angle along the reference's direction ``v/‖v‖``, so
    the vector carries acos's error (relative ≈ 4e-16/θ², and 0 where w rounds to 1);
    ``"sine"``: ``n = v/sin(θ/2)`` with the same θ, whose error cancels where w < 1 and which
    raises where w rounds to 1 (θ = 0, 0/0); ``"sine-guarded"``: the same, 0 where θ = 0."""
    if axis not in ("normalised", "sine", "sine-guarded"):
        raise ValueError(f"acos_angle(): axis must be 'normalised', 'sine' or 'sine-guarded'; got {axis!r}")

    def model(q):
        theta = 2 * math.acos(_canonical_w(q))
        right = reference(q)
        if axis == "normalised":
            length = math.hypot(*right)
            return tuple(theta * c / length if length else 0.0 for c in right)
        if theta == 0:
            if axis == "sine":
                raise ZeroDivisionError("float division by zero")
            return (0.0, 0.0, 0.0)
        return right

    return mistake("acos-angle", model)


def log_no_small_angle_branch(reference: Callable, hypot: bool = False) -> Mistake:
    """``reference(q)``, except that it raises where ``s = ‖v‖`` computed as ``√(v·v)`` is 0 —
    at the identity and wherever every ``v_i²`` underflows — as ``atan2(s, w)/s`` with no
    small-angle branch does; ``hypot=True``: ``s`` from ``math.hypot``, 0 only at v = 0."""

    def model(q):
        v = [float(c) for c in q[1:]]
        s = math.hypot(*v) if hypot else math.sqrt(sum(c * c for c in v))
        if s == 0:
            raise ZeroDivisionError("float division by zero")
        return reference(q)

    return mistake("log-no-small-angle-branch", model)


def rotvec_not_canonical() -> Mistake:
    """``2 log q`` for the sign of ``q`` as given: the angle ``2·atan2(‖v‖, w)`` is above π
    where w < 0 (the same rotation as the canonical vector, another vector)."""
    from quatlearn import motion

    return mistake("rotvec-not-canonical", lambda q: tuple(2.0 * float(c) for c in motion.log(q)[1:]))


def rotvec_half_angle(reference: Callable) -> Mistake:
    """Half of ``reference(q)``: the vector part of ``log q``, ``(θ/2) n``."""
    return mistake("rotvec-half-angle", lambda q: tuple(float(c) / 2 for c in reference(q)))
