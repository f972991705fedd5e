"""Exceptions raised by quatlearn.

    QuatlearnError                 base of everything quatlearn raises on purpose
    ├── DerivationError            a derivation step or claim did not hold (a bug in quatlearn)
    ├── SlideMismatchError         a derived result differs from the slide's printed formula
    ├── UnknownNameError(KeyError) an unknown derivation / message type / exercise set; lists the valid names
    ├── CodegenDriftError          committed generated code differs from what the derivations give
    ├── GradingError               the grader itself could not run (not a student's failure)
    └── BadEntryError(ValueError)  a bad entry of an array argument (inf, NaN, a zero quaternion…) at an index

Bad user input to the numeric and tf APIs is a ``ValueError`` (or ``TypeError``) that
names the function, the argument, what was expected and what was given; where that is one
entry of an array, a :class:`BadEntryError`, which keeps those parts as attributes.
"""

from __future__ import annotations


class QuatlearnError(Exception):
    """Base class of quatlearn's own exceptions."""


class DerivationError(QuatlearnError):
    """A step of a derivation did not hold: the derivation itself is wrong."""


class SlideMismatchError(QuatlearnError):
    """The derived result differs from the formula the slide prints."""


class UnknownNameError(QuatlearnError, KeyError):
    """A name that is not registered; the message suggests the closest valid names
    ("did you mean 'inverse'?") and lists them all."""

    def __init__(self, kind: str, name: str, valid: list[str] | tuple[str, ...]):
        self.kind, self.name, self.valid = kind, name, tuple(valid)
        self.suggestions = tuple(close_matches(name, self.valid))
        hint = ""
        if self.suggestions:
            hint = " did you mean " + " or ".join(repr(s) for s in self.suggestions) + "?"
        super().__init__(f"unknown {kind} {name!r};{hint} expected one of: {', '.join(self.valid)}")

    def __str__(self) -> str:  # KeyError would repr() the message
        return self.args[0]


def close_matches(name: str, valid: list[str] | tuple[str, ...], n: int = 3) -> list[str]:
    """The valid names closest to ``name`` (case-insensitive, best first; none if none is close).

    A name matching the end of a valid one (``Pose`` for ``geometry_msgs/Pose``) counts too.
    """
    if not isinstance(name, str):
        return []
    import difflib

    folded = {v.lower(): v for v in valid}
    found = [folded[m] for m in difflib.get_close_matches(name.lower(), list(folded), n=n, cutoff=0.6)]
    tails = {v.rsplit("/", 1)[-1].lower(): v for v in valid if "/" in v}
    for m in difflib.get_close_matches(name.lower().rsplit("/", 1)[-1], list(tails), n=n, cutoff=0.75):
        if tails[m] not in found:
            found.append(tails[m])
    return found[:n]


class CodegenDriftError(QuatlearnError):
    """The committed generated sources differ from a fresh regeneration."""


class GradingError(QuatlearnError):
    """The grader could not run (unknown set, unreadable submission, broken bundle)."""


class BadEntryError(QuatlearnError, ValueError):
    """A bad entry of an array argument, found at ``index`` (a tuple of ints over the
    argument's leading axes, ``()`` for an argument that has none):

        multiply(): q must be finite (no inf or NaN); q[3] is [nan, 0.0, 0.0, 0.0]
        normalize(): q must be non-zero; got [0.0, 0.0, 0.0, 0.0]          (index ())

    ``value`` is what the message shows after "is" (the entry as a number or nested list,
    or a word such as "zero") or after "got" (the whole argument). The parts let
    ``quatlearn._dask`` name the index in a whole Dask array (:meth:`moved`) for an error
    found in one of its chunks; the message is built from them, never parsed.
    """

    def __init__(self, function: str, name: str, requirement: str, index: tuple[int, ...], value):
        self.function, self.name, self.requirement = function, name, requirement
        self.index, self.value = tuple(index), value
        where = f"{name}[{', '.join(map(str, self.index))}] is" if self.index else "got"
        super().__init__(f"{function}(): {name} {requirement}; {where} {value}")

    def __reduce__(self):  # pickled with its parts and notes (a worker in another process raises it)
        return (type(self), (self.function, self.name, self.requirement, self.index, self.value),
                self.__dict__)

    def moved(self, offset: tuple[int, ...]) -> BadEntryError:
        """The same error at ``index + offset``, one offset per axis of the index."""
        index = tuple(i + o for i, o in zip(self.index, offset, strict=True))
        return type(self)(self.function, self.name, self.requirement, index, self.value)
