"""quatlearn's own generated functions compiled for the built-in emitters, shared by every target.

A :class:`Kernel` is what every emitter of ``quatlearn/_generated/`` prints: a built-in
:class:`~quatlearn.codegen.api.Function` (``specs.py``) compiled by the same CSE step as a
user's (``_program.program`` over its value block), i.e. the common subexpressions as
``(temporary, expression)`` assignments and the output components. Because all targets
print the same kernel, they evaluate the same arithmetic.

It also says what each target prints around the formulas, the *range prologue*: for
every argument the function declares homogeneous (:class:`Scaled`, degree proved when the
function was made), the
sum of squares of the components the formula reads is tested against
``tolerances.SCALE_BELOW``/``SCALE_ABOVE`` (and reused by the formulas where they sum the
same squares); outside (rare) the argument is scaled by an exact power of two, the sum
recomputed, and the output scaled by that power to the degree. The same test is where a
target that reports bad input (Python, Numba) notices inf and NaN; the components it does
not cover are :attr:`Kernel.finite_symbols`, tested for being finite on their own.

The range test bounds the sum of squares of the whole argument, not of a part of it: the
norm of a sub-vector (``‖v‖`` of the rotation angle ``2 atan2(‖v‖, w)``) may underflow
with the argument in range (``w = 1, v = 1e-200``; it cannot overflow: its squares are at
most a small multiple of the whole's). So in a kernel with a range prologue every other
``√(a² + b² + …)`` (or its reciprocal) is printed as ``√S if S ≥ SCALE_BELOW else
√(Σ (2^600 a)²) · 2^-600`` (:func:`robust_norms`): exact power-of-two scaling and
correctly rounded operations only, so every target computes the same bits.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from .. import tolerances
from ._program import OperationCount, count_operations, program
from .api import Function, Input
from .jacobians import blocks
from .specs import specs


@dataclass(frozen=True)
class Scaled:
    """An argument evaluated at an exact power-of-two scale when out of range."""

    argument: Input
    #: ``f(s·a) = s^degree f(a)``
    degree: int
    #: the components the formula reads: the range test's sum of squares
    symbols: tuple[sp.Symbol, ...]

    @property
    def squares(self) -> str:
        """Name of the variable holding the sum of squares (the formulas reuse it)."""
        return f"squares_{self.argument.name}"

    @property
    def squares_symbol(self) -> sp.Symbol:
        return sp.Symbol(self.squares, nonnegative=True)

    @property
    def exponent(self) -> str:
        """Name of the variable holding ``e`` (the argument is used as ``a · 2^-e``)."""
        return f"exponent_{self.argument.name}"

    @property
    def largest(self) -> str:
        return f"largest_{self.argument.name}"


@dataclass(frozen=True)
class Kernel:
    #: the built-in function (``specs.py``)
    spec: Function
    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[sp.Expr, ...]
    scaled: tuple[Scaled, ...] = ()

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def output_scale(self) -> Scaled | None:
        """The one scaled argument of non-zero degree (the output is scaled by it), if any."""
        return next((s for s in self.scaled if s.degree), None)

    def finite_symbols(self) -> tuple[sp.Symbol, ...]:
        """Argument components that no range test covers (checked for inf/NaN on their own)."""
        covered = {symbol for s in self.scaled for symbol in s.symbols}
        return tuple(s for a in self.spec.arguments for s in a.symbols if s not in covered)

    def finite_by_outputs(self) -> tuple[int, ...]:
        """Output positions whose finiteness proves :meth:`finite_symbols` finite, if fewer
        outputs than inputs do it (else ``()``: test the inputs).

        An output that is a polynomial (``+``, ``−``, ``×`` and finite constants only) is inf
        or NaN whenever one of its symbols is: both absorb every such operation
        (``inf·0`` is NaN). A non-finite output with finite inputs (an overflow) is a false
        alarm the component-wise test clears.
        """
        wanted = set(self.finite_symbols())
        symbols = [s for a in self.spec.arguments for s in a.symbols]
        polynomials = {k: e.free_symbols & wanted for k, e in enumerate(self.spec.expressions())
                       if sp.sympify(e).is_polynomial(*symbols)}
        chosen: list[int] = []
        while wanted and polynomials:
            best = max(polynomials, key=lambda k: (len(polynomials[k] & wanted), -k))
            if not polynomials[best] & wanted:
                break
            chosen.append(best)
            wanted -= polynomials.pop(best)
        return tuple(chosen) if not wanted and len(chosen) < len(self.finite_symbols()) else ()

    def used_symbols(self) -> set[sp.Symbol]:
        """Argument symbols the body reads (others need not be unpacked)."""
        free: set[sp.Symbol] = set()
        for _, expr in self.temporaries:
            free |= expr.free_symbols
        for expr in self.outputs:
            free |= sp.sympify(expr).free_symbols
        free -= {t for t, _ in self.temporaries}
        free -= {s.squares_symbol for s in self.scaled}
        return free | {symbol for s in self.scaled for symbol in s.symbols}


def scaled_arguments(function: Function, used: set[sp.Symbol]) -> tuple[Scaled, ...]:
    """The function's declared (and proved) degrees as range prologues over the components
    its formulas read."""
    return tuple(Scaled(function.argument(name), degree,
                        tuple(s for s in function.argument(name).symbols if s in used))
                 for name, degree in function.degrees)


def _is_sum_of_squares(expr: sp.Expr) -> bool:
    return isinstance(expr, sp.Add) and all(t.is_Pow and t.exp == 2 for t in expr.args)


def robust_norms(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every ``(a² + b² + …)^(±½)`` computed at its own scale where the sum of
    squares ``S`` is below ``SCALE_BELOW`` (the parts are then below ``2^-300``: scaled by
    ``2^600``, exactly, they square without underflow)."""
    low = tolerances.SCALE_BELOW
    up, down = sp.Float(1 / low, 20), sp.Float(low, 20)  # 2^±600, printed to round-trip exactly

    def scaled(node: sp.Pow) -> sp.Expr:
        total = node.base
        parts = [sp.Mul(up, t.base, evaluate=False) for t in sp.Add.make_args(total)]
        rescued = sp.Mul(down, sp.sqrt(sp.Add(*[sp.Pow(p, 2, evaluate=False) for p in parts], evaluate=False)),
                         evaluate=False)
        norm = sp.Piecewise((sp.sqrt(total), total >= down), (rescued, True))
        return norm if node.exp > 0 else 1 / norm

    return expr.replace(
        lambda n: n.is_Pow and n.exp in (sp.S.Half, -sp.S.Half) and _is_sum_of_squares(n.base),
        scaled)


