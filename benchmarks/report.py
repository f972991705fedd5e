"""Render one run's results as Markdown: machine, bandwidth, tables, start-up, targets.

>>> cell(2.613, 0.75)
'2.61 (0.75×)'
"""

from __future__ import annotations

from cases import OPERATIONS, size_label
from targets import limit_ns

#: average cores used by other processes above which the report warns
BUSY_WARNING = 0.2
#: median / fastest repeat above which a cell is marked
SPREAD = 2.0

DESCRIPTIONS = {
    "product": "Hamilton product p q",
    "rotate": "rotate one vector by each quaternion",
    "to_matrix": "quaternion to 3×3 rotation matrix",
    "from_rpy": "roll, pitch, yaw to quaternion",
    "conjugate": "conjugate",
    "normalize": "normalise to unit length",
}


def _ns(ns: float) -> str:
    return f"{ns:,.0f}" if ns >= 1000 else f"{ns:.3g}"


def _ratio(ratio: float) -> str:
    return f"{ratio:.2g}×" if ratio < 10 else f"{ratio:,.0f}×"


def cell(ns: float, ratio: float) -> str:
    return f"{_ns(ns)} ({_ratio(ratio)})"


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(row) + " |" for row in rows]


def _machine(results: dict) -> list[str]:
    m, bw = results["machine"], results["bandwidth"]
    v = m["versions"]
    numpy = bw.get("numpy", {})
    openblas = ", ".join(f"{k}={val}" for k, val in m["openblas_environment"].items() if val)
    rows = [
        ["CPU", m["cpu"]],
        ["cores", f"{m['cores']} ({m['usable_cores']} usable)"],
        ["memory", f"{m['memory_gib']} GiB"],
        ["Python", f"{m['python']} on {m['os']}"],
        [
            "numpy",
            (
                f"{v['numpy']} (BLAS {numpy.get('blas', '?')}; "
                f"SIMD {', '.join(numpy.get('simd', [])) or '?'})"
            ),
        ],
        [
            "numba",
            (
                f"{v['numba']} (llvmlite {v['llvmlite']}; threading layer "
                f"{bw.get('numba_threading_layer', '?')}, {bw.get('threads', '?')} threads; "
                f"SVML {'on' if bw.get('numba_svml') else 'off'})"
            ),
        ],
        ["quatlearn", f"{v['quatlearn']} (commit {m.get('commit', 'unknown')})"],
        [
            "peers",
            ", ".join(
                f"{k} {v[k]}"
                for k in (
                    "numpy-quaternion",
                    "quaternionic",
                    "scipy",
                    "pyquaternion",
                    "transforms3d",
                )
            ),
        ],
        [
            "OpenBLAS",
            (
                f"{openblas} set here, removed for the benchmark processes; "
                if openblas
                else "no OPENBLAS_CORETYPE / L2_SIZE override; "
            )
            + f"kernel {numpy.get('openblas_kernel', '?')}",
        ],
    ]
    foreign = m.get("foreign_cores")
    if foreign is not None:
        busy = f"{foreign:.2f} cores on average, from processes other than the benchmark"
        if foreign > BUSY_WARNING:
            busy += " — **the machine was not idle: timings (parallel ones most) are pessimistic**"
        rows.append(["other load during the run", busy])
    return ["## Machine", "", *_table(["", ""], rows)]


def _bandwidth(results: dict) -> list[str]:
    bw = results["bandwidth"]
    gb = bw["gb_per_s"]
    lines = [
        "## Memory bandwidth",
        "",
        (
            f"{bw['method']}, {bw['threads']} thread(s), {bw['n']:.0e} float64 per array: "
            f"**{gb:.1f} GB/s**, the best of the triads run before and between the timings "
            f"({', '.join(f'{x:.1f}' for x in bw['gb_per_s_runs'])} GB/s). "
            "The bandwidth limit of an operation is the bytes it must read and write "
            f"divided by {gb:.1f} GB/s."
        ),
        "",
    ]
    floors = results.get("traffic", {})
    found = floors.get("ops", {})
    rows = [
        [op.name, str(op.bytes_per_element), f"{limit_ns(op.name, gb):.3g}",
         f"{found[op.name]['ns_per_element']:.3g}" if op.name in found else "—"]
        for op in OPERATIONS.values()
        if op.name in results["ops"]
    ]
    header = ["operation", "bytes/element", "limit ns/element", "traffic floor ns/element"]
    notes = [""]
    if found:
        notes.append(
            f"Traffic floor (`traffic.py`, N = {size_label(floors['n'])}, median): a kernel built like the "
            "generated ones that loads every input component and stores every output, with no "
            "arithmetic — what this machine gives that pattern of loads and stores. It is timed "
            "alternately with quatlearn's `out=` call on the same inputs (the Targets rows give "
            "both), since this machine's bandwidth moves between moments of one run.")
    elif "error" in floors:
        notes.append(f"Traffic floors: {floors['error']}")
    return lines + _table(header, rows) + notes


