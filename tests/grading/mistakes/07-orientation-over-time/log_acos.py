# quatlearn exercise: 07-orientation-over-time
# The textbook log map: θ = 2·acos(w) about v/‖v‖, with the canonical sign taken first. Right
# for large angles, but acos near w = 1 loses the small ones: off by 4e-5 of θ at θ = 1e-6,
# and for θ below about 2e-8 w is exactly 1, so θ = 0 and the rotation is lost.
# expect: to_rotvec — identity -> acos-angle
# expect-loses-hidden: to_rotvec
import math


def to_rotvec(q):
    w, x, y, z = q
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    theta = 2 * math.acos(min(w, 1.0))
    norm = math.sqrt(x * x + y * y + z * z)
    if norm < 1e-12:
        return (0.0, 0.0, 0.0)
    return (theta * x / norm, theta * y / norm, theta * z / norm)
