"""The benchmark harness runs end to end on tiny inputs and writes a well-formed report.

No timing assertions: only that every part ran, every table is rectangular, and every
result the harness measured agreed with plain NumPy (so each peer is called with its
own component order).
"""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SECTIONS = (
    "## Machine",
    "## Memory bandwidth",
    "## Batched operations",
    "## One quaternion",
    "## Start-up",
    "## Targets",
    "## Notes",
)
PEER_MODULES = {
    "numpy-quaternion": "quaternion",
    "quaternionic": "quaternionic",
    "scipy": "scipy",
    "pyquaternion": "pyquaternion",
    "transforms3d": "transforms3d",
}


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> tuple[str, dict]:
    out = tmp_path_factory.mktemp("bench")
    command = [
        sys.executable,
        str(ROOT / "benchmarks" / "run.py"),
        "--quick",
        "--sizes",
        "1,64",
        "--budget",
        "0.001",
        "--startup-runs",
        "1",
        "--bandwidth-n",
        "100000",
        "--no-numba-bandwidth",
        "--backends",
        "numpy",
        "--out",
        str(out / "RESULTS.md"),
        "--json",
        str(out / "results.json"),
    ]
    done = subprocess.run(command, check=False, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return (out / "RESULTS.md").read_text(), json.loads((out / "results.json").read_text())


def _tables(markdown: str) -> list[list[str]]:
    tables, current = [], []
    for line in markdown.splitlines() + [""]:
        if line.startswith("|"):
            current.append(line)
        elif current:
            tables.append(current)
            current = []
    return tables


def test_report_has_every_section(run):
    markdown, _ = run
    for section in SECTIONS:
        assert section in markdown


def test_report_tables_are_rectangular(run):
    markdown, _ = run
    for table in _tables(markdown):
        widths = {line.count("|") for line in table}
        assert len(widths) == 1, table
        assert re.fullmatch(r"\|(---\|)+", table[1]), table


def test_report_batched_tables_have_one_column_per_size(run):
    markdown, results = run
    sections = {part.split(":", 1)[0]: part for part in markdown.split("\n### ")[1:]}
    for op in results["ops"]:
        header = next(line for line in sections[op].splitlines() if line.startswith("|"))
        assert header == "| contender | N=1 | N=64 |"


def test_results_installed_peers_measured_and_agree(run):
    _, results = run
    installed = ["numpy"] + [p for p, m in PEER_MODULES.items() if importlib.util.find_spec(m)]
    statuses = {(r["contender"], r["op"], r["n"]): r["status"] for r in results["batched"]}
    for peer in installed:
        assert statuses[(peer, "product", 64)] == "ok", peer
        assert statuses[(peer, "rotate", 64)] == "ok", peer
        assert statuses[(peer, "to_matrix", 64)] == "ok", peer
        assert statuses[(peer, "from_rpy", 64)] == "ok", peer
    assert "wrong" not in {r["status"] for r in results["batched"] + results["scalar"]}


def test_results_quatlearn_measured_when_api_exists(run):
    _, results = run
    import quatlearn

    if not hasattr(quatlearn, "multiply"):
        pytest.skip("quatlearn.multiply not written yet")
    statuses = {(r["contender"], r["op"], r["n"]): r["status"] for r in results["batched"]}
    for name in ("quatlearn[numpy] out=", "quatlearn[numpy]"):
        for op in ("product", "rotate", "to_matrix", "from_rpy"):
            assert statuses[(name, op, 64)] == "ok", (name, op)


def test_targets_each_have_a_verdict(run):
    _, results = run
    names = [t["name"] for t in results["targets"]]
    assert len(names) == len(set(names)) >= 15
    assert {t["status"] for t in results["targets"]} <= {"PASS", "MISS", "n/a"}
    assert results["bandwidth"]["gb_per_s"] > 0


def test_traffic_floors_load_every_input_and_store_every_output():
    """Each floor kernel stores, per row, sums that use every loaded component exactly once
    (none can be dropped by the compiler), across block boundaries and a ragged last block."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import traffic
    from cases import OPERATIONS

    rows = 2 * traffic.BLOCK + 5
    rng = np.random.default_rng(1)
    for op in ("product", "rotate", "to_matrix"):
        inputs, writes = OPERATIONS[op].inputs, OPERATIONS[op].writes
        arrays = [rng.integers(-50, 50, size=(rows, width)).astype(float) for width in inputs]
        out = np.full(rows * writes, np.nan)
        traffic._compiled(op)(*[a.ravel() for a in arrays], out)
        loads = np.concatenate(arrays, axis=1)
        expected = (np.stack([loads[:, k::writes].sum(axis=1) for k in range(writes)], axis=1)
                    if loads.shape[1] >= writes else loads[:, np.arange(writes) % loads.shape[1]])
        assert np.array_equal(out.reshape(rows, writes), expected), op
        used = sorted(int(n) for n in re.findall(r"x(\d+)", traffic.floor_source(inputs, writes).split("for i in")[1]))
        assert set(used) == set(range(sum(inputs))), op
