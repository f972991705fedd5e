"""Turning a failed computation into an error that names the input and what was expected."""

from __future__ import annotations

import math
from numbers import Real

#: what each argument name holds, for error messages
EXPECTED = {
    "q": (4, "a quaternion (w, x, y, z)"),
    "p": (4, "a quaternion (w, x, y, z)"),
    "q0": (4, "a quaternion (w, x, y, z)"),
    "q1": (4, "a quaternion (w, x, y, z)"),
    "v": (3, "a vector (x, y, z)"),
    "axis": (3, "an axis (x, y, z)"),
    "m": (9, "a 3×3 matrix (three rows of three numbers)"),
}


def _flatten(value):
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], (list, tuple)):
        return [c for row in value for c in row]
    return value


def _describe_problem(name: str, value) -> str | None:
    """What is wrong with one argument, or None if it looks right."""
    if name not in EXPECTED:
        if isinstance(value, Real) and not isinstance(value, bool):
            return None
        return f"{name} must be a real number; got {value!r}"
    size, description = EXPECTED[name]
    flat = _flatten(value)
    try:
        count = len(flat)
    except TypeError:
        return f"{name} must be {description}; got {value!r}"
    if name == "m" and not (
        len(value) == 3 and all(isinstance(r, (list, tuple)) and len(r) == 3 for r in value)
    ):
        return f"{name} must be {description}; got {value!r}"
    if count != size:
        return f"{name} must be {description} of {size} numbers; got {count}: {value!r}"
    if not all(isinstance(c, Real) and not isinstance(c, bool) for c in flat):
        return f"{name} must hold real numbers; got {value!r}"
    return None


def scalar_error(function: str, error: Exception, **arguments) -> Exception:
    """The ValueError to raise for a failed scalar call (named argument and expectation)."""
    for name, value in arguments.items():
        problem = _describe_problem(name, value)
        if problem:
            return ValueError(f"{function}(): {problem}")
    if isinstance(error, ZeroDivisionError):
        zero = next(
            (n for n, v in arguments.items() if n in EXPECTED and not any(_flatten(v))), None
        )
        if zero:
            return ValueError(f"{function}(): {zero} must be non-zero; got {arguments[zero]!r}")
        return ValueError(f"{function}(): division by zero for {arguments!r}")
    if isinstance(error, ValueError) and any(
        isinstance(c, float) and math.isnan(c)
        for v in arguments.values()
        for c in (_flatten(v) if isinstance(v, (list, tuple)) else [v])
    ):
        return ValueError(f"{function}(): NaN in the input {arguments!r}")
    return error


def require(function: str, nonzero: tuple[str, ...] = (), **arguments) -> None:
    """Raise the ValueError ``scalar_error`` would, before any work (for composite functions)."""
    for name, value in arguments.items():
        problem = _describe_problem(name, value)
        if problem:
            raise ValueError(f"{function}(): {problem}")
    for name in nonzero:
        if not any(_flatten(arguments[name])):
            raise ValueError(f"{function}(): {name} must be non-zero; got {arguments[name]!r}")
