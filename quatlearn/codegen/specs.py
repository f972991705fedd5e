"""quatlearn's own generated functions: each a public :class:`~quatlearn.codegen.api.Function`.

Every numeric formula in quatlearn is one entry of :func:`specs`: a function name, the
derivation and the key in its ``results`` (``Function.from_derivation``), and the arguments
as the public argument kinds (:func:`~quatlearn.codegen.api.Quaternion` …) binding the
slide symbols. Vectors and 3×3 matrices are flat on the last axis (a matrix is its nine
entries, row-major), so every target sees the same shapes: ``(k,)`` components or a scalar.
They are checked as a user's functions are (``_validate_spec``): symbols bound, names
valid in every target, real on the declared domain, declared degrees proved.

Some entries are building blocks rather than public functions (``from_matrix_w`` is one
branch of Shepperd's method): the numeric layers (``quatlearn.scalar``,
``quatlearn.numeric``, the C header's public part) add the control flow around them.
Their domains are where those layers call them (a Shepperd branch where its component is
the largest, so its square root is of at least 1).

An entry may declare its function *homogeneous* in an argument: ``f(s·a) = s^k f(a)`` for
every ``s > 0``, with degree ``k`` (``norm``: 1, ``inverse``: −1, ``normalize``: 0).
Each declaration is proved (``homogeneity.py``) and the emitters use it to evaluate
far from 1 without overflow or underflow: scale the argument by an exact power of two,
evaluate, scale the result by that power to the ``k``. Only entries whose formulas sum
squares of an argument declare it (elsewhere the plain evaluation is already safe).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..derive.symbols import (
    axis_angle_symbols,
    matrix_symbols,
    point_symbols,
    quaternion_symbols,
    rpy_symbols,
)
from ..domains import Domain
from .api import Function, Input, Matrix3, Quaternion, Scalar, Vector

__all__ = ["specs"]


def _quaternion(name: str, suffix: str = "", unit: bool = False) -> Input:
    """Any non-zero quaternion unless ``unit`` (the slerp inputs)."""
    return Quaternion(name, quaternion_symbols(suffix), unit=unit, doc="(w, x, y, z)")


def _angle(name: str, symbol: sp.Symbol, doc: str) -> Input:
    return Scalar(name, symbol, angle=True, doc=doc)


def _row(name: str, derivation: str, result: str, arguments, summary: str, **options) -> Function:
    return Function.from_derivation(name, derivation, result, arguments, summary, **options)


def _entries(branch: str | None = None) -> Domain:
    """A rotation matrix's entries, each in (−1, 1), as a box; for Shepperd's branch
    ``branch`` the diagonal's signs also make its square root's argument
    (1 ± m00 ± m11 ± m22 = 4·branch²) at least 1, as where the branch is taken."""
    signs = {"w": "+++", "x": "+--", "y": "-+-", "z": "--+", None: "   "}[branch]
    intervals = []
    for r in range(3):
        for c in range(3):
            sign = signs[r] if r == c else " "
            intervals.append((f"m{r}{c}", 0.0 if sign == "+" else -1.0, 0.0 if sign == "-" else 1.0))
    return Domain(intervals=tuple(intervals))


@lru_cache(maxsize=1)
def specs() -> tuple[Function, ...]:
    """Every generated function, in a fixed order (the order of the generated files)."""
    q, p, q2 = _quaternion("q"), _quaternion("p", "1"), _quaternion("q", "2")
    (ax, ay, az), beta = axis_angle_symbols()
    phi, theta, psi = rpy_symbols()
    omega, t = sp.Symbol("Omega", real=True), sp.Symbol("t", real=True)
    vector = Vector("v", point_symbols(), doc="(x, y, z)")
    axis = Vector("axis", (ax, ay, az), nonzero=True, doc="(x, y, z)", noun="an axis (x, y, z)")
    matrix = Matrix3("m", tuple(matrix_symbols()), doc="(m00, m01, …, m22), row-major",
                     layout="(..., 3, 3), rotation matrices")
    unscaled = (("q", 0),)  # the function ignores the magnitude of q
    q0, q1 = _quaternion("q0", "0", unit=True), _quaternion("q1", "1", unit=True)
    fraction = Scalar("fraction", t, interval=(0.0, 1.0), doc="t in [0, 1]")
    return (
        _row("multiply", "product", "product", (p, q2), "Hamilton product p q."),
        _row("conjugate", "inverse", "conjugate", (q,), "Conjugate q*."),
        _row("norm", "inverse", "norm", (q,), "Magnitude ‖q‖.", degrees=(("q", 1),)),
        _row("inverse", "inverse", "inverse", (q,), "Inverse q*/‖q‖² (q ≠ 0).", degrees=(("q", -1),)),
        _row("normalize", "normalize", "normalized", (q,), "q/‖q‖ (q ≠ 0).", degrees=unscaled),
        _row("rotate", "point-rotation", "rotated_cross_form", (q, vector),
             "Vector part of q (0, v) q⁻¹ (q ≠ 0).", degrees=(("q", 0), ("v", 1))),
        _row("to_matrix", "rotation-matrix", "matrix_any_norm", (q,),
             "Rotation matrix of q, row-major (q ≠ 0).", degrees=unscaled),
        _row("from_axis_angle", "axis-angle", "quaternion_any_axis",
             (axis, _angle("angle", beta, "angle in radians")),
             "cos(β/2) + sin(β/2) a/‖a‖ (a ≠ 0).", degrees=(("axis", 0),)),
        _row("from_rpy", "rpy-to-quaternion", "quaternion",
             (_angle("roll", phi, "about x, radians"), _angle("pitch", theta, "about y, radians"),
              _angle("yaw", psi, "about z, radians")),
             "q_z(yaw) q_y(pitch) q_x(roll) (slide 13)."),
        _row("to_rpy_regular", "rpy-half-angles", "rpy", (q,),
             "(roll, pitch, yaw) from the half-angle sums roll ± yaw; any non-zero q.", degrees=unscaled),
        _row("lock_terms", "rpy-half-angles", "lock_terms", (q,),
             "((w−y)² + (x+z)², (w+y)² + (x−z)²)/‖q‖²: 1 ∓ sin(pitch); 0 at gimbal lock.", degrees=unscaled),
        _row("gimbal_north", "quaternion-to-rpy", "gimbal_north", (q,), "(roll, π/2, 0) at pitch = +90°."),
        _row("gimbal_south", "quaternion-to-rpy", "gimbal_south", (q,), "(roll, −π/2, 0) at pitch = −90°."),
        _row("orthogonality_residual", "matrix-to-quaternion", "orthogonality_residual", (matrix,),
             "mᵀm − I, row-major (zero for a rotation).", domain=_entries()),
        _row("determinant", "matrix-to-quaternion", "determinant", (matrix,), "det m.", domain=_entries()),
        _row("four_squares", "matrix-to-quaternion", "four_squares", (matrix,),
             "(4w², 4x², 4y², 4z²) of the rotation m: Shepperd's branch is the largest.", domain=_entries()),
        *(
            _row(f"from_matrix_{part}", "matrix-to-quaternion", f"branch_{part}", (matrix,),
                 f"Shepperd's branch where |{part}| is the largest component.", domain=_entries(part))
            for part in "wxyz"
        ),
        _row("rotation_angle", "axis-angle-from-quaternion", "angle", (q,),
             "2 atan2(‖v‖, w), in [0, 2π].", degrees=unscaled),
        _row("rotation_axis", "axis-angle-from-quaternion", "axis", (q,), "v/‖v‖ (v ≠ 0).", degrees=unscaled),
        _row("dot", "slerp", "cos_omega", (q0, q1), "q0 · q1."),
        _row("slerp_angle", "slerp", "omega", (q0, q1), "Ω = acos(q0 · q1), unit q0, q1."),
        _row("slerp_formula", "slerp", "slerp",
             (q0, q1, fraction, Scalar("omega", omega, positive=True, doc="angle, radians")),
             "(sin((1−t)Ω) q0 + sin(tΩ) q1)/sin Ω (Ω ≠ 0)."),
        _row("slerp_small_angle", "slerp", "small_angle", (q0, q1, fraction),
             "The Ω → 0 limit of the slerp formula: (1 − t) q0 + t q1."),
        *_euler_specs(matrix),
        _row("random_quaternion_xyzw", "uniform-rotation", "quaternion_xyzw",
             tuple(Scalar(n, sp.Symbol(n, real=True), interval=(0.0, 1.0), doc="uniform in [0, 1]")
                   for n in ("u0", "u1", "u2")),
             "Shoemake's uniformly random unit quaternion, (x, y, z, w).", targets=("python",)),
    )


def _euler_specs(matrix: Input) -> tuple[Function, ...]:
    """The ``euler-angles`` results that ``quatlearn.tf`` needs, on single values."""
    from ..derive.euler import angle_symbols

    a_i, a_j, a_k = angle_symbols()
    angles = (
        _angle("ai", a_i, "first angle, radians"),
        _angle("aj", a_j, "second angle, radians"),
        _angle("ak", a_k, "third angle, radians"),
    )
    rows = (
        ("euler_quaternion_tait_bryan", "quaternion_tait_bryan", angles, "(w, x, y, z) of 'sxyz'."),
        ("euler_quaternion_proper", "quaternion_proper", angles, "(w, x, y, z) of 'sxyx'."),
        ("euler_matrix_tait_bryan", "matrix_tait_bryan", angles, "Rotation matrix of 'sxyz'."),
        ("euler_matrix_proper", "matrix_proper", angles, "Rotation matrix of 'sxyx'."),
        ("euler_angles_tait_bryan", "angles_tait_bryan", (matrix,), "'sxyz' angles of m."),
        ("euler_angles_tait_bryan_locked", "angles_tait_bryan_locked", (matrix,),
         "'sxyz' angles of m at cos(aj) = 0."),
        ("euler_angles_proper", "angles_proper", (matrix,), "'sxyx' angles of m."),
        ("euler_angles_proper_locked", "angles_proper_locked", (matrix,),
         "'sxyx' angles of m at sin(aj) = 0."),
        ("euler_cos_tait_bryan", "cos_tait_bryan", (matrix,), "|cos aj| of 'sxyz' from m."),
        ("euler_sin_proper", "sin_proper", (matrix,), "|sin aj| of 'sxyx' from m."),
        ("tf_pitch_solutions", "tf_pitch_solutions", (matrix,), "tf getRPY's two pitches."),
        ("tf_roll_yaw", "tf_roll_yaw", (matrix, _angle("pitch", a_j, "radians")),
         "tf getRPY's roll and yaw for one pitch."),
        ("tf_locked_down", "tf_locked_down", (matrix,), "tf getRPY at m20 = −1 (pitch +90°)."),
        ("tf_locked_up", "tf_locked_up", (matrix,), "tf getRPY at m20 = +1 (pitch −90°)."),
    )
    return tuple(_row(name, "euler-angles", result, arguments, summary, targets=("python",),
                      domain=_entries() if matrix in arguments else None)
                 for name, result, arguments, summary in rows)
