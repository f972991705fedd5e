# conjugate() never returns; multiply() and SQUARE must still score.
import sympy as sp

w, x = sp.symbols("w x")
SQUARE = (w + x) ** 2

def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)


def conjugate(q):
    while True:
        pass
