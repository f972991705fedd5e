"""quatlearn on Dask arrays on a distributed.LocalCluster: 1e8 products, cost per chunk.

    python benchmarks/dask_cluster.py [--quick] [--n 1e8] [--chunk 1e6] [--out benchmarks/RESULTS.md]

Three measurements, each on a fresh ``LocalCluster`` of worker processes:

1. **1e8 products** ``multiply(p, q)`` with p, q random float64 (N, 4) generated *inside*
   the cluster (``dask.array.random``) and persisted in the workers' memory before timing
   (2 × 3.2 GB; nothing goes through the client), chunks of ``--chunk`` rows; each chunk's
   product is reduced to its first row inside the same task, so the timing is the kernels
   and the scheduling, not a 3.2 GB transfer. On 1 worker × 2 threads and on 2 workers ×
   1 thread (this machine has 2 cores).
2. **Cost per chunk**: the same on ``--sweep-n`` rows for chunk sizes from 1e3 to 1e6 rows;
   a least-squares line ``wall / chunks = fixed + rows × per_row`` gives the fixed cost of
   a chunk (scheduling, transfer of the task, the Python around the kernel) and the cost
   of a row when the cluster is busy.
3. **Direct**: the same product called in this process on NumPy arrays (numba's parallel
   kernel on both cores), the floor the cluster is compared to.

From the fit, a small model of M machines like this one: ``T(M) ≈ (chunks × fixed +
N × per_row) / M`` — each machine brings its own cores and memory bandwidth, and the
scheduler's share of ``fixed`` (one process) does not shrink with M, so the model is
optimistic once ``chunks × fixed / M`` nears the scheduler's own time; chunks whose fixed
cost is a small part of their time keep that share small.

It writes the Dask section of ``RESULTS.md`` between its markers (``run.py`` keeps it,
and turns the numbers stored in it into the Dask rows of the Targets table).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import machine  # noqa: E402
from sections import Section  # noqa: E402
RESULTS = HERE / "RESULTS.md"
BEGIN, END = "<!-- dask:begin -->", "<!-- dask:end -->"
SECTION = Section(BEGIN, END)
_DATA = re.compile(r"<!-- dask-data (\{.*?\}) -->", re.S)
LAYOUTS = ((1, 2), (2, 1))  # (workers, threads per worker)
SWEEP_CHUNKS = (1_000, 3_000, 10_000, 30_000, 100_000, 300_000, 1_000_000)
MACHINES = (1, 4, 16, 64)
#: Targets: the best layout's 1e8 wall time within this factor of the direct call
WALL_FACTOR = 2.0
#: Targets: a chunk of CHUNK_GOAL_ROWS rows spends at most this share on its fixed cost
FIXED_SHARE, CHUNK_GOAL_ROWS = 0.10, 1_000_000


def _first_row(block: np.ndarray) -> np.ndarray:
    return block[:1]


def _heads(lazy):
    """One row per chunk of ``lazy`` (fused into the chunk's own task by Dask)."""
    return lazy.map_blocks(_first_row, chunks=((1,) * lazy.numblocks[0], lazy.chunks[1]))


@contextmanager
def _cluster(workers: int, threads: int):
    import distributed

    with distributed.LocalCluster(n_workers=workers, threads_per_worker=threads, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster, \
            distributed.Client(cluster) as client:
        yield client


def _inputs(client, n: int, chunk: int, seed: int = 20240613):
    import dask.array as da
    import distributed

    rng = da.random.default_rng(seed)
    p = rng.standard_normal((n, 4), chunks=(chunk, 4))
    q = rng.standard_normal((n, 4), chunks=(chunk, 4))
    p, q = client.persist([p, q])
    distributed.wait([p, q])
    return p, q


def _wall(client, lazy, repeats: int) -> float:
    """Best wall time of ``repeats`` computations (the first, warming numba, discarded)."""
    import distributed

    times = []
    for _ in range(repeats + 1):
        start = time.perf_counter()
        distributed.wait(client.compute(lazy))
        times.append(time.perf_counter() - start)
    return min(times[1:])


def _warm(client) -> None:
    """Compile or load every worker's kernels before anything is timed."""
    import quatlearn as ql

    client.run(lambda: ql.multiply(np.ones((1, 4)), np.ones((1, 4))))


def layouts(n: int, chunk: int, repeats: int) -> list[dict]:
    import quatlearn as ql

    rows = []
    for workers, threads in LAYOUTS:
        with _cluster(workers, threads) as client:
            _warm(client)
            p, q = _inputs(client, n, chunk)
            seconds = _wall(client, _heads(ql.multiply(p, q)), repeats)
            del p, q
        rows.append({"workers": workers, "threads": threads, "n": n, "chunk": chunk,
                     "chunks": -(-n // chunk), "seconds": seconds, "ns_per_row": seconds / n * 1e9})
    return rows


def sweep(n: int, chunks: tuple[int, ...], repeats: int, workers: int, threads: int) -> dict:
    import quatlearn as ql

    points = []
    with _cluster(workers, threads) as client:
        _warm(client)
        for chunk in chunks:
            p, q = _inputs(client, n, chunk)
            seconds = _wall(client, _heads(ql.multiply(p, q)), repeats)
            count = -(-n // chunk)
            points.append({"chunk": chunk, "chunks": count, "seconds": seconds,
                           "seconds_per_chunk": seconds / count})
            del p, q
    rows = np.array([pt["chunk"] for pt in points], float)
    per_chunk = np.array([pt["seconds_per_chunk"] for pt in points])
    per_row, fixed = np.polyfit(rows, per_chunk, 1)
    return {"workers": workers, "threads": threads, "n": n, "points": points,
            "fixed_s": float(fixed), "per_row_ns": float(per_row * 1e9)}


def direct(n: int, repeats: int) -> dict:
    """ns per row of one in-process call on NumPy arrays, numba's parallel kernel."""
    import quatlearn as ql

    rng = np.random.default_rng(1)
    p, q = rng.standard_normal((n, 4)), rng.standard_normal((n, 4))
    ql.multiply(p, q)
    best = min(_timed(lambda: ql.multiply(p, q)) for _ in range(repeats))
    return {"n": n, "seconds": best, "ns_per_row": best / n * 1e9}


def _timed(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def model(fit: dict, n: int, chunk: int) -> list[dict]:
    chunks = -(-n // chunk)
    return [{"machines": m, "chunks": chunks,
             "seconds": (chunks * fit["fixed_s"] + n * fit["per_row_ns"] * 1e-9) / m}
            for m in MACHINES]


def measure(args: argparse.Namespace) -> dict:
    started, load = time.perf_counter(), machine.LoadMeter.start()
    m = machine.describe()
    v = m["versions"]
    results = {"machine": f"{m['cpu']}, {m['cores']} cores, {m['memory_gib']} GiB; quatlearn "
                          f"{v['quatlearn']} (commit {m.get('commit', 'unknown')}), numba {v['numba']}, "
                          f"dask {_version('dask')}, distributed {_version('distributed')}"}
    print("direct call", file=sys.stderr, flush=True)
    results["direct"] = direct(min(args.n, 10_000_000), args.repeats)
    print("layouts", file=sys.stderr, flush=True)
    results["layouts"] = layouts(args.n, args.chunk, args.repeats)
    print("cost per chunk", file=sys.stderr, flush=True)
    chunks = tuple(c for c in SWEEP_CHUNKS if c <= args.sweep_n)
    best = min(results["layouts"], key=lambda r: r["seconds"])
    results["sweep"] = sweep(args.sweep_n, chunks, args.repeats, best["workers"], best["threads"])
    results["model"] = model(results["sweep"], args.n, args.chunk)
    results["elapsed_s"] = time.perf_counter() - started
    results["foreign_cores"] = load.foreign_cores()
    return results


def _version(name: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(name)
    except PackageNotFoundError:
        return "not installed"


def _s(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


def _load(cores: float | None) -> str:
    if cores is None:
        return "other load unknown"
    warning = " — **the machine was not idle: timings are pessimistic**" if cores > 0.2 else ""
    return f"other processes kept {cores:.2f} cores busy on average{warning}"


def render(results: dict, command: str) -> str:
    d, fit = results["direct"], results["sweep"]
    lines = [BEGIN, "## Dask on a distributed.LocalCluster", "",
             f"`{command}` ({results['elapsed_s']:.0f} s; {results['machine']}; "
             f"{_load(results.get('foreign_cores'))}). "
             "`multiply(p, q)` on Dask arrays: p, q random float64 generated and persisted in "
             "the workers, each chunk's product reduced to its first row in the same task; "
             "best of the repeats after a warm-up. Worker processes, one LocalCluster per layout.",
             "", "| layout | N | chunk rows | chunks | wall | ns/row | × direct call |",
             "|---|---|---|---|---|---|---|"]
    for r in results["layouts"]:
        lines.append(f"| {r['workers']} worker(s) × {r['threads']} thread(s) | {r['n']:.0e} | "
                     f"{r['chunk']:.0e} | {r['chunks']} | {_s(r['seconds'])} | "
                     f"{r['ns_per_row']:.3g} | {r['ns_per_row'] / d['ns_per_row']:.2g}× |")
    lines += ["", f"Direct: one in-process call on NumPy arrays of {d['n']:.0e} rows (numba's "
              f"parallel kernel, both cores): {d['ns_per_row']:.3g} ns/row.", "",
              f"### Cost per chunk ({fit['workers']} worker(s) × {fit['threads']} thread(s), "
              f"N = {fit['n']:.0e})", "",
              "| chunk rows | chunks | wall | wall / chunks |", "|---|---|---|---|"]
    for pt in fit["points"]:
        lines.append(f"| {pt['chunk']:.0e} | {pt['chunks']} | {_s(pt['seconds'])} | "
                     f"{pt['seconds_per_chunk'] * 1e6:.3g} µs |")
    chunk = results["layouts"][0]["chunk"]
    share = fit["fixed_s"] / (fit["fixed_s"] + chunk * fit["per_row_ns"] * 1e-9)
    lines += ["", f"Least-squares line: **{fit['fixed_s'] * 1e6:.0f} µs fixed per chunk + "
              f"{fit['per_row_ns']:.3g} ns per row** (the cluster's throughput: both threads "
              f"busy). At {chunk:.0e} rows per chunk the fixed part is {share:.1%} of a chunk.",
              "", f"### Expected on M machines like this one (N = {results['layouts'][0]['n']:.0e}, "
              f"chunks of {chunk:.0e} rows)", "",
              "`T(M) ≈ (chunks × fixed + N × per_row) / M`: every machine adds cores and memory "
              "bandwidth; the scheduler (one process) keeps its share of the fixed cost, so this "
              "is optimistic once `chunks × fixed / M` nears the scheduler's own time per task "
              "times the chunks.", "", "| machines | predicted wall |", "|---|---|"]
    lines += [f"| {m['machines']} | {_s(m['seconds'])} |" for m in results["model"]]
    lines += ["", f"<!-- dask-data {json.dumps(results)} -->", END]
    return "\n".join(lines) + "\n"


def existing_section(path: Path = RESULTS) -> str:
    """The Dask section now in ``path``, markers included ("" if none): for ``run.py``,
    which rewrites the whole file, to keep it."""
    return SECTION.existing(path)


def stored_results(path: Path = RESULTS) -> dict | None:
    """The numbers behind the Dask section in ``path`` (None if it has none)."""
    found = _DATA.search(existing_section(path))
    return json.loads(found.group(1)) if found else None


def write_section(section: str, path: Path = RESULTS) -> None:
    """Replace the Dask section in ``path`` (append it if absent)."""
    SECTION.write(section, path)


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="N = 1e6, sweep on 1e5 rows")
    p.add_argument("--n", type=lambda s: int(float(s)), default=100_000_000)
    p.add_argument("--chunk", type=lambda s: int(float(s)), default=1_000_000)
    p.add_argument("--sweep-n", type=lambda s: int(float(s)), default=1_000_000)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--out", type=Path, default=RESULTS, help="Markdown file holding the section")
    p.add_argument("--no-write", action="store_true", help="print only")
    args = p.parse_args(argv)
    if args.quick:
        args.n, args.chunk, args.sweep_n, args.repeats = 1_000_000, 100_000, 100_000, 2
    return args


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    results = measure(args)
    shown = [a for k, a in enumerate(argv)  # the measuring options only
             if a != "--no-write" and not a.startswith("--out") and argv[k - 1:k] != ["--out"]]
    command = " ".join(["python", "benchmarks/dask_cluster.py", *shown])
    section = render(results, command)
    print(section)
    if not args.no_write:
        write_section(section, args.out)
        print(f"wrote the Dask section of {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())


def dask_targets(stored: dict | None) -> list:
    """Targets rows from the numbers stored in the Dask section (``n/a`` without one)."""
    from targets import Target

    wall_goal = f"≤ {WALL_FACTOR:g}× the direct in-process call, per row"
    share_goal = f"≤ {FIXED_SHARE:.0%} of a {CHUNK_GOAL_ROWS:.0e}-row chunk's time"
    if not stored:
        missing = "not measured (python benchmarks/dask_cluster.py)"
        return [Target("Dask multiply, best layout", wall_goal, missing, "n/a"),
                Target("Dask fixed cost per chunk", share_goal, missing, "n/a")]
    best = min(stored["layouts"], key=lambda r: r["seconds"])
    direct_ns, fit = stored["direct"]["ns_per_row"], stored["sweep"]
    ratio = best["ns_per_row"] / direct_ns
    wall = Target(
        f"Dask multiply N={best['n']:.0e}, best layout", wall_goal,
        f"{ratio:.2g}× ({best['ns_per_row']:.3g} ns/row on {best['workers']} worker(s) × "
        f"{best['threads']} thread(s), chunks of {best['chunk']:.0e}; direct {direct_ns:.3g} ns/row)",
        "PASS" if ratio <= WALL_FACTOR else "MISS")
    chunk_s = fit["fixed_s"] + CHUNK_GOAL_ROWS * fit["per_row_ns"] * 1e-9
    share = fit["fixed_s"] / chunk_s
    fixed = Target(
        "Dask fixed cost per chunk", share_goal,
        f"{share:.1%} ({fit['fixed_s'] * 1e6:.0f} µs fixed + {fit['per_row_ns']:.3g} ns/row)",
        "PASS" if share <= FIXED_SHARE else "MISS")
    return [wall, fixed]
