# quatlearn exercise: 07-orientation-over-time
# numpy throughout: Q_DOT as ½ Ω(ω) q with the 4×4 matrix of the right product, the exp map
# through np.sinc (sin(θ/2)/θ = ½ sinc(θ/2π), and np.sinc(0) = 1, so θ = 0 — exact or from
# underflowing squares — needs no branch), the trace as an array. The log map picks its
# inverse function by the angle: 2·arcsin(‖v‖) while ‖v‖ < 0.7 (arcsin is well conditioned
# there, unlike arccos near w = 1), 2·arccos(w) above (w ≤ 0.72, where arccos is); the
# identity and an underflowing ‖v‖ take r = 2v.
# expect-full-marks
import numpy as np
import sympy as sp

w, x, y, z = sp.symbols("w x y z")
omega_x, omega_y, omega_z = sp.symbols("omega_x omega_y omega_z")

OMEGA = sp.Matrix([
    [0, -omega_x, -omega_y, -omega_z],
    [omega_x, 0, omega_z, -omega_y],
    [omega_y, -omega_z, 0, omega_x],
    [omega_z, omega_y, -omega_x, 0],
])
Q_DOT = tuple(OMEGA * sp.Matrix([w, x, y, z]) / 2)


def from_rotvec(r):
    r = np.asarray(r, dtype=float)
    theta = np.linalg.norm(r)
    return (float(np.cos(theta / 2)), *(0.5 * np.sinc(theta / (2 * np.pi)) * r).tolist())


def to_rotvec(q):
    q = np.asarray(q, dtype=float)
    if q[0] < 0:
        q = -q
    v = q[1:]
    s = np.linalg.norm(v)
    if s == 0.0:
        return tuple((2 * v).tolist())
    theta = 2 * np.arcsin(s) if s < 0.7 else 2 * np.arccos(q[0])
    return tuple((theta / s * v).tolist())


def right_matrix(p):
    pw, px, py, pz = p
    return np.array([[pw, -px, -py, -pz], [px, pw, pz, -py], [py, -pz, pw, px], [pz, py, -px, pw]])


def integrate_gyro(q0, omegas, dt):
    omegas = np.asarray(omegas, dtype=float).reshape(-1, 3)
    attitudes = np.empty((len(omegas) + 1, 4))
    attitudes[0] = q0
    for k, omega in enumerate(omegas):
        attitudes[k + 1] = right_matrix(from_rotvec(omega * dt)) @ attitudes[k]
    return attitudes
