"""Submissions as students hand them in — files that import things, folders with helper
modules, Gradescope uploads in a sub-folder, notebooks with magics — get one verdict, the
same in the full sandbox (root, Gradescope) and in the non-root "limits" mode (a student's
own `quatlearn check`)."""

from __future__ import annotations

import base64
import json
import os
import shutil
from pathlib import Path

import pytest
from conftest import full_sandbox, scores

from quatlearn import percent
from quatlearn.errors import GradingError
from quatlearn.grading import _sandbox, sets
from quatlearn.grading.grade import Grader, Options
from quatlearn.grading.secret import Secret
from quatlearn.grading.sets import ExerciseSet
from quatlearn.grading.submissions import MAX_SUBMISSION, load_submission

HERE = Path(__file__).parent
TINY = HERE / "sets" / "tiny"
SOLUTION = (TINY / "solution.py").read_text()
FULL = {"multiply": 2.0, "conjugate": 1.0, "square": 1.0, "multiply+": 2.0}
STRICT = ["math", "numpy", "sympy"]


@pytest.fixture(scope="module")
def strict_set(tmp_path_factory) -> ExerciseSet:
    """tiny, with a manifest that allows math, numpy and sympy only (no os, no sys)."""
    parent = tmp_path_factory.mktemp("sets")
    parent.chmod(0o755)
    shutil.copytree(TINY, parent / "tiny")
    manifest = parent / "tiny" / "manifest.json"
    data = json.loads(manifest.read_text())
    data["imports"] = STRICT
    manifest.write_text(json.dumps(data))
    return ExerciseSet.from_folder(parent / "tiny")


@pytest.fixture(scope="module")
def strict(strict_set):
    with Grader(strict_set, Options(timeout=2, secret=Secret(b"7", "test"))) as grader:
        yield grader


def _both_modes(grader, path, monkeypatch):
    """The result in this machine's own sandbox mode, then in the non-root "limits" mode."""
    native = grader.grade(path)
    monkeypatch.setattr(_sandbox, "mode", lambda: "limits")
    limited = grader.grade(path)
    monkeypatch.undo()
    return native, limited


REFUSED = ("imports scipy, which is not allowed in this set: a submission may import only "
           "math, numpy, sympy (and its own helper modules); scipy is not one of them")


def test_an_import_outside_the_list_gets_the_same_verdict_in_every_sandbox_mode(strict, tmp_path, monkeypatch):
    path = tmp_path / "alice.py"
    path.write_text(SOLUTION + "\n\ndef unused():\n    import scipy\n\n\nimport scipy.linalg\n")
    native, limited = _both_modes(strict, path, monkeypatch)
    assert native.score == limited.score == 0
    assert REFUSED.replace("scipy", "scipy.linalg") in native.output
    assert native.output == limited.output
    assert [c.output for c in native.checks] == [c.output for c in limited.checks]


@full_sandbox
def test_the_full_sandbox_really_is_one_of_the_two_modes(strict):
    assert _sandbox.mode() == "full"


def test_an_import_inside_an_answer_fails_that_answer_only_and_the_same_way(strict, tmp_path, monkeypatch):
    path = tmp_path / "bob.py"
    path.write_text(SOLUTION.replace("def conjugate(q):\n", "def conjugate(q):\n    import os\n"))
    native, limited = _both_modes(strict, path, monkeypatch)
    assert scores(native) == scores(limited) == {**FULL, "conjugate": 0.0}
    conjugate = next(c.output for c in native.checks if c.name.startswith("conjugate"))
    assert "imports os, which is not allowed in this set" in conjugate
    assert conjugate == next(c.output for c in limited.checks if c.name.startswith("conjugate"))


@pytest.mark.parametrize("line", ["__import__('os')", "exec('import os', {})",
                                  "import importlib; importlib.import_module('os')"])
def test_indirect_imports_are_refused_too(strict, tmp_path, line):
    path = tmp_path / "carol.py"
    path.write_text(SOLUTION + "\n" + line + "\n")
    result = strict.grade(path)
    assert result.score == 0
    assert "which is not allowed in this set" in result.output


