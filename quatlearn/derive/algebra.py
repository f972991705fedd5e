"""Slides 3–7: the identities, the product, the product as a matrix, conjugate and inverse."""

from __future__ import annotations

import sympy as sp

from . import slides
from ._core import Derivation, Erratum
from .quaternion import (
    AXIOMS,
    UNITS,
    Table,
    as_expression,
    components,
    conjugate,
    hamilton,
    multiplication_table,
    norm_squared,
    reduce_units,
)
from .symbols import quaternion_symbols, quaternion_vector

_NAMES = ("i", "j", "k")

# How each product of two different units follows from the axioms (Hamilton's own route):
# start from a known equation, multiply both sides by a unit, reduce with what is known.
# (target pair, starting equation as (lhs word, rhs value), side to multiply, unit)
_ROUTES = (
    (("i", "j"), ("ijk", "-1"), "right", "k"),
    (("j", "k"), ("ijk", "-1"), "left", "i"),
    (("j", "i"), ("jk", "i"), "left", "j"),
    (("i", "k"), ("ij", "k"), "left", "i"),
    (("k", "j"), ("ij", "k"), "right", "j"),
    (("k", "i"), ("jk", "i"), "left", "k"),
)


def _units(word: str) -> sp.Expr:
    sign = -1 if word.startswith("-") else 1
    letters = word.lstrip("-")
    if letters == "1":
        return sp.Integer(sign)
    return sign * sp.Mul(*(UNITS[u] for u in letters))


def _as_table_entry(value: sp.Expr) -> tuple[int, str]:
    coefficient, word = value.args_cnc()
    sign = int(sp.Mul(*coefficient))
    return sign, "".join(str(u) for u in word) or "1"


def derive_identities() -> Derivation:
    """The table ``ij = k, ji = −k, …`` from ``i² = j² = k² = ijk = −1`` (slides 3–4)."""
    d = Derivation("identities", "Multiplication identities of i, j, k", slides=(3, 4))
    for unit in _NAMES:
        d.given(f"{unit} squares to −1", sp.Eq(UNITS[unit] ** 2, -1))
    d.given("Hamilton's rule", sp.Eq(_units("ijk"), -1))
    known: Table = {pair: (value, "1") for pair, value in AXIOMS.items()}
    for (a, b), (start, value), side, unit in _ROUTES:
        lhs, rhs = _units(start), _units(value)
        d.step(f"{a}{b}: start from", sp.Eq(lhs, rhs, evaluate=False))
        u = UNITS[unit]
        lhs, rhs = (u * lhs, u * rhs) if side == "left" else (lhs * u, rhs * u)
        d.step(
            f"{a}{b}: multiply both sides on the {side} by {unit}",
            sp.Eq(lhs, rhs, evaluate=False),
            why="associativity lets us regroup",
        )
        lhs, rhs = reduce_units(lhs, known), reduce_units(rhs, known)
        d.step(f"{a}{b}: reduce with what is known", sp.Eq(lhs, rhs, evaluate=False))
        # One side is ±(the target word), the other a signed unit: solve for the word.
        target = UNITS[a] * UNITS[b]
        if sp.expand(rhs).has(target) and not sp.expand(lhs).has(target):
            lhs, rhs = rhs, lhs
        sign, word = _as_table_entry(lhs)
        if word != a + b:
            raise AssertionError(f"route for {a}{b} reached {lhs} = {rhs}")
        product = sp.expand(rhs * sign)
        known[(a, b)] = _as_table_entry(product)
        d.step(f"so {a}{b} = {product}", sp.Eq(target, product, evaluate=False))
        d.claim(
            f"check: {start} = {value} still holds with it",
            reduce_units(_units(start), known),
            reduce_units(_units(value), known),
        )
    for a in _NAMES:
        for b in _NAMES:
            for c in _NAMES:
                left_first = reduce_units(reduce_units(UNITS[a] * UNITS[b], known) * UNITS[c], known)
                right_first = reduce_units(UNITS[a] * reduce_units(UNITS[b] * UNITS[c], known), known)
                if sp.expand(left_first - right_first) != 0:
                    raise AssertionError(f"table not associative at {a}{b}{c}")
    d.step(
        "check: (ab)c = a(bc) for all 27 triples, so the table is associative",
        sp.Eq(_units("ijk"), reduce_units(_units("ijk"), known), evaluate=False),
    )
    table = {
        (a, b): ("-" if known[(a, b)][0] < 0 else "") + known[(a, b)][1]
        for a in _NAMES
        for b in _NAMES
    }
    d.step("the full table (rows: left factor, columns: right factor)", _table_matrix(table))
    d.refute(
        "slide 3 says i, j, k 'are all equal to √−1': if i = j then ij = i² = −1, but ij = k",
        reduce_units(UNITS["i"] * UNITS["j"], known),
        reduce_units(UNITS["i"] * UNITS["i"], known),
    )
    d.erratum(
        Erratum(
            slide=3,
            printed="î, ĵ and k̂ are all equal to √−1",
            correct="î² = ĵ² = k̂² = −1, with î, ĵ, k̂ three different units",
            explanation="Each unit squares to −1, but they are not equal: their products "
            "differ (ij = k while ii = −1), which is what makes the product non-commutative.",
            counterexample="i = j would give ij = i² = −1, but ij = k.",
        )
    )
    return d.conclude(
        "table",
        {"table": table},
        slide_formula={**slides.SLIDE_3_SQUARES, **slides.SLIDE_4_IDENTITIES},
        comparer=_compare_tables,
    )


