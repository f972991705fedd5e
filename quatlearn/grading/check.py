"""Checks: what to ask a submission, and how to score its answers (trusted process only).

Two kinds, as the exercises mix them:

* ``FunctionCheck`` calls a student function on cases (random, identity, 180° turns,
  non-unit quaternions, batches) and compares with quatlearn's reference the way its
  ``compare`` says (``compare.Rotation``, ``Angles`` or ``Exact``), after checking the type
  and shape of what came back;
* ``ExpressionCheck`` reads a module-level sympy answer and asks the equivalence checker
  whether it equals the derivation's result on the declared domain.

Each check has points and earns them in proportion to the cases it passes; when it fails,
its ``mistakes`` are tried so that the message can name the misconception — a mistake is
named only when its model reproduces the answer on every case, right and wrong alike::

    FunctionCheck("multiply — the identities of slide 4", "multiply", scalar.multiply,
                  cases=[Case(((0, 1, 0, 0), (0, 0, 1, 0)), "i j = k")], compare=Exact(),
                  points=2, returns="a tuple (w, x, y, z)",
                  mistakes=(feedback.swapped_product(scalar.multiply),))

When no model matches, the student sees the failing input, their value and the expected
value in full (``messages.show``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

from . import _wire, exprtree, messages
from .compare import Comparison, Exact
from .equivalence import EQUIVALENT, INCONCLUSIVE, Domain, Equivalence, structural
from .feedback import Mistake
from .messages import describe, show
from .report import CheckResult
from .run import Limits, Reply, Request
from .submissions import Submission

__all__ = ["Case", "Check", "Context", "ExpressionCheck", "FunctionCheck"]

#: failing cases shown per check
SHOWN = 3
#: a mistake model's prediction that the call raises
_RAISES = object()
#: a reply without one result per case (only a tampered answer channel makes one)
NO_ANSWER = "no answer came back for this check (the answer channel was tampered with)"


@dataclass(frozen=True)
class Case:
    """Arguments for one call, and a label saying what the case tests."""

    args: tuple
    label: str = ""


@dataclass
class Context:
    """What scoring needs besides the reply: the equivalence worker and the run's limits."""

    equivalence: Equivalence
    limits: Limits = field(default_factory=Limits)
    submission: Submission = field(default_factory=lambda: Submission(""))
    #: seed of the equivalence checker's sample points (from the course secret)
    sample_seed: int = 0

    def error(self, error: dict, answer: str) -> str:
        return messages.error_message(error, answer, self.submission.place(error.get("line")),
                                      self.limits.memory_mb)


