"""Grade submissions of one exercise set: one file, or a folder with parallel jobs.

    with Grader(find_set("01-fundamentals"), Options(seed=1234)) as grader:
        result = grader.grade("alice.py")                  # a SubmissionResult
        results = grader.grade_folder("submissions/", "out/", jobs=2)

The checks and their reference answers are built once, in this (trusted) process. Each
submission runs in the sandbox (``run.py``); its answers come back as data and are scored
here. Each job slot has its own sandbox uid, its own zygote (a warm process that forks
each submission's child, see ``_spawn``) and its own equivalence worker, so a bad
submission only ever costs its own time limits.
"""

from __future__ import annotations

import os
import queue
import tempfile
import threading
import time
import traceback
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from . import assign, report
from ._spawn import FORK, Zygote
from .assign import ExerciseSet
from .check import Context
from .equivalence import Equivalence
from .report import CheckResult, SubmissionResult
from .run import OUTPUT_CAP, PRELOAD, Limits, Submission, child_env, run_submission

__all__ = ["Grader", "Options"]


@dataclass(frozen=True)
class Options:
    """How to grade: per-check time limit (s), memory limit (MB), hidden-check seed."""

    timeout: float | None = None
    memory_mb: int = 2048
    seed: int = assign.DEFAULT_SEED
    hidden: bool = True


