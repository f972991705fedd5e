"""Shape checks, broadcasting, allocation and backend dispatch for the batched API.

:func:`apply` runs one generated function over arrays: it checks every argument's
last axis against the generated signature, broadcasts the leading axes, picks the
dtype (float32 stays float32, everything else becomes float64), allocates ``out``
(or checks the caller's), and calls the NumPy or Numba kernel. A division by zero in
a kernel becomes a ValueError that names the argument and the first bad index.
"""

from __future__ import annotations

import numpy as np

from . import _backend
from ._generated.signatures import SIGNATURES

#: how each argument is described in error messages: (trailing shape, meaning)
_DESCRIPTION = {
    4: ("(..., 4)", "(w, x, y, z) order"),
    3: ("(..., 3)", "(x, y, z)"),
    9: ("(..., 3, 3)", "rotation matrices"),
    0: ("(...)", "numbers"),
}


def _as_array(function: str, name: str, value, size: int) -> np.ndarray:
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:  # ragged nested lists
        raise ValueError(f"{function}(): {name} must be an array of numbers; {error}") from None
    if array.dtype.kind not in "fiu":
        if array.dtype.kind == "b" or array.dtype == object or array.dtype.kind in "USV":
            raise ValueError(
                f"{function}(): {name} must hold real numbers; got dtype {array.dtype}"
            )
        raise ValueError(f"{function}(): {name} must hold real numbers; got {array.dtype}")
    trailing = {4: (4,), 3: (3,), 9: (3, 3), 0: ()}[size]
    if trailing and array.shape[-len(trailing) :] != trailing:
        shape, meaning = _DESCRIPTION[size]
        raise ValueError(
            f"{function}(): {name} must have shape {shape}, {meaning}; got {array.shape}"
        )
    return array


def _float_dtype(arrays: list[np.ndarray]) -> np.dtype:
    if all(a.dtype == np.float32 for a in arrays):
        return np.dtype(np.float32)
    return np.dtype(np.float64)


def _trailing(size: int) -> tuple[int, ...]:
    return {0: (), 9: (3, 3)}.get(size, (size,))


def prepare(function: str, kernel: str, arguments: tuple):
    """Checked arrays in the common float dtype, and their broadcast leading shape."""
    signature, _ = SIGNATURES[kernel]
    arrays = [
        _as_array(function, name, value, size) for (name, size), value in zip(signature, arguments)
    ]
    leading = [a.shape[: a.ndim - len(_trailing(size))] for (_, size), a in zip(signature, arrays)]
    try:
        shape = np.broadcast_shapes(*leading)
    except ValueError:
        described = ", ".join(f"{n} {a.shape}" for (n, _), a in zip(signature, arrays))
        raise ValueError(f"{function}(): shapes do not broadcast: {described}") from None
    dtype = _float_dtype(arrays)
    return [a.astype(dtype, copy=False) for a in arrays], shape, dtype


def output(function: str, kernel: str, shape: tuple[int, ...], dtype: np.dtype, out):
    """Allocate ``out`` or check the caller's: shape, dtype and writability."""
    expected = shape + tuple(SIGNATURES[kernel][1])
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


def _flat_view(array: np.ndarray, shape: tuple[int, ...]) -> np.ndarray | None:
    """``array`` reshaped without copying, or None where that needs a copy."""
    view = array.view()
    try:
        view.shape = shape
    except AttributeError:
        return None
    return view


def run(function: str, kernel: str, arrays: list[np.ndarray], shape: tuple[int, ...],
        out: np.ndarray) -> np.ndarray:
    """Evaluate generated ``kernel`` on checked arrays into ``out`` (shape ``shape + trailing``)."""
    signature, trailing = SIGNATURES[kernel]
    size = int(np.prod(trailing)) if trailing else 0
    numba = _backend.name() == "numba"
    n = int(np.prod(shape, dtype=np.int64))
    rows = (n, size) if size else (n,)
    flat_shape = rows if numba else shape + ((size,) if size else ())
    target = _flat_view(out, flat_shape)
    scratch = target is None or (numba and not target.flags.c_contiguous)
    if scratch:
        target = np.empty(flat_shape, out.dtype)
    try:
        if numba:
            if n:
                inputs = [_rows(a, size, shape) for (_, size), a in zip(signature, arrays)]
                _backend.numba_kernel(kernel, n >= _backend.PARALLEL_THRESHOLD)(*inputs, target)
        else:
            inputs = [
                a.reshape(a.shape[:-2] + (9,)) if size == 9 else a
                for (_, size), a in zip(signature, arrays)
            ]
            with np.errstate(divide="raise", invalid="raise"):
                getattr(_backend.numpy_kernels(), kernel)(*inputs, target)
    except (ZeroDivisionError, FloatingPointError):
        raise _zero_error(function, signature, arrays) from None
    if scratch:
        out[...] = target.reshape(out.shape)
    return out


def _rows(array: np.ndarray, size: int, shape: tuple[int, ...]) -> np.ndarray:
    """``array`` broadcast to ``shape`` and viewed as C-contiguous rows ``(n, size)`` or ``(n,)``."""
    full = shape + _trailing(size)
    if array.shape != full:
        array = np.broadcast_to(array, full)
    return np.ascontiguousarray(array.reshape((-1, size) if size else (-1,)))


def _zero_error(function: str, signature, arrays) -> ValueError:
    for (name, size), array in zip(signature, arrays):
        if size in (3, 4):
            zero = np.all(array == 0, axis=-1)
            if zero.ndim == 0 and zero:
                return ValueError(f"{function}(): {name} must be non-zero; got {array.tolist()}")
            if zero.ndim and zero.any():
                index = ", ".join(str(int(i)) for i in np.argwhere(zero)[0])
                return ValueError(f"{function}(): {name} must be non-zero; {name}[{index}] is zero")
    return ValueError(f"{function}(): division by zero (degenerate input)")


def apply(function: str, arguments: tuple, out=None, kernel: str | None = None) -> np.ndarray:
    """Check, broadcast, allocate and run: the whole path of one batched call.

    ``kernel`` is the generated function (default: the same name as ``function``, which
    is the public name used in error messages).
    """
    kernel = kernel or function
    arrays, shape, dtype = prepare(function, kernel, arguments)
    return run(function, kernel, arrays, shape, output(function, kernel, shape, dtype, out))
