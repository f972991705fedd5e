"""Grading results as records, and their exports: Gradescope ``results.json``, gradebook CSV.

    result = SubmissionResult("alice", "01-fundamentals", checks=[CheckResult(...)])
    data = to_gradescope(result)      # validated against GRADESCOPE_SCHEMA
    write_gradebook(path, [result])

The schema follows Gradescope's autograder specification (top-level ``score``,
``execution_time``, ``output``, ``visibility``, ``stdout_visibility``, ``extra_data``,
``tests[]`` with ``name``, ``score``, ``max_score``, ``status``, ``output``, ``visibility``,
``tags``, ``number``, ``extra_data``).

Names and text in them come from students. ``gradebook.csv`` is written as UTF-8 (a name
that is not valid Unicode arrives as backslash escapes, ``submissions.shown``); a cell that
begins with ``=``, ``+``, ``-``, ``@``, a tab or a carriage return gets the standard
formula-injection escape, a leading single quote (``'=2+5``), so that a spreadsheet shows it as
text instead of running it; the JSON reports keep the name as it is.

``to_record`` is the machine-readable record of one graded submission, for the class report
(``classreport``): per check its points, whether it is hidden, the mistake recognised, the
inconclusive, time-out and reference-code flags and its time; ``record.schema.json`` (next
to this module) is its JSON Schema, ``validate_record`` checks a record against it.
"""

from __future__ import annotations

import csv
import json
import os
import tempfile
from dataclasses import dataclass, field
from functools import lru_cache

from . import messages

__all__ = [
    "GRADESCOPE_SCHEMA",
    "RECORD_VERSION",
    "CheckResult",
    "SubmissionResult",
    "crash_result",
    "escape_cell",
    "record_schema",
    "timed_out",
    "to_gradescope",
    "to_record",
    "validate_gradescope",
    "validate_record",
    "write_gradebook",
    "write_json",
]

_VISIBILITY = ["hidden", "after_due_date", "after_published", "visible"]

GRADESCOPE_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "Gradescope autograder results.json",
    "type": "object",
    "properties": {
        "score": {"type": "number"},
        "execution_time": {"type": "number", "minimum": 0},
        "output": {"type": "string"},
        "output_format": {"enum": ["text", "html", "simple_format", "md", "ansi"]},
        "visibility": {"enum": _VISIBILITY},
        "stdout_visibility": {"enum": _VISIBILITY},
        "extra_data": {"type": "object"},
        "tests": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "name": {"type": "string"},
                    "score": {"type": "number", "minimum": 0},
                    "max_score": {"type": "number", "minimum": 0},
                    "status": {"enum": ["passed", "failed"]},
                    "output": {"type": "string"},
                    "output_format": {"enum": ["text", "html", "simple_format", "md", "ansi"]},
                    "visibility": {"enum": _VISIBILITY},
                    "number": {"type": "string"},
                    "tags": {"type": "array", "items": {"type": "string"}},
                    "extra_data": {"type": "object"},
                },
                "required": ["name", "score", "max_score", "status", "output", "visibility"],
                "additionalProperties": False,
            },
        },
    },
    "required": ["score", "tests"],
    "additionalProperties": False,
}


@dataclass
class CheckResult:
    """One scored check (one ``tests[]`` entry)."""

    name: str
    score: float
    max_score: float
    output: str = ""
    hidden: bool = False
    #: "equivalent" checks that could not be decided, reference imports, grader trouble
    flags: tuple[str, ...] = ()
    #: the classic mistake recognised, if any (e.g. "swapped-product")
    mistake: str = ""
    #: wall-clock seconds the check took, where the grader measured it (else None)
    seconds: float | None = None

    @property
    def passed(self) -> bool:
        return self.score >= self.max_score - 1e-9


@dataclass
class SubmissionResult:
    """Every check of one submission, plus what happened while running it."""

    submission: str
    set_name: str
    checks: list[CheckResult] = field(default_factory=list)
    output: str = ""
    student_output: str = ""
    seconds: float = 0.0
    sandbox: str = ""
    #: notes for the instructor's log (the sandbox environment), never the student's summary
    log: list[str] = field(default_factory=list)
    #: set when the grader could not run this submission at all (not the student's fault)
    grader_error: str = ""

    @property
    def score(self) -> float:
        return round(sum(c.score for c in self.checks), 4)

    @property
    def max_score(self) -> float:
        return round(sum(c.max_score for c in self.checks), 4)

    @property
    def flags(self) -> tuple[str, ...]:
        return tuple(sorted({flag for c in self.checks for flag in c.flags}))

    def public(self) -> list[CheckResult]:
        return [c for c in self.checks if not c.hidden]


