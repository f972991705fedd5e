"""The fast batched API: quaternions ``(w, x, y, z)`` on the last axis of arrays.

Conventions (tested): Hamilton product (``ij = k``); active rotation, so
``rotate(q, v)`` is the vector part of ``q (0, v) q⁻¹`` and ``to_matrix(q) @ v`` equals
it; roll φ about x, pitch θ about y, yaw ψ about z with ``q = q_z(ψ) q_y(θ) q_x(φ)``
(slide 13, tf's ``setRPY``); radians. ``q`` and ``−q`` are the same rotation; functions
that build a quaternion say which sign they return.

Every function broadcasts over leading axes, keeps float32 as float32 (everything else
becomes float64) and takes an optional ``out=``. The formulas are generated from
``quatlearn.derive`` (see ``quatlearn/_generated/``); this module adds only shape
handling and control flow (zero checks, branch choice, gimbal lock).

Bad input is a ``ValueError`` naming the function, the argument and the first bad index:
a wrong shape, a zero quaternion (or axis) where a division needs a non-zero one, and
**inf or NaN anywhere in any argument** (``normalize(): q must be finite (no inf or
NaN); q[3] is [nan, 0.0, 0.0, 0.0]``). Any finite input works at any scale: where a
formula sums squares, components beyond about ``2^±300`` are scaled by an exact power of
two inside the kernel first (``quatlearn.tolerances.SCALE_BELOW``), so ``norm``,
``normalize``, ``inverse``, ``rotate``, ``to_matrix``, ``to_rpy``, ``to_axis_angle`` …
are accurate from subnormal components up to ``1.7e308``, and no call emits a NumPy
warning. A result that is itself beyond the float range (``inverse`` of a subnormal
quaternion, ``norm`` of one near the largest float) is ``±inf``.

Dask arrays work wherever arrays do (``pip install quatlearn[dask]``): the result is a
lazy Dask array, one kernel call per chunk, chunked like the leading axes of the inputs;
``out=`` is refused (see ``quatlearn._dask``).

>>> multiply([0, 1, 0, 0], [0, 0, 1, 0])          # i j = k
array([0., 0., 0., 1.])
>>> rotate(from_rpy(0, 0, np.pi / 2), [1, 0, 0]).round(12)
array([0., 1., 0.])
"""

from __future__ import annotations

import numpy as np

from . import _dask, tolerances
from ._batched import apply, check_finite, output, prepare, run
from .errors import BadEntryError

__all__ = [
    "multiply", "conjugate", "norm", "normalize", "inverse", "canonical", "identity",
    "from_axis_angle", "to_axis_angle", "rotate", "to_matrix", "from_matrix",
    "from_rpy", "to_rpy", "slerp", "to_xyzw", "from_xyzw",
]


def multiply(p, q, out=None) -> np.ndarray:
    """Hamilton product ``p q`` of quaternions (..., 4); not commutative.

    >>> multiply([0, 0, 1, 0], [0, 1, 0, 0])       # j i = −k
    array([ 0.,  0.,  0., -1.])
    """
    return apply("multiply", (p, q), out)


def conjugate(q, out=None) -> np.ndarray:
    """``q* = (w, −x, −y, −z)`` (slide 7)."""
    return apply("conjugate", (q,), out)


def norm(q, out=None) -> np.ndarray:
    """Magnitude ``‖q‖ = √(w² + x² + y² + z²)``, shape (...)."""
    return apply("norm", (q,), out)


def normalize(q, out=None) -> np.ndarray:
    """``q / ‖q‖``; a zero quaternion is a ValueError."""
    return apply("normalize", (q,), out)


def inverse(q, out=None) -> np.ndarray:
    """``q⁻¹ = q* / ‖q‖²`` — not slide 7's ``q*/‖q‖``, which is wrong unless ‖q‖ = 1.

    >>> inverse([1, 1, 1, 1])
    array([ 0.25, -0.25, -0.25, -0.25])
    """
    return apply("inverse", (q,), out)


@_dask.chunked(1)
def canonical(q, out=None) -> np.ndarray:
    """The sign of ``q`` with ``w > 0`` (where ``w = 0``, the first non-zero component > 0).

    ``q`` and ``−q`` are the same rotation; this picks one representative.
    """
    return _canonical("canonical", q, out)


def _canonical(function: str, q, out=None) -> np.ndarray:
    (array,), shape, dtype = prepare(function, "conjugate", (q,))
    check_finite(function, q=array)
    target = output(function, "conjugate", shape, dtype, out)
    leading = np.argmax(array != 0, axis=-1)
    first = np.take_along_axis(array, leading[..., None], axis=-1)
    np.copyto(target, np.where(first < 0, -array, array))
    return target


