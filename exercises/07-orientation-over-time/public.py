"""Public checks of set 07 (beyond the slides): orientation over time.

References: the ``kinematics`` derivation (q̇ = ½ q (0, ω) for a body rate ω), and
``quatlearn._motion_scalar``'s ``from_rotvec`` (the exp map r ↦ exp(r/2), generated from
``exp-map`` with its derived small-angle branch), ``to_rotvec`` (the canonical rotation vector
2·atan2(s, w)/s · v of the sign with w ≥ 0, ``log-map``) and ``integrate`` (the exact step
q_{k+1} = q_k exp(ω_k Δt/2), ω_k held over each sample; ``integration``). q̇ is compared
exactly: it is a 4-vector of rates, not a rotation, so −q̇ is wrong. Quaternions are compared
as rotations (q and −q count, unit length required), the attitudes of a trace one by one;
rotation vectors relative to their length (``compare.RotationVector``), so that a tiny
rotation must be as accurate as a large one.

The edge cases are fixed here, met under every seed: r = 0 exactly, a tiny r whose squares
underflow (1e-170: √(r·r) is 0 though r is not), θ ≈ 1e-12 (where sin(θ/2)/θ is still exact,
so a correct answer without a small-angle branch must pass it), θ = π about x and about a
general axis, θ = 2π and 10; for the log map the identity, a vector part whose squares
underflow, θ = 1e-9 (w rounds to 1, so 2·acos(w) is 0), 3e-8, 1e-6 and 1e-5 (where 2·acos(w)
is off by 7e-3, 4e-5 and 4e-8 of θ: the tolerance is 1e-9 of θ), w = 0 (θ = π, either sign)
and w < 0 (the canonical sign flips it); traces from a tilted start (so that ω's frame matters), a gyro
at rest (zero rates: the exp map's r = 0 inside the integration), one step of π and a long
trace of 2000 samples.
"""

from __future__ import annotations

import math

from quatlearn import _motion_scalar as motion
from quatlearn import derive, scalar
from quatlearn.derive.symbols import quaternion_symbols
from quatlearn.grading import feedback
from quatlearn.grading.check import Case, ExpressionCheck, FunctionCheck
from quatlearn.grading.compare import Rotation, RotationVector


def _rate_body():
    return derive.get("kinematics").results["rate_body"]


def _rate_without_half():
    return 2 * _rate_body()


def _rate_world_side():
    """½ (0, ω) q: the world-frame rule with the body rate's symbols."""
    results = derive.get("kinematics").results
    world = results["rate_world"]
    names = {s.name: s for s in world.free_symbols}
    rates = {s.name: s for s in _rate_body().free_symbols}
    return world.xreplace({names[f"omega_world_{a}"]: rates[f"omega_{a}"] for a in "xyz"})


def from_rotvec_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    return FunctionCheck(
        f"from_rotvec — {name}", "from_rotvec", motion.from_rotvec, cases, compare=Rotation(),
        points=points, returns="a tuple (w, x, y, z)",
        mistakes=(feedback.exp_full_angle(motion.from_rotvec),
                  feedback.no_small_angle_branch(motion.from_rotvec),
                  feedback.no_small_angle_branch(motion.from_rotvec, hypot=True),
                  feedback.xyzw_out(motion.from_rotvec)),
    )


def to_rotvec_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    reference = motion.to_rotvec
    return FunctionCheck(
        f"to_rotvec — {name}", "to_rotvec", reference, cases, compare=RotationVector(),
        points=points, returns="a tuple (r_x, r_y, r_z)",
        mistakes=(feedback.acos_angle(reference),
                  feedback.acos_angle(reference, axis="sine-guarded"),
                  feedback.acos_angle(reference, axis="sine"),
                  feedback.log_no_small_angle_branch(reference),
                  feedback.log_no_small_angle_branch(reference, hypot=True),
                  feedback.rotvec_not_canonical(),
                  feedback.rotvec_half_angle(reference)),
    )


def integrate_gyro(q0, omegas, dt, method="exact", frame="body"):
    """The reference: the attitudes q_0, q_1, …, q_N of the trace, q_0 first."""
    return tuple(motion.integrate(q0, omegas, dt, method=method, frame=frame))


def integrate_check(name: str, cases: list[Case], points: float) -> FunctionCheck:
    return FunctionCheck(
        f"integrate_gyro — {name}", "integrate_gyro", integrate_gyro, cases, compare=Rotation(),
        points=points, returns="N + 1 quaternions (w, x, y, z), q0 first",
        mistakes=(feedback.missing_half_rate(integrate_gyro, 1),
                  feedback.omega_wrong_frame(integrate_gyro),
                  feedback.degrees_per_second(integrate_gyro, 1),
                  feedback.unnormalised_euler(integrate_gyro)),
    )


