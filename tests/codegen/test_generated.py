"""The committed generated code: no drift, deterministic, drift detected, sympy-upgrade tolerant."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from quatlearn import codegen
from quatlearn.codegen import GENERATED, MANIFEST


def test_committed_generated_code_matches_derivations():
    drifts = codegen.check()
    assert not drifts, "\n".join(d.diff for d in drifts) + "\nrun `quatlearn codegen`"


def test_generated_headers_name_their_derivations_and_say_do_not_edit():
    for name in codegen.generate():
        text = (GENERATED / name).read_text(encoding="utf-8")
        assert "do not edit" in text.splitlines()[-1] or "do not edit" in text[:3000]
        assert "derivation 'product'" in text
        assert "sympy" not in text.split("\n\n")[0].lower(), "the sympy version lives in the manifest"


def _generate_with_seed(seed: str, directory: Path) -> dict[str, str]:
    script = (
        "import sys; from pathlib import Path; from quatlearn import codegen; "
        "codegen.write(Path(sys.argv[1]), list(codegen.TARGETS))"
    )
    environment = {**os.environ, "PYTHONHASHSEED": seed}
    subprocess.run([sys.executable, "-c", script, str(directory)], check=True, env=environment)
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(directory.iterdir())}


def test_generation_is_independent_of_the_hash_seed(tmp_path):
    first = _generate_with_seed("1", tmp_path / "one")
    second = _generate_with_seed("4242", tmp_path / "two")
    assert first == second
    assert set(first) == set(codegen.generate())


def _copy_generated(tmp_path: Path) -> Path:
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


def test_check_reports_a_diff_when_a_file_drifts(tmp_path):
    copy = _copy_generated(tmp_path)
    path = copy / "scalar.py"
    path.write_text(path.read_text(encoding="utf-8").replace("w1*w2 - x1*x2", "w1*w2 + x1*x2"), encoding="utf-8")
    drifts = codegen.check(copy)
    assert [d.filename for d in drifts] == ["scalar.py"]
    assert "-" in drifts[0].diff and "+" in drifts[0].diff and "w1*w2 + x1*x2" in drifts[0].diff


def test_other_sympy_version_accepts_equal_numbers_rejects_wrong_ones(tmp_path):
    copy = _copy_generated(tmp_path)
    manifest = json.loads((copy / MANIFEST).read_text(encoding="utf-8"))
    manifest["sympy"] = "0.0-older"
    (copy / MANIFEST).write_text(json.dumps(manifest), encoding="utf-8")
    path = copy / "batched_numpy.py"
    original = path.read_text(encoding="utf-8")
    path.write_text(original.replace("w1*w2 - x1*x2", "-x1*x2 + w1*w2"), encoding="utf-8")
    assert codegen.check(copy) == [], "same numbers, other text: accepted under another sympy"
    path.write_text(original.replace("w1*w2 - x1*x2", "w1*w2 + x1*x2"), encoding="utf-8")
    assert [d.filename for d in codegen.check(copy)] == ["batched_numpy.py"]
    header = copy / "quatlearn.h"
    header.write_text(header.read_text(encoding="utf-8") + "\n", encoding="utf-8")
    assert "quatlearn.h" in [d.filename for d in codegen.check(copy)]


def test_manifest_records_the_sympy_version():
    import sympy

    manifest = json.loads((GENERATED / MANIFEST).read_text(encoding="utf-8"))
    assert manifest["sympy"] == sympy.__version__ or pytest.skip("generated with another sympy")
    assert set(manifest["files"]) == set(codegen.generate())


def test_c_header_compiles_standalone_with_warnings_as_errors(tmp_path):
    compiler = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if compiler is None:
        pytest.skip("no C compiler on this machine (cc, gcc or clang)")
    source = tmp_path / "use.c"
    source.write_text(
        '#include "quatlearn.h"\n#include <stdio.h>\n'
        "int main(void) { double q[4], v[3] = {1, 0, 0}, out[3];\n"
        "  ql_from_rpy(0.0, 0.0, M_PI / 2, q); ql_rotate(q, v, out);\n"
        '  printf("%.12f %.12f %.12f\\n", out[0], out[1], out[2]); return 0; }\n',
        encoding="utf-8",
    )
    binary = tmp_path / "use"
    subprocess.run([compiler, "-std=c99", "-Wall", "-Werror", "-Wextra", "-pedantic", f"-I{GENERATED}",
                    str(source), "-o", str(binary), "-lm"], check=True, capture_output=True)
    printed = subprocess.run([str(binary)], check=True, capture_output=True, text=True).stdout.split()
    assert [round(float(v), 9) for v in printed] == [0.0, 1.0, 0.0]
