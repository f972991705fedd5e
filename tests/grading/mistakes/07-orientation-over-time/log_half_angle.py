# quatlearn exercise: 07-orientation-over-time
# Returns log q itself, atan2(‖v‖, w)/‖v‖ · v: the half angle θ/2 along n, not θ n.
# expect: to_rotvec — identity -> rotvec-half-angle
# expect-loses-hidden: to_rotvec
import math


def to_rotvec(q):
    w, x, y, z = q
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.hypot(x, y, z)
    k = 1 / w if s < 1e-10 else math.atan2(s, w) / s
    return (k * x, k * y, k * z)
