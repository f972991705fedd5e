"""Prove a generated function's declared homogeneity: ``f(s·a) = s^k f(a)`` for ``s > 0``.

Each output is evaluated at ``λ·a`` (``λ`` a positive symbol) and rewritten by exact
identities that hold for ``λ > 0``: common factors pulled out of sums, ``√(λ²u) = λ√u``
(sympy does both), ``atan2(λ^d y, λ^d x) = atan2(y, x)``. Divided by ``λ^k``, the result
must no longer contain ``λ``: then it equals its own value at ``λ = 1``, which is ``f(a)``.
A declaration this cannot show is an error at generation time, never a silent wrong scale.
"""

from __future__ import annotations

import sympy as sp

_SCALE = sp.Symbol("lambda_scale", positive=True)


def _atan2_without_scale(y: sp.Expr, x: sp.Expr) -> sp.Expr:
    y_free, y_scale = y.as_independent(_SCALE, as_Add=False)
    x_free, x_scale = x.as_independent(_SCALE, as_Add=False)
    if y_scale == x_scale and y_scale != 1:
        return sp.atan2(y_free, x_free)
    return sp.atan2(y, x)


def is_homogeneous(expression: sp.Expr, symbols: tuple[sp.Symbol, ...], degree: int) -> bool:
    """Is ``expression(λ·symbols) = λ^degree · expression(symbols)`` an identity for λ > 0?"""
    scaled = sp.sympify(expression).xreplace({s: _SCALE * s for s in symbols})
    scaled = sp.factor_terms(scaled)
    scaled = scaled.replace(lambda n: isinstance(n, sp.atan2), lambda n: _atan2_without_scale(*n.args))
    return not sp.powsimp(scaled / _SCALE**degree).has(_SCALE)


def prove(expressions: list[sp.Expr], symbols: tuple[sp.Symbol, ...], argument: str, degree: int) -> None:
    """Raise ValueError unless every output has ``degree`` in ``argument`` (its ``symbols``)."""
    for position, expression in enumerate(expressions):
        if not is_homogeneous(expression, symbols, degree):
            raise ValueError(
                f"declared homogeneous of degree {degree} in {argument}, "
                f"but output {position} ({expression}) could not be shown to be"
            )