class Grader:
    """Grades submissions of one set; thread-safe across ``jobs`` slots."""

    def __init__(self, exercise_set: ExerciseSet, options: Options = Options(), jobs: int = 1):
        self.set, self.options, self.jobs = exercise_set, options, max(1, jobs)
        self.limits = Limits(memory_mb=options.memory_mb,
                             timeout=options.timeout or exercise_set.timeout)
        self._workers = [Equivalence(memory_mb=options.memory_mb, seed=options.seed)
                         for _ in range(self.jobs)]
        self.preload = PRELOAD + exercise_set.allow
        self._zygotes = [Zygote(self.preload, child_env(tempfile.gettempdir())) if FORK else None
                         for _ in range(self.jobs)]
        self._slots: queue.Queue[int] = queue.Queue()
        for slot in range(self.jobs):
            self._slots.put(slot)
        assign.protect(exercise_set)

    @cached_property
    def checks(self) -> list:
        return self.set.checks(self.options.seed, hidden=self.options.hidden)

    def __enter__(self) -> Grader:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        for worker in self._workers:
            worker.close()
        for zygote in self._zygotes:
            if zygote is not None:
                zygote.close()

    # -- one submission -------------------------------------------------------------------

    def grade(self, path: str | os.PathLike | Submission, name: str | None = None) -> SubmissionResult:
        """Grade one submission (a path, or an already loaded Submission)."""
        slot = self._slots.get()
        try:
            return self._grade(path, name, slot)
        finally:
            self._slots.put(slot)

    def _grade(self, path, name, slot: int) -> SubmissionResult:
        started = time.monotonic()
        submission = path if isinstance(path, Submission) else assign.load_submission(path, self.set.template)
        name = name or submission.name
        checks = self.checks
        result = SubmissionResult(name, self.set.name)
        if submission.problem:
            result.checks = [_failed(check, submission.problem) for check in checks]
            result.output = f"Could not grade this submission: {submission.problem}"
            result.seconds = time.monotonic() - started
            return result
        outcome = run_submission(
            submission, [check.request() for check in checks], limits=self.limits,
            allow=self.set.allow, forbid=self.set.forbid, preload=self.preload, slot=slot,
            zygote=self._zygotes[slot],
        )
        context = Context(self._workers[slot], self.limits, submission)
        result.checks = [check.score(reply, context) for check, reply in zip(checks, outcome.replies)]
        uses = assign.scan_reference_use(submission.source, self.set.allow, self.set.forbid,
                                         self.set.forbid_attributes)
        _withhold_credit(result.checks, checks, uses)
        result.output = _summary(self.set, result, outcome, uses, submission)
        result.student_output = outcome.output
        result.sandbox = outcome.sandbox
        result.seconds = time.monotonic() - started
        return result

    # -- a folder -----------------------------------------------------------------------------

    def grade_folder(self, folder, out_dir, progress: Callable[[SubmissionResult], None] | None = None
                     ) -> list[SubmissionResult]:
        """Grade every submission in ``folder`` with ``jobs`` in parallel; write
        ``out_dir/<name>.json`` (Gradescope format) for each and ``out_dir/gradebook.csv``."""
        submissions = assign.list_submissions(folder)
        out_dir = Path(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        _ = self.checks  # build the references once, before the threads start
        lock = threading.Lock()
        results: list[SubmissionResult] = []

        def one(item) -> None:
            name, path = item
            try:
                result = self.grade(path, name)
                data = report.to_gradescope(result)
            except Exception as error:  # noqa: BLE001 — one broken submission never stops the rest
                result = SubmissionResult(name, self.set.name, grader_error=f"{type(error).__name__}: {error}",
                                          output=traceback.format_exc(limit=3))
                data = report.crash_result(name, self.set.name, f"The grader failed on this submission: {error}")
            report.write_json(str(out_dir / f"{name}.json"), data)
            with lock:
                results.append(result)
            if progress:
                progress(result)

        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            list(pool.map(one, submissions.items()))
        report.write_gradebook(str(out_dir / "gradebook.csv"), results)
        return sorted(results, key=lambda r: r.submission)


def _failed(check, message: str) -> CheckResult:
    return CheckResult(check.name, 0.0, check.points, message, hidden=check.hidden)


def _withhold_credit(results: list[CheckResult], checks: list, uses: list[dict]) -> None:
    """No credit for answers that use quatlearn's reference code (all, for module-level use)."""
    if not uses:
        return
    everywhere = [u for u in uses if u["function"] is None]
    for index, check in enumerate(checks):
        mine = everywhere or [u for u in uses if u["function"] == check.answer]
        if not mine:
            continue
        old = results[index]
        names = ", ".join(_outermost(u["name"] for u in mine))
        how = "imports" if any(u["how"] == "imports" for u in mine) else "uses"
        results[index] = CheckResult(
            old.name, 0.0, old.max_score,
            f"no credit: {how} quatlearn's reference code ({names}), which is not allowed "
            f"in this exercise (line {mine[0]['line']})",
            hidden=old.hidden, flags=(*old.flags, "reference-code"),
        )


def _outermost(names) -> list[str]:
    """``quatlearn.scalar`` for ``{quatlearn.scalar, quatlearn.scalar.multiply}``."""
    names = set(names)
    return sorted(n for n in names if not any(n.startswith(other + ".") for other in names))


def _summary(exercise_set: ExerciseSet, result: SubmissionResult, outcome, uses, submission) -> str:
    hidden = [c for c in result.checks if c.hidden]
    lines = [f"{exercise_set.name}: {result.score:g} / {result.max_score:g} points"
             + (f" ({len(hidden)} hidden check{'' if len(hidden) == 1 else 's'})" if hidden else "")]
    if outcome.import_error:
        lines.append(f"Your file could not be imported: {outcome.import_error}")
    lines += [f"- {event}" for event in outcome.events]
    if uses:
        allowed = ", ".join(exercise_set.allow) or "none"
        lines.append("Uses quatlearn's reference code, which earns no credit in this exercise "
                     f"(allowed quatlearn modules: {allowed}): "
                     + ", ".join(_outermost(u["name"] for u in uses)))
    if outcome.output_bytes > OUTPUT_CAP:
        lines.append(f"Your program printed {outcome.output_bytes:,} bytes; only the start is shown.")
    if outcome.descendants_killed:
        lines.append(f"{outcome.descendants_killed} leftover processes were killed after grading.")
    if any("inconclusive" in c.flags for c in result.checks):
        lines.append("Some answers could not be decided automatically and are flagged for review.")
    lines.append(outcome.sandbox)
    lines += [f"note: {warning}" for warning in outcome.warnings]
    return "\n".join(lines)