def _batched(results: dict) -> list[str]:
    gb, sizes = results["bandwidth"]["gb_per_s"], results["sizes"]
    rows = results["batched"]
    names = list(dict.fromkeys(r["contender"] for r in rows))
    by_key = {(r["contender"], r["op"], r["n"]): r for r in rows}
    lines = [
        "## Batched operations, float64: ns per element (× bandwidth limit)",
        "",
        (
            "Median over repeats of the call alone (inputs already in each library's own "
            "objects). `out=` writes into a preallocated array; the others allocate their "
            "result. `—`: not run (see notes). `†`: the median is more than "
            f"{SPREAD}× the fastest repeat (other load on the machine, or a parallel region "
            "waiting for a core)."
        ),
        "",
    ]
    for op in results["ops"]:
        limit = limit_ns(op, gb)
        lines += [
            (
                f"### {op}: {DESCRIPTIONS[op]} "
                f"({OPERATIONS[op].bytes_per_element} B/element, limit {limit:.3g} ns)"
            ),
            "",
        ]
        table = []
        for name in names:
            if (name, "*", 0) in by_key:
                table.append([name] + ["—"] * len(sizes))
                continue
            cells = []
            for n in sizes:
                r = by_key.get((name, op, n))
                if r is None or r["status"] != "ok":
                    cells.append("**wrong**" if r and r["status"] == "wrong" else "—")
                else:
                    spread = r["ns_per_element"] > SPREAD * (r.get("best_ns_per_element") or 1e300)
                    text = cell(r["ns_per_element"], r["ns_per_element"] / limit)
                    cells.append(text + (" †" if spread else ""))
            if any(c != "—" for c in cells) or name.startswith("quatlearn"):
                table.append([name] + cells)
        lines += _table(["contender"] + [f"N={size_label(n)}" for n in sizes], table) + [""]
    return lines


def _scalar(results: dict) -> list[str]:
    rows = results["scalar"]
    libraries = list(dict.fromkeys(r["library"] for r in rows))
    ns = {(r["library"], r["op"]): r for r in rows}
    table = []
    for op in dict.fromkeys(r["op"] for r in rows):
        cells = []
        for library in libraries:
            r = ns[(library, op)]
            cells.append(
                _ns(r["ns_per_call"])
                if r["status"] == "ok"
                else ("**wrong**" if r["status"] == "wrong" else "—")
            )
        table.append([op] + cells)
    return [
        "## One quaternion: ns per call",
        "",
        "Median per call, each written as that library's users write it.",
        "",
        *_table(["operation"] + libraries, table),
    ]


def _startup(results: dict) -> list[str]:
    imports, first = results["imports"], results["first_call"]
    rows = []
    if "error" in imports:
        rows.append(["import quatlearn", imports["error"]])
    else:
        rows += [
            ["import numpy", f"{imports['numpy_ms']:.1f} ms"],
            ["import quatlearn, on top of numpy", f"{imports['quatlearn_extra_ms']:.1f} ms"],
            [
                "slowest modules it imports (cumulative)",
                ", ".join(f"{name} {ms:.1f} ms" for name, ms in imports["slowest"]) or "—",
            ],
        ]
    if "error" in first:
        rows.append(["first batched call", first["error"]])
    else:
        if first.get("numba_import_ms") is not None:
            rows.append(
                ["import numba alone, on top of numpy", f"{first['numba_import_ms']:.0f} ms"]
            )
        rows += [
            [f"{step} ({first['backend']} backend, warm cache)", f"{s:.3f} s"]
            for step, s in first["seconds"].items()
        ]
    runs = imports.get("runs") or first.get("runs")
    return ["## Start-up", "", f"Fresh processes, median of {runs}.", "", *_table(["", ""], rows)]


def _targets(results: dict) -> list[str]:
    rows = [[t["name"], t["goal"], t["measured"], f"**{t['status']}**"] for t in results["targets"]]
    return ["## Targets", "", *_table(["target", "goal", "measured", ""], rows)]


def _notes(results: dict) -> list[str]:
    """Every cell without a number, grouped by contender and reason."""
    notes: dict[tuple[str, str, str], tuple[list[str], list[str]]] = {}

    def add(who: str, status: str, detail: str, op: str, size: str = "") -> None:
        ops, sizes = notes.setdefault((who, status, detail), ([], []))
        for item, found in ((op, ops), (size, sizes)):
            if item and item not in found:
                found.append(item)

    for r in results["batched"]:
        if r["status"] != "ok":
            size = size_label(r["n"]) if r["n"] and r["status"] != "n/a" else ""
            add(r["contender"], r["status"], r["detail"], r["op"].replace("*", ""), size)
    for r in results["scalar"]:
        if r["status"] != "ok":
            add(r["library"], r["status"], r["detail"], f"one {r['op']}")
    lines = []
    for (who, status, detail), (ops, sizes) in notes.items():
        where = ", ".join(ops) if 0 < len(ops) < len(results["ops"]) else "every operation"
        at = f" at N={', '.join(sizes)}" if sizes else ""
        lines.append(f"- {who} ({where}): {status}{at}" + (f": {detail}" if detail else ""))
    return ["## Notes", "", *(lines or ["- every cell has a number"])]


def render(results: dict) -> str:
    """The whole report, Markdown."""
    head = [
        "# quatlearn benchmarks",
        "",
        f"`{results['command']}` ({results['mode']} run, {results['elapsed_s']:.0f} s).",
        "",
    ]
    sections = [_machine, _bandwidth, _batched, _scalar, _startup, _targets, _notes]
    body = [line for section in sections for line in [*section(results), ""]]
    return "\n".join(head + body).rstrip() + "\n"
