"""Dask arrays in the batched API: lazy results equal to the NumPy path, chunk by chunk.

Conventions under test (``quatlearn._dask``): leading-axis chunks kept (one kernel call per
chunk), component axes rechunked whole, NumPy and list arguments broadcast against Dask
ones, ``out=`` refused, shape errors at once, inf/NaN/zero errors when computed, naming the
index in the whole argument as the NumPy call does, tuple results (``to_axis_angle``) as
tuples of Dask arrays; ``import quatlearn`` never imports dask.
"""

from __future__ import annotations

import math
import pickle
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quatlearn as ql
from quatlearn import _dask, motion, numeric
from quatlearn.errors import BadEntryError

da = pytest.importorskip("dask.array")
import dask  # noqa: E402

RNG = np.random.default_rng(20260417)
N = 23


def _unit(n: int) -> np.ndarray:
    q = RNG.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _inputs(n: int) -> dict[str, np.ndarray]:
    q = _unit(n)
    return {
        "p": _unit(n), "q": q, "q0": _unit(n), "q1": _unit(n), "t": RNG.uniform(0, 1, n),
        "v": RNG.standard_normal((n, 3)), "axis": RNG.standard_normal((n, 3)),
        "angle": RNG.uniform(-3, 3, n), "m": ql.to_matrix(q), "roll": RNG.uniform(-3, 3, n),
        "pitch": RNG.uniform(-1.5, 1.5, n), "yaw": RNG.uniform(-3, 3, n),
        "r": RNG.uniform(-2, 2, (n, 3)), "dt": RNG.uniform(0.01, 1, n),
        "rpy": RNG.uniform(-1.5, 1.5, (n, 3)), "rates": RNG.standard_normal((n, 3)),
    }


#: every public numeric function with arrays -> its argument names
CALLS = {
    "multiply": ("p", "q"), "conjugate": ("q",), "norm": ("q",), "normalize": ("q",),
    "inverse": ("q",), "canonical": ("q",), "from_axis_angle": ("axis", "angle"),
    "to_axis_angle": ("q",), "rotate": ("q", "v"), "to_matrix": ("q",), "from_matrix": ("m",),
    "from_rpy": ("roll", "pitch", "yaw"), "to_rpy": ("q",), "slerp": ("q0", "q1", "t"),
    "to_xyzw": ("q",), "from_xyzw": ("q",),
    "exp": ("q",), "log": ("q",), "from_rotvec": ("r",), "to_rotvec": ("q",),
    "angular_velocity": ("q0", "q1", "dt"), "rpy_rates_to_omega": ("rpy", "rates"),
    "omega_to_rpy_rates": ("rpy", "rates"),
}


def test_every_public_array_function_is_covered():
    """Every batched function but identity (no array argument) and integrate (a scan along
    time, not chunk by chunk)."""
    functions = {name for name in motion.__all__ if callable(getattr(motion, name))}
    assert set(CALLS) == (set(numeric.__all__) | functions) - {"identity", "integrate"}


def _same(lazy, eager) -> None:
    """``lazy`` is a Dask array (or tuple of them) with ``eager``'s shape and dtype, and
    computes to ``eager`` exactly (the same kernels run on the same rows)."""
    if isinstance(eager, tuple):
        assert isinstance(lazy, tuple) and len(lazy) == len(eager)
        for part, want in zip(lazy, eager):
            _same(part, want)
        return
    assert isinstance(lazy, da.Array)
    assert (lazy.shape, lazy.dtype) == (eager.shape, eager.dtype)
    got = lazy.compute(scheduler="sync")
    assert got.dtype == eager.dtype
    np.testing.assert_array_equal(got, eager)


@pytest.mark.parametrize("chunk", [1, 5, N])
@pytest.mark.parametrize("function", CALLS)
def test_results_equal_the_numpy_path(function, chunk):
    values = _inputs(N)
    arguments = [values[name] for name in CALLS[function]]
    lazy = getattr(ql, function)(*[da.from_array(a, chunks=chunk) for a in arguments])
    _same(lazy, getattr(ql, function)(*arguments))


