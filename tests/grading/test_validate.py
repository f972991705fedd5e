"""``quatlearn exercise validate``: every built-in set is valid; a set broken in one way at a
time reports that problem (and every problem, not just the first); bad input exits 2.

The built-in sets are validated with ``BUILT_IN_SEEDS`` seeds instead of the default 200:
``validate.EXPRESSION_SEEDS`` (5), the pairs its expression checks are scored under. More
would add nothing here for a set without variants or hidden expression checks: each further
seed re-scores the same public function checks on the same inputs and the hidden function
checks under one more identity, which ``test_seed_sweep`` does for a thousand (secret,
identity) pairs per set. A set with checks drawn per student that only this file would score
under many seeds (variants, hidden expression checks) gets ``DRAWN_SEEDS`` (25). The broken sets, built in ``tmp_path`` from the example that
``exercise new`` writes, with a handful of seeds and without the sandbox run except where
the sandbox is what breaks.

Every ``validate`` here (the CLI's included) shares one equivalence worker for the module
instead of starting its own: the worker answers each request from the request alone, and its
start-up (importing sympy in a fresh process) was most of a broken set's validation.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from quatlearn.cli import main
from quatlearn.grading import authoring, sets, validate
from quatlearn.grading.check import ExpressionCheck
from quatlearn.grading.equivalence import Equivalence
from quatlearn.grading.secret import Secret

ROOT = Path(__file__).parents[2]
SETS = sorted(p.parent.name for p in (ROOT / "exercises").glob("*/manifest.json"))
BUILT_IN_SEEDS = validate.EXPRESSION_SEEDS
DRAWN_SEEDS = 25
SECRET = Secret(b"validate-test", "test")


class _Borrowed:
    """``with Equivalence() as worker:`` inside ``validate``, lending a shared worker (not closed)."""

    def __init__(self, shared: Equivalence):
        self.shared = shared

    def __enter__(self) -> Equivalence:
        return self.shared

    def __exit__(self, *exc) -> None:
        pass


@pytest.fixture(scope="module", autouse=True)
def one_equivalence_worker():
    with Equivalence() as shared, pytest.MonkeyPatch.context() as patch:
        patch.setattr(validate, "Equivalence", lambda: _Borrowed(shared))
        shared.warm()
        yield shared


def seeds_for(exercise_set: sets.ExerciseSet) -> int:
    """``DRAWN_SEEDS`` for a set whose variants or hidden expression checks differ per student."""
    import numpy as np

    hidden = exercise_set.hidden_checks(np.random.default_rng(0))
    drawn = exercise_set.has_variants or any(isinstance(check, ExpressionCheck) for check in hidden)
    return DRAWN_SEEDS if drawn else BUILT_IN_SEEDS


@pytest.mark.parametrize("name", SETS)
def test_every_built_in_set_is_valid(name):
    exercise_set = sets.find_set(str(ROOT / "exercises" / name))
    seeds = seeds_for(exercise_set)
    problems, summary = validate.validate(exercise_set, seeds=seeds, secret=SECRET)
    assert problems == [], "\n".join(map(str, problems))
    assert summary[0].startswith(f"set {name} ")
    assert f"under {seeds} seeds" in summary[1] and "once in the sandbox" in summary[1]


# -- broken sets, one way at a time ------------------------------------------------------------


@pytest.fixture
def example(tmp_path):
    """A fresh copy of the example set (valid as written)."""
    return authoring.new_set("77-broken", into=tmp_path)


def edit(folder: Path, name: str, old: str, new: str) -> None:
    path = folder / name
    text = path.read_text(encoding="utf-8")
    assert old in text, (name, old)
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def problems_of(folder: Path, seeds: int = 3, sandbox: bool = False) -> list[validate.Problem]:
    return validate.validate(sets.find_set(str(folder)), seeds=seeds, secret=SECRET, sandbox=sandbox)[0]


def parts(problems) -> set[str]:
    return {p.part for p in problems}


def test_the_example_is_valid_before_it_is_broken(example):
    assert problems_of(example, sandbox=True) == []


def test_a_solution_that_loses_points_is_reported_per_check_with_the_seeds(example):
    edit(example, "solution.py", "math.sin(angle / 2) /", "math.sin(angle) /")
    problems = problems_of(example, seeds=4)
    assert parts(problems) == {"solution"}
    assert {p.where for p in problems} == {"from_axis_angle — fixed cases", "from_axis_angle — random axes and angles"}
    random = next(p for p in problems if p.where.endswith("random axes and angles"))
    assert re.search(r"scored [\d.]+ of 2 under 4 of 4 seeds", random.message), random.message


def test_a_solution_that_fails_only_in_the_sandbox_is_reported(example):
    # the in-process path has no import guard; the sandbox refuses json (not in "imports")
    edit(example, "solution.py", "import math\n", "import json\nimport math\n")
    problems = problems_of(example, seeds=2, sandbox=True)
    assert parts(problems) == {"solution"}
    assert problems and all("in the sandbox" in p.message for p in problems)
    assert any("json" in p.message for p in problems)


def test_a_template_that_scores_is_reported(example):
    edit(example, "student.py", "    raise NotImplementedError", "    return (1.0, 0.0, 0.0, 0.0)")
    problems = problems_of(example)
    assert parts(problems) == {"template"}
    messages = [str(p) for p in problems]
    assert any("student.py: scores 0.5 of 2 on 'from_axis_angle — fixed cases'" in m for m in messages), messages
    assert any("student.ipynb: out of date with student.py" in m for m in messages), messages


def test_a_shadowed_mistake_is_reported_as_unreachable(example):
    edit(example, "public.py", 'mistakes=(Mistake("full-angle", FULL_ANGLE, full_angle),),',
         'mistakes=(Mistake("full-angle", FULL_ANGLE, full_angle),\n'
         '                  Mistake("doubled-angle", "you doubled the angle", full_angle)),')
    problems = problems_of(example)
    assert parts(problems) == {"mistakes"}
    assert {p.where for p in problems} == {"from_axis_angle — fixed cases / doubled-angle",
                                           "from_axis_angle — random axes and angles / doubled-angle"}
    assert all("unreachable" in p.message and "'full-angle' instead" in p.message for p in problems)


def test_a_mistake_no_case_can_reveal_is_reported(example):
    # both models of full-angle made equal to the right answer: no check can recognise it
    edit(example, "public.py", "return scalar.from_axis_angle(axis, 2 * angle)",
         "return scalar.from_axis_angle(axis, angle)")
    edit(example, "public.py", "return rotation_x().subs(beta, 2 * beta)", "return rotation_x()")
    problems = problems_of(example)
    assert parts(problems) == {"mistakes"}
    assert len(problems) == 1 and "full marks on every check that declares it" in problems[0].message
    assert problems[0].where.endswith("/ full-angle") and "ROTATION_X" in problems[0].where


def test_a_mistake_unrevealed_on_one_check_but_recognised_on_another_is_fine(example):
    # as 01's "q times a multiple of q" cannot tell q p from p q: only the numeric model is blind
    edit(example, "public.py", "return scalar.from_axis_angle(axis, 2 * angle)",
         "return scalar.from_axis_angle(axis, angle)")
    assert problems_of(example) == []


def test_hidden_inputs_that_do_not_reproduce_from_the_seed_are_reported(example):
    edit(example, "hidden.py", "def checks(rng, public) -> list:\n",
         "import random\n\n\ndef checks(rng, public) -> list:\n    rng = __import__('numpy').random.default_rng(random.random().hex().__hash__() % 2**32)\n")
    problems = problems_of(example)
    assert parts(problems) == {"hidden"}
    assert len(problems) == 1 and "drawn twice for the same identity" in problems[0].message


def test_hidden_inputs_that_ignore_the_seed_are_reported(example):
    edit(example, "hidden.py", "def checks(rng, public) -> list:\n",
         "def checks(rng, public) -> list:\n    rng = __import__('numpy').random.default_rng(7)\n")
    problems = problems_of(example)
    assert parts(problems) == {"hidden"}
    assert [p.where for p in problems] == ["from_axis_angle — random axes and angles"]
    assert "the same for 4 different identities" in problems[0].message


def test_solution_code_in_the_release_bundle_is_reported(example):
    solution = (example / "solution.py").read_text(encoding="utf-8")
    function = solution[solution.index("def from_axis_angle"):solution.index("ROTATION_X")]
    (example / "public.py").write_text((example / "public.py").read_text(encoding="utf-8") + "\n\n" + function,
                                       encoding="utf-8")
    problems = problems_of(example)
    assert parts(problems) == {"release"}
    assert [str(p) for p in problems] == [
        "[release] public.py: holds solution.py's function from_axis_angle() (line "
        f"{(example / 'public.py').read_text().splitlines().index('def from_axis_angle(axis, angle):') + 1})"]


def test_a_reference_to_hidden_checks_in_the_release_bundle_is_reported(example):
    edit(example, "public.py", "def checks() -> list:\n",
         'HIDDEN = "hidden.py"\n\n\ndef checks() -> list:\n')
    problems = problems_of(example)
    assert parts(problems) == {"release"}
    assert len(problems) == 1 and "refers to hidden.py" in problems[0].message


def test_a_check_too_slow_for_its_time_limit_is_reported(example):
    manifest = json.loads((example / "manifest.json").read_text())
    (example / "manifest.json").write_text(json.dumps({**manifest, "timeout": 1}))
    edit(example, "solution.py", "    x, y, z = axis\n",
         "    x, y, z = axis\n    if angle == math.pi / 2:\n        __import__('time').sleep(0.6)\n")
    problems = problems_of(example, seeds=1)
    assert parts(problems) == {"time"}
    assert [p.where for p in problems] == ["from_axis_angle — fixed cases"]
    assert re.search(r"took 0\.6\d s, more than 50% of the 1 s time limit", problems[0].message)


def test_declared_counts_that_do_not_match_are_reported(example):
    manifest = json.loads((example / "manifest.json").read_text())
    (example / "manifest.json").write_text(json.dumps({**manifest, "public_checks": 3}))
    problems = problems_of(example)
    assert [str(p) for p in problems] == ["[manifest] manifest.json: 'public_checks' says 3, but the set "
                                          "has 2; `exercise list` shows this count"]


# -- bad input -------------------------------------------------------------------------------------


@pytest.mark.parametrize("change, words", [
    ({"timeout": "three"}, "field 'timeout' must be a number of seconds above 0"),
    ({"hiden_checks": 1}, "unknown field 'hiden_checks'; did you mean 'hidden_checks'?"),
    ({"slides": [8, "9"]}, "field 'slides' must be a list of slide numbers"),
    ({"name": "other-name"}, "field 'name' is 'other-name' but the folder is '77-broken'"),
])
def test_a_malformed_manifest_names_the_file_and_the_field(example, change, words):
    manifest = json.loads((example / "manifest.json").read_text())
    (example / "manifest.json").write_text(json.dumps({**manifest, **change}))
    with pytest.raises(validate.ManifestError) as caught:
        validate.manifest_errors(example)
    assert str(caught.value).startswith(str(example / "manifest.json")) and words in str(caught.value)


def test_a_manifest_that_is_not_json_is_named(example):
    (example / "manifest.json").write_text('{"name": "77-broken",')
    with pytest.raises(validate.ManifestError, match=r"77-broken/manifest.json: not valid JSON"):
        validate.manifest_errors(example)


@pytest.mark.parametrize("seeds", [0, -3, 2.5, "10"])
def test_seeds_must_be_a_whole_number_of_at_least_one(seeds):
    with pytest.raises(ValueError, match="seeds must be a whole number of at least 1"):
        validate.validate(sets.find_set("01"), seeds=seeds)


# -- the command -----------------------------------------------------------------------------------


def test_cli_exits_0_with_a_summary_for_a_valid_set(example, capsys):
    assert main(["exercise", "validate", str(example), "--seeds", "3"]) == 0
    out = capsys.readouterr().out
    assert f"set 77-broken ({example})" in out and "under 3 seeds" in out and "set 77-broken is valid" in out


def test_cli_exits_1_listing_every_problem(example, capsys):
    edit(example, "student.py", "    raise NotImplementedError", "    return (1.0, 0.0, 0.0, 0.0)")
    edit(example, "public.py", "def checks() -> list:\n", 'HIDDEN = "hidden.py"\n\n\ndef checks() -> list:\n')
    assert main(["exercise", "validate", str(example), "--seeds", "2"]) == 1
    out = capsys.readouterr().out
    assert "problems:" in out
    listed = [line for line in out.splitlines() if line.startswith("- [")]
    assert {line.split("]")[0] for line in listed} == {"- [template", "- [release"}
    assert len(listed) == 3  # student.py scores, student.ipynb out of date, public.py refers to hidden.py


@pytest.mark.parametrize("argv, words", [
    (["exercise", "validate", "03-rotatoin"], "did you mean '03-rotation'"),
    (["exercise", "validate", "01", "--seeds", "0"], "--seeds 0: expected a whole number of at least 1"),
    (["exercise", "validate", "01", "--seeds", "many"], "--seeds many: expected a whole number"),
    (["exercise", "validate", "01", "--seeds", "²"], "--seeds ²: expected a whole number"),
])
def test_cli_exits_2_for_bad_input(argv, words, capsys):
    assert main(argv) == 2
    assert words in capsys.readouterr().err


def test_cli_exits_2_for_a_folder_without_a_manifest_or_with_a_malformed_one(example, tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["exercise", "validate", str(empty)]) == 2
    assert "has no manifest.json" in capsys.readouterr().err
    (example / "manifest.json").write_text('{"name": "77-broken", "timeout": [3]}')
    assert main(["exercise", "validate", str(example)]) == 2
    err = capsys.readouterr().err
    assert "manifest.json" in err and "field 'timeout'" in err


def test_a_set_with_variants_is_validated_on_each_students_numbers():
    # its solution.py and student.py hold {{ placeholders }}: rendered per identity
    folder = Path(__file__).parent / "sets" / "variant"
    problems, summary = validate.validate(sets.find_set(str(folder)), seeds=4, secret=SECRET)
    assert problems == [], "\n".join(map(str, problems))
    assert "1 public, 2 variant and 1 hidden checks" in summary[1] and "once in the sandbox" in summary[1]


def test_variant_numbers_that_ignore_the_seed_are_reported(tmp_path):
    import shutil

    folder = tmp_path / "variant"
    shutil.copytree(Path(__file__).parent / "sets" / "variant", folder)
    edit(folder, "variants.py", "def parameters(rng):\n",
         "def parameters(rng):\n    rng = __import__('numpy').random.default_rng(3)\n")
    problems = problems_of(folder)
    assert [str(p) for p in problems] == ["[hidden] variants.py: the same numbers for 4 different identities: "
                                          "draw them from the rng argument"]


def test_checks_that_cannot_be_loaded_are_the_one_problem(example):
    edit(example, "public.py", "from quatlearn import derive, scalar\n", "from quatlearn import derive, scalar, nothing_here\n")
    problems = problems_of(example)
    assert len(problems) == 1 and problems[0].part == "checks"
    assert "the checks cannot be loaded: ImportError" in problems[0].message and "nothing_here" in problems[0].message
