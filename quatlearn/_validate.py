"""Turning a failed scalar computation into an error that names the input and what was expected.

Argument shapes and descriptions come from the generated table
(``quatlearn/_generated/signatures.py``), or from a caller's table of the same layout for
names it does not have (``quatlearn._motion_scalar.ARGUMENTS``); a name neither knows is a
number. A subscripted name (``omega[2]``, ``omega(0.5)``: one sample of a sequence) has the
kind of its base name. Inf and NaN are refused like a wrong shape: the message names the
first bad component.
"""

from __future__ import annotations

import math
from numbers import Real

from ._generated.signatures import ARGUMENTS


def _flatten(value):
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], (list, tuple)):
        return [c for row in value for c in row]
    return value


def _is_number(value) -> bool:
    return isinstance(value, Real) and not isinstance(value, bool)


def _finite(value) -> bool:
    try:
        return math.isfinite(value)
    except OverflowError:  # an int beyond the float range
        return False


def kind(name: str, table) -> tuple | None:
    """``name``'s row (components, trailing shape, noun, layout) in ``table``, else ARGUMENTS."""
    base = name.split("[", 1)[0].split("(", 1)[0]
    return (table or {}).get(base) or ARGUMENTS.get(base)


def _describe_problem(name: str, value, table=None) -> str | None:
    """What is wrong with one argument, or None if it looks right."""
    row = kind(name, table)
    size = row[0] if row else 0
    if not size:
        if not _is_number(value):
            return f"{name} must be a real number; got {value!r}"
        if not _finite(value):
            return f"{name} must be finite (no inf or NaN); got {value!r}"
        return None
    description = row[2]
    flat = _flatten(value)
    try:
        count = len(flat)
    except TypeError:
        return f"{name} must be {description}; got {value!r}"
    if size == 9 and not (
        len(value) == 3 and all(isinstance(r, (list, tuple)) and len(r) == 3 for r in value)
    ):
        return f"{name} must be {description}; got {value!r}"
    if count != size:
        return f"{name} must be {description} of {size} numbers; got {count}: {value!r}"
    if not all(_is_number(c) for c in flat):
        return f"{name} must hold real numbers; got {value!r}"
    bad = next((k for k, c in enumerate(flat) if not _finite(c)), None)
    if bad is not None:
        index = f"[{bad // 3}][{bad % 3}]" if size == 9 else f"[{bad}]"
        return f"{name} must be finite (no inf or NaN); {name}{index} is {flat[bad]!r}"
    return None


def scalar_error(function: str, error: Exception, **arguments) -> Exception:
    """The ValueError to raise for a failed scalar call (named argument and expectation)."""
    for name, value in arguments.items():
        problem = _describe_problem(name, value)
        if problem:
            return ValueError(f"{function}(): {problem}")
    if isinstance(error, ZeroDivisionError):
        zero = next(
            (n for n, v in arguments.items() if n in ARGUMENTS and ARGUMENTS[n][0]
             and not any(_flatten(v))),
            None,
        )
        if zero:
            return ValueError(f"{function}(): {zero} must be non-zero; got {arguments[zero]!r}")
        return ValueError(f"{function}(): division by zero for {arguments!r}")
    return error


def require(function: str, nonzero: tuple[str, ...] = (), positive: tuple[str, ...] = (), table=None,
            **arguments) -> None:
    """Raise the ValueError ``scalar_error`` would, before any work (for composite functions).

    ``nonzero``: arguments that must not be all zeros; ``positive``: numbers that must be > 0;
    ``table``: argument kinds for names the generated table lacks (same layout as ARGUMENTS).
    """
    for name, value in arguments.items():
        problem = _describe_problem(name, value, table)
        if problem:
            raise ValueError(f"{function}(): {problem}")
    for name in nonzero:
        if not any(_flatten(arguments[name])):
            raise ValueError(f"{function}(): {name} must be non-zero; got {arguments[name]!r}")
    for name in positive:
        if not arguments[name] > 0:
            raise ValueError(f"{function}(): {name} must be > 0; got {arguments[name]!r}")


def require_choice(function: str, name: str, value, allowed) -> str:
    """``value`` if it is one of ``allowed``, else a ValueError listing them."""
    if value not in allowed:
        raise ValueError(f"{function}(): {name} must be one of {', '.join(map(repr, allowed))}; got {value!r}")
    return value