#: visibilities that keep a hidden check from the student until grades are released
WITHHELD = ("hidden", "after_due_date", "after_published")
#: lines of the summary (``messages.summary``) that say nothing about hidden checks: a
#: submission that could not be read or imported (before any check ran), notebook notes and
#: the static scan for reference code
_PUBLIC_LINES = ("Could not grade this submission", "Your file could not be imported", "- notebook:",
                 "Uses quatlearn's reference code", "Review: this file carries numbers")


def to_gradescope(result: SubmissionResult, *, hidden_visibility: str = "after_published") -> dict:
    """The Gradescope ``results.json`` document for ``result`` (validated).

    Hidden checks are hidden until the instructor publishes the grades (Gradescope's
    ``after_published``; ``hidden_visibility`` may choose ``after_due_date`` or ``hidden``,
    never ``visible``): their names, outputs (inputs, time-outs) and points. Gradescope then
    also hides the total ``score`` (it shows a student their total only when no test of the
    submission is hidden), but the top-level ``output`` is always visible: with hidden
    checks it states the public score only, with the lines of the summary that carry nothing
    about hidden checks, while the whole summary (the total, every event) and the student's
    printed output (which may show hidden inputs) go with the last hidden check.
    """
    if hidden_visibility not in WITHHELD:
        raise ValueError(f"hidden_visibility must be one of {', '.join(WITHHELD)}, got {hidden_visibility!r}")
    tests = []
    for number, check in enumerate(result.checks, 1):
        entry = {
            "name": check.name,
            "number": str(number),
            "score": round(check.score, 4),
            "max_score": round(check.max_score, 4),
            "status": "passed" if check.passed else "failed",
            "output": check.output,
            "visibility": hidden_visibility if check.hidden else "visible",
            "tags": ["hidden" if check.hidden else "public", *check.flags],
        }
        if check.mistake:
            entry["extra_data"] = {"mistake": check.mistake}
        tests.append(entry)
    whole = result.output
    if result.student_output:
        whole += "\n\n" + messages.printed_section(result.student_output)
    hidden = [entry for entry, check in zip(tests, result.checks) if check.hidden]
    if hidden:
        public = result.public()
        score = round(sum(c.score for c in public), 4)
        most = round(sum(c.max_score for c in public), 4)
        lines = [f"public checks: {score:g} / {most:g}; hidden checks are shown when grades are published"]
        lines += [line for line in result.output.splitlines() if line.startswith(_PUBLIC_LINES)]
        output = "\n".join(lines)
        last = hidden[-1]
        last["output"] = (last["output"] + "\n\n" if last["output"] else "") + (
            "The whole submission (shown when grades are published):\n" + whole.strip())
    else:
        output = whole
    data = {
        "score": result.score,
        "execution_time": round(result.seconds, 3),
        "output": output.strip(),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "extra_data": {"set": result.set_name, "submission": result.submission,
                       "max_score": result.max_score, "flags": list(result.flags),
                       "sandbox": result.sandbox, "log": list(result.log)},
        "tests": tests,
    }
    validate_gradescope(data)
    return data


def validate_gradescope(data: dict) -> None:
    """Raise ``jsonschema.ValidationError`` if ``data`` breaks the schema (skipped, with the
    structural checks below still made, where jsonschema is not installed)."""
    try:
        import jsonschema
    except ImportError:
        if not isinstance(data.get("score"), (int, float)) or not isinstance(data.get("tests"), list):
            raise ValueError("results.json needs a numeric 'score' and a 'tests' list") from None
        return
    _check(data, _validator("gradescope"))


def crash_result(submission: str, set_name: str, message: str) -> dict:
    """A results.json for a submission the grader could not grade at all (always valid)."""
    data = {"score": 0.0, "output": message, "visibility": "visible", "tests": [],
            "extra_data": {"set": set_name, "submission": submission, "flags": ["grader-error"]}}
    validate_gradescope(data)
    return data


