"""TEMPORARY — the euler-angles results evaluated with ``sympy.lambdify``, until codegen emits them.

Each function here has the name, arguments and return shape its generated counterpart
in ``quatlearn/_generated/scalar.py`` will have (the codegen rows are proposed in the
report for issue 4). When they exist, ``quatlearn.tf`` imports them from there and this
module is deleted. sympy is imported on first call only, so ``import quatlearn.tf`` stays
light.

Arguments: ``ai, aj, ak`` are the angles (radians); ``m`` is a 3×3 matrix as three rows.
"""

from __future__ import annotations

from functools import cache

__all__ = [
    "euler_quaternion_tait_bryan",
    "euler_quaternion_proper",
    "euler_matrix_tait_bryan",
    "euler_matrix_proper",
    "euler_angles_tait_bryan",
    "euler_angles_tait_bryan_locked",
    "euler_angles_proper",
    "euler_angles_proper_locked",
    "euler_cos_tait_bryan",
    "euler_sin_proper",
    "tf_pitch_solutions",
    "tf_roll_yaw",
    "tf_locked_down",
    "tf_locked_up",
]


@cache
def _compiled(result: str, takes_pitch: bool = False):
    import sympy as sp

    from ..derive import get
    from ..derive.euler import angle_symbols
    from ..derive.symbols import matrix_symbols

    value = get("euler-angles").results[result]
    a_i, a_j, a_k = angle_symbols()
    symbols = list(matrix_symbols()) + ([a_j] if takes_pitch else [])
    if not value.free_symbols <= set(symbols):
        symbols = [a_i, a_j, a_k]
    entries = list(value) if isinstance(value, sp.MatrixBase) else [value]
    return sp.lambdify(symbols, entries, modules="math"), getattr(value, "shape", ())


def _call(result: str, *arguments: float, takes_pitch: bool = False):
    function, shape = _compiled(result, takes_pitch)
    values = tuple(float(v) for v in function(*arguments))
    if shape == (3, 3):
        return values[0:3], values[3:6], values[6:9]
    return values if shape else values[0]


def _rows(m) -> list[float]:
    return [float(entry) for row in m for entry in row]


def euler_quaternion_tait_bryan(ai: float, aj: float, ak: float) -> tuple[float, ...]:
    return _call("quaternion_tait_bryan", ai, aj, ak)


def euler_quaternion_proper(ai: float, aj: float, ak: float) -> tuple[float, ...]:
    return _call("quaternion_proper", ai, aj, ak)


def euler_matrix_tait_bryan(ai: float, aj: float, ak: float):
    return _call("matrix_tait_bryan", ai, aj, ak)


def euler_matrix_proper(ai: float, aj: float, ak: float):
    return _call("matrix_proper", ai, aj, ak)


def euler_angles_tait_bryan(m) -> tuple[float, ...]:
    return _call("angles_tait_bryan", *_rows(m))


def euler_angles_tait_bryan_locked(m) -> tuple[float, ...]:
    return _call("angles_tait_bryan_locked", *_rows(m))


def euler_angles_proper(m) -> tuple[float, ...]:
    return _call("angles_proper", *_rows(m))


def euler_angles_proper_locked(m) -> tuple[float, ...]:
    return _call("angles_proper_locked", *_rows(m))


def euler_cos_tait_bryan(m) -> float:
    return _call("cos_tait_bryan", *_rows(m))


def euler_sin_proper(m) -> float:
    return _call("sin_proper", *_rows(m))


def tf_pitch_solutions(m) -> tuple[float, float]:
    return _call("tf_pitch_solutions", *_rows(m))


def tf_roll_yaw(m, pitch: float) -> tuple[float, float]:
    return _call("tf_roll_yaw", *_rows(m), pitch, takes_pitch=True)


def tf_locked_down(m) -> tuple[float, ...]:
    return _call("tf_locked_down", *_rows(m))


def tf_locked_up(m) -> tuple[float, ...]:
    return _call("tf_locked_up", *_rows(m))
