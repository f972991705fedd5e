"""The body shared by the two array targets (NumPy and Numba): read components, write ``out``.

Both targets print the same kernel; they differ only in how one component is indexed
(``p[..., 0]`` for NumPy broadcasting, ``p[4*i + 0]`` inside a Numba loop over flat
rows) and in which printer turns an expression into source.
"""

from __future__ import annotations

from ._kernel import Kernel


def _element(name: str, index: str, size: int, position: int) -> str:
    """How component ``position`` of a ``size``-component argument is read or written."""
    if index == "...":
        return name if not size else f"{name}[..., {position}]"
    return f"{name}[{index}]" if not size else f"{name}[{size}*{index} + {position}]"


def array_body(kernel: Kernel, printer, index: str, loaded, prologue: list[str],
               rescale, suffix: str = "") -> list[str]:
    """Lines that load components, run the range prologue, compute and store the outputs.

    ``index`` is ``"..."`` (NumPy: components on the last axis) or ``"i"`` (Numba: flat
    C-contiguous rows, component k of row i at ``size*i + k`` with a literal ``size``,
    which lets LLVM vectorise the loop). ``loaded``: the symbols to read; ``prologue``:
    lines between loading and the formulas; ``rescale(targets)``: lines that scale the
    stored outputs back (see ``Kernel.output_scale``); ``suffix``: appended to every
    array's name (the Numba kernels index per-block views ``q_block``, ``out_block``).
    """
    lines = []
    for argument in kernel.spec.arguments:
        for position, symbol in enumerate(argument.symbols):
            if symbol in loaded:
                lines.append(f"{symbol.name} = {_element(argument.name + suffix, index, argument.size, position)}")
    lines += prologue
    lines += [f"{t.name} = {printer.doprint(e)}" for t, e in kernel.temporaries]
    size = kernel.spec.output_size
    whole = "out[...]" if index == "..." and not size else None  # assign into, not rebind
    targets = [whole or _element("out" + suffix, index, size, position) for position in range(len(kernel.outputs))]
    lines += [f"{t} = {printer.doprint(e)}" for t, e in zip(targets, kernel.outputs)]
    return lines + rescale(targets)


def output_exponent(kernel: Kernel) -> str:
    """The power of two the outputs are scaled by: ``degree · e`` of the one scaled argument."""
    scaled = kernel.output_scale
    factor = {1: "", -1: "-"}.get(scaled.degree, f"{scaled.degree}*")
    return f"{factor}{scaled.exponent}"


def squares(symbols) -> str:
    return " + ".join(f"{s.name}*{s.name}" for s in symbols)


def components(symbols) -> str:
    """``w, x, y, z`` as a tuple target or value (``(a,)`` for one)."""
    names = [s.name for s in symbols]
    return f"({names[0]},)" if len(names) == 1 else f"({', '.join(names)})"


def rows(kernel: Kernel) -> str:
    """The number of rows, read off the flat ``out`` of a Numba kernel."""
    size = kernel.spec.output_size
    return f"out.shape[0] // {size}" if size else "out.shape[0]"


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
