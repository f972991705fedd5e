# quatlearn exercise: 02-product-matrix-inverse
# A reference submission: scores full marks.
import math

import sympy as sp

w, x, y, z = sp.symbols("w x y z")
w1, x1, y1, z1 = sp.symbols("w1 x1 y1 z1")

LEFT_MATRIX = sp.Matrix([
    [w1, -x1, -y1, -z1],
    [x1, w1, -z1, y1],
    [y1, z1, w1, -x1],
    [z1, -y1, x1, w1],
])


def product_matrix(p):
    pw, px, py, pz = p
    return ((pw, -px, -py, -pz), (px, pw, -pz, py), (py, pz, pw, -px), (pz, -py, px, pw))


def conjugate(q):
    return (q[0], -q[1], -q[2], -q[3])


def norm(q):
    return math.sqrt(sum(c * c for c in q))


def inverse(q):
    """q* / ‖q‖² — the slide's q*/‖q‖ is only right for unit quaternions."""
    squared = sum(c * c for c in q)
    return tuple(c / squared for c in conjugate(q))


INVERSE = tuple(c / (w**2 + x**2 + y**2 + z**2) for c in (w, -x, -y, -z))
