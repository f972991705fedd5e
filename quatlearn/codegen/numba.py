"""Numba target: one fused ``prange`` loop over rows per function.

``quatlearn._backend`` compiles each kernel twice from the same source: with
``parallel=False`` (``prange`` is then a plain ``range``: the serial kernel, whose call
overhead is lower) and ``parallel=True``. ``multiply(p, q, out)`` takes flat C-contiguous
arrays (``(n, 4)`` raveled to ``(4n,)``, scalars as ``(n,)``) and fills ``out`` row by
row, so each element is read once and written once. Indexing with a literal stride
(``p[4*i + 1]``) rather than ``p[i, 1]``, from 0 within a block of rows, lets LLVM
vectorise the loop (see :func:`emit_function`); so does printing ``sin``/``cos`` in it as
the straight-line ``sin_fast``/``cos_fast`` of :mod:`quatlearn.codegen.sincos` (within an
ulp of the exact value, as ``math.sin`` is, though not always the same double), whose
domain the range test adds. The file holds plain Python;
``quatlearn._backend`` compiles it with ``numba.njit`` on first use (``cache=True``), and
tests may run it uncompiled.

The range prologue (``_kernel.py``) is fused in: the ordinary loop evaluates the plain
formulas and counts the rows whose range test fails (a reduction, so the ``prange``
loop stays parallel — an exception raised inside it would not); only if there are any,
a second loop redoes those rows, scaled. Every kernel returns ``(nonfinite, zeros)``:
the rows holding inf or NaN in some argument, and the rows with a scaled argument equal
to zero; the caller turns a count into the error. Kernels are compiled with
``error_model="numpy"``: a division by zero gives inf or NaN (counted as above), never
an exception.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from .. import tolerances
from . import sincos
from ._arrays import array_body, docstring, import_lines, output_exponent, rows, signature, squares
from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "batched_numba.py"
#: what the range prologue calls, beside what the formulas need
PROLOGUE_IMPORTS = ("frexp", "isfinite", "ldexp")


class LoopPrinter(SquaresAsProducts, PythonCodePrinter):
    """``math`` functions by name: numba compiles them to LLVM intrinsics."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "strict": True})


class FastTrigPrinter(LoopPrinter):
    """The ordinary loop's printer: ``sin``/``cos`` as the vectorisable ``sin_fast``/``cos_fast``
    of :mod:`quatlearn.codegen.sincos` (defined in the generated file itself)."""

    def _print_sin(self, expr):
        return f"{sincos.SIN}({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"{sincos.COS}({self._print(expr.args[0])})"


def trig_arguments(kernel: Kernel) -> list[sp.Expr]:
    """The arguments of every ``sin``/``cos`` the kernel evaluates, in terms of its inputs."""
    full: dict[sp.Symbol, sp.Expr] = {}
    found: list[sp.Expr] = []

    def collect(expr) -> None:
        for call in sorted(sp.sympify(expr).atoms(sp.sin, sp.cos), key=sp.default_sort_key):
            argument = call.args[0].xreplace(full)
            if argument not in found:
                found.append(argument)

    for temporary, expr in kernel.temporaries:
        collect(expr)
        full[temporary] = sp.sympify(expr).xreplace(full)
    for expr in kernel.outputs:
        collect(expr)
    return found


def _all_finite(symbols) -> str:
    return " and ".join(f"isfinite({s.name})" for s in symbols)


def _in_range(kernel: Kernel, printer: LoopPrinter) -> str:
    """True for an ordinary row: every scaled argument in range, every other component
    finite, and every argument of sin/cos within the fast functions' domain."""
    low, high = repr(tolerances.SCALE_BELOW), repr(tolerances.SCALE_ABOVE)
    tests = [f"{s.squares} >= {low} and {s.squares} <= {high}" for s in kernel.scaled]
    unchecked = kernel.finite_symbols()
    if unchecked:  # a cheap sum; overflow there is a false alarm the rare loop clears
        tests.append(f"isfinite({' + '.join(s.name for s in unchecked)})")
    tests += [f"abs({printer.doprint(a)}) <= {sincos.BOUND!r}" for a in trig_arguments(kernel)]
    return " and ".join(tests)


def _rare_prologue(kernel: Kernel) -> list[str]:
    """For a row that failed the range test: count inf/NaN and zeros, scale what needs it."""
    lines = []
    for scaled in kernel.scaled:
        names = [s.name for s in scaled.symbols]
        largest = f"max({', '.join(f'abs({n})' for n in names)})" if len(names) > 1 else f"abs({names[0]})"
        lines += [
            f"{scaled.exponent} = 0",
            f"if not ({_all_finite(scaled.symbols)}):",
            "    nonfinite += 1",
            f"{scaled.largest} = {largest}",
            f"if {scaled.largest} == 0:",
            "    zeros += 1",
            f"elif {scaled.largest} <= {MAX_FLOAT!r}:",
            f"    {scaled.exponent} = frexp({scaled.largest})[1]",
            *(f"    {n} = ldexp({n}, -{scaled.exponent})" for n in names),
            f"    {scaled.squares} = {squares(scaled.symbols)}",
        ]
    unchecked = kernel.finite_symbols()
    if unchecked:
        lines += [f"if not ({_all_finite(unchecked)}):", "    nonfinite += 1"]
    return lines


