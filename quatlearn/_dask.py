"""Dask arrays in the batched API: one kernel call per chunk, computed lazily.

Any batched function given a Dask array (as any argument; NumPy arrays and lists may be
mixed in and broadcast against it) returns a lazy Dask array — a tuple of them for
``to_axis_angle`` — without computing anything. Conventions:

- chunks along the leading (batch) axes are kept: one chunk is one call of the NumPy
  function, so one kernel call; arguments chunked differently are aligned by Dask
  (``unify_chunks``: the common refinement of their chunk boundaries);
- the component axes (the last one, the last two for matrices) are never split: an
  argument chunked along them is rechunked to one chunk there first, which merges at most
  a few numbers per row — cheap and always correct, so it is done rather than refused;
- ``out=`` is refused (ValueError): the result is lazy, store it with ``dask.array.store``
  or ``compute()`` it;
- shape errors are raised at once; inf, NaN, zeros (and motion's time steps ≤ 0) are found
  when a chunk is computed, as the :class:`~quatlearn.errors.BadEntryError` the NumPy call
  on the whole array gives: the index counts in the whole argument (``q[1000017]``, not
  the chunk's ``q[17]``; a NumPy argument broadcast against Dask ones keeps its own
  index). Where several entries are bad, the first chunk to fail names one of them, not
  necessarily the first. An error that cannot be placed so (chunks of unknown size, a
  name that is no argument of the call, any other ValueError) keeps its message and gets
  a note (``add_note``; on Python 3.10, which prints no notes, the ``__notes__`` list
  only) naming the block and where it starts: an index in that message counts within
  the block. Warnings are not moved:
  ``omega_to_rpy_rates``' gimbal-lock warning names its first index within the chunk.

Dask is imported only when an argument already is a Dask array (:func:`found` looks in
``sys.modules``), so ``import quatlearn`` and every NumPy call stay free of it. Install
it with ``pip install quatlearn[dask]``.

Hooks: :mod:`quatlearn._batched` hands any call with a Dask argument here from its
general path (the NumPy short path never looks); functions made of several steps are
wrapped whole with :func:`chunked` — one line each::

    @chunked(1, 1, 0)       # q1, q2: one component axis each; dt: numbers
    def angular_velocity(q1, q2, dt, frame="body", out=None): ...

(other arguments, such as ``frame``, reach every chunk unchanged). The wrapped function
must accept zero rows: it is called once on them to learn the result's shapes and dtypes.
"""

from __future__ import annotations

import functools
import inspect
import itertools
import math
import operator
import sys
from collections.abc import Callable, Iterable

import numpy as np

from .errors import BadEntryError


def found(values: Iterable) -> bool:
    """Whether any of ``values`` is a Dask array (False without importing dask)."""
    array = sys.modules.get("dask.array")
    if array is None:  # nothing can be a Dask array before dask.array is imported
        return False
    return any(isinstance(value, array.Array) for value in values)


def _components(value, core: int) -> tuple[int, ...]:
    return tuple(value.shape[max(value.ndim - core, 0):]) if core else ()


def _as_dask_operand(function: str, name: str, value, core: int):
    """A Dask array as it is but rechunked whole along its component axes; anything else
    as a NumPy array of real numbers. Component shapes are checked against the generated
    signature table where it knows ``name``."""
    import dask.array as da

    from ._generated.signatures import ARGUMENTS

    if isinstance(value, da.Array):
        split = {axis: -1 for axis in range(max(value.ndim - core, 0), value.ndim)
                 if len(value.chunks[axis]) > 1}
        value = value.rechunk(split) if split else value
    else:
        value = np.asarray(value)
    if value.dtype.kind not in "fiu":
        raise ValueError(f"{function}(): {name} must hold real numbers; got dtype {value.dtype}")
    known = ARGUMENTS.get(name)
    if known is not None and len(known[1]) == core and (
            value.ndim < core or _components(value, core) != known[1]):
        raise ValueError(f"{function}(): {name} must have shape {known[3]}; got {value.shape}")
    return value


