"""The machine a run measured: CPU, cores, memory, Python and library versions.

Standard library only; the workers report numpy's and numba's own view (BLAS,
SIMD, threading layer) with the bandwidth.

>>> describe()["cores"] >= 1
True
"""

from __future__ import annotations

import os
import platform
import resource
import subprocess
import time
from dataclasses import dataclass
from importlib import metadata

DISTRIBUTIONS = (
    "quatlearn",
    "numpy",
    "numba",
    "llvmlite",
    "scipy",
    "numpy-quaternion",
    "quaternionic",
    "pyquaternion",
    "transforms3d",
    "intel-cmplr-lib-rt",
)

#: OpenBLAS variables set on some machines here; they slow a current numpy, so the
#: runner removes both from its workers' environment (never from tests or CI)
OPENBLAS_VARIABLES = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _memory_gib() -> float | None:
    try:
        with open("/proc/meminfo") as meminfo:
            kib = int(meminfo.readline().split()[1])
        return round(kib / 2**20, 1)
    except (OSError, ValueError, IndexError):
        return None


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def _commit() -> str:
    """The work tree's commit, with ``+changes`` when it differs from it ("unknown" outside git)."""
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        head = subprocess.run(
            ["git", "-C", here, "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", here, "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + (" +changes" if dirty else "")


def describe() -> dict:
    """A JSON-ready description of this machine and the installed libraries."""
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {
        "cpu": _cpu_model(),
        "cores": os.cpu_count(),
        "usable_cores": usable,
        "memory_gib": _memory_gib(),
        "os": platform.platform(),
        "python": platform.python_version(),
        "versions": {name: _version(name) for name in DISTRIBUTIONS},
        "commit": _commit(),
        "openblas_environment": {name: os.environ.get(name) for name in OPENBLAS_VARIABLES},
    }


def worker_environment() -> dict[str, str]:
    """This environment without the OpenBLAS overrides (see ``OPENBLAS_VARIABLES``)."""
    return {k: v for k, v in os.environ.items() if k not in OPENBLAS_VARIABLES}


def _busy_seconds() -> float | None:
    """CPU seconds all processes have spent busy since boot (``/proc/stat``)."""
    try:
        with open("/proc/stat") as stat:
            fields = [int(x) for x in stat.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)  # idle + iowait
    return (sum(fields[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def _own_seconds() -> float:
    return sum(
        usage.ru_utime + usage.ru_stime
        for usage in (
            resource.getrusage(resource.RUSAGE_SELF),
            resource.getrusage(resource.RUSAGE_CHILDREN),
        )
    )


@dataclass(frozen=True)
class LoadMeter:
    """Measures how many cores *other* processes kept busy while the benchmark ran."""

    wall: float
    busy: float | None
    own: float

    @classmethod
    def start(cls) -> LoadMeter:
        return cls(time.perf_counter(), _busy_seconds(), _own_seconds())

    def foreign_cores(self) -> float | None:
        """Average cores used by other processes since ``start`` (None where unknown)."""
        busy = _busy_seconds()
        if busy is None or self.busy is None:
            return None
        wall = time.perf_counter() - self.wall
        return max(0.0, (busy - self.busy) - (_own_seconds() - self.own)) / wall


def wait_until_idle(max_wait: float, threshold: float = 0.15, window: float = 5.0) -> float:
    """Wait (up to ``max_wait`` s) until other processes use under ``threshold`` cores over
    ``window`` s; returns the seconds waited. This process is asleep meanwhile."""
    started = time.perf_counter()
    while time.perf_counter() - started < max_wait:
        before = _busy_seconds()
        if before is None:
            break
        time.sleep(window)
        if (_busy_seconds() - before) / window < threshold:
            break
    return time.perf_counter() - started
