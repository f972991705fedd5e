"""Orientation over time on single values: tuples in, tuples out (pure Python, ``math``).

The same functions as :mod:`quatlearn.motion` (see it for the conventions), one value per
call, through the generated pure-Python kernels of ``quatlearn/_generated/motion/``;
``integrate`` takes a sequence of T rates (or a callable of time) and returns T + 1
quaternions. Bad input is a ``ValueError`` naming the function and argument (the checks of
``quatlearn.scalar``, with this module's :data:`ARGUMENTS` for the names they lack).

>>> to_rotvec(from_rotvec((0.0, 0.0, 1e-300)))
(0.0, 0.0, 1e-300)
"""

from __future__ import annotations

import math
import warnings
from numbers import Real

from ._generated.motion import motion as _kernels
from ._log_norm import NEAR_UNIT, log_norm_near_unit
from ._validate import kind, require, require_choice

__all__ = ["exp", "log", "from_rotvec", "to_rotvec", "integrate", "angular_velocity",
           "rpy_rates_to_omega", "omega_to_rpy_rates", "METHODS", "FRAMES", "GIMBAL_LOCK_COS"]

METHODS = ("exact", "euler", "rk4")
FRAMES = ("body", "world")
#: |cos pitch| below which no roll/yaw rates are returned (NaN and a RuntimeWarning). The
#: float pitch nearest π/2 is off by up to 1.1e-16 rad, so the computed cos θ — and the rates,
#: which carry 1/cos θ — are off by a relative 1.1e-16/|cos θ|: √ε ≈ 1.5e-8 keeps that below
#: 1.5e-8 (half the digits), while cos(π/2) in floats is 6e-17, not 0.
GIMBAL_LOCK_COS = math.sqrt(2.0 ** -52)


#: Kinds of the arguments that the generated table of the quaternion API lacks (or means
#: otherwise: its omega is slerp's angle), in its layout: (components, trailing shape, noun in
#: the scalar API, layout in the batched one). Both motion layers check their arguments with it.
ARGUMENTS = {
    "q2": (4, (4,), "a quaternion (w, x, y, z)", "(..., 4), (w, x, y, z) order"),
    "r": (3, (3,), "a rotation vector (x, y, z)", "(..., 3), rotation vectors (x, y, z)"),
    "rpy": (3, (3,), "angles (roll, pitch, yaw)", "(..., 3), (roll, pitch, yaw)"),
    "rates": (3, (3,), "rates (roll, pitch, yaw)", "(..., 3), (roll, pitch, yaw) rates"),
    "omega": (3, (3,), "an angular velocity (x, y, z)", "(..., 3), angular velocities (x, y, z)"),
    "dt": (0, (), "a real number", "(...), numbers"),
}


def _require(function: str, nonzero=(), positive=(), **arguments) -> list[tuple[float, ...] | float]:
    """The arguments as floats (tuples of floats) once ``_validate.require`` accepts them."""
    require(function, nonzero, positive, ARGUMENTS, **arguments)
    return [float(v) if kind(n, ARGUMENTS)[0] == 0 else tuple(map(float, v)) for n, v in arguments.items()]


def _sequence(function: str, name: str, values, positive: bool = False) -> list:
    """``values[k]`` checked as ``name[k]`` each."""
    named = {f"{name}[{k}]": value for k, value in enumerate(values)}
    return _require(function, positive=tuple(named) if positive else (), **named)


def _steps(function: str, dt, count: int | None) -> list[float]:
    """Time steps > 0: ``dt`` a number (``count`` of it) or a sequence of numbers."""
    try:
        values = list(dt)
    except TypeError:  # a number (or what require then refuses)
        if count is None:
            raise ValueError(f"{function}(): with a number dt and a callable omega give steps=T") from None
        return _require(function, positive=("dt",), dt=dt) * count
    return _sequence(function, "dt", values, positive=True)