def map_chunks(function: str, compute: Callable, names: tuple[str, ...], arguments: tuple,
               cores: tuple[int, ...], out=None):
    """``compute`` (the NumPy function, picklable) once per chunk of ``arguments``.

    ``names`` name the arguments in messages; ``cores[k]``: how many trailing axes of
    argument ``k`` are components (0 for numbers, 1 for quaternions and vectors, 2 for
    matrices). Returns a Dask array, or a tuple of them when ``compute`` returns a tuple.
    """
    if out is not None:
        raise ValueError(
            f"{function}(): out= cannot be used with Dask arrays; the result is a lazy Dask "
            "array (write it with dask.array.store, or compute() it)"
        )
    arrays = [_as_dask_operand(function, name, value, core)
              for name, value, core in zip(names, arguments, cores)]
    leading = [a.shape[: max(a.ndim - core, 0)] for a, core in zip(arrays, cores)]
    if not any(math.isnan(n) for shape in leading for n in shape):  # unknown chunk sizes
        try:
            np.broadcast_shapes(*leading)
        except ValueError:
            described = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
            raise ValueError(f"{function}(): shapes do not broadcast: {described}") from None
    # zero rows of each argument: the result's component shapes and dtypes, at no cost
    result = compute(*[np.zeros((0,) + _components(a, core), a.dtype)
                       for a, core in zip(arrays, cores)])
    results = result if isinstance(result, tuple) else (result,)
    return _blockwise(compute, names, arrays, cores, results, isinstance(result, tuple))


def _blockwise(compute: Callable, names: tuple[str, ...], arrays: list, cores: tuple[int, ...],
               results: tuple, several: bool):
    """The Dask graph: one ``compute`` task per block of the broadcast leading axes.

    Leading axes are aligned from the right (NumPy broadcasting) and chunked alike
    (``unify_chunks``: the common refinement of the arguments' chunk boundaries; NumPy
    operands are cut to match). Component axes, one block each, share index names
    (``k0``, ``k1``) with the result's, so that where the result keeps them the blocks are
    passed as they are and Dask fuses the task with the ones before and after it; where
    the result has fewer (``norm``, a tuple) they are contracted, passed as lists without
    Dask's concatenating copy (``concatenate=False``), which :class:`Chunks` unwraps.
    ``results``: zero-row results of ``compute``, for the output shapes and dtypes. Each
    task also gets its block's index over the leading axes (:class:`Located` turns it into
    offsets for error messages).
    """
    import dask.array as da
    from dask.array.core import unify_chunks
    from dask.layers import ArrayBlockIdDep

    depth = max(a.ndim - core for a, core in zip(arrays, cores))
    leading = tuple(f"l{axis}" for axis in range(depth))
    pairs, distinct = [], []
    for k, (a, core) in enumerate(zip(arrays, cores)):
        a = da.asarray(a)
        pairs.append((a, leading[depth - (a.ndim - core):]))
        distinct += [a, pairs[-1][1] + tuple(f"c{k}_{j}" for j in range(core))]
    common, aligned = unify_chunks(*distinct)
    inputs = []
    for a, (_, index) in zip(aligned, pairs):
        inputs += [a, index + tuple(f"k{j}" for j in range(a.ndim - len(index)))]
    given = {f"k{j}" for core in cores for j in range(core)}
    name = f"{compute.__name__}-{da.core.tokenize(compute, names, *inputs)}"
    chunks = tuple(common[axis] for axis in leading)
    # argument k's leading axis i is the result's axis `depth - m + i` (m: its leading axes)
    # unless it has length 1 there, broadcast: then its index stays put (None)
    axes = tuple(
        tuple(None if a.shape[i] == 1 else depth - (a.ndim - core) + i for i in range(a.ndim - core))
        for a, core in zip(aligned, cores))
    located = Located(compute, names, chunks, axes)
    inputs = [ArrayBlockIdDep(chunks), leading] + inputs
    if several:
        tuples = da.blockwise(located, leading, *inputs, concatenate=False, dtype=object,
                              meta=np.empty((0,) * depth, object), align_arrays=False,
                              name=name)
        return tuple(
            tuples.map_blocks(operator.getitem, k, dtype=r.dtype,
                              chunks=tuples.chunks + tuple((n,) for n in r.shape[1:]),
                              new_axis=list(range(depth, depth + r.ndim - 1)),
                              meta=np.empty((0,) * (depth + r.ndim - 1), r.dtype))
            for k, r in enumerate(results))
    (r,) = results
    components = {f"k{j}": n for j, n in enumerate(r.shape[1:])}
    return da.blockwise(
        located, leading + tuple(components), *inputs, name=name, dtype=r.dtype,
        meta=np.empty((0,) * (depth + r.ndim - 1), r.dtype), align_arrays=False,
        concatenate=not given - set(components),  # a contracted axis: blocks as lists
        new_axes={k: n for k, n in components.items() if k not in given},
        adjust_chunks={k: n for k, n in components.items() if k in given},
    )


