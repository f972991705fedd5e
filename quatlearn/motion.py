"""Orientation over time, batched: exp/log maps, rotation vectors, integrating q̇ = ½ q ω,
angular velocity from two attitudes, roll/pitch/yaw rates.

Conventions: quaternions (w, x, y, z) on the last axis, Hamilton product, radians, rad/s.
A body rate ω is measured in the body's own axes (a gyroscope's): q̇ = ½ q (0, ω); a world
rate in the fixed axes: q̇ = ½ (0, ω) q. Every function broadcasts over leading axes; the
result is float32 when every array argument is float32, else float64 (computed in float64).

Every formula is generated from ``quatlearn.derive`` (``exp-map``, ``log-map``,
``kinematics``, ``integration``, ``angular-velocity``, ``euler-rates``) into
``quatlearn/_generated/motion/`` by ``quatlearn.codegen.motion``; this module adds shape
handling and control flow only: the canonical sign, exact power-of-two scalings (which leave
rotation vectors and logarithms' vector parts unchanged), the choice of branch, time loops.

Bad input is a ``ValueError`` naming the function, the argument and the first bad index: a
wrong shape, inf or NaN anywhere, a zero quaternion where a logarithm needs a non-zero one,
a time step that is not positive.

Every function but ``integrate`` (a scan along time) also takes Dask arrays chunked along the
leading axes and returns a lazy Dask array, one call per chunk (see ``quatlearn._dask``).

>>> to_rotvec(from_rotvec([0.0, 0.0, 1e-300]))
array([0.e+000, 0.e+000, 1.e-300])

Reference: J. Solà, "Quaternion kinematics for the error-state Kalman filter" (2017),
§1.3.5 (exp and log), §4.6 (integration of rotation rates).
"""

from __future__ import annotations

import math
import warnings
from functools import lru_cache

import numpy as np

from . import _backend, _dask
from ._batched import as_array, check_finite, output
from ._log_norm import NEAR_UNIT, log_norm_near_unit
from ._motion_scalar import ARGUMENTS, FRAMES, GIMBAL_LOCK_COS, METHODS
from ._validate import require_choice
from .errors import BadEntryError

__all__ = ["exp", "log", "from_rotvec", "to_rotvec", "integrate", "angular_velocity",
           "rpy_rates_to_omega", "omega_to_rpy_rates", "METHODS", "FRAMES", "GIMBAL_LOCK_COS"]


@lru_cache(maxsize=1)
def _numpy():
    from ._generated.motion import motion_numpy

    return motion_numpy


@lru_cache(maxsize=1)
def _scans():
    from ._generated.motion import motion_scan

    return motion_scan


# -- argument checks -------------------------------------------------------------------------------
# quatlearn._batched's rules and messages, with the argument table of quatlearn._motion_scalar
# (the quaternion API's generated table lacks q2, r, rpy, rates and dt, and its omega is slerp's
# angle).


def _array(function: str, name: str, value) -> np.ndarray:
    """``value`` as a float32 or float64 array with ``name``'s trailing shape, finite."""
    array = as_array(function, name, value, ARGUMENTS)
    check_finite(function, ARGUMENTS, **{name: array})
    return array


def _raise_at(function: str, name: str, array: np.ndarray, bad: np.ndarray, text: str):
    """The BadEntryError (a ValueError) for the first True of ``bad`` (one per row of ``array``)."""
    index = tuple(int(i) for i in np.argwhere(bad)[0]) if bad.ndim else ()
    raise BadEntryError(function, name, text, index, array[index].tolist())


def _positive(function: str, name: str, array: np.ndarray) -> None:
    if not (array > 0).all():
        _raise_at(function, name, array, ~(array > 0), "must be > 0")


def _nonzero(function: str, name: str, q: np.ndarray) -> None:
    zero = ~(q != 0).any(axis=-1)
    if zero.any():
        _raise_at(function, name, q, zero, "must be non-zero")


def _dtype(*arrays) -> np.dtype:
    """float32 when every array is, else float64 (as _batched.prepare)."""
    return np.dtype(np.float32) if all(a.dtype == np.float32 for a in arrays) else np.dtype(np.float64)


