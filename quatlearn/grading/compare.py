"""How an answer is compared with the reference: every function check names one of these.

* ``Rotation`` — quaternions as rotations: ``q`` and ``−q`` are the same rotation, and they
  are compared by the angle between the two rotations, ``4·atan2(‖q1 − q2‖, ‖q1 + q2‖)``
  after aligning signs (stable for tiny angles, unlike ``acos`` of a dot product). The
  answer must have unit length unless ``unit=False``, so an unnormalised answer is caught.
  Component order does not matter to the angle, so it serves ``(w, x, y, z)`` and tf's
  ``(x, y, z, w)`` alike.
* ``Angles`` — roll, pitch, yaw (or one angle) modulo 2π, pitch in its principal range
  [−π/2, π/2]; within ``lock`` of gimbal lock, where roll and yaw are not defined one by
  one, the rotation the angles make is compared instead.
* ``Exact`` — every component, ``|a − b| ≤ tol·(1 + |b|)``: where the components themselves
  (their sign, their order) are the question.
* ``RotationVector`` — rotation vectors ``r = θ n`` relative to their length,
  ``‖r − r_ref‖ ≤ tol·‖r_ref‖``, so that a rotation of 1e-9 rad must be as accurate, digit
  for digit, as one of 1 rad; the canonical vector (θ ∈ [0, π]) is asked for, and at θ = π,
  where ``r`` and ``−r`` are both canonical, either counts.

Tolerances follow the conditioning of the input: near gimbal lock an exact formula (asin of
a rounded sine) cannot be more accurate than ``ε/cos θ``, so the tolerance grows by that
much, and a check never asks for more accuracy than the reference itself has.

    >>> Rotation().same([0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 0.0, 1.0], ())   # −q is q
    True
    >>> Angles().same([0.2, 0.5, 1.0 + 6.283185307179586], [0.2, 0.5, 1.0], ())
    True
    >>> Exact().same([0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 0.0, 1.0], ())
    False
    >>> RotationVector().same([0.0, 0.0, 1.0000001e-9], [0.0, 0.0, 1e-9], ())   # off by 1e-7 of θ
    False
    >>> RotationVector().same([0.0, 0.0, -math.pi], [0.0, 0.0, math.pi], ())     # θ = π: −r is r
    True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["EPS", "Angles", "Comparison", "Exact", "Rotation", "RotationVector", "rotation_angle"]

EPS = 2.0 ** -52
#: rounding errors of an exactly computed answer, in units of EPS, that a tolerance allows
_SLACK = 64


def rotation_angle(p, q) -> float:
    """The angle (radians) of the rotation between unit quaternions ``p`` and ``q``:
    ``4·atan2(‖p − q‖, ‖p + q‖)`` with ``q``'s sign aligned to ``p``'s."""
    if sum(a * b for a, b in zip(p, q)) < 0:
        q = [-c for c in q]
    return 4 * math.atan2(math.hypot(*(a - b for a, b in zip(p, q))),
                          math.hypot(*(a + b for a, b in zip(p, q))))


def _chunks(values, size: int):
    return [values[i:i + size] for i in range(0, len(values), size)]


@dataclass(frozen=True)
class Exact:
    """Component by component: ``|a − b| ≤ tol·(1 + |b|)``."""

    tol: float = 1e-9
    name = "exact"

    def describe(self) -> str:
        return f"compared component by component (within {self.tol:g}·(1 + |value|))"

    def problem(self, got, args) -> str:
        return ""

    def same(self, got, expected, args) -> bool:
        return len(got) == len(expected) and all(
            abs(a - b) <= self.tol * (1 + abs(b)) for a, b in zip(got, expected))

    def matches(self, got, modelled, args) -> bool:
        """Whether ``got`` is what a mistake's model produced (the same test as ``same``)."""
        return self.same(got, modelled, args)

    def gap(self, got, expected, args) -> str:
        worst = max(range(len(expected)), key=lambda i: abs(got[i] - expected[i]))
        return f"largest difference {abs(got[worst] - expected[worst]):.3g} (tolerance {self.tol:g})"


