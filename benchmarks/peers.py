"""The peer libraries, each operation written the way that library's users write it.

Component order: numpy-quaternion, quaternionic, pyquaternion and transforms3d are
(w, x, y, z); scipy ``Rotation`` is (x, y, z, w). Inputs are converted to each
peer's own objects before timing (its users already hold them); only the call is timed.

- numpy-quaternion, quaternionic: quaternion arrays; rotation of one vector per
  quaternion is the sandwich ``q * v * conj(q)`` (both libraries' ``rotate`` helpers
  rotate every vector by every quaternion); RPY is ``exp(z yaw/2) exp(y pitch/2) exp(x roll/2)``.
- scipy: ``Rotation`` objects; ``r1 * r2``, ``r.apply(v)``, ``r.as_matrix()``,
  ``Rotation.from_euler("xyz", rpy)`` (lower case: fixed axes, so Rz Ry Rx).
- pyquaternion, transforms3d: one quaternion at a time, so a Python loop per element.
- plain NumPy: the formulas typed out over columns, as a user without a library would.

>>> sorted(PEERS)[0]
'numpy'
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from cases import Case, Inputs, wxyz_to_xyzw, xyzw_to_wxyz


@dataclass(frozen=True)
class Contender:
    """A library (or quatlearn variant) and how it prepares each operation."""

    name: str
    cases: Mapping[str, Callable[[Inputs], Case]]
    python_loop: bool = False
    notes: Mapping[str, str] = field(default_factory=dict)


# --- plain NumPy: also the reference every other result is checked against ---------


def _columns(a: np.ndarray) -> tuple[np.ndarray, ...]:
    return tuple(np.moveaxis(a, -1, 0))


def numpy_product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    pw, px, py, pz = _columns(p)
    qw, qx, qy, qz = _columns(q)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def numpy_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    w, u = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def numpy_to_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = _columns(q)
    rows = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def numpy_from_rpy(roll: np.ndarray, pitch: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return np.stack(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ],
        axis=-1,
    )


_CONJUGATE_SIGNS = np.array([1.0, -1.0, -1.0, -1.0])


def numpy_conjugate(q: np.ndarray) -> np.ndarray:
    return q * _CONJUGATE_SIGNS


def numpy_normalize(q: np.ndarray) -> np.ndarray:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def reference(op: str, d: Inputs) -> np.ndarray:
    """The plain-NumPy result of ``op`` on ``d``, (w, x, y, z) order."""
    return {
        "product": lambda: numpy_product(d.p, d.q),
        "rotate": lambda: numpy_rotate(d.q, d.v),
        "to_matrix": lambda: numpy_to_matrix(d.q),
        "from_rpy": lambda: numpy_from_rpy(d.roll, d.pitch, d.yaw),
        "conjugate": lambda: numpy_conjugate(d.q),
        "normalize": lambda: numpy_normalize(d.q),
    }[op]()


NUMPY = Contender(
    "numpy",
    {
        "product": lambda d: Case(lambda: numpy_product(d.p, d.q)),
        "rotate": lambda d: Case(lambda: numpy_rotate(d.q, d.v)),
        "to_matrix": lambda d: Case(lambda: numpy_to_matrix(d.q)),
        "from_rpy": lambda d: Case(lambda: numpy_from_rpy(d.roll, d.pitch, d.yaw)),
        "conjugate": lambda d: Case(lambda: numpy_conjugate(d.q)),
        "normalize": lambda d: Case(lambda: numpy_normalize(d.q)),
    },
)


# --- numpy-quaternion (module ``quaternion``), (w, x, y, z) --------------------------


def _numpy_quaternion() -> Contender:
    import quaternion as nq

    def quats(a: np.ndarray) -> np.ndarray:
        return nq.as_quat_array(a)

    def rotate(d: Inputs) -> Case:
        q = quats(d.q)
        return Case(lambda: nq.as_vector_part(q * nq.from_vector_part(d.v) * np.conjugate(q)))

    def from_rpy(d: Inputs) -> Case:
        half_r, half_p, half_y = d.roll / 2, d.pitch / 2, d.yaw / 2
        return Case(
            lambda: np.exp(nq.z * half_y) * np.exp(nq.y * half_p) * np.exp(nq.x * half_r),
            nq.as_float_array,
        )

    def product(d: Inputs) -> Case:
        p, q = quats(d.p), quats(d.q)
        return Case(lambda: p * q, nq.as_float_array)

    def to_matrix(d: Inputs) -> Case:
        q = quats(d.q)
        return Case(lambda: nq.as_rotation_matrix(q))

    def conjugate(d: Inputs) -> Case:
        q = quats(d.q)
        return Case(lambda: np.conjugate(q), nq.as_float_array)

    def normalize(d: Inputs) -> Case:
        q = quats(d.q)
        return Case(lambda: np.normalized(q), nq.as_float_array)

    return Contender(
        "numpy-quaternion",
        {
            "product": product,
            "rotate": rotate,
            "to_matrix": to_matrix,
            "from_rpy": from_rpy,
            "conjugate": conjugate,
            "normalize": normalize,
        },
        notes={"from_rpy": "half angles precomputed"},
    )


# --- quaternionic, (w, x, y, z) ------------------------------------------------------


def _quaternionic() -> Contender:
    import quaternionic as qn

    def product(d: Inputs) -> Case:
        p, q = qn.array(d.p), qn.array(d.q)
        return Case(lambda: p * q, np.asarray)

    def rotate(d: Inputs) -> Case:
        q = qn.array(d.q)
        return Case(lambda: (q * qn.array.from_vector_part(d.v) * q.conj()).vector)

    def to_matrix(d: Inputs) -> Case:
        q = qn.array(d.q)
        return Case(lambda: q.to_rotation_matrix)

    def from_rpy(d: Inputs) -> Case:
        half_r, half_p, half_y = d.roll / 2, d.pitch / 2, d.yaw / 2
        return Case(
            lambda: np.exp(qn.z * half_y) * np.exp(qn.y * half_p) * np.exp(qn.x * half_r),
            np.asarray,
        )

    def conjugate(d: Inputs) -> Case:
        q = qn.array(d.q)
        return Case(lambda: q.conj(), np.asarray)

    def normalize(d: Inputs) -> Case:
        q = qn.array(d.q)
        return Case(lambda: q.normalized, np.asarray)

    return Contender(
        "quaternionic",
        {
            "product": product,
            "rotate": rotate,
            "to_matrix": to_matrix,
            "from_rpy": from_rpy,
            "conjugate": conjugate,
            "normalize": normalize,
        },
        notes={"from_rpy": "half angles precomputed"},
    )


# --- scipy.spatial.transform.Rotation, (x, y, z, w) ----------------------------------


def _scipy() -> Contender:
    from scipy.spatial.transform import Rotation

    def rotations(q_wxyz: np.ndarray) -> Rotation:
        return Rotation.from_quat(wxyz_to_xyzw(q_wxyz))

    def wxyz(r: Rotation) -> np.ndarray:
        return xyzw_to_wxyz(r.as_quat())

    def product(d: Inputs) -> Case:
        p, q = rotations(d.p), rotations(d.q)
        return Case(lambda: p * q, wxyz)

    def rotate(d: Inputs) -> Case:
        q = rotations(d.q)
        return Case(lambda: q.apply(d.v))

    def to_matrix(d: Inputs) -> Case:
        q = rotations(d.q)
        return Case(lambda: q.as_matrix())

    def from_rpy(d: Inputs) -> Case:
        rpy = d.rpy
        return Case(lambda: Rotation.from_euler("xyz", rpy), wxyz)

    def conjugate(d: Inputs) -> Case:
        q = rotations(d.q)
        return Case(lambda: q.inv(), wxyz)

    return Contender(
        "scipy",
        {
            "product": product,
            "rotate": rotate,
            "to_matrix": to_matrix,
            "from_rpy": from_rpy,
            "conjugate": conjugate,
        },
        notes={"conjugate": "Rotation.inv()", "normalize": "Rotation is always unit"},
    )


# --- pyquaternion: one Quaternion object per element, (w, x, y, z) -------------------


def _pyquaternion() -> Contender:
    from pyquaternion import Quaternion

    def objects(a: np.ndarray) -> list[Quaternion]:
        return [Quaternion(row) for row in a.tolist()]

    def elements(result: list[Quaternion]) -> np.ndarray:
        return np.array([r.elements for r in result])

    def product(d: Inputs) -> Case:
        p, q = objects(d.p), objects(d.q)
        return Case(lambda: [a * b for a, b in zip(p, q)], elements)

    def rotate(d: Inputs) -> Case:
        q, v = objects(d.q), d.v.tolist()
        return Case(lambda: [a.rotate(b) for a, b in zip(q, v)])

    def to_matrix(d: Inputs) -> Case:
        q = objects(d.q)
        return Case(lambda: [a.rotation_matrix for a in q])

    def from_rpy(d: Inputs) -> Case:
        angles = d.rpy.tolist()
        x, y, z = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]
        return Case(
            lambda: [
                Quaternion(axis=z, angle=c)
                * Quaternion(axis=y, angle=b)
                * Quaternion(axis=x, angle=a)
                for a, b, c in angles
            ],
            elements,
        )

    def conjugate(d: Inputs) -> Case:
        q = objects(d.q)
        return Case(lambda: [a.conjugate for a in q], elements)

    def normalize(d: Inputs) -> Case:
        q = objects(d.q)
        return Case(lambda: [a.normalised for a in q], elements)

    return Contender(
        "pyquaternion",
        {
            "product": product,
            "rotate": rotate,
            "to_matrix": to_matrix,
            "from_rpy": from_rpy,
            "conjugate": conjugate,
            "normalize": normalize,
        },
        python_loop=True,
    )


# --- transforms3d: functions on one 1-d array each, (w, x, y, z) ---------------------


def _transforms3d() -> Contender:
    from transforms3d import euler
    from transforms3d import quaternions as t3q

    def product(d: Inputs) -> Case:
        return Case(lambda: [t3q.qmult(a, b) for a, b in zip(d.p, d.q)])

    def rotate(d: Inputs) -> Case:
        return Case(lambda: [t3q.rotate_vector(b, a) for a, b in zip(d.q, d.v)])

    def to_matrix(d: Inputs) -> Case:
        return Case(lambda: [t3q.quat2mat(a) for a in d.q])

    def from_rpy(d: Inputs) -> Case:
        angles = d.rpy.tolist()
        return Case(lambda: [euler.euler2quat(a, b, c, "sxyz") for a, b, c in angles])

    def conjugate(d: Inputs) -> Case:
        return Case(lambda: [t3q.qconjugate(a) for a in d.q])

    return Contender(
        "transforms3d",
        {
            "product": product,
            "rotate": rotate,
            "to_matrix": to_matrix,
            "from_rpy": from_rpy,
            "conjugate": conjugate,
        },
        python_loop=True,
        notes={"normalize": "no function for it"},
    )


_LOADERS: dict[str, Callable[[], Contender]] = {
    "numpy-quaternion": _numpy_quaternion,
    "quaternionic": _quaternionic,
    "scipy": _scipy,
    "pyquaternion": _pyquaternion,
    "transforms3d": _transforms3d,
    "numpy": lambda: NUMPY,
}

#: peer names, in table order
PEERS = tuple(_LOADERS)


def load(name: str) -> Contender:
    """Import peer ``name`` and return its contender (ImportError when it is absent)."""
    return _LOADERS[name]()
