"""Slides 8–12: rotation quaternions, rotating a point, the rotation matrix — and back.

``axis-angle`` builds ``cos(β/2) + sin(β/2) a`` (slides 8–9); ``point-rotation`` the
sandwich ``q P_A q*`` (slide 10); ``rotation-matrix`` reorganises slide 11's matrix
product into slide 12's 3×3 matrix; ``matrix-to-quaternion`` inverts it with
Shepperd's method (beyond the slides).
"""

from __future__ import annotations

from functools import partial

import sympy as sp

from . import get, slides
from ._core import Derivation
from .quaternion import conjugate, hamilton, norm_squared, pure, simplify_unit
from .symbols import (
    axis_angle_symbols,
    matrix_symbols,
    point_symbols,
    quaternion_symbols,
    quaternion_vector,
)

_COMPONENTS = ("w", "x", "y", "z")


def derive_axis_angle() -> Derivation:
    """``q = cos(β/2) + sin(β/2) a`` and its unit norm for a unit axis (slides 8–9)."""
    d = Derivation("axis-angle", "The rotation quaternion of an axis and an angle", slides=(8, 9))
    (ax, ay, az), beta = axis_angle_symbols()
    half = beta / 2
    axis = d.given("a unit axis a as a pure quaternion", pure((ax, ay, az)))
    q = d.step(
        "slide 8: q = cos(β/2) + sin(β/2) a, written as a column (w, x, y, z)",
        sp.cos(half) * sp.Matrix([1, 0, 0, 0]) + sp.sin(half) * axis,
        why="the vector a supplies the i, j, k components",
    )
    d.claim("slide 9 reads off the components", q, slides.slide_9_axis_angle())
    squared = d.step("its squared magnitude", norm_squared(q), why="slide 7's magnitude, squared")
    d.claim(
        "‖q‖² = cos²(β/2) + sin²(β/2) ‖a‖²",
        squared,
        sp.cos(half) ** 2 + sp.sin(half) ** 2 * (ax**2 + ay**2 + az**2),
    )
    d.claim(
        "for a unit axis (a_z² = 1 − a_x² − a_y²) q is a unit quaternion",
        squared.subs(az**2, 1 - ax**2 - ay**2),
        1,
        why="cos² + sin² = 1",
    )
    d.claim(
        "a full turn β + 2π gives −q: q and −q describe the same rotation",
        q.subs(beta, beta + 2 * sp.pi),
        -q,
    )
    length = sp.sqrt(ax**2 + ay**2 + az**2)
    any_axis = d.step(
        "for an axis of any non-zero length, divide it by its length first",
        q.subs({ax: ax / length, ay: ay / length, az: az / length}, simultaneous=True),
    )
    d.claim("then q is a unit quaternion for every non-zero axis", norm_squared(any_axis), 1)
    return d.conclude(
        "quaternion",
        {"quaternion": q, "quaternion_any_axis": any_axis},
        slide_formula=slides.slide_9_axis_angle(),
    )