@pytest.mark.parametrize("function", CALLS)
def test_numpy_and_dask_arguments_mix(function):
    values = _inputs(N)
    arguments = [values[name] for name in CALLS[function]]
    mixed = [da.from_array(a, chunks=4) if k == 0 else a for k, a in enumerate(arguments)]
    lazy = getattr(ql, function)(*mixed)
    _same(lazy, getattr(ql, function)(*arguments))
    first = lazy[0] if isinstance(lazy, tuple) else lazy
    assert first.chunks[0] == (4,) * 5 + (3,), "the Dask argument's chunks are kept"


@pytest.mark.parametrize("function", CALLS)
def test_float32_stays_float32(function):
    values = _inputs(N)
    arguments = [values[name].astype(np.float32) for name in CALLS[function]]
    if function == "from_matrix":  # float32 rounding: orthogonal within 1e-6 still
        arguments = [ql.to_matrix(values["q"].astype(np.float32))]
    lazy = getattr(ql, function)(*[da.from_array(a, chunks=7) for a in arguments])
    eager = getattr(ql, function)(*arguments)
    assert all(r.dtype == np.float32 for r in (eager if isinstance(eager, tuple) else (eager,)))
    _same(lazy, eager)


def test_leading_axes_broadcast_across_differently_chunked_arrays():
    p, q = _unit(30).reshape(5, 6, 4)[:, :1], _unit(6).reshape(1, 6, 4)
    lazy = ql.multiply(da.from_array(p, chunks=(2, 1, 4)), da.from_array(q, chunks=(1, 4, 4)))
    assert lazy.chunks == ((2, 2, 1), (4, 2), (4,))
    _same(lazy, ql.multiply(p, q))
    one = [1.0, 0.0, 0.0, 0.0]  # a list, broadcast against every row
    _same(ql.rotate(da.from_array(p, chunks=2), [1.0, 2.0, 3.0]), ql.rotate(p, [1.0, 2.0, 3.0]))
    _same(ql.multiply(one, da.from_array(q, chunks=3)), ql.multiply(one, q))


def test_differently_chunked_arguments_meet_at_the_common_refinement():
    p, q = _unit(10), _unit(10)
    lazy = ql.multiply(da.from_array(p, chunks=5), da.from_array(q, chunks=3))
    assert lazy.chunks == ((3, 2, 1, 3, 1), (4,))
    _same(lazy, ql.multiply(p, q))


def test_component_axes_are_rechunked_whole_and_leading_chunks_kept():
    q, m = _unit(12), ql.to_matrix(_unit(12))
    lazy = ql.normalize(da.from_array(q, chunks=(5, 2)))
    assert lazy.chunks == ((5, 5, 2), (4,))
    _same(lazy, ql.normalize(q))
    lazy = ql.from_matrix(da.from_array(m, chunks=(4, 1, 2)))
    assert lazy.chunks == ((4, 4, 4), (4,))
    _same(lazy, ql.from_matrix(m))
    assert ql.to_matrix(da.from_array(q, chunks=(6, 1))).chunks == ((6, 6), (3,), (3,))


def test_one_chunk_is_one_kernel_call(monkeypatch):
    from quatlearn import _batched

    rows, apply = [], _batched.apply

    def counting(function, arguments, *rest, **options):
        rows.append(arguments[0].shape[0])
        return apply(function, arguments, *rest, **options)

    lazy = ql.normalize(da.from_array(_unit(40), chunks=(10, 4)))
    monkeypatch.setattr(_batched, "apply", counting)
    lazy.compute(scheduler="sync")
    assert rows == [10, 10, 10, 10]


def test_nothing_is_computed_until_asked():
    def refuse(block):
        raise AssertionError("computed too early")

    q = da.from_array(_unit(8), chunks=4).map_blocks(refuse, dtype=float)
    lazy = ql.rotate(q, np.ones(3))
    assert isinstance(lazy, da.Array) and lazy.shape == (8, 3)
    axis, angle = ql.to_axis_angle(q)
    assert (axis.shape, angle.shape) == ((8, 3), (8,))


