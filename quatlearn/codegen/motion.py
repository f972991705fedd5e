"""The function table of "orientation over time": exp/log maps, kinematics steps, rates.

Every expression is a result of ``quatlearn.derive`` (``exp-map``, ``log-map``,
``kinematics``, ``integration``, ``angular-velocity``, ``euler-rates``), bound to the
arguments' symbols, or a composition of such results with the derivations' own helpers
(the Hamilton product, the conjugate); nothing is typed in by hand. ``quatlearn.motion``
and ``quatlearn._motion_scalar`` call the generated package ``quatlearn/_generated/motion/``.

    python -m quatlearn.codegen.motion          # regenerate quatlearn/_generated/motion/

The package's ``motion_record.json`` holds a fingerprint of the generator's inputs and the
SHA-256 of every file it wrote: while the inputs are unchanged, the tests check the files
against it instead of regenerating them (minutes of sympy).

Kernels take a quaternion as (w, v) with ``w`` a Scalar and ``v`` a Vector where the
singular factor lives in ``v`` (``sin‖v‖/‖v‖``, ``atan2(s, w)/s``): the codegen then
derives the Taylor branch at ``v = 0`` instead of a precondition. The log and rotation
vector kernels are tested (and valid) for ``w`` in [1/2, 1], which is where the callers
put the quaternion first: the canonical sign and an exact power-of-two scale (both leave
the rotation vector unchanged, as ``log-map`` shows), so that ``s`` below the threshold
means ``s/w`` small.

Reference: J. Solà, "Quaternion kinematics for the error-state Kalman filter" (2017),
§1.3.5 (exp and log maps), §4.6 (integration of rotation rates).
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from pathlib import Path

import sympy as sp

from ..derive import get
from ..derive.exp_map import exponential_of_pure
from ..derive.exp_map import rotation_vector as _rotation_vector_symbols
from ..derive.kinematics import angular_rate
from ..derive.quaternion import conjugate, hamilton
from ..derive.symbols import quaternion_symbols, quaternion_vector, rpy_symbols
from .api import Function, Quaternion, Scalar, Vector

__all__ = ["MODULE", "OUT", "SCAN", "RECORD", "INPUTS", "functions", "scan_source", "fingerprint", "record", "write"]

#: the generated package's module name and folder
MODULE = "motion"
OUT = Path(__file__).resolve().parent.parent / "_generated" / "motion"


def _result(derivation: str, key: str) -> sp.Expr:
    return get(derivation).results[key]


def _source(derivation: str, key: str, how: str = "") -> str:
    return f"derivation {derivation!r} result {key!r}" + (f", {how}" if how else "")


def _split(q_symbols):
    """A quaternion's symbols as the arguments ``w`` (Scalar) and ``v`` (Vector)."""
    w, x, y, z = q_symbols
    return w, (x, y, z)


