"""Median wall time per call, with a time budget per measurement.

One untimed call sizes the loop (the caller may pass the time of its own warm-up
call instead, saving a call when one call takes seconds), then ``samples`` timings
of ``loops`` calls each; the result is the median per call. Garbage collection is off while timing (``timeit`` does that).

>>> t = median_time(timeit.Timer("x + 1", globals={"x": 1}), budget=0.01)
>>> t.seconds < 1e-5 and t.samples >= 3
True
"""

from __future__ import annotations

import math
import statistics
import timeit
from dataclasses import dataclass

SLOW = 0.5  # seconds


@dataclass(frozen=True)
class Timing:
    seconds: float  # median per call
    best: float  # fastest sample, per call
    samples: int
    loops: int  # calls per sample


def median_time(
    timer: timeit.Timer,
    budget: float,
    *,
    min_samples: int = 3,
    max_samples: int = 7,
    sample_time: float = 0.005,
    estimate: float | None = None,
) -> Timing:
    """Median seconds per call of ``timer``, spending about ``budget`` seconds.

    ``estimate`` (seconds of a warm-up call) is trusted only when it is slow, above
    ``SLOW``: a fast warm-up call may have been dominated by compilation.
    """
    if estimate is None or estimate < SLOW:
        estimate = timer.timeit(1)
    if estimate < sample_time / 10:
        estimate = timer.timeit(10) / 10
    estimate = max(estimate, 1e-9)
    loops = max(1, math.ceil(sample_time / estimate))
    samples = min(max_samples, max(min_samples, int(budget / (loops * estimate))))
    per_call = [t / loops for t in timer.repeat(repeat=samples, number=loops)]
    return Timing(statistics.median(per_call), min(per_call), samples, loops)
