"""Grade a folder of submissions with the real CLI and report submissions per second.

    python benchmarks/bench_grading.py [--set 03-rotation] [--count 100] [--jobs 2]

Builds ``--count`` submissions of one exercise set — a class-like mix of right answers
(the set's solution), untouched templates (``student.py`` and ``student.ipynb``) and
solutions with one answer broken — then times
``python -m quatlearn grade SET DIR --out OUT --jobs N`` end to end, start-up and the
reference answers included. Prints the throughput, the median and slowest time per
submission (from each result's ``execution_time``) and the score distribution.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", default="03-rotation", help="exercise set (default 03-rotation)")
    parser.add_argument("--count", type=int, default=100, help="number of submissions")
    parser.add_argument("--jobs", type=int, default=2, help="submissions graded at once")
    args = parser.parse_args()
    set_dir = ROOT / "exercises" / args.set
    with tempfile.TemporaryDirectory(prefix="quatlearn-bench-") as scratch:
        folder, out = Path(scratch) / "submissions", Path(scratch) / "out"
        folder.mkdir()
        make_submissions(set_dir, folder, args.count)
        command = [
            sys.executable,
            "-m",
            "quatlearn",
            "grade",
            str(set_dir),
            str(folder),
            "--out",
            str(out),
            "--jobs",
            str(args.jobs),
            "--seed",
            "1",
        ]
        started = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, check=False)
        wall = time.perf_counter() - started
        if done.returncode != 0:
            print(done.stdout, done.stderr, file=sys.stderr)
            return 1
        results = [json.loads(p.read_text()) for p in sorted(out.glob("*.json"))]
    seconds = [r.get("execution_time", 0.0) for r in results]
    scores = Counter(f"{r['score']:g}/{r['extra_data']['max_score']:g}" for r in results)
    print(f"set {args.set}: {len(results)} submissions, --jobs {args.jobs}")
    print(f"wall time {wall:.1f} s (start-up and reference answers included)")
    print(f"throughput {len(results) / wall:.2f} submissions per second")
    print(
        f"per submission: median {statistics.median(seconds):.2f} s, slowest {max(seconds):.2f} s"
    )
    print("scores: " + ", ".join(f"{score} ×{n}" for score, n in sorted(scores.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
