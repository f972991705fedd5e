"""Is a student's expression the same as the reference? Equivalent, not equivalent, or
inconclusive — never string equality.

Four stages, cheapest first; the first that decides wins:

1. **structural** (trusted process): the two expression trees are identical.
2. **algebraic** (worker): ``expand(a - b) == 0``; for rational expressions the numerator is
   reduced modulo the declared constraints (``w² + x² + y² + z² = 1`` for a unit
   quaternion), which decides polynomial identities on the unit sphere exactly.
3. **simplification** (worker, time-limited): ``sympy.simplify(a - b) == 0`` for what is left
   (trigonometry).
4. **numeric** (worker, time-limited): both sides at seeded random points of the declared
   domain, in 50-digit arithmetic. A clear difference anywhere is *not equivalent* (with the
   point as a counterexample); agreement to 30 digits everywhere is *equivalent*; anything in
   between, too few points where the reference is defined, or a time limit is *inconclusive*
   and flagged for the instructor.

Untrusted expressions are only ever rebuilt and simplified in the worker process
(``python -m quatlearn.grading.equivalence``), which has a memory limit and is killed and
restarted when it overruns; the trusted process only compares trees.

    >>> from quatlearn.grading.exprtree import from_text
    >>> with Equivalence() as checker:
    ...     checker.decide(from_text("1 - 2*(y**2 + z**2)"), from_text("w**2 + x**2 - y**2 - z**2"),
    ...                    Domain(unit=(("w", "x", "y", "z"),))).method
    'algebraic'
"""

from __future__ import annotations

import json
import os
import queue
import signal
import subprocess
import sys
import threading
from dataclasses import asdict, dataclass, field

from . import exprtree

__all__ = ["Domain", "Equivalence", "Verdict", "decide", "shape_of", "structural"]

EQUIVALENT, NOT_EQUIVALENT, INCONCLUSIVE = "equivalent", "not equivalent", "inconclusive"
#: numeric agreement needed for "equivalent", and the difference that proves "not equivalent"
AGREE, DIFFER = 1e-30, 1e-12
POINTS = 16
#: seconds a freshly started worker gets to import sympy before its first answer
STARTUP = 15.0


@dataclass(frozen=True)
class Domain:
    """Where an answer is sampled. Symbols are real, uniform in [-2, 2], unless listed:

    ``unit``: groups of symbols constrained to unit norm (a unit quaternion, a unit axis);
    ``angles``: uniform in (-π, π); ``positive``: uniform in (0.1, 3).
    """

    unit: tuple[tuple[str, ...], ...] = ()
    angles: tuple[str, ...] = ()
    positive: tuple[str, ...] = ()

    def to_json(self) -> dict:
        return {"unit": [list(g) for g in self.unit], "angles": list(self.angles),
                "positive": list(self.positive)}

    @classmethod
    def from_json(cls, data: dict) -> Domain:
        return cls(tuple(tuple(g) for g in data.get("unit", ())), tuple(data.get("angles", ())),
                   tuple(data.get("positive", ())))

    def describe(self) -> str:
        parts = [f"|({', '.join(g)})| = 1" for g in self.unit]
        if self.angles:
            parts.append(f"{', '.join(self.angles)} angles")
        if self.positive:
            parts.append(f"{', '.join(self.positive)} > 0")
        return "; ".join(parts) or "all real values"


@dataclass(frozen=True)
class Verdict:
    """The decision, the stage that made it, and a sentence for the student."""

    status: str
    method: str
    detail: str = ""
    counterexample: dict = field(default_factory=dict)

    @property
    def equivalent(self) -> bool:
        return self.status == EQUIVALENT


# -- tree shapes (trusted side, no sympy) -----------------------------------------------------


def shape_of(tree) -> tuple[tuple[int, ...], list]:
    """``(shape, entries)`` of an answer tree: a scalar (or a 1×1 matrix) is ``()``; a column
    or row matrix and a flat tuple are vectors ``(n,)``; a matrix or a tuple of equal-length
    tuples is 2-D."""
    head = tree[0]
    if head == "Matrix":
        rows, cols, entries = tree[1], tree[2], tree[3:]
        if rows == cols == 1:
            return (), list(entries)
        return ((rows * cols,) if 1 in (rows, cols) else (rows, cols)), list(entries)
    if head == "Tuple":
        items = tree[1:]
        inner = [shape_of(item) for item in items]
        if items and all(s == inner[0][0] and len(s) == 1 for s, _ in inner):
            return (len(items), inner[0][0][0]), [e for _, entries in inner for e in entries]
        if all(s == () for s, _ in inner):
            return (len(items),), list(items)
        return ("ragged",), list(items)
    return (), [tree]


