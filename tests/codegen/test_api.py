"""The public codegen API: built-in formulas rebuilt from their derivation results with
Jacobians, the generated package's behaviour, the example spec, random round trips."""

from __future__ import annotations

import contextlib
import importlib.util
import io
import subprocess
import sys
from functools import lru_cache
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from quatlearn import derive
from quatlearn.cli import main
from quatlearn.codegen import Function, Matrix3, Quaternion, Scalar, SpecError, Vector, write_package
from quatlearn.codegen._program import compile_function
from quatlearn.codegen.specs import specs
from quatlearn.derive.symbols import quaternion_symbols

ROOT = Path(__file__).resolve().parents[2]


@lru_cache(maxsize=1)
def builtins() -> tuple[Function, ...]:
    """multiply, rotate, to_matrix, from_rpy: rows of the built-in table (``specs.py``, public
    Functions) declared again with Jacobians (and without the degrees only quatlearn's own
    generated code prints); built once, each construction validates."""
    rows = {f.name: f for f in specs()}
    wanted = {"multiply": ("p", "q"), "rotate": ("q", "v"), "to_matrix": ("q",), "from_rpy": ("roll", "pitch", "yaw")}
    return tuple(Function.from_derivation(name, rows[name].derivation, rows[name].result, rows[name].arguments,
                                          rows[name].doc, jacobians=jacobians)
                 for name, jacobians in wanted.items())


def _import(path: Path):
    spec = importlib.util.spec_from_file_location(f"_generated_{path.stem}_{abs(hash(str(path)))}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    directory = tmp_path_factory.mktemp("builtins")
    write_package(builtins(), directory, targets=("python", "numpy"), module="slides")
    return directory


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """The example spec through the CLI: its folder and what the CLI printed."""
    directory = tmp_path_factory.mktemp("example")
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        code = main(["codegen", "--spec", str(ROOT / "examples" / "attitude_residual.py"), "--out", str(directory),
                     "--jacobians", "--report"])
    assert code == 0
    return directory, printed.getvalue()


@pytest.fixture(scope="module")
def removable(tmp_path_factory):
    """sin t/t at 0 and log s/(s − 1) at s = 1: removable singularities, every target."""
    directory = tmp_path_factory.mktemp("removable")
    t, s = Scalar("t", angle=True), Scalar("s", interval=(0.1, 3.0))
    (x,), (y,) = t.symbols, s.symbols
    functions = [Function("sinc", (t,), sp.sin(x) / x, "sin t / t.", jacobians=("t",)),
                 Function("log_ratio", (s, t), sp.Matrix([sp.log(y) / (y - 1), x * y]), "log s/(s − 1).",
                          jacobians=("s", "t"))]
    write_package(functions, directory, module="removable")
    return directory


@pytest.fixture(scope="module")
def generated_tests(package, example, removable, random_packages):
    """The generated test files of every package of this module, run by one pytest process
    (its start-up and imports are paid once): per file, the outcome of each of its tests."""
    return _pytest(package / "test_slides.py", example[0] / "test_attitude_residual.py",
                   removable / "test_removable.py", *(path for path, _ in random_packages))


@pytest.fixture(scope="module")
def batched(package):
    return _import(package / "slides_numpy.py")


def _unit(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _hamilton(p, q):
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack([pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
                     pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw], axis=-1)


def _central(function, x, step=1e-6):
    """∂function/∂x by central differences: shape (n, n_out, n_in)."""
    columns = []
    for j in range(x.shape[-1]):
        e = np.zeros(x.shape[-1])
        e[j] = step
        columns.append((function(x + e) - function(x - e)).reshape(len(x), -1) / (2 * step))
    return np.stack(columns, axis=-1)


def _cross_matrix(v):
    x, y, z = np.moveaxis(v, -1, 0)
    zero = np.zeros_like(x)
    return np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], -2)


# -- the derivatives, symbolically ---------------------------------------------------------------


def test_derivative_of_the_product_by_q_is_the_left_product_matrix():
    """∂(p q)/∂q = L(p) and ∂(p q)/∂p = R(q), the two matrices of slide 6."""
    compiled = compile_function(builtins()[0])
    blocks = {b.name: sp.Matrix(*b.shape, list(b.expressions)) for b in compiled.blocks[1:]}
    matrices = derive.get("product-matrix").results
    assert sp.expand(blocks["d_q"] - matrices["left"]) == sp.zeros(4, 4)
    assert sp.expand(blocks["d_p"] - matrices["right"]) == sp.zeros(4, 4)


