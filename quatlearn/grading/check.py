"""Checks: what to ask a submission, and how to score its answers (trusted process only).

Two kinds, as the exercises mix them:

* ``FunctionCheck`` calls a student function on cases (random, identity, 180° turns,
  non-unit quaternions, batches) and compares with quatlearn's reference within a tolerance,
  after checking the type and shape of what came back;
* ``ExpressionCheck`` reads a module-level sympy answer and asks the equivalence checker
  whether it equals the derivation's result on the declared domain.

Each check has points and earns them in proportion to the cases it passes; when it fails,
its ``mistakes`` are tried so that the message can name the misconception::

    FunctionCheck("multiply — the identities of slide 4", "multiply", scalar.multiply,
                  cases=[Case(((0, 1, 0, 0), (0, 0, 1, 0)), "i j = k")], points=2,
                  returns="a tuple (w, x, y, z)",
                  mistakes=(feedback.swapped_product(scalar.multiply),))
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from . import _wire, exprtree
from .equivalence import EQUIVALENT, INCONCLUSIVE, Domain, Equivalence
from .feedback import Mistake
from .report import CheckResult
from .run import Limits, Reply, Request, Submission

__all__ = ["Case", "Check", "Context", "ExpressionCheck", "FunctionCheck"]

#: failing cases shown per check
SHOWN = 3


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


@dataclass
class FunctionCheck:
    """Call ``answer(*case.args)`` for each case and compare with ``reference(*case.args)``.

    ``returns`` describes the expected value for messages ("a tuple (w, x, y, z)");
    ``up_to_sign`` accepts ``-q`` for ``q`` (the same rotation), row by row for batches;
    ``equal(got, expected, args)`` replaces the comparison where neither fits (e.g. RPY
    angles compared as rotations); ``convert`` turns a returned object into numbers first.
    """

    name: str
    answer: str
    reference: Callable
    cases: list[Case]
    points: float = 1.0
    returns: str = "numbers"
    tol: float = 1e-9
    up_to_sign: bool = False
    equal: Callable | None = None
    convert: Callable | None = None
    mistakes: tuple[Mistake, ...] = ()
    hidden: bool = False
    expected: list = field(init=False, repr=False)

    def __post_init__(self):
        self.expected = [_plain(self.reference(*case.args)) for case in self.cases]

    def request(self) -> Request:
        return Request(self.answer, "call", cases=[case.args for case in self.cases])

    def score(self, reply: Reply, context: Context) -> CheckResult:
        if reply.failure:
            return self._result(0, [_failure(reply)])
        failures, wrong, raised = [], [], set()
        for index, (case, expected, result) in enumerate(zip(self.cases, self.expected, reply.results)):
            call = f"{self.answer}({', '.join(_show(a) for a in case.args)})"
            label = f" [{case.label}]" if case.label else ""
            if not result.ok:
                message = error_message(result.error, self.answer, context)
                raised.add(message)
                failures.append(f"{call}{label}: {message}")
                continue
            value = self.convert(result.value) if self.convert else result.value
            got, problem = _numbers(value, expected, self.returns)
            if problem:
                failures.append(f"{call}{label}: {problem}")
                continue
            if not self._same(got, _flat(expected), case.args):
                failures.append(f"{call}{label}: returned {_show(value)}; expected {_show(expected)}")
                wrong.append((index, got))
        passed = len(self.cases) - len(failures)
        lines = [f"passed {passed} of {len(self.cases)} cases"] if self.cases else []
        if passed == 0 and len(raised) == 1 and len(failures) == len(self.cases) > 1:
            lines.append(f"✗ every case: {raised.pop()}")  # e.g. not implemented yet
        else:
            lines += [f"✗ {text}" for text in failures[:SHOWN]]
            if len(failures) > SHOWN:
                lines.append(f"… and {len(failures) - SHOWN} more")
        found = self._recognise(wrong) if wrong and len(wrong) == len(failures) else None
        if found:
            lines.append(f"Mistake: {found.message}")
        share = passed / len(self.cases) if self.cases else 0.0
        return self._result(self.points * share, lines, mistake=found.name if found else "")

    def _same(self, got: list[float], expected: list[float], args) -> bool:
        if self.equal is not None:
            return bool(self.equal(got, expected, args))
        if _close(got, expected, self.tol):
            return True
        if self.up_to_sign and len(got) % 4 == 0:
            return all(
                _close(got[i:i + 4], expected[i:i + 4], self.tol)
                or _close(got[i:i + 4], [-c for c in expected[i:i + 4]], self.tol)
                for i in range(0, len(got), 4)
            )
        return False

    def _recognise(self, wrong) -> Mistake | None:
        """The first mistake whose model explains every wrong answer (and differs from the
        reference somewhere, so that it really is a different answer)."""
        for candidate in self.mistakes:
            explains, differs = True, False
            for index, got in wrong:
                case = self.cases[index]
                try:
                    modelled = _plain(candidate.model(*case.args))
                except (ValueError, ZeroDivisionError, ArithmeticError, TypeError):
                    explains = False
                    break
                flat, problem = _numbers(modelled, modelled, "")
                reference = _flat(self.expected[index])
                if problem or not self._same(got, flat, case.args):
                    explains = False
                    break
                differs = differs or not self._same(flat, reference, case.args)
            if explains and differs:
                return candidate
        return None

    def _result(self, score: float, lines: list[str], mistake: str = "") -> CheckResult:
        return CheckResult(self.name, round(score, 4), self.points, "\n".join(lines),
                           hidden=self.hidden, mistake=mistake)


@dataclass
class ExpressionCheck:
    """Read the module-level ``answer`` and decide whether it equals ``reference()``.

    ``symbols`` are the names the answer may use (default: those of the reference); symbols
    are matched by name, their assumptions ignored, and sampled on ``domain``.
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

    def request(self) -> Request:
        return Request(self.answer, "value", expect="expr")

    def score(self, reply: Reply, context: Context) -> CheckResult:
        if reply.failure:
            return self._result(0, _failure(reply))
        result = reply.results[0]
        if not result.ok:
            return self._result(0, error_message(result.error, self.answer, context))
        tree, problem = self._tree(result.value)
        if problem:
            return self._result(0, problem)
        unknown = exprtree.symbol_names(tree) - set(self.names)
        if unknown:
            return self._result(0, f"uses unknown symbol(s) {', '.join(sorted(unknown))}; "
                                   f"this answer may use {', '.join(self.names) or 'no symbols'}")
        verdict = context.equivalence.decide(tree, self.reference_tree, self.domain, self.names)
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
            if context.equivalence.decide(tree, wrong, self.domain, self.names,
                                          use_simplify=False).status == EQUIVALENT:
                lines.append(f"Mistake: {candidate.message}")
                return self._result(0, "\n".join(lines), mistake=candidate.name)
        return self._result(0, "\n".join(lines))

    def _tree(self, value) -> tuple[list | None, str]:
        if value is None:
            return None, f"not answered yet ({self.answer} is still None)"
        if isinstance(value, _wire.RejectedText):
            return None, f"your text answer is not a formula: {value.reason}"
        try:
            tree = _as_tree(value)
            exprtree.validate(tree)  # a tuple of answers is checked as one expression
            return tree, ""
        except (exprtree.TreeError, RecursionError) as error:
            return None, f"{self.answer} is {_describe(value)}; expected {self.returns} ({error})"

    def _result(self, score: float, output: str, flags=(), mistake: str = "") -> CheckResult:
        return CheckResult(self.name, round(score, 4), self.points, output, hidden=self.hidden,
                           flags=tuple(flags), mistake=mistake)


