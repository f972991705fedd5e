"""One CSE pass per generated function, shared by every target.

A :class:`Kernel` is what every emitter prints: the argument symbols, the common
subexpressions as ``(temporary, expression)`` assignments, and the output components.
Because all targets print the same kernel, they evaluate the same arithmetic.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from .specs import FunctionSpec, specs


@dataclass(frozen=True)
class Kernel:
    spec: FunctionSpec
    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[sp.Expr, ...]

    @property
    def name(self) -> str:
        return self.spec.name

    def used_symbols(self) -> set[sp.Symbol]:
        """Argument symbols the body reads (others need not be unpacked)."""
        free: set[sp.Symbol] = set()
        for _, expr in self.temporaries:
            free |= expr.free_symbols
        for expr in self.outputs:
            free |= sp.sympify(expr).free_symbols
        return free - {t for t, _ in self.temporaries}


def _temporaries():
    return sp.numbered_symbols("tmp", real=True)


@lru_cache(maxsize=None)
def kernel(name: str) -> Kernel:
    """CSE of the named spec's output expressions (cached)."""
    spec = next(s for s in specs() if s.name == name)
    outputs = [sp.sympify(e) for e in spec.expressions()]
    replacements, reduced = sp.cse(outputs, symbols=_temporaries(), optimizations="basic")
    return Kernel(spec, tuple(replacements), tuple(reduced))


def kernels(target: str | None = None) -> list[Kernel]:
    """The kernels ``target`` emits (all by default), in the order of ``specs()``."""
    return [kernel(s.name) for s in specs() if target is None or target in s.targets]


@dataclass(frozen=True)
class OperationCount:
    multiplications: int
    additions: int
    calls: int

    def __add__(self, other: OperationCount) -> OperationCount:
        return OperationCount(
            self.multiplications + other.multiplications,
            self.additions + other.additions,
            self.calls + other.calls,
        )


_MULTIPLICATIVE = {"MUL", "DIV", "POW", "NEG"}
_ADDITIVE = {"ADD", "SUB"}


def count_operations(exprs) -> OperationCount:
    """Multiplications (with divisions, powers, negations), additions (with subtractions), calls."""
    counts: dict[str, int] = {}
    for term in sp.Add.make_args(sp.count_ops(list(exprs), visual=True)):
        coefficient, operation = term.as_coeff_Mul()
        if isinstance(operation, sp.Symbol):
            counts[operation.name] = int(coefficient)
    return OperationCount(
        sum(v for k, v in counts.items() if k in _MULTIPLICATIVE),
        sum(v for k, v in counts.items() if k in _ADDITIVE),
        sum(v for k, v in counts.items() if k not in _MULTIPLICATIVE | _ADDITIVE),
    )


def operation_report(k: Kernel) -> tuple[OperationCount, OperationCount]:
    """Operation counts of a kernel's outputs before CSE and after (temporaries included)."""
    before = count_operations(k.spec.expressions())
    after = count_operations([e for _, e in k.temporaries] + list(k.outputs))
    return before, after
