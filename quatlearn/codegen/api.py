"""Generate verified numeric code for your own formulas, with Jacobians.

>>> import sympy as sp
>>> from quatlearn.codegen import Function, Quaternion, Vector, write_package
>>> q, v = Quaternion("q"), Vector("v")
>>> f = Function("scaled", (q, v), q.w * v.matrix, "w times v.", jacobians=("q",))
>>> f.output_shape
(3,)

A :class:`Function` is a name, declared arguments, a sympy expression (or Matrix) in the
arguments' symbols, a docstring, optionally the arguments to differentiate by
(``jacobians``) and a :class:`~quatlearn.domains.Domain` its tests sample. The argument
kinds (:func:`Quaternion`, :func:`Vector`, :func:`Matrix3`, :func:`Scalar`) make the symbols
and declare their part of the domain (a quaternion is unit unless ``unit=False``).

quatlearn's own generated functions (``quatlearn/_generated/``, the table in
``quatlearn/codegen/specs.py``) are declared with the same types and checked by the same
validation; they add what only that layer prints: homogeneity ``degrees`` (its range
prologue) and each argument's ``noun`` and ``layout`` (its error messages).
:func:`write_package` writes, per function, a Python module (one value, ``math``), a NumPy
module (batched, broadcasting), a Numba module (fused loops, serial and parallel, ``out=``),
a C99 header, a pytest file that checks every target against the expression, and a
Markdown operation-count report.

Conventions: quaternions (w, x, y, z); vectors and 3×3 matrices flat on the last axis (a
matrix is its nine entries, row-major); Jacobians have shape ``(..., n_out, n_in)``. A
construction error raises :class:`SpecError` (a ``ValueError``) naming the function.
"""

from __future__ import annotations

import keyword
import re
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ..domains import Domain

__all__ = ["ALL_TARGETS", "Input", "Function", "SpecError", "Quaternion", "Vector", "Matrix3",
           "Scalar", "write_package"]

#: every target a package can have, in the order its files are written
ALL_TARGETS = ("python", "numpy", "numba", "c")


class SpecError(ValueError):
    """A function that cannot be generated; the message names the function and the problem."""


#: kind -> (noun, layout): how quatlearn's numeric layers describe an argument in errors
_DESCRIPTIONS = {
    "quaternion": ("a quaternion (w, x, y, z)", "(..., 4), (w, x, y, z) order"),
    "vector": ("a vector (x, y, z)", "(..., 3), (x, y, z)"),
    "matrix3": ("a 3×3 matrix (three rows of three numbers)", "(..., 3, 3), 3×3 matrices"),
    "scalar": ("a real number", "(...), numbers"),
}


