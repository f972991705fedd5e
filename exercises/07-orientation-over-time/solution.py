# quatlearn exercise: 07-orientation-over-time
# A reference submission: scores full marks.
import math

import sympy as sp

w, x, y, z = sp.symbols("w x y z")
omega_x, omega_y, omega_z = sp.symbols("omega_x omega_y omega_z")


def _multiply(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw)


# q̇ = ½ q (0, ω): the body rate acts on the right
Q_DOT = tuple(sp.expand(c / 2) for c in _multiply((w, x, y, z), (0, omega_x, omega_y, omega_z)))


def from_rotvec(r):
    theta = math.hypot(*r)
    if theta < 1e-4:
        # sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840 − …; the θ⁴ term is below 1e-18 here
        factor = 0.5 - theta * theta / 48
    else:
        factor = math.sin(theta / 2) / theta
    return (math.cos(theta / 2), r[0] * factor, r[1] * factor, r[2] * factor)


def to_rotvec(q):
    w, x, y, z = (float(c) for c in q)
    if w < 0:  # q and −q are one rotation: the canonical sign has w ≥ 0, so θ ∈ [0, π]
        w, x, y, z = -w, -x, -y, -z
    s = math.hypot(x, y, z)
    if s < 1e-4 * w:
        # 2·atan2(s, w)/s = (2/w)(1 − t²/3 + t⁴/5 − …), t = s/w; the t⁴ term is below 1e-16 here
        t = s / w
        factor = 2 / w * (1 - t * t / 3)
    else:
        factor = 2 * math.atan2(s, w) / s
    return (factor * x, factor * y, factor * z)


def integrate_gyro(q0, omegas, dt):
    q = tuple(float(c) for c in q0)
    attitudes = [q]
    for omega in omegas:
        q = _multiply(q, from_rotvec([c * dt for c in omega]))
        attitudes.append(q)
    return attitudes
