"""NumPy target: batched functions over the last axis, broadcasting over the leading ones.

``multiply(p, q, out)`` reads ``p[..., 0]`` … and writes ``out[..., k]``; the caller
(``quatlearn.numeric``) checks shapes and allocates ``out`` with the broadcast shape.
"""

from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter

from ._arrays import array_body, docstring, import_lines, signature
from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "batched_numpy.py"


class BatchedPrinter(SquaresAsProducts, NumPyPrinter):
    """NumPy ufuncs imported by name (``sin`` rather than ``numpy.sin``)."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "strict": True})


def emit_function(kernel: Kernel, printer: BatchedPrinter) -> str:
    body = "\n".join(f"    {line}" for line in array_body(kernel, printer, "..."))
    return (
        f"def {kernel.name}({signature(kernel)}):\n"
        f"    {docstring(kernel)}\n{body}\n    return out\n"
    )


def emit() -> dict[str, str]:
    printer = BatchedPrinter()
    functions = [emit_function(k, printer) for k in kernels("numpy")]
    text = (
        header("numpy")
        + '"""Batched quaternion formulas (w, x, y, z on the last axis); see quatlearn.numeric."""\n\n'
        + "\n".join(import_lines(printer))
        + "\n\n\n"
        + "\n\n".join(functions)
    )
    return {FILENAME: text}
