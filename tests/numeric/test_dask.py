"""Dask arrays in the batched API: lazy results equal to the NumPy path, chunk by chunk.

Conventions under test (``quatlearn._dask``): leading-axis chunks kept (one kernel call per
chunk), component axes rechunked whole, NumPy and list arguments broadcast against Dask
ones, ``out=`` refused, shape errors at once, inf/NaN errors when computed, tuple results
(``to_axis_angle``) as tuples of Dask arrays; ``import quatlearn`` never imports dask.
"""

from __future__ import annotations

import pickle
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quatlearn as ql
from quatlearn import _dask, motion, numeric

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
                                         rf"{name}\[1\] is .*\(an index within one chunk of the Dask array\)$"):
        lazy.compute(scheduler="sync")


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
        with pytest.raises(ValueError, match=r"^normalize\(\): q must be finite.*q\[7\] is"):
            ql.normalize(da.from_array(bad, chunks=20)).compute()
