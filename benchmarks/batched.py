"""Time batched operations for a group of contenders over the sizes asked for.

Each (contender, operation, N) gives one :class:`Row`: median ns per element, or
why there is no number. Results for N <= ``check_max_n`` are checked against plain
NumPy first (quaternions up to sign), so a peer measured with the wrong component
order shows up as ``wrong`` instead of as a fast number.

>>> rows = measure("peers", ["numpy"], ["product"], [8], Budget(0.01))  # doctest: +SKIP
>>> rows[0].status
'ok'
"""

from __future__ import annotations

import sys
import time
import timeit
from dataclasses import dataclass

from cases import OPERATIONS, Inputs, make_inputs, max_error
from peers import Contender, load, reference
from timing import Budget, median_time

TOLERANCE = 1e-9


@dataclass(frozen=True)
class Row:
    contender: str
    op: str
    n: int
    status: str  # ok | wrong | skipped | n/a | error
    ns_per_element: float | None = None  # median
    best_ns_per_element: float | None = None
    samples: int = 0
    loops: int = 0
    detail: str = ""


def _contenders(group: str, names: list[str]) -> tuple[list[Contender], list[Row]]:
    """Load the group's contenders; a missing library becomes an ``error`` row later."""
    if group.startswith("quatlearn"):
        import ours

        backend = group.partition(":")[2] or "default"
        try:
            return ours.contenders(backend), []
        except Exception as problem:  # noqa: BLE001 - quatlearn absent or broken: report it
            name = f"quatlearn[{backend}]"
            return [], [Row(name, "*", 0, "error", detail=f"{type(problem).__name__}: {problem}")]
    loaded, failed = [], []
    for name in names:
        try:
            loaded.append(load(name))
        except ImportError as problem:
            failed.append(Row(name, "*", 0, "error", detail=f"not installed: {problem}"))
    return loaded, failed


@dataclass(frozen=True)
class Limits:
    """What is not worth running: Python loops beyond ``loop_max_n``, and calls that the
    previous size predicts to take more than ``max_call_s`` (their ns/element no longer
    changes with N)."""

    loop_max_n: int = 100_000
    max_call_s: float = 5.0


def _skip_reason(contender: Contender, n: int, limits: Limits, previous: Row | None) -> str:
    if contender.python_loop and n > limits.loop_max_n:
        return f"Python loop, run up to N={limits.loop_max_n}"
    if previous is not None and previous.ns_per_element is not None:
        predicted = previous.ns_per_element * n * 1e-9
        if predicted > limits.max_call_s:
            return f"one call would take ~{predicted:.0f} s (over {limits.max_call_s:g} s)"
    return ""


def _measure_one(
    contender: Contender,
    op: str,
    d: Inputs,
    want,
    budget: Budget,
    limits: Limits,
    previous: Row | None,
) -> Row:
    base = {"contender": contender.name, "op": op, "n": d.n}
    if op not in contender.cases:
        return Row(**base, status="n/a", detail=contender.notes.get(op, "no such operation"))
    reason = _skip_reason(contender, d.n, limits, previous)
    if reason:
        return Row(**base, status="skipped", detail=reason)
    try:
        case = contender.cases[op](d)
        start = time.perf_counter()
        result = case.call()
        warm = time.perf_counter() - start
        if want is not None:
            error = max_error(OPERATIONS[op], case.common(result), want)
            if not error <= TOLERANCE:
                return Row(**base, status="wrong", detail=f"max error {error:.3g}")
        del result
        timing = median_time(timeit.Timer(case.call), budget, estimate=warm)
    except Exception as problem:  # noqa: BLE001 - a failing contender is a row, not a crash
        return Row(**base, status="error", detail=f"{type(problem).__name__}: {problem}")
    return Row(
        **base,
        status="ok",
        ns_per_element=timing.seconds / d.n * 1e9,
        best_ns_per_element=timing.best / d.n * 1e9,
        samples=timing.samples,
        loops=timing.loops,
    )


def measure(
    group: str,
    names: list[str],
    ops: list[str],
    sizes: list[int],
    budget: Budget,
    limits: Limits = Limits(),
    check_max_n: int = 100_000,
) -> list[Row]:
    """Rows for every contender of ``group`` x ``ops`` x ``sizes`` (sizes ascending)."""
    contenders, rows = _contenders(group, names)
    previous: dict[tuple[str, str], Row] = {}
    for n in sorted(sizes):
        d = make_inputs(n)
        for op in ops:
            want = reference(op, d) if n <= check_max_n else None
            for contender in contenders:
                print(f"  {contender.name:<26} {op:<10} N={n:<9}", end="\r", file=sys.stderr)
                key = (contender.name, op)
                row = _measure_one(contender, op, d, want, budget, limits, previous.get(key))
                if row.status == "ok":
                    previous[key] = row
                rows.append(row)
        del d
    return rows


# --- where a small batched call spends its time -------------------------------------------

