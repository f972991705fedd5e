"""Expression trees: sympy round trips, the safe text parser, and what validation refuses."""

from __future__ import annotations

import re
import time

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from quatlearn.grading import exprtree
from quatlearn.grading.exprtree import TreeError, from_text, from_tree, to_tree, validate

w, x, y, z, beta = sp.symbols("w x y z beta", real=True)
SYMBOLS = {s.name: s for s in (w, x, y, z, beta)}

ROUND_TRIP = [
    w * x - y * z,
    (w + x) ** 2 / 3,
    sp.sqrt(w**2 + x**2 + y**2 + z**2),
    sp.cos(beta / 2) * x + sp.sin(beta / 2) * sp.pi,
    sp.atan2(y, x) + sp.Float("0.25") - sp.I * sp.exp(z),
    sp.ImmutableMatrix([[w, -x], [x, w]]),
    sp.ImmutableMatrix([w, x, y, z]),
    sp.Tuple(w, 2 * x, sp.Rational(-3, 7)),
]


@pytest.mark.parametrize("expr", ROUND_TRIP, ids=range(len(ROUND_TRIP)))
def test_tree_round_trip_gives_the_same_expression(expr):
    rebuilt = from_tree(to_tree(expr), SYMBOLS)
    assert re.sub(r"precision=\d+", "", sp.srepr(rebuilt)) == re.sub(r"precision=\d+", "", sp.srepr(expr))


def test_decimals_are_read_as_the_decimal_written():
    assert from_tree(to_tree(0.1), {}) == sp.Rational(1, 10).evalf(50)


def test_symbols_are_matched_by_name_and_take_the_given_assumptions():
    plain = sp.Symbol("w")
    rebuilt = from_tree(to_tree(sp.sqrt(plain**2)), SYMBOLS)
    assert rebuilt == sp.Abs(w)


def test_text_answers_parse_to_the_same_expression():
    tree = from_text("w**2 + 2*x*sin(beta/2) - sp.sqrt(z) / 4")
    assert from_tree(tree, SYMBOLS) == w**2 + 2 * x * sp.sin(beta / 2) - sp.sqrt(z) / 4
    assert from_tree(from_text("(w, -x, -y, -z)"), SYMBOLS) == sp.Tuple(w, -x, -y, -z)


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')",
    "x.__class__",
    "(lambda: 1)()",
    "[t for t in (1, 2)]",
    "open('/etc/passwd')",
    "x if y else z",
    "'w'",
    "1j",
    "x == y",
    "f(x)",
    "sin(x, y=2)",
])
def test_text_that_is_not_a_formula_is_refused(text):
    with pytest.raises(TreeError):
        from_text(text)


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=80))
def test_text_parser_only_ever_raises_tree_error(text):
    try:
        validate(from_text(text))
    except TreeError:
        pass


@pytest.mark.parametrize("tree, why", [
    (["Function", ["Symbol", "w"]], "not an allowed expression node"),
    (["Symbol", "__import__('os')"], "bad symbol name"),
    (["Integer", "9" * 400], "bad integer"),
    (["Float", "1e5; rm -rf"], "bad float"),
    (["Matrix", 2, 2, ["Symbol", "w"]], "do not match its shape"),
    (["Pow", ["Symbol", "w"]], "Pow with 1 arguments"),
    (["sin"] * 1 + [["Symbol", "w"], ["Symbol", "x"]], "sin with 2 arguments"),
])
def test_validation_refuses_malformed_trees(tree, why):
    with pytest.raises(TreeError, match=why):
        validate(tree)


def test_validation_refuses_trees_too_deep_or_too_large():
    deep = ["Symbol", "w"]
    for _ in range(exprtree.MAX_DEPTH + 5):
        deep = ["sin", deep]
    with pytest.raises(TreeError, match="too large"):
        validate(deep)
    with pytest.raises(TreeError, match="too large"):
        validate(["Add", *([["Symbol", "w"]] * (exprtree.MAX_NODES + 1))])


def test_unknown_symbols_are_refused_with_the_allowed_names():
    with pytest.raises(TreeError, match="unknown symbol.*q.*may use beta, w, x, y, z"):
        from_tree(["Symbol", "q"], SYMBOLS)


def test_unevaluated_rebuild_does_not_compute_huge_powers():
    huge = ["Pow", ["Integer", "10"], ["Pow", ["Integer", "10"], ["Integer", "300"]]]
    started = time.monotonic()
    from_tree(huge, SYMBOLS, evaluate=False)
    assert time.monotonic() - started < 1.0


def test_non_sympy_objects_are_not_expressions():
    class Sneaky:
        pass

    with pytest.raises(TreeError, match="not a sympy expression"):
        to_tree(Sneaky())
    with pytest.raises(TreeError, match="not supported"):
        to_tree(sp.Eq(w, x))