def _rescale(kernel: Kernel, targets: list[str]) -> list[str]:
    scaled = kernel.output_scale
    if scaled is None:
        return []
    exponent = output_exponent(kernel)
    return [f"if {scaled.exponent} != 0:"] + [f"    {t} = ldexp({t}, {exponent})" for t in targets]


MAX_FLOAT = 1.7976931348623157e308
#: rows per block of the ordinary loop (see :func:`emit_function`)
BLOCK = 1024
BLOCK_SUFFIX = "_block"


def _indent(lines: list[str], depth: int) -> str:
    return "\n".join(" " * (4 * depth) + line for line in lines)


def _views(kernel: Kernel) -> list[str]:
    """One block's rows of every array, as views (``q_block = q[4*start:4*stop]``)."""
    sized = [(a.name, a.size) for a in kernel.spec.arguments] + [("out", kernel.spec.output_size)]
    return [f"{name}{BLOCK_SUFFIX} = {name}[{f'{size}*' if size else ''}start:{f'{size}*' if size else ''}stop]"
            for name, size in sized]


def emit_function(kernel: Kernel, printer: LoopPrinter, fast: FastTrigPrinter) -> str:
    """Two loops: the ordinary one (plain formulas, counting rows that fail the range
    test; no calls, so LLVM may vectorise it) and, only when some row failed, a serial
    loop that redoes exactly those rows with the rare-path prologue.

    The ordinary loop runs over blocks of :data:`BLOCK` rows (``prange``) and, inside a
    block, over views of its rows from index 0: a ``prange`` index is not known to be
    non-negative, so indexing with it keeps Python's wrap-around test for negative indices
    on every load and store, which stops LLVM from vectorising; an index counting from 0
    has no such test. The ordinary loop prints sin/cos with ``fast``, the rare loop
    (which also takes every row whose sin/cos arguments leave the fast domain) with
    ``printer``: ``math.sin``/``math.cos``."""
    loaded = kernel.used_symbols() | set(kernel.finite_symbols())
    test = _in_range(kernel, printer)
    squares_lines = [f"{s.squares} = {squares(s.symbols)}" for s in kernel.scaled]
    ordinary = array_body(kernel, fast, "i", loaded,
                          squares_lines + [f"if not ({test}):", "    rare += 1"], lambda t: [],
                          suffix=BLOCK_SUFFIX)
    redo = array_body(kernel, printer, "i", loaded,
                      squares_lines + [f"if {test}:", "    continue"] + _rare_prologue(kernel),
                      lambda t: _rescale(kernel, t))
    return (
        f"def {kernel.name}({signature(kernel)}):\n"
        f"    {docstring(kernel)}\n"
        f"    rows = {rows(kernel)}\n"
        "    rare = 0\n"
        f"    for block in prange((rows + {BLOCK - 1}) // {BLOCK}):\n"
        f"        start = block * {BLOCK}\n"
        f"        stop = min(start + {BLOCK}, rows)\n"
        f"{_indent(_views(kernel), 2)}\n"
        f"        for i in range(stop - start):\n{_indent(ordinary, 3)}\n"
        "    nonfinite = 0\n"
        "    zeros = 0\n"
        "    if rare:\n"
        "        for i in range(rows):\n"
        f"{_indent(redo, 3)}\n"
        "    return nonfinite, zeros\n"
    )


def emit() -> dict[str, str]:
    printer, fast = LoopPrinter(), FastTrigPrinter()
    chosen = kernels("numba")
    functions = [emit_function(k, printer, fast) for k in chosen]
    printer.module_imports.setdefault("math", set()).update(PROLOGUE_IMPORTS)
    for module, names in fast.module_imports.items():
        printer.module_imports.setdefault(module, set()).update(names)
    trig = any(trig_arguments(k) for k in chosen)
    text = (
        header("numba")
        + '"""Fused loop kernels (rows of w, x, y, z); compiled by quatlearn._backend."""\n\n'
        + "\n".join(import_lines(printer) + ["", f"from numba import {'njit, ' if trig else ''}prange"])
        + "\n\n\n"
        + (sincos.source() + "\n\n" if trig else "")
        + "\n\n".join(functions)
    )
    return {FILENAME: text}