@pytest.mark.parametrize("function", ["multiply", "canonical", "slerp", "to_rpy"])
def test_out_is_refused_with_dask_arguments(function):
    values = _inputs(4)
    arguments = [da.from_array(values[name]) for name in CALLS[function]]
    with pytest.raises(ValueError, match=rf"^{function}\(\): out= cannot be used with Dask arrays"):
        getattr(ql, function)(*arguments, out=np.empty((4, 4)))


def test_shape_errors_are_raised_at_once():
    with pytest.raises(ValueError, match=r"^rotate\(\): v must have shape \(\.\.\., 3\).*got \(6, 4\)"):
        ql.rotate(da.ones((6, 4)), da.ones((6, 4)))
    with pytest.raises(ValueError, match=r"^multiply\(\): shapes do not broadcast: p \(6, 4\), q \(5, 4\)"):
        ql.multiply(da.ones((6, 4)), np.ones((5, 4)))
    with pytest.raises(ValueError, match=r"^norm\(\): q must hold real numbers; got dtype <U1"):
        ql.norm(da.from_array(np.array([["a"] * 4])))


@pytest.mark.parametrize("function", ["multiply", "normalize", "rotate", "to_rpy", "from_rpy"])
def test_inf_and_nan_are_refused_when_computed(function):
    values = _inputs(12)
    arguments = [values[name] for name in CALLS[function]]
    arguments[0][9] = np.nan  # row 9: row 1 of the third chunk of 4
    name = CALLS[function][0]
    lazy = getattr(ql, function)(*[da.from_array(a, chunks=4) for a in arguments])
    with pytest.raises(ValueError, match=rf"^{function}\(\): {name} must be finite \(no inf or NaN\); "
                                         rf"{name}\[9\] is (nan|\[nan, .*\])$"):
        lazy.compute(scheduler="sync")


def test_the_index_counts_in_the_whole_array_not_the_chunk():
    q = _unit(30_000)
    q[10_017] = [np.nan, 0.0, 0.0, 0.0]
    lazy = ql.multiply(_unit(1), da.from_array(q, chunks=(1000, 4)))
    with pytest.raises(BadEntryError) as raised:
        lazy.compute(scheduler="threads")
    assert str(raised.value) == "multiply(): q must be finite (no inf or NaN); q[10017] is [nan, 0.0, 0.0, 0.0]"
    assert (raised.value.function, raised.value.name, raised.value.index) == ("multiply", "q", (10017,))
    assert not getattr(raised.value, "__notes__", None)


def _raised(call) -> ValueError:
    with pytest.raises(ValueError) as raised:
        call()
    return raised.value


def _same_error(function, arguments: list, chunks: list) -> None:
    """``function`` on ``arguments`` — Dask arrays where ``chunks`` gives their chunks, NumPy
    where None — raises, when computed, the very error of the NumPy call on them all."""
    want = _raised(lambda: function(*arguments))
    lazy = function(*[a if c is None else da.from_array(a, chunks=c) for a, c in zip(arguments, chunks)])
    got = _raised(lambda: dask.compute(*(lazy if isinstance(lazy, tuple) else (lazy,)), scheduler="sync"))
    assert isinstance(want, BadEntryError) and type(got) is type(want)
    assert str(got) == str(want)
    assert (got.name, got.index) == (want.name, want.index)
    assert not getattr(got, "__notes__", None)


@st.composite
def _layouts(draw, most: int = 5):
    """A leading shape of 1-3 axes, a chunking of it, and an index in it."""
    shape = tuple(draw(st.lists(st.integers(1, most), min_size=1, max_size=3)))
    chunks = tuple(draw(st.integers(1, n)) for n in shape)
    index = tuple(draw(st.integers(0, n - 1)) for n in shape)
    return shape, chunks, index


@st.composite
def _broadcast(draw, shape: tuple[int, ...]):
    """A leading shape that broadcasts to ``shape``: some of its last axes, some of them 1."""
    kept = shape[len(shape) - draw(st.integers(0, len(shape))):]
    return tuple(1 if draw(st.booleans()) else n for n in kept)


