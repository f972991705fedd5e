"""Which generated batched kernels run: Numba's fused loops (default) or NumPy's.

``QUATLEARN_BACKEND=numpy|numba`` chooses; without it, numba is used when it imports
and NumPy otherwise. Numba is imported and each kernel compiled on first use, never
at ``import quatlearn``. Compiled kernels are cached on disk (``cache=True``): next to
the generated source when that is writable, else in numba's user cache directory;
where neither is writable the kernel is compiled without a cache instead of failing.

Each generated kernel is one ``prange`` loop, compiled twice: batches of at least
:data:`PARALLEL_THRESHOLD` rows use it compiled with ``parallel=True``; smaller ones the
same source compiled serially (``prange`` is then ``range``), whose call overhead is lower;
each under a name of its own, so that numba's disk cache keeps them apart.
Kernels keep strict IEEE arithmetic (no fast-math, no fused multiply-add), so every
target rounds the same way: the batched product of two unit-basis quaternions is exact,
as it is in Python and C. The one exception is sin/cos: the kernels evaluate them as
vectorisable polynomials (:mod:`quatlearn.codegen.sincos`, within an ulp of the exact
value, like ``math.sin``), which may round to the neighbouring double. They are
compiled with ``error_model="numpy"`` (a division by zero gives inf or NaN instead of
raising), as ``parallel=True`` does anyway: zero and non-finite inputs are counted by the
kernels themselves and reported by ``quatlearn._batched``.
"""

from __future__ import annotations

import os
from functools import lru_cache
from types import FunctionType, ModuleType

#: rows from which the parallel kernels pay for their thread start-up (measured in benchmarks/)
PARALLEL_THRESHOLD = 20_000
ENVIRONMENT_VARIABLE = "QUATLEARN_BACKEND"
BACKENDS = ("numba", "numpy")


@lru_cache(maxsize=1)
def name() -> str:
    """The active backend: ``"numba"`` or ``"numpy"``."""
    chosen = os.environ.get(ENVIRONMENT_VARIABLE, "").strip().lower()
    if chosen and chosen not in BACKENDS:
        raise ValueError(
            f"{ENVIRONMENT_VARIABLE} must be one of {', '.join(BACKENDS)}; got {chosen!r}"
        )
    if chosen == "numpy":
        return "numpy"
    try:
        import numba  # noqa: F401
    except ImportError:
        if chosen == "numba":
            raise
        return "numpy"
    return "numba"


@lru_cache(maxsize=1)
def numpy_kernels() -> ModuleType:
    from ._generated import batched_numpy

    return batched_numpy


@lru_cache(maxsize=None)
def numba_kernel(function: str, parallel: bool):
    """The generated Numba kernel ``function`` compiled serially or with ``parallel=True``."""
    import numba

    from ._generated import batched_numba

    source = _variant(getattr(batched_numba, function), "parallel" if parallel else "serial")
    options = {"parallel": parallel, "error_model": "numpy"}
    try:
        return numba.njit(cache=True, **options)(source)
    except RuntimeError:  # numba found no writable cache directory
        return numba.njit(cache=False, **options)(source)


def _variant(function: FunctionType, variant: str) -> FunctionType:
    """``function`` under the qualified name ``<name>.<variant>``. Numba's on-disk cache
    names its files by qualified name and keys them by signature and CPU, not by options
    such as ``parallel`` (https://github.com/numba/numba/issues/6845): the serial and the
    parallel compilation of one function would share a cache entry, and whichever was
    cached first would serve both — a parallel call running on one thread, or a small call
    paying for a thread launch."""
    copy = FunctionType(function.__code__, function.__globals__, function.__name__,
                        function.__defaults__, function.__closure__)
    copy.__qualname__ = f"{function.__qualname__}.{variant}"
    copy.__doc__, copy.__module__ = function.__doc__, function.__module__
    return copy
