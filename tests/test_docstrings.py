"""The examples in the public modules' docstrings run and print what they say."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["quatlearn", "quatlearn.numeric", "quatlearn.scalar", "quatlearn.derive",
           "quatlearn.derive.quaternion", "quatlearn.codegen"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    failures, _ = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert failures == 0