@lru_cache(maxsize=1)
def functions() -> tuple[Function, ...]:
    """The table, built from the derivations (built once per process: minutes of sympy on a
    loaded machine, most of it checking the functions)."""
    table = []
    q_syms = quaternion_symbols()
    w_sym, v_syms = _split(q_syms)
    r = _rotation_vector_symbols()

    # -- exp and log maps (Solà §1.3.5) -----------------------------------------------------------
    exp_half = _result("exp-map", "quaternion")  # exp(r/2) = (cos θ/2, sin(θ/2)/θ r), θ = ‖r‖
    table.append(Function(
        "exp_map", (Vector("r", symbols=tuple(r)),), exp_half,
        "The unit quaternion exp(r/2) of the rotation vector r (angle ‖r‖ about r/‖r‖); w ≥ 0 for ‖r‖ ≤ π.",
        derivation=_source("exp-map", "quaternion")))
    w = Scalar("w", symbol=w_sym)
    v = Vector("v", symbols=v_syms)
    # exp(w + v) = e^w exp(v) (log-map's claim); exp(v) = (cos‖v‖, sin‖v‖ v/‖v‖) is exp-map's
    # exponential of a pure quaternion (exp_map above is it at v = r/2)
    general = sp.exp(w_sym) * exponential_of_pure(sp.Matrix(v_syms))
    table.append(Function(
        "quaternion_exp", (w, v), general,
        "exp(q) of any quaternion q = (w, v): e^w (cos‖v‖, sin‖v‖ v/‖v‖).",
        derivation=_source("exp-map", "pure_exponential", "exp((0, v)) times e^w (log-map: exp(a + u) = e^a exp(u))")))
    # Two kernels each for the log, the rotation vector and the rate: for w > 0 the symbol w is
    # positive, so that sympy writes atan2(s, w) as atan(s/w) and the codegen derives its Taylor
    # branch at v = 0 (the callers scale q to w ∈ [1/2, 1) there); the "_wide" kernels keep
    # atan2(s, w) for any w, with v ≠ 0 (the callers send them the rows with w ≤ 0, scaled to
    # max |v| ∈ [1/2, 1), where no branch is needed).
    w_positive = sp.Symbol(w_sym.name, positive=True)
    w_half = Scalar("w", symbol=w_positive, interval=(0.5, 1.0))
    v_wide = Vector("v", symbols=v_syms, nonzero=True)
    log = _result("log-map", "log")  # (ln‖q‖, atan2(s, w)/s · v)
    rotation_vector = _result("log-map", "rotation_vector")
    positive = {w_sym: w_positive}
    positive_rate = Scalar("Delta_t", symbol=sp.Symbol("Delta_t", positive=True), positive=True)
    for name, expression, doc, how in (
            ("log_vector", sp.Matrix(log[1:]), "Vector part atan2(s, w)/s · v of log q, s = ‖v‖ (unchanged "
             "by a positive scale of q)", "its vector part"),
            ("rotation_vector", rotation_vector, "Rotation vector 2 atan2(s, w)/s · v of q = (w, v), "
             "s = ‖v‖: angle 2 atan2(s, w), in [0, π] for w ≥ 0", ""),
            ("rate_from_increment", rotation_vector / positive_rate.symbols[0], "r(q)/Δt: the angular "
             "velocity that turns by the increment q = (w, v) in Δt", "over Δt ('angular-velocity': "
             "ω = r(q₁* q₂)/Δt)")):
        key = "log" if name == "log_vector" else "rotation_vector"
        rate = (positive_rate,) if name == "rate_from_increment" else ()
        table.append(Function(name, (w_half, v, *rate), expression.xreplace(positive), doc + "; for w > 0.",
                              derivation=_source("log-map", key, how)))
        table.append(Function(f"{name}_wide", (w, v_wide, *rate), expression, doc + "; any w, v ≠ 0.",
                              derivation=_source("log-map", key, how)))
    table.append(Function(
        "log_norm", (Quaternion("q", symbols=q_syms, unit=False),), log[0],
        "Real part ln‖q‖ of log q.",
        derivation=_source("log-map", "log", "its real part")))

    # -- steps of q̇ = ½ q ω (body) and ½ ω q (world) ----------------------------------------------
    q = Quaternion("q", symbols=q_syms, unit=False)
    omega_syms = tuple(angular_rate())
    omega = Vector("omega", symbols=omega_syms)
    h = sp.Symbol("Delta_t", positive=True)
    dt = Scalar("Delta_t", symbol=h, interval=(0.0, 1.0))
    world = tuple(angular_rate("_world"))
    to_world = dict(zip(world, omega_syms))
    rate_body = _result("kinematics", "rate_body")
    rate_world = _result("kinematics", "rate_world").xreplace(to_world)
    increment = _result("kinematics", "increment").xreplace({sp.Symbol("delta_t", nonnegative=True): h})
    q_col = quaternion_vector()
    table.append(Function(
        "exact_step", (q, omega, dt), _result("integration", "exact_step"),
        "q exp(ω Δt/2): one exact step for a body rate ω constant over Δt.",
        derivation=_source("integration", "exact_step")))
    table.append(Function(
        "exact_step_world", (q, omega, dt), hamilton(increment, q_col),
        "exp(ω Δt/2) q: one exact step for a world rate ω constant over Δt.",
        derivation=_source("kinematics", "increment", "on the left of q (rate_world's increment)")))
    table.append(Function(
        "euler_step", (q, omega, dt), _result("integration", "euler_step"),
        "q + Δt · ½ q (0, ω): one Euler step, body rate (the norm grows by √(1 + (‖ω‖Δt/2)²)).",
        derivation=_source("integration", "euler_step")))
    table.append(Function(
        "euler_step_world", (q, omega, dt), q_col + h * rate_world,
        "q + Δt · ½ (0, ω) q: one Euler step, world rate.",
        derivation=_source("kinematics", "rate_world", "q + Δt rate_world")))
    for name, rate, frame in (("rk4_step", rate_body, "body"), ("rk4_step_world", rate_world, "world")):
        table.append(_rk4(name, rate, frame, q, q_col, omega_syms, h, dt))
    table.append(Function(
        "normalized", (q,), _result("normalize", "normalized"),
        "q/‖q‖ (renormalising an Euler step).", derivation=_source("normalize", "normalized")))
    table.append(Function(
        "euler_norm_growth", (omega, dt), _result("integration", "euler_norm_growth"),
        "‖q_{k+1}‖²/‖q_k‖² = 1 + (‖ω‖Δt/2)² of one Euler step.",
        derivation=_source("integration", "euler_norm_growth")))

    # -- angular velocity from two attitudes ----------------------------------------------------------
    q1 = Quaternion("q1", symbols=quaternion_symbols("1"), unit=False)
    q2 = Quaternion("q2", symbols=quaternion_symbols("2"), unit=False)
    p1, p2 = quaternion_vector("1"), quaternion_vector("2")
    table.append(Function(
        "relative_body", (q1, q2), hamilton(conjugate(p1), p2),
        "q1* q2: the increment from q1 to q2 in the body axes.",
        derivation="derivation 'angular-velocity' (its q₁* q₂)"))
    table.append(Function(
        "relative_world", (q1, q2), hamilton(p2, conjugate(p1)),
        "q2 q1*: the increment from q1 to q2 in the world axes.",
        derivation="derivation 'angular-velocity' (its q₂ q₁*)"))

    # -- roll, pitch, yaw rates -----------------------------------------------------------------------
    rpy = Vector("rpy", symbols=rpy_symbols())
    rates = Vector("rates", symbols=sp.symbols("phidot thetadot psidot", real=True))
    rates_col = sp.Matrix(rates.symbols)
    e_world = _result("euler-rates", "rates_to_world")
    table.append(Function(
        "rpy_rates_to_body", (rpy, rates), _result("euler-rates", "rates_to_body") * rates_col,
        "ω_body = E(φ, θ) (φ̇, θ̇, ψ̇).", derivation=_source("euler-rates", "rates_to_body", "times the rates")))
    table.append(Function(
        "rpy_rates_to_world", (rpy, rates), e_world * rates_col,
        "ω_world = E_world(θ, ψ) (φ̇, θ̇, ψ̇).", derivation=_source("euler-rates", "rates_to_world", "times the rates")))
    omega_in = Vector("omega", symbols=omega_syms)
    omega_col = sp.Matrix(omega_syms)
    table.append(Function(
        "body_to_rpy_rates", (rpy, omega_in), _result("euler-rates", "body_to_rates") * omega_col,
        "(φ̇, θ̇, ψ̇) = E⁻¹(φ, θ) ω_body; singular where cos θ = 0 (gimbal lock).",
        derivation=_source("euler-rates", "body_to_rates", "times ω")))
    inverse_world = e_world.inv().applyfunc(sp.simplify)  # sympy's inverse of the derived E_world
    table.append(Function(
        "world_to_rpy_rates", (rpy, omega_in), inverse_world * omega_col,
        "(φ̇, θ̇, ψ̇) = E_world⁻¹(θ, ψ) ω_world; singular where cos θ = 0 (gimbal lock).",
        derivation=_source("euler-rates", "rates_to_world", "inverted by sympy, times ω")))
    table.append(Function(
        "rpy_rates_determinant", (rpy,), _result("euler-rates", "determinant"),
        "det E = det E_world = cos θ: zero at gimbal lock.",
        derivation=_source("euler-rates", "determinant")))
    return tuple(table)