def structural(student, reference) -> bool:
    """Stage 1: identical trees once vectors and matrices are flattened to their entries."""
    return shape_of(student) == shape_of(reference)


def _describe_shape(shape) -> str:
    if shape == ():
        return "a single expression"
    if len(shape) == 1 and isinstance(shape[0], int):
        return f"{shape[0]} entries"
    if len(shape) == 2:
        return f"a {shape[0]}×{shape[1]} matrix"
    return "a nested tuple of uneven length"


# -- the worker side: rebuild, simplify, evaluate ---------------------------------------------


class TimeLimit(BaseException):
    """Raised inside the worker when a stage runs out of time (a BaseException, so that
    sympy's ``except Exception`` blocks do not swallow it)."""


class _deadline:
    def __init__(self, seconds: float):
        self.seconds = seconds

    def __enter__(self):
        if not hasattr(signal, "setitimer"):  # Windows: only the parent's hard limit applies
            return

        def expire(signum, frame):
            raise TimeLimit

        self.previous = signal.signal(signal.SIGALRM, expire)
        signal.setitimer(signal.ITIMER_REAL, max(self.seconds, 0.01))

    def __exit__(self, *exc):
        if hasattr(signal, "setitimer"):
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self.previous)
        return False


def _symbols(names, domain: Domain) -> dict:
    import sympy as sp

    return {name: sp.Symbol(name, real=True, positive=True if name in domain.positive else None)
            for name in names}


def _points(symbols: dict, domain: Domain, seed: int, count: int) -> list[dict]:
    import random

    import mpmath
    import sympy as sp

    rng = random.Random(seed)
    points = []
    with mpmath.workdps(70):
        for _ in range(count):
            values = {}
            for name in sorted(symbols):
                if name in domain.angles:
                    values[name] = mpmath.mpf(rng.uniform(-3.1, 3.1))
                elif name in domain.positive:
                    values[name] = mpmath.mpf(rng.uniform(0.1, 3.0))
                else:
                    values[name] = mpmath.mpf(rng.uniform(-2.0, 2.0))
            for group in domain.unit:
                present = [name for name in group if name in values]
                length = mpmath.sqrt(sum(values[name] ** 2 for name in present)) if present else 1
                for name in present:
                    values[name] /= length
            points.append({symbols[name]: sp.Float(value, 60) for name, value in values.items()})
    return points


def _constraints(symbols: dict, domain: Domain) -> list:
    return [sum(symbols[n] ** 2 for n in group if n in symbols) - 1
            for group in domain.unit if any(n in symbols for n in group)]


def _algebraic_zero(difference, symbols: dict, constraints: list) -> bool:
    import sympy as sp

    expanded = sp.expand(difference)
    if expanded == 0:
        return True
    gens = [symbols[name] for name in sorted(symbols)]
    if not gens or not expanded.is_rational_function(*gens):
        return False
    numerator, _ = sp.fraction(sp.together(expanded))
    numerator = sp.expand(numerator)
    if numerator == 0:
        return True
    if not constraints:
        return False
    basis = sp.groebner(constraints, *gens, order="grevlex")
    return basis.reduce(numerator)[1] == 0


def _value(expr, point: dict):
    """The 50-digit value of ``expr`` at ``point``, or None where it is undefined."""
    import sympy as sp

    try:
        value = expr.evalf(50, subs=point)
    except (ZeroDivisionError, ValueError, TypeError, ArithmeticError):
        return None
    if not getattr(value, "is_number", False) or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        return None
    return value


def _short(value) -> str:
    import sympy as sp

    try:
        return f"{complex(value).real:.6g}" if sp.im(value) == 0 else f"{complex(value):.4g}"
    except (TypeError, ValueError):
        return str(value)[:40]