def write_json(path: str, data: dict) -> None:
    """Write ``data`` to ``path`` atomically (a reader never sees half a file), readable by
    its owner only (mode 0600: a student's results are nobody else's)."""
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=directory, prefix=".results-", suffix=".json")
    try:
        if hasattr(os, "fchmod"):  # not on Windows before Python 3.13
            os.fchmod(handle, 0o600)
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            json.dump(data, out, indent=2)
            out.write("\n")
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)  # no half-written file left behind
        raise


def write_gradebook(path: str, results: list[SubmissionResult]) -> None:
    """``gradebook.csv``: one row per submission, a column per check, sorted by name."""
    names: list[str] = []
    for result in results:
        for check in result.checks:
            if check.name not in names:
                names.append(check.name)
    rows = [["submission", "score", "max_score", "percent", "flags", *map(escape_cell, names)]]
    for result in sorted(results, key=lambda r: r.submission):
        by_name = {c.name: c.score for c in result.checks}
        percent = 100 * result.score / result.max_score if result.max_score else 0.0
        flags = " ".join(result.flags) or ("grader-error" if result.grader_error else "")
        rows.append([escape_cell(result.submission), f"{result.score:g}", f"{result.max_score:g}",
                     f"{percent:.1f}", escape_cell(flags), *(f"{by_name.get(n, 0):g}" for n in names)])
    directory = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=directory, prefix=".gradebook-", suffix=".csv")
    try:
        with os.fdopen(handle, "w", newline="", encoding="utf-8", errors="backslashreplace") as out:
            csv.writer(out).writerows(rows)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


#: what a spreadsheet reads as the start of a formula (OWASP's CSV-injection list)
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def escape_cell(text: str) -> str:
    """A text cell of a gradebook: a leading quote before a formula start (see the module
    docstring)."""
    text = str(text)
    return "'" + text if text.startswith(_FORMULA_START) else text


# -- the record of a graded submission, for the class report ---------------------------------

#: the version of the record format (``record.schema.json``'s ``version``)
RECORD_VERSION = 1
def timed_out(check: CheckResult) -> bool:
    """Whether the time limit stopped ``check`` (or the import it waited for): the grader
    flags it ``"timeout"``."""
    return "timeout" in check.flags


def to_record(result: SubmissionResult, path: str | None) -> dict:
    """The record of ``result`` (``record.schema.json``); ``path`` is the submission graded
    (absolute), or None when unknown."""
    return {
        "version": RECORD_VERSION,
        "set": result.set_name,
        "submission": result.submission,
        "path": path,
        "score": result.score,
        "max_score": result.max_score,
        "seconds": round(result.seconds, 3),
        "grader_error": result.grader_error,
        "checks": [{
            "name": check.name,
            "score": round(check.score, 4),
            "max_score": round(check.max_score, 4),
            "hidden": check.hidden,
            "mistake": check.mistake or None,
            "inconclusive": "inconclusive" in check.flags,
            "timed_out": timed_out(check),
            "reference_code": "reference-code" in check.flags,
            "seconds": None if check.seconds is None else round(check.seconds, 3),
        } for check in result.checks],
    }


def record_schema() -> dict:
    """The JSON Schema of a record (``record.schema.json``, shipped with the package)."""
    from importlib.resources import files

    return json.loads(files(__package__).joinpath("record.schema.json").read_text(encoding="utf-8"))


def validate_record(data) -> None:
    """Raise ``jsonschema.ValidationError`` if ``data`` is not a record (needs jsonschema)."""
    _check(data, _validator("record"))


@lru_cache(maxsize=None)
def _validator(kind: str):
    """A Draft 2020-12 validator of ``kind`` ("gradescope" or "record"), its schema checked once
    (``jsonschema.validate`` re-checks the schema on every call: 50 ms a record)."""
    import jsonschema

    schema = GRADESCOPE_SCHEMA if kind == "gradescope" else record_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def _check(data, validator) -> None:
    """Raise the error ``jsonschema.validate`` would raise (the best match), if any."""
    from jsonschema.exceptions import best_match

    error = best_match(validator.iter_errors(data))
    if error is not None:
        raise error
