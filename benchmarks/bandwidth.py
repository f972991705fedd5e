"""This machine's memory bandwidth: the STREAM triad ``a = b + s c``, on all cores.

The triad runs as a numba ``parallel=True`` loop (one pass, 3 x 8 bytes per element,
counted as STREAM counts them: no write-allocate) and reports the best of several
runs, as STREAM does. Without numba it falls back to NumPy, single-threaded and in
two passes (``a = s c; a += b``: 5 x 8 bytes per element), which underestimates the
parallel figure.

The bandwidth limit of an operation is then ``bytes it must move / bandwidth``.

>>> r = measure(n=100_000, repeats=2)                  # doctest: +SKIP
>>> r.method, r.gb_per_s > 1
('numba parallel triad', True)
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Bandwidth:
    method: str
    gb_per_s: float  # best run, 1e9 bytes per second
    median_gb_per_s: float
    n: int  # elements per array
    threads: int
    numba_threading_layer: str
    numba_svml: bool | None


def _numba_triad():
    from numba import njit, prange

    @njit(parallel=True, cache=True)
    def triad(a, b, c, s):
        for i in prange(a.shape[0]):
            a[i] = b[i] + s * c[i]

    return triad


def _numpy_triad(a: np.ndarray, b: np.ndarray, c: np.ndarray, s: float) -> None:
    np.multiply(c, s, out=a)
    np.add(a, b, out=a)


def measure(n: int = 20_000_000, repeats: int = 10, use_numba: bool = True) -> Bandwidth:
    """Triad bandwidth on arrays of ``n`` float64 (make them far larger than the caches)."""
    a, b, c = np.zeros(n), np.ones(n), np.full(n, 2.0)
    triad, method, bytes_per_element = _numpy_triad, "numpy two-pass triad (fallback)", 40
    threads, layer, svml = 1, "none", None
    if use_numba:
        try:
            import numba

            triad, method, bytes_per_element = _numba_triad(), "numba parallel triad", 24
        except ImportError:
            pass
    triad(a, b, c, 3.0)
    seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        triad(a, b, c, 3.0)
        seconds.append(time.perf_counter() - start)
    if triad is not _numpy_triad:
        threads = numba.get_num_threads()
        layer = numba.threading_layer()
        svml = bool(numba.config.USING_SVML)
    moved = bytes_per_element * n
    return Bandwidth(
        method=method,
        gb_per_s=moved / min(seconds) / 1e9,
        median_gb_per_s=moved / float(np.median(seconds)) / 1e9,
        n=n,
        threads=threads,
        numba_threading_layer=layer,
        numba_svml=svml,
    )
