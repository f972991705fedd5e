"""Python target: scalar functions on plain floats and tuples, using ``math``.

Each function unpacks its arguments, evaluates the shared CSE kernel and returns a
tuple (a nested tuple for a 3×3 matrix). A bad argument (wrong length, not a number,
a zero quaternion where a division needs a non-zero one) is reported by
``quatlearn._validate.scalar_error`` with the function's and the argument's names.
"""

from __future__ import annotations

from sympy.printing.pycode import PythonCodePrinter

from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "scalar.py"
SIGNATURES = "signatures.py"


class ScalarPrinter(SquaresAsProducts, PythonCodePrinter):
    """``math`` functions imported by name (``sqrt`` rather than ``math.sqrt``)."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "strict": True})


def _unpack(kernel: Kernel) -> list[str]:
    used = kernel.used_symbols()
    lines = []
    for argument in kernel.spec.arguments:
        names = [s.name if s in used else "_" for s in argument.symbols]
        if argument.scalar:
            if names[0] not in ("_", argument.name):
                lines.append(f"{names[0]} = {argument.name}")
        elif len(names) == 9:
            rows = ", ".join("(" + ", ".join(names[3 * r : 3 * r + 3]) + ")" for r in range(3))
            lines.append(f"{rows} = {argument.name}")
        else:
            lines.append(f"{', '.join(names)} = {argument.name}")
    return lines


def _result(kernel: Kernel, printer: ScalarPrinter) -> str:
    values = [printer.doprint(e) for e in kernel.outputs]
    shape = kernel.spec.output_shape
    if not shape:
        return values[0]
    if len(shape) == 2:
        rows = [", ".join(values[3 * r : 3 * r + 3]) for r in range(3)]
        return "(\n" + "".join(f"            ({row}),\n" for row in rows) + "        )"
    return "(\n" + "".join(f"            {value},\n" for value in values) + "        )"


def emit_function(kernel: Kernel, printer: ScalarPrinter) -> str:
    spec = kernel.spec
    arguments = ", ".join(a.name for a in spec.arguments)
    body = _unpack(kernel)
    body += [f"{t.name} = {printer.doprint(e)}" for t, e in kernel.temporaries]
    body.append(f"return {_result(kernel, printer)}")
    described = "; ".join(f"{a.name}: {a.doc}" for a in spec.arguments)
    checked = ", ".join(f"{a.name}={a.name}" for a in spec.arguments)
    indented = "\n".join(f"        {line}" for line in body)
    return (
        f"def {spec.name}({arguments}):\n"
        f'    """{spec.summary} ({described}; derivation {spec.derivation!r})."""\n'
        f"    try:\n{indented}\n"
        f"    except (TypeError, ValueError, ZeroDivisionError) as error:\n"
        f'        raise scalar_error("{spec.name}", error, {checked}) from None\n'
    )


def emit() -> dict[str, str]:
    printer = ScalarPrinter()
    functions = [emit_function(k, printer) for k in kernels("python")]
    imports = [
        f"from {module} import {', '.join(sorted(names))}"
        for module, names in sorted(printer.module_imports.items())
    ]
    text = (
        header("python")
        + '"""Scalar quaternion formulas (w, x, y, z) on plain floats; see quatlearn.scalar."""\n\n'
        + "\n".join(imports + ["", "from .._validate import scalar_error"])
        + "\n\n\n"
        + "\n\n".join(functions)
    )
    return {FILENAME: text, SIGNATURES: emit_signatures()}


def emit_signatures() -> str:
    """Argument and output shapes of every batched (array-target) function, for the wrappers."""
    rows = []
    for k in kernels("numpy"):
        arguments = ", ".join(
            f"({a.name!r}, {a.size})" for a in k.spec.arguments
        )
        rows.append(f"    {k.name!r}: (({arguments},), {k.spec.output_shape!r}),")
    return (
        header("python")
        + '"""name -> ((argument, components (0 = scalar)), ...), output shape)."""\n\n'
        + "SIGNATURES = {\n" + "\n".join(rows) + "\n}\n"
    )