def rotvec_cases() -> list[Case]:
    general = (0.36, -0.48, 0.8)
    return [
        Case(((0.0, 0.0, 0.0),), "r = 0 exactly: no rotation"),
        Case(((1e-170, -2e-170, 5e-171),), "tiny r: every r_i² underflows, √(r·r) = 0 though r ≠ 0"),
        Case(((3e-13, -4e-13, 1.2e-12),), "θ = 1.3e-12 (sin(θ/2)/θ is still exact here)"),
        Case(((0.01, 0.0, -0.005),), "θ = 0.011, inside the small-angle branch"),
        Case(((0.0, 0.0, math.pi / 2),), "90° about z"),
        Case(((math.pi, 0.0, 0.0),), "θ = π about x"),
        Case((tuple(math.pi * c for c in general),), "θ = π about a general axis"),
        Case(((0.0, 2 * math.pi, 0.0),), "θ = 2π: the identity rotation (as −1)"),
        Case(((2.0, -1.0, 0.5),), "a general rotation vector"),
        Case(((6.0, 8.0, 0.0),), "θ = 10, more than a full turn"),
    ]


def negated(q):
    return tuple(-c for c in q)


def quaternion_cases() -> list[Case]:
    general = (0.36, -0.48, 0.8)
    other = (-0.6, 0.0, 0.8)

    def turn(axis, angle):
        return scalar.from_axis_angle(axis, angle)

    return [
        Case(((1.0, 0.0, 0.0, 0.0),), "the identity: r = 0"),
        Case(((1.0, 1e-170, -2e-170, 5e-171),), "v ≈ 1e-170: every v_i² underflows, √(v·v) = 0 though v ≠ 0"),
        Case((turn(general, 1e-9),), "θ = 1e-9: w rounds to 1"),
        Case((turn(other, 3e-8),), "θ = 3e-8"),
        Case((turn(general, 1e-6),), "θ = 1e-6"),
        Case((negated(turn(other, 1e-5)),), "θ = 1e-5, given with w < 0 (w ≈ −1)"),
        Case((turn((0.0, 0.0, 1.0), math.pi / 2),), "90° about z"),
        Case((turn(general, 2.0),), "θ = 2 about a general axis"),
        Case(((0.0, 0.6, 0.0, 0.8),), "w = 0: θ = π (r and −r both count)"),
        Case((negated(turn(other, 1.2)),), "w < 0: the canonical sign is −q, θ = 1.2"),
        Case((turn(general, math.pi + 0.2),), "a turn of π + 0.2: w < 0, canonically π − 0.2 the other way"),
    ]


def coning(q0, samples: int, dt: float, cone: float, spin: float, rate: float) -> Case:
    """A coning trace: the body rate's x-y part of size ``cone`` turning at ``spin`` rad/s,
    ``rate`` about z."""
    omegas = [(cone * math.cos(spin * k * dt), cone * math.sin(spin * k * dt), rate)
              for k in range(samples)]
    return Case((q0, omegas, dt), f"coning, {samples} samples of {dt:g} s")


def trace_cases() -> list[Case]:
    tilted = scalar.from_axis_angle((0.36, -0.48, 0.8), 1.1)
    identity = scalar.identity()
    at_rest = [(0.0, 0.0, 0.0)] * 5 + [(0.4, -0.2, 0.9)] * 5 + [(0.0, 0.0, 0.0)] * 5
    wobble = [(math.sin(0.01 * k), 0.5 * math.cos(0.013 * k), 0.3 + 0.2 * math.sin(0.007 * k))
              for k in range(2000)]
    return [
        Case((identity, [(0.0, 0.0, 1.0)] * 100, 0.01), "yaw at 1 rad/s for 1 s from the identity"),
        Case((tilted, [(0.0, 0.0, 1.0)] * 100, 0.01), "yaw rate 1 rad/s from a tilted start"),
        coning(tilted, 200, 0.005, 0.8, 6.0, 0.3),
        Case((tilted, at_rest, 0.02), "a gyro at rest, then turning, then at rest (zero rates)"),
        Case((tilted, [(math.pi, 0.0, 0.0)], 1.0), "one step of π about x"),
        Case((tilted, wobble, 0.004), "a long trace: 2000 samples"),
    ]


def checks() -> list:
    return [
        ExpressionCheck(
            "Q_DOT — dq/dt for a body angular velocity ω", "Q_DOT", _rate_body, points=2,
            returns="tuple (w, x, y, z) in w, x, y, z, omega_x, omega_y, omega_z",
            symbols=(*(s.name for s in quaternion_symbols()), "omega_x", "omega_y", "omega_z"),
            mistakes=(feedback.mistake("missing-half", _rate_without_half),
                      feedback.mistake("omega-wrong-frame", _rate_world_side)),
        ),
        from_rotvec_check("r = 0, tiny r, θ = π, 2π and 10", rotvec_cases(), 2),
        to_rotvec_check("identity, tiny v, θ = 1e-9 … 1e-5, θ = π, w < 0", quaternion_cases(), 2),
        integrate_check("constant rates, coning, a gyro at rest, a long trace", trace_cases(), 3),
    ]
