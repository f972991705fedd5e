"""``quatlearn grade SET SUBMISSION|DIR`` — grade one submission or a folder of them.

One submission (a file, or with ``--single`` a folder holding it): a table, or ``--json``
for Gradescope's ``results.json`` on stdout; notes for the instructor (the sandbox used,
what its user cannot read, the secret's origin) go to stderr and results.json's
``extra_data``, never to the student's summary.
A folder: ``--out OUTDIR`` gets ``<name>.json`` per submission and ``gradebook.csv``;
``--jobs N`` grades N at a time. Each ``<name>.json`` also keeps, in ``extra_data.record``,
the record ``quatlearn report`` reads (``grading/record.schema.json``).

Hidden checks are drawn per student from the course secret — ``QUATLEARN_GRADING_SEED``,
else the root-only file that ``QUATLEARN_GRADING_SEED_FILE`` names, else the documented
default (never a command-line option: command lines are world-readable) — and the student's
identity: ``--identity ID``, or the sorted user ids of a Gradescope ``submission_metadata.json``
(``--metadata FILE``; a group submission is one identity), else the submission's name. A copy
of a set without its hidden checks (``hidden.py``; a student's or the installed package's
copy) cannot grade as asked: ``grade`` says so in its first line and exits 2, unless
``--public-only`` asks for the public checks only, which it then says in its first line and
in the report. Exit 0 whenever grading completed, whatever the scores; 2 when the grader
could not grade as asked (unknown set, unreadable submission or metadata, hidden checks
unavailable, bad arguments).
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from ..errors import GradingError
from ..grading import report, secret, submissions
from ..grading.grade import Grader, Options
from ..grading.export import IDENTITY_FIELDS
from ._grading import add_limits, find_set, instructor_log, name_column, outside_package, show
from ._paths import folder_problem


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("grade", help="Grade a submission, or a folder of them.")
    parser.add_argument("set", metavar="SET", help="a set name under ./exercises, or a set folder")
    parser.add_argument("submission", metavar="SUBMISSION",
                        help="a .py or .ipynb file, a submission folder, or a folder of submissions")
    parser.add_argument("--json", action="store_true", help="print Gradescope results.json to stdout")
    parser.add_argument("--out", metavar="OUTDIR", help="where a folder's results go")
    parser.add_argument("--single", action="store_true",
                        help="SUBMISSION is one submission even if it is a folder (Gradescope)")
    parser.add_argument("--jobs", type=int, default=1, metavar="N", help="submissions graded at once")
    parser.add_argument("--public-only", action="store_true",
                        help="grade the public checks only (needed where the set has no hidden.py)")
    who = parser.add_mutually_exclusive_group()
    who.add_argument("--identity", metavar="ID",
                     help="the student's id, which picks their hidden inputs (default: the submission's name)")
    who.add_argument("--metadata", metavar="FILE",
                     help="Gradescope's submission_metadata.json: the identity is its users' sorted ids")
    parser.add_argument("--identity-field", choices=IDENTITY_FIELDS, default="id",
                        help="with --metadata: which field of each Gradescope user is their id (default "
                             "id, Gradescope's own; email or sid to match a roster of those)")
    add_limits(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    console, errors = Console(soft_wrap=True), Console(stderr=True, soft_wrap=True)
    exercise_set = find_set(args.set, errors)
    if exercise_set is None:
        return 2
    scope = _scope(exercise_set, args.public_only)
    if scope is None:
        errors.print(f"[bold red]error:[/] hidden checks are not available: this copy of set "
                     f"{escape(exercise_set.name)} ({escape(str(exercise_set.path))}) has no hidden.py, "
                     "so grading it would run the public checks only. Grade with the instructor's copy "
                     "of the set, or pass --public-only to grade the public checks and say so.",
                     highlight=False)
        return 2
    if scope:
        errors.print(f"[yellow]note:[/] {escape(scope)}", highlight=False)
    if args.jobs < 1:
        errors.print(f"[bold red]error:[/] --jobs {args.jobs}: expected a whole number of at least 1",
                     highlight=False)
        return 2
    target = Path(args.submission)
    if not target.exists():
        errors.print(f"[bold red]error:[/] no such submission: {escape(str(target))}", highlight=False)
        return 2
    folder = target.is_dir() and not args.single and not _is_one_submission(target, exercise_set)
    if folder and not args.out:
        errors.print("[bold red]error:[/] grading a folder needs --out OUTDIR", highlight=False)
        return 2
    if folder and (args.identity or args.metadata):
        errors.print("[bold red]error:[/] --identity and --metadata name one student; a folder's "
                     "submissions are each identified by their name", highlight=False)
        return 2
    if args.out and not outside_package(args.out, "results", "pass --out a folder of your own, "
                                        "e.g. --out results", errors):
        return 2
    if args.out and not folder:  # never a one-row gradebook.csv over the class's
        errors.print(f"[bold red]error:[/] --out is where a folder's results go, and {escape(str(target))} "
                     "is one submission: its result is printed here (--json prints Gradescope's "
                     "results.json); leave out --out", highlight=False)
        return 2
    problem = folder_problem(args.out) if folder else None
    if problem:
        errors.print(f"[bold red]error:[/] --out {escape(args.out)}: cannot write the results there: "
                     f"{escape(problem)}", highlight=False)
        return 2
    try:
        identity = (args.identity if args.identity
                    else _identity(args.metadata, args.identity_field) if args.metadata else None)
        if identity is not None and not identity.strip():
            raise GradingError("--identity: expected a student's id, got an empty text")
        course = secret.course_secret()
        options = Options(timeout=args.timeout, memory_mb=args.memory, secret=course, hidden=not scope)
        with Grader(exercise_set, options, jobs=args.jobs if folder else 1) as grader:
            if folder:
                return _grade_folder(grader, target, Path(args.out), console, errors, course, scope)
            result = grader.grade(target, identity=identity)
    except GradingError as error:
        errors.print(f"[bold red]error:[/] {escape(str(error))}", highlight=False)
        return 2
    if scope:
        result.output = f"{scope}\n{result.output}"
    instructor_log(result, errors)
    if args.json:
        print(json.dumps(_document(result, scope, identity or result.submission), indent=2))
    else:
        show(result, console)
    if not scope:
        _seed_note(course, errors)
    return 0


def _scope(exercise_set, public_only: bool) -> str | None:
    """"" for a full grading; the first-line note for a public-only one; None when hidden
    checks are not available and --public-only was not given."""
    if not exercise_set.has_hidden:
        if not public_only:
            return None
        return (f"Public checks only: this copy of set {exercise_set.name} has no hidden checks "
                f"({exercise_set.hidden_count} run when your instructor grades); no hidden inputs "
                "were drawn.")
    if public_only:
        return (f"Public checks only (--public-only): the {exercise_set.hidden_count} hidden checks of "
                f"set {exercise_set.name} were not run; no hidden inputs were drawn.")
    return ""


def _document(result, scope: str, identity: str) -> dict:
    """results.json, with what the instructor needs to reproduce it in ``extra_data``."""
    data = report.to_gradescope(result)
    data["extra_data"]["hidden_checks"] = "not run: " + scope if scope else "run"
    if not scope:
        data["extra_data"]["identity"] = identity
    return data


def _identity(path: str, field: str = "id") -> str:
    """The identity of a Gradescope submission: its users' ``field`` (id, email or sid),
    sorted, joined by "+"."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as error:
        raise GradingError(f"--metadata {path}: cannot read it ({error.strerror or error})") from None
    except ValueError as error:
        raise GradingError(f"--metadata {path}: not valid JSON ({error})") from None
    users = data.get("users") if isinstance(data, dict) else None
    ids = [user.get(field) for user in users] if isinstance(users, list) and all(
        isinstance(user, dict) for user in users) else None
    if not ids or any(isinstance(i, bool) or not isinstance(i, (int, str)) or str(i).strip() == ""
                      for i in ids):
        raise GradingError(f"--metadata {path}: expected Gradescope's submission_metadata.json with a "
                           f'"users" list whose entries each have an "{field}"')
    return "+".join(sorted(str(i).strip() for i in ids))