def identity(shape=(), dtype=np.float64) -> np.ndarray:
    """Identity quaternions ``(1, 0, 0, 0)`` of leading shape ``shape`` (an int or a tuple of
    ints, each ≥ 0) and float ``dtype``."""
    leading = (shape,) if isinstance(shape, (int, np.integer)) else shape
    if not (isinstance(leading, tuple) and all(
            isinstance(n, (int, np.integer)) and not isinstance(n, bool) and n >= 0 for n in leading)):
        raise ValueError(f"identity(): shape must be an int ≥ 0 or a tuple of them; got {shape!r}")
    try:
        dtype = np.dtype(dtype)
    except TypeError:
        dtype = None
    if dtype is None or dtype.kind != "f":
        raise ValueError(f"identity(): dtype must be a float dtype (float64, float32); got {dtype!r}")
    result = np.zeros(leading + (4,), dtype)
    result[..., 0] = 1
    return result


def from_axis_angle(axis, angle, out=None) -> np.ndarray:
    """``cos(β/2) + sin(β/2) a/‖a‖`` (slide 8); the axis is normalised, a zero axis is an error.

    Returns ``w ≥ 0`` for angles in [−π, π].
    """
    return apply("from_axis_angle", (axis, angle), out)


@_dask.chunked(1)
def to_axis_angle(q) -> tuple[np.ndarray, np.ndarray]:
    """``(axis (..., 3), angle (...))`` with the angle in [0, π] and a unit axis.

    ``q`` need not be unit, and may have any finite scale. The identity (no vector part)
    gives axis (1, 0, 0), angle 0.
    """
    q = _canonical("to_axis_angle", q)
    angle = apply("to_axis_angle", (q,), kernel="rotation_angle")
    axis = np.zeros(q.shape[:-1] + (3,), q.dtype)
    axis[..., 0] = 1
    turning = np.any(q[..., 1:] != 0, axis=-1)
    if np.any(turning):
        axis[turning] = apply("to_axis_angle", (q[turning],), kernel="rotation_axis")
    return axis, angle


def rotate(q, v, out=None) -> np.ndarray:
    """Rotate vectors ``v`` (..., 3) by ``q`` (..., 4): the vector part of ``q (0, v) q⁻¹``.

    Any non-zero ``q`` is a rotation (the formula divides by ‖q‖²); zero is an error.
    """
    return apply("rotate", (q, v), out)


def to_matrix(q, out=None) -> np.ndarray:
    """Rotation matrices (..., 3, 3) with ``to_matrix(q) @ v == rotate(q, v)``.

    Slide 12's matrix divided by ‖q‖² (as tf does), so any non-zero ``q`` gives a rotation.
    """
    return apply("to_matrix", (q,), out)


@_dask.chunked(2)
def from_matrix(m, out=None) -> np.ndarray:
    """Unit quaternions (w ≥ 0) of rotation matrices (..., 3, 3), by Shepperd's method.

    Branches on the largest of ``4w², 4x², 4y², 4z²`` (derived from the matrix), so it is
    accurate at 180° turns. ``m`` must be a rotation: every entry of ``mᵀm − I`` and
    ``det m − 1`` within ``tolerances.ROTATION_TOLERANCE`` (1e-6), else ValueError. The
    branch is normalised, so the result is unit (to rounding) for every accepted ``m``.
    """
    (matrices,), shape, dtype = prepare("from_matrix", "orthogonality_residual", (m,))
    residual = run("from_matrix", "orthogonality_residual", [matrices], shape,
                   output("from_matrix", "orthogonality_residual", shape, dtype, None))
    determinant = run("from_matrix", "determinant", [matrices], shape,
                      output("from_matrix", "determinant", shape, dtype, None))
    bad = (np.abs(residual).max(axis=(-2, -1), initial=0) > tolerances.ROTATION_TOLERANCE) | ~(
        np.abs(determinant - 1) <= tolerances.ROTATION_TOLERANCE
    )
    if np.any(bad):
        index = tuple(int(i) for i in np.argwhere(bad)[0]) if bad.ndim else ()
        raise BadEntryError("from_matrix", "m", f"must be a rotation matrix (mᵀm = I and det m = 1 within "
                            f"{tolerances.ROTATION_TOLERANCE:g})", index,
                            "not" if index else np.asarray(m).tolist())
    squares = run("from_matrix", "four_squares", [matrices], shape,
                  output("from_matrix", "four_squares", shape, dtype, None))
    branch = np.argmax(squares, axis=-1)
    result = np.empty(shape + (4,), dtype)
    for index, part in enumerate("wxyz"):
        chosen = branch == index
        if np.any(chosen):
            result[chosen] = apply("from_matrix", (matrices[chosen],), kernel=f"from_matrix_{part}")
    return _canonical("from_matrix", apply("from_matrix", (result,), kernel="normalize"), out=out)


