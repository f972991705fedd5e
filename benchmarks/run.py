"""Benchmark quatlearn against its peers and this machine's memory bandwidth, in one run.

    python benchmarks/run.py [--quick] [--out benchmarks/RESULTS.md] [--json FILE]

Measures the STREAM triad bandwidth, then batched float64 operations for quatlearn
(numba and numpy backends, with ``out=`` and allocating) and every peer, the traffic
floors of the bandwidth-bound operations (``traffic.py``: their loads and stores without
the arithmetic), single quaternion calls, import time and the first batched call;
writes a Markdown report
and prints it, with PASS / MISS for each goal (`targets.py`). Each measurement runs
in its own fresh process (``worker.py``), with OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE
removed from that process's environment. A full run takes a few minutes on 2 cores;
``--quick`` stops at N = 1e6 and runs in well under a minute.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import machine
import startup
from batched import Row
from cases import OPERATIONS
from dask_cluster import dask_targets
from dask_cluster import existing_section as dask_section
from dask_cluster import stored_results as dask_results
from peers import PEERS
from report import render
from scalar import LIBRARIES, SCALAR_OPS
from targets import BANDWIDTH_GOALS, batched_targets, scalar_targets, small_batch_targets, startup_targets

BACKENDS = ("numba", "numpy")


@dataclass(frozen=True)
class Profile:
    sizes: tuple[int, ...]
    budget: float  # seconds per (contender, op, N) for the peers
    ours_budget: float  # the same for quatlearn, whose calls are the subject: more repeats
    loop_max_n: int  # largest N for pure-Python loop peers
    max_call_s: float  # skip a size whose one call the previous size predicts above this
    scalar_budget: float
    sample_time: float  # shortest sample, seconds
    startup_runs: int
    bandwidth_n: int
    bandwidth_repeats: int


FULL = Profile(
    sizes=(1, 10**3, 10**5, 10**6, 10**7),
    budget=1.5,
    ours_budget=4.0,
    loop_max_n=10**5,
    max_call_s=5.0,
    scalar_budget=0.2,
    sample_time=0.01,
    startup_runs=7,
    bandwidth_n=20_000_000,
    bandwidth_repeats=10,
)
QUICK = replace(
    FULL,
    sizes=(1, 10**3, 10**5, 10**6),
    budget=0.05,
    ours_budget=0.15,
    loop_max_n=10**3,
    max_call_s=1.0,
    scalar_budget=0.03,
    sample_time=0.003,
    startup_runs=3,
    bandwidth_repeats=5,
)


def _names(text: str, allowed) -> list[str]:
    names = [] if text == "none" else [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in allowed]
    if unknown:
        raise argparse.ArgumentTypeError(f"unknown {unknown}; choose from {', '.join(allowed)}")
    return names


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="smaller sizes and budgets (< 1 min)")
    p.add_argument("--out", type=Path, default=HERE / "RESULTS.md", help="Markdown report")
    p.add_argument("--json", type=Path, help="also write the raw results as JSON")
    p.add_argument(
        "--sizes",
        type=lambda s: tuple(int(float(x)) for x in s.split(",")),
        help="comma-separated N, e.g. 1,1e3,1e7",
    )
    p.add_argument(
        "--ops",
        type=lambda s: _names(s, OPERATIONS),
        default=list(OPERATIONS),
        help="comma-separated operations",
    )
    p.add_argument(
        "--peers",
        type=lambda s: _names(s, PEERS),
        default=list(PEERS),
        help="comma-separated peers, or none",
    )
    p.add_argument(
        "--backends",
        type=lambda s: _names(s, BACKENDS),
        default=list(BACKENDS),
        help="quatlearn backends, or none",
    )
    p.add_argument("--budget", type=float, help="seconds per measurement")
    p.add_argument("--startup-runs", type=int, help="fresh processes per start-up figure")
    p.add_argument("--bandwidth-n", type=int, help="float64 elements per triad array")
    p.add_argument(
        "--no-numba-bandwidth",
        action="store_true",
        help="measure the triad with the NumPy fallback",
    )
    p.add_argument(
        "--wait-idle",
        type=float,
        default=0.0,
        metavar="SECONDS",
        help="before each measurement process, wait up to SECONDS for other load to stop",
    )
    p.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    return p.parse_args(argv)


def _profile(args: argparse.Namespace) -> Profile:
    profile = QUICK if args.quick else FULL
    overrides = {
        "sizes": args.sizes,
        "budget": args.budget,
        "ours_budget": args.budget,
        "startup_runs": args.startup_runs,
        "bandwidth_n": args.bandwidth_n,
    }
    return replace(profile, **{k: v for k, v in overrides.items() if v is not None})


def _log(message: str, started: float) -> None:
    print(f"[{time.perf_counter() - started:6.1f} s] {message}", file=sys.stderr, flush=True)


def _worker(task: str, arguments: dict, env: dict[str, str], wait_idle: float = 0.0) -> dict:
    """Run ``task`` in a fresh process; raise RuntimeError with its last error line."""
    if wait_idle:
        machine.wait_until_idle(wait_idle)
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "result.json"
        done = subprocess.run(
            [sys.executable, str(HERE / "worker.py"), task, json.dumps(arguments), str(out)],
            check=False,
            env=env,
            stderr=subprocess.PIPE,
            text=True,
        )
        if done.returncode != 0 or not out.exists():
            lines = done.stderr.strip().splitlines() or [f"exit code {done.returncode}"]
            raise RuntimeError(f"{task} worker failed: {lines[-1]}")
        return json.loads(out.read_text())


def _error_row(contender: str, problem: Exception) -> dict:
    return asdict(Row(contender, "*", 0, "error", detail=str(problem)))


def _bandwidth(args: argparse.Namespace, profile: Profile, env: dict[str, str]) -> dict:
    arguments = {
        "n": profile.bandwidth_n,
        "repeats": profile.bandwidth_repeats,
        "use_numba": not args.no_numba_bandwidth,
    }
    return _worker("bandwidth", arguments, env, args.wait_idle)


def measure(args: argparse.Namespace, profile: Profile, started: float) -> dict:
    """Every measurement of one run, as a JSON-ready dict (``render`` formats it)."""
    env = machine.worker_environment()
    results = {"machine": machine.describe(), "sizes": list(profile.sizes), "ops": args.ops}

    _log("memory bandwidth (STREAM triad)", started)
    triads = [_bandwidth(args, profile, env)]

    groups = [("peers", env)] if args.peers else []
    groups += [(f"quatlearn:{b}", {**env, "QUATLEARN_BACKEND": b}) for b in args.backends]
    results["batched"], results["numba_loaded"] = [], {}
    for group, group_env in groups:
        _log(f"batched: {group}", started)
        try:
            done = _worker(
                "batched",
                {
                    "group": group,
                    "names": args.peers,
                    "ops": args.ops,
                    "sizes": list(profile.sizes),
                    "budget": {
                        "seconds": profile.ours_budget if group != "peers" else profile.budget,
                        "sample_time": profile.sample_time,
                    },
                    "loop_max_n": profile.loop_max_n,
                    "max_call_s": profile.max_call_s,
                },
                group_env,
                args.wait_idle,
            )
        except RuntimeError as problem:
            results["batched"].append(_error_row(group, problem))
            continue
        results["batched"] += done["rows"]
        results["numba_loaded"][group] = done["numba_loaded"]
        _log("memory bandwidth (STREAM triad), again", started)
        triads.append(_bandwidth(args, profile, env))

    floors = [op for op in BANDWIDTH_GOALS if op in args.ops]
    if floors and args.backends and not args.no_numba_bandwidth:  # the floors are numba kernels
        _log("traffic floors: the same loads and stores, no arithmetic", started)
        largest = max(profile.sizes)
        try:
            results["traffic"] = {"n": largest, "ops": _worker(
                "traffic", {"n": largest, "repeats": profile.bandwidth_repeats, "ops": floors}, env,
                args.wait_idle)}
        except RuntimeError as problem:
            results["traffic"] = {"error": f"traffic floors failed: {problem}"}

    _log("one quaternion per call", started)
    libraries = [name for name in LIBRARIES if name == "quatlearn.scalar" or name in args.peers]
    results["scalar"] = _worker(
        "scalar",
        {
            "libraries": libraries,
            "ops": list(SCALAR_OPS),
            "budget": {"seconds": profile.scalar_budget, "sample_time": profile.sample_time},
        },
        env,
        args.wait_idle,
    )["rows"]

    results["bandwidth"] = {
        **max(triads, key=lambda b: b["gb_per_s"]),
        "gb_per_s_runs": [t["gb_per_s"] for t in triads],
    }

    _log("start-up: import time and first batched call", started)
    try:
        results["imports"] = asdict(startup.imports(profile.startup_runs, env))
    except (RuntimeError, subprocess.TimeoutExpired) as problem:
        results["imports"] = {"error": f"import quatlearn failed: {problem}"}
    backend = (args.backends or ["numba"])[0]
    try:
        results["first_call"] = asdict(startup.first_call(profile.startup_runs, env, backend))
    except (RuntimeError, subprocess.TimeoutExpired) as problem:
        results["first_call"] = {"error": f"first call failed: {problem}"}
    return results


def check_targets(results: dict) -> list[dict]:
    gb = results["bandwidth"]["gb_per_s"]
    found = (
        batched_targets(results["batched"], gb, [p for p in PEERS], results.get("traffic"))
        + small_batch_targets(results["batched"], [p for p in PEERS], results["ops"])
        + scalar_targets(results["scalar"])
        + startup_targets(results["imports"], results["first_call"])
        + dask_targets(results.get("dask"))
    )
    return [asdict(t) for t in found]


def _measuring(argv: list[str]) -> list[str]:
    """``argv`` without the output options: the command that reproduces the numbers."""
    kept, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg in ("--out", "--json"):
            skip = True
        elif not arg.startswith(("--out=", "--json=")):
            kept.append(arg)
    return kept


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    profile = _profile(args)
    started = time.perf_counter()
    load = machine.LoadMeter.start()
    results = measure(args, profile, started)
    results["machine"]["foreign_cores"] = load.foreign_cores()
    results["dask"] = dask_results(args.out)  # measured by dask_cluster.py, kept in the report
    results["targets"] = check_targets(results)
    results["mode"] = "quick" if args.quick else "full"
    if args.sizes or args.budget or args.ops != list(OPERATIONS):
        results["mode"] += ", customised"
    results["command"] = shlex.join(["python", "benchmarks/run.py", *_measuring(argv)])
    results["elapsed_s"] = time.perf_counter() - started

    text = render(results)
    from accuracy import existing_section  # the Accuracy section is accuracy.py's: keep it

    kept = [section for section in (dask_section(args.out), existing_section(args.out)) if section]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text + "".join("\n" + section.rstrip("\n") + "\n" for section in kept))
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    print(text)
    _log(f"wrote {args.out}", started)
    for t in results["targets"]:
        print(f"{t['status']:<5} {t['name']}: {t['measured']} (goal {t['goal']})")
    missed = any(t["status"] == "MISS" for t in results["targets"])
    return 1 if args.strict and missed else 0


if __name__ == "__main__":
    sys.exit(main())
