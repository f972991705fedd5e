"""The batched backend: numba compiled lazily and cached on disk, with a no-cache fallback."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np

from quatlearn import _backend


def test_kernels_compile_without_a_cache_where_nothing_is_writable(monkeypatch):
    import numba

    from quatlearn._generated import batched_numba  # noqa: F401 - its own helpers' njit, before the patch

    calls = []
    real_njit = numba.njit

    def njit_without_writable_cache(*function, **options):
        if function:  # numba's own internal uses
            return real_njit(*function, **options)
        calls.append(options["cache"])
        if options["cache"]:
            raise RuntimeError("cannot cache function 'multiply': no locator available")
        return real_njit(**options)

    monkeypatch.setattr(numba, "njit", njit_without_writable_cache)
    _backend.numba_kernel.cache_clear()
    try:
        kernel = _backend.numba_kernel("multiply", False)
        out = np.empty(4)
        counts = kernel(np.eye(4)[1], np.eye(4)[2], out)
    finally:
        _backend.numba_kernel.cache_clear()
    assert calls == [True, False]
    assert out.tolist() == [0.0, 0.0, 0.0, 1.0]
    assert counts == (0, 0), "no row held inf, NaN or a zero"


def test_a_second_process_loads_compiled_kernels_from_the_disk_cache():
    code = (
        "import quatlearn as ql\n"
        "from quatlearn import _backend\n"
        "ql.rotate([[1, 0, 0, 0]], [[1, 2, 3]])\n"
        "stats = _backend.numba_kernel('rotate', False).stats\n"
        "print(sum(stats.cache_hits.values()), sum(stats.cache_misses.values()))"
    )
    def hits_and_misses():
        printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                 check=True).stdout
        return [int(n) for n in printed.split()]

    hits_and_misses()  # compiles (or loads) and stores in the cache
    assert hits_and_misses() == [1, 0], "the second process compiled again"


def test_the_serial_and_the_parallel_kernel_never_share_a_cache_entry(tmp_path):
    """Numba keys its disk cache by function name, signature and CPU, not by ``parallel=``:
    compiled under one name, the variant cached first would serve the other (a parallel call
    at N = 1e7 ran on one thread, 1.8× slower). Each variant must miss the other's entry and
    then hit its own, in fresh processes sharing one cache folder."""
    code = (
        "import sys, numpy as np\n"
        "from quatlearn import _backend\n"
        "kernel = _backend.numba_kernel('conjugate', sys.argv[1] == 'parallel')\n"
        "kernel(np.arange(8.0), np.empty(8))\n"
        "print(sum(kernel.stats.cache_hits.values()), sum(kernel.stats.cache_misses.values()))"
    )
    environment = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}

    def hits_and_misses(variant):
        printed = subprocess.run([sys.executable, "-c", code, variant], capture_output=True, text=True,
                                 check=True, env=environment).stdout
        return [int(n) for n in printed.split()]

    assert hits_and_misses("serial") == [0, 1]  # an empty cache: compiled and stored
    assert hits_and_misses("parallel") == [0, 1], "the parallel kernel loaded the serial one"
    assert hits_and_misses("serial") == [1, 0] and hits_and_misses("parallel") == [1, 0]
