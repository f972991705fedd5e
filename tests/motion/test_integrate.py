"""integrate against closed-form attitudes: constant ω (the exact step to machine precision),
a coning motion (measured orders of Euler, RK4 from a callable and RK4 from samples), Euler's
norm drift against the derived factor; angular_velocity recovers the rates; both backends."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from quatlearn import motion


def _angle_between(p, q):
    """Angle of the rotation from p to q (any scale): the norm of to_rotvec(p* q)."""
    p_rot = Rotation.from_quat(np.asarray(p)[..., [1, 2, 3, 0]])
    q_rot = Rotation.from_quat(np.asarray(q)[..., [1, 2, 3, 0]])
    return np.linalg.norm((p_rot.inv() * q_rot).as_rotvec(), axis=-1)


def _xyzw(q):
    return np.asarray(q)[..., [1, 2, 3, 0]]


def test_constant_rate_exact_step_is_machine_precise():
    rng = np.random.default_rng(3)
    q0 = Rotation.random(4, rng=rng).as_quat(scalar_first=True)
    omega = rng.normal(size=(4, 3))
    steps, dt = 1000, 0.01
    path = motion.integrate(q0, np.repeat(omega[:, None], steps, axis=1), dt)
    assert path.shape == (4, steps + 1, 4)
    times = dt * np.arange(steps + 1)
    for n in range(4):
        truth = (Rotation.from_quat(_xyzw(q0[n])) * Rotation.from_rotvec(omega[n] * times[:, None]))
        assert _angle_between(path[n], truth.as_quat(scalar_first=True)).max() < 2e-13
        assert np.abs(np.linalg.norm(path[n], axis=-1) - 1).max() < 1e-13


def test_world_frame_constant_rate():
    q0 = Rotation.from_rotvec([0.3, -0.2, 0.1]).as_quat(scalar_first=True)
    omega = np.array([0.5, 1.0, -0.7])
    path = motion.integrate(q0, np.tile(omega, (200, 1)), 0.005, frame="world")
    truth = Rotation.from_rotvec(omega * 1.0) * Rotation.from_quat(_xyzw(q0))
    assert _angle_between(path[-1], truth.as_quat(scalar_first=True)) < 1e-13


def test_large_and_per_step_time_steps():
    omega = np.array([[0.001, 0.0, 0.002]] * 3)
    dt = np.array([5.0, 100.0, 0.25])   # Δt > 1: the exact power-of-two rescaling keeps it exact
    path = motion.integrate([1.0, 0, 0, 0], omega, dt)
    truth = Rotation.from_rotvec(omega[0] * dt.sum()).as_quat(scalar_first=True)
    assert _angle_between(path[-1], truth) < 1e-15


# -- coning: the body's z axis sweeps a cone of half-angle β about world z at the rate Ω --------
# q(t) = q_z(Ωt) q_x(β) q_z(−Ωt); ω_body = 2 q* q̇ = Ω (−sin β sin Ωt, sin β cos Ωt, cos β − 1)
# (differentiate, with q* q̇ = ½ Ω q_z(Ωt) (q_x(β)* ẑ q_x(β) − ẑ) q_z(Ωt)*; Savage, "Strapdown
# inertial navigation integration algorithm design part 1", J. Guid. Control Dyn. 21 (1998)).
BETA, RATE, DURATION = 0.4, 2 * np.pi, 0.75   # not a whole period, where first-order errors cancel


def coning_attitude(t):
    t = np.atleast_1d(t)
    turn = Rotation.from_rotvec(np.outer(RATE * t, [0, 0, 1]))
    return (turn * Rotation.from_rotvec([BETA, 0, 0]) * turn.inv()).as_quat(scalar_first=True)


def coning_rate(t):
    return RATE * np.array([-np.sin(BETA) * np.sin(RATE * t), np.sin(BETA) * np.cos(RATE * t),
                            np.cos(BETA) - 1])


def test_the_coning_rate_is_the_derivative_of_the_coning_attitude():
    t = np.linspace(0, 1, 11)
    h = 1e-6
    measured = motion.angular_velocity(coning_attitude(t - h / 2), coning_attitude(t + h / 2), h)
    assert np.allclose(measured, np.array([coning_rate(s) for s in t]), atol=1e-8)


def _final_error(method, steps, callable_rate):
    dt = DURATION / steps
    omega = coning_rate if callable_rate else np.array([coning_rate(k * dt) for k in range(steps)])
    path = motion.integrate(coning_attitude(0.0)[0], omega, dt, method=method,
                            steps=steps if callable_rate else None)
    return _angle_between(path[-1], coning_attitude(DURATION)[0])


def _slope(method, counts, callable_rate):
    errors = [_final_error(method, n, callable_rate) for n in counts]
    return -np.polyfit(np.log(counts), np.log(errors), 1)[0], errors


@pytest.mark.parametrize("method, callable_rate, counts, low, high", [
    ("euler", False, (200, 400, 800, 1600), 0.9, 1.1),
    ("exact", False, (200, 400, 800, 1600), 0.9, 1.1),     # ω held over each step: first order
    ("rk4", True, (16, 32, 64, 128), 3.8, 4.2),
    ("rk4", False, (50, 100, 200, 400), 1.8, 2.2),          # mid-step rate from two samples
])
def test_measured_orders_on_coning(method, callable_rate, counts, low, high):
    slope, errors = _slope(method, counts, callable_rate)
    assert low <= slope <= high, (slope, errors)
    assert errors[-1] < errors[0]


def test_euler_norm_drift_matches_the_derived_factor():
    omega = np.array([coning_rate(k * 0.01) for k in range(300)])
    path = motion.integrate([1.0, 0, 0, 0], omega, 0.01, method="euler")
    growth = 1 + np.sum(omega ** 2, axis=1) * 0.01 ** 2 / 4   # 'integration' result euler_norm_growth
    assert np.allclose(np.sum(path ** 2, axis=1), np.concatenate([[1.0], np.cumprod(growth)]), rtol=1e-13)
    renormalized = motion.integrate([1.0, 0, 0, 0], omega, 0.01, method="euler", renormalize=True)
    assert np.abs(np.linalg.norm(renormalized, axis=1) - 1).max() < 1e-15


def test_batched_trajectories_and_backends_agree(monkeypatch):
    rng = np.random.default_rng(11)
    q0 = Rotation.random(6, rng=rng).as_quat(scalar_first=True).reshape(2, 3, 4)
    omega = rng.normal(size=(2, 3, 50, 3))
    dt = rng.uniform(0.001, 0.02, size=(2, 3, 50))
    for method in motion.METHODS:
        for frame in motion.FRAMES:
            numba_path = motion.integrate(q0, omega, dt, method=method, frame=frame)
            monkeypatch.setattr(motion._backend, "name", lambda: "numpy")
            numpy_path = motion.integrate(q0, omega, dt, method=method, frame=frame)
            monkeypatch.undo()
            assert numba_path.shape == (2, 3, 51, 4)
            assert np.allclose(numba_path, numpy_path, rtol=0, atol=1e-14), (method, frame)
            single = motion.integrate(q0[1, 2], omega[1, 2], dt[1, 2], method=method, frame=frame)
            assert np.allclose(single, numba_path[1, 2], rtol=0, atol=1e-15)


def test_float32_stays_float32():
    path = motion.integrate(np.array([1, 0, 0, 0], np.float32), np.zeros((3, 3), np.float32), 0.1)
    assert path.dtype == np.float32


@pytest.mark.parametrize("kwargs, message", [
    (dict(q0=[1, 0, 0], omega=np.zeros((2, 3)), dt=0.1), r"integrate\(\): q0 must have shape \(\.\.\., 4\)"),
    (dict(q0=[1, 0, 0, 0], omega=np.zeros(3), dt=0.1), r"omega must have shape \(\.\.\., T, 3\)"),
    (dict(q0=[1, 0, 0, 0], omega=np.zeros((2, 3)), dt=[0.1, 0.0]), r"dt must be > 0; dt\[1\] is 0\.0"),
    (dict(q0=[1, 0, 0, 0], omega=np.zeros((2, 3)), dt=0.1, method="midpoint"), r"method must be one of"),
    (dict(q0=[1, 0, 0, 0], omega=np.zeros((2, 3)), dt=0.1, frame="inertial"), r"frame must be one of"),
    (dict(q0=[0, 0, 0, 0], omega=np.zeros((2, 3)), dt=0.1), r"q0 must be non-zero; got \[0"),
    (dict(q0=[1, 0, 0, 0], omega=[[0, np.nan, 0]], dt=0.1), r"omega must be finite.*omega\[0\]"),
    (dict(q0=[1, 0, 0, 0], omega=lambda t: [0, 0, 1], dt=0.1), r"give steps=T"),
])
def test_bad_arguments(kwargs, message):
    with pytest.raises(ValueError, match=message):
        motion.integrate(**kwargs)


@settings(deadline=None, max_examples=100)
@given(st.tuples(*[st.floats(-20, 20)] * 3), st.floats(1e-3, 0.1), st.sampled_from(motion.FRAMES))
def test_angular_velocity_of_integrate_recovers_omega(omega, dt, frame):
    omega = np.array(omega)
    q0 = Rotation.from_rotvec([0.4, -1.0, 2.0]).as_quat(scalar_first=True)
    path = motion.integrate(q0, np.tile(omega, (3, 1)), dt, frame=frame)
    recovered = motion.angular_velocity(path[:-1], path[1:], dt, frame=frame)
    assert np.allclose(recovered, omega, rtol=1e-10, atol=1e-10 / dt)


def test_angular_velocity_takes_the_shorter_turn_and_checks_dt():
    q1 = [1.0, 0, 0, 0]
    q2 = motion.from_rotvec([0, 0, 1.5 * np.pi])
    assert np.allclose(motion.angular_velocity(q1, q2, 1.0), [0, 0, -0.5 * np.pi])
    assert np.allclose(motion.angular_velocity(q1, -np.asarray(q2), 2.0), [0, 0, -0.25 * np.pi])
    with pytest.raises(ValueError, match=r"angular_velocity\(\): dt must be > 0"):
        motion.angular_velocity(q1, q2, 0.0)


def test_a_second_process_loads_the_scan_from_numbas_disk_cache():
    """The scans are a generated module's functions with cache=True (not built at run time)."""
    import os
    import subprocess
    import sys

    pytest.importorskip("numba")
    motion.integrate(np.array([1.0, 0, 0, 0]), np.full((3, 3), 0.1), 0.01)  # compiled or loaded
    probe = ("import numpy as np\nfrom quatlearn import motion\nfrom quatlearn._generated.motion import motion_scan\n"
             "motion.integrate(np.array([1.0, 0, 0, 0]), np.full((3, 3), 0.1), 0.01)\n"
             "stats = motion_scan.exact_step_scan.stats\n"
             "print(sum(stats.cache_hits.values()), sum(stats.cache_misses.values()))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=600,
                          env={**os.environ, "QUATLEARN_BACKEND": "numba"})
    assert done.returncode == 0, done.stderr[-2000:]
    hits, misses = map(int, done.stdout.split())
    assert (hits, misses) == (1, 0)
