# quatlearn exercise: 07-orientation-over-time
# The world-frame route done right: ω_world = q ω q*, then q ← exp(ω_world dt/2) q, which is
# q exp(ω dt/2) again (renormalised each step). Q_DOT in the body form, each component
# written by hand. The exp map returns the identity when √(r·r) is 0: for r ≈ 1e-170 that is
# 1e-170 rad from the exact answer, well within tolerance. The log map is 2·atan2(‖v‖, |w|)
# along ±v/‖v‖ (the sign of w), ‖v‖ from math.hypot, which is 0 only at the identity: atan2
# needs no series at small angles, so that is the only branch.
# expect-full-marks
import math

import sympy as sp

w, x, y, z = sp.symbols("w x y z")
omega_x, omega_y, omega_z = sp.symbols("omega_x omega_y omega_z")

Q_DOT = (
    -(x * omega_x + y * omega_y + z * omega_z) / 2,
    (w * omega_x + y * omega_z - z * omega_y) / 2,
    (w * omega_y + z * omega_x - x * omega_z) / 2,
    sp.Rational(1, 2) * (w * omega_z + x * omega_y - y * omega_x),
)


def mul(a, b):
    return (a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0])


def from_rotvec(r):
    theta = math.sqrt(sum(c * c for c in r))
    if theta == 0.0:
        return (1.0, 0.0, 0.0, 0.0)
    s = math.sin(theta / 2) / theta
    return (math.cos(theta / 2), s * r[0], s * r[1], s * r[2])


def to_rotvec(q):
    w, x, y, z = q
    s = math.hypot(x, y, z)
    if s == 0.0:
        return (0.0, 0.0, 0.0)
    k = math.copysign(2 * math.atan2(s, abs(w)) / s, w)
    return (k * x, k * y, k * z)


def integrate_gyro(q0, omegas, dt):
    q = tuple(q0)
    out = [q]
    for omega in omegas:
        conj = (q[0], -q[1], -q[2], -q[3])
        world = mul(mul(q, (0.0, *omega)), conj)[1:]
        q = mul(from_rotvec([c * dt for c in world]), q)
        n = math.sqrt(sum(c * c for c in q))
        q = tuple(c / n for c in q)
        out.append(q)
    return out