def _store(function: str, result: np.ndarray, out, dtype) -> np.ndarray:
    """``result`` as ``dtype``, or written into the caller's ``out`` (checked by _batched.output)."""
    if out is None:
        return result.astype(dtype, copy=False)
    out = output(function, None, result.shape, dtype, out)
    out[...] = result
    return out


def _scaled(q: np.ndarray, by: np.ndarray) -> np.ndarray:
    """``q · 2^-e`` with ``e`` the binary exponent of ``by`` (exact; ``by = 0`` leaves q alone)."""
    _, exponent = np.frexp(by)
    return np.ldexp(q, -exponent[..., None])


# -- exp and log ------------------------------------------------------------------------------------


@_dask.chunked(1)
def exp(q, out=None) -> np.ndarray:
    """``exp(q) = e^w (cos‖v‖, sin‖v‖ v/‖v‖)`` of any quaternion ``q = (w, v)`` (..., 4).

    >>> exp([0.0, np.pi / 2, 0.0, 0.0]).round(12)
    array([0., 1., 0., 0.])
    """
    q = _array("exp", "q", q)
    with np.errstate(over="ignore", invalid="ignore"):
        result = _numpy().quaternion_exp(q[..., 0], q[..., 1:])
    return _store("exp", result, out, q.dtype)


def _split_kernel(name: str, q: np.ndarray, *extra) -> np.ndarray:
    """``<name>`` of non-zero float64 quaternions through the kernels' valid regions.

    Rows with w > 0 and w ≥ max |v_i| are scaled (exactly, by a power of two) to w ∈ [1/2, 1)
    and go to the kernel with the derived Taylor branch, whose atan(s/w) needs such a w. The
    other rows (w ≤ 0, or a turn beyond π/2: some |v_i| > w > 0) are scaled to max |v| ∈
    [1/2, 1) and go to ``<name>_wide`` (atan2, no branch). Neither scale changes the result
    (atan2(s, w) and v/s are scale-invariant). A
    negative real (w < 0, v = 0) has no axis: π about x, the limit of (w, ε, 0, 0) as ε → 0+
    (as the complex log takes π i, and numpy-quaternion does).
    """
    kernels = _numpy()
    w, v = q[..., 0], q[..., 1:]
    vmax = np.abs(v).max(axis=-1)
    positive = (w > 0) & (w >= vmax)  # else a tiny w could round to 0 in the scaling
    result = np.empty(q.shape[:-1] + (3,))
    extra = [np.broadcast_to(e, q.shape[:-1]) for e in extra]
    if positive.any():
        scaled = _scaled(q[positive], w[positive])
        result[positive] = getattr(kernels, name)(scaled[:, 0], scaled[:, 1:], *(e[positive] for e in extra))
    rest = ~positive
    if rest.any():
        with np.errstate(over="ignore"):  # a w far beyond v scales to ±inf: atan2's limit is right
            scaled = _scaled(q[rest], vmax[rest])
            scaled[vmax[rest] == 0] = (-(2.0 ** 60), 1.0, 0.0, 0.0)  # angle π − 2^-60, which rounds to π
            result[rest] = getattr(kernels, name + "_wide")(scaled[:, 0], scaled[:, 1:], *(e[rest] for e in extra))
    return result


@_dask.chunked(1)
def log(q, out=None) -> np.ndarray:
    """``log q = (ln‖q‖, atan2(s, w)/s · v)`` of a non-zero quaternion, s = ‖v‖ (..., 4).

    Not sign-invariant: ``log(−q) ≠ log(q)`` (their vector parts have angles φ and π − φ).

    >>> log([-1.0, 0.0, 0.0, 0.0]).round(12)        # a negative real: π about x
    array([0.        , 3.14159265, 0.        , 0.        ])
    """
    q = _array("log", "q", q)
    _nonzero("log", "q", q)
    wide = q.astype(np.float64, copy=False)
    with np.errstate(over="ignore"):  # a huge q's ‖q‖² is inf: not near the unit sphere
        squared = np.einsum("...i,...i->...", wide, wide)
    near = (squared >= NEAR_UNIT[0]) & (squared <= NEAR_UNIT[1])
    result = np.empty(q.shape)
    # near the unit sphere ½ log1p(‖q‖² − 1) with ‖q‖² − 1 summed exactly (quatlearn._log_norm);
    # elsewhere ln‖2^-e q‖ + e ln 2: the norm of the exactly scaled q neither overflows nor underflows
    result[near, 0] = log_norm_near_unit(*np.moveaxis(wide[near], -1, 0), np.log1p)
    far = q[~near]
    _, exponent = np.frexp(np.abs(far).max(axis=-1))
    result[~near, 0] = _numpy().log_norm(np.ldexp(far, -exponent[..., None])) + exponent * math.log(2.0)
    result[..., 1:] = _split_kernel("log_vector", wide)
    return _store("log", result, out, q.dtype)