@dataclass(frozen=True, eq=False)
class Input:
    """One argument: its name in every signature, the symbols it binds (in component order),
    its kind (``quaternion``, ``vector``, ``matrix3``, ``scalar``), how docstrings describe it
    (``doc``), its part of the domain, and how the numeric layers' error messages describe it
    (``noun``: what it holds, ``layout``: its array shape)."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    kind: str
    doc: str
    domain: Domain = field(default_factory=Domain)
    noun: str = ""
    layout: str = ""

    def __post_init__(self):
        noun, layout = _DESCRIPTIONS.get(self.kind, ("", ""))
        object.__setattr__(self, "noun", self.noun or noun)
        object.__setattr__(self, "layout", self.layout or layout)

    @property
    def scalar(self) -> bool:
        return self.kind == "scalar"

    @property
    def size(self) -> int:
        """0 for a scalar, else the number of components on the last axis."""
        return 0 if self.scalar else len(self.symbols)

    @property
    def trailing(self) -> tuple[int, ...]:
        """Its trailing array shape: ``()``, ``(k,)``, or ``(3, 3)`` for a matrix."""
        if self.scalar:
            return ()
        return (3, 3) if self.kind == "matrix3" else (self.size,)

    @property
    def width(self) -> int:
        """Components as a Jacobian column count (a scalar is one)."""
        return len(self.symbols)

    @property
    def matrix(self) -> sp.Matrix:
        """The symbols as a column (a 3×3 matrix for ``matrix3``, the symbol for a scalar)."""
        if self.kind == "matrix3":
            return sp.Matrix(3, 3, self.symbols)
        return sp.Matrix(self.symbols)

    def __getattr__(self, component: str):
        """``q.w``, ``v.x`` …: a quaternion's or vector's component by its letter."""
        letters = {"quaternion": "wxyz", "vector": "xyz"}.get(self.__dict__.get("kind"), "")
        if len(component) == 1 and component in letters:
            return self.symbols[letters.index(component)]
        raise AttributeError(component)


def _symbols(name: str, given, names: list[str], count: int) -> tuple[sp.Symbol, ...]:
    if given is None:
        return tuple(sp.Symbol(n, real=True) for n in names)
    given = tuple(given)
    if len(given) != count or not all(isinstance(s, sp.Symbol) for s in given):
        raise SpecError(f"argument {name!r}: symbols must be {count} sympy Symbols; got {given!r}")
    return given


# Every kind takes, keyword-only, ``doc`` (how docstrings describe the argument; a default
# from the kind and domain), ``noun`` and ``layout`` (how quatlearn's numeric layers name it in
# error messages: ``"an axis (x, y, z)"``, ``"(..., 3), (x, y, z)"``; defaults from the kind).


def Quaternion(name: str, symbols=None, unit: bool = True, *, doc: str | None = None, noun: str = "",
               layout: str = "") -> Input:
    """A quaternion (w, x, y, z): symbols ``<name>_w`` … unless given; sampled on the unit
    sphere when ``unit`` (the default), else as any non-zero quaternion."""
    s = _symbols(name, symbols, [f"{name}_{c}" for c in "wxyz"], 4)
    names = (tuple(x.name for x in s),)
    domain = Domain(unit=names) if unit else Domain(nonzero=names)
    default = "unit quaternion (w, x, y, z)" if unit else "quaternion (w, x, y, z), ≠ 0"
    return Input(name, s, "quaternion", doc or default, domain, noun, layout)


def Vector(name: str, symbols=None, nonzero: bool = False, *, doc: str | None = None, noun: str = "",
           layout: str = "") -> Input:
    """A 3-vector (x, y, z): symbols ``<name>_x`` …; ``nonzero`` keeps samples off the origin."""
    s = _symbols(name, symbols, [f"{name}_{c}" for c in "xyz"], 3)
    domain = Domain(nonzero=(tuple(x.name for x in s),)) if nonzero else Domain()
    default = "vector (x, y, z)" + (", ≠ 0" if nonzero else "")
    return Input(name, s, "vector", doc or default, domain, noun, layout)


def Matrix3(name: str, symbols=None, *, doc: str | None = None, noun: str = "", layout: str = "") -> Input:
    """A 3×3 matrix, flat row-major (m00, m01, …, m22): symbols ``<name>_00`` …"""
    s = _symbols(name, symbols, [f"{name}_{r}{c}" for r in range(3) for c in range(3)], 9)
    return Input(name, s, "matrix3", doc or "3×3 matrix, row-major (m00, m01, …, m22)", Domain(), noun, layout)


def Scalar(name: str, symbol=None, interval: tuple[float, float] | None = None,
           angle: bool = False, positive: bool = False, *, doc: str | None = None, noun: str = "",
           layout: str = "") -> Input:
    """A number: symbol ``<name>`` unless given; sampled in ``interval``, as an angle in
    (-3.1, 3.1), in (0.1, 3) when ``positive``, else in [-2, 2]."""
    (s,) = _symbols(name, None if symbol is None else (symbol,), [name], 1)
    if sum([interval is not None, angle, positive]) > 1:
        raise SpecError(f"argument {name!r}: give at most one of interval, angle, positive")
    if interval is not None:
        domain, default = Domain(intervals=((s.name, float(interval[0]), float(interval[1])),)), (
            f"number in ({interval[0]:g}, {interval[1]:g})")
    elif angle:
        domain, default = Domain(angles=(s.name,)), "angle, radians"
    elif positive:
        domain, default = Domain(positive=(s.name,)), "number > 0"
    else:
        domain, default = Domain(), "number"
    return Input(name, (s,), "scalar", doc or default, domain, noun, layout)


# -- identifiers every target accepts -----------------------------------------------------------

_C_KEYWORDS = set(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary bool true false NULL".split()
)
#: math.h and the names the generated code itself uses (loops, outputs, imports)
_TAKEN = set(
    "sin cos tan asin acos atan atan2 sinh cosh tanh exp log log10 sqrt cbrt pow fabs abs hypot "
    "floor ceil fmod copysign M_PI M_PI_2 math np numpy numba njit prange out i n rows small bad "
    "shape ctypes errno float int tuple len range min max sign pi e".split()
)
_TEMPORARY = re.compile(r"^tmp\d+$")


def identifier_problem(name: str) -> str | None:
    """Why ``name`` is not an identifier every target accepts (None when it is)."""
    if not isinstance(name, str) or not name.isascii() or not name.isidentifier():
        return f"{name!r} is not an ASCII identifier"
    if keyword.iskeyword(name) or keyword.issoftkeyword(name):
        return f"{name!r} is a Python keyword"
    if name in _C_KEYWORDS or name.startswith("__") or re.match(r"^_[A-Z]", name):
        return f"{name!r} is a C keyword or reserved identifier"
    if name in _TAKEN or _TEMPORARY.match(name) or name.startswith(("d_", "_")):
        return f"{name!r} is used by the generated code (math functions, loop and output names)"
    return None


# -- functions ----------------------------------------------------------------------------------


class Function:
    """``name(*arguments) -> expression``, with Jacobians w.r.t. the arguments in ``jacobians``.

    ``expression`` is a sympy expression or Matrix (a column is a vector output, a 3×3 matrix
    is nine entries row-major) in the arguments' symbols. ``domain`` adds to what the
    arguments declare. ``derivation`` and ``result`` name the derivation result the
    expression is built from (as the built-in table's rows do), for the provenance header.

    ``degrees``: ``(argument name, k)`` pairs declaring ``f(s·a) = s^k f(a)`` for every
    ``s > 0`` (``norm``: 1, ``normalize``: 0); each is proved when the function is made
    (``homogeneity.py``), at most one may be non-zero. quatlearn's own generated functions
    use them to evaluate far from 1 without overflow (exact power-of-two scaling);
    :func:`write_package` prints plain formulas and refuses functions that declare them.
    """

    def __init__(self, name: str, arguments, expression, doc: str, jacobians=(), domain: Domain | None = None,
                 targets=ALL_TARGETS, derivation: str | None = None, result: str | None = None,
                 degrees=()):
        self.name = name
        self.arguments = tuple(arguments)
        self.doc = " ".join(str(doc).split())
        self.jacobians = tuple(jacobians)
        self.targets = tuple(targets)
        self.degrees = tuple(degrees)
        self.derivation, self.result = derivation, result
        if not isinstance(expression, (sp.Basic, sp.MatrixBase)):
            try:
                expression = sp.sympify(expression, strict=True)
            except (sp.SympifyError, TypeError) as error:
                raise self.error(f"the expression is not a sympy expression: {error}") from None
        self.expression = expression
        from ._validate_spec import check_arguments, validate

        check_arguments(self)
        domain = domain or Domain()
        try:
            for argument in self.arguments:
                domain = domain.merged(argument.domain)
        except ValueError as error:
            raise self.error(str(error)) from None
        self.domain = domain
        validate(self)

    def error(self, problem: str) -> SpecError:
        return SpecError(f"function {getattr(self, 'name', '?')!r}: {problem}")

    @classmethod
    def from_derivation(cls, name: str, derivation: str, result: str, arguments, doc: str, **options) -> Function:
        """A function whose expression is ``quatlearn.derive.get(derivation).results[result]``."""
        from ..derive import get

        expression = get(derivation).results[result]
        return cls(name, arguments, expression, doc, derivation=derivation, result=result, **options)

    @property
    def provenance(self) -> str:
        """Where the expression comes from, as the generated headers say it."""
        if self.derivation is None:
            return "expression given to quatlearn.codegen.Function"
        return f"from derivation {self.derivation!r}" + (f" result {self.result!r}" if self.result else "")

    @property
    def summary(self) -> str:
        return self.doc

    def expressions(self) -> list[sp.Expr]:
        """The output components, flattened row-major (a scalar is one component)."""
        if isinstance(self.expression, sp.MatrixBase):
            return [sp.sympify(e) for e in self.expression]
        return [sp.sympify(self.expression)]

    @property
    def output_shape(self) -> tuple[int, ...]:
        """``()`` for a scalar, ``(k,)`` for a column or row, ``(r, c)`` for a matrix."""
        e = self.expression
        if not isinstance(e, sp.MatrixBase):
            return ()
        return (len(e),) if 1 in e.shape else tuple(e.shape)

    @property
    def output_size(self) -> int:
        """0 for a scalar output, else the number of components (flattened)."""
        return 0 if not self.output_shape else len(self.expressions())

    def symbols(self) -> list[sp.Symbol]:
        return [s for a in self.arguments for s in a.symbols]

    def argument(self, name: str) -> Input:
        return next(a for a in self.arguments if a.name == name)

    def __repr__(self) -> str:
        return f"Function({self.name!r}, ({', '.join(a.name for a in self.arguments)}))"


def write_package(functions, out_dir, targets=ALL_TARGETS, jacobians: bool = True, report: bool = True,
                  module: str = "formulas", source: str = "the quatlearn.codegen API") -> list[Path]:
    """Write the package of ``functions`` into ``out_dir``; return the paths written.

    Files: ``<module>.py`` (python), ``<module>_numpy.py``, ``<module>_numba.py``,
    ``<module>.h`` (c), ``test_<module>.py`` with ``<module>_spec.json`` (the expressions
    and domains the test checks against) and, with ``report``, ``<module>_operations.md``.
    ``jacobians=False`` leaves the Jacobians out even where functions ask for them.
    ``source`` is named in every file's provenance header (the CLI passes the spec file).
    """
    from .package import build_package

    files = build_package(list(functions), tuple(targets), jacobians, report, module, source)
    directory = Path(out_dir)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in files.items():
        path = directory / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written