Check = FunctionCheck | ExpressionCheck


def _failure(reply: Reply) -> str:
    if reply.during_import:
        return f"not run: {reply.failure}"
    return f"{reply.failure} (the other checks still ran)"


def error_message(error: dict, answer: str, context: Context) -> str:
    """A case that raised, in words a student can act on."""
    kind, message = error.get("type", "Error"), error.get("message", "")
    place = context.submission.place(error.get("line"))
    if kind == "NotImplementedError":
        return "not implemented yet (it raises NotImplementedError)"
    if kind == "Missing":
        return f"{answer} is not defined in your file"
    if kind == "MemoryError":
        return f"exceeded the memory limit ({context.limits.memory_mb} MB)"
    if kind == "SystemExit":
        return f"called {message} — return the answer instead of exiting"
    if kind == "ImportError" and "reference code" in message:
        return message
    where = f" at {place}" if place else ""
    return f"raised {kind}{where}: {message}" if message else f"raised {kind}{where}"


# -- values ----------------------------------------------------------------------------------


def _plain(value):
    """Reference output as nested tuples of floats (numpy arrays included)."""
    if hasattr(value, "tolist") and not isinstance(value, (int, float)):
        value = value.tolist()
    if isinstance(value, (tuple, list)):
        return tuple(_plain(v) for v in value)
    return float(value)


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
            number = float(value)
            if math.isnan(number) and not math.isnan(expected):
                return [], "returned NaN"
            if math.isinf(number) and not math.isinf(expected):
                return [], "returned an infinite value"
            return [number], ""
        return [], f"returned {_describe(value)}; expected a number"
    want = f"; expected {returns}" if returns else ""
    if not isinstance(value, (tuple, list)):
        return [], f"returned {_describe(value)}{want}"
    if len(value) != len(expected):
        return [], f"returned {len(value)} values{want} ({len(expected)} values)"
    out = []
    for item, target in zip(value, expected):
        numbers, problem = _numbers(item, target, "")
        if problem:
            return [], problem.replace("; expected a number", "") + want
        out.extend(numbers)
    return out, ""


