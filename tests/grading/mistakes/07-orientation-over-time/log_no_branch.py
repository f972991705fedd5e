# quatlearn exercise: 07-orientation-over-time
# The stable angle, 2·atan2(‖v‖, w), but divided by ‖v‖ = √(v·v) with no small-angle branch:
# ZeroDivisionError at the identity and at v ≈ 1e-170, whose squares underflow. (At θ = 1e-9
# it is right: atan2 has no trouble there.)
# expect: to_rotvec — identity -> log-no-small-angle-branch
# expect-loses-hidden: to_rotvec
import math


def to_rotvec(q):
    w, x, y, z = q
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x**2 + y**2 + z**2)
    k = 2 * math.atan2(s, w) / s
    return (k * x, k * y, k * z)