def _rk4(name, rate, frame, q, q_col, omega_syms, h, dt) -> Function:
    """One RK4 step of q̇ = rate(q, ω) with ω given at the start, the middle and the end."""
    starts = [Vector(f"omega{k}") for k in (0, 1, 2)]

    def f(y, at):
        return rate.xreplace({**dict(zip(omega_syms, at.symbols)), **dict(zip(q_col, y))})

    k1 = f(q_col, starts[0])
    k2 = f(q_col + h / 2 * k1, starts[1])
    k3 = f(q_col + h / 2 * k2, starts[1])
    k4 = f(q_col + h * k3, starts[2])
    step = q_col + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return Function(
        name, (q, *starts, dt), step,
        f"One RK4 step of q̇ = rate_{frame}(q, ω) with ω0 at t, omega1 at t + Δt/2, omega2 at t + Δt; "
        "with ω0 = omega1 = omega2 it is the derived constant-rate RK4 step.",
        derivation=_source("kinematics", f"rate_{frame}", "in the classical RK4 stages"))


#: the generated module of sequential scans over the step kernels (see :func:`scan_source`)
SCAN = f"{MODULE}_scan.py"


def scan_source(table) -> str:
    """The text of ``motion_scan.py``: for each step kernel ``<step>`` of ``table`` a compiled
    ``<step>_scan(q, w0, w1, w2, h, renormalize, out)`` looping over rows and steps.

    A real module, so that Numba caches the scans on disk (``cache=True``): a second process
    loads them instead of compiling them for about ten seconds. The scans call the generated
    step kernels' own Python source inlined (``inline="always"``, unchanged), which costs a step
    about half of a call to the compiled kernel."""
    steps = [f for f in table if f.name.endswith(("_step", "_step_world"))]
    lines = [
        f"# Generated by quatlearn.codegen.motion (numba target): scans over {MODULE}_numba's step kernels",
        *(f"#   {f.name}_scan: {f.name} once per step" for f in steps),
        "# Generated - do not edit; regenerate with `python -m quatlearn.codegen.motion`.",
        '"""Sequential scans of the step kernels, compiled once and cached on disk.',
        "",
        "``<step>_scan(q, w0, w1, w2, h, renormalize, out)``: rows q (N, 4); rates w0, w1, w2",
        "(N, T, 3) at each step's start, middle and end (only RK4 reads w1 and w2); steps h (N, T);",
        "``renormalize``: divide every step's result by its norm; out (N, T + 1, 4) gets q and the",
        'T steps. The step kernels are inlined (their Python source, compiled again here)."""',
        "",
        "from numba import njit",
        "",
        f"from . import {MODULE}_numba as _kernels",
        "",
        "",
        "def _inlined(kernel):",
        '    return njit(inline="always", error_model="numpy")(kernel.py_func)',
        "",
        "",
        "_normalized = _inlined(_kernels.normalized_serial)",
        *(f"_{f.name} = _inlined(_kernels.{f.name}_serial)" for f in steps),
    ]
    for f in steps:
        rates = sum(1 for a in f.arguments if a.name.startswith("omega"))
        given = ", ".join(f"w{k}[n, k]" for k in range(rates))
        lines += [
            "", "", "@njit(cache=True)",
            f"def {f.name}_scan(q, w0, w1, w2, h, renormalize, out):",
            f'    """{f.name} over the T steps of each of the N rows."""',
            "    for n in range(q.shape[0]):",
            "        out[n, 0, :] = q[n]",
            "        for k in range(w0.shape[1]):",
            f"            _{f.name}(out[n, k], {given}, h[n, k:k + 1], out[n, k + 1])",
            "            if renormalize:",
            "                _normalized(out[n, k + 1], out[n, k + 1])  # reads the row before writing it",
            "    return 0",
        ]
    return "\n".join(lines) + "\n"


