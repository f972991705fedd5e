# quatlearn exercise: tiny
import sympy as sp

w, x = sp.symbols("w x")


def multiply(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def conjugate(q):
    return (q[0], -q[1], -q[2], -q[3])


SQUARE = w**2 + 2 * w * x + x**2
