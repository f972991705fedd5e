"""quatlearn's accuracy stays within the bounds recorded in ``benchmarks/accuracy_bounds.json``.

The first ``TEST_N`` inputs of each bounded class (a prefix of the seeded sample the bounds
were recorded from) are measured again, in ulps against 50-digit mpmath of the derivation
results, for ``quatlearn.numeric`` and ``quatlearn.scalar``; every maximum must be within its
bound. The metric itself is checked on values whose error is known.
"""

from __future__ import annotations

import importlib.util
import json
import math
import sys
from pathlib import Path

import mpmath
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SPEC = importlib.util.spec_from_file_location("accuracy", ROOT / "benchmarks" / "accuracy.py")
accuracy = importlib.util.module_from_spec(SPEC)
sys.modules["accuracy"] = accuracy
SPEC.loader.exec_module(accuracy)

BOUNDS = json.loads((ROOT / "benchmarks" / "accuracy_bounds.json").read_text())
CELLS = [
    (contender, function, key, bound)
    for contender, functions in BOUNDS["bounds"].items()
    for function, per_class in functions.items()
    for key, bound in per_class.items()
]
BOUNDED_CLASSES = tuple(k for k in accuracy.CLASSES if k not in BOUNDS["excluded_classes"])


@pytest.fixture(scope="module")
def measured() -> dict:
    return accuracy.measure(accuracy.TEST_N, contenders=accuracy.BOUNDED, classes=BOUNDED_CLASSES)


@pytest.mark.parametrize(("contender", "function", "key", "bound"), CELLS,
                         ids=[f"{c}.{f}-{k}" for c, f, k, _ in CELLS])
def test_maximum_error_within_bound(measured, contender, function, key, bound):
    cell = measured.get(key, {}).get(function, {}).get(contender)  # None: "not measured"
    problems = accuracy.violations({key: {function: {contender: cell}}},
                                   {"bounds": {contender: {function: {key: bound}}}})
    assert not problems, problems[0]


def test_every_public_function_has_a_bound_on_every_bounded_class():
    unmeasurable = " ".join(BOUNDS["unmeasurable_cells"])
    missing = [
        f"{contender}.{function} on {key}"
        for key in BOUNDED_CLASSES
        for function in accuracy.functions_of(key)
        for contender in accuracy.BOUNDED
        if (contender != "quatlearn.scalar" or function in _scalar_all())
        and key not in BOUNDS["bounds"][contender].get(function, {})
        and f"{contender} {function} {key}:" not in unmeasurable
    ]
    assert not missing, f"no recorded bound for {missing}"


def _scalar_all() -> list[str]:
    from quatlearn import scalar

    return scalar.__all__


def _errors(view: str, exact: list, got: list) -> tuple[np.ndarray, np.ndarray]:
    with mpmath.workdps(accuracy.DIGITS):
        exact = [mpmath.mpf(x) for x in exact]
    groups = accuracy.compile_view(view, [[exact]])
    return accuracy.ulp_errors([np.array([got], dtype=float)], groups)


def test_one_ulp_of_the_largest_component_is_one():
    up = float(np.nextafter(1.0, 2.0))
    assert _errors("value", [1, 0], [1.0, 0.0])[0][0] == 0
    assert _errors("value", [1, 0], [up, 0.0])[0][0] == 1
    assert _errors("value", [1, 0], [1.0, up - 1.0])[0][0] == 1  # normwise: held to 1's ulp
    assert _errors("value", [-4, 2], [-4.0, 2.0 + 2 * (up - 1.0)])[0][0] == 0.5


def test_the_exact_value_keeps_digits_beyond_float64():
    precision = mpmath.mp.dps
    with mpmath.workdps(accuracy.DIGITS):
        third = mpmath.mpf(1) / 3
    error = _errors("value", [third], [1 / 3])[0][0]
    assert mpmath.mp.dps == precision  # measuring leaves mpmath's global precision alone
    assert 0 < error <= 0.5
    with mpmath.workdps(accuracy.DIGITS):
        expected = float(abs(mpmath.mpf(1 / 3) - third) / np.spacing(1 / 3))
    assert math.isclose(error, expected)