#: op -> (quatlearn function, the generated kernel, inputs)
_SMALL = {
    "product": ("multiply", lambda d: (d.p, d.q)),
    "rotate": ("rotate", lambda d: (d.q, d.v)),
    "to_matrix": ("to_matrix", lambda d: (d.q,)),
    "from_rpy": ("from_rpy", lambda d: (d.roll, d.pitch, d.yaw)),
    "conjugate": ("conjugate", lambda d: (d.q,)),
    "normalize": ("normalize", lambda d: (d.q,)),
}


def _interleaved(calls: dict, n: int, rounds: int) -> dict[str, tuple[float, float]]:
    """(median, best) ns per call of each of ``calls``, sampled in turn so that other load
    on the machine hits them alike."""
    number = max(1, int(2e-3 / (1e-6 + n * 5e-9)))
    samples: dict[str, list[float]] = {name: [] for name in calls}
    for _ in range(rounds):
        for name, call in calls.items():
            samples[name].append(timeit.timeit(call, number=number) / number * 1e9)
    return {name: (sorted(v)[len(v) // 2], min(v)) for name, v in samples.items()}


def _revision(rev: str):
    """``quatlearn/_batched.py`` as it was at git revision ``rev``, as a module."""
    import importlib.util
    import subprocess
    import tempfile
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    source = subprocess.run(["git", "show", f"{rev}:quatlearn/_batched.py"], cwd=root,
                            check=True, capture_output=True, text=True).stdout
    path = Path(tempfile.mkdtemp()) / "_batched_then.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location("quatlearn._batched_then", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def compare(sizes: list[int], rounds: int, against: str | None) -> None:
    """Print ns per batched call (median, best) by operation: now, at ``against``, and the
    fastest peer that has the operation; then the floor of one product call."""
    import numpy as np

    from quatlearn import _backend, _batched

    then = _revision(against) if against else None
    peer_names = [p for p in ("numpy-quaternion", "scipy", "quaternionic") if _loads(p)]
    print("| op | N | now | " + (f"at {against} | " if then else "")
          + " | ".join(peer_names) + " |")
    print("|---|---|---|" + ("---|" if then else "") + "---|" * len(peer_names))
    for n in sizes:
        d = make_inputs(n)
        for op, (function, arguments) in _SMALL.items():
            args = arguments(d)
            calls = {"now": lambda: _batched.apply(function, args)}
            if then:
                calls["then"] = lambda: then.apply(function, args)
            for name in peer_names:
                contender = load(name)
                if op in contender.cases:
                    calls[name] = contender.cases[op](d).call
            for call in calls.values():
                call()
            if then:
                assert np.array_equal(calls["now"](), calls["then"]())
            found = _interleaved(calls, n, rounds)
            cells = [f"{found[k][0]:,.0f} (best {found[k][1]:,.0f})" if k in found else "—"
                     for k in ["now"] + (["then"] if then else []) + peer_names]
            print(f"| {op} | {n} | " + " | ".join(cells) + " |", flush=True)
    _floor(rounds, _backend, _batched)


def _loads(name: str) -> bool:
    try:
        load(name)
    except ImportError:
        return False
    return True


def _floor(rounds: int, backend, batched) -> None:
    """The steps of one product of one quaternion (1, 4) × (1, 4), each timed alone."""
    import numpy as np

    import quatlearn as ql

    d = make_inputs(1)
    p, q, out = d.p, d.q, np.empty((1, 4))
    ql.multiply(p, q)
    plan = batched._PLANS[("multiply", None, np.ndarray, p.shape, p.dtype, np.ndarray,
                           q.shape, q.dtype)]
    dispatcher = backend.numba_kernel("multiply", False)
    pf, qf, of = p.ravel(), q.ravel(), out.ravel()
    listed = p.tolist()
    steps = {
        "ql.multiply(p, q), the whole call": lambda: ql.multiply(p, q),
        "numba's dispatcher on the flat rows": lambda: dispatcher(pf, qf, of),
        "the compiled entry point on them": lambda: plan.entry(pf, qf, of),
        "np.empty((1, 4))": lambda: np.empty(plan.shape, plan.dtype),
        "three ravel()": lambda: (p.ravel(), q.ravel(), out.ravel()),
        "the call-shape key and its look-up": lambda: batched._PLANS[
            ("multiply", None, type(p), p.shape, p.dtype, type(q), q.shape, q.dtype)],
        "_backend.name()": backend.name,
        "an empty Python function call": lambda: None,
        "np.asarray of a nested list (for comparison)": lambda: np.asarray(listed),
    }
    found = _interleaved(steps, 1, rounds)
    print("\n| step of one product, N=1 | median ns | best ns |\n|---|---|---|")
    for step, (median, best) in found.items():
        print(f"| {step} | {median:,.0f} | {best:,.0f} |")


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description="ns per small batched call, now and then")
    parser.add_argument("--sizes", default="1,1e3",
                        type=lambda s: [int(float(x)) for x in s.split(",")])
    parser.add_argument("--rounds", type=int, default=41)
    parser.add_argument("--against", help="a git revision to compare quatlearn/_batched.py with")
    options = parser.parse_args()
    compare(options.sizes, options.rounds, options.against)