def derive_point_rotation() -> Derivation:
    """``P_B = q P_A q*`` for a pure ``P_A``; real part 0, ``q⁻¹ = q*`` for unit ``q`` (slide 10)."""
    d = Derivation("point-rotation", "Rotating a point: the sandwich q P q*", slides=(10,))
    q = quaternion_vector()
    unit = partial(simplify_unit, q=q)
    point = point_symbols()
    p = d.given("the point P_A as a quaternion with real part 0", pure(point))
    left = d.step("multiply q P_A", hamilton(q, p), why="the Hamilton product of slide 5")
    rotated = d.step("then (q P_A) q*", hamilton(left, conjugate(q)))
    d.claim(
        "the real part is 0 for every q: the result is again a point",
        rotated[0],
        0,
        why="the terms cancel in pairs",
    )
    d.claim(
        "q q* = 1 for a unit q",
        hamilton(q, conjugate(q)),
        sp.Matrix([1, 0, 0, 0]),
        why="q q* = ‖q‖² and w² + x² + y² + z² = 1",
        simplify=unit,
    )
    inverse = get("inverse").results["inverse"]
    d.claim(
        "so for a unit q the inverse of slide 7 is the conjugate: q⁻¹ = q*",
        inverse.subs(norm_squared(q), 1),
        conjugate(q),
        why="set ‖q‖² = 1 in q⁻¹ = q*/‖q‖²",
    )
    vector = sp.Matrix(rotated[1:])
    d.claim(
        "‖q P_A q*‖ = ‖q‖² ‖P_A‖ for every q",
        norm_squared(vector),
        norm_squared(q) ** 2 * norm_squared(sp.Matrix(point)),
    )
    d.claim(
        "so a unit q keeps the length of the vector",
        norm_squared(vector),
        norm_squared(sp.Matrix(point)),
        why="w² + x² + y² + z² = 1",
        simplify=unit,
    )
    sandwich = d.step("for any non-zero q use the true inverse: q P_A q⁻¹", hamilton(left, inverse))
    d.claim("its real part is 0 too", sandwich[0], 0)
    any_norm = d.step(
        "over the common denominator: q P_A q⁻¹ = q P_A q* / ‖q‖²",
        sp.Matrix(sandwich[1:]).applyfunc(sp.together),
    )
    d.claim("which is the unit-q result divided by ‖q‖²", any_norm, vector / norm_squared(q))
    k = sp.Symbol("k", positive=True)
    scaled = {c: k * c for c in q}
    d.claim(
        "any non-zero multiple k q gives the same rotation",
        any_norm.subs(scaled, simultaneous=True),
        any_norm,
    )
    u, v = sp.Matrix(q[1:]), sp.Matrix(point)
    w = q[0]
    d.claim(
        "in vector form: q P_A q* = (w² − u·u) v + 2 (u·v) u + 2w (u × v), with u the vector "
        "part of q",
        vector,
        (w**2 - u.dot(u)) * v + 2 * u.dot(v) * u + 2 * w * u.cross(v),
    )
    d.claim(
        "u × (u × v) = (u·v) u − (u·u) v turns it into ‖q‖² v + 2w (u × v) + 2 u × (u × v)",
        vector,
        norm_squared(q) * v + 2 * w * u.cross(v) + 2 * u.cross(u.cross(v)),
    )
    t = 2 * u.cross(v)
    cross_form = d.step(
        "so q P_A q⁻¹ = v + (w t + u × t)/‖q‖² with t = 2 u × v: two cross products, "
        "about half the multiplications of the expanded matrix form",
        v + (w * t + u.cross(t)) / norm_squared(q),
    )
    d.claim("the same as the expanded form", cross_form, any_norm)
    return d.conclude(
        "rotated",
        {"rotated": rotated, "rotated_any_norm": any_norm, "rotated_cross_form": cross_form},
    )


def _tidy(expr: sp.Expr) -> sp.Expr:
    """Split off the constant and factor the rest: ``1 - 2*y**2 - 2*z**2`` → ``1 - 2*(y**2 + z**2)``."""
    constant, rest = sp.expand(expr).as_coeff_Add()
    return constant + sp.factor(rest)


def derive_rotation_matrix() -> Derivation:
    """Slide 11's matrix product reorganised into slide 12's 3×3 rotation matrix."""
    d = Derivation("rotation-matrix", "The equivalent rotation matrix", slides=(11, 12))
    q = quaternion_vector()
    point = sp.Matrix(point_symbols())
    w1, x1, y1, z1 = quaternion_symbols("1")
    left = d.given(
        "the left-multiplication matrix L(q1) of slide 6", get("product-matrix").results["left"]
    )
    q_factor, p_factor, star_factor = slides.slide_11_factors()
    of_q = d.step("L(q): put q's components in", left.subs(dict(zip((w1, x1, y1, z1), q))))
    d.claim("it is slide 11's first factor", of_q, q_factor)
    of_p = d.step(
        "L(P_A): put the pure quaternion P_A in",
        left.subs(dict(zip((w1, x1, y1, z1), pure(point)))),
    )
    d.claim("it is slide 11's second factor", of_p, p_factor)
    d.claim("the last factor is q* as a column", conjugate(q), star_factor)
    product = d.step(
        "multiply slide 11's factors: L(q) L(P_A) q*",
        (of_q * of_p * conjugate(q)).applyfunc(sp.expand),
    )
    rotated = get("point-rotation").results["rotated"]
    d.claim("it is the sandwich q P_A q* of slide 10", product, rotated)
    vector = sp.Matrix(product[1:])
    homogeneous = d.step(
        "every entry of the vector part is linear in P_A: R is the Jacobian in (x_A, y_A, z_A)",
        vector.jacobian(point).applyfunc(_tidy),
    )
    d.claim("R P_A is the vector part of q P_A q*", homogeneous * point, vector)
    d.claim("it is slide 12's matrix", homogeneous, slides.slide_12_rotation_matrix())
    unit = partial(simplify_unit, q=q)
    d.claim(
        "Rᵀ R = ‖q‖⁴ I for every q",
        homogeneous.T * homogeneous,
        norm_squared(q) ** 2 * sp.eye(3),
    )
    d.claim("so Rᵀ R = I for a unit q", homogeneous.T * homogeneous, sp.eye(3), simplify=unit)
    d.claim("det R = ‖q‖⁶ for every q", homogeneous.det(), norm_squared(q) ** 3)
    d.claim("so det R = 1 for a unit q: a proper rotation", homogeneous.det(), 1, simplify=unit)
    any_norm = d.step(
        "for any non-zero q divide by ‖q‖² (tf does this): the matrix of q P_A q⁻¹",
        homogeneous / norm_squared(q),
    )
    d.claim(
        "it maps P_A to the vector part of q P_A q⁻¹",
        any_norm * point,
        get("point-rotation").results["rotated_any_norm"],
    )
    matrix_unit = d.step(
        "for a unit q replace w² by 1 − x² − y² − z²: the diagonal becomes 1 − 2(y² + z²), …",
        homogeneous.applyfunc(lambda e: _tidy(unit(e))),
        why="w² + x² + y² + z² = 1",
    )
    d.claim(
        "Rᵀ R = I for a unit q in this form too",
        matrix_unit.T * matrix_unit,
        sp.eye(3),
        simplify=unit,
    )
    return d.conclude(
        "matrix",
        {"matrix": homogeneous, "matrix_any_norm": any_norm, "matrix_unit": matrix_unit},
        slide_formula=slides.slide_12_rotation_matrix(),
    )


