"""Median wall time per call, with a time budget per measurement.

One call sizes the loop (when the caller's own warm-up call was slow and this one
is as slow, it counts as a sample: a call of seconds is not repeated needlessly),
then ``samples`` timings of ``loops`` calls each; the result is the median per call. Garbage collection is off while timing (``timeit`` does that).

>>> t = median_time(timeit.Timer("x + 1", globals={"x": 1}), Budget(0.01))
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
class Budget:
    """About ``seconds`` per measurement, in samples of at least ``sample_time`` each."""

    seconds: float
    sample_time: float = 0.01


@dataclass(frozen=True)
class Timing:
    seconds: float  # median per call
    best: float  # fastest sample, per call
    samples: int
    loops: int  # calls per sample


def median_time(
    timer: timeit.Timer,
    budget: Budget,
    *,
    min_samples: int = 3,
    max_samples: int = 11,
    estimate: float | None = None,
) -> Timing:
    """Median seconds per call of ``timer``, within ``budget``.

    ``estimate`` is the time of the caller's warm-up call. When it was slow (above
    ``SLOW``) one more call tells whether the call is slow (that call then counts as
    the first sample) or the warm-up was compiling or loading a kernel.
    """
    kept: list[float] = []
    probe = timer.timeit(1)
    if estimate is not None and estimate >= SLOW and probe >= estimate / 2:
        kept = [probe]
    estimate = probe
    sample_time = budget.sample_time
    if estimate < sample_time / 10:
        estimate = timer.timeit(10) / 10
    estimate = max(estimate, 1e-9)
    loops = max(1, math.ceil(sample_time / estimate))
    samples = min(max_samples, max(min_samples, int(budget.seconds / (loops * estimate))))
    if loops > 1:
        kept = []
    timed = timer.repeat(repeat=samples - len(kept), number=loops)
    per_call = kept + [t / loops for t in timed]
    return Timing(statistics.median(per_call), min(per_call), samples, loops)
    return Timing(statistics.median(per_call), min(per_call), samples, loops)