def _ldexp(c: float, exponent: int) -> float:
    """c · 2^exponent, ±inf where that overflows (as NumPy's ldexp): the atan2 kernel's
    atan2(s, −inf) = π is then the limit of a w far larger than v."""
    try:
        return math.ldexp(c, exponent)
    except OverflowError:
        return math.copysign(math.inf, c)


def _scaled(q, by: float):
    """q · 2^-e, e the binary exponent of ``by`` (exact where it neither overflows nor underflows)."""
    exponent = math.frexp(by)[1]
    return tuple(_ldexp(c, -exponent) for c in q), exponent


def exp(q) -> tuple[float, float, float, float]:
    """``exp(q) = e^w (cos‖v‖, sin‖v‖ v/‖v‖)`` of any quaternion q = (w, v)."""
    w, x, y, z = _require("exp", q=q)[0]
    try:
        return _kernels.quaternion_exp(w, (x, y, z))
    except OverflowError:
        raise ValueError(f"exp(): e^w overflows for w = {w!r}") from None


def _split_kernel(name: str, q, *extra):
    """``<name>`` through the kernels' valid regions (see quatlearn.motion._split_kernel)."""
    w, v = q[0], q[1:]
    vmax = max(abs(c) for c in v)
    if w > 0 and w >= vmax:  # else a tiny w could round to 0 in the scaling
        scaled, _ = _scaled(q, w)
        return getattr(_kernels, name)(scaled[0], scaled[1:], *extra)
    scaled, _ = _scaled(q, vmax)
    if vmax == 0:  # a negative real: π about x, the limit of (w, ε, 0, 0) as ε → 0+
        scaled = (-(2.0 ** 60), 1.0, 0.0, 0.0)
    return getattr(_kernels, name + "_wide")(scaled[0], scaled[1:], *extra)


def log(q) -> tuple[float, float, float, float]:
    """``log q = (ln‖q‖, atan2(s, w)/s · v)`` of a non-zero quaternion; log(−q) ≠ log(q)."""
    q, = _require("log", ("q",), q=q)
    try:
        squared = math.fsum(c * c for c in q)
    except OverflowError:
        squared = math.inf
    if NEAR_UNIT[0] <= squared <= NEAR_UNIT[1]:  # ½ log1p(‖q‖² − 1), ‖q‖² − 1 summed exactly
        real = log_norm_near_unit(*q, math.log1p)
    else:  # ln‖2^-e q‖ + e ln 2: the scaled norm neither overflows nor underflows
        scaled, exponent = _scaled(q, max(map(abs, q)))
        real = _kernels.log_norm(scaled) + exponent * math.log(2.0)
    return (real, *_split_kernel("log_vector", q))


def from_rotvec(r) -> tuple[float, float, float, float]:
    """The unit quaternion exp(r/2) of a rotation vector r: angle ‖r‖ about r/‖r‖."""
    return _kernels.exp_map(*_require("from_rotvec", r=r))


def _canonical(q):
    """The sign with w ≥ 0 (w = −0 becomes +0)."""
    canonical = tuple(-c for c in q) if q[0] < 0 else q
    return (abs(canonical[0]), *canonical[1:])


def to_rotvec(q) -> tuple[float, float, float]:
    """The canonical rotation vector (angle in [0, π]) of a non-zero quaternion, via atan2."""
    return _split_kernel("rotation_vector", _canonical(*_require("to_rotvec", ("q",), q=q)))