@dataclass
class FunctionCheck:
    """Call ``answer(*case.args)`` for each case and compare with ``reference(*case.args)``
    the way ``compare`` says (see ``compare``).

    ``returns`` describes the expected value for messages ("a tuple (w, x, y, z)");
    ``convert`` turns a returned object into numbers first (e.g. a tf.Quaternion).
    """

    name: str
    answer: str
    reference: Callable
    cases: list[Case]
    compare: Comparison = field(default_factory=Exact)
    points: float = 1.0
    returns: str = "numbers"
    convert: Callable | None = None
    mistakes: tuple[Mistake, ...] = ()
    hidden: bool = False
    expected: list = field(init=False, repr=False)
    #: each mistake model's prediction per case, computed once (a model is a function of the
    #: case's arguments alone): the key is (mistake index, case index)
    _predictions: dict = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self):
        self.expected = [_plain(self.reference(*case.args)) for case in self.cases]

    def request(self) -> Request:
        return Request(self.answer, "call", cases=[case.args for case in self.cases])

    def score(self, reply: Reply, context: Context) -> CheckResult:
        if reply.failure:
            return self._result(0, [_failure(reply)])
        if len(reply.results) != len(self.cases):  # never a pass for a case nobody answered
            return self._result(0, [NO_ANSWER])
        failures, outcomes, raised = [], [], set()
        for case, expected, result in zip(self.cases, self.expected, reply.results):
            call = f"{self.answer}({', '.join(show(a) for a in case.args)})"
            label = f" [{case.label}]" if case.label else ""
            if not result.ok:
                message = context.error(result.error, self.answer)
                raised.add(message)
                failures.append(f"{call}{label}: {message}")
                outcomes.append(("raised", result.error.get("type", "Error")))
                continue
            value = self.convert(result.value) if self.convert else result.value
            got, problem = _numbers(value, expected, self.returns)
            if not problem:
                problem = self.compare.problem(got, case.args)
                outcomes.append(("value", got))
            else:
                outcomes.append(("unreadable", None))
            if problem:
                failures.append(f"{call}{label}: {problem}\n{_difference(value, expected)}")
                continue
            if not self.compare.same(got, _flat(expected), case.args):
                failures.append(f"{call}{label}:\n{_difference(value, expected)}"
                                f"\n    {self.compare.gap(got, _flat(expected), case.args)}")
        passed = len(self.cases) - len(failures)
        lines = [f"passed {passed} of {len(self.cases)} cases ({self.compare.describe()})"] if self.cases else []
        if passed == 0 and len(raised) == 1 and len(failures) == len(self.cases) > 1:
            lines.append(f"✗ every case: {raised.pop()}")  # e.g. not implemented yet
        else:
            lines += [f"✗ {text}" for text in failures[:SHOWN]]
            if len(failures) > SHOWN:
                lines.append(f"… and {len(failures) - SHOWN} more")
        found = self._recognise(outcomes) if failures else None
        if found:
            lines.append(f"Mistake: {found.message}")
        share = passed / len(self.cases) if self.cases else 0.0
        return self._result(self.points * share, lines, mistake=found.name if found else "")

    def _recognise(self, outcomes) -> Mistake | None:
        """The first mistake whose model reproduces the answer on every case — the same value
        where the answer has one, an exception where the answer raised — and differs from the
        reference somewhere (so that it really is a different answer)."""
        if any(kind == "unreadable" for kind, _ in outcomes):
            return None
        for number, candidate in enumerate(self.mistakes):
            if self._reproduces(number, outcomes):
                return candidate
        return None

    def _prediction(self, number: int, index: int):
        """What mistake ``number`` returns on case ``index``: its value, or ``_RAISES``."""
        key = (number, index)
        if key not in self._predictions:
            try:
                self._predictions[key] = _plain(self.mistakes[number].model(*self.cases[index].args))
            except Exception:  # noqa: BLE001 — the model raising is a prediction too
                self._predictions[key] = _RAISES
        return self._predictions[key]

    def _reproduces(self, number: int, outcomes) -> bool:
        differs = False
        for index, (case, expected, (kind, got)) in enumerate(zip(self.cases, self.expected, outcomes)):
            modelled = self._prediction(number, index)
            if modelled is _RAISES:
                if kind != "raised":
                    return False
                differs = True
                continue
            if kind == "raised":
                return False
            flat, problem = _numbers(modelled, expected, "")
            if problem or not self.compare.matches(got, flat, case.args):
                return False
            differs = differs or not self.compare.same(flat, _flat(expected), case.args)
        return differs

    def _result(self, score: float, lines: list[str], mistake: str = "") -> CheckResult:
        return CheckResult(self.name, round(score, 4), self.points, "\n".join(lines),
                           hidden=self.hidden, mistake=mistake)


