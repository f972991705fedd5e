# quatlearn exercise: 07-orientation-over-time
# θ = 2·acos(w), then n = v/sin(θ/2), guarded against θ = 0. Where w < 1 the two errors cancel
# (θ/sin(θ/2) ≈ 2 whatever θ's error), but below θ ≈ 2e-8 w rounds to 1, the guard fires and
# a real rotation (θ = 1e-9, or v ≈ 1e-170) comes back as zero.
# expect: to_rotvec — identity -> acos-angle
# expect-loses-hidden: to_rotvec
import numpy as np


def to_rotvec(q):
    q = np.asarray(q, dtype=float)
    if q[0] < 0:
        q = -q
    theta = 2 * np.arccos(np.clip(q[0], -1.0, 1.0))
    if theta < 1e-12:
        return (0.0, 0.0, 0.0)
    axis = q[1:] / np.sin(theta / 2)
    return tuple(float(c) for c in theta * axis)
