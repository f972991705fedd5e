"""Every generated function × every target agrees with the symbolic result (lambdify oracle).

The oracle is ``sympy.lambdify`` of the derivation's result; the targets are the
committed generated files: Python (scalar), NumPy (batched), Numba (uncompiled and
compiled), and C (the header compiled with the system compiler, called via ctypes).
Agreement: |a − b| ≤ 1e-12 (1 + |b|) at the same seeded random points.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
import sympy as sp

from quatlearn import _backend
from quatlearn._generated import batched_numba, batched_numpy
from quatlearn._generated import scalar as generated_scalar
from quatlearn.codegen._kernel import kernels
from quatlearn.codegen.c99 import PUBLIC_AS_IS
from quatlearn.codegen.evaluate import call

TOLERANCE = 1e-12
POINTS = 64
KERNELS = {k.name: k for k in kernels()}


def _unit_quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def points_for(kernel, rng: np.random.Generator) -> list[np.ndarray]:
    """Seeded inputs inside each function's domain (rotation matrices for matrix arguments)."""
    points = []
    for argument in kernel.spec.arguments:
        if argument.size == 9:
            q = _unit_quaternions(rng, POINTS)
            oracle = sp.lambdify(sp.symbols("w x y z", real=True), KERNELS["to_matrix"].spec.expressions())
            points.append(np.array([oracle(*row) for row in q], dtype=float))
        elif argument.scalar and argument.name == "omega":
            points.append(rng.uniform(0.1, 3.0, POINTS))
        elif argument.scalar and argument.name in ("fraction", "u0", "u1", "u2"):
            points.append(rng.uniform(0.0, 1.0, POINTS))
        elif argument.scalar:
            points.append(rng.uniform(-np.pi, np.pi, POINTS))
        elif kernel.name in ("slerp_formula", "slerp_small_angle", "slerp_angle", "dot"):
            points.append(_unit_quaternions(rng, POINTS))
        else:
            points.append(rng.uniform(-1.0, 1.0, (POINTS, argument.size)) + 0.1)
    return points


def oracle(kernel, points) -> np.ndarray:
    symbols = [s for a in kernel.spec.arguments for s in a.symbols]
    function = sp.lambdify(symbols, kernel.spec.expressions(), modules="numpy")
    columns = [p[:, i] if p.ndim == 2 else p for p in points for i in range(p.shape[1] if p.ndim == 2 else 1)]
    values = np.array([np.broadcast_to(v, (POINTS,)) for v in function(*columns)], dtype=float).T
    return values if kernel.spec.output_size else values[:, 0]


def assert_agree(actual, expected):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    assert actual.shape == expected.shape
    assert np.all(np.isfinite(expected)), "oracle points must be inside the domain"
    excess = np.abs(actual - expected) - TOLERANCE * (1 + np.abs(expected))
    assert np.all(excess <= 0), f"worst excess {excess.max():.3g}"


@pytest.fixture(scope="module")
def c_exports(c_library):
    return c_library("quatlearn_test", _exports())


def _c_name(kernel) -> str:
    return f"ql_{kernel.name}" if kernel.name in PUBLIC_AS_IS else f"ql__{kernel.name}"


def _exports() -> str:
    """Non-inline wrappers around every static inline function of the header."""
    lines = ['#include "quatlearn.h"']
    for k in kernels("c"):
        parameters = [f"double {a.name}" if a.scalar else f"const double *{a.name}" for a in k.spec.arguments]
        names = [a.name for a in k.spec.arguments]
        if k.spec.output_size:
            parameters.append("double *out")
            names.append("out")
        returns = "void" if k.spec.output_size else "double"
        call_ = f"{_c_name(k)}({', '.join(names)})"
        body = f"{call_};" if k.spec.output_size else f"return {call_};"
        lines.append(f"{returns} export_{k.name}({', '.join(parameters)}) {{ {body} }}")
    for name, signature in PUBLIC_CONTROL_FLOW.items():
        parameters, returns = signature
        arguments = ", ".join(p.split()[-1].lstrip("*") for p in parameters)
        body = f"return ql_{name}({arguments});" if returns != "void" else f"ql_{name}({arguments});"
        lines.append(f"{returns} export_public_{name}({', '.join(parameters)}) {{ {body} }}")
    return "\n".join(lines) + "\n"


