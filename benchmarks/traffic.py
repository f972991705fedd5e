"""Each operation's traffic floor: a kernel that moves what it moves and computes nothing.

For an operation with inputs of ``a``, ``b``, … doubles per row writing ``w`` doubles, the
floor kernel is built like the generated Numba kernels (``parallel=True``, blocks of 1024
rows, each block's rows indexed from 0) but each row only loads every component of every
input and stores ``w`` sums of those loads (every load is used, so none is dropped). A
generated kernel as fast as its floor has nothing left to gain from its instructions: what
remains between it and the bandwidth limit is how this machine serves that pattern of
loads and stores (write-allocate, strided rows), not the arithmetic.

>>> print(floor_source((4,), 2).splitlines()[-2])
            out_block[2*i + 0] = x0 + x2
"""

from __future__ import annotations

import time

import numpy as np

from cases import OPERATIONS, make_inputs

BLOCK = 1024


def floor_source(inputs: tuple[int, ...], writes: int) -> str:
    """The floor kernel's Python source (``def floor(a0, a1, …, out)``)."""
    names = [f"a{j}" for j in range(len(inputs))]
    lines = [f"def floor({', '.join(names)}, out):",
             f"    rows = out.shape[0] // {writes}",
             f"    for block in prange((rows + {BLOCK - 1}) // {BLOCK}):",
             f"        start = block * {BLOCK}",
             f"        stop = min(start + {BLOCK}, rows)"]
    lines += [f"        b{j} = a{j}[{width}*start:{width}*stop]" for j, width in enumerate(inputs)]
    lines += [f"        out_block = out[{writes}*start:{writes}*stop]", "        for i in range(stop - start):"]
    loads = []
    for j, width in enumerate(inputs):
        for k in range(width):
            lines.append(f"            x{len(loads)} = b{j}[{width}*i + {k}]")
            loads.append(f"x{len(loads)}")
    for k in range(writes):
        used = loads[k::writes] or [loads[k % len(loads)]]
        lines.append(f"            out_block[{writes}*i + {k}] = {' + '.join(used)}")
    return "\n".join(lines) + "\n"


def _compiled(op: str):
    from numba import njit, prange

    namespace = {"prange": prange}
    exec(floor_source(OPERATIONS[op].inputs, OPERATIONS[op].writes), namespace)  # noqa: S102 - our own text
    return njit(parallel=True, error_model="numpy")(namespace["floor"])


def measure(n: int, repeats: int, ops: list[str]) -> dict:
    """``{op: {"ns_per_element", "best_ns_per_element", "ours_ns_per_element"}}``: the floor
    kernel and quatlearn's ``out=`` call on the same inputs (``n`` rows), timed alternately
    ``repeats`` times after a warm-up call of each, so that both meet the same moment of the
    machine (a shared VM's bandwidth moves between runs); medians, and the floor's fastest."""
    import quatlearn as ql

    from ours import _SIGNATURES, _case_factory

    inputs = make_inputs(n)
    found = {}
    for op in ops:
        kernel = _compiled(op)
        ours = _case_factory(ql, op, with_out=True)(inputs).call
        arrays = [np.ascontiguousarray(a).ravel() for a in _SIGNATURES[op][1](inputs)]
        out = np.empty(n * OPERATIONS[op].writes)
        kernel(*arrays, out)
        ours()
        floor_s, ours_s = [], []
        for _ in range(repeats):
            floor_s.append(_seconds(lambda: kernel(*arrays, out)))
            ours_s.append(_seconds(ours))
        found[op] = {"ns_per_element": float(np.median(floor_s)) / n * 1e9,
                     "best_ns_per_element": min(floor_s) / n * 1e9,
                     "ours_ns_per_element": float(np.median(ours_s)) / n * 1e9}
        del arrays, out
    return found


def _seconds(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start
