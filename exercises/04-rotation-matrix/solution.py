# quatlearn exercise: 04-rotation-matrix
# A reference submission: scores full marks.
import math

import sympy as sp

w, x, y, z = sp.symbols("w x y z")

R00 = 1 - 2 * (y**2 + z**2)
R01 = 2 * (x * y - w * z)
ROTATION_MATRIX = sp.Matrix([
    [w**2 + x**2 - y**2 - z**2, 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), w**2 - x**2 + y**2 - z**2, 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (w * x + y * z), w**2 - x**2 - y**2 + z**2],
])


def to_matrix(q):
    qw, qx, qy, qz = q
    n = qw * qw + qx * qx + qy * qy + qz * qz
    return (
        ((qw * qw + qx * qx - qy * qy - qz * qz) / n, 2 * (qx * qy - qw * qz) / n, 2 * (qx * qz + qw * qy) / n),
        (2 * (qx * qy + qw * qz) / n, (qw * qw - qx * qx + qy * qy - qz * qz) / n, 2 * (qy * qz - qw * qx) / n),
        (2 * (qx * qz - qw * qy) / n, 2 * (qw * qx + qy * qz) / n, (qw * qw - qx * qx - qy * qy + qz * qz) / n),
    )


def from_matrix(m):
    """Shepperd's method: start from the largest of 4w², 4x², 4y², 4z²."""
    (a, b, c), (d, e, f), (g, h, i) = m
    squares = (1 + a + e + i, 1 + a - e - i, 1 - a + e - i, 1 - a - e + i)
    largest = max(range(4), key=squares.__getitem__)
    s = 2 * math.sqrt(squares[largest])
    if largest == 0:
        return (s / 4, (h - f) / s, (c - g) / s, (d - b) / s)
    if largest == 1:
        return ((h - f) / s, s / 4, (b + d) / s, (c + g) / s)
    if largest == 2:
        return ((c - g) / s, (b + d) / s, s / 4, (f + h) / s)
    return ((d - b) / s, (c + g) / s, (f + h) / s, s / 4)
