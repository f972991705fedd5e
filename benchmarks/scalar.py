"""One quaternion at a time: ``quatlearn.scalar`` against the per-quaternion peers.

Each call is written as that library's users write it, on the objects they hold:
tuples for ``quatlearn.scalar``, 1-d arrays for transforms3d, ``Quaternion`` objects
for pyquaternion, single ``Rotation`` objects for scipy, scalar ``quaternion`` for
numpy-quaternion. Every result is checked against plain NumPy before it is timed.

>>> [r.library for r in measure(["numpy-quaternion"], ["product"], Budget(0.01))]  # doctest: +SKIP
['numpy-quaternion']
"""

from __future__ import annotations

import timeit
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from batched import TOLERANCE
from cases import OPERATIONS, Inputs, make_inputs, max_error, wxyz_to_xyzw, xyzw_to_wxyz
from peers import reference
from timing import Budget, median_time

#: ops the targets name, plus to_matrix for context
SCALAR_OPS = ("product", "rotate", "to_matrix", "from_rpy")


@dataclass(frozen=True)
class ScalarCase:
    stmt: str
    names: dict[str, Any]
    common: Callable[[Any], np.ndarray] = np.asarray


@dataclass(frozen=True)
class ScalarRow:
    library: str
    op: str
    status: str  # ok | wrong | n/a | error
    ns_per_call: float | None = None
    detail: str = ""


def _quatlearn(d: Inputs) -> dict[str, ScalarCase]:
    from quatlearn import scalar as qs

    p, q, v = tuple(d.p[0].tolist()), tuple(d.q[0].tolist()), tuple(d.v[0].tolist())
    r, pi, y = float(d.roll[0]), float(d.pitch[0]), float(d.yaw[0])
    return {
        "product": ScalarCase("f(p, q)", {"f": qs.multiply, "p": p, "q": q}),
        "rotate": ScalarCase("f(q, v)", {"f": qs.rotate, "q": q, "v": v}),
        "to_matrix": ScalarCase("f(q)", {"f": qs.to_matrix, "q": q}),
        "from_rpy": ScalarCase("f(r, p, y)", {"f": qs.from_rpy, "r": r, "p": pi, "y": y}),
    }


def _transforms3d(d: Inputs) -> dict[str, ScalarCase]:
    from transforms3d import euler
    from transforms3d import quaternions as t3q

    p, q, v = d.p[0].copy(), d.q[0].copy(), d.v[0].copy()
    r, pi, y = float(d.roll[0]), float(d.pitch[0]), float(d.yaw[0])
    return {
        "product": ScalarCase("f(p, q)", {"f": t3q.qmult, "p": p, "q": q}),
        "rotate": ScalarCase("f(v, q)", {"f": t3q.rotate_vector, "q": q, "v": v}),
        "to_matrix": ScalarCase("f(q)", {"f": t3q.quat2mat, "q": q}),
        "from_rpy": ScalarCase(
            "f(r, p, y, 'sxyz')", {"f": euler.euler2quat, "r": r, "p": pi, "y": y}
        ),
    }


def _pyquaternion(d: Inputs) -> dict[str, ScalarCase]:
    from pyquaternion import Quaternion

    p, q = Quaternion(d.p[0].tolist()), Quaternion(d.q[0].tolist())
    v = d.v[0].tolist()
    r, pi, y = float(d.roll[0]), float(d.pitch[0]), float(d.yaw[0])
    elements = lambda result: result.elements
    return {
        "product": ScalarCase("p * q", {"p": p, "q": q}, elements),
        "rotate": ScalarCase("q.rotate(v)", {"q": q, "v": v}),
        "to_matrix": ScalarCase("q.rotation_matrix", {"q": q}),
        "from_rpy": ScalarCase(
            "Q(axis=Z, angle=y) * Q(axis=Y, angle=p) * Q(axis=X, angle=r)",
            {
                "Q": Quaternion,
                "X": [1.0, 0.0, 0.0],
                "Y": [0.0, 1.0, 0.0],
                "Z": [0.0, 0.0, 1.0],
                "r": r,
                "p": pi,
                "y": y,
            },
            elements,
        ),
    }