@dataclass
class ExpressionCheck:
    """Read the module-level ``answer`` and decide whether it equals ``reference()``.

    ``symbols`` are the names the answer may use (default: those of the reference); symbols
    are matched by name, their assumptions ignored, and sampled on ``domain``. With
    ``rotation=True`` the answer is a rotation quaternion and −q counts as q (as
    ``compare.Rotation`` does for numbers), for the reference and the mistakes alike.
    """

    name: str
    answer: str
    reference: Callable[[], Any]
    points: float = 1.0
    domain: Domain = field(default_factory=Domain)
    symbols: tuple[str, ...] | None = None
    returns: str = "a sympy expression"
    mistakes: tuple[Mistake, ...] = ()
    hidden: bool = False
    rotation: bool = False

    @cached_property
    def reference_tree(self) -> list:
        return exprtree.to_tree(self.reference())

    @cached_property
    def names(self) -> tuple[str, ...]:
        if self.symbols is not None:
            return tuple(self.symbols)
        return tuple(sorted(exprtree.symbol_names(self.reference_tree)))

    @cached_property
    def mistake_trees(self) -> list[tuple[Mistake, list]]:
        return [(m, exprtree.to_tree(m.model())) for m in self.mistakes]

    def trees(self) -> dict:
        """The reference's and the mistake models' trees, as data (for ``cache``)."""
        return {"reference": self.reference_tree,
                "mistakes": [[m.name, tree] for m, tree in self.mistake_trees]}

    def use_trees(self, trees: dict) -> None:
        """Take trees that ``trees()`` gave (validated by ``cache``) instead of building them."""
        self.__dict__["reference_tree"] = trees["reference"]
        self.__dict__["mistake_trees"] = [(m, tree) for m, (_, tree) in zip(self.mistakes, trees["mistakes"])]

    def request(self) -> Request:
        return Request(self.answer, "value", expect="expr")

    def needs_worker(self, reply: Reply) -> bool:
        """Whether scoring ``reply`` will ask the equivalence worker (so it can start early)."""
        if reply.failure or len(reply.results) != 1 or not reply.results[0].ok:
            return False
        tree, problem = self._tree(reply.results[0].value)
        return not problem and not structural(tree, self.reference_tree)

    def score(self, reply: Reply, context: Context) -> CheckResult:
        if reply.failure:
            return self._result(0, _failure(reply))
        if len(reply.results) != 1:
            return self._result(0, NO_ANSWER)
        result = reply.results[0]
        if not result.ok:
            return self._result(0, context.error(result.error, self.answer))
        tree, problem = self._tree(result.value)
        if problem:
            return self._result(0, problem)
        verdict = self._decide(tree, self.reference_tree, context)
        if verdict.status == EQUIVALENT:
            return self._result(self.points, f"equivalent ({verdict.method})")
        if verdict.status == INCONCLUSIVE:
            return self._result(0, f"could not decide whether your answer is right "
                                   f"({verdict.detail}); flagged for your instructor to check",
                                flags=("inconclusive",))
        lines = [f"not equivalent to the expected {self.returns}"
                 + (f" on the domain {self.domain.describe()}" if self.domain.unit else "")]
        if verdict.detail:
            lines.append(verdict.detail)
        for candidate, wrong in self.mistake_trees:
            if self._decide(tree, wrong, context, use_simplify=False).status == EQUIVALENT:
                lines.append(f"Mistake: {candidate.message}")
                return self._result(0, "\n".join(lines), mistake=candidate.name)
        return self._result(0, "\n".join(lines))

    def _decide(self, tree, target, context: Context, use_simplify: bool = True):
        """The verdict on ``tree`` against ``target`` (or, for a rotation, against −target)."""
        verdict = context.equivalence.decide(tree, target, self.domain, self.names,
                                             use_simplify=use_simplify, seed=context.sample_seed)
        if verdict.status == EQUIVALENT or not self.rotation:
            return verdict
        negated = context.equivalence.decide(tree, _negated(target), self.domain, self.names,
                                             use_simplify=use_simplify, seed=context.sample_seed)
        if negated.status == EQUIVALENT:
            return replace(negated, method=f"{negated.method}; −q, the same rotation")
        return verdict

    def _tree(self, value) -> tuple[list | None, str]:
        if value is None:
            return None, f"not answered yet ({self.answer} is still None)"
        if isinstance(value, _wire.RejectedText):
            return None, f"your text answer is not a formula: {value.reason}"
        try:
            tree = _as_tree(value)
            exprtree.validate(tree)  # a tuple of answers is checked as one expression
        except (exprtree.TreeError, RecursionError) as error:
            return None, f"{self.answer} is {describe(value)}; expected {self.returns} ({error})"
        unknown = exprtree.symbol_names(tree) - set(self.names)
        if unknown:
            return None, (f"uses unknown symbol(s) {', '.join(sorted(unknown))}; "
                          f"this answer may use {', '.join(self.names) or 'no symbols'}")
        return tree, ""

    def _result(self, score: float, output: str, flags=(), mistake: str = "") -> CheckResult:
        return CheckResult(self.name, round(score, 4), self.points, output, hidden=self.hidden,
                           flags=tuple(flags), mistake=mistake)


