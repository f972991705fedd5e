"""The derivation registry: names in slide order, helpful errors, renderable steps, check_all."""

from __future__ import annotations

import pytest
import sympy as sp

from quatlearn import derive
from quatlearn.errors import UnknownNameError

#: The derivations issue 2 asks for, in the order of its table.
ISSUE_TABLE = (
    "identities",
    "product",
    "product-matrix",
    "inverse",
    "axis-angle",
    "point-rotation",
    "rotation-matrix",
    "rpy-to-quaternion",
    "quaternion-to-rpy",
    "matrix-to-quaternion",
)
#: DESIGN.md: functions beyond the slides get their own derivations too.
BEYOND = ("normalize", "axis-angle-from-quaternion", "slerp")


def test_names_start_with_the_slides_in_order():
    names = derive.names()
    assert names[:8] == ISSUE_TABLE[:8]
    assert [derive.get(name).slides[0] for name in names[:8]] == [3, 5, 6, 7, 8, 10, 11, 13]


def test_names_keep_the_issue_table_order_then_the_beyond_functions():
    names = derive.names()
    assert len(set(names)) == len(names)
    positions = [names.index(name) for name in ISSUE_TABLE + BEYOND]
    assert positions == sorted(positions)


def test_names_slide_numbers_never_go_back():
    firsts = [derive.get(name).slides[0] for name in derive.names() if derive.get(name).slides]
    assert firsts == sorted(firsts)


def test_get_unknown_name_lists_valid_names():
    with pytest.raises(UnknownNameError) as caught:
        derive.get("rotation-matrx")
    message = str(caught.value)
    assert "'rotation-matrx'" in message
    assert all(name in message for name in derive.names())
    assert isinstance(caught.value, KeyError)


def test_get_returns_the_same_derivation_each_time():
    assert derive.get("axis-angle") is derive.get("axis-angle")


@pytest.mark.parametrize("name", derive.names())
def test_every_derivation_has_renderable_steps(name):
    d = derive.get(name)
    assert d.name == name and d.title
    assert d.steps
    for step in d.steps:
        assert isinstance(step.text, str) and step.text.strip()
        assert step.expr is not None
        assert isinstance(step.latex, str) and step.latex.strip()
    assert any(step.holds for step in d.steps), "a derivation proves at least one claim"
    assert d.main in d.results and d.result is d.results[d.main]


@pytest.mark.parametrize("name", derive.names())
def test_every_derivation_renders_markdown_text_and_latex(name):
    d = derive.get(name)
    markdown = d._repr_markdown_()
    assert markdown.startswith(f"### {d.title}") and "**Result**" in markdown and "$$" in markdown
    assert d.to_text().startswith(d.title)
    assert d.to_latex().startswith("\\begin{align*}")


@pytest.mark.parametrize("name", derive.names())
def test_every_result_is_sympy(name):
    for key, value in derive.get(name).results.items():
        if name == "identities":
            continue  # a table of strings, by contract
        assert isinstance(value, (sp.Basic, sp.MatrixBase)), key


def test_check_all_passes_for_every_derivation():
    built = derive.check_all()
    assert tuple(built) == derive.names()