class Chunks:
    """``function`` called once per chunk, picklable (for workers in other processes)."""

    def __init__(self, function: Callable, name: str | None = None):
        self.function = function
        self.__name__ = name or function.__name__  # Dask names its tasks after it

    def __call__(self, *blocks):
        chunks = []
        for block in blocks:
            while isinstance(block, list):  # one block per component axis (see _blockwise)
                (block,) = block
            chunks.append(block)
        return self.function(*chunks)


class Located:
    """``compute`` on one block, given first the block's index over the result's leading
    axes; a :class:`~quatlearn.errors.BadEntryError` from it is raised again at the index
    in the whole argument it names.

    ``names``: the arguments' names, in order; ``chunks``: the result's leading chunks;
    ``axes[k][i]``: the result's axis that argument ``k``'s leading axis ``i`` runs along,
    None where it is broadcast (length 1: its index there is always 0). Picklable.
    """

    def __init__(self, compute: Callable, names: tuple[str, ...], chunks: tuple[tuple, ...],
                 axes: tuple[tuple[int | None, ...], ...]):
        self.compute, self.names, self.axes = compute, names, axes
        self.starts = tuple(tuple(itertools.accumulate(sizes[:-1], initial=0)) for sizes in chunks)
        self.__name__ = compute.__name__

    def __call__(self, block: tuple[int, ...], *blocks):
        try:
            return self.compute(*blocks)
        except BadEntryError as error:
            offset = self._offset(error, block)
            if offset is None:
                self._note(error, block)
                raise
            raise error.moved(offset) from None
        except ValueError as error:  # one whose index (if any) the chunk alone knows
            self._note(error, block)
            raise

    def _offset(self, error: BadEntryError, block: tuple[int, ...]) -> tuple[int, ...] | None:
        """Where the part in ``block`` of the argument ``error`` names starts in the whole
        argument; None where that is unknown: a name that is no argument of this call (a
        function built on another names the other's), an index over other axes than the
        argument's leading ones, chunks of unknown size."""
        if error.name not in self.names:
            return None
        axes = self.axes[self.names.index(error.name)]
        if len(axes) != len(error.index):
            return None
        offset = tuple(0 if axis is None else self.starts[axis][block[axis]] for axis in axes)
        return None if any(math.isnan(start) for start in offset) else tuple(map(int, offset))

    def _note(self, error: ValueError, block: tuple[int, ...]) -> None:
        starts = [start[b] for start, b in zip(self.starts, block)]
        where = ("its chunk sizes are unknown" if any(math.isnan(s) for s in starts)
                 else f"it starts at [{', '.join(str(int(s)) for s in starts)}] of the leading axes")
        note = f"raised by Dask block {block} ({where}): an index in the message counts within that block"
        if hasattr(error, "add_note"):
            error.add_note(note)
        else:  # Python 3.10: the same __notes__ list (which its tracebacks do not print)
            error.__notes__ = [*getattr(error, "__notes__", []), note]


class Kernel(Chunks):
    """``apply(function, chunks, kernel=kernel, names=names)`` once per chunk."""

    def __init__(self, function: str, kernel: str, names: tuple[str, ...] | None):
        super().__init__(functools.partial(_apply, function, kernel=kernel, names=names),
                         f"{function}" if kernel == function else f"{function}-{kernel}")


def _apply(function: str, *chunks, kernel: str, names):
    from ._batched import apply

    return apply(function, chunks, kernel=kernel, names=names)


def chunked(*cores: int) -> Callable:
    """Decorate a NumPy function of several steps so that Dask arguments are mapped over
    chunks of it (``cores`` as for :func:`map_chunks`, one per leading parameter, in
    order; an ``out`` argument is refused with them; any other parameter, such as a frame
    name, is passed to every chunk unchanged). Without a Dask argument the call goes
    straight through. Only for functions whose rows are independent: a scan along the
    batch axis (``integrate``'s time axis) cannot be cut into chunks."""

    def decorate(function: Callable) -> Callable:
        signature = inspect.signature(function)
        names = tuple(signature.parameters)[: len(cores)]

        @functools.wraps(function)
        def wrapper(*arguments, **keywords):
            if not (found(arguments) or (keywords and found(keywords.values()))):
                return function(*arguments, **keywords)
            given = dict(signature.bind(*arguments, **keywords).arguments)
            values = tuple(given.pop(name) for name in names)
            out = given.pop("out", None)
            # the other arguments (a frame name, a method...) go to every chunk as they are
            compute = functools.partial(wrapper, **given) if given else wrapper
            return map_chunks(function.__name__, Chunks(compute, function.__name__), names,
                              values, cores, out)

        return wrapper

    return decorate
