"""The autograder: exercise sets, the sandboxed runner, checks, reports.

    from quatlearn.grading import Grader, Options, find_set
    with Grader(find_set("01-fundamentals"), Options(seed=1234)) as grader:
        result = grader.grade("alice.py")
    result.score, result.max_score

Flow (split by verb, as otter-grader is): ``assign`` finds sets and reads submissions,
``run`` executes a submission in a sandboxed child and brings its answers back as data,
``check`` scores them in this trusted process (``equivalence`` decides symbolic answers,
``feedback`` names classic mistakes), ``report`` writes Gradescope JSON and the
gradebook, ``grade`` ties them together for one file or a folder.
"""

from .assign import ExerciseSet, find_set, list_sets, load_submission
from .grade import Grader, Options
from .report import CheckResult, SubmissionResult

__all__ = [
           "CheckResult",
           "ExerciseSet",
           "Grader",
           "Options",
           "SubmissionResult",
           "find_set",
           "list_sets",
           "load_submission",
]
