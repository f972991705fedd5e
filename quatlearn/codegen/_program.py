"""One CSE pass over the value AND its Jacobians, so that shared subexpressions are computed
once; every target prints the same :class:`Program`.

A user :class:`~quatlearn.codegen.api.Function` becomes a :class:`Compiled`: its blocks
(value, Jacobians), the singularity analysis, and up to four programs — the value alone and
value + Jacobians, each exact and (when there is a removable singularity) as the Taylor
branch. quatlearn's own functions go through the same :func:`program` (their value block;
``_kernel.py`` adds the range prologue their emitters print).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .jacobians import Block, blocks
from .singularities import Branch, Precondition, analyse

__all__ = ["Compiled", "OperationCount", "Program", "compile_function", "count_operations", "program"]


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


@dataclass(frozen=True)
class Program:
    """Temporaries ``(symbol, expression)`` in order, then each block's reduced entries."""

    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[tuple[Block, tuple[sp.Expr, ...]], ...]

    def used_symbols(self) -> set[sp.Symbol]:
        free: set[sp.Symbol] = set()
        for _, e in self.temporaries:
            free |= e.free_symbols
        for _, entries in self.outputs:
            for e in entries:
                free |= sp.sympify(e).free_symbols
        return free - {t for t, _ in self.temporaries}

    def operations(self) -> OperationCount:
        return count_operations([e for _, e in self.temporaries] + [e for _, es in self.outputs for e in es])


def program(block_list, optimizations="basic") -> Program:
    """CSE of all entries of ``block_list`` together (temporaries ``tmp0``, ``tmp1`` …);
    ``optimizations=None`` for the Taylor polynomials, where sympy's factoring pre-pass costs
    seconds and finds nothing the plain pass does not."""
    entries = [sp.sympify(e) for b in block_list for e in b.expressions]
    replacements, reduced = sp.cse(entries, symbols=sp.numbered_symbols("tmp", real=True),
                                   optimizations=optimizations)
    outputs, position = [], 0
    for b in block_list:
        outputs.append((b, tuple(reduced[position:position + len(b.expressions)])))
        position += len(b.expressions)
    return Program(tuple(replacements), tuple(outputs))


@dataclass(frozen=True)
class Compiled:
    """A function ready to print: blocks, singularity handling, programs."""

    function: object
    blocks: tuple[Block, ...]
    branch: Branch | None
    value_preconditions: tuple[Precondition, ...]
    jacobian_preconditions: tuple[Precondition, ...]
    value: Program
    value_taylor: Program | None
    full: Program | None
    full_taylor: Program | None

    @property
    def has_jacobians(self) -> bool:
        return self.full is not None

    def operation_counts(self) -> dict[str, OperationCount]:
        """Before CSE, after a CSE per block (separately) and after one shared CSE."""
        chosen = self.blocks if self.has_jacobians else self.blocks[:1]
        separate = OperationCount(0, 0, 0)
        for b in chosen:
            separate = separate + program([b]).operations()
        return {
            "before": count_operations([e for b in chosen for e in b.expressions]),
            "separate": separate,
            "shared": (self.full or self.value).operations(),
        }


def compile_function(function, with_jacobians: bool = True) -> Compiled:
    """Blocks, singularity analysis and programs of ``function``."""
    jacobians = with_jacobians and bool(function.jacobians)
    exact = blocks(function, jacobians)
    branch, value_pre, jacobian_pre = analyse(function, exact)
    taylor = blocks(function, jacobians, values=branch.polynomials) if branch else None
    return Compiled(
        function, exact, branch, value_pre, jacobian_pre if jacobians else (),
        program(exact[:1]), program(taylor[:1], None) if taylor else None,
        program(exact) if jacobians else None, program(taylor, None) if taylor and jacobians else None,
    )
