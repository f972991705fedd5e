"""The six exercise sets: solution.py scores full marks, student.py scores 0 (as a file and
as its notebook), hidden checks are drawn from the seed. The hand-written corpus of right and
wrong submissions is graded by ``test_corpus.py``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from quatlearn import percent
from quatlearn.grading import sets, submissions
from quatlearn.grading.grade import Grader, Options
from quatlearn.grading.secret import Secret
from quatlearn.grading.submissions import Submission

ROOT = Path(__file__).parents[2]
SETS = sorted(p.name for p in (ROOT / "exercises").iterdir() if (p / "manifest.json").is_file())


@pytest.fixture(scope="module")
def graders():
    opened: dict[str, Grader] = {}

    def get(name: str) -> Grader:
        if name not in opened:
            opened[name] = Grader(sets.find_set(str(ROOT / "exercises" / name)), Options(secret=Secret(b"11", "test")))
        return opened[name]

    yield get
    for grader in opened.values():
        grader.close()


def test_there_are_seven_sets_six_for_the_slide_groups_and_one_beyond():
    assert SETS == ["01-fundamentals", "02-product-matrix-inverse", "03-rotation",
                    "04-rotation-matrix", "05-rpy", "06-tf-messages", "07-orientation-over-time"]


@pytest.mark.parametrize("name", SETS)
def test_solution_scores_full_marks(graders, name):
    result = graders(name).grade(ROOT / "exercises" / name / "solution.py")
    failed = {c.name: c.output for c in result.checks if not c.passed}
    assert failed == {} and result.score == result.max_score > 0


@pytest.mark.parametrize("name", SETS)
def test_student_template_scores_zero_as_file_and_as_notebook(graders, name):
    folder = ROOT / "exercises" / name
    for path in (folder / "student.py", folder / "student.ipynb"):
        result = graders(name).grade(path)
        assert result.score == 0, path
        assert not result.output.startswith("Your file could not be imported"), path


@pytest.mark.parametrize("name", SETS)
def test_notebook_matches_the_template(name):
    folder = ROOT / "exercises" / name
    expected = percent.notebook((folder / "student.py").read_text(encoding="utf-8"))
    assert json.loads((folder / "student.ipynb").read_text(encoding="utf-8")) == expected


@pytest.mark.parametrize("name", SETS)
def test_manifest_counts_and_marker_match_the_checks(name):
    exercise_set = sets.find_set(str(ROOT / "exercises" / name))
    manifest = json.loads((exercise_set.path / "manifest.json").read_text())
    assert manifest["public_checks"] == len(exercise_set.public_checks())
    assert manifest["hidden_checks"] == len(exercise_set.hidden_checks(__import__("numpy").random.default_rng(1)))
    assert sets.set_of_file(exercise_set.path / "student.py") == name
    assert sets.set_of_file(exercise_set.path / "student.ipynb") == name


def test_mixes_symbolic_and_numeric_answers_in_every_set():
    from quatlearn.grading.check import ExpressionCheck, FunctionCheck

    for name in SETS:
        kinds = {type(c) for c in sets.find_set(str(ROOT / "exercises" / name)).public_checks()}
        assert kinds == {ExpressionCheck, FunctionCheck}, name


def test_solution_as_a_notebook_scores_full_marks(graders):
    source = (ROOT / "exercises" / "03-rotation" / "solution.py").read_text()
    notebook = json.dumps(percent.notebook(source))
    result = graders("03-rotation").grade(submissions.notebook_source(notebook, "solution"))
    assert result.score == result.max_score


def test_hidden_checks_depend_on_the_seed():
    exercise_set = sets.find_set(str(ROOT / "exercises" / "01-fundamentals"))
    import numpy as np

    first, again, other = (exercise_set.hidden_checks(np.random.default_rng(s))[0].cases for s in (1, 1, 2))
    assert first == again and first != other


def test_release_writes_student_files_only(tmp_path):
    written = sets.release(tmp_path, [sets.find_set(str(ROOT / "exercises" / n)) for n in SETS])
    names = {p.name for p in written}
    assert names == set(sets.STUDENT_FILES) - {"variants.py"}  # no built-in set has variants yet
    assert not list(tmp_path.rglob("solution.py")) and not list(tmp_path.rglob("hidden.py"))


def test_submission_object_can_be_graded_directly(graders):
    result = graders("01-fundamentals").grade(Submission("PRODUCT_X = 'w1*x2 + x1*w2 + y1*z2 - z1*y2'\n"))
    assert next(c for c in result.checks if c.name.startswith("PRODUCT_X")).passed