@_dask.chunked(1)
def from_rotvec(r, out=None) -> np.ndarray:
    """The unit quaternion ``exp(r/2)`` of rotation vectors ``r`` (..., 3): the angle ‖r‖ about
    r/‖r‖; w ≥ 0 for ‖r‖ ≤ π. Small angles use the derived Taylor branch (exact to an ulp)."""
    r = _array("from_rotvec", "r", r)
    return _store("from_rotvec", _numpy().exp_map(r), out, r.dtype)


def _canonical(q: np.ndarray) -> np.ndarray:
    """The sign of q with w ≥ 0 (w = −0 becomes +0: both signs are the same turn by π)."""
    canonical = np.where(q[..., :1] < 0, -q, q)
    canonical[..., 0] = np.abs(canonical[..., 0])
    return canonical


@_dask.chunked(1)
def to_rotvec(q, out=None) -> np.ndarray:
    """The canonical rotation vector of non-zero quaternions (..., 4) → (..., 3): the sign with
    w ≥ 0, so the angle is in [0, π]; any positive scale of q gives the same vector.

    Through ``2 atan2(s, w)/s · v`` (``log-map``), never ``2 acos(w)``: stable at θ → 0 (the
    derived Taylor branch) and at θ = π (w = ±0: π about n, either sign of q gives that turn).
    """
    q = _array("to_rotvec", "q", q)
    _nonzero("to_rotvec", "q", q)
    return _store("to_rotvec", _split_kernel("rotation_vector", _canonical(q.astype(np.float64))), out, q.dtype)


# -- integration -----------------------------------------------------------------------------------


def _steps(function, dt, steps):
    """A callable omega's time steps as float64 > 0, shape (T,) (a number with ``steps=T``)."""
    dt = _array(function, "dt", dt)
    _positive(function, "dt", dt)
    if dt.ndim == 0 and steps is None:
        raise ValueError(f"{function}(): with a scalar dt and a callable omega give steps=T")
    if dt.ndim == 0:
        dt = np.full(int(steps), float(dt))
    return dt.astype(np.float64, copy=False)


def _sampled_rates(function, omega, q0, dt, steps, t0, method):
    """``(ω_start, ω_mid, ω_end, dt)`` as float64 arrays (..., T, 3) and (..., T), the dtype
    of the result, and the leading shape; from samples or from a callable ``omega(t)``."""
    if callable(omega):
        if steps is not None and np.ndim(dt) != 0:
            raise ValueError(f"{function}(): give steps only with a scalar dt")
        dt = _steps(function, dt, steps)
        if dt.ndim != 1:
            raise ValueError(f"{function}(): with a callable omega, dt must be a number or shape (T,); "
                             f"got shape {dt.shape}")
        times = t0 + np.concatenate([[0.0], np.cumsum(dt)])

        def at(t):
            return _array(function, f"omega({t!r})", omega(float(t))).astype(np.float64, copy=False)

        start = np.stack([at(t) for t in times[:-1]], axis=-2)
        if method != "rk4":
            return start, start, start, dt, q0.dtype
        mid = np.stack([at(t + h / 2) for t, h in zip(times[:-1], dt)], axis=-2)
        end = np.stack([at(t) for t in times[1:]], axis=-2)
        return start, mid, end, dt, q0.dtype
    if steps is not None:
        raise ValueError(f"{function}(): steps is for a callable omega; sampled omega has shape (..., T, 3)")
    omega = _array(function, "omega", omega)
    if omega.ndim < 2:
        raise ValueError(f"{function}(): omega must have shape (..., T, 3); got {omega.shape}")
    dtype = _dtype(q0, omega)
    omega = omega.astype(np.float64, copy=False)
    dt = _array(function, "dt", dt)
    _positive(function, "dt", dt)
    if dt.ndim == 0:
        dt = np.full(omega.shape[-2], float(dt))
    try:
        dt = np.broadcast_to(dt.astype(np.float64), omega.shape[:-1])
    except ValueError:
        raise ValueError(f"{function}(): dt must be a number or broadcast to omega's (..., T) "
                         f"{omega.shape[:-1]}; got shape {dt.shape}") from None
    if method != "rk4":
        return omega, omega, omega, dt, dtype
    # from samples: ω_{k+1} at the step's end (ω_{T-1} held for the last step), and the
    # average of ω_k and ω_{k+1} at its middle (linear interpolation: second order overall)
    end = np.concatenate([omega[..., 1:, :], omega[..., -1:, :]], axis=-2)
    return omega, (omega + end) / 2, end, dt, dtype