@lru_cache(maxsize=None)
def kernel(name: str) -> Kernel:
    """The named built-in function's CSE (``_program``), with its range prologue (cached)."""
    function = next(f for f in specs() if f.name == name)
    value = program(blocks(function, with_jacobians=False))
    plain = Kernel(function, value.temporaries, value.outputs[0][1])
    scaled = scaled_arguments(function, plain.used_symbols())
    # where a formula sums the same squares as the range test, it reads the test's variable
    reuse = {sp.Add(*[c**2 for c in s.symbols]): s.squares_symbol for s in scaled if len(s.symbols) > 1}

    def rewrite(e: sp.Expr) -> sp.Expr:  # the remaining norms are of parts: see the module doc
        e = e.xreplace(reuse)
        return robust_norms(e) if scaled else e

    temporaries = tuple((t, rewrite(e)) for t, e in plain.temporaries)
    return Kernel(function, temporaries, tuple(rewrite(e) for e in plain.outputs), scaled)


def kernels(target: str | None = None) -> list[Kernel]:
    """The kernels ``target`` emits (all by default), in the order of ``specs()``."""
    return [kernel(s.name) for s in specs() if target is None or target in s.targets]


def operation_report(k: Kernel) -> tuple[OperationCount, OperationCount]:
    """Operation counts of a kernel's outputs before CSE and after (temporaries included)."""
    before = count_operations(k.spec.expressions())
    after = count_operations([e for _, e in k.temporaries] + list(k.outputs))
    return before, after