#: the generated package's record of its inputs and files (see :func:`record`)
RECORD = f"{MODULE}_record.json"
#: what the generated files are a function of, below quatlearn/: the derivations, the code
#: generator (this table included) and the modules they import from quatlearn
INPUTS = ("derive", "codegen", "tolerances.py", "errors.py", "domains.py", "_axes.py")
#: the kinds of file read there (source and templates; not caches or editors' backups)
_SOURCES = (".py", ".h", ".c", ".json", ".txt")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def fingerprint(root: Path | None = None) -> str:
    """SHA-256 of every input of the generated package: the source files of :data:`INPUTS`
    below ``root`` (default: the quatlearn package), quatlearn's version (in the headers) and
    sympy's (its printing shapes the code). Cheap: it reads files, it runs no sympy."""
    import sympy

    from .. import __version__

    root = Path(root) if root else Path(__file__).resolve().parent.parent
    digest = hashlib.sha256(f"quatlearn {__version__}; sympy {sympy.__version__}\n".encode())
    for name in INPUTS:
        paths = sorted(root.joinpath(name).rglob("*")) if root.joinpath(name).is_dir() else [root / name]
        for path in paths:
            if path.is_file() and path.suffix in _SOURCES and "__pycache__" not in path.parts:
                digest.update(path.relative_to(root).as_posix().encode() + b"\0")
                digest.update(_sha256(path.read_bytes()).encode() + b"\n")
    return digest.hexdigest()


def record(directory) -> dict:
    """What the package in ``directory`` was made from and of: ``{"inputs": fingerprint(),
    "files": {name: SHA-256}}`` over the generated files (not ``__init__.py``, not the record)."""
    directory = Path(directory)
    files = {p.name: _sha256(p.read_bytes()) for p in sorted(directory.iterdir())
             if p.is_file() and p.name not in ("__init__.py", RECORD)}
    return {"inputs": fingerprint(), "files": files}


def write(directory=None) -> list:
    """Regenerate the package into ``directory`` (default: ``quatlearn/_generated/motion``),
    its record last."""
    from .api import write_package

    table = functions()
    directory = Path(directory or OUT)
    written = write_package(table, directory, module=MODULE, jacobians=False, source="quatlearn.codegen.motion")
    scan = directory / SCAN
    scan.write_text(scan_source(table), encoding="utf-8")
    recorded = directory / RECORD
    recorded.write_text(json.dumps(record(directory), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return [*written, scan, recorded]


if __name__ == "__main__":
    for path in write():
        print(path)
