"""quatlearn.scalar: plain tuples, the same numbers as the batched API, clear errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

import quatlearn as ql
from quatlearn import scalar

RNG = np.random.default_rng(20)
QUATERNIONS = [tuple(q) for q in RNG.normal(size=(25, 4))] + [
    (1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, -1.0),
    tuple(ql.from_rpy(0.3, math.pi / 2, 0.2)), tuple(ql.from_rpy(0.3, -math.pi / 2, 0.2)),
]
UNARY = ["conjugate", "norm", "normalize", "inverse", "canonical", "to_matrix", "to_rpy"]


@pytest.mark.parametrize("name", UNARY)
def test_scalar_matches_batched(name):
    for q in QUATERNIONS:
        assert np.allclose(getattr(scalar, name)(q), getattr(ql, name)(q), rtol=1e-12, atol=1e-12)


def test_scalar_binary_and_constructors_match_batched():
    for p, q in zip(QUATERNIONS, QUATERNIONS[1:]):
        assert np.allclose(scalar.multiply(p, q), ql.multiply(p, q), rtol=1e-12, atol=1e-12)
        assert np.allclose(scalar.rotate(p, q[1:]), ql.rotate(p, q[1:]), rtol=1e-12, atol=1e-12)
        assert np.allclose(scalar.slerp(p, q, 0.3), ql.slerp(p, q, 0.3), atol=1e-12)
        assert np.allclose(scalar.from_matrix(scalar.to_matrix(p)), ql.from_matrix(ql.to_matrix(p)), atol=1e-12)
        axis, angle = scalar.to_axis_angle(p)
        batch_axis, batch_angle = ql.to_axis_angle(p)
        assert np.allclose(axis, batch_axis, atol=1e-12) and math.isclose(angle, batch_angle, abs_tol=1e-12)
        if any(q[1:]):
            assert np.allclose(scalar.from_axis_angle(q[1:], 0.7), ql.from_axis_angle(q[1:], 0.7), atol=1e-12)
        assert np.allclose(scalar.from_rpy(*q[:3]), ql.from_rpy(*q[:3]), atol=1e-12)


def test_scalar_returns_tuples_of_floats():
    assert scalar.multiply((1, 0, 0, 0), (0, 1, 0, 0)) == (0, 1, 0, 0)
    assert isinstance(scalar.to_matrix((1.0, 0.0, 0.0, 0.0)), tuple)
    assert scalar.to_matrix((1.0, 0.0, 0.0, 0.0)) == ((1, 0, 0), (0, 1, 0), (0, 0, 1))
    assert scalar.identity() == (1.0, 0.0, 0.0, 0.0)
    assert scalar.to_axis_angle((1.0, 0.0, 0.0, 0.0)) == ((1.0, 0.0, 0.0), 0.0)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: scalar.multiply((1, 2, 3), (1, 0, 0, 0)), r"multiply\(\): p must be a quaternion \(w, x, y, z\) of 4 numbers; got 3"),
        (lambda: scalar.multiply((1, 0, 0, 0), "abcd"), r"multiply\(\): q must hold real numbers"),
        (lambda: scalar.rotate((0, 0, 0, 0), (1, 2, 3)), r"rotate\(\): q must be non-zero"),
        (lambda: scalar.inverse((0.0, 0.0, 0.0, 0.0)), r"inverse\(\): q must be non-zero"),
        (lambda: scalar.from_axis_angle((0, 0, 0), 1.0), r"from_axis_angle\(\): axis must be non-zero"),
        (lambda: scalar.from_rpy("a", 1, 2), r"from_rpy\(\): roll must be a real number; got 'a'"),
        (lambda: scalar.from_matrix(((2, 0, 0), (0, 2, 0), (0, 0, 2))), r"from_matrix\(\): m must be a rotation matrix"),
        (lambda: scalar.from_matrix((1, 0, 0, 0, 1, 0, 0, 0, 1)), r"from_matrix\(\): m must be a 3×3 matrix"),
        (lambda: scalar.to_matrix(None), r"to_matrix\(\): q must be a quaternion"),
        (lambda: scalar.to_rpy((0, 0, 0, 0)), r"to_rpy\(\): q must be non-zero"),
        (lambda: scalar.slerp((1, 0, 0, 0), (0, 0, 0), 0.5), r"slerp\(\): q1 must be a quaternion"),
        (lambda: scalar.canonical((1, 2)), r"canonical\(\): q must be a quaternion"),
    ],
)
def test_scalar_bad_input_is_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
