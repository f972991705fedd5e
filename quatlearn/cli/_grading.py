"""Shared pieces of the grading verbs (check, grade, exercise, autograder): options, set
lookup with a clear error, and the rich rendering of a result."""

from __future__ import annotations

import argparse
import math
import os

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from ..errors import GradingError, UnknownNameError
from ..grading import messages, sets
from ..grading.grade import MIN_MEMORY_MB, TIMEOUT_RANGE, memory_accepted, timeout_accepted
from ..grading.report import SubmissionResult


def _timeout(text: str) -> float:
    try:
        seconds = float(text)
    except ValueError:
        seconds = math.nan
    if not timeout_accepted(seconds):
        low, high = TIMEOUT_RANGE
        raise argparse.ArgumentTypeError(f"expected seconds per check from {low:g} to {high:g}; got {text!r}")
    return seconds


def _memory(text: str) -> int:
    try:
        megabytes = int(text)
    except ValueError:
        megabytes = -1
    if not memory_accepted(megabytes):
        raise argparse.ArgumentTypeError(
            f"expected a whole number of MB, at least {MIN_MEMORY_MB} (the child needs about 150 MB "
            f"to import numpy); got {text!r}")
    return megabytes


def add_limits(parser: argparse.ArgumentParser) -> None:
    """``--timeout S`` and ``--memory MB``, each refused (exit 2) outside its range."""
    parser.add_argument("--timeout", type=_timeout, metavar="S",
                        help="seconds per check (default: the set's, usually 3)")
    parser.add_argument("--memory", type=_memory, default=2048, metavar="MB",
                        help=f"memory limit of the submission's process (default 2048, at least {MIN_MEMORY_MB})")


def find_set(name: str, errors: Console):
    """The set, or None after printing why (the caller exits 2)."""
    try:
        return sets.find_set(name)
    except (UnknownNameError, GradingError) as error:
        errors.print(f"[bold red]error:[/] {escape(str(error))}", highlight=False)
        return None


def outside_package(path: str | os.PathLike, what: str, instead: str, errors: Console) -> bool:
    """False after saying why, when ``path`` lies inside the installed quatlearn package:
    no verb writes a user's files (notebooks, sets, reports) there."""
    if not sets.inside_package(path):
        return True
    errors.print(f"[bold red]error:[/] {escape(str(path))} is inside the installed quatlearn package "
                 f"({escape(str(sets.PACKAGE))}), which quatlearn never writes {what} into; "
                 f"{instead}", highlight=False)
    return False


def name_column(table: Table, header: str, names) -> None:
    """A column of names users type (sets, submissions): never cut to ``02-product-matr…``
    nor wrapped, however narrow the terminal; the other columns wrap instead."""
    table.add_column(header, no_wrap=True, overflow="fold",
                     min_width=max([len(header), *(len(str(n)) for n in names)]))


def imports_note(exercise_set) -> str:
    """What a submission of ``exercise_set`` may import, said before any check runs."""
    modules = ", ".join(exercise_set.imports) or "none"
    quatlearn = ", ".join(exercise_set.allow) or "none"
    return (f"Set {exercise_set.name} allows these imports: {modules}; quatlearn modules: {quatlearn}; "
            "and your own helper modules next to your file. Any other import fails here exactly "
            "as it will when graded.")


def instructor_log(result: SubmissionResult, errors: Console) -> None:
    """The sandbox notes of a result (which isolation applied, what the sandbox user cannot
    read): for the instructor's log on stderr, never the student's summary."""
    for line in ([result.sandbox] if result.sandbox else []) + list(result.log):
        errors.print(f"[dim]grader log:[/] {escape(line)}", highlight=False)


def show(result: SubmissionResult, console: Console, *, public_only: bool = False) -> None:
    """A table of checks with their points and messages, then the summary."""
    table = Table(title=f"{result.submission} — {result.set_name}", show_lines=True)
    for column, justify in (("check", "left"), ("points", "right"), ("", "left")):
        table.add_column(column, justify=justify, overflow="fold")
    for check in result.checks:
        if public_only and check.hidden:
            continue
        mark = "[green]✓[/]" if check.passed else "[red]✗[/]"
        name = f"{mark} {escape(check.name)}" + (" [dim](hidden)[/]" if check.hidden else "")
        table.add_row(name, f"{check.score:g} / {check.max_score:g}", escape(check.output))
    console.print(table)
    console.print(result.output, highlight=False, markup=False)
    if result.student_output.strip():
        console.print(messages.printed_section(result.student_output[:2000]), highlight=False,
                      markup=False)