def _close(got, expected, tol: float) -> bool:
    """|a − b| ≤ tol·(1 + |b|) for every pair."""
    return len(got) == len(expected) and all(
        abs(a - b) <= tol * (1 + abs(b)) for a, b in zip(got, expected)
    )


def _as_tree(value) -> list:
    """An answer value (expression, number, or a tuple of them) as one expression tree."""
    if isinstance(value, _wire.Expr):
        return value.tree
    if _is_real(value):
        return exprtree.to_tree(int(value) if isinstance(value, int) else float(value))
    if isinstance(value, (tuple, list)):
        return ["Tuple", *(_as_tree(item) for item in value)]
    raise exprtree.TreeError("not a sympy expression")


def _describe(value) -> str:
    if value is None:
        return "None (is a return statement missing?)"
    if isinstance(value, bool):
        return f"a bool ({value})"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, _wire.Expr):
        return "a sympy expression (expected numbers: evaluate it with float())"
    if isinstance(value, _wire.Other):
        return f"a {value.type_name} object"
    if isinstance(value, _wire.Message):
        return f"a {value.type_name} message"
    if isinstance(value, (tuple, list)):
        return f"a {type(value).__name__} of {len(value)} values"
    return f"a {type(value).__name__}"


def _show(value) -> str:
    """Compact text of an argument or a result: floats to 4 significant digits."""
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        if getattr(value, "size", 0) > 8:
            return f"<array of shape {tuple(value.shape)}>"
        value = value.tolist()
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, float):
        return f"{value + 0.0:.4g}"  # + 0.0 shows -0.0 as 0
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (tuple, list)):
        if len(value) > 8:
            return f"<{len(value)} values>"
        inner = ", ".join(_show(v) for v in value)
        return f"({inner}{',' if len(value) == 1 else ''})" if isinstance(value, tuple) else f"[{inner}]"
    if isinstance(value, _wire.Expr):
        return "<sympy expression>"
    return repr(value)[:80]
