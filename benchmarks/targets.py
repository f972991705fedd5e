"""The performance goals, checked against one run's results: one table of goals here.

Each target gives PASS or MISS with the numbers behind it, or ``n/a`` when the run
did not measure what it needs (quatlearn missing, a quick run without N = 1e7 uses
its largest N and says so). Targets are about the default (numba) backend.

>>> limit_ns("product", gb_per_s=32.0)     # 96 bytes at 32 GB/s
3.0
"""

from __future__ import annotations

from dataclasses import dataclass

from cases import OPERATIONS, size_label

BIG_N = 10_000_000
SMALL_N = 1_000
#: op -> (bound with out=, bound allocating), multiples of the bandwidth limit at N = 1e7
BANDWIDTH_GOALS = {"product": (1.5, 2.5), "rotate": (1.3, 2.5), "to_matrix": (1.3, 2.5)}
#: from_rpy at N = 1e7: at least this many times faster than plain NumPy's half-angle formula,
#: and within this multiple of its bandwidth limit
RPY_SPEEDUP, RPY_RATIO = 5.0, 4.0
#: one quaternion (N = 1): at most this many ns per batched call
ONE_QUATERNION_NS = 1000.0
SCALAR_NS = 1000.0
IMPORT_MS = 50.0
FIRST_CALL_S = 0.7
SCALAR_PEERS = ("transforms3d", "pyquaternion", "scipy")
DEFAULT_BACKEND = "numba"


@dataclass(frozen=True)
class Target:
    name: str
    goal: str
    measured: str
    status: str  # PASS | MISS | n/a


def limit_ns(op: str, gb_per_s: float) -> float:
    """The bandwidth limit of ``op`` in ns per element."""
    return OPERATIONS[op].bytes_per_element / gb_per_s


def _status(ok: bool) -> str:
    return "PASS" if ok else "MISS"


class _Batched:
    """ns/element lookups over the batched rows."""

    def __init__(self, rows: list[dict]):
        ok = [r for r in rows if r["status"] == "ok"]
        self._ns = {(r["contender"], r["op"], r["n"]): r["ns_per_element"] for r in ok}
        self._best = {(r["contender"], r["op"], r["n"]): r.get("best_ns_per_element") for r in ok}
        self.sizes = sorted({r["n"] for r in rows if r["n"] > 0})

    def get(self, contender: str, op: str, n: int) -> float | None:
        """Median ns/element."""
        return self._ns.get((contender, op, n))

    def best(self, contender: str, op: str, n: int) -> float | None:
        """Fastest repeat's ns/element."""
        return self._best.get((contender, op, n))

    def fastest_peer(self, op: str, n: int, peers: list[str]) -> tuple[str, float] | None:
        found = [(self.get(p, op, n), p) for p in peers if self.get(p, op, n) is not None]
        return (min(found)[1], min(found)[0]) if found else None


def _fmt(ns: float | None) -> str:
    return "—" if ns is None else f"{ns:.3g} ns"


def batched_targets(rows: list[dict], gb_per_s: float, peers: list[str],
                    traffic: dict | None = None) -> list[Target]:
    """Bandwidth ratios at N = 1e7 and from_rpy's speed-up over plain NumPy; ``traffic``
    (``traffic.measure`` at its ``n``) adds each operation's traffic floor to its rows."""
    b = _Batched(rows)
    out, allocating = f"quatlearn[{DEFAULT_BACKEND}] out=", f"quatlearn[{DEFAULT_BACKEND}]"
    big = BIG_N if BIG_N in b.sizes else (max(b.sizes) if b.sizes else BIG_N)
    at = f"N={size_label(big)}" + ("" if big == BIG_N else " (no 1e7 in this run: indicative)")
    floors = traffic["ops"] if traffic and traffic.get("n") == big else {}
    targets = []
    for op, bounds in BANDWIDTH_GOALS.items():
        limit = limit_ns(op, gb_per_s)
        for name, bound in zip((out, allocating), bounds):
            title = f"{op} {at}, {'out=' if name == out else 'allocating'}"
            floor = floors.get(op) if name == out else None  # the floor is timed beside out=
            targets.append(_ratio_target(b, title, name, op, big, limit, bound, floor))
    limit = limit_ns("from_rpy", gb_per_s)
    targets.append(_ratio_target(b, f"from_rpy {at}, allocating", allocating, "from_rpy", big, limit,
                                 RPY_RATIO))
    numpy_ns, ns = b.get("numpy", "from_rpy", big), b.get(allocating, "from_rpy", big)
    goal = f"≥ {RPY_SPEEDUP:g}× faster than plain NumPy"
    if numpy_ns is None or ns is None:
        targets.append(Target(f"from_rpy {at}, vs NumPy", goal, "not measured", "n/a"))
    else:
        speedup = numpy_ns / ns
        targets.append(Target(f"from_rpy {at}, vs NumPy", goal,
                              f"{speedup:.2f}× ({_fmt(ns)} vs NumPy {_fmt(numpy_ns)})",
                              _status(speedup >= RPY_SPEEDUP)))
    return targets