def _shepperd_combinations(
    m: sp.Matrix,
) -> tuple[dict[str, sp.Expr], dict[tuple[str, str], sp.Expr]]:
    """Shepperd's combinations of matrix entries: diagonal ones → 4c², off-diagonal ones → 4cd."""
    diagonal = {
        "w": 1 + m[0, 0] + m[1, 1] + m[2, 2],
        "x": 1 + m[0, 0] - m[1, 1] - m[2, 2],
        "y": 1 - m[0, 0] + m[1, 1] - m[2, 2],
        "z": 1 - m[0, 0] - m[1, 1] + m[2, 2],
    }
    off = {
        ("w", "x"): m[2, 1] - m[1, 2],
        ("w", "y"): m[0, 2] - m[2, 0],
        ("w", "z"): m[1, 0] - m[0, 1],
        ("x", "y"): m[1, 0] + m[0, 1],
        ("x", "z"): m[0, 2] + m[2, 0],
        ("y", "z"): m[2, 1] + m[1, 2],
    }
    return diagonal, off


def _difference(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    """``a − (b)`` kept unevaluated, so that a step shows which combinations it subtracts."""
    return sp.Add(a, sp.Mul(-1, b, evaluate=False), evaluate=False)


def _pair(c: str, e: str) -> tuple[str, str]:
    return (c, e) if _COMPONENTS.index(c) < _COMPONENTS.index(e) else (e, c)


#: Exact rational unit quaternions (Pythagorean quadruples) for the branch checks: for each
#: branch, one general rotation with that component largest, and (for x, y, z) a 180° turn.
_GENERAL = {
    "w": (4, 1, -2, 2),
    "x": (-1, 4, 2, -2),
    "y": (2, -2, 4, 1),
    "z": (-2, 2, -1, 4),
}
_HALF_TURN = {"x": (0, 6, -2, 3), "y": (0, 3, 6, -2), "z": (0, -2, 3, 6)}


def derive_matrix_to_quaternion() -> Derivation:
    """Rotation matrix → quaternion by Shepperd's method: four branches (beyond the slides)."""
    d = Derivation("matrix-to-quaternion", "From a rotation matrix back to a quaternion", slides=())
    q = quaternion_vector()
    named = dict(zip(_COMPONENTS, q))
    unit = partial(simplify_unit, q=q)
    m = d.given("a rotation matrix with entries m00 … m22", matrix_symbols())
    matrix_unit = d.given(
        "the rotation matrix of a unit q", get("rotation-matrix").results["matrix_unit"]
    )
    of_q = dict(zip(m, matrix_unit))
    diagonal, off = _shepperd_combinations(m)
    for c, combination in diagonal.items():
        d.claim(
            f"{combination} = 4{c}²",
            combination.subs(of_q),
            4 * named[c] ** 2,
            why="substitute R(q) and use w² + x² + y² + z² = 1",
            simplify=unit,
        )
    for (c, e), combination in off.items():
        d.claim(
            f"{combination} = 4{c}{e}",
            combination.subs(of_q),
            4 * named[c] * named[e],
            why="substitute R(q)",
        )
    d.claim(
        "the four diagonal combinations add up to 4, so the largest is at least 1",
        sp.Add(*diagonal.values(), evaluate=False),
        4,
        why="4(w² + x² + y² + z²) = 4: the largest component has c² ≥ 1/4",
    )
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    for c, entry in zip(("x", "y", "z"), (m[0, 0], m[1, 1], m[2, 2])):
        d.claim(
            f"4w² − 4{c}² = 2(tr R − {entry}): comparing tr R with the diagonal finds the largest",
            _difference(diagonal["w"], diagonal[c]),
            2 * (trace - entry),
        )
    d.claim(
        "4x² − 4y² = 2(m00 − m11) (and likewise for the other pairs)",
        _difference(diagonal["x"], diagonal["y"]),
        2 * (m[0, 0] - m[1, 1]),
    )
    half_turn = d.step(
        "a 180° turn about x, q = i, has the matrix diag(1, −1, −1)",
        matrix_unit.subs(dict(zip(q, (0, 1, 0, 0)))),
    )
    d.claim(
        "there 1 + tr R = 4w² = 0: a single formula dividing by 4w would divide by zero",
        diagonal["w"].subs(dict(zip(m, half_turn))),
        0,
    )
    s = sp.Symbol("s", positive=True)
    branches = {}
    for c in _COMPONENTS:
        component = named[c]
        roots = sp.solve(sp.Eq(4 * component**2, diagonal[c]), component)
        (value,) = [r for r in roots if not r.could_extract_minus_sign()]
        d.step(
            f"{c}-branch ({c} largest): solve 4{c}² = {diagonal[c]}, taking {c} > 0",
            sp.Eq(component, value),
            why="q and −q are the same rotation, so choose the sign",
        )
        entries = {c: value}
        for e in _COMPONENTS:
            if e != c:
                (solved,) = sp.solve(sp.Eq(4 * component * named[e], off[_pair(c, e)]), named[e])
                entries[e] = solved.subs(component, value)
        branch = d.step(
            f"{c}-branch: divide the off-diagonal combinations by 4{c}",
            sp.Matrix([entries[e] for e in _COMPONENTS]),
        )
        radicand = diagonal[c]
        in_s = sp.Matrix([s / 4 if e == c else off[_pair(c, e)] / s for e in _COMPONENTS])
        d.claim(
            f"{c}-branch in Shepperd's form: {c} = s/4, the others (combination)/s, "
            f"with s = 2√({radicand})",
            branch,
            in_s.subs(s, 2 * sp.sqrt(radicand)),
        )
        d.claim(
            f"{c}-branch on R(q): s² = 4({radicand}) = 16{c}², so s = 4{c} when {c} > 0",
            (2 * sp.sqrt(radicand.subs(of_q))) ** 2,
            16 * component**2,
            simplify=unit,
        )
        d.claim(
            f"{c}-branch gives back q from R(q) when {c} > 0 (s = 4{c})",
            in_s.subs(of_q).subs(s, 4 * component),
            q,
            simplify=sp.cancel,
        )
        samples = [_GENERAL[c]] + ([_HALF_TURN[c]] if c in _HALF_TURN else [])
        for sample in samples:
            length = sp.sqrt(sum(sp.Integer(v) ** 2 for v in sample))
            exact = sp.Matrix(sample) / length
            at_sample = {entry: value.subs(dict(zip(q, exact))) for entry, value in of_q.items()}
            turn = "a 180° turn" if exact[0] == 0 else "a rotation"
            d.claim(
                f"{c}-branch at {turn} q = {tuple(exact)}: exact square roots, q comes back",
                branch.subs(at_sample),
                exact,
            )
        branches[c] = branch
    d.step(
        "why branch on the largest: the divisor s = 4|c| of the chosen branch is at least 2, "
        "so rounding errors in R are never amplified; a single formula (say w = √(1 + tr R)/2) "
        "divides by w, which is 0 at every 180° turn and tiny near one",
        sp.Ge(4 * sp.Max(*(c**2 for c in q)), 1),
    )
    four_squares = d.step(
        "choose the branch: the largest of 4w², 4x², 4y², 4z², read off the matrix",
        sp.Matrix([diagonal[c] for c in _COMPONENTS]),
    )
    residual = d.step(
        "only a rotation has a quaternion: mᵀm − I must vanish (numeric code tests it "
        "within a tolerance before choosing a branch)",
        (m.T * m - sp.eye(3)).applyfunc(sp.expand),
    )
    determinant = d.step("and det m must be 1 (det m = −1 is a reflection)", m.det())
    d.claim(
        "R(q) passes both tests for a unit q: mᵀm − I = 0",
        residual.subs(of_q),
        sp.zeros(3, 3),
        simplify=unit,
    )
    d.claim("and det R(q) = 1", determinant.subs(of_q), 1, simplify=unit)
    branch_matrix = sp.Matrix.hstack(*(branches[c] for c in _COMPONENTS))
    return d.conclude(
        "branches",
        {
            "branches": branch_matrix,
            **{f"branch_{c}": branches[c] for c in _COMPONENTS},
            "four_squares": four_squares,
            "orthogonality_residual": residual,
            "determinant": determinant,
        },
    )