@dataclass(frozen=True)
class Rotation:
    """Quaternions compared as rotations (``q ≡ −q``), by the angle between them (radians);
    unit length required within ``unit_tol`` unless ``unit=False`` (then both are
    normalised first)."""

    tol: float = 1e-9
    unit: bool = True
    unit_tol: float = 1e-9
    name = "rotation"

    def describe(self) -> str:
        length = "must have length 1" if self.unit else "any non-zero length"
        return (f"compared as rotations: q and −q are the same rotation; {length}; within "
                f"{self.tol:g} rad of the expected rotation")

    def problem(self, got, args) -> str:
        if not self.unit:
            return ""
        for index, q in enumerate(_chunks(got, 4)):
            length = math.hypot(*q)
            if not abs(length - 1) <= self.unit_tol:
                which = f"quaternion {index} has" if len(got) > 4 else "has"
                return (f"{which} length {length!r}; a rotation quaternion must have length 1 "
                        "(normalise it, or the axis it is built from)")
        return ""

    def _unit(self, q):
        length = math.hypot(*q)
        return [c / length for c in q] if length > 0 and math.isfinite(length) else q

    def angles(self, got, expected) -> list[float]:
        return [rotation_angle(self._unit(g), self._unit(e))
                for g, e in zip(_chunks(got, 4), _chunks(expected, 4))]

    def same(self, got, expected, args) -> bool:
        if len(got) != len(expected) or len(got) % 4 or self.problem(got, args):
            return False
        return all(angle <= self.tol for angle in self.angles(got, expected))

    def matches(self, got, modelled, args) -> bool:
        """The same quaternions up to sign, length included (a model reproduces the answer)."""
        return len(got) == len(modelled) and all(
            Exact(self.tol).same(g, m, args) or Exact(self.tol).same(g, [-c for c in m], args)
            for g, m in zip(_chunks(got, 4), _chunks(modelled, 4)))

    def gap(self, got, expected, args) -> str:
        worst = max(self.angles(got, expected))
        return (f"your rotation is {worst:.3g} rad ({math.degrees(worst):.3g}°) from the expected "
                f"one (tolerance {self.tol:g} rad)")


@dataclass(frozen=True)
class RotationVector:
    """Rotation vectors ``θ n`` compared relative to the expected one's length:
    ``‖r − r_ref‖ ≤ tol·‖r_ref‖`` (a zero vector must come out exactly zero). Where
    ``‖r_ref‖`` is π within ``tol``, ``−r`` counts too (q = (0, v): both are canonical).
    A length above π is reported: the canonical vector has θ ∈ [0, π]."""

    tol: float = 1e-9
    name = "rotation vector"

    def describe(self) -> str:
        return (f"compared as rotation vectors relative to their length: within {self.tol:g}·‖r‖ "
                "of the expected r (at θ = π, r or −r)")

    def problem(self, got, args) -> str:
        length = math.hypot(*got)
        if length > math.pi * (1 + self.tol):
            return (f"has length θ = {length!r} > π: the canonical rotation vector has θ in [0, π] "
                    "(the sign of q with w ≥ 0)")
        return ""

    def _off(self, got, expected) -> float:
        return math.hypot(*(a - b for a, b in zip(got, expected)))

    def _error(self, got, expected) -> float:
        """The distance to ``expected``, or to ``−expected`` where θ = π allows both."""
        off = self._off(got, expected)
        if abs(math.hypot(*expected) - math.pi) <= self.tol * math.pi:
            off = min(off, self._off(got, [-c for c in expected]))
        return off

    def same(self, got, expected, args) -> bool:
        if len(got) != len(expected) or self.problem(got, args):
            return False
        return self._error(got, expected) <= self.tol * math.hypot(*expected)

    def matches(self, got, modelled, args) -> bool:
        """The same vector as the model's, relative to its length (sign included)."""
        return len(got) == len(modelled) and self._off(got, modelled) <= self.tol * math.hypot(*modelled)

    def gap(self, got, expected, args) -> str:
        off, length = self._error(got, expected), math.hypot(*expected)
        if length == 0:
            return f"off by {off:.3g}; the expected vector is zero (tolerance: exactly zero)"
        return (f"off by {off:.3g}, {off / length:.3g} of the expected length θ = {length:.3g} "
                f"(tolerance {self.tol:g} of the length)")