def integrate(q0, omega, dt, method: str = "exact", frame: str = "body", renormalize: bool = False,
              steps: int | None = None, t0: float = 0.0) -> list[tuple[float, float, float, float]]:
    """Attitudes q_0 … q_T from ``q0`` under rates ``omega`` (T triples, or ``omega(t)`` with
    ``steps``); ``dt`` a number or T numbers. Methods and frames as in
    :func:`quatlearn.motion.integrate` (RK4 from samples: mid-step rate the average of ω_k
    and ω_{k+1})."""
    function = "integrate"
    require_choice(function, "method", method, METHODS)
    require_choice(function, "frame", frame, FRAMES)
    q, = _require(function, ("q0",), q0=q0)
    if callable(omega):
        if steps is not None and not isinstance(dt, Real):
            raise ValueError(f"{function}(): give steps only with a number dt")
        hs = _steps(function, dt, None if steps is None else int(steps))
        times = [t0]
        for h in hs:
            times.append(times[-1] + h)

        def at(t):
            return _require(function, **{f"omega({t!r})": omega(t)})[0]

        start = [at(t) for t in times[:-1]]
        mid = [at(t + h / 2) for t, h in zip(times, hs)]
        end = [at(t) for t in times[1:]]
    else:
        start = _sequence(function, "omega", omega)
        hs = _steps(function, dt, len(start))
        if len(hs) != len(start):
            raise ValueError(f"{function}(): dt has {len(hs)} steps, omega {len(start)}")
        end = start[1:] + start[-1:]
        mid = [tuple((a + b) / 2 for a, b in zip(s, e)) for s, e in zip(start, end)]
    suffix = "_world" if frame == "world" else ""
    step = getattr(_kernels, ("exact_step" if method == "exact" else f"{method}_step") + suffix)
    result = [q]
    for k, h in enumerate(hs):
        if method == "rk4":
            q = step(q, start[k], mid[k], end[k], h)
        elif method == "exact":
            # (ω, Δt) → (2^e ω, 2^-e Δt) is exact and keeps Δt ≤ 1, where the Taylor threshold holds
            e = max(math.frexp(h)[1], 0)
            q = step(q, tuple(math.ldexp(c, e) for c in start[k]), math.ldexp(h, -e))
        else:
            q = step(q, start[k], h)
        if renormalize:
            q = _kernels.normalized(q)
        result.append(q)
    return result


def angular_velocity(q1, q2, dt, frame: str = "body") -> tuple[float, float, float]:
    """The constant rate turning q1 into q2 in dt: r(q1* q2)/dt (body), r(q2 q1*)/dt (world)."""
    function = "angular_velocity"
    require_choice(function, "frame", frame, FRAMES)
    a, b, h = _require(function, ("q1", "q2"), ("dt",), q1=q1, q2=q2, dt=dt)
    relative = (_kernels.relative_body if frame == "body" else _kernels.relative_world)(a, b)
    return _split_kernel("rate_from_increment", _canonical(relative), h)


def rpy_rates_to_omega(rpy, rates, frame: str = "body") -> tuple[float, float, float]:
    """ω = E (φ̇, θ̇, ψ̇) in the body or world frame at rpy = (roll, pitch, yaw)."""
    function = "rpy_rates_to_omega"
    require_choice(function, "frame", frame, FRAMES)
    angles, r = _require(function, rpy=rpy, rates=rates)
    return (_kernels.rpy_rates_to_body if frame == "body" else _kernels.rpy_rates_to_world)(angles, r)


def omega_to_rpy_rates(rpy, omega, frame: str = "body") -> tuple[float, float, float]:
    """(φ̇, θ̇, ψ̇) = E⁻¹ ω; at gimbal lock (|cos pitch| < GIMBAL_LOCK_COS) NaNs and a RuntimeWarning."""
    function = "omega_to_rpy_rates"
    require_choice(function, "frame", frame, FRAMES)
    angles, w = _require(function, rpy=rpy, omega=omega)
    if abs(_kernels.rpy_rates_determinant(angles)) < GIMBAL_LOCK_COS:
        warnings.warn(f"{function}(): gimbal lock (|cos pitch| < {GIMBAL_LOCK_COS:.2g}) at rpy "
                      f"{list(angles)}: the rates are NaN", RuntimeWarning, stacklevel=2)
        return (math.nan, math.nan, math.nan)
    return (_kernels.body_to_rpy_rates if frame == "body" else _kernels.world_to_rpy_rates)(angles, w)
