"""The body shared by the two array targets (NumPy and Numba): read components, write ``out``.

Both targets print the same kernel; they differ only in how one component is indexed
(``p[..., 0]`` for NumPy broadcasting, ``p[i, 0]`` inside a Numba loop) and in which
printer turns an expression into source.
"""

from __future__ import annotations

from ._kernel import Kernel


def array_body(kernel: Kernel, printer, index: str) -> list[str]:
    """Lines that load the used components, compute the temporaries and store the outputs.

    ``index`` is the leading index expression: ``"..."`` or ``"i"``.
    """
    used = kernel.used_symbols()
    lines = []
    for argument in kernel.spec.arguments:
        for position, symbol in enumerate(argument.symbols):
            if symbol not in used:
                continue
            element = f"{index}" if argument.scalar else f"{index}, {position}"
            source = argument.name if argument.scalar and index == "..." else f"{argument.name}[{element}]"
            lines.append(f"{symbol.name} = {source}")
    lines += [f"{t.name} = {printer.doprint(e)}" for t, e in kernel.temporaries]
    if kernel.spec.output_size == 0:
        lines.append(f"out[{index}] = {printer.doprint(kernel.outputs[0])}")
    else:
        lines += [
            f"out[{index}, {position}] = {printer.doprint(e)}"
            for position, e in enumerate(kernel.outputs)
        ]
    return lines


def signature(kernel: Kernel) -> str:
    return ", ".join([a.name for a in kernel.spec.arguments] + ["out"])


def docstring(kernel: Kernel) -> str:
    spec = kernel.spec
    described = "; ".join(f"{a.name}: {a.doc}" for a in spec.arguments)
    return f'"""{spec.summary} ({described}; derivation {spec.derivation!r})."""'


def import_lines(printer) -> list[str]:
    return [
        f"from {module} import {', '.join(sorted(names))}"
        for module, names in sorted(printer.module_imports.items())
    ]
