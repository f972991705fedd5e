"""ns per step of integrating q̇ = ½ q ω: quatlearn.motion.integrate (Numba scan over the
generated step kernels) against a scipy loop (``Rotation`` composition per step) and a
numpy-quaternion loop (``q * exp(ω Δt/2)`` per step, quaternion dtype).

    .venv/bin/python benchmarks/motion.py            # about 30 s
    .venv/bin/python benchmarks/motion.py --quick    # smaller sizes, a smoke run
    .venv/bin/python benchmarks/motion.py --first-call  # seconds to a first integrate, fresh processes

Cases: one trajectory of 1e6 steps, and 1e3 trajectories × 1e3 steps. Each number is the
median of ``--repeats`` runs (after one warm-up run, which compiles the Numba scan). The
Python loops of the peers cost the same per step whatever the length, so on the 1e6-step
trajectory they are timed on a prefix (``--loop-steps``) and reported per step.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from quatlearn import motion  # noqa: E402


def _median_seconds(run, repeats: int) -> float:
    run()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _ours(method):
    def make(q0, omega, dt):
        return lambda: motion.integrate(q0, omega, dt, method=method)
    return make


def _scipy(q0, omega, dt):
    from scipy.spatial.transform import Rotation

    def run():
        r = Rotation.from_quat(q0[..., [1, 2, 3, 0]])
        for k in range(omega.shape[-2]):
            r = r * Rotation.from_rotvec(omega[..., k, :] * dt)
        return r
    return run


def _numpy_quaternion(q0, omega, dt):
    import quaternion

    def run():
        q = quaternion.as_quat_array(q0)
        half = quaternion.as_quat_array(np.concatenate([np.zeros(omega.shape[:-1] + (1,)), omega * dt / 2], -1))
        increments = np.exp(half)
        for k in range(omega.shape[-2]):
            q = q * increments[..., k]
        return q
    return run


#: a fresh process's first integrate of each method (the Numba scans load from the disk cache)
FIRST_CALL = """
import time
import numpy as np
from quatlearn import motion
for method in motion.METHODS:
    start = time.perf_counter()
    motion.integrate(np.array([1.0, 0, 0, 0]), np.full((10, 3), 0.1), 0.01, method=method)
    print(f"{method} {time.perf_counter() - start:.2f}")
"""


def first_calls(processes: int) -> None:
    """Seconds to the first integrate per method in ``processes`` fresh processes, one after
    the other: the first may compile (and fill Numba's cache), the others should load."""
    print("| process | " + " | ".join(f"first {m} (s)" for m in motion.METHODS) + " |")
    print("|---|" + "---|" * len(motion.METHODS))
    for k in range(processes):
        done = subprocess.run([sys.executable, "-c", FIRST_CALL], capture_output=True, text=True, check=True,
                              cwd=Path(__file__).resolve().parents[1])
        seconds = dict(line.split() for line in done.stdout.splitlines())
        print(f"| {k + 1} | " + " | ".join(seconds[m] for m in motion.METHODS) + " |", flush=True)


CONTENDERS = {
    "quatlearn exact": _ours("exact"),
    "quatlearn euler": _ours("euler"),
    "quatlearn rk4": _ours("rk4"),
    "scipy loop": _scipy,
    "numpy-quaternion loop": _numpy_quaternion,
}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="1e4 steps and 100 x 100: a smoke run")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--loop-steps", type=int, default=20_000, help="prefix timed for the peers' loops")
    parser.add_argument("--first-call", type=int, nargs="?", const=2, metavar="PROCESSES",
                        help="time the first integrate in fresh processes instead (default 2)")
    args = parser.parse_args(argv)
    if args.first_call:
        first_calls(args.first_call)
        return 0
    long_steps, batch = (10_000, 100) if args.quick else (1_000_000, 1_000)
    rng = np.random.default_rng(0)
    cases = [(f"1 trajectory x {long_steps:.0e} steps", rng.normal(size=(long_steps, 3)),
              np.array([1.0, 0.0, 0.0, 0.0])),
             (f"{batch:.0e} trajectories x {batch:.0e} steps", rng.normal(size=(batch, batch, 3)),
              np.tile([1.0, 0.0, 0.0, 0.0], (batch, 1)))]
    dt = 1e-3
    print(f"| case | contender | ns per step (median of {args.repeats}) |")
    print("|---|---|---|")
    for label, omega, q0 in cases:
        for name, make in CONTENDERS.items():
            timed = omega
            if omega.ndim == 2 and not name.startswith("quatlearn"):
                timed = omega[: min(args.loop_steps, omega.shape[0])]
            seconds = _median_seconds(make(q0, timed, dt), args.repeats)
            per_step = seconds / (timed.shape[0] if timed.ndim == 2 else timed.shape[0] * timed.shape[1])
            note = f" (prefix of {timed.shape[0]} steps)" if timed is not omega else ""
            print(f"| {label} | {name}{note} | {per_step * 1e9:.1f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
