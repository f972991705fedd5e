"""Hidden checks of set 07: random rotation vectors (of every size, tiny ones included), random
unit quaternions for the log map (half of them with w < 0, small angles where 2·acos(w) fails
among them) and random gyro traces from random attitudes, drawn per student from the course
secret. The fixed edge cases are public (``public.rotvec_cases``, ``public.quaternion_cases``,
``public.trace_cases``), so every seed meets them."""

from __future__ import annotations

import math

from quatlearn.grading.check import Case


def _direction(rng):
    v = rng.normal(size=3)
    return v / math.sqrt(float(v @ v))


def _rotvec(rng, size: float):
    return tuple(float(c) for c in _direction(rng) * size)


def _attitude(rng):
    q = rng.normal(size=4)
    return tuple(float(c) for c in q / math.sqrt(float(q @ q)))


def _with_w(q, sign: float):
    """``q`` or ``−q``, whichever has the sign ``sign`` on w."""
    return q if math.copysign(1.0, q[0]) == sign else tuple(-c for c in q)


def _turn(rng, angle: float, sign: float):
    """The unit quaternion of ``angle`` about a random axis, with w of sign ``sign``."""
    axis = _direction(rng)
    return _with_w((math.cos(angle / 2), *(float(c) * math.sin(angle / 2) for c in axis)), sign)


def quaternion_cases(rng) -> list[Case]:
    """Six random attitudes (w < 0 for three), three small angles 10^u, u in [−8, −5], one
    with u in [−12, −8.5] (w rounds to 1) and one vector part of 10^u, u in [−300, −200]
    (its squares underflow); the small ones with a random sign."""
    cases = [Case((_with_w(_attitude(rng), -1.0 if k < 3 else 1.0),), "random") for k in range(6)]
    signs = [1.0 if flip else -1.0 for flip in rng.integers(0, 2, 5)]
    cases += [Case((_turn(rng, 10.0 ** float(rng.uniform(-8, -5)), signs[k]),), "small angle") for k in range(3)]
    cases.append(Case((_turn(rng, 10.0 ** float(rng.uniform(-12, -8.5)), signs[3]),), "tiny angle: w rounds to ±1"))
    tiny = _rotvec(rng, 10.0 ** float(rng.uniform(-300, -200)))
    cases.append(Case((_with_w((1.0, *tiny), signs[4]),), "tiny v: √(v·v) underflows"))
    return cases


def checks(rng, public) -> list:
    vectors = [Case((_rotvec(rng, float(rng.uniform(0.0, 2 * math.pi))),), "random") for _ in range(6)]
    vectors += [Case((_rotvec(rng, 10.0 ** float(rng.uniform(-12, -3))),), "small") for _ in range(2)]
    vectors += [Case((_rotvec(rng, 10.0 ** float(rng.uniform(-300, -200))),), "tiny, √(r·r) underflows")]
    traces = [Case((_attitude(rng), rng.uniform(-3.0, 3.0, (50, 3)).tolist(), float(rng.uniform(0.002, 0.05))),
                   "random rates")
              for _ in range(3)]
    traces.append(public.coning(_attitude(rng), 100, float(rng.uniform(0.002, 0.02)),
                                float(rng.uniform(0.2, 1.5)), float(rng.uniform(2.0, 12.0)),
                                float(rng.uniform(-1.0, 1.0))))
    attitudes = quaternion_cases(rng)  # drawn last: the other checks' inputs stay as they were
    return [public.from_rotvec_check("random rotation vectors", vectors, 2),
            public.to_rotvec_check("random unit quaternions, small angles", attitudes, 2),
            public.integrate_check("random attitudes and rates", traces, 2)]