def _table_matrix(table: dict[tuple[str, str], str]) -> sp.Matrix:
    return sp.Matrix(3, 3, lambda r, c: _units(table[(_NAMES[r], _NAMES[c])]))


def _compare_tables(derived: dict, printed: dict) -> list[str]:
    return [
        f"{a}{b}: derived {derived.get((a, b))}, slide prints {value}"
        for (a, b), value in printed.items()
        if derived.get((a, b)) != value
    ]


def derive_product() -> Derivation:
    """The slide-5 example, then the general product ``q1 q2`` (slide 5)."""
    d = Derivation("product", "Multiplying two quaternions", slides=(5,))
    w1, x1, y1, z1 = quaternion_symbols("1")
    w2, x2, y2, z2 = quaternion_symbols("2")
    i, j = UNITS["i"], UNITS["j"]
    example = d.given("the slide's example q1 q2", (w1 + x1 * i) * (w2 + y2 * j))
    expanded = d.step("distribute, keeping the order of i and j", sp.expand(example))
    reduced = d.step(
        "replace i j by k (the identities)", reduce_units(expanded, multiplication_table())
    )
    d.claim(
        "the slide's w3, x3, y3, z3", components(reduced), slides.slide_5_example(),
        why="read off the coefficients of 1, i, j, k",
    )
    q1, q2 = quaternion_vector("1"), quaternion_vector("2")
    general = d.given("two general quaternions", sp.Mul(as_expression(q1), as_expression(q2)))
    expanded = d.step("distribute: sixteen terms", sp.expand(general))
    reduced = d.step(
        "reduce every product of units with the identities",
        reduce_units(expanded, multiplication_table()),
    )
    product = d.step("collect by 1, i, j, k", components(reduced))
    d.claim(
        "the scalar part is w1 w2 minus the dot product of the vector parts",
        product[0],
        w1 * w2 - (x1 * x2 + y1 * y2 + z1 * z2),
    )
    v1, v2 = sp.Matrix([x1, y1, z1]), sp.Matrix([x2, y2, z2])
    d.claim(
        "the vector part is w1 v2 + w2 v1 + v1 × v2",
        product[1:, 0],
        w1 * v2 + w2 * v1 + v1.cross(v2),
    )
    d.refute(
        "the product does not commute: q1 q2 ≠ q2 q1 in general",
        product,
        hamilton(q2, q1),
    )
    return d.conclude("product", {"product": product})


