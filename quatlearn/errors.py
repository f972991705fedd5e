"""Exceptions raised by quatlearn.

    QuatlearnError                 base of everything quatlearn raises on purpose
    ├── DerivationError            a derivation step or claim did not hold (a bug in quatlearn)
    ├── SlideMismatchError         a derived result differs from the slide's printed formula
    ├── UnknownNameError(KeyError) an unknown derivation / message type / exercise set; lists the valid names
    ├── CodegenDriftError          committed generated code differs from what the derivations give
    └── GradingError               the grader itself could not run (not a student's failure)

Bad user input to the numeric and tf APIs is a plain ``ValueError`` (or ``TypeError``)
that names the function, the argument, what was expected and what was given.
"""

from __future__ import annotations


class QuatlearnError(Exception):
    """Base class of quatlearn's own exceptions."""


class DerivationError(QuatlearnError):
    """A step of a derivation did not hold: the derivation itself is wrong."""


class SlideMismatchError(QuatlearnError):
    """The derived result differs from the formula the slide prints."""


class UnknownNameError(QuatlearnError, KeyError):
    """A name that is not registered; the message lists the valid names."""

    def __init__(self, kind: str, name: str, valid: list[str] | tuple[str, ...]):
        self.kind, self.name, self.valid = kind, name, tuple(valid)
        super().__init__(f"unknown {kind} {name!r}; expected one of: {', '.join(valid)}")

    def __str__(self) -> str:  # KeyError would repr() the message
        return self.args[0]


class CodegenDriftError(QuatlearnError):
    """The committed generated sources differ from a fresh regeneration."""


class GradingError(QuatlearnError):
    """The grader could not run (unknown set, unreadable submission, broken bundle)."""