def integrate(q0, omega, dt, method: str = "exact", frame: str = "body", renormalize: bool = False,
              steps: int | None = None, t0: float = 0.0) -> np.ndarray:
    """Integrate q̇ = ½ q (0, ω) (body) or ½ (0, ω) q (world) from ``q0`` (..., 4).

    ``omega``: samples (..., T, 3), ω_k at t_k, or a callable ``omega(t) -> (..., 3)`` with
    ``steps=T`` (scalar ``dt``) or ``dt`` of shape (T,); times start at ``t0``. ``dt``: a
    number, or one per step (..., T). Returns the attitudes at t_0 … t_T, shape (..., T+1, 4).

    ``method``: ``"exact"`` — q_{k+1} = q_k exp(ω_k Δt_k/2), exact when ω_k holds over
    [t_k, t_{k+1}) (the derived small-angle branch for slow turns); ``"euler"`` —
    q_k + Δt q̇_k, first order, its norm grows by √(1 + (‖ω‖Δt/2)²) per step unless
    ``renormalize=True``; ``"rk4"`` — the classical RK4 stages, fourth order with a callable
    ω (evaluated at t_k, t_k + Δt/2, t_{k+1}); from samples its mid-step rate is the average
    of ω_k and ω_{k+1} and its end rate ω_{k+1} (ω_{T-1} held in the last step), so the
    sampling makes it second order. Runs as a sequential Numba scan (NumPy loop without numba).
    """
    function = "integrate"
    require_choice(function, "method", method, METHODS)
    require_choice(function, "frame", frame, FRAMES)
    q0 = _array(function, "q0", q0)
    _nonzero(function, "q0", q0)
    start, mid, end, dt, dtype = _sampled_rates(function, omega, q0, dt, steps, t0, method)
    leading = np.broadcast_shapes(q0.shape[:-1], start.shape[:-2], dt.shape[:-1])
    count = start.shape[-2]
    if dt.shape[-1] != count:
        raise ValueError(f"{function}(): dt has {dt.shape[-1]} steps, omega {count}")
    n = math.prod(leading)
    # writeable C-contiguous float64 rows: one type signature per scan, so Numba's disk cache
    # serves every call (a read-only broadcast view would be another signature, compiled anew)
    rows = [np.require(np.broadcast_to(a, leading + a.shape[-k:]), np.float64, ("C", "W"))
            .reshape((n,) + a.shape[-k:]) for a, k in ((q0, 1), (start, 2), (mid, 2), (end, 2), (dt, 1))]
    q_rows, w0, w1, w2, h = rows
    if method == "exact":
        # q exp(ω Δt/2) is unchanged by (ω, Δt) → (2^e ω, 2^-e Δt), exact in floats: keeps Δt ≤ 1,
        # where the kernel's Taylor threshold was chosen
        _, e = np.frexp(h)
        e = np.maximum(e, 0)
        h, w0 = np.ldexp(h, -e), np.ldexp(w0, e[..., None])
    out = np.empty((n, count + 1, 4))
    kernel = f"{'exact_step' if method == 'exact' else method + '_step'}{'_world' if frame == 'world' else ''}"
    if _backend.name() == "numba":
        getattr(_scans(), kernel + "_scan")(q_rows, w0, w1, w2, h, renormalize, out)
    else:
        _scan_numpy(getattr(_numpy(), kernel), method, renormalize, q_rows, w0, w1, w2, h, out)
    return out.reshape(leading + (count + 1, 4)).astype(dtype, copy=False)