def derive_product_matrix() -> Derivation:
    """``q1 q2 = L(q1) q2 = R(q2) q1`` as 4×4 matrices (slide 6, R beyond the slide)."""
    d = Derivation("product-matrix", "The product as a matrix equation", slides=(6,))
    q1, q2 = quaternion_vector("1"), quaternion_vector("2")
    product = d.given("the product from slide 5", hamilton(q1, q2))
    left = d.step(
        "every entry is linear in q2: L(q1) is the Jacobian in (w2, x2, y2, z2)",
        product.jacobian(q2),
    )
    d.claim("L(q1) q2 = q1 q2", left * q2, product)
    right = d.step(
        "linear in q1 too: R(q2) is the Jacobian in (w1, x1, y1, z1)", product.jacobian(q1)
    )
    d.claim("R(q2) q1 = q1 q2", right * q1, product)
    d.claim(
        "L and R commute (this is associativity: (p q) r = p (q r))",
        left * right,
        right * left,
    )
    w1, x1, y1, z1 = quaternion_symbols("1")
    w2, x2, y2, z2 = quaternion_symbols("2")
    example = {y1: 0, z1: 0, x2: 0, z2: 0}
    example_matrix, example_column = slides.slide_6_example()
    d.claim(
        "the slide's example: q1 = w1 + x1 i, q2 = w2 + y2 j",
        left.subs(example) * q2.subs(example),
        example_matrix * example_column,
        why="the slide drops the columns that meet zeros of q2",
    )
    return d.conclude(
        "left",
        {"left": left, "right": right},
        slide_formula=slides.slide_6_matrix(),
    )


def derive_inverse() -> Derivation:
    """Conjugate, magnitude and inverse; the slide's ``q*/‖q‖`` refuted (slide 7)."""
    d = Derivation("inverse", "Conjugate, magnitude and inverse", slides=(7,))
    q = quaternion_vector()
    star = d.given("the conjugate negates the vector part", conjugate(q))
    d.claim("as slide 7 prints it", star, slides.slide_7_conjugate())
    magnitude = d.given("the magnitude, as for any vector", sp.sqrt(norm_squared(q)))
    d.claim("as slide 7 prints it", magnitude, slides.slide_7_magnitude())
    q_star = d.step("multiply q by its conjugate", hamilton(q, star))
    d.claim(
        "q q* is real and equals ‖q‖²",
        q_star,
        sp.Matrix([magnitude**2, 0, 0, 0]),
        why="the cross terms cancel",
    )
    inverse = d.step(
        "so q (q*/‖q‖²) = 1: the inverse divides by the squared magnitude",
        star / magnitude**2,
    )
    one = sp.Matrix([1, 0, 0, 0])
    d.claim("q q⁻¹ = 1", hamilton(q, inverse), one)
    d.claim("q⁻¹ q = 1", hamilton(inverse, q), one)
    printed = slides.slide_7_inverse()
    d.refute("the slide's q*/‖q‖ times q is not 1", hamilton(q, printed), one)
    w, x, y, z = q
    counter = {w: 2, x: 0, y: 0, z: 0}
    slide_value = printed.subs(counter)
    d.refute(
        "counter-example q = 2: the slide gives q⁻¹ = 1, and q · 1 = 2",
        hamilton(q.subs(counter), slide_value),
        one,
    )
    d.claim("the derived inverse of 2 is 1/2", inverse.subs(counter), one / 2)
    unit = {w: sp.sqrt(1 - x**2 - y**2 - z**2)}
    d.claim(
        "for a unit quaternion the slide's formula is right (‖q‖ = ‖q‖² = 1)",
        printed.subs(unit),
        inverse.subs(unit),
        why="substitute w = √(1 − x² − y² − z²)",
    )
    d.erratum(
        Erratum(
            slide=7,
            printed="q⁻¹ = q*/‖q‖",
            correct="q⁻¹ = q*/‖q‖²",
            explanation="q q* = ‖q‖², so the conjugate must be divided by the squared "
            "magnitude; the two agree only for unit quaternions.",
            counterexample="q = 2: the slide gives 1, but 2 · 1 = 2 ≠ 1; the inverse is 1/2.",
        )
    )
    return d.conclude(
        "inverse",
        {"conjugate": star, "norm": magnitude, "inverse": inverse},
        slide_formula=slides.slide_7_conjugate() / norm_squared(q),
    )
