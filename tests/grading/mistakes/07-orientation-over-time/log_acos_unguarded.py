# quatlearn exercise: 07-orientation-over-time
# θ = 2·acos(w) and n = v/sin(θ/2) with no branch at all: ZeroDivisionError wherever w rounds
# to 1 — the identity, v ≈ 1e-170 and θ = 1e-9 alike.
# expect: to_rotvec — identity -> acos-angle
# expect-loses-hidden: to_rotvec
import math


def to_rotvec(q):
    w, x, y, z = q
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    angle = 2 * math.acos(w)
    s = math.sin(angle / 2)
    return (angle * x / s, angle * y / s, angle * z / s)
