"""Shape checks, broadcasting, allocation and backend dispatch for the batched API.

:func:`apply` runs one generated function over arrays: it checks every argument's
trailing shape against the generated signature, broadcasts the leading axes, picks the
dtype (float32 stays float32, everything else becomes float64), allocates ``out`` (or
checks the caller's), and calls the Numba or NumPy kernel. Argument shapes come from the
generated table ``quatlearn/_generated/signatures.py``.

Inf or NaN anywhere in an argument is a ValueError naming the function, the argument and
the first bad index; so is a zero quaternion where a division needs a non-zero one. The
Numba kernels find both inside their loop (they return the counts, see
``quatlearn.codegen.numba``), so a good call costs no extra pass; on the NumPy backend
each argument is checked with ``isfinite`` before the kernel runs.

The common case — float ndarrays of one dtype and equal leading shape, on numba — takes a
short path (see :func:`apply`): its checks run once per call shape and are remembered,
and the kernel is called through its compiled entry point, not numba's dispatcher. At
one quaternion the call then costs about twice the bare kernel call; at N ≈ 1000 the
kernel itself is most of it.

A Dask array argument is detected on the general path only (never on the short one) and
hands the call to :mod:`quatlearn._dask`, one kernel call per chunk.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import _backend, _dask
from ._generated.signatures import ARGUMENTS, SIGNATURES
from ._validate import kind
from .errors import BadEntryError

_FLOATS = (np.dtype(np.float64), np.dtype(np.float32))


def _trailing(name: str) -> tuple[int, ...]:
    return ARGUMENTS[name][1]


def as_array(function: str, name: str, value, table=ARGUMENTS) -> np.ndarray:
    """``value`` as a float array with the trailing shape ``name`` has, or a ValueError.

    ``table``: argument name → (components, trailing shape, noun, layout) as in the generated
    ``ARGUMENTS``, which serves the names ``table`` lacks (``quatlearn.motion`` passes its own);
    a name may carry an index or a time, ``omega[2]``, ``omega(0.5)`` (see ``_validate.kind``)."""
    if not (isinstance(value, np.ndarray) and value.dtype in _FLOATS):
        try:
            value = np.asarray(value)
        except (TypeError, ValueError) as error:  # ragged nested sequences
            raise ValueError(f"{function}(): {name} must be an array of numbers; {error}") from None
        if value.dtype.kind not in "fiu":
            raise ValueError(f"{function}(): {name} must hold real numbers; got dtype {value.dtype}")
        if value.dtype not in _FLOATS:
            value = value.astype(np.float64)
    row = kind(name, table)
    trailing = row[1]
    if trailing and value.shape[-len(trailing):] != trailing:
        raise ValueError(f"{function}(): {name} must have shape {row[3]}; got {value.shape}")
    return value


def prepare(function: str, kernel: str, arguments: tuple, names: tuple[str, ...] | None = None):
    """Checked float arrays of one dtype, and their broadcast leading shape.

    ``names``: the arguments' names in messages when the public function calls them
    otherwise than the kernel does (``q0`` for ``normalize``'s ``q``); same shapes.
    """
    signature = names or SIGNATURES[kernel][0]
    arrays = [as_array(function, name, value) for name, value in zip(signature, arguments)]
    leading = [a.shape[: a.ndim - len(_trailing(name))] for name, a in zip(signature, arrays)]
    shape = leading[0]
    if any(other != shape for other in leading[1:]):
        try:
            shape = np.broadcast_shapes(*leading)
        except ValueError:
            described = ", ".join(f"{n} {a.shape}" for n, a in zip(signature, arrays))
            raise ValueError(f"{function}(): shapes do not broadcast: {described}") from None
    if any(a.dtype != arrays[0].dtype for a in arrays[1:]):
        arrays = [a.astype(np.float64, copy=False) for a in arrays]
    return arrays, shape, arrays[0].dtype


def output(function: str, kernel: str | None, shape: tuple[int, ...], dtype: np.dtype, out):
    """Allocate ``out`` or check the caller's: shape, dtype and writability. The shape is
    ``shape`` plus ``kernel``'s output shape (``kernel=None``: ``shape`` is the whole shape)."""
    expected = shape + (SIGNATURES[kernel][1] if kernel else ())
    if out is None:
        return np.empty(expected, dtype)
    if not isinstance(out, np.ndarray) or out.shape != expected or out.dtype != dtype:
        got = f"{out.shape} {out.dtype}" if isinstance(out, np.ndarray) else type(out).__name__
        raise ValueError(
            f"{function}(): out must be an ndarray of shape {expected} and dtype {dtype}; got {got}"
        )
    if not out.flags.writeable:
        raise ValueError(f"{function}(): out must be writeable")
    return out


def _rows(array: np.ndarray, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """``array`` broadcast to ``shape`` as flat C-contiguous rows (what the numba kernels take)."""
    full = shape + _trailing(name)
    if array.shape != full:
        array = np.broadcast_to(array, full)
    return np.ascontiguousarray(array).reshape(-1)


if np.lib.NumpyVersion(np.__version__) >= "2.1.0":
    def _view(array: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        """``array`` reshaped without copying; a ValueError where that needs a copy."""
        return np.reshape(array, shape, copy=False)
else:  # NumPy < 2.1 has no reshape(copy=False); setting .shape (deprecated in 2.5) refuses copies
    def _view(array: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        view = array.view()
        view.shape = shape
        return view


def _flat(out: np.ndarray, shape: tuple[int, ...]) -> np.ndarray | None:
    """``out`` viewed with ``shape`` without copying (None where that needs a copy)."""
    if out.shape == shape:
        return out
    try:
        return _view(out, shape)
    except (AttributeError, ValueError):
        return None


def run(function: str, kernel: str, arrays: list[np.ndarray], shape: tuple[int, ...],
        out: np.ndarray, names: tuple[str, ...] | None = None) -> np.ndarray:
    """Evaluate generated ``kernel`` on checked arrays into ``out`` (shape ``shape + trailing``)."""
    signature, trailing = SIGNATURES[kernel]
    signature = names or signature
    size = math.prod(trailing) if trailing else 0
    numba = _backend.name() == "numba"
    n = math.prod(shape)
    flat_shape = (n * max(size, 1),) if numba else shape + ((size,) if size else ())
    target = _flat(out, flat_shape)
    scratch = target is None or (numba and not target.flags.c_contiguous)
    if scratch:
        target = np.empty(flat_shape, out.dtype)
    if numba:
        if n:
            inputs = [_rows(a, name, shape) for name, a in zip(signature, arrays)]
            counts = _backend.numba_kernel(kernel, n >= _backend.PARALLEL_THRESHOLD)(*inputs, target)
            _raise_for(function, signature, arrays, counts, target)
    else:
        check_finite(function, **dict(zip(signature, arrays)))
        inputs = [a.reshape(a.shape[:-2] + (9,)) if len(_trailing(name)) == 2 else a
                  for name, a in zip(signature, arrays)]
        _numpy_kernel(function, kernel, signature, arrays, inputs, target)
    if scratch:
        out[...] = target.reshape(out.shape)
    return out


def _numpy_kernel(function, kernel, signature, arrays, inputs, target) -> None:
    """The NumPy kernel on finite inputs: a division by zero is a zero argument's error; an
    invalid operation without a zero argument is an overflow of the true result (kept)."""
    evaluate = getattr(_backend.numpy_kernels(), kernel)
    try:
        with np.errstate(divide="raise", invalid="raise", over="ignore", under="ignore"):
            evaluate(*inputs, target)
    except FloatingPointError:
        error = _zero_error(function, signature, arrays)
        if error is not None:
            raise error from None
        with np.errstate(all="ignore"):
            evaluate(*inputs, target)


def _raise_for(function: str, signature, arrays, counts, target) -> None:
    """The error a Numba kernel's ``(nonfinite, zeros)`` counts stand for, if any."""
    nonfinite, zeros = counts
    if nonfinite:
        check_finite(function, **dict(zip(signature, arrays)))
    if zeros and not np.all(np.isfinite(target)):
        error = _zero_error(function, signature, arrays)
        if error is not None:
            raise error


def _first(bad: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(bad)[0])


def check_finite(function: str, table=ARGUMENTS, **arrays) -> None:
    """A :class:`BadEntryError` naming the first argument and index holding inf or NaN
    (arrays in order; ``table`` as for :func:`as_array`)."""
    for name, array in arrays.items():
        array = np.asarray(array)
        if array.dtype.kind != "f" or np.all(np.isfinite(array)):
            continue
        row = kind(name, table)
        trailing = len(row[1]) if row else 0
        bad = ~np.isfinite(array)
        if trailing:
            bad = bad.any(axis=tuple(range(-trailing, 0)))
        index = _first(bad) if bad.ndim else ()
        raise BadEntryError(function, name, "must be finite (no inf or NaN)", index, array[index].tolist())


def _zero_error(function: str, signature, arrays) -> BadEntryError | None:
    """The error for the first argument that is zero where a division needs it non-zero."""
    for name, array in zip(signature, arrays):
        if len(_trailing(name)) == 1:
            zero = np.all(array == 0, axis=-1)
            if zero.ndim == 0 and zero:
                return BadEntryError(function, name, "must be non-zero", (), array.tolist())
            if zero.ndim and zero.any():
                return BadEntryError(function, name, "must be non-zero", _first(zero), "zero")
    return None


_NDARRAY = np.ndarray
#: (kernel, names, shape and dtype of each argument) -> _Plan, or None where the call needs
#: the general path; filled on the first call of each shape, so a repeated call only looks up
_PLANS: dict[tuple, "_Plan | None"] = {}
_MAX_PLANS = 512


class _Plan(NamedTuple):
    """What a checked call shape needs: the compiled entry point, the result's shape and
    dtype, and the argument names for error messages."""

    entry: object
    shape: tuple[int, ...]
    dtype: np.dtype
    signature: tuple[str, ...]


def _entry_point(kernel: str, parallel: bool, dtype: np.dtype, arity: int):
    """The compiled function for 1-D C-contiguous ``dtype`` rows, called without numba's
    dispatcher (which would type every argument again on every call); the dispatcher
    itself where numba offers no entry point."""
    import numba

    dispatcher = _backend.numba_kernel(kernel, parallel)
    rows = numba.types.Array(numba.from_dtype(dtype), 1, "C")
    try:
        return dispatcher.compile((rows,) * (arity + 1))
    except (AttributeError, TypeError):  # pragma: no cover - a numba without Dispatcher.compile
        return dispatcher


def _plan(kernel: str, names, arrays: tuple) -> _Plan | None:
    """The plan for ``arrays`` (exact ndarrays), or None: broadcasting, mixed or non-float
    dtypes and wrong trailing shapes go the general path, which explains what is wrong."""
    signature, trailing = SIGNATURES[kernel]
    signature = names or signature
    dtype = arrays[0].dtype
    if dtype not in _FLOATS or len(arrays) != len(signature):
        return None
    leading = None
    for name, array in zip(signature, arrays):
        core = _trailing(name)
        shape = array.shape
        if array.dtype != dtype or array.ndim < len(core) or shape[array.ndim - len(core):] != core:
            return None
        if leading is None:
            leading = shape[: array.ndim - len(core)]
        elif shape[: array.ndim - len(core)] != leading:
            return None
    parallel = math.prod(leading) >= _backend.PARALLEL_THRESHOLD
    entry = _entry_point(kernel, parallel, np.dtype(dtype), len(arrays))
    return _Plan(entry, leading + trailing, np.dtype(dtype), signature)


def _new_plan(key: tuple, kernel: str, names, arguments: tuple) -> _Plan | None:
    """Check ``arguments`` once for their call shape and remember the plan under ``key``."""
    if len(_PLANS) >= _MAX_PLANS:  # a program sweeping through many sizes
        _PLANS.clear()
    exact = all(type(a) is _NDARRAY for a in arguments)  # no subclasses, no dask arrays
    plan = _PLANS[key] = _plan(kernel, names, arguments) if exact else None
    return plan


def apply(function: str, arguments: tuple, out=None, kernel: str | None = None,
          names: tuple[str, ...] | None = None) -> np.ndarray:
    """Check, broadcast, allocate and run: the whole path of one batched call.

    ``kernel`` is the generated function (default: the same name as ``function``, the
    public name that error messages use); ``names`` as for :func:`prepare`.

    Float ndarrays of one dtype and one leading shape on numba take a short path, inline
    here because at one quaternion every Python call counts: the shape and dtype checks
    ran on the first call of that shape (:data:`_PLANS`), so a repeated call costs a
    dictionary look-up, ``ravel`` (a view of C-contiguous arrays, a contiguous copy of any
    other) and the compiled kernel, which still counts inf, NaN and zeros on every call
    (:func:`_raise_for` explains them). Anything else takes the general path.
    """
    kernel = kernel or function
    if _backend.name() == "numba":
        count = len(arguments)
        try:  # the key, unrolled for up to three arguments
            if count == 1:
                (a,) = arguments
                key = (kernel, names, type(a), a.shape, a.dtype)
            elif count == 2:
                a, b = arguments
                key = (kernel, names, type(a), a.shape, a.dtype, type(b), b.shape, b.dtype)
            elif count == 3:
                a, b, c = arguments
                key = (kernel, names, type(a), a.shape, a.dtype, type(b), b.shape, b.dtype,
                       type(c), c.shape, c.dtype)
            else:
                key = (kernel, names, *[(type(a), a.shape, a.dtype) for a in arguments])
            plan = _PLANS[key]
        except (AttributeError, TypeError):  # not arrays (lists, numbers), unhashable shapes
            plan = None
        except KeyError:
            plan = _new_plan(key, kernel, names, arguments)
        if plan is not None and (out is None or (
                type(out) is _NDARRAY and out.shape == plan.shape and out.dtype == plan.dtype
                and out.flags.c_contiguous and out.flags.writeable)):
            if out is None:
                out = np.empty(plan.shape, plan.dtype)
            target = out.ravel()
            if count == 1:
                counts = plan.entry(a.ravel(), target)
            elif count == 2:
                counts = plan.entry(a.ravel(), b.ravel(), target)
            elif count == 3:
                counts = plan.entry(a.ravel(), b.ravel(), c.ravel(), target)
            else:
                counts = plan.entry(*[array.ravel() for array in arguments], target)
            if counts[0] or counts[1]:
                _raise_for(function, plan.signature, list(arguments), counts, target)
            return out
    if _dask.found(arguments):
        signature = names or SIGNATURES[kernel][0]
        cores = tuple(len(_trailing(name)) for name in signature)
        return _dask.map_chunks(function, _dask.Kernel(function, kernel, names), signature,
                                arguments, cores, out)
    arrays, shape, dtype = prepare(function, kernel, arguments, names)
    return run(function, kernel, arrays, shape, output(function, kernel, shape, dtype, out), names)
