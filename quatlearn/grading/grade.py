"""Grade submissions of one exercise set: one file, or a folder with parallel jobs.

    with Grader(find_set("01-fundamentals")) as grader:
        result = grader.grade("alice.py")                  # a SubmissionResult
        results = grader.grade_folder("submissions/", "out/")

The public checks and their reference answers are built once, in this (trusted) process;
the hidden checks are drawn per student from the course secret (``secret``), so each
student's hidden inputs are their own and the same on every resubmission. Each submission
runs in the sandbox (``run``); its answers come back as data and are scored here. Each job
slot has its own sandbox uid, its own zygote (a warm process that forks each submission's
child, see ``_spawn``) and its own equivalence worker, so a bad submission only ever costs
its own time limits.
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
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

from ..errors import GradingError
from . import _sandbox, cache, messages, report, scan, sets, submissions, variants
from ._spawn import FORK, Zygote
from .check import Context, ExpressionCheck
from .equivalence import Equivalence
from .report import CheckResult, SubmissionResult
from .run import OUTPUT_CAP, PRELOAD, Limits, child_env, run_submission
from .secret import Secret, course_secret
from .sets import ExerciseSet
from .submissions import Submission

__all__ = ["MIN_MEMORY_MB", "TIMEOUT_RANGE", "Grader", "Options", "draw_checks", "finish", "flag_other_variant",
           "memory_accepted", "timeout_accepted", "variant_values"]


#: the per-check time limits (s) a grading accepts
TIMEOUT_RANGE = (0.1, 3600.0)
#: the least memory limit (MB): a correct submission importing numpy needs about 150 MB of
#: address space in the sandboxed child, so below this every submission would fail to import
MIN_MEMORY_MB = 256


def timeout_accepted(seconds) -> bool:
    """Whether ``seconds`` is a number in :data:`TIMEOUT_RANGE` (NaN is not)."""
    low, high = TIMEOUT_RANGE
    return isinstance(seconds, (int, float)) and not isinstance(seconds, bool) and low <= seconds <= high


def memory_accepted(megabytes) -> bool:
    """Whether ``megabytes`` is a whole number of at least :data:`MIN_MEMORY_MB`."""
    return isinstance(megabytes, int) and not isinstance(megabytes, bool) and megabytes >= MIN_MEMORY_MB


@dataclass(frozen=True)
class Options:
    """How to grade: per-check time limit (s; None: the set's), memory limit (MB), whether
    hidden checks run, and the course secret they are drawn from (default:
    ``secret.course_secret()``). A limit outside :data:`TIMEOUT_RANGE` or below
    :data:`MIN_MEMORY_MB` is a ValueError, never replaced by a default."""

    timeout: float | None = None
    memory_mb: int = 2048
    hidden: bool = True
    secret: Secret = field(default_factory=course_secret)

    def __post_init__(self):
        if self.timeout is not None and not timeout_accepted(self.timeout):
            low, high = TIMEOUT_RANGE
            raise ValueError(f"timeout must be seconds per check from {low:g} to {high:g}; got {self.timeout!r}")
        if not memory_accepted(self.memory_mb):
            raise ValueError(f"memory_mb must be a whole number of MB, at least {MIN_MEMORY_MB} (the child "
                             f"needs about 150 MB to import numpy); got {self.memory_mb!r}")


class Grader:
    """Grades submissions of one set; thread-safe across ``jobs`` slots."""

    def __init__(self, exercise_set: ExerciseSet, options: Options | None = None, jobs: int = 1):
        self.set, self.options, self.jobs = exercise_set, options or Options(), max(1, jobs)
        self.limits = Limits(memory_mb=self.options.memory_mb,
                             timeout=exercise_set.timeout if self.options.timeout is None else self.options.timeout)
        self._workers = [Equivalence(memory_mb=self.options.memory_mb) for _ in range(self.jobs)]
        self.preload = tuple(dict.fromkeys(PRELOAD + exercise_set.preload))
        self._zygotes = [Zygote(self.preload, child_env(tempfile.gettempdir())) if FORK else None
                         for _ in range(self.jobs)]
        self._slots: queue.Queue[int] = queue.Queue()
        for slot in range(self.jobs):
            self._slots.put(slot)
        sets.protect(exercise_set)
        #: folders the children must not see (grade_folder adds the submissions folder)
        self.hidden_folders: tuple[str, ...] = ()

    @cached_property
    def public_checks(self) -> list:
        checks = self.set.public_checks()
        cache.apply(self.set, checks)  # reference trees: read from the cache, or built once
        return checks

    def checks(self, identity: str, submission: Submission | None = None) -> list:
        """Every check ``identity``'s submission gets: the public ones, their own numbers'
        (a set with variants) and their own hidden ones."""
        return draw_checks(self.set, self.public_checks, self.options, identity, submission)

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

    def grade(self, path: str | os.PathLike | Submission, name: str | None = None,
              identity: str | None = None) -> SubmissionResult:
        """Grade one submission (a path, or an already loaded Submission); ``identity`` (the
        student's id, default the submission's name) picks the hidden inputs."""
        slot = self._slots.get()
        try:
            return self._grade(path, name, identity, slot)
        finally:
            self._slots.put(slot)

    def _grade(self, path, name, identity, slot: int) -> SubmissionResult:
        started = time.monotonic()
        submission = path if isinstance(path, Submission) else submissions.load_submission(path, self.set.template)
        name = name or submission.name
        identity = identity or name
        checks = self.checks(identity, submission)
        result = SubmissionResult(name, self.set.name)
        if submission.problem:
            result.checks = [_failed(check, submission.problem) for check in checks]
            result.output = f"Could not grade this submission: {submission.problem}"
            result.seconds = time.monotonic() - started
            return result
        # expression checks first: the worker starts as soon as an answer needs it, and
        # imports sympy while the child runs the function checks
        order = sorted(range(len(checks)), key=lambda i: not isinstance(checks[i], ExpressionCheck))
        worker = self._workers[slot]

        def answered(index: int, reply) -> None:
            check = checks[order[index]]
            if isinstance(check, ExpressionCheck) and check.needs_worker(reply):
                worker.warm()

        outcome = run_submission(
            submission, [checks[i].request() for i in order], limits=self.limits,
            allow=self.set.allow, forbid=self.set.forbid, imports=self.set.imports, preload=self.preload, slot=slot,
            zygote=self._zygotes[slot], on_answer=answered, hide=self.hidden_folders,
        )
        context = Context(worker, self.limits, submission,
                          sample_seed=self.options.secret.seed("equivalence", self.set.name, identity))
        replies = dict(zip(order, outcome.replies))
        result.checks = [timed(check.score(replies[i], context), replies[i]) for i, check in enumerate(checks)]
        finish(result, checks, outcome, submission, self.set)
        flag_other_variant(result, checks, submission, self.set, self.options.secret, identity)
        result.seconds = time.monotonic() - started
        return result

    # -- a folder -----------------------------------------------------------------------------

    def grade_folder(self, folder, out_dir, progress: Callable[[SubmissionResult], None] | None = None
                     ) -> list[SubmissionResult]:
        """Grade every submission in ``folder`` with ``jobs`` in parallel; write a Gradescope
        ``results.json`` for each as ``out_dir/<report_name>.json`` (the name itself when it
        is plain, else a slug and a hash: ``submissions.report_name``) and
        ``out_dir/gradebook.csv``. Every listed name is graded or reported: clashing stems
        under distinct names, hidden names (``.x.py``) graded with a note saying so, links and
        special files as zero-score results with the reason; one failing submission (even
        its report file) never stops the batch."""
        found = submissions.list_submissions(folder)
        out_dir = Path(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        if _sandbox.is_root():  # earlier students' results: not for the sandbox uids
            out_dir.chmod(0o700)
        if _sandbox.mode() == "full":  # refuse to start, rather than fail every submission
            for slot in range(self.jobs):
                try:
                    _sandbox.slot_uid(slot)
                except _sandbox.SandboxError as error:
                    raise GradingError(str(error)) from None
        # classmates' files: the child sees only its own scratch copy (run.run_submission)
        self.hidden_folders = tuple(dict.fromkeys((*self.hidden_folders, os.path.abspath(folder))))
        _ = self.public_checks  # build the references once, before the threads start
        lock = threading.Lock()
        results: list[SubmissionResult] = []

        def one(item) -> None:
            name, path = item
            file_name = submissions.shown(path.name)
            try:
                result = self.grade(path, name)
                if submissions.hidden_name(path.name):  # after the score line, which stays first
                    first, _, rest = result.output.partition("\n")
                    note = (f"Note: the file name {file_name} is a hidden name (it starts with "
                            f"{path.name[0]!r}); it was graded like any other submission.")
                    result.output = "\n".join(part for part in (first, note, rest) if part)
                data = report.to_gradescope(result)
            except Exception as error:  # noqa: BLE001 — one broken submission never stops the rest
                result = SubmissionResult(name, self.set.name, grader_error=f"{type(error).__name__}: {error}",
                                          output=traceback.format_exc(limit=3))
                data = report.crash_result(name, self.set.name, f"The grader failed on this submission: {error}")
            data.setdefault("extra_data", {})["file"] = file_name
            try:
                report.write_json(str(out_dir / f"{submissions.report_name(name)}.json"), data)
            except (OSError, ValueError) as error:
                result.grader_error = result.grader_error or f"could not write its report: {error}"
                result.log.append(f"could not write the report of {name}: {error}")
            with lock:
                results.append(result)
            if progress:
                progress(result)

        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            list(pool.map(one, found.items()))
        report.write_gradebook(str(out_dir / "gradebook.csv"), results)
        return sorted(results, key=lambda r: r.submission)


def draw_checks(exercise_set: ExerciseSet, public: list, options: Options, identity: str,
                submission: Submission | None = None) -> list:
    """Every check ``identity``'s submission gets: ``public``; for a set with variants the
    checks of their own numbers (``variant_values``); and (unless ``options.hidden`` is
    off) their own hidden checks, drawn from the course secret."""
    checks = list(public)
    if exercise_set.has_variants:
        checks += exercise_set.variant_checks(variant_values(exercise_set, options.secret, identity, submission))
    if options.hidden:
        import numpy as np

        seed = options.secret.seed("hidden", exercise_set.name, identity)
        checks += exercise_set.hidden_checks(np.random.default_rng(seed))
    return sets.unique_names(checks, exercise_set.name)


def variant_values(exercise_set: ExerciseSet, secret: Secret, identity: str,
                   submission: Submission | None = None) -> dict:
    """The numbers a submission is graded on: ``identity``'s, drawn from the course secret —
    or, with no course secret (a student checking their own file), the numbers in the
    file's variant header."""
    found = variants.embedded(submission.source) if submission is not None else None
    if secret.is_default and found is not None:
        return found["values"]
    return exercise_set.variant_values(secret, identity)


def flag_other_variant(result: SubmissionResult, checks: list, submission: Submission,
                       exercise_set: ExerciseSet, secret: Secret, identity: str) -> None:
    """Flag for review a file released with another student's numbers: it was graded on
    ``identity``'s own numbers, and the instructor should look (not a silent zero)."""
    if not exercise_set.has_variants or secret.is_default:
        return
    found = variants.embedded(submission.source)
    if found is None or variants.same_values(found["values"], exercise_set.variant_values(secret, identity)):
        return
    note = ("Review: this file carries numbers released to another student, not your own; it was "
            "graded on your own numbers, and your instructor will look at it.")
    for index, check in enumerate(checks):
        if getattr(check, "variant", False):
            old = result.checks[index]
            result.checks[index] = replace(old, flags=(*old.flags, "variant-mismatch"),
                                           output=f"{old.output}\n{note}".strip())
    first, _, rest = result.output.partition("\n")
    result.output = "\n".join(part for part in (first, note, rest) if part)
    # who the numbers belong to is for the instructor only (extra_data's log, never the output)
    result.log.append(f"variant-mismatch: the file carries the numbers released to "
                      f"{found['student'] or 'an unnamed student'}; graded as {identity}")


def finish(result: SubmissionResult, checks: list, outcome, submission: Submission,
           exercise_set: ExerciseSet) -> None:
    """After scoring: withhold credit for reference code, write the summary, keep the run's
    output and details (also used by ``inprocess`` for trusted submissions)."""
    files = [("submission", submission.source),
             *((os.path.splitext(os.path.basename(name))[0], text) for name, text in submission.extra_files)]
    uses = scan.scan_files(files, exercise_set.allow, exercise_set.forbid, exercise_set.forbid_attributes)
    uses += scan.runtime_uses(outcome.violations)  # what the child's guard saw at run time
    _withhold_credit(result.checks, checks, uses)
    hidden = sum(c.hidden for c in result.checks)
    output_note = (f"Your program printed {outcome.output_bytes:,} bytes; only the start is shown."
                   if outcome.output_bytes > OUTPUT_CAP else "")
    result.output = messages.summary(
        exercise_set.name, result.score, result.max_score, hidden, import_error=outcome.import_error,
        events=outcome.events, notes=submission.notes,
        reference=", ".join(scan.outermost(u["name"] for u in uses)),
        allowed=", ".join(exercise_set.allow), output_note=output_note,
        killed=outcome.descendants_killed,
        inconclusive=any("inconclusive" in c.flags for c in result.checks))
    result.student_output = outcome.output
    result.sandbox = outcome.sandbox
    result.log = list(outcome.warnings)


def timed(result: CheckResult, reply) -> CheckResult:
    """``result`` with the run's facts about its request: the seconds the grader measured,
    and the ``"timeout"`` flag where the time limit stopped it."""
    flags = (*result.flags, "timeout") if reply.timed_out and "timeout" not in result.flags else result.flags
    return replace(result, seconds=reply.seconds, flags=flags)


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
        names = ", ".join(scan.outermost(u["name"] for u in mine))
        how = "imports" if any(u["how"] == "imports" for u in mine) else "uses"
        results[index] = CheckResult(
            old.name, 0.0, old.max_score,
            f"no credit: {how} quatlearn's reference code ({names}), which is not allowed "
            f"in this exercise (line {mine[0]['line']})",
            hidden=old.hidden, flags=(*old.flags, "reference-code"),
        )
