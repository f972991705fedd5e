"""Quaternions as sympy expressions ``w + x i + y j + z k`` with non-commuting units.

The units ``i, j, k`` are non-commutative sympy symbols. :func:`reduce_units` rewrites
any product of units with a multiplication table — the one the ``identities``
derivation derives from ``i² = j² = k² = ijk = −1``. Everything else here is built
on that: :func:`hamilton` multiplies two 4×1 component columns by expanding the
expressions and reducing the units, so the product formula itself is derived, never
typed.

>>> hamilton(sp.Matrix([0, 1, 0, 0]), sp.Matrix([0, 0, 1, 0])).T     # i j = k
Matrix([[0, 0, 0, 1]])
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

I, J, K = sp.symbols("i j k", commutative=False)
UNITS = {"i": I, "j": J, "k": K}
#: The axioms of slide 3 (Hamilton's): each unit squares to −1, and ijk = −1.
AXIOMS: dict[tuple[str, ...], int] = {("i", "i"): -1, ("j", "j"): -1, ("k", "k"): -1}

#: A table maps an ordered pair of unit names to (sign, unit name or "1").
Table = dict[tuple[str, str], tuple[int, str]]


def as_expression(q: sp.Matrix) -> sp.Expr:
    """``(w, x, y, z)`` → ``w + x i + y j + z k``."""
    w, x, y, z = q
    return w + x * I + y * J + z * K


def _word(term: sp.Expr) -> tuple[sp.Expr, list[str]]:
    """Split a product into its commutative coefficient and its word of unit names."""
    coefficient, factors = term.args_cnc()
    word: list[str] = []
    for factor in factors:
        base, exponent = factor.as_base_exp()
        word.extend([str(base)] * int(exponent))
    return sp.Mul(*coefficient), word


def reduce_units(expr: sp.Expr, table: Table) -> sp.Expr:
    """Rewrite products of units with ``table`` until no known pair is left in any term.

    Associativity lets us choose the bracketing: a square (``u u = −1``) is reduced
    first, then the leftmost known pair. A pair missing from ``table`` is left alone,
    so a partial table gives a partial reduction.
    """
    total = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(expr)):
        coefficient, word = _word(term)
        while True:
            pairs = [(word[n], word[n + 1]) for n in range(len(word) - 1)]
            known = [n for n, pair in enumerate(pairs) if pair in table]
            if not known:
                break
            squares = [n for n in known if pairs[n][0] == pairs[n][1]]
            n = (squares or known)[0]
            sign, product = table[pairs[n]]
            coefficient *= sign
            word[n : n + 2] = [] if product == "1" else [product]
        total += coefficient * sp.Mul(*(UNITS[u] for u in word))
    return total


def components(expr: sp.Expr) -> sp.Matrix:
    """``w + x i + y j + z k`` → the column ``(w, x, y, z)``; fails if a word of units remains."""
    parts = {"1": sp.Integer(0), "i": sp.Integer(0), "j": sp.Integer(0), "k": sp.Integer(0)}
    for term in sp.Add.make_args(sp.expand(expr)):
        coefficient, word = _word(term)
        if len(word) > 1:
            raise ValueError(f"components(): unreduced product of units {''.join(word)} in {expr}")
        parts[word[0] if word else "1"] += coefficient
    return sp.Matrix([parts["1"], parts["i"], parts["j"], parts["k"]])


@lru_cache(maxsize=1)
def multiplication_table() -> Table:
    """The table derived by the ``identities`` derivation (the slide-4 table plus the squares)."""
    from . import get

    table: Table = {}
    for pair, value in get("identities").result.items():
        sign = -1 if value.startswith("-") else 1
        table[pair] = (sign, value.lstrip("-"))
    return table


def hamilton(p: sp.Matrix, q: sp.Matrix) -> sp.Matrix:
    """The product ``p q`` of two component columns, by expansion with the derived identities."""
    product = reduce_units(as_expression(p) * as_expression(q), multiplication_table())
    return components(product).applyfunc(sp.expand)


def conjugate(q: sp.Matrix) -> sp.Matrix:
    """``q* = w − x i − y j − z k`` (slide 7's definition)."""
    return sp.Matrix([q[0], -q[1], -q[2], -q[3]])


def norm_squared(q: sp.Matrix) -> sp.Expr:
    """``w² + x² + y² + z²``, the square of slide 7's magnitude."""
    return sum((c**2 for c in q), sp.Integer(0))


def pure(v: tuple[sp.Expr, sp.Expr, sp.Expr] | sp.Matrix) -> sp.Matrix:
    """A point as a quaternion with zero real part (slide 10): ``0 + x i + y j + z k``."""
    return sp.Matrix([0, *v])


def simplify_unit(expr: sp.Expr, q: sp.Matrix) -> sp.Expr:
    """Simplify a polynomial in ``q``'s components modulo ``w² + x² + y² + z² = 1``."""
    unit = norm_squared(q) - 1
    _, remainder = sp.reduced(sp.expand(expr), [unit], *q, order="lex")
    return sp.expand(remainder)