def _scipy(d: Inputs) -> dict[str, ScalarCase]:
    from scipy.spatial.transform import Rotation

    p, q = Rotation.from_quat(wxyz_to_xyzw(d.p[0])), Rotation.from_quat(wxyz_to_xyzw(d.q[0]))
    wxyz = lambda result: xyzw_to_wxyz(result.as_quat())
    return {
        "product": ScalarCase("p * q", {"p": p, "q": q}, wxyz),
        "rotate": ScalarCase("q.apply(v)", {"q": q, "v": d.v[0].copy()}),
        "to_matrix": ScalarCase("q.as_matrix()", {"q": q}),
        "from_rpy": ScalarCase(
            "f('xyz', rpy)", {"f": Rotation.from_euler, "rpy": d.rpy[0].tolist()}, wxyz
        ),
    }


def _numpy_quaternion(d: Inputs) -> dict[str, ScalarCase]:
    import quaternion as nq

    p, q = nq.quaternion(*d.p[0]), nq.quaternion(*d.q[0])
    as_array = lambda result: nq.as_float_array(result)
    return {
        "product": ScalarCase("p * q", {"p": p, "q": q}, as_array),
        "rotate": ScalarCase(
            "(q * Q(0, *v) * q.conjugate()).vec", {"q": q, "Q": nq.quaternion, "v": d.v[0].tolist()}
        ),
        "to_matrix": ScalarCase("f(q)", {"f": nq.as_rotation_matrix, "q": q}),
        "from_rpy": ScalarCase(
            "exp(Z * (y / 2)) * exp(Y * (p / 2)) * exp(X * (r / 2))",
            {
                "exp": np.exp,
                "X": nq.x,
                "Y": nq.y,
                "Z": nq.z,
                "r": float(d.roll[0]),
                "p": float(d.pitch[0]),
                "y": float(d.yaw[0]),
            },
            as_array,
        ),
    }


LIBRARIES: dict[str, Callable[[Inputs], dict[str, ScalarCase]]] = {
    "quatlearn.scalar": _quatlearn,
    "transforms3d": _transforms3d,
    "pyquaternion": _pyquaternion,
    "scipy": _scipy,
    "numpy-quaternion": _numpy_quaternion,
}


def _measure_case(library: str, op: str, case: ScalarCase, want, budget: Budget) -> ScalarRow:
    try:
        result = eval(case.stmt, dict(case.names))  # the benchmark's own fixed statements
        error = max_error(OPERATIONS[op], case.common(result).reshape(want.shape), want)
        if not error <= TOLERANCE:
            return ScalarRow(library, op, "wrong", detail=f"max error {error:.3g}")
        timing = median_time(timeit.Timer(case.stmt, globals=dict(case.names)), budget)
    except Exception as problem:  # noqa: BLE001 - a failing library is a row, not a crash
        return ScalarRow(library, op, "error", detail=f"{type(problem).__name__}: {problem}")
    return ScalarRow(library, op, "ok", ns_per_call=timing.seconds * 1e9)


def measure(libraries: list[str], ops: list[str], budget: Budget) -> list[ScalarRow]:
    """One row per library x op: median ns per call."""
    d = make_inputs(1)
    rows = []
    for library in libraries:
        try:
            cases = LIBRARIES[library](d)
        except Exception as problem:  # noqa: BLE001 - a failing library is a row, not a crash
            detail = f"{type(problem).__name__}: {problem}"
            rows += [ScalarRow(library, op, "error", detail=detail) for op in ops]
            continue
        for op in ops:
            if op not in cases:
                rows.append(ScalarRow(library, op, "n/a"))
                continue
            want = reference(op, d)[0]
            rows.append(_measure_case(library, op, cases[op], want, budget))
    return rows
