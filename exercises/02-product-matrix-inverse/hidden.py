"""Hidden checks of set 02: random non-unit quaternions from the instructor's seed."""

from __future__ import annotations

from quatlearn.grading.check import Case


def _non_unit(rng):
    q = rng.normal(size=4)
    return tuple(float(c) for c in q * rng.uniform(0.3, 3.0) / (q @ q) ** 0.5)


def checks(rng, public) -> list:
    def cases(count):
        return [Case((_non_unit(rng),), "random non-unit") for _ in range(count)]

    return [
        public.product_matrix_check("random quaternions", cases(5), 1),
        public.inverse_check("random non-unit quaternions", cases(10), 2),
        public.norm_check("random quaternions", cases(6), 1),
    ]
