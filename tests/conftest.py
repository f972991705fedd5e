"""Test-suite wide settings.

The notebooks under ``tests/grading/`` are hostile or sample *submissions* (one is broken
JSON on purpose): they are inputs of grading tests, not notebooks for nbval to run.

Hypothesis runs without a per-example deadline: the first example that reaches a Numba
kernel compiles it (seconds on a slow machine, more on Python versions whose Numba has a
cold cache), and a deadline would fail a correct function for that. Speed is measured in
``benchmarks/``, never asserted in tests.

With ``QUATLEARN_NO_SKIPS=1`` (``.ci/run`` sets it, after installing everything the suite
needs, OS packages included) a skipped test fails: in CI a skip is a missing dependency.
"""

import ctypes
import os
import shutil
import subprocess
from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("quatlearn", deadline=None)
settings.load_profile("quatlearn")

collect_ignore_glob = ["grading/*.ipynb"]


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped and not hasattr(report, "wasxfail") and os.environ.get("QUATLEARN_NO_SKIPS") == "1":
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome, report.longrepr = "failed", f"skipped where nothing may be: {reason}"


@pytest.fixture(scope="session")
def c_library(tmp_path_factory):
    """``build(name, source)``: ``source`` (C99 that includes ``quatlearn.h``) compiled with
    warnings as errors into a shared library, loaded with ctypes; skips without a compiler."""
    compiler = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if compiler is None:
        pytest.skip("no C compiler on this machine (cc, gcc or clang)")
    generated = Path(__file__).resolve().parent.parent / "quatlearn" / "_generated"

    def build(name: str, source: str) -> ctypes.CDLL:
        directory = tmp_path_factory.mktemp(name)
        (directory / f"{name}.c").write_text(source, encoding="utf-8")
        library = directory / f"lib{name}.so"
        subprocess.run([compiler, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
                        "-shared", "-fPIC", f"-I{generated}", str(directory / f"{name}.c"),
                        "-o", str(library), "-lm"], check=True, capture_output=True, text=True)
        return ctypes.CDLL(str(library))

    return build
