"""Hidden checks of set 01: random products from the instructor's seed."""

from __future__ import annotations

from quatlearn.grading.check import Case


def _quaternion(rng):
    return tuple(float(c) for c in rng.uniform(-3, 3, 4))


def checks(rng, public) -> list:
    random_pairs = [Case((_quaternion(rng), _quaternion(rng)), "random") for _ in range(12)]
    scaled = []
    for _ in range(4):
        p = _quaternion(rng)
        scaled.append(Case((p, tuple(2.5 * c for c in p)), "q and a multiple of q"))
    return [
        public.multiply_check("random non-unit pairs", random_pairs, 2),
        public.multiply_check("a quaternion times a multiple of itself", scaled, 1),
    ]
