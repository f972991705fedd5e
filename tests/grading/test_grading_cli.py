"""The grading verbs: check, grade (one file, a folder with jobs), autograder (Gradescope)."""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest

from quatlearn.cli import main
from quatlearn import percent
from quatlearn.grading import export, report

TINY = Path(__file__).parent / "sets" / "tiny"


@pytest.fixture
def course(tmp_path, monkeypatch):
    """A course folder with ./exercises/tiny, as the working directory."""
    shutil.copytree(TINY, tmp_path / "exercises" / "tiny")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_check_finds_the_set_from_the_file_and_counts_hidden_checks(course, capsys):
    assert main(["check", "exercises/tiny/solution.py", "--timeout", "2"]) == 0
    assert "public checks passed (1 hidden check run at grading)" in capsys.readouterr().out


@pytest.mark.parametrize("verb", [["check", "exercises/tiny/solution.py"],
                                  ["grade", "tiny", "exercises/tiny/solution.py"]], ids=["check", "grade"])
@pytest.mark.parametrize("option, value", [
    ("--timeout", "0"), ("--timeout", "-1"), ("--timeout", "nan"), ("--timeout", "inf"), ("--timeout", "1e9"),
    ("--timeout", "three"), ("--memory", "-1"), ("--memory", "0"), ("--memory", "100"), ("--memory", "2.5e3"),
    ("--memory", "lots")])
def test_limits_out_of_range_exit_2_naming_the_option(course, capsys, verb, option, value):
    """A limit that would grade nothing (a zero timeout, too little memory for numpy's import)
    or not at all (-1 MB, which a cgroup reads as no limit) is refused, never replaced by
    the default or passed on."""
    with pytest.raises(SystemExit) as stop:
        main([*verb, option, value])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {option}: expected" in err and repr(value) in err and "Traceback" not in err


@pytest.mark.parametrize("limits, says", [
    ({"timeout": 0}, "timeout must be seconds per check from 0.1 to 3600; got 0"),
    ({"timeout": float("nan")}, "got nan"), ({"timeout": "3"}, "got '3'"), ({"timeout": 1e4}, "got 10000.0"),
    ({"memory_mb": -1}, "memory_mb must be a whole number of MB, at least 256"), ({"memory_mb": 100}, "got 100"),
    ({"memory_mb": 512.0}, "got 512.0"), ({"memory_mb": True}, "got True")])
def test_grading_options_refuse_limits_that_would_grade_nothing(limits, says):
    """The library refuses what the command line refuses: Options(timeout=0) once meant the
    set's default, silently."""
    from quatlearn.grading.grade import Options
    from quatlearn.grading.secret import Secret

    with pytest.raises(ValueError, match=re.escape(says)):
        Options(secret=Secret(b"7", "test"), **limits)
    assert Options(timeout=0.1, memory_mb=256, secret=Secret(b"7", "test")).timeout == 0.1


def test_out_with_one_submission_is_refused(course, capsys):
    """--out names where a folder's reports and gradebook go: with one submission it would be
    ignored (or a one-row gradebook.csv would replace the class's), so it is an error."""
    (course / "results").mkdir()
    (course / "results" / "gradebook.csv").write_text("the class's\n")
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--out", "results"]) == 2
    err = capsys.readouterr().err
    assert "--out is where a folder's results go" in err and "solution.py" in err
    assert (course / "results" / "gradebook.csv").read_text() == "the class's\n"


def test_limits_in_range_are_used(course, capsys):
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--timeout", "0.5", "--memory", "256"]) == 0
    log = capsys.readouterr().err  # the grader log's sandbox line states the limits applied
    assert "memory 256 MB" in log and "0.5 s per check" in log


def test_check_exits_1_when_a_public_check_fails(course, capsys):
    assert main(["check", "exercises/tiny/student.py"]) == 1
    assert "3 of 3 public checks failed" in capsys.readouterr().out


