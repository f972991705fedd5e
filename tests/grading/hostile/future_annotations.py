from __future__ import annotations

import sympy as sp

w, x = sp.symbols("w x")
SQUARE = (w + x) ** 2


def multiply(p: tuple[float, ...], q: tuple[float, ...]) -> tuple[float, ...]:
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)


def conjugate(q: tuple[float, ...]) -> tuple[float, ...]:
    return (q[0], -q[1], -q[2], -q[3])
