"""Time the grader with the real CLI: one submission per set (cold and warm), and a folder.

    python benchmarks/bench_grading.py [--sets 01 03] [--runs 5] [--count 100] [--jobs 2] [--no-batch]

**single** — for every set (or ``--sets``), its solution.py through
``python -m quatlearn check FILE`` and ``python -m quatlearn grade SET FILE --json``:
*cold* with ``QUATLEARN_CACHE_DIR`` pointing at an empty folder (the reference trees are
derived with sympy), *warm* as the median of ``--runs`` runs once the cache is written (what
a student, and every Gradescope submission after ``quatlearn exercise prepare``, gets).
Goals: check ≤ 2 s, grade --json ≤ 3 s warm, on 2 cores.

**batch** — ``--count`` submissions of ``--batch-set`` — a class-like mix of right answers
(the set's solution), untouched templates (``student.py`` and ``student.ipynb``) and
solutions with one answer broken — graded by ``python -m quatlearn grade SET DIR --out OUT
--jobs N`` end to end, start-up and the reference answers included: throughput, the median
and slowest time per submission (each result's ``execution_time``) and the scores.

Times are wall-clock seconds of the whole command, interpreter start-up included.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXERCISES = ROOT / "exercises"
GOALS = {"check": 2.0, "grade": 3.0}

#: appended to a solution to break one answer (a realistic partial submission)
BREAKERS = (
    "\nROTATION_QUATERNION = None\n",
    "\ndef rotate(q, v):\n    return tuple(v)\n",
    "\ndef from_axis_angle(axis, angle):\n    raise ValueError('not sure')\n",
)


def make_submissions(set_dir: Path, folder: Path, count: int) -> None:
    """``count`` submissions: 60 % right, 20 % templates, 20 % with one answer broken."""
    solution = (set_dir / "solution.py").read_text(encoding="utf-8")
    for index in range(count):
        kind = index % 10
        if kind < 6:
            (folder / f"right{index:03d}.py").write_text(solution, encoding="utf-8")
        elif kind == 6:
            shutil.copy(set_dir / "student.py", folder / f"template{index:03d}.py")
        elif kind == 7:
            shutil.copy(set_dir / "student.ipynb", folder / f"notebook{index:03d}.ipynb")
        else:
            broken = solution + BREAKERS[index % len(BREAKERS)]
            (folder / f"partial{index:03d}.py").write_text(broken, encoding="utf-8")


def timed(command: list[str], cache: Path) -> float:
    """Seconds ``command`` takes with the grading cache in ``cache`` (fails loudly)."""
    env = {**os.environ, "QUATLEARN_CACHE_DIR": str(cache)}
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    seconds = time.perf_counter() - started
    if done.returncode not in (0, 1):  # 1: the submission lost points, still a timing
        raise SystemExit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")
    return seconds


def single(set_dir: Path, runs: int, scratch: Path) -> dict[str, float]:
    """Cold and warm (median of ``runs``) seconds of check and of grade --json for one set."""
    solution = str(set_dir / "solution.py")
    commands = {"check": [sys.executable, "-m", "quatlearn", "check", solution],
                "grade": [sys.executable, "-m", "quatlearn", "grade", str(set_dir), solution, "--json"]}
    row = {}
    for what, command in commands.items():
        cache = Path(tempfile.mkdtemp(prefix="cache-", dir=scratch))
        row[f"{what} cold"] = timed(command, cache)  # writes the cache
        row[f"{what} warm"] = statistics.median(timed(command, cache) for _ in range(runs))
    return row


def batch(set_dir: Path, count: int, jobs: int, scratch: Path) -> None:
    folder, out = scratch / "submissions", scratch / "out"
    folder.mkdir()
    make_submissions(set_dir, folder, count)
    command = [sys.executable, "-m", "quatlearn", "grade", str(set_dir), str(folder),
               "--out", str(out), "--jobs", str(jobs)]
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - started
    results = [json.loads(p.read_text()) for p in sorted(out.glob("*.json"))]
    if not results:
        raise SystemExit(f"batch grading wrote no results ({done.returncode}):\n{done.stdout}\n{done.stderr}")
    seconds = [r.get("execution_time", 0.0) for r in results]
    scores = Counter(f"{r['score']:g}/{r['extra_data']['max_score']:g}" for r in results)
    print(f"\nbatch: set {set_dir.name}, {len(results)} submissions, --jobs {jobs}")
    print(f"wall time {wall:.1f} s (start-up and reference answers included)")
    print(f"throughput {len(results) / wall:.2f} submissions per second")
    print(f"per submission: median {statistics.median(seconds):.2f} s, slowest {max(seconds):.2f} s")
    print("scores: " + ", ".join(f"{score} ×{n}" for score, n in sorted(scores.items())))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="*", help="set names or prefixes (default: every set)")
    parser.add_argument("--runs", type=int, default=5, help="warm runs per command (median)")
    parser.add_argument("--batch-set", default="03-rotation", help="set of the batch (default 03-rotation)")
    parser.add_argument("--count", type=int, default=100, help="submissions in the batch")
    parser.add_argument("--jobs", type=int, default=2, help="submissions graded at once in the batch")
    parser.add_argument("--no-batch", action="store_true", help="only the single-submission timings")
    args = parser.parse_args()
    every = sorted(p for p in EXERCISES.iterdir() if (p / "solution.py").is_file())
    chosen = [p for p in every if not args.sets or any(p.name.startswith(s) for s in args.sets)]
    with tempfile.TemporaryDirectory(prefix="quatlearn-bench-") as scratch:
        columns = ["check cold", "check warm", "grade cold", "grade warm"]
        print(f"{'set':<26}" + "".join(f"{c:>12}" for c in columns) + "   (seconds; warm: median of "
              f"{args.runs}; goals: check ≤ {GOALS['check']:g}, grade ≤ {GOALS['grade']:g} warm)")
        for set_dir in chosen:
            row = single(set_dir, args.runs, Path(scratch))
            met = all(row[f"{what} warm"] <= goal for what, goal in GOALS.items())
            print(f"{set_dir.name:<26}" + "".join(f"{row[c]:>12.2f}" for c in columns)
                  + ("   goals met" if met else "   over a goal"), flush=True)
        if not args.no_batch:
            batch(EXERCISES / args.batch_set, args.count, args.jobs, Path(scratch))
    return 0


if __name__ == "__main__":
    sys.exit(main())
