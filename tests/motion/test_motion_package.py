"""The committed generated package quatlearn/_generated/motion/: it is what the function
table produces (byte for byte), and its own generated test passes (every target against the
derivations' expressions at seeded random points, the Taylor branches near their thresholds).

Regenerating takes minutes of sympy, so the package carries a record (``motion_record.json``):
a fingerprint of everything the generator reads and the SHA-256 of every file it wrote. The
files are checked against the record each run; they are regenerated and compared only when
the inputs' fingerprint differs from the recorded one, which is when they can have drifted.
The table's expressions are checked in ``motion_spec.json``, which is that table written out
(the record pins it to the generator's output)."""

from __future__ import annotations

import ast
import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from quatlearn.codegen import motion as table
from quatlearn.derive import get

COMMITTED = table.OUT
PACKAGE = COMMITTED.parents[1]  # quatlearn/


def _record() -> dict:
    return json.loads((COMMITTED / table.RECORD).read_text(encoding="utf-8"))


def _generated_files(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.is_file() and p.name != "__init__.py")


def test_the_committed_files_are_the_recorded_ones():
    """No generated file was edited, added or removed after the generator wrote the record."""
    recorded = _record()["files"]
    assert [n for n in _generated_files(COMMITTED) if n != table.RECORD] == sorted(recorded)
    for name, digest in recorded.items():
        assert hashlib.sha256((COMMITTED / name).read_bytes()).hexdigest() == digest, \
            f"{name} is not the file the generator wrote (regenerate: python -m quatlearn.codegen.motion)"


def test_regeneration_reproduces_the_committed_files(tmp_path_factory):
    """Unchanged inputs make the same files (the record stands for the regeneration); changed
    inputs are regenerated here and must give the committed files, byte for byte."""
    if _record()["inputs"] == table.fingerprint():
        return
    fresh = tmp_path_factory.mktemp("motion")
    table.write(fresh)
    assert _generated_files(fresh) == _generated_files(COMMITTED)
    for name in _generated_files(fresh):
        if name != table.RECORD:
            assert (fresh / name).read_bytes() == (COMMITTED / name).read_bytes(), f"{name} drifted"
    # same files from the new inputs: only the record's fingerprint is stale
    assert _record()["files"] == table.record(fresh)["files"]


def _imported_quatlearn_modules(path: Path) -> set[str]:
    """The top-level quatlearn modules a file of quatlearn/<folder>/ imports (``from ..x``)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level == 2:
            names = [node.module] if node.module else [a.name for a in node.names]
            found |= {n.split(".")[0] for n in names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("quatlearn."):
            found.add(node.module.split(".")[1])
    return found


def test_the_fingerprint_covers_every_quatlearn_module_the_generator_imports():
    covered = {Path(name).stem for name in table.INPUTS}
    imported = set()
    for folder in ("derive", "codegen"):
        for path in (PACKAGE / folder).rglob("*.py"):
            imported |= _imported_quatlearn_modules(path)
    imported -= {"__version__"}  # quatlearn's version: hashed by itself
    assert imported <= covered, f"inputs outside the fingerprint: {sorted(imported - covered)}"


def test_the_fingerprint_changes_with_any_input(tmp_path):
    for name in table.INPUTS:
        source = PACKAGE / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, tmp_path / name)
    before = table.fingerprint(tmp_path)
    assert before == table.fingerprint()
    kinematics = tmp_path / "derive" / "kinematics.py"
    kinematics.write_text(kinematics.read_text(encoding="utf-8") + "\n# changed\n", encoding="utf-8")
    assert table.fingerprint(tmp_path) != before


def test_the_generated_test_passes():
    result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                             str(COMMITTED / "test_motion.py")], capture_output=True, text=True, timeout=1800)
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]
    assert " passed" in result.stdout and "failed" not in result.stdout


@pytest.fixture(scope="module")
def by_name():
    """The table's expressions as written to motion_spec.json (eval of sympy's srepr)."""
    spec = json.loads((COMMITTED / f"{table.MODULE}_spec.json").read_text(encoding="utf-8"))
    return {f["name"]: sp.Matrix([eval(text, vars(sp)) for text in f["value"]])
            for f in spec["functions"]}


def _symbols(spec_names, names):
    return [next(s for s in spec_names if s.name == name) for name in names]


def test_the_table_takes_the_derivations_results(by_name):
    """Spot checks that the table's expressions are the derivations' results, not retyped."""
    assert by_name["exp_map"] == get("exp-map").results["quaternion"]
    assert by_name["exact_step"] == get("integration").results["exact_step"]
    assert by_name["euler_step"] == get("integration").results["euler_step"]
    assert by_name["rpy_rates_determinant"] == sp.Matrix([get("euler-rates").results["determinant"]])


def test_rk4_with_one_rate_is_the_derived_constant_rate_step(by_name):
    rk4 = by_name["rk4_step"]
    symbols = rk4.free_symbols
    omega = _symbols(symbols, ("omega0_x", "omega0_y", "omega0_z"))
    same = {s: omega[k] for k, s in enumerate(_symbols(symbols, ("omega1_x", "omega1_y", "omega1_z")))}
    same |= {s: omega[k] for k, s in enumerate(_symbols(symbols, ("omega2_x", "omega2_y", "omega2_z")))}
    derived = get("integration").results["rk4_step"]
    rate = dict(zip(sp.symbols("omega_x omega_y omega_z", real=True), omega))
    difference = (rk4.xreplace(same) - derived.xreplace(rate)).applyfunc(sp.expand)
    assert difference == sp.zeros(4, 1)


def test_the_world_inverse_inverts_the_derived_world_matrix(by_name):
    rpy = sp.symbols("phi theta psi", real=True)
    e_world = get("euler-rates").results["rates_to_world"]
    omega = sp.Matrix(sp.symbols("omega_x omega_y omega_z", real=True))
    inverse = by_name["world_to_rpy_rates"].jacobian(omega)
    assert (inverse * e_world).applyfunc(sp.simplify) == sp.eye(3)
    assert set(by_name["world_to_rpy_rates"].free_symbols) <= set(rpy) | set(omega)