def test_a_builtin_row_is_expressible_and_named_in_the_header(package):
    text = (package / "slides.py").read_text(encoding="utf-8")
    assert "#   multiply: from derivation 'product' result 'product'" in text
    assert "#   rotate: from derivation 'point-rotation' result 'rotated_cross_form'" in text
    assert "def multiply_with_jacobians(p, q):" in text and "do not edit" in text


# -- the generated code, numerically ------------------------------------------------------------


def test_multiply_jacobians_are_the_product_matrices(batched):
    rng = np.random.default_rng(1)
    p, q = rng.normal(size=(50, 4)), rng.normal(size=(50, 4))
    value, d_p, _, d_q, _ = batched.multiply_with_jacobians(p, q)  # tangents: rotate and to_matrix
    left = sp.lambdify(quaternion_symbols("1"), derive.get("product-matrix").results["left"], "numpy")
    np.testing.assert_allclose(value, _hamilton(p, q), atol=1e-14)
    np.testing.assert_allclose(d_q, np.array([left(*row) for row in p], dtype=float), atol=0)
    np.testing.assert_allclose(d_p, _central(lambda x: _hamilton(x, q), p), atol=1e-8)
    assert value.shape == (50, 4) and d_p.shape == d_q.shape == (50, 4, 4)


def test_rotate_jacobians_agree_with_differences_and_closed_forms(batched):
    rng = np.random.default_rng(2)
    q, v = _unit(rng, 40), rng.uniform(-2, 2, (40, 3))
    value, d_q, d_q_tangent, d_v = batched.rotate_with_jacobians(q, v)
    matrix = batched.to_matrix(q)
    np.testing.assert_allclose(d_v, matrix, atol=1e-14), "∂(R v)/∂v = R"
    np.testing.assert_allclose(d_q, _central(lambda x: batched.rotate(x, v), q), atol=1e-8)
    np.testing.assert_allclose(d_v, _central(lambda x: batched.rotate(q, x), v), atol=1e-8)
    np.testing.assert_allclose(d_q_tangent, -matrix @ _cross_matrix(v), atol=1e-13), "unit q: −R [v]×"
    np.testing.assert_allclose(value, np.einsum("nij,nj->ni", matrix, v), atol=1e-14)


def test_to_matrix_jacobians_agree_with_differences_and_the_tangent_closed_form(batched):
    rng = np.random.default_rng(3)
    q = _unit(rng, 30)
    value, d_q, d_q_tangent = batched.to_matrix_with_jacobians(q)
    assert d_q.shape == (30, 9, 4) and d_q_tangent.shape == (30, 9, 3)
    np.testing.assert_allclose(d_q, _central(lambda x: batched.to_matrix(x), q), atol=1e-8)
    for j in range(3):  # ∂R(q ⊗ exp(δ/2))/∂δ_j = R [e_j]×, flattened row-major
        e = np.zeros(3)
        e[j] = 1.0
        np.testing.assert_allclose(d_q_tangent[:, :, j], (value @ _cross_matrix(e)).reshape(30, 9), atol=1e-13)


def test_from_rpy_jacobians_agree_with_differences(batched):
    rng = np.random.default_rng(4)
    angles = rng.uniform(-3, 3, (25, 3))
    value, d_roll, d_pitch, d_yaw = batched.from_rpy_with_jacobians(*angles.T)
    assert d_roll.shape == (25, 4, 1)
    got = np.concatenate([d_roll, d_pitch, d_yaw], axis=-1)
    np.testing.assert_allclose(got, _central(lambda a: batched.from_rpy(*a.T), angles), atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(value, axis=-1), 1.0, atol=1e-14)