def _spoil(array: np.ndarray, index: tuple[int, ...], bad: str, component: int) -> None:
    """Make ``array[index]`` (a row, or a number where ``array`` has no component axis) bad."""
    if bad == "zero":
        array[index] = 0.0
    elif array.ndim > len(index):
        array[index + (component % array.shape[-1],)] = {"nan": np.nan, "inf": np.inf, "-inf": -np.inf}[bad]
    else:
        array[index] = {"nan": np.nan, "inf": np.inf, "-inf": -np.inf, "negative": -0.5}[bad]


@settings(max_examples=40, deadline=None)
@given(data=st.data(), layout=_layouts(), bad=st.sampled_from(["nan", "inf", "-inf"]),
       component=st.integers(0, 3), in_dask=st.booleans())
def test_a_bad_row_of_either_argument_of_multiply_is_named_in_the_whole_array(data, layout, bad,
                                                                                 component, in_dask):
    """``p`` Dask on 1-3 chunked leading axes, ``q`` NumPy broadcast against it (its index
    is its own): the bad row in either is named as the NumPy call names it."""
    shape, chunks, index = layout
    narrow = data.draw(_broadcast(shape))
    p, q = _unit(math.prod(shape)).reshape(shape + (4,)), _unit(math.prod(narrow)).reshape(narrow + (4,))
    if in_dask:
        _spoil(p, index, bad, component)
    else:
        _spoil(q, tuple(i % n for i, n in zip(index[len(shape) - len(narrow):], narrow)), bad, component)
    split = data.draw(st.integers(1, 4))  # the component axis may be chunked too
    _same_error(ql.multiply, [p, q], [chunks + (split,), None])


@settings(max_examples=40, deadline=None)
@given(layout=_layouts(), bad=st.sampled_from(["nan", "inf", "zero"]), component=st.integers(0, 3),
       function=st.sampled_from(["normalize", "inverse", "to_matrix", "to_rpy", "to_axis_angle",
                                 "log", "to_rotvec", "exp"]))
def test_a_bad_row_of_one_argument_is_named_in_the_whole_array(layout, bad, component, function):
    """inf and NaN everywhere, zero rows where a division needs them non-zero (a tuple
    result, ``to_axis_angle``, included)."""
    if bad == "zero" and function in ("to_axis_angle", "exp"):  # defined at zero
        bad = "nan"
    shape, chunks, index = layout
    q = _unit(math.prod(shape)).reshape(shape + (4,))
    _spoil(q, index, bad, component)
    _same_error(getattr(ql, function), [q], [chunks + (4,)])


@settings(max_examples=40, deadline=None)
@given(data=st.data(), layout=_layouts(), which=st.sampled_from(["q1", "q2", "dt"]),
       component=st.integers(0, 3))
def test_angular_velocity_names_the_bad_entry_of_any_argument_in_the_whole_array(data, layout, which,
                                                                                  component):
    """Three arguments: ``q1`` and ``q2`` Dask, chunked differently, ``dt`` NumPy broadcast
    against them; a NaN or zero quaternion, a NaN or non-positive time step."""
    shape, chunks, index = layout
    other = tuple(data.draw(st.integers(1, n)) for n in shape)
    narrow = data.draw(_broadcast(shape))
    q1, q2 = (_unit(math.prod(shape)).reshape(shape + (4,)) for _ in range(2))
    dt = RNG.uniform(0.1, 1.0, narrow)
    if which == "dt":
        at = tuple(i % n for i, n in zip(index[len(shape) - len(narrow):], narrow))
        _spoil(dt, at, data.draw(st.sampled_from(["nan", "inf", "zero", "negative"])), component)
    else:
        _spoil(q1 if which == "q1" else q2, index, data.draw(st.sampled_from(["nan", "zero"])), component)
    _same_error(motion.angular_velocity, [q1, q2, dt], [chunks + (4,), other + (4,), None])