def test_listed_modules_and_future_imports_work(strict, tmp_path):
    path = tmp_path / "dave.py"
    path.write_text("from __future__ import annotations\nimport math\nimport numpy as np\n" + SOLUTION)
    assert scores(strict.grade(path)) == FULL


def _folder(root: Path, helper: str, main: str = "from helper import multiply, conjugate, SQUARE\n") -> Path:
    root.mkdir(parents=True)
    (root / "student.py").write_text("# quatlearn exercise: tiny\n" + main)
    (root / "helper.py").write_text(helper)
    return root


def test_a_folder_with_a_helper_module_is_graded_whole(strict, tmp_path):
    folder = _folder(tmp_path / "erin", SOLUTION)
    result = strict.grade(folder)
    assert scores(result) == FULL
    assert result.submission == "erin"


def test_a_helper_modules_imports_are_judged_like_the_main_files(strict, tmp_path, monkeypatch):
    folder = _folder(tmp_path / "frank", "import scipy\n" + SOLUTION)
    native, limited = _both_modes(strict, folder, monkeypatch)
    assert native.score == limited.score == 0
    assert REFUSED in native.output and native.output == limited.output


def test_a_gradescope_upload_in_one_sub_folder_is_found(strict, tmp_path):
    upload = tmp_path / "submission"
    _folder(upload / "homework-1", SOLUTION)
    assert scores(strict.grade(upload)) == FULL


def test_a_helper_called_submission_py_is_a_clear_problem(tmp_path):
    folder = _folder(tmp_path / "gina", SOLUTION)
    (folder / "submission.py").write_text("x = 1\n")
    loaded = load_submission(folder)
    assert loaded.source == ""
    assert "a helper module may not be called submission.py" in loaded.problem


def test_a_notebook_with_magics_is_graded_and_the_report_says_what_was_left_out(strict, tmp_path):
    notebook = percent.notebook(SOLUTION)
    notebook["cells"].insert(0, {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
                                 "source": ["%%time\n", "raise RuntimeError('never runs')\n"]})
    notebook["cells"].insert(1, {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
                                 "source": ["!pip install scipy\n", "%matplotlib inline\n", "y = 2\n"]})
    path = tmp_path / "hana.ipynb"
    path.write_text(json.dumps(notebook))
    result = strict.grade(path)
    assert scores(result) == FULL
    assert "- notebook: cell 1: skipped the whole cell (cell magic %%time)" in result.output
    assert "- notebook: cell 2, line 1: dropped the shell command !pip install scipy" in result.output
    assert "- notebook: cell 2, line 2: dropped the IPython line %matplotlib inline" in result.output


def _with_outputs(notebook: dict, megabytes: float) -> dict:
    """``notebook`` with the outputs a run leaves: a PNG figure and an interactive figure
    whose script (as plotly embeds it) is full of braces and brackets inside a string."""
    png = base64.b64encode(os.urandom(int(megabytes * 2**20 * 3 / 8))).decode()
    script = "<script>" + 'function f(a){return [a, {b: "x\\"y"}]};' * int(megabytes * 2**20 / 80) + "</script>"
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"] = [{"output_type": "display_data", "metadata": {},
                                "data": {"image/png": png, "text/html": script}}]
    return notebook


def test_a_notebook_with_megabytes_of_outputs_is_graded_on_its_code(strict, tmp_path):
    """Figures and interactive plots make a notebook many times larger than its code: it is
    graded (its code cells are what the 2 MB cap is for), however large its outputs are up to
    32 MB, and the braces inside their strings do not count as JSON containers."""
    path = tmp_path / "olu.ipynb"
    path.write_text(json.dumps(_with_outputs(percent.notebook(SOLUTION), 4)))
    assert path.stat().st_size > 2 * MAX_SUBMISSION  # refused whole before
    assert scores(strict.grade(path)) == FULL
    folder = tmp_path / "olu-folder"  # the same as a folder submission with a helper
    folder.mkdir()
    shutil.copy(path, folder / "student.ipynb")
    (folder / "helper.py").write_text("HELPER = 1\n")
    assert scores(strict.grade(folder)) == FULL