def _scan_numpy(kernel, method, renormalize, q, w0, w1, w2, h, out):
    out[:, 0] = q
    for k in range(w0.shape[1]):
        if method == "rk4":
            out[:, k + 1] = kernel(out[:, k], w0[:, k], w1[:, k], w2[:, k], h[:, k])
        else:
            out[:, k + 1] = kernel(out[:, k], w0[:, k], h[:, k])
        if renormalize:
            out[:, k + 1] = _numpy().normalized(out[:, k + 1])


# -- angular velocity -------------------------------------------------------------------------------


@_dask.chunked(1, 1, 0)
def angular_velocity(q1, q2, dt, frame: str = "body", out=None) -> np.ndarray:
    """The constant rate ω that turns ``q1`` into ``q2`` in ``dt`` (..., 3):
    ``r(q1* q2)/dt`` in the body frame, ``r(q2 q1*)/dt`` in the world frame, with r the
    canonical rotation vector (the shorter turn, angle ≤ π: ω‖dt‖ up to π is recovered)."""
    function = "angular_velocity"
    require_choice(function, "frame", frame, FRAMES)
    q1, q2 = _array(function, "q1", q1), _array(function, "q2", q2)
    _nonzero(function, "q1", q1)
    _nonzero(function, "q2", q2)
    dt_array = _array(function, "dt", dt)
    _positive(function, "dt", dt_array)
    kernel = _numpy()
    relative = (kernel.relative_body if frame == "body" else kernel.relative_world)(q1, q2)
    shape = np.broadcast_shapes(relative.shape[:-1], dt_array.shape)
    relative = np.broadcast_to(relative, shape + (4,))
    result = _split_kernel("rate_from_increment", _canonical(relative), dt_array.astype(np.float64))
    return _store(function, result, out, _dtype(q1, q2))


# -- roll, pitch, yaw rates ------------------------------------------------------------------------


@_dask.chunked(1, 1)
def rpy_rates_to_omega(rpy, rates, frame: str = "body", out=None) -> np.ndarray:
    """ω = E(φ, θ) (φ̇, θ̇, ψ̇) (body) or E_world(θ, ψ) (φ̇, θ̇, ψ̇) (world); rpy = (roll,
    pitch, yaw) and rates on the last axis (..., 3). Defined everywhere, gimbal lock included."""
    function = "rpy_rates_to_omega"
    require_choice(function, "frame", frame, FRAMES)
    rpy, rates = _array(function, "rpy", rpy), _array(function, "rates", rates)
    kernel = _numpy().rpy_rates_to_body if frame == "body" else _numpy().rpy_rates_to_world
    return _store(function, kernel(rpy, rates), out, _dtype(rpy, rates))


@_dask.chunked(1, 1)
def omega_to_rpy_rates(rpy, omega, frame: str = "body", out=None) -> np.ndarray:
    """(φ̇, θ̇, ψ̇) = E⁻¹ ω of angular velocities (..., 3) at attitudes rpy (..., 3).

    At gimbal lock (|cos pitch| < :data:`GIMBAL_LOCK_COS`, about 1.5e-8) no rates exist for
    most ω (det E = cos θ): those rows are NaN and a ``RuntimeWarning`` names how many and the
    first index. NaN and a warning rather than an error, because a batch — a trajectory
    through the lock — keeps every other row, like NumPy's own 0/0.
    """
    function = "omega_to_rpy_rates"
    require_choice(function, "frame", frame, FRAMES)
    rpy, omega_array = _array(function, "rpy", rpy), _array(function, "omega", omega)
    kernel = _numpy()
    locked = np.abs(kernel.rpy_rates_determinant(rpy)) < GIMBAL_LOCK_COS
    if locked.any():
        first = tuple(int(i) for i in np.argwhere(locked)[0]) if locked.ndim else ()
        warnings.warn(f"{function}(): gimbal lock (|cos pitch| < {GIMBAL_LOCK_COS:.2g}) at {int(locked.sum())} "
                      f"of {locked.size} attitudes, first rpy{list(first)}: their rates are NaN",
                      RuntimeWarning, stacklevel=2)
        rpy = np.where(locked[..., None], 0.0, rpy)
    inverse = kernel.body_to_rpy_rates if frame == "body" else kernel.world_to_rpy_rates
    result = inverse(rpy, omega_array)
    result = np.where(locked[..., None], np.nan, result)
    return _store(function, result, out, _dtype(rpy, omega_array))
