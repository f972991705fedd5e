"""C target: one self-contained C99 header, ``quatlearn.h`` (``static inline``, ``double``).

Formulas that need no control flow are public as they are (``ql_multiply``,
``ql_rotate`` …). The others are emitted as internal ``ql__<name>`` functions and
wrapped by the small hand-written control flow in ``templates/quatlearn_c_control.h``
(finite and zero checks, Shepperd's branch choice, gimbal lock) — control flow only;
every formula comes from a derivation.

Every formula with a declared degree starts with the range prologue (``_kernel.py``):
out of range, the argument is scaled by ``2^-e`` with ``frexp``/``ldexp`` (exact) and
the result by ``2^(k·e)``. Functions that can fail return ``int`` (0 = ok, 1 = bad
input: inf or NaN, a zero quaternion, not a rotation; ``out`` untouched); matrices are
row-major ``double[9]``.
"""

from __future__ import annotations

from functools import reduce
from pathlib import Path

import sympy as sp
from sympy.printing.c import C99CodePrinter

from .. import tolerances
from ._arrays import output_exponent, squares
from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "quatlearn.h"
#: the hand-written control flow, with ``@NAME@`` for each constant of ``quatlearn.tolerances``
CONTROL_FLOW = Path(__file__).resolve().parent / "templates" / "quatlearn_c_control.h"

#: formulas that are public C functions without any control flow around them
PUBLIC_AS_IS = {"multiply", "conjugate", "norm", "rotate", "to_matrix", "from_axis_angle", "from_rpy"}


class HeaderPrinter(SquaresAsProducts, C99CodePrinter):
    """C99 ``math.h``; unsupported nodes raise instead of printing a comment."""

    one = "1.0"

    def __init__(self):
        super().__init__({"strict": True})

    def _print_Piecewise(self, expr):
        """``(c) ? (a) : (b)`` on one line (sympy's spreads it over several)."""
        if len(expr.args) != 2 or expr.args[1].cond is not sp.true:
            return super()._print_Piecewise(expr)
        (value, condition), (otherwise, _) = expr.args
        return f"(({self._print(condition)}) ? ({self._print(value)}) : ({self._print(otherwise)}))"


def _parameters(kernel: Kernel) -> str:
    parameters = [
        f"double {a.name}" if a.scalar else f"const double {a.name}[{a.size}]"
        for a in kernel.spec.arguments
    ]
    size = kernel.spec.output_size
    return ", ".join(parameters + ([f"double out[{size}]"] if size else []))


def prologue(kernel: Kernel) -> list[str]:
    """The range test of each scaled argument and, when it fails, the exact scaling."""
    low, high = repr(tolerances.SCALE_BELOW), repr(tolerances.SCALE_ABOVE)
    lines = []
    for scaled in kernel.scaled:
        names = [s.name for s in scaled.symbols]
        largest = reduce(lambda a, b: f"fmax({a}, {b})", [f"fabs({n})" for n in names])
        lines += [
            f"int {scaled.exponent} = 0;",
            f"double {scaled.squares} = {squares(scaled.symbols)};",
            f"if (!({scaled.squares} >= {low} && {scaled.squares} <= {high})) {{",
            f"    const double {scaled.largest} = {largest};",
            f"    if ({scaled.largest} > 0.0 && isfinite({scaled.largest})) {{",
            f"        frexp({scaled.largest}, &{scaled.exponent});",
            *(f"        {n} = ldexp({n}, -{scaled.exponent});" for n in names),
            f"        {scaled.squares} = {squares(scaled.symbols)};",
            "    }",
            "}",
        ]
    return lines


def emit_function(kernel: Kernel, printer: HeaderPrinter) -> str:
    spec = kernel.spec
    name = f"ql_{spec.name}" if spec.name in PUBLIC_AS_IS else f"ql__{spec.name}"
    used = kernel.used_symbols()
    scaled = {symbol for s in kernel.scaled for symbol in s.symbols}
    body = []
    for argument in spec.arguments:
        for position, symbol in enumerate(argument.symbols):
            qualifier = "double" if symbol in scaled else "const double"
            if symbol in used and not argument.scalar:
                body.append(f"{qualifier} {symbol.name} = {argument.name}[{position}];")
            elif symbol in used and symbol.name != argument.name:
                body.append(f"{qualifier} {symbol.name} = {argument.name};")
    body += prologue(kernel)
    body += [f"const double {t.name} = {printer.doprint(e)};" for t, e in kernel.temporaries]
    returns = "void" if spec.output_size else "double"
    values = [printer.doprint(e) for e in kernel.outputs]
    if kernel.output_scale is not None:
        values = [f"ldexp({v}, {output_exponent(kernel)})" for v in values]
    if spec.output_size:
        body += [f"out[{k}] = {v};" for k, v in enumerate(values)]
    else:
        body.append(f"return {values[0]};")
    described = "; ".join(f"{a.name}: {a.doc}" for a in spec.arguments)
    comment = f"{spec.summary} ({described}; derivation '{spec.derivation}')".replace("*/", "* /")
    lines = "\n".join(f"    {line}" for line in body)
    return (
        f"/* {comment} */\n"
        f"static inline {returns} {name}({_parameters(kernel)})\n{{\n{lines}\n}}\n"
    )


def control_flow() -> str:
    """The template with the tolerances filled in (an unknown ``@NAME@`` is an error)."""
    text = CONTROL_FLOW.read_text(encoding="utf-8")
    for name in ("ROTATION_TOLERANCE", "GIMBAL_TOLERANCE"):
        text = text.replace(f"@{name}@", repr(getattr(tolerances, name)))
    if "@" in text.replace("@NAME@", ""):
        raise ValueError(f"codegen: {CONTROL_FLOW.name} has a placeholder with no constant")
    return text


def emit() -> dict[str, str]:
    printer = HeaderPrinter()
    functions = "\n".join(emit_function(k, printer) for k in kernels("c"))
    text = (
        header("c", comment="/*")
        + "#ifndef QUATLEARN_H\n#define QUATLEARN_H\n\n"
        + "/* Quaternions (w, x, y, z), Hamilton product, active rotation; see quatlearn. */\n"
        + "#include <math.h>\n\n"
        + "#ifndef M_PI /* not in strict C99 */\n#define M_PI 3.14159265358979323846\n#endif\n"
        + "#ifndef M_PI_2\n#define M_PI_2 1.57079632679489661923\n#endif\n\n"
        + functions
        + control_flow()
        + "\n#endif /* QUATLEARN_H */\n"
    )
    return {FILENAME: text}