def _ratio_target(b: _Batched, title: str, name: str, op: str, n: int, limit: float,
                  bound: float, floor: dict | None = None) -> Target:
    goal = f"≤ {bound}× bandwidth limit"
    ns = b.get(name, op, n)
    if ns is None:
        return Target(title, goal, "not measured", "n/a")
    best = b.best(name, op, n) or ns
    measured = f"{ns / limit:.2f}× ({_fmt(ns)}; fastest repeat {best / limit:.2f}×; limit {limit:.3g} ns"
    if floor:  # the same loads and stores without arithmetic, timed alternately with out=
        measured += (f"; traffic floor {_fmt(floor['ns_per_element'])}, out= timed beside it "
                     f"{_fmt(floor['ours_ns_per_element'])}: "
                     f"{floor['ours_ns_per_element'] / floor['ns_per_element']:.2f}× the floor")
    return Target(title, goal, measured + ")", _status(ns / limit <= bound))


def small_batch_targets(rows: list[dict], peers: list[str], ops: list[str]) -> list[Target]:
    """At N = 1e3 no slower per call than the fastest peer; one quaternion ≤ 1 µs a call."""
    b = _Batched(rows)
    allocating, out = f"quatlearn[{DEFAULT_BACKEND}]", f"quatlearn[{DEFAULT_BACKEND}] out="
    found = []
    for op in ops:
        title, goal = f"{op} N=1e3 vs the fastest peer, allocating", "≤ its time per call"
        ours, peer = b.get(allocating, op, SMALL_N), b.fastest_peer(op, SMALL_N, peers)
        if ours is None or peer is None:
            found.append(Target(title, goal, "not measured", "n/a"))
            continue
        with_out = b.get(out, op, SMALL_N)
        measured = (f"{ours * SMALL_N / 1e3:.3g} µs vs {peer[0]} {peer[1] * SMALL_N / 1e3:.3g} µs"
                    + (f" (out= {with_out * SMALL_N / 1e3:.3g} µs)" if with_out else ""))
        found.append(Target(title, goal, measured, _status(ours <= peer[1])))
    single = {op: b.get(allocating, op, 1) for op in ops}
    goal = f"≤ {ONE_QUATERNION_NS:g} ns per batched call, every operation"
    if not single or any(ns is None for ns in single.values()):
        found.append(Target("one quaternion (N=1), allocating", goal, "not measured", "n/a"))
    else:
        measured = ", ".join(f"{op} {ns:.0f} ns" for op, ns in single.items())
        found.append(Target("one quaternion (N=1), allocating", goal, measured,
                            _status(max(single.values()) <= ONE_QUATERNION_NS)))
    return found


def scalar_targets(rows: list[dict]) -> list[Target]:
    """quatlearn.scalar product, rotate, from_rpy: under 1 µs and faster than the peers."""
    ns = {(r["library"], r["op"]): r["ns_per_call"] for r in rows if r["status"] == "ok"}
    targets = []
    for op in ("product", "rotate", "from_rpy"):
        goal = f"< {SCALAR_NS:g} ns and faster than {', '.join(SCALAR_PEERS)}"
        ours = ns.get(("quatlearn.scalar", op))
        peers = {p: ns.get((p, op)) for p in SCALAR_PEERS}
        if ours is None:
            targets.append(Target(f"scalar {op}", goal, "not measured", "n/a"))
            continue
        measured = f"{ours:.0f} ns; " + ", ".join(
            f"{p} {'—' if t is None else f'{t:.0f}'}" for p, t in peers.items()
        )
        ok = ours < SCALAR_NS and all(t is None or ours < t for t in peers.values())
        targets.append(Target(f"scalar {op}", goal, measured, _status(ok)))
    return targets


def startup_targets(imports: dict, first_call: dict) -> list[Target]:
    """import quatlearn over import numpy, what it imports, and the first batched call."""
    targets = []
    goal = f"≤ {IMPORT_MS:g} ms on top of import numpy"
    if "error" in imports:
        targets.append(Target("import quatlearn", goal, imports["error"], "n/a"))
        targets.append(
            Target(
                "import quatlearn loads neither sympy nor numba", "neither", imports["error"], "n/a"
            )
        )
    else:
        extra = imports["quatlearn_extra_ms"]
        targets.append(
            Target(
                "import quatlearn",
                goal,
                f"{extra:.1f} ms (numpy itself {imports['numpy_ms']:.1f} ms)",
                _status(extra <= IMPORT_MS),
            )
        )
        loaded = [m for m in ("sympy", "numba") if imports[f"loads_{m}"]]
        targets.append(
            Target(
                "import quatlearn loads neither sympy nor numba",
                "neither",
                ", ".join(loaded) or "neither",
                _status(not loaded),
            )
        )
    goal = f"< {FIRST_CALL_S:g} s, warm numba cache"
    if "error" in first_call:
        targets.append(Target("first batched call", goal, first_call["error"], "n/a"))
    else:
        seconds = first_call["seconds"]["first multiply N=1e3"]
        backend = first_call["backend"]
        status = _status(seconds < FIRST_CALL_S) if backend == DEFAULT_BACKEND else "n/a"
        targets.append(
            Target(f"first batched call ({backend} backend)", goal, f"{seconds:.3f} s", status)
        )
    return targets
