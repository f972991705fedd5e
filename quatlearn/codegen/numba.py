"""Numba target: fused loops over rows, one serial and one ``prange`` version per function.

``multiply_serial(p, q, out)`` takes flat C-contiguous arrays (``(n, 4)`` raveled to
``(4n,)``, scalars as ``(n,)``) and fills ``out`` row by row, so each element is read
once and written once. Indexing with a literal stride (``p[4*i + 1]``) rather than
``p[i, 1]`` lets LLVM vectorise the loop. The file holds plain Python;
``quatlearn._backend`` compiles it with ``numba.njit`` on first use (``cache=True``), and
tests may run it uncompiled.
"""

from __future__ import annotations

from sympy.printing.pycode import PythonCodePrinter

from ._arrays import array_body, docstring, import_lines, rows, signature
from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "batched_numba.py"
LOOPS = {"serial": "range", "parallel": "prange"}


class LoopPrinter(SquaresAsProducts, PythonCodePrinter):
    """``math`` functions by name: numba compiles them to LLVM intrinsics."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "strict": True})


def emit_function(kernel: Kernel, printer: LoopPrinter, variant: str) -> str:
    body = "\n".join(f"        {line}" for line in array_body(kernel, printer, "i"))
    return (
        f"def {kernel.name}_{variant}({signature(kernel)}):\n"
        f"    {docstring(kernel)}\n"
        f"    for i in {LOOPS[variant]}({rows(kernel)}):\n{body}\n    return out\n"
    )


def emit() -> dict[str, str]:
    printer = LoopPrinter()
    functions = [emit_function(k, printer, v) for k in kernels("numba") for v in LOOPS]
    text = (
        header("numba")
        + '"""Fused loop kernels (rows of w, x, y, z); compiled by quatlearn._backend."""\n\n'
        + "\n".join(import_lines(printer) + ["", "from numba import prange"])
        + "\n\n\n"
        + "\n\n".join(functions)
    )
    return {FILENAME: text}
