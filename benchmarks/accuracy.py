"""Accuracy of every public quatlearn function, in ulps, against 50-digit mpmath.

    python benchmarks/accuracy.py                  # full sample; writes RESULTS.md's Accuracy section
    python benchmarks/accuracy.py --quick          # smaller sample, same seeds (a prefix of the full one)
    python benchmarks/accuracy.py --record-bounds  # also rewrite benchmarks/accuracy_bounds.json

**The exact answer.** Each function's reference is the sympy expression quatlearn's generated
code comes from (``quatlearn.codegen.specs.specs()`` names, for each generated function, its
derivation and result key; ``derive.get(name).results[key]`` is the expression), lambdified
with ``modules="mpmath"`` and evaluated at ``mp.dps = 50`` on the very float64 inputs the
contenders get. Where quatlearn adds control flow, the reference follows the definition stated
in its code, in mpmath: ``from_matrix`` takes Shepperd's branch with the largest exact
``four_squares`` entry; ``to_rpy`` uses the gimbal formulas where an exact lock term is below
``tolerances.GIMBAL_TOLERANCE`` and the half-angle formulas elsewhere, roll and yaw wrapped to
(−π, π]; ``slerp`` normalises, flips ``q1`` where the exact dot product is negative and
evaluates the slerp formula (its small-angle limit ``q0`` where Ω = 0) — never quatlearn's
linear approximation below ``SLERP_LINEAR_BELOW``; ``to_axis_angle`` and ``canonical`` take
the sign with the first non-zero component positive. Orientation over time (``quatlearn.motion``)
is held to its derivation results the same way (``exp-map``, ``log-map``, ``integration``,
``euler-rates``; ``angular_velocity`` as ``angular-velocity`` states it, r(q₁* q₂)/Δt of the
exact product): ``to_rotvec`` and ``angular_velocity`` take the sign with w ≥ 0 of the exact
quaternion, a real q's logarithm has the vector part 0 (w > 0) or π about x (w < 0), ``exp``
of a real q is e^w, and ``integrate`` is measured on one exact step (a path of T steps only
repeats it; its error is that of the step kernel, q exp(ω Δt/2)).

**The error of one result**, in ulps, for a result with components ``g_i`` and exact values
``e_i`` (the whole output: 4 components of a quaternion, 9 of a matrix, 3 angles):

    err = max_i |g_i − e_i| / ulp(max(max_i |e_i|, 2.2e-308))

``ulp(x)`` is the spacing of float64 at ``x`` (``np.spacing``), so one ulp is the rounding step
of the result's largest component and 0.5 is correct rounding of that component. The error is
normwise: a component far smaller than the largest one is held to the largest one's ulp (where
no float64 rule could do better for every component). The floor is the smallest normal
float64, so an exact zero result is held to 5e-324. Rotation quaternions (``from_axis_angle``,
``from_rpy``, ``from_matrix``, ``slerp``, and a peer's composition) are compared up to sign;
roll and yaw modulo 2π; ``to_axis_angle`` as the larger error of the axis and of the angle (each
normwise on its own); a peer's rotation vector against the exact ``angle · axis`` modulo the
2π turn. The exact value is held as a double-double ``hi + lo``, so the difference is exact to
far below 0.01 ulp. A call that raises counts as ``error``, a non-finite component as ``nan``;
both are counted in the table's notes, never dropped.

Inputs are seeded per class (``CLASSES``): the quick and the test samples are prefixes of the
full one, so their maxima never exceed the full run's. Peers get the same float64 inputs; which
of their functions stands for which quatlearn function is each ``Call``'s ``mapping`` (the
``_scipy_calls``, ``_numpy_quaternion_calls`` and ``_transforms3d_calls`` tables), printed in the
report.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import lru_cache, wraps
from pathlib import Path

import mpmath
import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from sections import Section  # noqa: E402

RESULTS = HERE / "RESULTS.md"
BOUNDS = HERE / "accuracy_bounds.json"
BEGIN, END = "<!-- accuracy:begin -->", "<!-- accuracy:end -->"
SECTION = Section(BEGIN, END)

DIGITS = 50
FULL_N, QUICK_N, TEST_N = 1000, 150, 100
MAX_N = 4096  # every class draws this many rows of parameters, then keeps a prefix
SEED = 20261217
TINY = float(np.finfo(np.float64).tiny)
#: bounds = FACTOR × measured maximum + PLUS ulps
FACTOR, PLUS = 4.0, 4.0
#: classes left out of the bounds file (with the reason, in its "excluded_classes")
UNBOUNDED_CLASSES: dict[str, str] = {}
#: a recorded maximum above this many ulps is listed as "loose" in the bounds file
LOOSE = 1e3

MPF = mpmath.mpf


def exactly(function):
    """Run ``function`` at ``DIGITS`` decimal digits (mpmath's global precision is left alone)."""

    @wraps(function)
    def at_full_precision(*arguments, **options):
        with mpmath.workdps(DIGITS):
            return function(*arguments, **options)

    return at_full_precision


# --- the exact answers ------------------------------------------------------------------


@lru_cache(maxsize=None)
def _formula(name: str) -> Callable[..., list]:
    """The generated function ``name``'s derivation result, lambdified for mpmath."""
    import sympy as sp

    from quatlearn import derive
    from quatlearn.codegen.specs import specs

    found = {s.name: s for s in specs()}
    if name not in found:
        raise KeyError(f"no generated function {name!r} in quatlearn.codegen.specs.specs()")
    spec = found[name]
    value = derive.get(spec.derivation).results[spec.result]
    expressions = list(value) if isinstance(value, sp.MatrixBase) else [sp.sympify(value)]
    symbols = [symbol for argument in spec.arguments for symbol in argument.symbols]
    return sp.lambdify(symbols, expressions, modules="mpmath")


def _mp(values) -> list:
    return [MPF(float(v)) for v in np.ravel(values)]


def _exact(name: str, *arguments) -> list:
    """``name``'s formula at float64 arguments (arrays are flattened), exactly."""
    return _formula(name)(*(a for argument in arguments for a in _mp(argument)))


def _canonical_mp(q: list) -> list:
    first = next((c for c in q if c != 0), MPF(0))
    return [-c for c in q] if first < 0 else list(q)


def _wrap_mp(angle):
    """The same turn in (−π, π]."""
    turn = 2 * mpmath.pi
    if angle > mpmath.pi:
        return angle - turn
    if angle <= -mpmath.pi:
        return angle + turn
    return angle


def exact_to_axis_angle(q) -> list[list]:
    q = _canonical_mp(_mp(q))
    floats = [float(c) for c in q]
    angle = _exact("rotation_angle", floats)[0]
    if not any(q[1:]):
        return [[MPF(1), MPF(0), MPF(0)], [angle]]
    return [_exact("rotation_axis", floats), [angle]]


def exact_from_matrix(m) -> list[list]:
    squares = _exact("four_squares", m)
    largest = max(range(4), key=squares.__getitem__)
    return [_exact(f"from_matrix_{'wxyz'[largest]}", m)]


def exact_to_rpy(q) -> list[list]:
    from quatlearn import tolerances

    # −q is the same rotation: with w ≥ 0 the angles need no wrapping by 2π, which at 50
    # digits would lose a roll of 1e-116 next to 2π
    q = [-c for c in q] if q[0] < 0 else q
    north, south = _exact("lock_terms", q)
    if north < tolerances.GIMBAL_TOLERANCE:
        roll, pitch, yaw = _exact("gimbal_north", q)
    elif south < tolerances.GIMBAL_TOLERANCE:
        roll, pitch, yaw = _exact("gimbal_south", q)
    else:
        roll, pitch, yaw = _exact("to_rpy_regular", q)
    return [[_wrap_mp(roll), pitch, _wrap_mp(yaw)]]


def exact_slerp(q0, q1, t) -> list[list]:
    n0, n1 = _exact("normalize", q0), _exact("normalize", q1)
    arguments = [*n0, *n1]
    if _formula("dot")(*arguments)[0] < 0:
        n1 = [-c for c in n1]
        arguments = [*n0, *n1]
    omega = _formula("slerp_angle")(*arguments)[0]
    if omega == 0:
        return [n0]
    return [_formula("slerp_formula")(*arguments, MPF(float(t)), omega)]


def _one(name: str) -> Callable[..., list[list]]:
    return lambda *arguments: [_exact(name, *arguments)]


def exact_canonical(q) -> list[list]:
    return [_canonical_mp(_mp(q))]


@lru_cache(maxsize=None)
def _derived(derivation: str, key: str, names: tuple[str, ...]) -> Callable[..., list]:
    """Derivation result ``key`` of ``derivation`` lambdified for mpmath, its symbols in the
    order of ``names`` (for the motion functions, which the codegen specs do not list)."""
    import sympy as sp

    from quatlearn import derive

    value = derive.get(derivation).results[key]
    found = {s.name: s for s in value.free_symbols}
    if set(found) - set(names):
        raise KeyError(f"{derivation} {key} has symbols {sorted(set(found) - set(names))} beyond {names}")
    expressions = list(value) if isinstance(value, sp.MatrixBase) else [value]
    return sp.lambdify([found.get(n, sp.Symbol(n)) for n in names], expressions, modules="mpmath")


_Q = ("w", "x", "y", "z")


@lru_cache(maxsize=None)
def _quaternion_exp() -> Callable[..., list]:
    """exp(q) = e^w exp((0, v)): exp-map's exponential of a pure quaternion times e^w (the
    composition quatlearn's table generates its ``quaternion_exp`` from)."""
    import sympy as sp

    from quatlearn.derive.exp_map import exponential_of_pure

    w, *v = sp.symbols("w x y z", real=True)
    return sp.lambdify([w, *v], list(sp.exp(w) * exponential_of_pure(sp.Matrix(v))), modules="mpmath")


def exact_exp(q) -> list[list]:
    w, *v = _mp(q)
    if not any(v):
        return [[mpmath.exp(w), MPF(0), MPF(0), MPF(0)]]
    return [_quaternion_exp()(w, *v)]


def exact_log(q) -> list[list]:
    """log q; a real q has the vector part 0 (w > 0) or π about x (w < 0), as quatlearn defines."""
    w, *v = _mp(q)
    if not any(v):
        return [[mpmath.log(abs(w)), mpmath.pi if w < 0 else MPF(0), MPF(0), MPF(0)]]
    return [_derived("log-map", "log", _Q)(w, *v)]


def _rotation_vector_mp(q: list) -> list:
    """r(q) of the sign with w ≥ 0 (``to_rotvec``'s canonical sign; w = 0: as it is)."""
    q = [-c for c in q] if q[0] < 0 else q
    if not any(q[1:]):
        return [MPF(0)] * 3
    return _derived("log-map", "rotation_vector", _Q)(*q)


def exact_from_rotvec(r) -> list[list]:
    r = _mp(r)
    if not any(r):
        return [[MPF(1), MPF(0), MPF(0), MPF(0)]]
    return [_derived("exp-map", "quaternion", ("r_x", "r_y", "r_z"))(*r)]


def exact_angular_velocity(q1, q2, dt) -> list[list]:
    """'angular-velocity''s r(q1* q2)/Δt, of the sign of q1* q2 with w ≥ 0 (exact product)."""
    conjugate = np.asarray(q1, dtype=np.float64) * [1.0, -1.0, -1.0, -1.0]  # exact
    relative = _exact("multiply", conjugate, q2)
    return [[c / MPF(float(dt)) for c in _rotation_vector_mp(relative)]]


def _times(matrix: list, vector: list) -> list:
    return [sum(matrix[3 * i + j] * vector[j] for j in range(3)) for i in range(3)]


def exact_rpy_rates_to_omega(rpy, rates) -> list[list]:
    matrix = _derived("euler-rates", "rates_to_body", ("phi", "theta", "psi"))(*_mp(rpy))
    return [_times(matrix, _mp(rates))]


def exact_omega_to_rpy_rates(rpy, omega) -> list[list]:
    matrix = _derived("euler-rates", "body_to_rates", ("phi", "theta", "psi"))(*_mp(rpy))
    return [_times(matrix, _mp(omega))]


def exact_integrate_step(q, omega, dt) -> list[list]:
    """One exact step q exp(ω Δt/2) ('integration''s exact_step; ω = 0 leaves q)."""
    if not any(_mp(omega)):
        return [_mp(q)]
    names = (*_Q, "omega_x", "omega_y", "omega_z", "Delta_t")
    return [_derived("integration", "exact_step", names)(*_mp(q), *_mp(omega), MPF(float(dt)))]


EXACT: dict[str, Callable[..., list[list]]] = {
    "multiply": _one("multiply"),
    "conjugate": _one("conjugate"),
    "norm": _one("norm"),
    "normalize": _one("normalize"),
    "inverse": _one("inverse"),
    "canonical": exact_canonical,
    "identity": lambda: [[MPF(1), MPF(0), MPF(0), MPF(0)]],
    "from_axis_angle": _one("from_axis_angle"),
    "to_axis_angle": exact_to_axis_angle,
    "rotate": _one("rotate"),
    "to_matrix": _one("to_matrix"),
    "from_matrix": exact_from_matrix,
    "from_rpy": lambda rpy: [_exact("from_rpy", rpy)],
    "to_rpy": exact_to_rpy,
    "slerp": exact_slerp,
    "to_xyzw": lambda q: [_mp(np.roll(q, -1))],
    "from_xyzw": lambda q: [_mp(np.roll(q, 1))],
    "exp": exact_exp,
    "log": exact_log,
    "from_rotvec": exact_from_rotvec,
    "to_rotvec": lambda q: [_rotation_vector_mp(_mp(q))],
    "integrate": exact_integrate_step,
    "angular_velocity": exact_angular_velocity,
    "rpy_rates_to_omega": exact_rpy_rates_to_omega,
    "omega_to_rpy_rates": exact_omega_to_rpy_rates,
}


# --- the inputs -------------------------------------------------------------------------


@dataclass(frozen=True)
class InputClass:
    key: str
    title: str
    description: str
    #: the functions measured on it (None: every public function)
    functions: tuple[str, ...] | None = None


CLASSES = {
    c.key: c
    for c in (
        InputClass(
            "random", "random",
            "unit quaternions (normalised Gaussians), Gaussian vectors and axes, angles uniform "
            "in [−π, π] (pitch in [−π/2, π/2]), t uniform in [0, 1]; matrices are the exact "
            "matrices of the quaternions, rounded",
        ),
        InputClass(
            "near-180", "near 180° turns",
            "rotations by π − δ, δ = 10^U(−16, −6) (one in ten δ = 0), about Gaussian axes, "
            "either sign; roll and yaw ±(π − δ); slerp between q0 and q0 turned by π − δ, "
            "δ = 10^U(−10, −6) (closer to 180° the shorter way is decided by rounding)",
            functions=("multiply", "conjugate", "norm", "normalize", "inverse", "canonical",
                       "from_axis_angle", "to_axis_angle", "rotate", "to_matrix",
                       "from_matrix", "from_rpy", "to_rpy", "slerp", "exp", "log", "from_rotvec",
                       "to_rotvec", "angular_velocity"),
        ),
        InputClass(
            "gimbal", "near gimbal lock",
            "pitch = ±(π/2 − δ), δ = 10^U(−16, −8) (one in ten δ = 0), roll and yaw uniform; "
            "the quaternions are the exact from_rpy of those angles, rounded",
            functions=("multiply", "normalize", "to_axis_angle", "rotate", "to_matrix",
                       "from_matrix", "from_rpy", "to_rpy", "rpy_rates_to_omega"),
        ),
        InputClass(
            "tiny-angle", "tiny angles",
            "rotations by θ = 10^U(−300, −8) about Gaussian axes; roll, pitch, yaw each "
            "±10^U(−300, −8); slerp between q0 and ±(q0 turned by θ)",
            functions=("multiply", "normalize", "canonical", "from_axis_angle",
                       "to_axis_angle", "rotate", "to_matrix", "from_matrix", "from_rpy",
                       "to_rpy", "slerp", "exp", "log", "from_rotvec", "to_rotvec",
                       "angular_velocity"),
        ),
        InputClass(
            "non-unit", "non-unit quaternions",
            "Gaussian quaternions, vectors and axes times 10^U(−6, 6) per row (rotation vectors "
            "and rates are those vectors)",
            functions=("multiply", "conjugate", "norm", "normalize", "inverse", "canonical",
                       "from_axis_angle", "to_axis_angle", "rotate", "to_matrix", "to_rpy",
                       "slerp", "to_xyzw", "from_xyzw", "log", "from_rotvec", "to_rotvec",
                       "integrate", "angular_velocity"),
        ),
        InputClass(
            "extreme-scale", "extreme scales",
            "Gaussian quaternions times 10^U(−300, 300): half the rows one scale per row, half "
            "one scale per component; axes the same; vectors one scale per row; multiply's p "
            "scaled so that p q stays below 1e301; slerp between random unit quaternions "
            "each times 10^U(−300, 300)",
            functions=("multiply", "conjugate", "norm", "normalize", "inverse", "canonical",
                       "from_axis_angle", "to_axis_angle", "rotate", "to_matrix", "to_rpy",
                       "slerp", "to_xyzw", "from_xyzw", "log", "to_rotvec"),
        ),
        InputClass(
            "rotation-vectors", "rotation vectors from 1e-300 to π",
            "rotation vectors r = θ n, θ = 10^U(−300, log₁₀ π) about Gaussian axes, one in ten "
            "θ = π exactly along ±x, ±y or ±z; the quaternions are the exact exp(r/2) rounded, "
            "either sign, the θ = π rows exactly (0, ±n); integrate takes one exact step by "
            "ω = r over Δt = 10^U(−3, 0)",
            functions=("exp", "log", "from_rotvec", "to_rotvec", "integrate"),
        ),
        InputClass(
            "rates-near-lock", "rates near gimbal lock",
            "pitch = ±(π/2 − δ), δ = 10^U(−7.8, −1) (outside |cos pitch| < GIMBAL_LOCK_COS ≈ "
            "1.5e-8, where omega_to_rpy_rates returns NaN by definition), roll and yaw uniform; "
            "Gaussian rates and angular velocities",
            functions=("rpy_rates_to_omega", "omega_to_rpy_rates"),
        ),
    )
}


@dataclass
class Sample:
    """Float64 inputs of one class, ``n`` rows; ``unit`` when its quaternions have norm 1."""

    key: str
    unit: bool
    q: np.ndarray
    p: np.ndarray
    v: np.ndarray
    axis: np.ndarray
    angle: np.ndarray
    rpy: np.ndarray
    t: np.ndarray
    q0: np.ndarray
    q1: np.ndarray
    m: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    r: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # rotation vectors
    rates: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # roll, pitch, yaw rates
    dt: np.ndarray = field(default_factory=lambda: np.zeros(0))  # time steps > 0

    @property
    def n(self) -> int:
        return len(self.q)


def _unit(rng: np.random.Generator, n: int, size: int = 4) -> np.ndarray:
    x = rng.standard_normal((n, size))
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def _turn(axes: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Rounded exact quaternions of turns by ``angles`` about ``axes`` (normalised exactly)."""
    return np.array([[float(c) for c in _exact("from_axis_angle", a, b)]
                     for a, b in zip(axes, angles)])


def _compose(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return np.array([[float(c) for c in _exact("multiply", a, b)] for a, b in zip(p, q)])


def _matrices(q: np.ndarray) -> np.ndarray:
    return np.array([[float(c) for c in _exact("to_matrix", row)] for row in q]).reshape(-1, 3, 3)


def _from_rpy(rpy: np.ndarray) -> np.ndarray:
    return np.array([[float(c) for c in _exact("from_rpy", row)] for row in rpy])


def _signs(rng, shape) -> np.ndarray:
    return rng.choice([-1.0, 1.0], shape)


@exactly
def make_sample(key: str, n: int) -> Sample:
    """The first ``n`` rows of class ``key`` (``n`` ≤ ``MAX_N``), always the same for a key."""
    if key not in CLASSES:
        raise ValueError(f"make_sample(): unknown class {key!r}; choose from {', '.join(CLASSES)}")
    if not 0 < n <= MAX_N:
        raise ValueError(f"make_sample(): n must be in 1 … {MAX_N}; got {n}")
    rng = np.random.default_rng([SEED, list(CLASSES).index(key)])
    draw = {  # every class draws all of these, so each array is the same prefix for any n
        "unit_q": _unit(rng, MAX_N), "unit_p": _unit(rng, MAX_N),
        "normal_q": rng.standard_normal((MAX_N, 4)), "normal_p": rng.standard_normal((MAX_N, 4)),
        "v": rng.standard_normal((MAX_N, 3)), "axis": rng.standard_normal((MAX_N, 3)),
        "axis2": rng.standard_normal((MAX_N, 3)), "angle": rng.uniform(-np.pi, np.pi, MAX_N),
        "rpy": np.stack([rng.uniform(-np.pi, np.pi, MAX_N),
                         rng.uniform(-np.pi / 2, np.pi / 2, MAX_N),
                         rng.uniform(-np.pi, np.pi, MAX_N)], axis=-1),
        "t": rng.uniform(0, 1, MAX_N),
        "u": rng.uniform(0, 1, (MAX_N, 8)),
        "signs": _signs(rng, (MAX_N, 4)),
        # drawn after the others, so that adding them left those unchanged
        "rates": rng.standard_normal((MAX_N, 3)), "dt": 10.0 ** rng.uniform(-3, 0, MAX_N),
        "u_motion": rng.uniform(0, 1, (MAX_N, 4)), "k_motion": rng.integers(0, 3, MAX_N),
    }
    d = {name: value[:n] for name, value in draw.items()}
    u, signs = d["u"], d["signs"]
    unit_axis = d["axis"] / np.linalg.norm(d["axis"], axis=-1, keepdims=True)
    base = dict(v=d["v"], axis=d["axis"], angle=d["angle"], rpy=d["rpy"], t=d["t"],
                r=d["angle"][:, None] * unit_axis, rates=d["rates"], dt=d["dt"])
    if key == "random":
        q, p = d["unit_q"], d["unit_p"]
        return Sample(key, True, q=q, p=p, q0=q, q1=p, m=_matrices(q), **base)
    if key == "near-180":
        delta = np.where(u[:, 0] < 0.1, 0.0, 10.0 ** (-16 + 10 * u[:, 1]))
        near = signs[:, 0] * (np.pi - delta)
        q = signs[:, 1:2] * _turn(d["axis"], near)
        delta_p = np.where(u[:, 3] < 0.1, 0.0, 10.0 ** (-16 + 10 * u[:, 4]))
        p = _turn(d["axis2"], signs[:, 2] * (np.pi - delta_p))
        gap = np.pi - 10.0 ** (-10 + 4 * u[:, 2])
        q1 = _compose(d["unit_q"], _turn(d["axis2"], gap))
        rpy = d["rpy"].copy()
        rpy[:, 0] = signs[:, 2] * (np.pi - delta)
        rpy[:, 2] = signs[:, 3] * (np.pi - delta_p)
        return Sample(key, True, q=q, p=p, q0=d["unit_q"], q1=q1, m=_matrices(q),
                      **{**base, "angle": near, "rpy": rpy, "r": near[:, None] * unit_axis})
    if key == "gimbal":
        def locked(column: int, sign_column: int) -> np.ndarray:
            delta = np.where(u[:, column] < 0.1, 0.0, 10.0 ** (-16 + 8 * u[:, column + 1]))
            rpy = d["rpy"].copy()
            rpy[:, 1] = signs[:, sign_column] * (np.pi / 2 - delta)
            return rpy

        rpy, rpy_p = locked(0, 0), locked(2, 1)
        q, p = _from_rpy(rpy), _from_rpy(rpy_p)
        return Sample(key, True, q=q, p=p, q0=q, q1=p, m=_matrices(q), **{**base, "rpy": rpy})
    if key == "tiny-angle":
        theta = 10.0 ** (-300 + 292 * u[:, 0])
        q = _turn(d["axis"], theta)
        p = _turn(d["axis2"], 10.0 ** (-300 + 292 * u[:, 1]))
        q1 = signs[:, 0:1] * _compose(d["unit_q"], p)
        rpy = signs[:, 1:4] * 10.0 ** (-300 + 292 * u[:, 2:5])
        return Sample(key, True, q=q, p=p, q0=d["unit_q"], q1=q1, m=_matrices(q),
                      **{**base, "angle": signs[:, 0] * theta, "rpy": rpy,
                         "r": (signs[:, 0] * theta)[:, None] * unit_axis})
    if key == "non-unit":
        scales = 10.0 ** (-6 + 12 * u[:, :4])
        q, p = d["normal_q"] * scales[:, :1], d["normal_p"] * scales[:, 1:2]
        v = d["v"] * scales[:, 2:3]
        return Sample(key, False, q=q, p=p, q0=q, q1=p,
                      **{**base, "v": v, "axis": d["axis"] * scales[:, 3:4], "r": v, "rates": v})
    if key == "extreme-scale":
        def mixed(values: np.ndarray, column: int) -> tuple[np.ndarray, np.ndarray]:
            """``values`` scaled, and each row's largest decimal exponent."""
            per_row = -300 + 600 * u[:, column : column + 1]
            per_component = -300 + 600 * np.random.default_rng([SEED, 100 + column]).random(
                (MAX_N, values.shape[1]))[:n]
            exponents = np.where(u[:, column + 1 : column + 2] < 0.5, per_row, per_component)
            return values * 10.0 ** exponents, exponents.max(axis=1)

        q, top = mixed(d["normal_q"], 0)
        highest = np.minimum(300, 300 - top)  # p q stays below about 1e301
        p = d["normal_p"] * 10.0 ** (-300 + (highest + 300) * u[:, 4])[:, None]
        axis, _ = mixed(d["axis"], 2)
        v = d["v"] * 10.0 ** (-300 + 600 * u[:, 5:6])
        # slerp: one scale per quaternion (scaled per component, the two would mostly be
        # 180° apart to far below float64's resolution, where the shorter way is undecidable)
        q0 = d["unit_q"] * 10.0 ** (-300 + 600 * u[:, 6:7])
        q1 = d["unit_p"] * 10.0 ** (-300 + 600 * u[:, 7:8])
        return Sample(key, False, q=q, p=p, q0=q0, q1=q1, **{**base, "v": v, "axis": axis})
    um = d["u_motion"]
    if key == "rotation-vectors":
        pi_rows = um[:, 0] < 0.1
        theta = np.where(pi_rows, np.pi, 10.0 ** (-300 + (300 + np.log10(np.pi)) * um[:, 1]))
        along = np.eye(3)[d["k_motion"]] * signs[:, :1]
        r = theta[:, None] * np.where(pi_rows[:, None], along, unit_axis)
        q = np.array([[float(c) for c in exact_from_rotvec(row)[0]] for row in r])
        q[pi_rows] = np.concatenate([np.zeros((pi_rows.sum(), 1)), along[pi_rows]], axis=1)
        q *= signs[:, 1:2]
        return Sample(key, True, q=q, p=q, q0=q, q1=q, **{**base, "v": r, "r": r})
    if key == "rates-near-lock":
        delta = 10.0 ** (-7.8 + 6.8 * um[:, 2])
        rpy = d["rpy"].copy()
        rpy[:, 1] = signs[:, 0] * (np.pi / 2 - delta)
        return Sample(key, True, q=d["unit_q"], p=d["unit_p"], q0=d["unit_q"], q1=d["unit_p"],
                      **{**base, "rpy": rpy})
    raise AssertionError(f"make_sample(): class {key!r} has no inputs")  # CLASSES and this agree


# --- comparison -------------------------------------------------------------------------

#: function -> how it is compared by default ("value" for the others; see ``_view``)
VIEWS = {
    "from_axis_angle": "rotation", "from_rpy": "rotation", "from_matrix": "rotation",
    "slerp": "rotation", "to_rpy": "rpy",
}
#: the arguments (fields of Sample) each function takes
ARGUMENTS = {
    "multiply": ("p", "q"), "conjugate": ("q",), "norm": ("q",), "normalize": ("q",),
    "inverse": ("q",), "canonical": ("q",), "identity": (), "from_axis_angle": ("axis", "angle"),
    "to_axis_angle": ("q",), "rotate": ("q", "v"), "to_matrix": ("q",), "from_matrix": ("m",),
    "from_rpy": ("rpy",), "to_rpy": ("q",), "slerp": ("q0", "q1", "t"),
    "to_xyzw": ("q",), "from_xyzw": ("q",),
    "exp": ("q",), "log": ("q",), "from_rotvec": ("r",), "to_rotvec": ("q",),
    "integrate": ("q", "v", "dt"), "angular_velocity": ("q0", "q1", "dt"),
    "rpy_rates_to_omega": ("rpy", "rates"), "omega_to_rpy_rates": ("rpy", "v"),
}


@dataclass(frozen=True)
class Group:
    """One compared output: candidates (C, S, n, k) as hi + lo, S shifts of periodic components."""

    hi: np.ndarray
    lo: np.ndarray
    scale: np.ndarray  # (n,) ulp of the largest exact component


def _view(view: str, groups: list[list]) -> list[tuple[list[list], tuple[bool, ...]]]:
    """Candidate vectors (exact values) and periodic components of each compared group."""
    if view == "value":
        return [([g], (False,) * len(g)) for g in groups]
    if view == "rotation":
        (g,) = groups
        return [([g, [-c for c in g]], (False,) * len(g))]
    if view == "rpy":
        (g,) = groups
        return [([g], (True, False, True))]
    if view == "rotvec":
        axis, (angle,) = groups
        other = angle - 2 * mpmath.pi
        return [([[a * angle for a in axis], [a * other for a in axis]], (False,) * 3)]
    raise ValueError(f"unknown view {view!r}")


def _split(x) -> tuple[float, float]:
    hi = float(x)
    return hi, float(x - hi)


@exactly
def compile_view(view: str, exact: list[list[list]]) -> list[Group]:
    """The exact rows of one (function, class), as double-double arrays for ``view``."""
    per_row = [_view(view, groups) for groups in exact]
    compiled = []
    for index, (candidates, periodic) in enumerate(per_row[0]):
        shifts = (-2 * mpmath.pi, 0, 2 * mpmath.pi) if any(periodic) else (0,)
        shape = (len(candidates), len(shifts), len(per_row), len(periodic))
        hi, lo = np.zeros(shape), np.zeros(shape)
        for row, views in enumerate(per_row):
            for c, vector in enumerate(views[index][0]):
                for s, shift in enumerate(shifts):
                    for k, value in enumerate(vector):
                        hi[c, s, row, k], lo[c, s, row, k] = _split(
                            value + shift if periodic[k] else value)
        centre = hi[0, len(shifts) // 2]
        scale = np.spacing(np.maximum(np.abs(centre).max(axis=-1), TINY))
        compiled.append(Group(hi, lo, scale))
    return compiled


def ulp_errors(got: Sequence[np.ndarray], groups: Sequence[Group]) -> tuple[np.ndarray, np.ndarray]:
    """(errors in ulps (n,), non-finite mask (n,)) of results ``got`` (one (n, k) per group)."""
    n = groups[0].hi.shape[2]
    worst, nonfinite = np.zeros(n), np.zeros(n, bool)
    with np.errstate(all="ignore"):
        for values, group in zip(got, groups):
            g = np.asarray(values, dtype=np.float64).reshape(n, -1)
            bad = ~np.isfinite(g).all(axis=-1)
            distance = np.abs((g - group.hi) - group.lo).min(axis=1).max(axis=-1).min(axis=0)
            error = np.where(bad, np.inf, distance / group.scale)
            worst, nonfinite = np.maximum(worst, error), nonfinite | bad
    return worst, nonfinite


# --- the contenders ---------------------------------------------------------------------


@dataclass
class Outcome:
    """What one contender returned for one (function, class)."""

    groups: list[np.ndarray] | None  # None when the whole call raised
    raised: np.ndarray  # (n,) bool
    message: str = ""


@dataclass(frozen=True)
class Call:
    """A contender's version of a function: ``run(sample) -> Outcome``, compared by ``view``."""

    run: Callable[[Sample], Outcome]
    view: str | None = None  # None: the function's default view
    unit_only: bool = False  # the peer normalises its input, so non-unit classes are n/a
    mapping: str = ""  # the peer's call, for the report


@contextmanager
def _quiet():
    """No warnings and no floating-point traps: overflow is measured, not reported twice."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        yield


def batched(function: Callable[[Sample], list[np.ndarray]]) -> Callable[[Sample], Outcome]:
    """A whole-batch call: an exception makes every row an error."""

    def run(sample: Sample) -> Outcome:
        try:
            with _quiet():
                groups = [np.asarray(g, dtype=np.float64) for g in function(sample)]
        except Exception as problem:  # noqa: BLE001 — an error is a measured outcome
            return Outcome(None, np.ones(sample.n, bool), f"{type(problem).__name__}: {problem}")
        return Outcome(groups, np.zeros(sample.n, bool))

    return run


def per_row(function: Callable[[Sample, int], Sequence], sizes: Sequence[int]):
    """A one-row-at-a-time call: an exception makes that row an error (nan in its place)."""

    def run(sample: Sample) -> Outcome:
        groups = [np.full((sample.n, size), np.nan) for size in sizes]
        raised, message = np.zeros(sample.n, bool), ""
        with _quiet():
            for i in range(sample.n):
                try:
                    values = function(sample, i)
                    for g, value in zip(groups, values):
                        g[i] = np.ravel(np.asarray(value, dtype=np.float64))
                except Exception as problem:  # noqa: BLE001 — an error is a measured outcome
                    raised[i] = True
                    message = message or f"{type(problem).__name__}: {problem}"
        return Outcome(groups, raised, message)

    return run


def _row(sample: Sample, name: str, i: int):
    value = getattr(sample, name)[i]
    if name == "m":
        return tuple(tuple(map(float, r)) for r in value)
    return float(value) if np.ndim(value) == 0 else tuple(map(float, value))


OUTPUT_SIZES = {
    "norm": (1,), "to_axis_angle": (3, 1), "to_matrix": (9,), "rotate": (3,), "to_rpy": (3,),
    "to_rotvec": (3,), "angular_velocity": (3,), "rpy_rates_to_omega": (3,), "omega_to_rpy_rates": (3,),
}


def _axis_angle(axis, angle) -> list[np.ndarray]:
    return [axis, np.asarray(angle)[..., None]]


def _motion_functions() -> tuple[str, ...]:
    import quatlearn.motion as qm

    return tuple(f for f in qm.__all__ if callable(getattr(qm, f)))


def _quatlearn_calls() -> dict[str, Call]:
    import quatlearn.motion as qm
    import quatlearn.numeric as qn

    def args(sample, name):
        return [getattr(sample, a) for a in ARGUMENTS[name]]

    calls = {}
    for name in (*qn.__all__, *_motion_functions()):
        function = getattr(qn, name) if name in qn.__all__ else getattr(qm, name)
        if name == "integrate":  # one exact step: the second of the T + 1 = 2 attitudes
            calls[name] = Call(batched(lambda s, f=function: [f(s.q, s.v[:, None], s.dt[:, None])[:, 1]]))
        elif name == "identity":
            calls[name] = Call(batched(lambda s, f=function: [f(s.n)]))
        elif name == "to_axis_angle":
            calls[name] = Call(batched(lambda s, f=function: _axis_angle(*f(s.q))))
        else:
            calls[name] = Call(batched(lambda s, f=function, k=name: [f(*args(s, k))]))
    return calls


def _scalar_calls() -> dict[str, Call]:
    from quatlearn import scalar as qs

    calls = {}
    for name in qs.__all__:
        function = getattr(qs, name)
        sizes = OUTPUT_SIZES.get(name, (4,))

        def one(sample, i, f=function, k=name):
            arguments = [_row(sample, a, i) for a in ARGUMENTS[k]]
            if k == "integrate":  # one exact step
                q, omega, dt = arguments
                return (f(q, [omega], dt)[1],)
            result = f(*arguments[0]) if k == "from_rpy" else f(*arguments)
            return result if k == "to_axis_angle" else (result,)

        calls[name] = Call(per_row(one, sizes))
    return calls


def _scipy_calls() -> dict[str, Call]:
    from scipy.spatial.transform import Rotation, Slerp

    def rot(q):
        return Rotation.from_quat(np.asarray(q)[..., [1, 2, 3, 0]])

    def wxyz(r):
        return r.as_quat()[..., [3, 0, 1, 2]]

    def slerp_one(sample, i):
        pair = Rotation.concatenate([rot(sample.q0[i]), rot(sample.q1[i])])
        return (wxyz(Slerp([0.0, 1.0], pair)([sample.t[i]]))[0],)

    return {
        "multiply": Call(batched(lambda s: [wxyz(rot(s.p) * rot(s.q))]), "rotation", True,
                         "`R(p) * R(q)`"),
        "conjugate": Call(batched(lambda s: [wxyz(rot(s.q).inv())]), "rotation", True,
                          "`R(q).inv()`"),
        "normalize": Call(batched(lambda s: [wxyz(rot(s.q))]), "rotation", False,
                          "`R(q).as_quat()` (from_quat normalises)"),
        "canonical": Call(batched(lambda s: [rot(s.q).as_quat(canonical=True)[..., [3, 0, 1, 2]]]),
                          None, True, "`R(q).as_quat(canonical=True)`"),
        "identity": Call(batched(lambda s: [wxyz(Rotation.identity(s.n))]), None, False,
                         "`Rotation.identity(n)`"),
        "from_axis_angle": Call(
            batched(lambda s: [wxyz(Rotation.from_rotvec(
                s.angle[:, None] * s.axis / np.linalg.norm(s.axis, axis=-1, keepdims=True)))]),
            None, False, "`from_rotvec(angle · axis/‖axis‖)`"),
        "to_axis_angle": Call(batched(lambda s: [rot(s.q).as_rotvec()]), "rotvec", False,
                              "`R(q).as_rotvec()` vs exact angle · axis"),
        "rotate": Call(batched(lambda s: [rot(s.q).apply(s.v)]), None, False, "`R(q).apply(v)`"),
        "to_matrix": Call(batched(lambda s: [rot(s.q).as_matrix()]), None, False,
                          "`R(q).as_matrix()`"),
        "from_matrix": Call(batched(lambda s: [wxyz(Rotation.from_matrix(s.m))]), None, False,
                            "`Rotation.from_matrix(m)`"),
        "from_rpy": Call(batched(lambda s: [wxyz(Rotation.from_euler("xyz", s.rpy))]), None,
                         False, '`from_euler("xyz", rpy)`'),
        "to_rpy": Call(batched(lambda s: [rot(s.q).as_euler("xyz")]), None, False,
                       '`R(q).as_euler("xyz")`'),
        "slerp": Call(per_row(slerp_one, (4,)), None, False,
                      "`Slerp([0, 1], [R(q0), R(q1)])(t)`, per pair"),
        "from_rotvec": Call(batched(lambda s: [wxyz(Rotation.from_rotvec(s.r))]), "rotation", False,
                            "`Rotation.from_rotvec(r)`"),
        "to_rotvec": Call(batched(lambda s: [rot(s.q).as_rotvec()]), None, False, "`R(q).as_rotvec()`"),
    }


def _numpy_quaternion_calls() -> dict[str, Call]:
    import quaternion

    def quats(a):
        return quaternion.from_float_array(np.asarray(a, dtype=np.float64))

    def floats(q):
        return quaternion.as_float_array(q)

    def exp(axis: int, half_angles: np.ndarray):
        vectors = np.zeros(half_angles.shape + (3,))
        vectors[..., axis] = half_angles
        return np.exp(quaternion.from_vector_part(vectors))

    def from_rpy(s):
        r, p, y = s.rpy.T / 2
        return [floats(exp(2, y) * exp(1, p) * exp(0, r))]

    def slerp(s):
        q0, q1 = np.normalized(quats(s.q0)), np.normalized(quats(s.q1))
        dot = (floats(q0) * floats(q1)).sum(axis=-1)
        q1 = np.where(dot < 0, -q1, q1)
        return [floats(np.slerp_vectorized(q0, q1, s.t))]

    return {
        "multiply": Call(batched(lambda s: [floats(quats(s.p) * quats(s.q))]), None, False,
                         "`p * q`"),
        "conjugate": Call(batched(lambda s: [floats(np.conjugate(quats(s.q)))]), None, False,
                          "`np.conjugate(q)`"),
        "norm": Call(batched(lambda s: [np.abs(quats(s.q))]), None, False, "`np.abs(q)`"),
        "normalize": Call(batched(lambda s: [floats(np.normalized(quats(s.q)))]), None, False,
                          "`np.normalized(q)`"),
        "inverse": Call(batched(lambda s: [floats(np.reciprocal(quats(s.q)))]), None, False,
                        "`np.reciprocal(q)`"),
        "identity": Call(batched(lambda s: [floats(np.full(s.n, quaternion.one))]), None, False,
                         "`quaternion.one`"),
        "from_axis_angle": Call(
            batched(lambda s: [floats(quaternion.from_rotation_vector(
                s.angle[:, None] * s.axis / np.linalg.norm(s.axis, axis=-1, keepdims=True)))]),
            None, False, "`from_rotation_vector(angle · axis/‖axis‖)`"),
        "to_axis_angle": Call(batched(lambda s: [quaternion.as_rotation_vector(quats(s.q))]),
                              "rotvec", False, "`as_rotation_vector(q)` vs exact angle · axis"),
        "rotate": Call(
            batched(lambda s: [np.einsum("nij,nj->ni",
                                         quaternion.as_rotation_matrix(quats(s.q)), s.v)]),
            None, False, "`as_rotation_matrix(q) @ v` (what `rotate_vectors` computes)"),
        "to_matrix": Call(batched(lambda s: [quaternion.as_rotation_matrix(quats(s.q))]), None,
                          False, "`as_rotation_matrix(q)`"),
        "from_matrix": Call(batched(lambda s: [floats(quaternion.from_rotation_matrix(s.m))]),
                            None, False, "`from_rotation_matrix(m)`"),
        "from_rpy": Call(batched(from_rpy), None, False, "`exp(z ψ/2) exp(y θ/2) exp(x φ/2)`"),
        "slerp": Call(batched(slerp), None, False,
                      "`np.slerp_vectorized(q0, ±q1, t)` on `np.normalized` inputs, sign of "
                      "q1 by the dot product (the library leaves both to the caller)"),
        "exp": Call(batched(lambda s: [floats(np.exp(quats(s.q)))]), None, False, "`np.exp(q)`"),
        "log": Call(batched(lambda s: [floats(np.log(quats(s.q)))]), None, False, "`np.log(q)`"),
    }


def _transforms3d_calls() -> dict[str, Call]:
    from transforms3d import euler
    from transforms3d import quaternions as t3q

    def rotvec(s, i):
        axis, angle = t3q.quat2axangle(s.q[i])
        return (np.asarray(axis) * angle,)

    return {
        "multiply": Call(per_row(lambda s, i: (t3q.qmult(s.p[i], s.q[i]),), (4,)), None, False,
                         "`qmult(p, q)`"),
        "conjugate": Call(per_row(lambda s, i: (t3q.qconjugate(s.q[i]),), (4,)), None, False,
                          "`qconjugate(q)`"),
        "norm": Call(per_row(lambda s, i: (t3q.qnorm(s.q[i]),), (1,)), None, False,
                     "`qnorm(q)`"),
        "inverse": Call(per_row(lambda s, i: (t3q.qinverse(s.q[i]),), (4,)), None, False,
                        "`qinverse(q)`"),
        "identity": Call(per_row(lambda s, i: (t3q.qeye(),), (4,)), None, False, "`qeye()`"),
        "from_axis_angle": Call(
            per_row(lambda s, i: (t3q.axangle2quat(s.axis[i], s.angle[i]),), (4,)), None, False,
            "`axangle2quat(axis, angle)`"),
        "to_axis_angle": Call(per_row(rotvec, (3,)), "rotvec", False,
                              "`quat2axangle(q)` as angle · axis, vs exact angle · axis"),
        "rotate": Call(
            per_row(lambda s, i: (t3q.rotate_vector(s.v[i], s.q[i], is_normalized=s.unit),), (3,)),
            None, False, "`rotate_vector(v, q, is_normalized=False)` where q is not unit"),
        "to_matrix": Call(per_row(lambda s, i: (t3q.quat2mat(s.q[i]),), (9,)), None, False,
                          "`quat2mat(q)`"),
        "from_matrix": Call(per_row(lambda s, i: (t3q.mat2quat(s.m[i]),), (4,)), None, False,
                            "`mat2quat(m)`"),
        "from_rpy": Call(per_row(lambda s, i: (euler.euler2quat(*s.rpy[i], "sxyz"),), (4,)),
                         None, False, '`euler2quat(roll, pitch, yaw, "sxyz")`'),
        "to_rpy": Call(per_row(lambda s, i: (euler.quat2euler(s.q[i], "sxyz"),), (3,)), None,
                       False, '`quat2euler(q, "sxyz")`'),
    }


#: contender -> loader of its calls; quatlearn first, then the peers
CONTENDERS: dict[str, Callable[[], dict[str, Call]]] = {
    "quatlearn": _quatlearn_calls,
    "quatlearn.scalar": _scalar_calls,
    "scipy": _scipy_calls,
    "numpy-quaternion": _numpy_quaternion_calls,
    "transforms3d": _transforms3d_calls,
}
PEERS = ("scipy", "numpy-quaternion", "transforms3d")


def public_functions() -> tuple[str, ...]:
    """Every public function of ``quatlearn.numeric``, ``quatlearn.motion`` and
    ``quatlearn.scalar``, in API order."""
    import quatlearn.numeric as qn
    from quatlearn import scalar as qs

    return tuple(dict.fromkeys([*qn.__all__, *_motion_functions(), *qs.__all__]))


def functions_of(key: str) -> tuple[str, ...]:
    """The public functions measured on class ``key``, in API order."""
    chosen = CLASSES[key].functions
    return tuple(f for f in public_functions() if chosen is None or f in chosen)


# --- one measurement --------------------------------------------------------------------


@dataclass
class Cell:
    """One (contender, function, class): the error of every row."""

    errors: np.ndarray  # ulps, inf where raised or non-finite
    raised: int
    nonfinite: int
    message: str = ""

    @property
    def n(self) -> int:
        return len(self.errors)

    @property
    def max(self) -> float:
        return float(self.errors.max(initial=0.0))

    @property
    def median(self) -> float:
        return float(np.median(self.errors)) if self.n else 0.0

    def as_dict(self) -> dict:
        return {"max": _number(self.max), "median": _number(self.median), "n": self.n,
                "raised": self.raised, "nonfinite": self.nonfinite, "message": self.message}


def _number(x: float):
    return x if math.isfinite(x) else None


@exactly
def exact_rows(name: str, sample: Sample) -> list[list[list]]:
    if name not in EXACT or name not in ARGUMENTS:
        raise KeyError(f"benchmarks/accuracy.py has no exact reference for quatlearn's {name!r}; "
                       "add it to EXACT and ARGUMENTS")
    arguments = [getattr(sample, a) for a in ARGUMENTS[name]]
    return [EXACT[name](*(a[i] for a in arguments)) for i in range(sample.n)]


def measure_cell(call: Call, name: str, sample: Sample, exact: list, cache: dict) -> Cell:
    view = call.view or VIEWS.get(name, "value")
    if view not in cache:
        cache[view] = compile_view(view, exact)
    outcome = call.run(sample)
    if outcome.groups is None:
        return Cell(np.full(sample.n, np.inf), sample.n, 0, outcome.message)
    errors, nonfinite = ulp_errors(outcome.groups, cache[view])
    nonfinite &= ~outcome.raised
    errors[outcome.raised] = np.inf
    return Cell(errors, int(outcome.raised.sum()), int(nonfinite.sum()), outcome.message)


def measure(n: int, contenders: Sequence[str] = tuple(CONTENDERS),
            classes: Sequence[str] = tuple(CLASSES), log=None) -> dict:
    """{class: {function: {contender: Cell}}} for the first ``n`` rows of every class."""
    loaded = {}
    for name in contenders:
        try:
            loaded[name] = CONTENDERS[name]()
        except ImportError as missing:
            if log:
                log(f"{name} not installed ({missing}); its columns are empty")
            loaded[name] = {}
    results: dict = {}
    for key in classes:
        if log:
            log(f"class {key}: inputs")
        sample = make_sample(key, n)
        results[key] = {}
        for name in functions_of(key):
            exact, cache = exact_rows(name, sample), {}
            row = {}
            for contender, calls in loaded.items():
                call = calls.get(name)
                if call is None or (call.unit_only and not sample.unit):
                    continue
                row[contender] = measure_cell(call, name, sample, exact, cache)
            results[key][name] = row
        if log:
            log(f"class {key}: {len(results[key])} functions measured")
    return results


# --- the report -------------------------------------------------------------------------


def ulps(x: float) -> str:
    """``0``, ``0.5``, ``12``, ``340``, ``1.2e+05``."""
    if x == 0:
        return "0"
    if x < 100:
        return f"{x:.2g}"
    if x < 1e5:
        return f"{x:.0f}"
    return f"{x:.1e}"


def show_max(cell: Cell) -> str:
    if cell.raised:
        return "error"
    if cell.nonfinite:
        return "nan"
    return ulps(cell.max)


def show_median(cell: Cell) -> str:
    if math.isfinite(cell.median):
        return ulps(cell.median)
    return "error" if cell.raised >= cell.nonfinite else "nan"


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(row) + " |" for row in rows]


def _git(*arguments: str, stdin: str | None = None) -> str:
    done = subprocess.run(["git", *arguments], cwd=HERE.parent, text=True, input=stdin,
                          capture_output=True, check=False)
    return done.stdout.strip()


def _commit() -> str:
    """This repository's HEAD, and whether the quatlearn imported differs from its quatlearn/.

    The imported package may live elsewhere (``PYTHONPATH`` pointing at an export of HEAD, to
    measure the commit while the work tree changes): its files are compared with HEAD's blobs.
    """
    import quatlearn

    commit = _git("rev-parse", "--short", "HEAD") or "unknown"
    imported = Path(quatlearn.__file__).resolve().parent.parent
    tracked = [line.split(None, 3) for line in _git("ls-tree", "-r", "HEAD", "--",
                                                     "quatlearn").splitlines()]
    present = [(blob, imported / path) for _, _, blob, path in tracked
               if (imported / path).is_file()]
    hashes = _git("hash-object", "--stdin-paths", stdin="\n".join(str(f) for _, f in present))
    same = len(present) == len(tracked) and hashes.split() == [blob for blob, _ in present]
    return commit if same else f"{commit} + uncommitted changes in quatlearn/"


def _versions() -> str:
    from importlib.metadata import PackageNotFoundError, version

    import quatlearn._backend as backend

    found = [f"quatlearn {version('quatlearn')} ({backend.name()} backend)"]
    for package in ("scipy", "numpy-quaternion", "transforms3d", "numpy", "sympy", "mpmath"):
        try:
            found.append(f"{package} {version(package)}")
        except PackageNotFoundError:
            found.append(f"{package} absent")
    return ", ".join(found)


def _peer_mapping(loaded_names: Sequence[str]) -> list[str]:
    calls = {name: CONTENDERS[name]() for name in PEERS if name in loaded_names}
    rows = []
    for function in public_functions():
        cells = []
        for peer in PEERS:
            call = calls.get(peer, {}).get(function)
            text = call.mapping if call else "—"
            if call and call.unit_only:
                text += " (unit classes only: it normalises)"
            cells.append(text)
        rows.append([f"`{function}`", *cells])
    return _table(["quatlearn", *PEERS], rows)


#: what a peer's large numbers mean (documented behaviour of each library, not rounding)
PEER_NOTES = (
    "- scipy `as_euler` warns \"Gimbal lock detected\" and sets the third angle (yaw) to 0 "
    "when it judges pitch locked, which it does much further from ±90° than quatlearn's "
    "`GIMBAL_TOLERANCE` (1 − sin pitch < 1e-24, about 1.4e-12 rad): the rotation is still "
    "right, the angles are not the exact ones, hence its near-gimbal-lock row.",
    "- transforms3d's `quat2euler` goes through the matrix, whose entries cannot resolve "
    "roll and yaw apart near the lock; its `quat2axangle` treats a vector part below 3 ε as "
    "the identity (tiny angles become 0).",
    "- transforms3d's `qinverse` divides the conjugate by ‖q‖, not ‖q‖² (the slide-7 erratum), "
    "so it is right only for unit quaternions.",
    "- At a turn by exactly π (w = 0) ±π n are the same rotation: scipy's `as_rotvec` makes the "
    "axis's first non-zero component positive, quatlearn's `to_rotvec` keeps the sign of v (it "
    "reads w = 0 as +0), so those rows differ by 2π n: scipy's to_rotvec maximum on rotation vectors.",
    "- numpy-quaternion's `np.log` returns a zero vector part for a tiny one (log((1, 1e-100, 0, 0)) "
    "= 0, hence its tiny-angle rows) and squares the components for the norm (inf at extreme scales).",
    "- Peers that take a rotation vector (`from_rotvec`, `from_rotation_vector`) get "
    "angle · axis/‖axis‖ computed in float64, so their from_axis_angle errors include that "
    "rounding (and its overflow at extreme scales).",
)


def render(results: dict, n: int, command: str, elapsed: float, commit: str) -> str:
    """The Accuracy section, Markdown, between the markers."""
    contenders = [c for c in CONTENDERS if any(
        c in row for rows in results.values() for row in rows.values())]
    header = ["function"] + [f"{c} {part}" for c in contenders for part in ("max", "median")]
    lines = [
        BEGIN,
        "## Accuracy",
        "",
        f"`{command}` ({n} inputs per class and function, {elapsed:.0f} s; commit "
        f"{commit}; {_versions()}).",
        "",
        "Error of one result in **ulps** = max over its components of |got − exact| / "
        "ulp(max(max |exact|, 2.2e-308)): normwise, in the rounding step of the result's "
        "largest component. The exact value is quatlearn's derivation result (the sympy "
        "expression its generated code comes from) evaluated with mpmath at 50 digits on the "
        "same float64 inputs; the control flow (Shepperd's branch, gimbal lock, slerp's "
        "shortest path, the canonical sign) follows the definition in quatlearn's code, "
        "evaluated exactly. Rotation quaternions are compared up to sign, roll and yaw modulo "
        "2π, axis and angle each on its own (the larger counts), a peer's rotation vector "
        "against the exact angle · axis. `error`: the call raised; `nan`: a non-finite "
        "result; both count as infinite error in the median and are listed in the notes. "
        "`—`: the library has no such function (or, marked in the mapping, only for unit "
        "quaternions). Reproduce with `python benchmarks/accuracy.py` (`--quick`: the first "
        f"{QUICK_N} inputs of each class).",
        "",
    ]
    notes = []
    for key, rows in results.items():
        c = CLASSES[key]
        lines += [f"### {c.title}", "", c.description + ".", ""]
        table = []
        for function, cells in rows.items():
            row = [f"`{function}`"]
            for contender in contenders:
                cell = cells.get(contender)
                row += [show_max(cell), show_median(cell)] if cell else ["—", "—"]
                if cell and (cell.raised or cell.nonfinite):
                    what = []
                    if cell.raised:
                        what.append(f"{cell.raised}/{cell.n} raised ({cell.message})")
                    if cell.nonfinite:
                        what.append(f"{cell.nonfinite}/{cell.n} non-finite")
                    notes.append(f"- {c.title}, `{function}`, {contender}: {'; '.join(what)}")
            table.append(row)
        lines += _table(header, table) + [""]
    lines += ["### Which peer function stands for which", "", *_peer_mapping(contenders), ""]
    lines += ["### Reading the peers' numbers", "", *PEER_NOTES, ""]
    lines += ["### Notes", "", *(notes or ["- every call returned finite numbers"]), END]
    return "\n".join(line.rstrip() for line in lines) + "\n"


def existing_section(path: Path = RESULTS) -> str:
    """The Accuracy section now in ``path``, markers included ("" if none): for ``run.py``,
    which rewrites the whole file, to keep it."""
    return SECTION.existing(path)


def write_section(section: str, path: Path = RESULTS) -> None:
    """Replace the Accuracy section in ``path`` (append it if absent)."""
    SECTION.write(section, path)


# --- bounds -----------------------------------------------------------------------------

BOUNDED = ("quatlearn", "quatlearn.scalar")


def bounds_from(results: dict, command: str, n: int, commit: str) -> dict:
    """FACTOR × measured max + PLUS for quatlearn's cells; unbounded classes left out."""
    bounds: dict = {c: {} for c in BOUNDED}
    unmeasurable, loose = [], []
    for key, rows in results.items():
        if key in UNBOUNDED_CLASSES:
            continue
        for function, cells in rows.items():
            for contender in BOUNDED:
                cell = cells.get(contender)
                if cell is None:
                    continue
                if cell.raised or cell.nonfinite or not math.isfinite(cell.max):
                    unmeasurable.append(f"{contender} {function} {key}: {show_max(cell)}")
                    continue
                bound = float(f"{FACTOR * cell.max + PLUS:.3g}")
                bounds[contender].setdefault(function, {})[key] = bound
                if cell.max > LOOSE:
                    loose.append(f"{contender} {function} {key}: {cell.max:.3g} ulps measured")
    return {
        "comment": (
            f"Maximum error in ulps per (function, input class), from the full run "
            f"`{command}` ({n} inputs per class) times {FACTOR:g} plus {PLUS:g} ulps. "
            "tests/test_accuracy.py re-measures the first inputs of each class (a prefix of "
            "the same seeded sample) and fails when a maximum exceeds its bound. "
            f"loose_cells: recorded maxima above {LOOSE:g} ulps (precision lost there today; "
            "their bounds only catch errors and non-finite results)."
        ),
        "recorded_at_commit": commit,
        "margin": {"factor": FACTOR, "plus_ulps": PLUS},
        "excluded_classes": dict(UNBOUNDED_CLASSES),
        "unmeasurable_cells": unmeasurable,
        "loose_cells": loose,
        "bounds": bounds,
    }


def violations(results: dict, bounds: dict) -> list[str]:
    """One message per measured maximum above its bound (or raised / non-finite)."""
    found = []
    for contender, functions in bounds["bounds"].items():
        for function, per_class in functions.items():
            for key, bound in per_class.items():
                cell = results.get(key, {}).get(function, {}).get(contender)
                if cell is None:
                    found.append(f"{contender}.{function} on {key}: not measured (bound {bound})")
                elif cell.raised or cell.nonfinite:
                    found.append(f"{contender}.{function} on {key}: {show_max(cell)} "
                                 f"({cell.raised} raised, {cell.nonfinite} non-finite; "
                                 f"{cell.message}), bound {bound} ulps")
                elif cell.max > bound:
                    found.append(f"{contender}.{function} on {key}: max {cell.max:.4g} ulps "
                                 f"measured, bound {bound} ulps")
    return found


# --- the command ------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help=f"the first {QUICK_N} inputs per class")
    p.add_argument("--n", type=int, help=f"inputs per class (at most {MAX_N})")
    p.add_argument("--out", type=Path, default=RESULTS, help="Markdown file holding the section")
    p.add_argument("--no-write", action="store_true", help="print only")
    p.add_argument("--record-bounds", action="store_true",
                   help=f"rewrite {BOUNDS.name} from this run (full runs only)")
    args = p.parse_args(argv)
    n = args.n if args.n is not None else (QUICK_N if args.quick else FULL_N)
    if not 0 < n <= MAX_N:
        p.error(f"--n must be in 1 … {MAX_N}; got {n}")
    if args.record_bounds and n < FULL_N:
        p.error(f"--record-bounds needs a full run (n ≥ {FULL_N}), not n = {n}")
    started = time.perf_counter()

    def log(message: str) -> None:
        print(f"[{time.perf_counter() - started:6.1f} s] {message}", file=sys.stderr, flush=True)

    commit = _commit()  # before measuring: HEAD may move during a run
    results = measure(n, log=log)
    command = "python benchmarks/accuracy.py" + (" --quick" if args.quick else "") + (
        f" --n {args.n}" if args.n is not None else "")
    section = render(results, n, command, time.perf_counter() - started, commit)
    print(section)
    if not args.no_write:
        write_section(section, args.out)
        log(f"wrote the Accuracy section of {args.out}")
    if args.record_bounds:
        BOUNDS.write_text(json.dumps(bounds_from(results, command, n, commit), indent=1) + "\n")
        log(f"wrote {BOUNDS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
