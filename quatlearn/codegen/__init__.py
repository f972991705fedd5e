"""Generate numeric code from the derivations: Python, NumPy, Numba and C99 targets.

>>> from quatlearn import codegen
>>> files = codegen.generate()             # {"scalar.py": "...", "quatlearn.h": "...", ...}
>>> codegen.check()                        # [] when quatlearn/_generated/ matches
[]

Every target prints the same CSE'd kernels (``_kernel.py``) from the same table of
functions (``specs.py``: public :class:`Function` objects, declared and validated as your own
are, compiled by the same CSE step). Output is deterministic: no timestamps, fixed order. The
sympy version that produced the committed files is recorded in ``manifest.json``
(not in the headers), so that ``check`` can tell drift from a sympy upgrade: with
the same sympy the text must match; with another sympy the Python-syntax targets
must agree numerically at random points.

Your own formulas, with Jacobians: ``Function``, the argument kinds ``Quaternion``,
``Vector``, ``Matrix3``, ``Scalar`` and ``write_package`` (see ``quatlearn.codegen.api``).
"""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from . import c99, numba, numpy, python
from .api import Function, Matrix3, Quaternion, Scalar, SpecError, Vector, write_package

__all__ = ["TARGETS", "GENERATED", "generate", "write", "check", "Drift",
           "Function", "Quaternion", "Vector", "Matrix3", "Scalar", "SpecError", "write_package"]

#: target name -> emitter module (each has ``emit() -> {filename: text}``)
TARGETS: dict[str, ModuleType] = {"python": python, "numpy": numpy, "numba": numba, "c": c99}
#: where the committed generated files live
GENERATED = Path(__file__).resolve().parent.parent / "_generated"
MANIFEST = "manifest.json"
#: files whose text may change with sympy as long as their numbers do not
NUMERIC_FILES = {python.FILENAME, numpy.FILENAME, numba.FILENAME}


def generate(targets: list[str] | None = None) -> dict[str, str]:
    """Emit the files of ``targets`` (all by default): ``{filename: text}``."""
    files: dict[str, str] = {}
    for target in targets or list(TARGETS):
        files.update(TARGETS[target].emit())
    return files


def _manifest(files: dict[str, str]) -> str:
    import sympy

    record = {
        "sympy": sympy.__version__,
        "files": {name: TARGETS_BY_FILE[name] for name in sorted(files)},
    }
    return json.dumps(record, indent=2, sort_keys=True) + "\n"


TARGETS_BY_FILE = {
    python.FILENAME: "python",
    python.SIGNATURES: "python",
    numpy.FILENAME: "numpy",
    numba.FILENAME: "numba",
    c99.FILENAME: "c",
}


def write(directory: Path = GENERATED, targets: list[str] | None = None) -> list[Path]:
    """Regenerate into ``directory``; the manifest is written with the full set only."""
    directory.mkdir(parents=True, exist_ok=True)
    files = generate(targets)
    written = []
    for name, text in files.items():
        path = directory / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    if targets is None and directory == GENERATED:
        (directory / MANIFEST).write_text(_manifest(files), encoding="utf-8")
        written.append(directory / MANIFEST)
    return written


@dataclass(frozen=True)
class Drift:
    """One generated file that differs from a fresh regeneration."""

    filename: str
    diff: str


def check(directory: Path = GENERATED) -> list[Drift]:
    """Compare committed files with a regeneration in memory; return what drifted.

    When the manifest's sympy version differs from the installed one, text changes in
    the Python, NumPy and Numba files are accepted if the functions agree numerically
    (to 1e-12) at seeded random points; the C header must still match its text (its
    numbers are checked by the compiled conformance test).
    """
    import sympy

    fresh = generate()
    recorded = _recorded_sympy(directory)
    drifts = []
    for name, text in fresh.items():
        path = directory / name
        committed = path.read_text(encoding="utf-8") if path.exists() else ""
        if committed == text:
            continue
        if recorded != sympy.__version__ and name in NUMERIC_FILES and committed:
            if _numerically_equal(committed, text, TARGETS_BY_FILE[name]):
                continue
        diff = "".join(
            difflib.unified_diff(
                committed.splitlines(keepends=True),
                text.splitlines(keepends=True),
                f"committed/{name}",
                f"regenerated/{name}",
            )
        )
        drifts.append(Drift(name, diff))
    return drifts


def _recorded_sympy(directory: Path) -> str | None:
    path = directory / MANIFEST
    if not path.exists():
        return None
    return json.loads(path.read_text(encoding="utf-8")).get("sympy")


def _load(text: str) -> dict:
    """Execute one of our own generated files (from this package's emitters) in a namespace."""
    namespace: dict = {"__name__": "quatlearn._generated._check"}
    source = text.replace("from .._validate import scalar_error", "scalar_error = None")
    exec(compile(source, "<generated>", "exec"), namespace)
    return namespace


def _numerically_equal(old_text: str, new_text: str, target: str) -> bool:
    """Do two versions of a generated Python-syntax file compute the same numbers?"""
    import numpy as np

    from ._kernel import kernels
    from .evaluate import call, random_points

    old, new = _load(old_text), _load(new_text)
    rng = np.random.default_rng(20170101)
    for k in kernels(target):
        points = random_points(k, 16, rng)
        try:
            with np.errstate(invalid="ignore", divide="ignore"):  # random points leave domains
                a, b = call(target, old, k, points), call(target, new, k, points)
        except KeyError:
            return False
        if not np.allclose(a, b, rtol=1e-12, atol=1e-12, equal_nan=True):
            return False
    return True
