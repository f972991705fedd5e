"""Symbolic equivalence: structural, then algebra under the domain's constraints, then
time-limited simplification, then 50-digit evaluation at seeded points."""

from __future__ import annotations

import os

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from quatlearn.grading.equivalence import Domain, Equivalence, structural
from quatlearn.grading.exprtree import from_text, to_tree

w, x, y, z, beta = sp.symbols("w x y z beta", real=True)
UNIT = Domain(unit=(("w", "x", "y", "z"),))


@pytest.fixture(scope="module")
def checker():
    with Equivalence(seed=3) as shared:
        yield shared


def test_identical_trees_are_equivalent_without_the_worker():
    tree = to_tree(w * x - y * z)
    assert structural(tree, tree)
    assert Equivalence().decide(tree, tree).method == "structural"


def test_column_matrix_and_tuple_are_the_same_shape(checker):
    verdict = checker.decide(from_text("(w, -x, -y, -z)"), to_tree(sp.Matrix([w, -x, -y, -z])))
    assert verdict.equivalent


def test_rotation_matrix_entry_needs_the_unit_domain(checker):
    student, reference = to_tree(1 - 2 * (y**2 + z**2)), to_tree(w**2 + x**2 - y**2 - z**2)
    on_sphere = checker.decide(student, reference, UNIT)
    assert (on_sphere.status, on_sphere.method) == ("equivalent", "algebraic")
    anywhere = checker.decide(student, reference, Domain())
    assert anywhere.status == "not equivalent"
    assert set(anywhere.counterexample) == {"w", "x", "y", "z"}


def test_half_angle_identity_is_found_by_simplification(checker):
    verdict = checker.decide(to_tree(sp.cos(beta / 2) ** 2), to_tree((1 + sp.cos(beta)) / 2),
                             Domain(angles=("beta",)))
    assert (verdict.status, verdict.method) == ("equivalent", "simplification")


def test_wrong_answer_gets_a_counterexample(checker):
    verdict = checker.decide(to_tree(sp.cos(beta)), to_tree(sp.cos(beta / 2)), Domain(angles=("beta",)))
    assert verdict.status == "not equivalent"
    assert "your answer is" in verdict.detail and "the reference" in verdict.detail


def test_matrix_entries_are_named_in_the_counterexample(checker):
    verdict = checker.decide(to_tree(sp.Matrix([[w, x], [y, z]])), to_tree(sp.Matrix([[w, x], [z, y]])))
    assert verdict.detail.startswith("entry [1, 0]")


def test_shape_mismatch_is_not_equivalent(checker):
    verdict = checker.decide(from_text("(w, x, y)"), to_tree(sp.Matrix([w, x, y, z])))
    assert (verdict.status, verdict.detail) == ("not equivalent", "expected 4 entries, got 3 entries")


def test_agreement_to_only_twenty_digits_is_inconclusive(checker):
    verdict = checker.decide(to_tree(w + sp.Float("1e-20", 30) * x), to_tree(w))
    assert verdict.status == "inconclusive"


def test_huge_expression_is_inconclusive_not_a_hang(checker):
    huge = ["Pow", ["Integer", "10"], ["Pow", ["Integer", "10"], ["Integer", "300"]]]
    assert checker.decide(huge, to_tree(w)).status == "inconclusive"


def test_worker_killed_from_outside_is_restarted(checker):
    assert checker.decide(to_tree(w * 2), to_tree(w + w)).equivalent
    os.kill(checker._process.pid, 9)
    assert checker.decide(to_tree(w * 3), to_tree(3 * w + 0 * x)).equivalent


polynomials = st.lists(st.tuples(st.integers(-3, 3), st.sampled_from([w, x, w * x, x**2, y])),
                       min_size=1, max_size=4)


@settings(max_examples=15, deadline=None)
@given(polynomials)
def test_factored_and_expanded_forms_are_equivalent_and_off_by_one_is_not(checker, terms):
    p = sum(c * t for c, t in terms) + 1
    assert checker.decide(to_tree(sp.factor(p * (w - x))), to_tree(sp.expand(p * (w - x)))).equivalent
    assert checker.decide(to_tree(p + 1), to_tree(p)).status == "not equivalent"