def test_numpy_functions_broadcast_fill_out_and_name_bad_arguments(batched):
    rng = np.random.default_rng(5)
    p, q = rng.normal(size=4), rng.normal(size=(3, 2, 4))
    out = np.empty((3, 2, 4))
    assert batched.multiply(p, q, out=out) is out
    np.testing.assert_allclose(out, _hamilton(np.broadcast_to(p, q.shape), q), atol=1e-14)
    assert batched.from_rpy(0.1, np.zeros(5), 0.2).shape == (5, 4)
    with pytest.raises(ValueError, match="multiply: q must have 4 components on the last axis; got shape"):
        batched.multiply(p, np.zeros((2, 3)))
    with pytest.raises(ValueError, match="multiply: out must be a float64 array of shape"):
        batched.multiply(p, q, out=np.empty((3, 4)))


def test_the_python_target_returns_tuples_and_names_bad_arguments(package):
    scalar = _import(package / "slides.py")
    assert scalar.multiply((0, 1, 0, 0), (0, 0, 1, 0)) == (0.0, 0.0, 0.0, 1.0)
    value, d_q = scalar.to_matrix_with_jacobians((1.0, 0.0, 0.0, 0.0))[:2]
    assert value == ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    assert len(d_q) == 9 and all(len(row) == 4 for row in d_q)
    with pytest.raises(ValueError, match="rotate: v must have 3 components; got 2"):
        scalar.rotate((1, 0, 0, 0), (1, 2))
    with pytest.raises(TypeError, match="from_rpy: pitch must be a number"):
        scalar.from_rpy(0.0, "up", 0.0)


def test_the_generated_test_file_passes(generated_tests):
    _assert_passed(generated_tests, "test_slides")


def _pytest(*paths: Path) -> dict[str, list[tuple[str, str, str]]]:
    """Run the generated test files in one pytest process: ``{file stem: [(test, outcome,
    message)]}`` (outcome ``passed``, ``failed``, ``error`` or ``skipped``), from its JUnit XML."""
    report = paths[0].parent / "generated-tests.xml"
    result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", f"--junitxml={report}",
                             *map(str, paths)], cwd=paths[0].parent, capture_output=True, text=True)
    outcomes: dict[str, list[tuple[str, str, str]]] = {p.stem: [] for p in paths}
    for case in ElementTree.parse(report).iter("testcase"):
        stem = next((part for part in case.get("classname", "").split(".") if part in outcomes), None)
        found = [(child.tag, child.get("message", "") + (child.text or "")) for child in case
                 if child.tag in ("failure", "error", "skipped")]
        outcome, message = found[0] if found else ("passed", "")
        outcomes.setdefault(stem or "?", []).append((case.get("name"), outcome.replace("failure", "failed"), message))
    if "?" in outcomes or result.returncode not in (0, 1):  # a file that did not even collect
        pytest.fail(f"the generated tests did not run: {result.stdout[-3000:]}")
    return outcomes


def _assert_passed(outcomes, stem: str) -> None:
    """Every test of the file ran and passed (none skipped: every target is available here)."""
    cases = outcomes[stem]
    assert cases, f"{stem}: no tests ran"
    bad = [(name, outcome, message[-1500:]) for name, outcome, message in cases if outcome != "passed"]
    assert not bad, f"{stem}: {bad}"


# -- the API itself ------------------------------------------------------------------------------


def test_argument_kinds_make_symbols_and_domains():
    q, v, m, t = Quaternion("q"), Vector("v", nonzero=True), Matrix3("m"), Scalar("t", interval=(0, 1))
    assert [s.name for s in q.symbols] == ["q_w", "q_x", "q_y", "q_z"] and q.w is q.symbols[0]
    assert v.z.name == "v_z" and v.domain.nonzero == (("v_x", "v_y", "v_z"),)
    assert q.domain.unit == (("q_w", "q_x", "q_y", "q_z"),) and Quaternion("p", unit=False).domain.nonzero
    assert m.size == 9 and m.matrix.shape == (3, 3) and m.symbols[5].name == "m_12"
    assert t.size == 0 and t.width == 1 and t.domain.intervals == (("t", 0.0, 1.0),)
    with pytest.raises(SpecError, match="argument 't': give at most one of interval, angle, positive"):
        Scalar("t", angle=True, positive=True)
    with pytest.raises(SpecError, match="argument 'q': symbols must be 4 sympy Symbols"):
        Quaternion("q", sp.symbols("a b c"))


