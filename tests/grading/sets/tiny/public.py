"""Public checks of the grader's own test set: two functions and one expression."""

import sympy as sp

from quatlearn import scalar
from quatlearn.grading import feedback
from quatlearn.grading.check import Case, ExpressionCheck, FunctionCheck

W, X = sp.symbols("w x", real=True)


def checks():
    return [
        FunctionCheck(
            "multiply — i j = k and a non-unit pair", "multiply", scalar.multiply,
            cases=[Case(((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0)), "i j = k"),
                   Case(((1.0, 2.0, 3.0, 4.0), (0.5, -1.0, 2.0, 0.25)), "non-unit")],
            points=2, returns="a tuple (w, x, y, z)",
            mistakes=(feedback.swapped_product(scalar.multiply),),
        ),
        FunctionCheck(
            "conjugate — two quaternions", "conjugate", scalar.conjugate,
            cases=[Case(((1.0, 2.0, 3.0, 4.0),)), Case(((0.5, 0.0, -1.0, 0.0),))],
            points=1, returns="a tuple (w, x, y, z)",
        ),
        ExpressionCheck("square — (w + x)²", "SQUARE", lambda: (W + X) ** 2, points=1),
    ]