def test_rotations_up_to_sign_and_angles_modulo_two_pi():
    assert _errors("rotation", [0.6, 0.8, 0, 0], [-0.6, -0.8, 0.0, 0.0])[0][0] == 0
    assert _errors("value", [0.6, 0.8, 0, 0], [-0.6, -0.8, 0.0, 0.0])[0][0] > 1e15
    with mpmath.workdps(accuracy.DIGITS):
        just_below_pi = mpmath.pi - mpmath.mpf(2) ** -60
    error = _errors("rpy", [just_below_pi, 0, just_below_pi], [-np.pi, 0.0, np.pi])[0][0]
    assert error < 1
    assert _errors("rpy", [0, 1, 0], [0.0, 1.0 - 2 * np.pi, 0.0])[0][0] > 1e15  # pitch is not


def test_non_finite_results_are_flagged_not_dropped():
    errors, nonfinite = _errors("value", [1, 2], [1.0, np.nan])
    assert nonfinite[0] and errors[0] == np.inf


def test_a_violation_names_function_class_measurement_and_bound():
    cell = accuracy.Cell(np.array([0.5, 7.25]), raised=0, nonfinite=0)
    message, = accuracy.violations({"gimbal": {"to_rpy": {"quatlearn": cell}}},
                                   {"bounds": {"quatlearn": {"to_rpy": {"gimbal": 6.0}}}})
    assert message == "quatlearn.to_rpy on gimbal: max 7.25 ulps measured, bound 6.0 ulps"
    raised = accuracy.Cell(np.array([np.inf]), raised=1, nonfinite=0, message="ValueError: x")
    message, = accuracy.violations({"random": {"norm": {"quatlearn": raised}}},
                                   {"bounds": {"quatlearn": {"norm": {"random": 4.0}}}})
    assert message.startswith("quatlearn.norm on random: error (1 raised") and "4.0" in message


def test_shorter_samples_are_prefixes_of_the_full_one():
    for key in accuracy.CLASSES:
        short, long = accuracy.make_sample(key, 5), accuracy.make_sample(key, 9)
        for name in ("q", "p", "v", "axis", "angle", "rpy", "t", "q0", "q1", "m", "r", "rates", "dt"):
            np.testing.assert_array_equal(getattr(short, name), getattr(long, name)[:5])


def test_the_section_replaces_only_its_own_markers(tmp_path):
    path = tmp_path / "RESULTS.md"
    path.write_text(f"# title\n\nbefore\n\n{accuracy.BEGIN}\nold\n{accuracy.END}\n\n## after\n")
    accuracy.write_section(f"{accuracy.BEGIN}\nnew\n{accuracy.END}\n", path)
    assert path.read_text() == (
        f"# title\n\nbefore\n\n{accuracy.BEGIN}\nnew\n{accuracy.END}\n\n## after\n"
    )
    assert accuracy.existing_section(path) == f"{accuracy.BEGIN}\nnew\n{accuracy.END}\n"
    bare = tmp_path / "bare.md"
    assert accuracy.existing_section(bare) == ""
    bare.write_text("# title\n")
    accuracy.write_section(f"{accuracy.BEGIN}\nnew\n{accuracy.END}\n", bare)
    assert bare.read_text() == f"# title\n\n{accuracy.BEGIN}\nnew\n{accuracy.END}\n"


@pytest.mark.parametrize(
    ("argv", "complaint"),
    [(["--n", "0"], "--n must be in 1"), (["--quick", "--record-bounds"], "needs a full run")],
)
def test_bad_arguments_exit_2_naming_the_problem(argv, complaint, capsys):
    with pytest.raises(SystemExit) as stopped:
        accuracy.main(argv)
    assert stopped.value.code == 2
    assert complaint in capsys.readouterr().err


def _hamilton(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g,
            a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e)


