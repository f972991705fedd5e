"""Evaluate one generated function of any Python-syntax target at a batch of points.

Used by ``codegen.check`` (a sympy upgrade may change text but must not change numbers)
and by the conformance tests (every target against the symbolic result).

Points are given per argument as arrays: ``(n, k)`` for a k-component argument,
``(n,)`` for a scalar; the answer is always ``(n, size)`` (``(n,)`` for scalar output).
"""

from __future__ import annotations

import numpy as np

from ._kernel import Kernel


def random_points(kernel: Kernel, n: int, rng: np.random.Generator) -> list[np.ndarray]:
    """Arguments in [-1, 1] (scalars in [-π, π]); quaternions and vectors kept away from 0."""
    points = []
    for argument in kernel.spec.arguments:
        if argument.scalar:
            points.append(rng.uniform(-np.pi, np.pi, n))
        else:
            values = rng.uniform(-1.0, 1.0, (n, argument.size))
            values[:, 0] += np.where(values[:, 0] >= 0, 0.25, -0.25)
            points.append(values)
    return points


def _output(kernel: Kernel, n: int) -> np.ndarray:
    size = kernel.spec.output_size
    return np.empty((n, size) if size else (n,))


def call(target: str, namespace, kernel: Kernel, points: list[np.ndarray]) -> np.ndarray:
    """Run ``kernel`` as generated for ``target`` (``namespace``: module or dict of its names)."""
    lookup = namespace if isinstance(namespace, dict) else vars(namespace)
    n = len(points[0])
    if target == "numpy":  # as quatlearn._batched calls it: both sides of a branch are
        with np.errstate(over="ignore", under="ignore"):  # evaluated, the range test's too
            return np.asarray(lookup[kernel.name](*points, _output(kernel, n)))
    if target == "numba":  # flat C-contiguous rows
        out = _output(kernel, n)
        flat = [np.ascontiguousarray(p).reshape(-1) for p in points]
        with np.errstate(over="ignore", under="ignore"):  # uncompiled: NumPy scalars warn
            lookup[kernel.name](*flat, out.reshape(-1))
        return out
    if target != "python":
        raise ValueError(f"call(): target must be python, numpy or numba; got {target!r}")
    function = lookup[kernel.name]
    rows = []
    for row in range(n):
        arguments = []
        for argument, values in zip(kernel.spec.arguments, points):
            if argument.scalar:
                arguments.append(float(values[row]))
            elif argument.size == 9:
                arguments.append(tuple(tuple(map(float, values[row, 3 * r : 3 * r + 3])) for r in range(3)))
            else:
                arguments.append(tuple(map(float, values[row])))
        rows.append(np.asarray(function(*arguments), dtype=float).ravel())
    result = np.array(rows)
    return result if kernel.spec.output_size else result[:, 0]