def _is_one_submission(folder: Path, exercise_set) -> bool:
    """A folder holding the set's template file (or one .py/.ipynb) is one submission."""
    stem = Path(exercise_set.template).stem
    return (folder / f"{stem}.py").is_file() or (folder / f"{stem}.ipynb").is_file()


def _grade_folder(grader: Grader, folder: Path, out: Path, console: Console, errors: Console,
                  course: secret.Secret, scope: str) -> int:
    found = submissions.list_submissions(folder)
    columns = (TextColumn("grading"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as progress:
        task = progress.add_task("grading", total=len(found))
        results = grader.grade_folder(folder, out, progress=lambda _: progress.advance(task))
    for result in results:  # each report says what was graded, and keeps the class report's record
        path = out / f"{submissions.report_name(result.submission)}.json"
        if not path.is_file():  # its report could not be written (grade_folder logged why)
            continue
        data = json.loads(path.read_text(encoding="utf-8"))
        if scope:
            data["output"] = f"{scope}\n{data.get('output', '')}".strip()
            data.setdefault("extra_data", {})["hidden_checks"] = "not run: " + scope
        graded = found.get(result.submission)
        data.setdefault("extra_data", {})["record"] = report.to_record(
            result, os.fsdecode(graded.absolute()) if graded else None)
        report.write_json(str(path), data)
    table = Table(title=f"{grader.set.name}: {len(results)} submissions")
    name_column(table, "submission", [result.submission for result in results])
    table.add_column("score", no_wrap=True)
    table.add_column("flags")
    for result in results:
        flags = " ".join(result.flags) or ("grader error" if result.grader_error else "")
        table.add_row(escape(result.submission), f"{result.score:g} / {result.max_score:g}", flags)
    console.print(table)
    console.print(f"results in {out}/ (one .json per submission, gradebook.csv)")
    if results and results[0].sandbox:
        errors.print(f"[dim]grader log:[/] {escape(results[0].sandbox)}", highlight=False)
    if not scope:
        _seed_note(course, errors)
    return 0


def _seed_note(course: secret.Secret, errors: Console) -> None:
    if course.is_default:
        errors.print("[yellow]note:[/] hidden checks were drawn from the documented default secret; "
                     f"set {secret.SEED_ENV} (or {secret.FILE_ENV}) for real grading", highlight=False)