def decide(student, reference, names, domain: Domain, seed: int = 0,
           simplify_seconds: float = 2.0, numeric_seconds: float = 4.0,
           use_simplify: bool = True) -> Verdict:
    """Stages 2–4 (runs in the worker): is tree ``student`` equivalent to tree ``reference``?"""
    import sympy as sp

    shape_s, entries_s = shape_of(student)
    shape_r, entries_r = shape_of(reference)
    if shape_s != shape_r:
        return Verdict(NOT_EQUIVALENT, "shape",
                       f"expected {_describe_shape(shape_r)}, got {_describe_shape(shape_s)}")
    symbols = _symbols(names, domain)
    try:
        with _deadline(simplify_seconds):
            pairs = [(exprtree.from_tree(a, symbols), exprtree.from_tree(b, symbols))
                     for a, b in zip(entries_s, entries_r)]
    except TimeLimit:
        return Verdict(INCONCLUSIVE, "build", "the expression is too large to evaluate in time")
    except (exprtree.TreeError, TypeError, ValueError, ArithmeticError) as error:
        return Verdict(NOT_EQUIVALENT, "build", str(error)[:300])
    constraints = _constraints(symbols, domain)
    open_pairs = list(range(len(pairs)))
    method = "algebraic"
    try:
        with _deadline(simplify_seconds):
            for index in list(open_pairs):
                a, b = pairs[index]
                if _algebraic_zero(a - b, symbols, constraints):
                    open_pairs.remove(index)
            if open_pairs and use_simplify:
                method = "simplification"
                for index in list(open_pairs):
                    a, b = pairs[index]
                    difference = a - b
                    gens = list(difference.free_symbols)
                    if gens and difference.is_rational_function(*gens):
                        continue  # stage 2 was already exact for these
                    if sp.simplify(difference) == 0:
                        open_pairs.remove(index)
    except TimeLimit:
        pass
    if not open_pairs:
        return Verdict(EQUIVALENT, method)
    try:
        with _deadline(numeric_seconds):
            return _numeric(pairs, open_pairs, symbols, domain, seed, shape_r)
    except TimeLimit:
        return Verdict(INCONCLUSIVE, "numeric", "evaluating the expression took too long")


def _numeric(pairs, open_pairs, symbols, domain, seed, shape) -> Verdict:
    import sympy as sp

    points = _points(symbols, domain, seed, POINTS)
    unclear = 0
    for index in open_pairs:
        a, b = pairs[index]
        defined = 0
        for point in points:
            expected = _value(b, point)
            if expected is None:
                continue
            defined += 1
            got = _value(a, point)
            scale = 1 + abs(complex(expected))
            gap = sp.Abs(got - expected).evalf(50) if got is not None else None
            if gap is None or gap > DIFFER * scale:
                where = {str(s): round(float(v), 4) for s, v in point.items()}
                entry = _entry_name(index, shape)
                shown = _short(got) if got is not None else "undefined"
                return Verdict(
                    NOT_EQUIVALENT, "numeric",
                    f"{entry}at {_format_point(where)} your answer is {shown}, "
                    f"the reference {_short(expected)}",
                    counterexample=where,
                )
            if gap > AGREE * scale:
                unclear += 1
        if defined < POINTS // 2:
            return Verdict(INCONCLUSIVE, "numeric",
                           f"the reference is defined at only {defined} of {POINTS} sample points")
    if unclear:
        return Verdict(INCONCLUSIVE, "numeric",
                       f"agrees to about 12 digits but not to 30 at {unclear} sample points")
    return Verdict(EQUIVALENT, "numeric", f"agrees to 30 digits at {POINTS} random points")


def _entry_name(index: int, shape) -> str:
    if shape == ():
        return ""
    if len(shape) == 2:
        return f"entry [{index // shape[1]}, {index % shape[1]}]: "
    return f"entry {index}: "


def _format_point(point: dict) -> str:
    return ", ".join(f"{name} = {value:g}" for name, value in sorted(point.items()))


# -- the worker process -----------------------------------------------------------------------


