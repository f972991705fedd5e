"""The wheel: generated code and the student half of the exercises, never solutions."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def wheel_names(tmp_path_factory) -> set[str]:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(ROOT)],
                   check=True, capture_output=True, timeout=600)
    (wheel,) = out.glob("quatlearn-*.whl")
    return set(zipfile.ZipFile(wheel).namelist())


def test_wheel_ships_generated_code_and_c_header(wheel_names):
    for name in ("scalar.py", "batched_numba.py", "batched_numpy.py", "quatlearn.h", "manifest.json"):
        assert f"quatlearn/_generated/{name}" in wheel_names


def test_wheel_ships_student_files_of_every_set_but_no_solution_or_hidden_checks(wheel_names):
    sets = sorted(p.parent.name for p in (ROOT / "exercises").glob("*/manifest.json"))
    assert len(sets) >= 6
    for name in sets:
        for student_file in ("manifest.json", "student.py", "student.ipynb", "public.py"):
            assert f"quatlearn/exercises/{name}/{student_file}" in wheel_names
    assert not [n for n in wheel_names if n.endswith(("solution.py", "hidden.py"))]
