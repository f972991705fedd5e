"""Hidden checks of the grader's test set: random products from the instructor's seed."""

from quatlearn import scalar
from quatlearn.grading import feedback
from quatlearn.grading.check import Case, FunctionCheck


def checks(rng, public):
    cases = [Case((tuple(rng.uniform(-2, 2, 4)), tuple(rng.uniform(-2, 2, 4))), "random") for _ in range(5)]
    return [FunctionCheck("multiply — hidden random pairs", "multiply", scalar.multiply, cases,
                          points=2, returns="a tuple (w, x, y, z)",
                          mistakes=(feedback.swapped_product(scalar.multiply),))]
