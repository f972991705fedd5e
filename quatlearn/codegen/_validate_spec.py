"""What makes a :class:`~quatlearn.codegen.api.Function` generatable; each problem raises a
``SpecError`` naming the function and what is wrong."""

from __future__ import annotations

import random

import sympy as sp

from .api import ALL_TARGETS, Input, identifier_problem

#: random domain points at which an expression must be real
REAL_CHECK_POINTS = 8


def validate(function) -> None:
    """Everything but the arguments (see :func:`check_arguments`, run before the domain is
    merged from them)."""
    _check_expression(function)
    unknown = [t for t in function.targets if t not in ALL_TARGETS]
    if unknown or not function.targets:
        raise function.error(f"targets must be some of {', '.join(ALL_TARGETS)}; got {function.targets!r}")
    names = [a.name for a in function.arguments]
    for name in function.jacobians:
        if name not in names:
            raise function.error(f"jacobians: {name!r} is not an argument (arguments: {', '.join(names)})")
    if len(set(function.jacobians)) != len(function.jacobians):
        raise function.error("jacobians: each argument may be named once")
    _check_degrees(function)
    _check_real(function)


def _check_degrees(function) -> None:
    """Each ``(argument, k)`` names an argument once with an integer ``k``, at most one ``k`` is
    non-zero (the output is scaled by one argument), and the homogeneity is proved."""
    from .homogeneity import prove

    names = [a.name for a in function.arguments]
    declared = []
    for entry in function.degrees:
        if not (isinstance(entry, tuple) and len(entry) == 2 and entry[0] in names
                and isinstance(entry[1], int) and not isinstance(entry[1], bool)):
            raise function.error(f"degrees: each entry must be (argument name, integer); got {entry!r} "
                                 f"(arguments: {', '.join(names)})")
        if entry[0] in declared:
            raise function.error(f"degrees: {entry[0]!r} is declared twice")
        declared.append(entry[0])
    if sum(1 for _, k in function.degrees if k) > 1:
        raise function.error("degrees: at most one argument may have a non-zero degree "
                             "(the output is scaled by one argument)")
    for name, degree in function.degrees:
        try:
            prove(function.expressions(), function.argument(name).symbols, name, degree)
        except ValueError as error:
            raise function.error(str(error)) from None


def check_arguments(function) -> None:
    """The function's name and its arguments: kinds, identifiers, symbols bound once."""
    problem = identifier_problem(function.name)
    if problem:
        raise function.error(f"the name {problem}")
    if not function.arguments:
        raise function.error("it needs at least one argument")
    seen_names, seen_symbols = set(), {}
    for argument in function.arguments:
        if not isinstance(argument, Input):
            raise function.error(f"arguments must be made with Quaternion, Vector, Matrix3 or Scalar; "
                                 f"got {argument!r}")
        problem = identifier_problem(argument.name)
        if problem:
            raise function.error(f"argument name {problem}")
        if argument.name in seen_names or argument.name == function.name:
            raise function.error(f"argument name {argument.name!r} is used twice")
        seen_names.add(argument.name)
        for symbol in argument.symbols:
            problem = identifier_problem(symbol.name)
            if problem:
                raise function.error(f"argument {argument.name!r}: symbol name {problem}")
            if symbol.name in seen_symbols:
                raise function.error(f"symbol {symbol.name!r} is bound by both {seen_symbols[symbol.name]!r} "
                                     f"and {argument.name!r}")
            seen_symbols[symbol.name] = argument.name
    for argument in function.arguments:
        for symbol in argument.symbols:
            if symbol.name in seen_names and not (argument.scalar and symbol.name == argument.name):
                raise function.error(f"symbol {symbol.name!r} of argument {argument.name!r} has the name of "
                                     "an argument")


def _check_expression(function) -> None:
    expression = function.expression
    if isinstance(expression, sp.MatrixBase) and 0 in expression.shape:
        raise function.error("the expression is an empty matrix")
    entries = function.expressions()
    free = set().union(*(e.free_symbols for e in entries))
    bound = set(function.symbols())
    unbound = sorted(s.name for s in free - bound)
    if unbound:
        raise function.error(f"symbol {', '.join(unbound)} in the expression is bound by no argument")
    by_name = {s.name for s in free}
    for argument in function.arguments:
        if not any(s.name in by_name for s in argument.symbols):
            raise function.error(f"argument {argument.name!r} binds no symbol of the expression "
                                 f"({', '.join(s.name for s in argument.symbols)} do not occur)")
    for entry in entries:
        unsupported = entry.atoms(sp.core.function.AppliedUndef, sp.Derivative, sp.Integral, sp.Piecewise)
        if unsupported:
            raise function.error(f"the expression contains {sorted(map(str, unsupported))[0]} "
                                 "(undefined functions, unevaluated derivatives, integrals and Piecewise "
                                 "cannot be generated)")


def _check_real(function) -> None:
    """Complex-valued: ``I`` in the expression, or a complex value at a point of the domain."""
    entries = function.expressions()
    if any(e.has(sp.I) for e in entries):
        raise function.error("the expression is complex-valued (it contains I); every target computes reals")
    symbols = function.symbols()
    rng = random.Random(0)
    for _ in range(REAL_CHECK_POINTS):
        values = function.domain.sample([s.name for s in symbols], rng)
        point = {s: values[s.name] for s in symbols}
        for entry in entries:
            value = _value(entry, point)
            if abs(value.imag) > 1e-12 * (1 + abs(value.real)):
                where = ", ".join(f"{k} = {v:.3g}" for k, v in sorted(values.items()))
                raise function.error(f"the expression is complex-valued at {where} (inside its domain "
                                     f"{function.domain.describe()}); declare a domain where it is real")


def _value(entry, point) -> complex:
    """``entry`` at ``point`` (30 digits, evaluated once); 0 where it is not a finite number."""
    try:
        value = entry.evalf(30, subs=point)
    except (ZeroDivisionError, ValueError, TypeError, ArithmeticError):
        return 0j
    if not value.is_number or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        return 0j
    return complex(value)
