"""Hidden checks of set 03: random axes, angles, points and non-unit quaternions."""

from __future__ import annotations

from quatlearn.grading.check import Case


def _vector(rng, scale=2.0):
    return tuple(float(c) for c in rng.uniform(-scale, scale, 3))


def checks(rng, public) -> list:
    axis_angle = [Case((_vector(rng), float(rng.uniform(-3.1, 3.1))), "random axis and angle")
                  for _ in range(10)]
    rotations = [Case((tuple(float(c) for c in rng.normal(size=4)), _vector(rng, 5.0)),
                      "random non-unit q") for _ in range(10)]
    batch = [Case((tuple(float(c) for c in rng.normal(size=4)), rng.uniform(-5, 5, (50, 3))),
                  "50 points")]
    return [
        public.from_axis_angle_check("random axes and angles", axis_angle, 2),
        public.rotate_check("random quaternions and points", rotations, 2),
        public.rotate_points_check("50 random points", batch, 1),
    ]
