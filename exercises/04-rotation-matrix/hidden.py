"""Hidden checks of set 04: random rotations, near-180° turns and non-unit quaternions."""

from __future__ import annotations

import math

from quatlearn.grading.check import Case


def checks(rng, public) -> list:
    quaternions = [Case((tuple(float(c) for c in rng.normal(size=4) * rng.uniform(0.2, 3)),),
                        "random non-unit q") for _ in range(10)]
    matrices = []
    for _ in range(8):
        axis = tuple(float(c) for c in rng.normal(size=3))
        matrices.append(Case((public.matrix_of(axis, float(rng.uniform(-math.pi, math.pi))),),
                             "random rotation"))
    for _ in range(4):
        axis = tuple(float(c) for c in rng.normal(size=3))
        matrices.append(Case((public.matrix_of(axis, math.pi - float(rng.uniform(0, 1e-3))),),
                             "nearly 180°"))
    return [
        public.to_matrix_check("random quaternions", quaternions, 2),
        public.from_matrix_check("random and nearly-180° rotations", matrices, 2),
    ]
