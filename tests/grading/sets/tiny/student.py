# quatlearn exercise: tiny
import sympy as sp

w, x = sp.symbols("w x")


def multiply(p, q):
    """The Hamilton product p q (slide 5)."""
    raise NotImplementedError


def conjugate(q):
    """q* = (w, -x, -y, -z) (slide 7)."""
    raise NotImplementedError


SQUARE = None  # (w + x)**2 as a sympy expression
