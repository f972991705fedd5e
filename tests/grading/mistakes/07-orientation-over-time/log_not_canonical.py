# quatlearn exercise: 07-orientation-over-time
# A careful log map (atan2, a small-angle branch) that forgets the canonical sign: for w < 0
# the angle 2·atan2(‖v‖, w) is above π — the same rotation, not the asked-for vector.
# expect: to_rotvec — identity -> rotvec-not-canonical
# expect-loses-hidden: to_rotvec
import numpy as np


def to_rotvec(q):
    w = float(q[0])
    v = np.array(q[1:], dtype=float)
    s = np.hypot.reduce(v)
    if s < 1e-9:
        return tuple((2 * v / w).tolist())
    return tuple((2 * np.arctan2(s, w) / s * v).tolist())
