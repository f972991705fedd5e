"""The one table of argument shapes: ``_generated/signatures.py``, read by the numeric layers.

``ARGUMENTS`` says, for every argument name any generated function uses, how many
components it has (0: a number), its trailing array shape, and how the scalar and the
batched API describe it in error messages (the arguments' ``noun`` and ``layout``);
``SIGNATURES`` gives each batched function's arguments and output shape. Both come from
the functions of :mod:`.specs`, so a new argument needs no hand-kept table elsewhere.
"""

from __future__ import annotations

from ._header import header
from ._kernel import kernels
from .api import Input
from .specs import specs


def arguments() -> dict[str, Input]:
    """Every argument name, once; a name must mean the same shape everywhere."""
    table: dict[str, Input] = {}
    for function in specs():
        for argument in function.arguments:
            known = table.setdefault(argument.name, argument)
            if (known.size, known.noun, known.layout) != (argument.size, argument.noun, argument.layout):
                raise ValueError(f"codegen: argument {argument.name!r} has two meanings "
                                 f"({known.noun}; {argument.noun})")
    return table


def emit_signatures() -> str:
    """The text of ``signatures.py``."""
    rows = [
        f"    {name!r}: ({a.size}, {a.trailing!r}, {a.noun!r}, {a.layout!r}),"
        for name, a in sorted(arguments().items())
    ]
    functions = []
    for k in kernels("numpy"):
        names = ", ".join(f"{a.name!r}" for a in k.spec.arguments)
        functions.append(f"    {k.name!r}: (({names},), {k.spec.output_shape!r}),")
    return (
        header("python")
        + '"""Argument shapes of the generated functions, for the numeric layers\' checks."""\n\n'
        + "#: name -> (components (0: a number), trailing array shape, scalar API noun, batched layout)\n"
        + "ARGUMENTS = {\n" + "\n".join(rows) + "\n}\n\n"
        + "#: batched function -> (argument names, output shape)\n"
        + "SIGNATURES = {\n" + "\n".join(functions) + "\n}\n"
    )