@dataclass(frozen=True)
class Angles:
    """Angles modulo 2π: a roll-pitch-yaw triple (pitch in [−π/2, π/2]) or one angle per
    value. Where ``|cos(pitch)| < lock``, the triples are compared as the rotations
    ``from_rpy`` makes of them. The tolerance grows as ``ε/|cos(pitch)|``, the accuracy an
    exact formula has near gimbal lock."""

    tol: float = 1e-9
    rpy: bool = True
    lock: float = 1e-4
    name = "angles"

    def describe(self) -> str:
        if not self.rpy:
            return f"compared as angles modulo 2π (within {self.tol:g} rad)"
        return (f"compared as angles modulo 2π, pitch in [−π/2, π/2], within {self.tol:g} rad; "
                f"within {self.lock:g} of gimbal lock (|cos pitch| < {self.lock:g}) any angles "
                "that make the same rotation count")

    def _tol(self, pitch: float) -> float:
        return self.tol + _SLACK * EPS / max(abs(math.cos(pitch)), math.sqrt(EPS))

    def problem(self, got, args) -> str:
        if self.rpy:
            for roll, pitch, yaw in _chunks(got, 3):
                if not abs(pitch) <= math.pi / 2 + self._tol(pitch):
                    return (f"pitch {pitch!r} is outside [−π/2, π/2]; give the angles with pitch "
                            "in its principal range (asin's range)")
        return ""

    def _triples(self, got, expected):
        return zip(_chunks(got, 3), _chunks(expected, 3)) if self.rpy else ()

    def same(self, got, expected, args) -> bool:
        if len(got) != len(expected) or self.problem(got, args):
            return False
        if not self.rpy:
            return all(abs(_wrap(g - e)) <= self.tol for g, e in zip(got, expected))
        return all(self._same_triple(g, e) for g, e in self._triples(got, expected))

    def matches(self, got, modelled, args) -> bool:
        """Angle by angle modulo 2π (a model in degrees still matches an answer in degrees)."""
        return len(got) == len(modelled) and all(
            abs(_wrap(g - m)) <= self.tol * (1 + abs(m)) for g, m in zip(got, modelled))

    def _same_triple(self, got, expected) -> bool:
        tol = self._tol(expected[1])
        if abs(math.cos(expected[1])) < self.lock:
            from quatlearn import scalar

            return rotation_angle(scalar.from_rpy(*got), scalar.from_rpy(*expected)) <= tol
        return all(abs(_wrap(g - e)) <= tol for g, e in zip(got, expected))

    def gap(self, got, expected, args) -> str:
        if not self.rpy:
            worst = max(abs(_wrap(g - e)) for g, e in zip(got, expected))
            return f"off by {worst:.3g} rad modulo 2π (tolerance {self.tol:g} rad)"
        for g, e in self._triples(got, expected):
            if not self._same_triple(g, e):
                if abs(math.cos(e[1])) < self.lock:
                    from quatlearn import scalar

                    angle = rotation_angle(scalar.from_rpy(*g), scalar.from_rpy(*e))
                    return (f"near gimbal lock, so compared as rotations: yours is {angle:.3g} rad "
                            f"from the expected one (tolerance {self._tol(e[1]):.3g} rad)")
                worst = max(abs(_wrap(a - b)) for a, b in zip(g, e))
                return f"off by {worst:.3g} rad modulo 2π (tolerance {self._tol(e[1]):.3g} rad)"
        return ""


def _wrap(angle: float) -> float:
    """``angle`` modulo 2π, in [−π, π)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


Comparison = Exact | Rotation | RotationVector | Angles