@pytest.mark.parametrize("content, says", [
    (lambda: json.dumps(_with_outputs(percent.notebook(SOLUTION), 40)), "big.ipynb is larger than 32 MB"),
    (lambda: '{"cells": [' + "[]," * 250_000 + "[]]}", "more than 200,000 JSON objects and lists"),
    (lambda: json.dumps(percent.notebook(SOLUTION + "\n# " + "x" * (3 * 2**20) + "\n")),
     "the notebook's code cells hold more than 2 MB of text"),
], ids=["over-32-MB", "container-bomb", "code-over-2-MB"])
def test_a_notebook_beyond_its_caps_is_refused_with_the_reason(tmp_path, content, says):
    path = tmp_path / "big.ipynb"
    path.write_text(content())
    submission = load_submission(path)
    assert says in submission.problem and not submission.source


def test_a_manifest_without_imports_gets_the_documented_default(tmp_path):
    shutil.copytree(TINY, tmp_path / "tiny")
    manifest = tmp_path / "tiny" / "manifest.json"
    data = json.loads(manifest.read_text())
    del data["imports"]
    manifest.write_text(json.dumps(data))
    exercise_set = ExerciseSet.from_folder(tmp_path / "tiny")
    assert exercise_set.imports == sets.DEFAULT_IMPORTS
    assert {"math", "cmath", "fractions", "functools", "itertools", "numpy", "sympy"} <= set(sets.DEFAULT_IMPORTS)
    assert exercise_set.preload[: len(sets.DEFAULT_IMPORTS)] == sets.DEFAULT_IMPORTS


@pytest.mark.parametrize(("value", "says"), [
    ("math", "'imports' must be a list of module names"),
    (["math", "no such"], "'imports' must be a list of module names"),
    (["quatlearn.tf"], 'quatlearn modules a submission may import belong in "allow"'),
])
def test_a_bad_imports_list_names_the_manifest(tmp_path, value, says):
    shutil.copytree(TINY, tmp_path / "tiny")
    manifest = tmp_path / "tiny" / "manifest.json"
    data = json.loads(manifest.read_text())
    data["imports"] = value
    manifest.write_text(json.dumps(data))
    with pytest.raises(GradingError) as error:
        ExerciseSet.from_folder(tmp_path / "tiny")
    assert str(manifest) in str(error.value) and says in str(error.value)


def test_every_shipped_set_lists_its_imports_and_its_solution_needs_nothing_else():
    import ast

    for manifest in sorted((HERE.parent.parent / "exercises").glob("*/manifest.json")):
        data = json.loads(manifest.read_text())
        assert isinstance(data.get("imports"), list) and data["imports"], manifest
        for name in ("solution.py", "student.py"):
            tree = ast.parse((manifest.parent / name).read_text())
            for node in ast.walk(tree):
                names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                         else [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 else [])
                for module in names:
                    top = module.split(".")[0]
                    if top == "quatlearn":
                        assert any(module == a or a.startswith(module + ".") or module.startswith(a + ".")
                                   for a in data["allow"]) or module == "quatlearn", (manifest, module)
                    else:
                        assert top in data["imports"] or top == "__future__", (manifest, module)


def test_parts_of_a_package_are_those_it_loads_or_those_listed(strict_set, tmp_path, monkeypatch):
    manifest = strict_set.path / "manifest.json"
    data = json.loads(manifest.read_text())
    with Grader(ExerciseSet.from_folder(strict_set.path), Options(timeout=2, secret=Secret(b"7", "test"))) as grader:
        path = tmp_path / "ivan.py"
        path.write_text("import sympy.physics.vector\n" + SOLUTION)
        native, limited = _both_modes(grader, path, monkeypatch)
        assert native.score == limited.score == 0 and native.output == limited.output
        assert ("imports sympy.physics, which is not allowed in this set" in native.output
                and "a part of sympy that importing sympy does not load" in native.output)
    data["imports"] = [*STRICT, "sympy.abc"]
    listed = tmp_path / "listed"
    shutil.copytree(strict_set.path, listed)
    (listed / "manifest.json").write_text(json.dumps(data))
    with Grader(ExerciseSet.from_folder(listed), Options(timeout=2, secret=Secret(b"7", "test"))) as grader:
        path.write_text("from sympy.abc import w, x\n" + SOLUTION)
        native, limited = _both_modes(grader, path, monkeypatch)
        assert scores(native) == scores(limited) == FULL