def test_a_bad_time_step_in_a_dask_dt_is_named_in_the_whole_array():
    q1, q2, dt = _unit(20), _unit(20), RNG.uniform(0.1, 1.0, 20)
    dt[13] = -1.0
    _same_error(motion.angular_velocity, [q1, q2, dt], [None, 6, 4])
    dt[13], dt[3] = 1.0, np.nan  # a number argument: the Dask one, on its own
    _same_error(motion.angular_velocity, [q1, q2, dt], [None, None, 7])


def test_a_zero_row_of_a_dask_argument_without_leading_axes_is_named_as_numpy_names_it():
    _same_error(ql.normalize, [np.zeros(4)], [(2,)])
    _same_error(ql.multiply, [np.zeros((3, 4)) + np.nan, np.ones(4)], [None, (4,)])


def test_bad_entry_errors_pickle_with_their_parts():
    error = BadEntryError("log", "q", "must be non-zero", (2, 5), [0.0, 0.0, 0.0, 0.0])
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is BadEntryError and str(again) == str(error)
    assert str(again) == "log(): q must be non-zero; q[2, 5] is [0.0, 0.0, 0.0, 0.0]"
    assert str(again.moved((10, 0))) == "log(): q must be non-zero; q[12, 5] is [0.0, 0.0, 0.0, 0.0]"
    assert str(BadEntryError("norm", "q", "must be finite", (), [np.nan] * 4)) == \
        "norm(): q must be finite; got [nan, nan, nan, nan]"
    error.__notes__ = ["raised by Dask block (1,)"]  # what add_note makes (Python ≥ 3.11)
    assert pickle.loads(pickle.dumps(error)).__notes__ == ["raised by Dask block (1,)"]


def test_from_matrix_names_the_matrix_in_the_whole_array():
    m = ql.to_matrix(_unit(50))
    m[33, 0, 0] = 5.0
    got = _raised(lambda: ql.from_matrix(da.from_array(m, chunks=(10, 3, 3))).compute(scheduler="sync"))
    assert str(got) == str(_raised(lambda: ql.from_matrix(m)))
    assert str(got).endswith("m[33] is not") and not getattr(got, "__notes__", None)


@_dask.chunked(1)
def _refuses_row_three(x):
    """A function whose ValueError is no BadEntryError: its text cannot be moved."""
    if len(x) > 3:
        raise ValueError("row 3 of this block is refused")
    return ql.normalize(x)


def test_other_errors_from_a_chunk_keep_their_message_and_name_the_block():
    """A ValueError that is no BadEntryError cannot be moved: a note names the block and
    where it starts."""
    got = _raised(lambda: _refuses_row_three(da.from_array(_unit(50), chunks=(10, 4))).compute(scheduler="sync"))
    assert str(got) == "row 3 of this block is refused"
    assert got.__notes__[0].startswith("raised by Dask block (") and "it starts at [" in got.__notes__[0]
    assert got.__notes__[0].endswith("an index in the message counts within that block")


def test_chunks_of_unknown_size_leave_the_index_in_the_block_and_say_so():
    q = np.ones((30, 4))
    q[17] = 0.0
    x = da.from_array(q, chunks=10)
    unknown = x[x[:, 0] > -1]  # a boolean selection (keeping every row): Dask cannot know the chunk sizes
    got = _raised(lambda: ql.normalize(unknown).compute(scheduler="sync"))
    assert str(got) == "normalize(): q must be non-zero; q[7] is zero"
    assert got.__notes__ == ["raised by Dask block (1,) (its chunk sizes are unknown): an index in the "
                             "message counts within that block"]


@_dask.chunked(1)
def _squared(x):
    """A function built on another: its error names multiply's ``p``, not this ``x``."""
    return ql.multiply(x, x)


def test_an_error_naming_no_argument_of_the_chunked_function_is_left_in_the_block():
    x = _unit(12)
    x[8, 1] = np.inf
    got = _raised(lambda: _squared(da.from_array(x, chunks=5)).compute(scheduler="sync"))
    assert str(got) == "multiply(): p must be finite (no inf or NaN); p[3] is " + str(x[8].tolist())
    assert got.__notes__ == ["raised by Dask block (1,) (it starts at [5] of the leading axes): an index "
                             "in the message counts within that block"]