def serve(memory_mb: int) -> int:
    """Worker loop: one JSON request per stdin line, one JSON verdict per stdout line."""
    import sympy as sp

    from . import _sandbox

    _sandbox.die_with_parent()
    x = sp.Symbol("x", real=True)
    sp.simplify(sp.sin(x) ** 2 + sp.cos(x) ** 2)  # load sympy's lazy modules before the limits
    _sandbox.apply_limits(_sandbox.Limits(memory_mb=memory_mb, cpu_seconds=10**6), processes=False)
    out = sys.stdout
    sys.stdout = sys.stderr  # nothing but verdicts on the real stdout
    for line in sys.stdin:
        request = json.loads(line)
        try:
            verdict = decide(request["student"], request["reference"], request["symbols"],
                             Domain.from_json(request["domain"]), request.get("seed", 0),
                             request.get("simplify_seconds", 2.0), request.get("numeric_seconds", 4.0),
                             request.get("use_simplify", True))
        except MemoryError:
            verdict = Verdict(INCONCLUSIVE, "memory", "the expression needs too much memory")
        except RecursionError:
            verdict = Verdict(INCONCLUSIVE, "build", "the expression is nested too deeply")
        out.write(json.dumps({"id": request.get("id"), "verdict": asdict(verdict)}) + "\n")
        out.flush()
    return 0


class Equivalence:
    """A handle on one worker process (started on first use, restarted after a kill).

    Thread-safe; give each grading job slot its own instance so that jobs do not wait on
    each other.
    """

    def __init__(self, memory_mb: int = 2048, simplify_seconds: float = 2.0,
                 numeric_seconds: float = 4.0, seed: int = 0):
        self.memory_mb, self.seed = memory_mb, seed
        self.simplify_seconds, self.numeric_seconds = simplify_seconds, numeric_seconds
        self._process: subprocess.Popen | None = None
        self._lock = threading.Lock()
        self._next = 0

    def decide(self, student, reference, domain: Domain = Domain(), symbols=None,
               use_simplify: bool = True) -> Verdict:
        """The verdict for two (validated) trees; structural identity needs no worker."""
        if structural(student, reference):
            return Verdict(EQUIVALENT, "structural")
        names = sorted(symbols if symbols is not None
                       else exprtree.symbol_names(student) | exprtree.symbol_names(reference))
        request = {"student": student, "reference": reference, "symbols": names,
                   "domain": domain.to_json(), "seed": self.seed, "use_simplify": use_simplify,
                   "simplify_seconds": self.simplify_seconds, "numeric_seconds": self.numeric_seconds}
        with self._lock:
            return self._ask(request)

    def _ask(self, request: dict) -> Verdict:
        self._next += 1
        request["id"] = self._next
        limit = 2 * self.simplify_seconds + self.numeric_seconds + 5
        for attempt in range(2):
            process, fresh = self._start()
            try:
                process.stdin.write(json.dumps(request) + "\n")
                process.stdin.flush()
                line = self._lines.get(timeout=limit + (STARTUP if fresh else 0))
                ended = line is None  # the worker's stdout closed: it died
            except queue.Empty:
                line, ended = None, False
            except OSError:
                line, ended = None, True
            if line is not None:
                reply = json.loads(line)
                if reply.get("id") == request["id"]:
                    return Verdict(**reply["verdict"])
            self.close()
            if not (ended and attempt == 0):
                break  # a timeout; a worker that died (e.g. killed from outside) gets one retry
        return Verdict(INCONCLUSIVE, "timeout",
                       f"deciding took longer than {limit:g} s; the worker was restarted")

    def _start(self) -> tuple[subprocess.Popen, bool]:
        if self._process is not None and self._process.poll() is None:
            return self._process, False
        self._process = subprocess.Popen(
            [sys.executable, "-m", "quatlearn.grading.equivalence", "--serve",
             "--memory", str(self.memory_mb)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            text=True, bufsize=1, start_new_session=os.name == "posix",
            env={**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"},
        )
        self._lines = queue.Queue()
        threading.Thread(target=_read_lines, args=(self._process.stdout, self._lines),
                         daemon=True).start()
        return self._process, True

    def close(self) -> None:
        """Stop the worker (a new one starts on the next ``decide``)."""
        process, self._process = self._process, None
        if process is not None and process.poll() is None:
            process.kill()
            process.wait()
        if process is not None:
            for stream in (process.stdin, process.stdout):
                try:
                    stream.close()
                except OSError:
                    pass

    def __enter__(self) -> Equivalence:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _read_lines(stream, lines: queue.Queue) -> None:
    """Move the worker's stdout into ``lines``, one verdict line at a time; None at the end."""
    try:
        for line in stream:
            lines.put(line)
    except (OSError, ValueError):
        pass
    lines.put(None)


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description="quatlearn's symbolic-equivalence worker")
    parser.add_argument("--serve", action="store_true", required=True)
    parser.add_argument("--memory", type=int, default=2048)
    sys.exit(serve(parser.parse_args().memory))
