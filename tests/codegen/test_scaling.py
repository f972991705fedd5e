"""Codegen's range prologue: declared degrees are proved, wrong ones refused; one shape table."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from quatlearn import tolerances
from quatlearn._generated import signatures
from quatlearn.codegen import Function, Matrix3, Quaternion, SpecError, c99, homogeneity, write_package
from quatlearn.codegen._kernel import kernel, kernels
from quatlearn.codegen.signatures import arguments
from quatlearn.codegen.specs import specs

w, x, y, z = sp.symbols("w x y z", real=True)


@pytest.mark.parametrize("expression, degree, expected", [
    (sp.sqrt(w**2 + x**2), 1, True),
    (sp.sqrt(w**2 + x**2), 0, False),
    (w / (w**2 + x**2), -1, True),
    (2 * sp.atan2(sp.sqrt(x**2 + y**2), w), 0, True),
    (sp.atan2(x, w) + sp.atan2(x - z, w + y), 0, True),
    (sp.atan2(x, 1), 0, False),
    (w * x + 1, 2, False),
])
def test_homogeneity_is_shown_exactly_when_it_holds(expression, degree, expected):
    assert homogeneity.is_homogeneous(expression, (w, x, y, z), degree) is expected


def _redeclared(function, degrees):
    """The built-in ``function`` declared again through the public API with other degrees."""
    return Function.from_derivation(function.name, function.derivation, function.result, function.arguments,
                                    function.doc, degrees=degrees, targets=function.targets)


def test_every_declared_degree_is_proved_and_a_wrong_one_is_refused():
    declared = [s for s in specs() if s.degrees]
    assert {s.name for s in declared} >= {"norm", "inverse", "normalize", "rotate", "to_matrix",
                                          "from_axis_angle", "to_rpy_regular", "lock_terms",
                                          "rotation_angle", "rotation_axis"}
    for spec in declared:
        assert [(s.argument.name, s.degree) for s in kernel(spec.name).scaled] == list(spec.degrees)
    norm = next(s for s in specs() if s.name == "norm")
    with pytest.raises(SpecError, match=r"function 'norm': declared homogeneous of degree 0 in q"):
        _redeclared(norm, (("q", 0),))
    angle = next(s for s in specs() if s.name == "slerp_angle")  # homogeneous in q0 and q1 jointly only
    with pytest.raises(SpecError, match="'slerp_angle': declared homogeneous of degree 0 in q0"):
        _redeclared(angle, (("q0", 0),))
    rotate = next(s for s in specs() if s.name == "rotate")
    with pytest.raises(SpecError, match="at most one argument may have a non-zero degree"):
        _redeclared(rotate, (("q", 1), ("v", 1)))
    for bad in ((("p", 0),), (("q", 0.5),), (("q", True),), ("q",)):
        with pytest.raises(SpecError, match=r"degrees: each entry must be \(argument name, integer\)"):
            _redeclared(norm, bad)
    with pytest.raises(SpecError, match="'q' is declared twice"):
        _redeclared(norm, (("q", 1), ("q", 1)))


def test_write_package_refuses_degrees_it_would_not_print(tmp_path):
    norm = next(s for s in specs() if s.name == "norm")
    with pytest.raises(SpecError, match="function 'norm': degrees are printed by quatlearn's own"):
        write_package([norm], tmp_path, targets=("python",))
    assert not any(tmp_path.iterdir())


def test_builtin_and_user_functions_are_one_type():
    """The built-in table is public Functions: a user may generate a built-in row (without its
    degrees) as a package, and the argument descriptions come from the kinds."""
    assert all(isinstance(f, Function) for f in specs())
    q = next(s for s in specs() if s.name == "norm").arguments[0]
    assert (q.kind, q.noun, q.layout, q.doc) == ("quaternion", "a quaternion (w, x, y, z)",
                                                 "(..., 4), (w, x, y, z) order", "(w, x, y, z)")
    axis = next(s for s in specs() if s.name == "from_axis_angle").arguments[0]
    assert (axis.kind, axis.noun, axis.layout) == ("vector", "an axis (x, y, z)", "(..., 3), (x, y, z)")
    assert Quaternion("r").noun == "a quaternion (w, x, y, z)" and Matrix3("r").layout == "(..., 3, 3), 3×3 matrices"


def test_the_range_test_covers_what_the_formula_reads_and_nothing_is_left_unchecked():
    axis = kernel("rotation_axis")  # reads x, y, z only: w must not decide the scale
    assert [s.name for s in axis.scaled[0].symbols] == ["x", "y", "z"]
    assert [s.name for s in axis.finite_symbols()] == ["w"]
    for k in kernels():
        every = {s for a in k.spec.arguments for s in a.symbols}
        covered = {s for scaled in k.scaled for s in scaled.symbols}
        assert covered | set(k.finite_symbols()) == every, k.name


def test_thresholds_keep_degree_three_terms_normal():
    low, high = tolerances.SCALE_BELOW, tolerances.SCALE_ABOVE
    largest, smallest = np.sqrt(high), np.sqrt(low) / 2  # largest |component| on the plain path
    assert largest**3 * 8 < np.finfo(float).max
    assert smallest**3 > np.finfo(float).tiny


def test_one_shape_table_generated_from_the_specs():
    table = arguments()
    assert set(signatures.ARGUMENTS) == set(table)
    for name, (size, trailing, noun, layout) in signatures.ARGUMENTS.items():
        assert (size, trailing, noun, layout) == (table[name].size, table[name].trailing,
                                                 table[name].noun, table[name].layout)
    assert signatures.ARGUMENTS["m"][:2] == (9, (3, 3))
    assert signatures.ARGUMENTS["q"][:2] == (4, (4,))
    assert signatures.ARGUMENTS["angle"][:2] == (0, ())
    assert signatures.SIGNATURES["rotate"] == (("q", "v"), (3,))


def test_the_c_control_flow_template_is_filled_completely():
    text = c99.control_flow()
    assert f"#define QL_ROTATION_TOLERANCE {tolerances.ROTATION_TOLERANCE!r}" in text
    assert "@ROTATION_TOLERANCE@" not in text and "@GIMBAL_TOLERANCE@" not in text
    assert c99.CONTROL_FLOW.name == "quatlearn_c_control.h" and c99.CONTROL_FLOW.exists()
