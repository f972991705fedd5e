# quatlearn exercise: 07-orientation-over-time
# No small-angle branch either, but ‖v‖ from math.hypot, which does not underflow: it fails at
# the identity alone (v ≈ 1e-170 comes out right).
# expect: to_rotvec — identity -> log-no-small-angle-branch
import math


def to_rotvec(q):
    w, x, y, z = q
    sign = -1.0 if w < 0 else 1.0
    s = math.hypot(x, y, z)
    k = sign * 2 * math.atan2(s, abs(w)) / s
    return (k * x, k * y, k * z)