def test_function_shapes_and_errors():
    q, t = Quaternion("q"), Scalar("t")
    f = Function("f", (q, t), sp.Matrix([[q.w, t.symbols[0]], [q.x, q.y]]), "a 2×2.", jacobians=("t",))
    assert f.output_shape == (2, 2) and f.output_size == 4
    assert Function("g", (t,), t.symbols[0] + 1, "scalar.").output_shape == ()
    with pytest.raises(SpecError, match="function 'h': arguments must be made with Quaternion"):
        Function("h", ("q",), q.w, "doc")
    with pytest.raises(SpecError, match="function 'h': symbol 'q_w' is bound by both 'q' and 'p'"):
        Function("h", (q, Quaternion("p", q.symbols)), q.w, "doc")
    with pytest.raises(SpecError, match="the expression contains f"):
        Function("h", (t,), sp.Function("f")(t.symbols[0]), "doc")


def test_report_counts_before_separate_and_shared(tmp_path):
    written = write_package(builtins()[1:2], tmp_path, targets=("python",), module="rot")
    report = next(p for p in written if p.name == "rot_operations.md").read_text(encoding="utf-8")
    row = next(line for line in report.splitlines() if line.startswith("| rotate |"))
    cells = [cell.strip() for cell in row.strip("| ").split(" | ")]
    before, separate, shared = (tuple(map(int, cell.split(" / "))) for cell in cells[2:5])
    assert before[0] > separate[0] >= shared[0] and separate[1] >= shared[1]
    assert "value, d_q, d_q_tangent, d_v" in row


def test_write_package_refuses_unknown_targets_and_bad_module_names(tmp_path):
    with pytest.raises(SpecError, match="targets must be some of python, numpy, numba, c; got"):
        write_package(builtins()[:1], tmp_path, targets=("rust",))
    with pytest.raises(SpecError, match="module name: 'my module' is not an ASCII identifier"):
        write_package(builtins()[:1], tmp_path, module="my module")
    with pytest.raises(SpecError, match="module name: 'random' would shadow the module"):
        write_package(builtins()[:1], tmp_path, module="random")


# -- the example spec and random round trips through every target --------------------------------


def test_the_example_spec_generates_a_package_whose_tests_pass(example, generated_tests):
    directory, printed = example
    assert "| attitude_residual | value, d_q, d_q_tangent, d_v |" in printed
    header = (directory / "attitude_residual.h").read_text(encoding="utf-8")
    assert "static inline void rotate_by_rotation_vector_with_jacobians(" in header
    assert "Removable singularity: for ‖w‖ <" in header
    _assert_passed(generated_tests, "test_attitude_residual")


KINDS = {
    "quaternion": lambda name: Quaternion(name),
    "vector": lambda name: Vector(name),
    "scalar": lambda name: Scalar(name, angle=True),
    "matrix3": lambda name: Matrix3(name),
}


@st.composite
def random_functions(draw):
    kinds = draw(st.lists(st.sampled_from(sorted(KINDS)), min_size=1, max_size=2))
    arguments = [KINDS[kind](f"a{k}") for k, kind in enumerate(kinds)]
    symbols = [s for a in arguments for s in a.symbols]
    picks = st.sampled_from(symbols)
    unary = st.sampled_from([sp.sin, sp.cos, lambda e: sp.sqrt(1 + e**2), lambda e: e**3, sp.exp])

    def term():
        return draw(unary)(draw(picks)) * draw(picks) + draw(st.integers(-3, 3))

    outputs = draw(st.integers(1, 3))
    entries = [term() + sum(a.symbols[0] for a in arguments) for _ in range(outputs)]  # every argument occurs
    expression = entries[0] if outputs == 1 else sp.Matrix(entries)
    jacobians = tuple(draw(st.lists(st.sampled_from([a.name for a in arguments]), unique=True, max_size=2)))
    return Function("random_formula", arguments, expression, "A random formula.", jacobians=jacobians)


@pytest.fixture(scope="module")
def random_packages(tmp_path_factory):
    """Packages of random formulas drawn by hypothesis (the simplest formula, then random ones),
    each written here and tested in the one pytest process of ``generated_tests``."""
    tests = []

    @given(random_functions())
    @settings(max_examples=RANDOM_FORMULAS, deadline=None, database=None)
    def write(function):
        module = f"rand{len(tests)}"
        directory = tmp_path_factory.mktemp(module)
        write_package([function], directory, module=module)
        tests.append((directory / f"test_{module}.py", function))

    write()
    return tests


