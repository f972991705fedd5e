"""Start-up costs, each measured in fresh interpreter processes (median of several).

- import: ``import numpy``, then ``import quatlearn`` on top of it, timed inside the
  process (interpreter start-up excluded); also whether sympy or numba got imported.
- first call: a fresh process imports quatlearn and times its first batched calls,
  after one discarded process has filled the numba cache (warm cache).
- ``-X importtime`` names the slowest modules quatlearn pulls in, for diagnosis.

>>> imports(runs=1, env=dict(os.environ)).numpy_ms > 0    # doctest: +SKIP
True
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from dataclasses import dataclass, field

_IMPORT_PROBE = """
import json, sys, time
t0 = time.perf_counter()
import numpy
t1 = time.perf_counter()
import quatlearn
t2 = time.perf_counter()
print(json.dumps({"numpy": t1 - t0, "quatlearn": t2 - t1,
                  "sympy": "sympy" in sys.modules, "numba": "numba" in sys.modules}))
"""

_FIRST_CALL_PROBE = """
import json, sys, time
t0 = time.perf_counter()
import numpy as np
import quatlearn
t1 = time.perf_counter()
rng = np.random.default_rng(1)
small, large = rng.standard_normal((1000, 4)), rng.standard_normal((1_000_000, 4))
v, angles = rng.standard_normal((1000, 3)), rng.standard_normal(1000)
calls = [
    ("first multiply N=1e3", lambda: quatlearn.multiply(small, small)),
    ("first multiply N=1e6", lambda: quatlearn.multiply(large, large)),
    ("first rotate N=1e3", lambda: quatlearn.rotate(small, v)),
    ("first to_matrix N=1e3", lambda: quatlearn.to_matrix(small)),
    ("first from_rpy N=1e3", lambda: quatlearn.from_rpy(angles, angles, angles)),
]
seconds = {"import numpy, quatlearn": t1 - t0}
for name, call in calls:
    start = time.perf_counter()
    call()
    seconds[name] = time.perf_counter() - start
print(json.dumps({"seconds": seconds, "numba": "numba" in sys.modules}))
"""

_NUMBA_PROBE = """
import json, time
t0 = time.perf_counter()
import numpy
t1 = time.perf_counter()
import numba
print(json.dumps({"numba": time.perf_counter() - t1}))
"""


@dataclass(frozen=True)
class ImportTimes:
    numpy_ms: float
    quatlearn_extra_ms: float
    runs: int
    loads_sympy: bool
    loads_numba: bool
    slowest: list[tuple[str, float]] = field(default_factory=list)  # (module, cumulative ms)


@dataclass(frozen=True)
class FirstCall:
    backend: str
    seconds: dict[str, float]  # median per step; the first batched call is "first multiply N=1e3"
    runs: int
    numba_loaded: bool
    numba_import_ms: float | None


def _probe(code: str, env: dict[str, str], *args: str) -> tuple[dict, str]:
    done = subprocess.run(
        [sys.executable, *args, "-c", code],
        check=False,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    if done.returncode != 0:
        raise RuntimeError(done.stderr.strip().splitlines()[-1] if done.stderr else "failed")
    return json.loads(done.stdout.strip().splitlines()[-1]), done.stderr


def _slowest_imports(stderr: str, top: int = 5) -> list[tuple[str, float]]:
    """Top-level modules imported after numpy, by cumulative time (``-X importtime``)."""
    found, seen_numpy = [], False
    for line in stderr.splitlines():
        if not line.startswith("import time:") or "imported package" in line:
            continue
        _, cumulative, name = line[len("import time:") :].split("|")
        top_level = not name[1:].startswith(" ")
        if top_level and seen_numpy:
            found.append((name.strip(), int(cumulative) / 1000))
        seen_numpy = seen_numpy or (top_level and name.strip() == "numpy")
    return sorted(found, key=lambda item: -item[1])[:top]


def imports(runs: int, env: dict[str, str]) -> ImportTimes:
    """Median import times over ``runs`` fresh processes."""
    _probe(_IMPORT_PROBE, env)  # byte-compile once, outside the measurement
    results = [_probe(_IMPORT_PROBE, env)[0] for _ in range(runs)]
    _, stderr = _probe(_IMPORT_PROBE, env, "-X", "importtime")
    return ImportTimes(
        numpy_ms=statistics.median(r["numpy"] for r in results) * 1e3,
        quatlearn_extra_ms=statistics.median(r["quatlearn"] for r in results) * 1e3,
        runs=runs,
        loads_sympy=any(r["sympy"] for r in results),
        loads_numba=any(r["numba"] for r in results),
        slowest=_slowest_imports(stderr),
    )


def first_call(runs: int, env: dict[str, str], backend: str) -> FirstCall:
    """Median first-call times in fresh processes with ``QUATLEARN_BACKEND=backend``."""
    env = {**env, "QUATLEARN_BACKEND": backend}
    _probe(_FIRST_CALL_PROBE, env)  # fills the numba cache
    results = [_probe(_FIRST_CALL_PROBE, env)[0] for _ in range(runs)]
    numba_ms = None
    if backend == "numba":
        numba_ms = (
            statistics.median(_probe(_NUMBA_PROBE, env)[0]["numba"] for _ in range(runs)) * 1e3
        )
    steps = results[0]["seconds"]
    return FirstCall(
        backend=backend,
        seconds={step: statistics.median(r["seconds"][step] for r in results) for step in steps},
        runs=runs,
        numba_loaded=all(r["numba"] for r in results),
        numba_import_ms=numba_ms,
    )
