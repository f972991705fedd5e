"""What is measured: the operations, their inputs, and how a result is checked.

Every contender (quatlearn or a peer) turns the same float64 inputs into its own
representation *before* timing, and hands back a :class:`Case`: the call that is
timed and a converter from its result to the common layout, (w, x, y, z) last,
used to check the result against plain NumPy.

>>> OPERATIONS["product"].bytes_per_element   # read p and q, write p q
96
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

DOUBLE = 8


@dataclass(frozen=True)
class Operation:
    """A batched operation: the doubles one element reads from each input, the doubles it
    writes, and so the bytes it must move."""

    name: str
    inputs: tuple[int, ...]
    writes: int
    quaternion_result: bool

    @property
    def reads(self) -> int:
        return sum(self.inputs)

    @property
    def bytes_per_element(self) -> int:
        return (self.reads + self.writes) * DOUBLE


OPERATIONS = {
    op.name: op
    for op in (
        Operation("product", inputs=(4, 4), writes=4, quaternion_result=True),
        Operation("rotate", inputs=(4, 3), writes=3, quaternion_result=False),
        Operation("to_matrix", inputs=(4,), writes=9, quaternion_result=False),
        Operation("from_rpy", inputs=(1, 1, 1), writes=4, quaternion_result=True),
        Operation("conjugate", inputs=(4,), writes=4, quaternion_result=True),
        Operation("normalize", inputs=(4,), writes=4, quaternion_result=True),
    )
}


@dataclass(frozen=True)
class Inputs:
    """Seeded float64 inputs for N elements; quaternions are unit and (w, x, y, z)."""

    p: np.ndarray
    q: np.ndarray
    v: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    yaw: np.ndarray

    @property
    def n(self) -> int:
        return self.q.shape[0]

    @property
    def rpy(self) -> np.ndarray:
        return np.stack([self.roll, self.pitch, self.yaw], axis=-1)


def make_inputs(n: int, seed: int = 20240613) -> Inputs:
    """Random unit quaternions, vectors and angles (pitch within +-pi/2)."""
    rng = np.random.default_rng(seed)

    def unit_quaternions() -> np.ndarray:
        q = rng.standard_normal((n, 4))
        q /= np.linalg.norm(q, axis=-1, keepdims=True)
        return q

    return Inputs(
        p=unit_quaternions(),
        q=unit_quaternions(),
        v=rng.standard_normal((n, 3)),
        roll=rng.uniform(-np.pi, np.pi, n),
        pitch=rng.uniform(-np.pi / 2, np.pi / 2, n),
        yaw=rng.uniform(-np.pi, np.pi, n),
    )


def _as_array(result: Any) -> np.ndarray:
    return np.asarray(result, dtype=np.float64)


@dataclass(frozen=True)
class Case:
    """One prepared operation: ``call()`` is timed, ``common(result)`` is for checking."""

    call: Callable[[], Any]
    common: Callable[[Any], np.ndarray] = _as_array


def xyzw_to_wxyz(q: np.ndarray) -> np.ndarray:
    return np.asarray(q)[..., [3, 0, 1, 2]]


def wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    return np.asarray(q)[..., [1, 2, 3, 0]]


def max_error(op: Operation, got: np.ndarray, want: np.ndarray) -> float:
    """Largest absolute difference; quaternion results are compared up to sign."""
    got = np.asarray(got, dtype=np.float64).reshape(want.shape)
    if not op.quaternion_result:
        return float(np.max(np.abs(got - want), initial=0.0))
    same = np.max(np.abs(got - want), axis=-1)
    flipped = np.max(np.abs(got + want), axis=-1)
    return float(np.max(np.minimum(same, flipped), initial=0.0))


def size_label(n: int) -> str:
    """``1``, ``1e3`` ... for powers of ten, else the number: ``size_label(10**7) == "1e7"``."""
    exponent = math.log10(n) if n > 0 else 0.5
    return "1" if n == 1 else (f"1e{round(exponent)}" if exponent == round(exponent) else str(n))