#: how many random formulas round-trip through every target
RANDOM_FORMULAS = 2


def test_random_formulas_round_trip_through_every_target(random_packages, generated_tests):
    assert len(random_packages) == RANDOM_FORMULAS
    for path, function in random_packages:
        cases = generated_tests[path.stem]
        assert cases and all(outcome == "passed" for _, outcome, _ in cases), (function.expression, cases)


@pytest.mark.parametrize("text", ["y/x**2", "-1/x**2", "-y*x**2/(x + 1)**2", "2/x**2 - 1/y**2", "x**-3"])
def test_squares_in_denominators_print_as_grouped_products(text):
    from quatlearn.codegen import numpy as numpy_target
    from quatlearn.codegen import python as python_target

    x, y = sp.symbols("x y")
    expression = sp.sympify(text, locals={"x": x, "y": y})
    for printer in (python_target.ScalarPrinter(), numpy_target.BatchedPrinter()):
        printed = printer.doprint(expression)
        assert eval(printed, {"x": 1.7, "y": -0.3}) == pytest.approx(float(expression.subs({x: 1.7, y: -0.3})))


def test_a_precondition_is_checked_by_every_target(tmp_path):
    """1/(t − s) may divide by zero anywhere in the domain: a checked precondition, no 0/0."""
    t, s = Scalar("t"), Scalar("s")
    f = Function("ratio", (t, s), sp.Matrix([1 / (t.symbols[0] - s.symbols[0]), t.symbols[0]]), "1/(t − s).",
                 jacobians=("t",))
    write_package([f], tmp_path, module="ratio_package")
    scalar, batched = _import(tmp_path / "ratio_package.py"), _import(tmp_path / "ratio_package_numpy.py")
    loops = _import(tmp_path / "ratio_package_numba.py")
    assert "Precondition (checked): s - t ≠ 0." in (tmp_path / "ratio_package.py").read_text(encoding="utf-8")
    with pytest.raises(ValueError, match="ratio: requires s - t ≠ 0"):
        scalar.ratio(1.0, 1.0)
    with pytest.raises(ValueError, match=r"ratio_with_jacobians: requires s - t ≠ 0; fails at 1 of 3 rows"):
        batched.ratio_with_jacobians(np.array([1.0, 2.0, 3.0]), 2.0)
    for parallel in (False, True):
        with pytest.raises(ValueError, match="ratio: requires s - t ≠ 0; fails at 2 of 4 rows"):
            loops.ratio(np.array([1.0, 2.0, 2.0, 0.5]), np.array([0.0, 2.0, 2.0, 1.0]), parallel=parallel)
    np.testing.assert_allclose(loops.ratio(np.array([3.0]), np.array([1.0])), [[0.5, 3.0]])
    flat = [np.array([2.0]), np.array([2.0]), np.full(2, 7.0)]
    assert loops.ratio_serial(*flat) == 1 and np.isnan(flat[2]).all(), "a failed row is NaN, counted"
    import ctypes
    import shutil

    compiler = shutil.which("cc") or pytest.skip("no C compiler")
    source = tmp_path / "use.c"
    source.write_text('#include "ratio_package.h"\n'
                      "int call(double t, double s, double *out) { return ratio(t, s, out); }\n", encoding="utf-8")
    subprocess.run([compiler, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-shared", "-fPIC",
                    f"-I{tmp_path}", str(source), "-o", str(tmp_path / "libuse.so"), "-lm"], check=True)
    library = ctypes.CDLL(str(tmp_path / "libuse.so"))
    library.call.argtypes = [ctypes.c_double, ctypes.c_double, ctypes.POINTER(ctypes.c_double)]
    out = np.full(2, 7.0)
    pointer = out.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    assert library.call(1.0, 1.0, pointer) == 1 and np.all(out == 7.0), "out untouched"
    assert library.call(3.0, 1.0, pointer) == 0 and out.tolist() == [0.5, 3.0]


def test_removable_singularities_round_trip_through_every_target(removable, generated_tests):
    """The branch and its neighbourhood in every target (the generated test checks them)."""
    header = (removable / "removable.h").read_text(encoding="utf-8")
    assert "if ((s - 1)*(s - 1) < " in header and "if (t*t < " in header
    _assert_passed(generated_tests, "test_removable")