def test_the_numpy_backend_computes_the_same_chunks(monkeypatch):
    from quatlearn import _backend

    q, v = _unit(9), RNG.standard_normal((9, 3))
    want = ql.rotate(q, v)
    monkeypatch.setattr(_backend, "name", lambda: "numpy")
    got = ql.rotate(da.from_array(q, chunks=4), da.from_array(v, chunks=2)).compute(scheduler="sync")
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-15)


@settings(max_examples=20, deadline=None)
@given(n=st.integers(1, 30), chunk_p=st.integers(1, 30), chunk_q=st.integers(1, 30),
       split=st.booleans())
def test_any_chunking_gives_the_numpy_result(n, chunk_p, chunk_q, split):
    p, q = _unit(n), _unit(n)
    lazy = ql.multiply(da.from_array(p, chunks=(chunk_p, 2 if split else 4)),
                       da.from_array(q, chunks=(chunk_q, 4)))
    _same(lazy, ql.multiply(p, q))


@_dask.chunked(1, 0)
def _scaled_rotation(q, factor, frame="body", out=None):
    """A stand-in for a motion function: arrays first, then a plain option."""
    q = ql.normalize(q) * np.asarray(factor)[..., None]
    return q if frame == "body" else -q


def test_the_decorator_passes_other_arguments_to_every_chunk():
    q, factor = _unit(10), RNG.uniform(1, 2, 10)
    for frame in ("body", "space"):
        lazy = _scaled_rotation(da.from_array(q, chunks=3), factor, frame=frame)
        _same(lazy, _scaled_rotation(q, factor, frame=frame))
    lazy = _scaled_rotation(q, factor=da.from_array(factor, chunks=4), frame="space")
    assert lazy.chunks == ((4, 4, 2), (4,))
    _same(lazy, _scaled_rotation(q, factor, frame="space"))
    with pytest.raises(ValueError, match=r"^_scaled_rotation\(\): out= cannot be used"):
        _scaled_rotation(da.from_array(q), factor, out=np.empty((10, 4)))


def test_import_quatlearn_does_not_import_dask():
    code = ("import sys, numpy, quatlearn as ql\n"
            "ql.multiply(numpy.ones((3, 4)), numpy.ones((3, 4))); ql.to_rpy([1.0, 0, 0, 0])\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('dask', 'distributed')))")
    printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert printed.stdout.strip() == "[]"


def test_lazy_results_pickle_whole_for_workers_in_other_processes():
    p = _unit(9)
    for lazy in (ql.multiply(da.from_array(p, chunks=4), p), ql.canonical(da.from_array(p, chunks=4))):
        again = pickle.loads(pickle.dumps(lazy))  # plain pickle: stricter than Dask's cloudpickle
        np.testing.assert_array_equal(again.compute(scheduler="sync"), lazy.compute(scheduler="sync"))


def test_a_distributed_local_cluster_computes_the_chunks():
    distributed = pytest.importorskip("distributed")
    p, q = _unit(50), _unit(50)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None, silence_logs=40) as cluster, \
            distributed.Client(cluster):  # the default scheduler inside this block
        lazy = ql.multiply(da.from_array(p, chunks=20), da.from_array(q, chunks=20))
        np.testing.assert_array_equal(lazy.compute(), ql.multiply(p, q))
        axis, angle = dask.compute(*ql.to_axis_angle(da.from_array(p, chunks=20)))
        want_axis, want_angle = ql.to_axis_angle(p)
        np.testing.assert_array_equal(axis, want_axis)
        np.testing.assert_array_equal(angle, want_angle)
        bad = p.copy()
        bad[27, 2] = np.inf
        with pytest.raises(ValueError, match=r"^normalize\(\): q must be finite.*q\[27\] is"):
            ql.normalize(da.from_array(bad, chunks=20)).compute()