#: the control-flow functions of the C header: parameters and return type
PUBLIC_CONTROL_FLOW = {
    "inverse": (["const double *q", "double *out"], "int"),
    "normalize": (["const double *q", "double *out"], "int"),
    "from_matrix": (["const double *m", "double *out"], "int"),
    "to_rpy": (["const double *q", "double *out"], "void"),
    "canonical": (["const double *q", "double *out"], "void"),
}


def _call_c(library, kernel, points) -> np.ndarray:
    function = getattr(library, f"export_{kernel.name}")
    function.restype = None if kernel.spec.output_size else ctypes.c_double
    rows = []
    for row in range(POINTS):
        arguments = []
        for argument, values in zip(kernel.spec.arguments, points):
            if argument.scalar:
                arguments.append(ctypes.c_double(values[row]))
            else:
                arguments.append(np.ascontiguousarray(values[row], dtype=float).ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        if kernel.spec.output_size:
            out = np.empty(kernel.spec.output_size)
            function(*arguments, out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
            rows.append(out)
        else:
            rows.append(function(*arguments))
    return np.array(rows)


TARGETS = ("python", "numpy", "numba-python", "numba", "c")


#: every (function, target) pair that is generated; ids like ``numba-multiply``
CASES = [
    pytest.param(name, target, id=f"{target}-{name}")
    for name, k in sorted(KERNELS.items())
    for target in TARGETS
    if target.split("-")[0] in k.spec.targets
]


@pytest.mark.parametrize("name, target", CASES)
def test_target_matches_derivation(name, target, request):
    kernel = KERNELS[name]
    rng = np.random.default_rng(sum(map(ord, name)))
    points = points_for(kernel, rng)
    expected = oracle(kernel, points)
    if target == "python":
        actual = call("python", generated_scalar, kernel, points)
    elif target == "numpy":
        actual = call("numpy", batched_numpy, kernel, points)
    elif target == "numba-python":  # the same loop source, uncompiled
        actual = call("numba", batched_numba, kernel, points)
    elif target == "numba":
        compiled = {name: _backend.numba_kernel(name, parallel=False)}
        actual = call("numba", compiled, kernel, points)
        parallel = _backend.numba_kernel(name, parallel=True)
        out = np.empty_like(actual)
        parallel(*(p.reshape(-1) for p in points), out.reshape(-1))
        assert_agree(out, expected)
    else:
        actual = _call_c(request.getfixturevalue("c_exports"), kernel, points)
    assert_agree(actual, expected)


def _double_pointer(array):
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def test_c_control_flow_matches_scalar_api(c_exports):
    from quatlearn import scalar

    rng = np.random.default_rng(7)
    for q in [*_unit_quaternions(rng, 20), np.array([0.0, 1, 0, 0]), np.array([0.0, 0, -1, 0]),
              np.array([np.cos(np.pi / 4), 0, np.sin(np.pi / 4), 0]),
              np.array([np.cos(np.pi / 4), 0, -np.sin(np.pi / 4), 0])]:
        out = np.empty(4)
        assert c_exports.export_public_from_matrix(_double_pointer(np.array(scalar.to_matrix(tuple(q))).ravel()), _double_pointer(out)) == 0
        np.testing.assert_allclose(out, scalar.from_matrix(scalar.to_matrix(tuple(q))), atol=1e-12)
        rpy = np.empty(3)
        c_exports.export_public_to_rpy(_double_pointer(q), _double_pointer(rpy))
        np.testing.assert_allclose(rpy, scalar.to_rpy(tuple(q)), atol=1e-12)
        c_exports.export_public_canonical(_double_pointer(-q), _double_pointer(out))
        np.testing.assert_allclose(out, scalar.canonical(tuple(-q)))
    zero, out = np.zeros(4), np.full(4, 7.0)
    assert c_exports.export_public_inverse(_double_pointer(zero), _double_pointer(out)) == 1
    assert c_exports.export_public_normalize(_double_pointer(zero), _double_pointer(out)) == 1
    assert np.all(out == 7.0), "a failed call leaves out untouched"
    assert c_exports.export_public_inverse(_double_pointer(np.array([2.0, 0, 0, 0])), _double_pointer(out)) == 0
    np.testing.assert_allclose(out, [0.5, 0, 0, 0])
    reflection = np.diag([1.0, 1.0, -1.0]).ravel()
    assert c_exports.export_public_from_matrix(_double_pointer(reflection), _double_pointer(out)) == 1