def test_the_references_agree_with_textbook_formulas():
    """The derivation-based exact values against formulas written here, at 50 digits."""
    sample = accuracy.make_sample("non-unit", 12)
    rpy = accuracy.exact_rows("to_rpy", sample)
    rotated = accuracy.exact_rows("rotate", sample)
    with mpmath.workdps(accuracy.DIGITS):
        for q, v, ((roll, pitch, yaw),), (turned,) in zip(sample.q, sample.v, rpy, rotated):
            w, x, y, z = (mpmath.mpf(float(c)) for c in q)
            n2 = w * w + x * x + y * y + z * z
            assert abs(pitch - mpmath.asin(2 * (w * y - x * z) / n2)) < 1e-45
            assert abs(roll - mpmath.atan2(2 * (w * x + y * z), w * w - x * x - y * y + z * z)) < 1e-45
            assert abs(yaw - mpmath.atan2(2 * (w * z + x * y), w * w + x * x - y * y - z * z)) < 1e-45
            inverse = (w / n2, -x / n2, -y / n2, -z / n2)
            vector = (0, *(mpmath.mpf(float(c)) for c in v))
            sandwich = _hamilton(_hamilton((w, x, y, z), vector), inverse)[1:]
            scale = max(abs(c) for c in sandwich)
            assert max(abs(a - b) for a, b in zip(turned, sandwich)) < 1e-45 * scale


def test_the_motion_references_against_textbook_formulas_and_at_their_special_points():
    """exp, log, rotation vectors, one integrate step and the rates, at 50 digits."""
    mp = mpmath.mpf
    with mpmath.workdps(accuracy.DIGITS):
        (log_negative,), (identity,) = accuracy.exact_log([-2.0, 0, 0, 0]), accuracy.exact_from_rotvec([0.0] * 3)
        assert log_negative == [mpmath.log(2), mpmath.pi, 0, 0] and identity == [1, 0, 0, 0]
        assert accuracy.EXACT["to_rotvec"]([0.0, 0.0, -1.0, 0.0]) == [[0, -mpmath.pi, 0]]
        assert accuracy.exact_angular_velocity([0.6, 0.8, 0, 0], [-0.6, -0.8, 0, 0], 0.5) == [[0, 0, 0]]
        w, x, y, z, t = 0.5, 0.25, -1.0, 2.0, 0.125
        s = mpmath.sqrt(mp(x) ** 2 + mp(y) ** 2 + mp(z) ** 2)
        (exp,), (log,) = accuracy.exact_exp([w, x, y, z]), accuracy.exact_log([w, x, y, z])
        expected = [mpmath.exp(w) * mpmath.cos(s), *(mpmath.exp(w) * mpmath.sin(s) / s * mp(c) for c in (x, y, z))]
        assert max(abs(a - b) for a, b in zip(exp, expected)) < 1e-45
        norm = mpmath.sqrt(mp(w) ** 2 + s ** 2)
        expected = [mpmath.log(norm), *(mpmath.atan2(s, w) / s * mp(c) for c in (x, y, z))]
        assert max(abs(a - b) for a, b in zip(log, expected)) < 1e-45
        # one exact step by ω over Δt is q exp((0, ω Δt/2)), the exp of a pure quaternion
        (step,) = accuracy.exact_integrate_step([w, x, y, z], [x, y, z], t)
        (turn,) = accuracy.exact_exp([0.0, x * t / 2, y * t / 2, z * t / 2])  # exact: powers of two
        assert max(abs(a - b) for a, b in zip(step, _hamilton([mp(w), mp(x), mp(y), mp(z)], turn))) < 1e-45
        # the rates' two matrices are inverses away from gimbal lock
        rpy, rates = [0.3, 1.2, -2.0], [0.5, -0.25, 2.0]
        (omega,) = accuracy.exact_rpy_rates_to_omega(rpy, rates)
        matrix = accuracy._derived("euler-rates", "body_to_rates", ("phi", "theta", "psi"))(*map(mp, rpy))
        back = accuracy._times(matrix, omega)
        assert max(abs(a - mp(b)) for a, b in zip(back, rates)) < 1e-45