Check = FunctionCheck | ExpressionCheck


def _failure(reply: Reply) -> str:
    if reply.during_import:
        return f"not run: {reply.failure}"
    return f"{reply.failure} (the other checks still ran)"


# -- values ----------------------------------------------------------------------------------


def _plain(value):
    """Reference output as nested tuples of floats (numpy arrays included). Also used on a
    student's values (the row of a returned array): a number too large for a float is ±inf,
    anything that is not a number NaN, never an exception."""
    if hasattr(value, "tolist") and not isinstance(value, (int, float)):
        value = value.tolist()
    if isinstance(value, (tuple, list)):
        return tuple(_plain(v) for v in value)
    return _to_float(value)


def _to_float(value) -> float:
    try:
        return float(value)
    except OverflowError:  # an int of hundreds of digits
        return math.inf if value > 0 else -math.inf
    except (TypeError, ValueError):
        return math.nan


def _flat(value) -> list[float]:
    if isinstance(value, tuple):
        return [x for item in value for x in _flat(item)]
    return [value]


def _is_real(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _numbers(value, expected, returns: str) -> tuple[list[float], str]:
    """Flatten ``value`` in the structure of ``expected``; or say what is wrong with it."""
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        value = value.tolist()
    if not isinstance(expected, tuple):
        if _is_real(value):
            try:
                number = float(value)
            except OverflowError:
                return [], "returned an integer too large for a float"
            if math.isnan(number) and not math.isnan(expected):
                return [], "returned NaN"
            if math.isinf(number) and not math.isinf(expected):
                return [], "returned an infinite value"
            return [number], ""
        return [], f"returned {describe(value)}; expected a number"
    want = f"; expected {returns}" if returns else ""
    if not isinstance(value, (tuple, list)):
        return [], f"returned {describe(value)}{want}"
    if len(value) != len(expected):
        return [], f"returned {len(value)} values{want} ({len(expected)} values)"
    out = []
    for item, target in zip(value, expected):
        numbers, problem = _numbers(item, target, "")
        if problem:
            return [], problem.replace("; expected a number", "") + want
        out.extend(numbers)
    return out, ""


def _difference(value, expected) -> str:
    """"returned … / expected …" in full; for a large array, its first row that differs."""
    if messages.SHOWN_ENTRIES >= len(_flat(expected)):
        return f"    returned {show(value)}\n    expected {show(expected)}"
    rows = value.tolist() if hasattr(value, "tolist") and hasattr(value, "shape") else value
    if not isinstance(rows, (tuple, list)) or not rows:  # None, a number, an empty list...
        return f"    returned {show(value)}"
    gaps = [max((abs(a - b) for a, b in zip(_flat(_plain(row)), _flat(want))), default=0.0)
            for row, want in zip(rows, expected)]
    index = max(range(len(gaps)), key=gaps.__getitem__)
    return (f"    returned {len(rows)} rows; row {index}, the one furthest off, is {show(rows[index])}\n"
            f"    expected row {index} to be {show(expected[index])}")


def _negated(tree: list) -> list:
    """The tree of −(every entry) of a tuple, a matrix or one expression."""
    def minus(entry):
        return ["Mul", ["Integer", "-1"], entry]

    if tree[0] == "Tuple":
        return ["Tuple", *(minus(entry) for entry in tree[1:])]
    if tree[0] == "Matrix":
        return ["Matrix", tree[1], tree[2], *(minus(entry) for entry in tree[3:])]
    return minus(tree)


def _as_tree(value) -> list:
    """An answer value (expression, number, or a tuple of them) as one expression tree."""
    if isinstance(value, _wire.Expr):
        return value.tree
    if _is_real(value):
        return exprtree.to_tree(int(value) if isinstance(value, int) else float(value))
    if isinstance(value, (tuple, list)):
        return ["Tuple", *(_as_tree(item) for item in value)]
    raise exprtree.TreeError("not a sympy expression")