def test_check_needs_a_set_when_the_file_does_not_name_one(course, capsys):
    (course / "anon.py").write_text("x = 1\n")
    assert main(["check", "anon.py"]) == 2
    assert "--set SET" in capsys.readouterr().err


def test_grade_unknown_set_exits_2_and_lists_the_sets(course, capsys):
    assert main(["grade", "no-such-set", "exercises/tiny/solution.py"]) == 2
    assert "unknown exercise set 'no-such-set'; expected one of: tiny" in capsys.readouterr().err


def test_grade_missing_submission_exits_2(course, capsys):
    assert main(["grade", "tiny", "missing.py"]) == 2
    assert "no such submission: missing.py" in capsys.readouterr().err


def test_grade_exits_0_whatever_the_score(course, capsys):
    assert main(["grade", "tiny", "exercises/tiny/student.py", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["score"] == 0


def test_grade_folder_writes_results_and_gradebook_with_two_jobs(course, capsys, monkeypatch):
    folder = course / "submissions"
    folder.mkdir()
    shutil.copy(TINY / "solution.py", folder / "alice.py")
    shutil.copy(TINY / "student.py", folder / "bob.py")
    notebook = percent.notebook((TINY / "solution.py").read_text())
    (folder / "carol.ipynb").write_text(json.dumps(notebook))
    (folder / "dave").mkdir()
    shutil.copy(TINY / "solution.py", folder / "dave" / "student.py")
    monkeypatch.setenv("QUATLEARN_GRADING_SEED", "5")
    assert main(["grade", "tiny", str(folder), "--out", "out", "--jobs", "2"]) == 0
    out = course / "out"
    assert sorted(p.name for p in out.iterdir()) == [
        "alice.json", "bob.json", "carol.json", "dave.json", "gradebook.csv"]
    for name in ("alice", "bob", "carol", "dave"):
        report.validate_gradescope(json.loads((out / f"{name}.json").read_text()))
    rows = {row["submission"]: row for row in csv.DictReader((out / "gradebook.csv").open())}
    assert {name: rows[name]["score"] for name in rows} == {"alice": "6", "bob": "0", "carol": "6", "dave": "6"}


def test_grade_folder_needs_out(course, capsys):
    (course / "submissions").mkdir()
    assert main(["grade", "tiny", "submissions"]) == 2
    assert "--out OUTDIR" in capsys.readouterr().err


@pytest.fixture
def bundle(course, tmp_path, monkeypatch):
    wheel = tmp_path / "quatlearn-0.1.0-py3-none-any.whl"
    wheel.write_bytes(b"not really a wheel")
    path = tmp_path / "autograder.zip"
    monkeypatch.setenv("QUATLEARN_GRADING_SEED", "42")
    assert main(["autograder", "tiny", "--gradescope", str(path), "--wheel", str(wheel)]) == 0
    return path


def test_autograder_bundle_holds_scripts_wheel_checks_and_secret_but_no_solution(bundle):
    with zipfile.ZipFile(bundle) as archive:
        names = set(archive.namelist())
        assert {"setup.sh", "run_autograder", "secret", "quatlearn-0.1.0-py3-none-any.whl",
                "set/tiny/manifest.json", "set/tiny/public.py", "set/tiny/hidden.py"} <= names
        assert not any(name.endswith("solution.py") for name in names)
        assert archive.read("secret") == b"42\n"
        mode = archive.getinfo("run_autograder").external_attr >> 16
        assert mode & stat.S_IXUSR


#: Gradescope's documented submission_metadata.json, for a group of two
METADATA = {"id": 123456, "created_at": "2018-07-01T14:22:32.365935-07:00",
            "assignment": {"id": 25828, "title": "Programming Assignment 1", "group_submission": True},
            "submission_method": "upload", "previous_submissions": [],
            "users": [{"email": "b@example.com", "id": 5678, "name": "B"},
                      {"email": "a@example.com", "id": 1234, "name": "A"}]}


def _gradescope(bundle: Path, root: Path, submission: Path, metadata: dict | None = None) -> dict:
    """Unpack the bundle as Gradescope would and run run_autograder on ``submission``."""
    with zipfile.ZipFile(bundle) as archive:
        archive.extractall(root / "source")
    (root / "venv").symlink_to(sys.prefix)
    (root / "submission").mkdir()
    shutil.copy(submission, root / "submission" / submission.name)
    (root / "submission_metadata.json").write_text(json.dumps(metadata or METADATA))
    subprocess.run(["bash", str(root / "source" / "run_autograder")], check=True,
                   env={**os.environ, "AUTOGRADER_ROOT": str(root)}, capture_output=True)
    return json.loads((root / "results" / "results.json").read_text())


@pytest.fixture
def gradescope_root():
    """A stand-in for /autograder that the sandbox uid can traverse, as the real one."""
    root = Path(tempfile.mkdtemp(prefix="quatlearn-autograder-"))
    root.chmod(0o755)
    yield root
    shutil.rmtree(root, ignore_errors=True)


def test_run_autograder_grades_the_submission(bundle, gradescope_root):
    results = _gradescope(bundle, gradescope_root, TINY / "solution.py")
    assert results["score"] == 6 and len(results["tests"]) == 4
    report.validate_gradescope(results)


def test_run_autograder_writes_results_even_when_the_grader_fails(bundle, gradescope_root):
    root = gradescope_root
    with zipfile.ZipFile(bundle) as archive:
        archive.extractall(root / "source")
    (root / "source" / "set" / "tiny" / "manifest.json").unlink()
    (root / "venv").symlink_to(sys.prefix)
    (root / "submission").mkdir()
    subprocess.run(["bash", str(root / "source" / "run_autograder")], check=True,
                   env={**os.environ, "AUTOGRADER_ROOT": str(root)}, capture_output=True)
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 0 and results["extra_data"]["flags"] == ["grader-error"]
    report.validate_gradescope(results)


def test_wheel_is_built_with_pip_and_carries_the_sandbox(tmp_path):
    wheel = export.build_wheel(tmp_path)
    with zipfile.ZipFile(wheel) as archive:
        names = archive.namelist()
    assert "quatlearn/grading/_child.py" in names and "quatlearn/grading/_sandbox.py" in names


# -- one verdict everywhere: imports, hidden checks, identity, the installed package ----------------


def test_check_says_which_imports_the_set_allows_before_any_check(course, capsys):
    assert main(["check", "exercises/tiny/solution.py"]) == 0
    out = capsys.readouterr().out
    first = out.splitlines()[0]
    assert first.startswith("Set tiny allows these imports: math, cmath, fractions")
    assert "Any other import fails here exactly as it will when graded." in first
    assert out.index("allows these imports") < out.index("multiply")


def test_check_output_carries_no_sandbox_notes(course, capsys):
    assert main(["check", "exercises/tiny/solution.py"]) == 0
    captured = capsys.readouterr()
    assert "sandbox" not in captured.out and "grader log" not in captured.out
    assert captured.out.rstrip().endswith("public checks passed (1 hidden check run at grading)")


def test_check_refuses_an_unlisted_import_as_grading_does(course, capsys):
    (course / "mine.py").write_text((TINY / "solution.py").read_text() + "\nimport scipy\n")
    assert main(["check", "mine.py"]) == 1
    out = capsys.readouterr().out
    assert "imports scipy, which is not allowed in this set: a submission may import only math" in out
    assert main(["grade", "tiny", "mine.py", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["score"] == 0 and "imports scipy, which is not allowed in this set" in data["output"]


def test_grade_puts_sandbox_notes_in_the_log_and_extra_data_not_the_output(course, capsys):
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--json"]) == 0
    captured = capsys.readouterr()
    data = json.loads(captured.out)
    assert data["extra_data"]["sandbox"].startswith("sandbox: ")
    assert "sandbox" not in data["output"]
    assert "grader log: sandbox: " in captured.err


@pytest.fixture
def student_copy(course):
    """The set as a student (or a wheel install) has it: no hidden.py."""
    (course / "exercises" / "tiny" / "hidden.py").unlink()
    (course / "exercises" / "tiny" / "solution.py").rename(course / "mine.py")
    return course


def test_grade_without_hidden_checks_says_so_first_and_exits_2(student_copy, capsys):
    assert main(["grade", "tiny", "mine.py", "--json"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.splitlines()[0].startswith("error: hidden checks are not available: this copy of set tiny")
    assert "pass --public-only" in captured.err


def test_grade_public_only_says_so_in_its_first_line_and_the_report(student_copy, capsys, monkeypatch):
    monkeypatch.delenv("QUATLEARN_GRADING_SEED", raising=False)
    monkeypatch.delenv("QUATLEARN_GRADING_SEED_FILE", raising=False)
    assert main(["grade", "tiny", "mine.py", "--json", "--public-only"]) == 0
    captured = capsys.readouterr()
    first = captured.err.splitlines()[0]
    assert first.startswith("note: Public checks only: this copy of set tiny has no hidden checks")
    data = json.loads(captured.out)
    assert data["output"].splitlines()[0].startswith("Public checks only: this copy of set tiny")
    assert data["extra_data"]["hidden_checks"].startswith("not run: Public checks only")
    assert data["score"] == 4 and all("hidden" not in t["tags"] for t in data["tests"])
    assert "secret" not in captured.err and "seed" not in captured.err.lower()


def test_grade_public_only_of_a_folder_marks_every_report(student_copy, capsys):
    (student_copy / "subs").mkdir()
    shutil.copy(student_copy / "mine.py", student_copy / "subs" / "alice.py")
    shutil.copy(student_copy / "mine.py", student_copy / "subs" / "=2+5.py")
    assert main(["grade", "tiny", "subs", "--out", "out", "--public-only"]) == 0
    reports = sorted((student_copy / "out").glob("*.json"))
    assert len(reports) == 2
    for path in reports:
        data = json.loads(path.read_text())
        assert data["output"].startswith("Public checks only") and data["score"] == 4
        report.validate_gradescope(data)


def test_grade_public_only_with_hidden_checks_present_skips_them_and_says_so(course, capsys):
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--json", "--public-only"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["output"].startswith("Public checks only (--public-only): the 1 hidden checks")
    assert len(data["tests"]) == 3


def test_grade_identity_picks_the_hidden_inputs(course, capsys, monkeypatch):
    from quatlearn.grading.grade import Grader

    seen = []
    original = Grader.grade
    monkeypatch.setattr(Grader, "grade", lambda self, path, name=None, identity=None:
                        seen.append(identity) or original(self, path, name, identity))
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--json", "--identity", "s42"]) == 0
    assert json.loads(capsys.readouterr().out)["extra_data"]["identity"] == "s42"
    metadata = course / "meta.json"
    metadata.write_text(json.dumps(METADATA))
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--json", "--metadata", str(metadata)]) == 0
    assert json.loads(capsys.readouterr().out)["extra_data"]["identity"] == "1234+5678"
    assert seen == ["s42", "1234+5678"]


@pytest.mark.parametrize(("text", "says"), [
    (None, "cannot read it"),
    ("{not json", "not valid JSON"),
    (json.dumps({"users": []}), 'a "users" list whose entries each have an "id"'),
    (json.dumps({"users": [{"email": "a@example.com"}]}), 'a "users" list whose entries each have an "id"'),
])
def test_grade_bad_metadata_exits_2_naming_the_file(course, capsys, text, says):
    path = course / "meta.json"
    if text is not None:
        path.write_text(text)
    assert main(["grade", "tiny", "exercises/tiny/solution.py", "--metadata", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"--metadata {path}" in err and says in err and "Traceback" not in err


def test_grade_identity_is_for_one_submission_only(course, capsys):
    (course / "subs").mkdir()
    assert main(["grade", "tiny", "subs", "--out", "out", "--identity", "x"]) == 2
    assert "--identity and --metadata name one student" in capsys.readouterr().err


def test_run_autograder_identifies_a_group_by_its_sorted_user_ids(bundle, gradescope_root, tmp_path):
    results = _gradescope(bundle, gradescope_root, TINY / "solution.py")
    assert results["extra_data"]["identity"] == "1234+5678" and results["score"] == 6
    again = tmp_path / "again"
    again.mkdir()
    again.chmod(0o755)
    swapped = {**METADATA, "id": 999, "users": METADATA["users"][::-1]}
    assert _gradescope(bundle, again, TINY / "solution.py", swapped)["extra_data"]["identity"] == "1234+5678"


def test_bundle_scripts_prepare_the_cache_and_pass_the_metadata(bundle):
    with zipfile.ZipFile(bundle) as archive:
        setup = archive.read("setup.sh").decode()
        run_autograder = archive.read("run_autograder").decode()
    assert '-m quatlearn exercise prepare "$ROOT/source/set/tiny"' in setup
    assert setup.index("pip\" install") < setup.index("exercise prepare")
    assert '--metadata "$ROOT/submission_metadata.json"' in run_autograder
    assert "--seed" not in run_autograder and "--seed" not in setup


def test_exercise_list_says_when_hidden_checks_are_not_in_this_copy(student_copy, capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")
    assert main(["exercise", "list"]) == 0
    row = next(line for line in capsys.readouterr().out.splitlines() if "tiny" in line)
    assert "1 hidden (not in this copy)" in row


@pytest.fixture
def packaged(course, monkeypatch):
    """Pretend the course folder is the installed package (site-packages/quatlearn)."""
    from quatlearn.grading import sets

    monkeypatch.setattr(sets, "PACKAGE", course.resolve())
    return course


def test_exercise_notebook_refuses_to_write_into_the_package(packaged, capsys):
    target = packaged / "exercises" / "tiny" / "student.ipynb"
    assert main(["exercise", "notebook", "tiny"]) == 2
    err = capsys.readouterr().err
    assert "is inside the installed quatlearn package" in err
    assert "quatlearn exercise notebook tiny --out student.ipynb" in err
    assert not target.exists()
    (packaged / "elsewhere").mkdir()
    out = packaged.parent / f"{packaged.name}-notebook.ipynb"
    assert main(["exercise", "notebook", "tiny", "--out", str(out)]) == 0
    assert json.loads(out.read_text())["cells"]
    out.unlink()


@pytest.mark.parametrize("argv", [["exercise", "release", "site"],
                                  ["grade", "tiny", "exercises/tiny", "--out", "results"]])
def test_no_verb_writes_into_the_package(packaged, capsys, argv):
    (packaged / "exercises" / "tiny" / "other").mkdir()
    shutil.copy(TINY / "solution.py", packaged / "exercises" / "tiny" / "other" / "a.py")
    before = sorted(p.relative_to(packaged) for p in packaged.rglob("*"))
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "is inside the installed quatlearn package" in err and "Traceback" not in err
    assert sorted(p.relative_to(packaged) for p in packaged.rglob("*")) == before


def test_exercise_prepare_builds_the_cache_and_prints_its_path(course, capsys, monkeypatch):
    from quatlearn.grading import cache

    calls = []
    monkeypatch.setattr(cache, "prepare", lambda exercise_set: calls.append(exercise_set.name)
                        or course / "cache" / "tiny.json")
    assert main(["exercise", "prepare", "tiny"]) == 0
    assert capsys.readouterr().out.strip() == str(course / "cache" / "tiny.json")
    assert calls == ["tiny"]


def test_exercise_prepare_of_an_unknown_set_exits_2(course, capsys):
    assert main(["exercise", "prepare", "nope"]) == 2
    assert "unknown exercise set 'nope'" in capsys.readouterr().err