def from_rpy(roll, pitch=None, yaw=None, out=None) -> np.ndarray:
    """Quaternions ``q_z(yaw) q_y(pitch) q_x(roll)`` (slide 13's formula and its sign), radians.

    Takes three arrays, or one array of shape (..., 3) holding (roll, pitch, yaw), so that
    ``from_rpy(to_rpy(q))`` round-trips a batch.
    """
    if pitch is None and yaw is None:
        angles = roll if _dask.found((roll,)) else np.asarray(roll)
        if angles.shape[-1:] != (3,):
            raise ValueError(
                "from_rpy(): a single argument must have shape (..., 3), (roll, pitch, yaw); "
                f"got {angles.shape}"
            )
        roll, pitch, yaw = angles[..., 0], angles[..., 1], angles[..., 2]
    elif pitch is None or yaw is None:
        raise ValueError("from_rpy(): give roll, pitch and yaw, or one array of shape (..., 3)")
    return apply("from_rpy", (roll, pitch, yaw), out)


@_dask.chunked(1)
def to_rpy(q, out=None) -> np.ndarray:
    """``(roll, pitch, yaw)`` (..., 3) with ``from_rpy(to_rpy(q))`` the same rotation as ``q``.

    Roll and yaw in (−π, π], pitch in [−π/2, π/2]. Uses the half-angle sums
    ``roll ± yaw``, accurate right up to gimbal lock; at pitch = ±90° (within
    ``tolerances.GIMBAL_TOLERANCE``) yaw is 0 and roll takes the whole turn.
    """
    (array,), shape, dtype = prepare("to_rpy", "to_rpy_regular", (q,))
    target = output("to_rpy", "to_rpy_regular", shape, dtype, out)
    flip = array[..., 0] < 0  # −q is the same rotation; with w ≥ 0 roll ± yaw need less wrapping
    if np.any(flip):
        array = np.where(flip[..., None], -array, array)
    run("to_rpy", "to_rpy_regular", [array], shape, target)
    lock = run("to_rpy", "lock_terms", [array], shape,
               output("to_rpy", "lock_terms", shape, dtype, None))
    for column, kernel in ((0, "gimbal_north"), (1, "gimbal_south")):
        locked = lock[..., column] < tolerances.GIMBAL_TOLERANCE
        if np.any(locked):
            target[locked] = apply("to_rpy", (array[locked],), kernel=kernel)
    for column in (0, 2):  # angles wrap: (φ + 2π) is the same turn as φ
        angle = target[..., column]
        angle[angle > np.pi] -= 2 * np.pi
        angle[angle <= -np.pi] += 2 * np.pi
    return target


@_dask.chunked(1, 1, 0)
def slerp(q0, q1, t, out=None) -> np.ndarray:
    """Spherical linear interpolation along the shortest path from ``q0`` (t=0) to ``q1`` (t=1).

    Inputs are normalised; where ``q0 · q1 < 0``, ``−q1`` is used (same rotation, shorter
    way). Below ``tolerances.SLERP_LINEAR_BELOW`` radians apart, interpolates linearly and
    normalises.
    """
    q0 = apply("slerp", (q0,), kernel="normalize", names=("q0",))
    q1 = apply("slerp", (q1,), kernel="normalize", names=("q1",))
    t = np.asarray(t, dtype=np.result_type(q0.dtype, np.float32))
    check_finite("slerp", t=t)
    dot = apply("slerp", (q0, q1), kernel="dot")
    q1 = np.where((dot < 0)[..., None], -q1, q1)
    omega = apply("slerp", (q0, q1), kernel="slerp_angle")
    small = omega < tolerances.SLERP_LINEAR_BELOW
    safe_omega = np.where(small, 1.0, omega)
    result = apply("slerp", (q0, q1, t, safe_omega), kernel="slerp_formula")
    if np.any(small):
        linear = apply("slerp", (apply("slerp", (q0, q1, t), kernel="slerp_small_angle"),),
                       kernel="normalize")
        result = np.where(np.broadcast_to(small, result.shape[:-1])[..., None], linear, result)
    if out is None:
        return result
    return _store("slerp", result, out)


def _store(function: str, result: np.ndarray, out) -> np.ndarray:
    target = output(function, "conjugate", result.shape[:-1], result.dtype, out)
    np.copyto(target, result)
    return target


@_dask.chunked(1)
def to_xyzw(q) -> np.ndarray:
    """``(w, x, y, z)`` → ``(x, y, z, w)``, the order of tf, scipy and geometry_msgs."""
    (array,), _, _ = prepare("to_xyzw", "conjugate", (q,))
    check_finite("to_xyzw", q=array)
    return np.roll(array, -1, axis=-1)


@_dask.chunked(1)
def from_xyzw(q) -> np.ndarray:
    """``(x, y, z, w)`` → ``(w, x, y, z)``."""
    (array,), _, _ = prepare("from_xyzw", "conjugate", (q,))
    check_finite("from_xyzw", q=array)
    return np.roll(array, 1, axis=-1)
