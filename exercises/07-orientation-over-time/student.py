# %% [markdown]
# # Exercise set 07 — orientation over time (beyond the slides)
#
# A gyroscope measures the angular velocity `ω = (ω_x, ω_y, ω_z)` in **rad/s**, in the
# body's own axes. This set derives how the attitude quaternion changes under it, turns a
# rotation vector into a quaternion (the exp map) and back (the log map), and integrates a
# gyro trace.
# Quaternions are tuples `(w, x, y, z)`, **w first**; Hamilton product. Fill in every
# function that raises `NotImplementedError` and every answer that is `None`, then run
#
#     quatlearn check student.py
#
# You may use `math`, `numpy` and `sympy`; quatlearn's own quaternion code is off limits.

# %%
# quatlearn exercise: 07-orientation-over-time
import sympy as sp

w, x, y, z = sp.symbols("w x y z")
omega_x, omega_y, omega_z = sp.symbols("omega_x omega_y omega_z")

# %% [markdown]
# ## Task 1 — the derivative of the attitude
#
# Turning at the body rate `ω` for a short time `δt` is the increment `exp(ω δt / 2)`, and
# because `ω` is measured in the body's axes the increment multiplies on the **right**:
# `q(t + δt) = q(t) exp(ω δt / 2)`. Differentiate at `δt = 0` and give `q̇ = dq/dt` as a tuple
# of four sympy expressions `(w, x, y, z)` in `w, x, y, z, omega_x, omega_y, omega_z`.
#
# **How it is checked:** component by component as a formula, for all values of the symbols
# (any equivalent form counts). `q̇` is a 4-vector of rates, not a rotation, so `−q̇` does
# **not** count.

# %%
Q_DOT = None

# %% [markdown]
# ## Task 2 — the exp map, with its small-angle branch
#
# A rotation vector `r` turns by `θ = ‖r‖` about `r/θ`; its quaternion is
# `exp(r/2) = (cos(θ/2), (sin(θ/2)/θ) r)`. At `θ = 0` the factor `sin(θ/2)/θ` is 0/0 (its
# limit is ½), and `√(r·r)` is 0 when every `r_i²` underflows (`‖r‖` below about 1e-154),
# even though `r ≠ 0`: give the function a small-angle branch.
#
# **How it is checked:** compared as a rotation — `q` and `−q` are the same rotation; the
# quaternion must have length 1 (within 1e-9), and within 1e-9 rad of the expected rotation.
# The cases include `r = 0`, `‖r‖ ≈ 1e-170` and 1e-12, θ = π, 2π and 10.

# %%
def from_rotvec(r):
    """The unit quaternion (w, x, y, z) of the rotation vector ``r = (r_x, r_y, r_z)``."""
    raise NotImplementedError


# %% [markdown]
# ## Task 3 — the log map: a quaternion's rotation vector
#
# Undo Task 2: for a unit quaternion `q = (w, v)` return its rotation vector `r = θ n`, the
# **canonical** one — `q` and `−q` are the same rotation, so take the sign with `w ≥ 0`, which
# puts `θ` in [0, π]. Then `q = (cos(θ/2), sin(θ/2) n)`, so `‖v‖ = sin(θ/2)`: use
# `θ = 2·atan2(‖v‖, w)`, accurate at every angle. `θ = 2·acos(w)` is not: `acos` is
# ill-conditioned at `w = 1`, and below `θ ≈ 2e-8` `w` rounds to exactly 1. `r = (θ/‖v‖) v`
# needs a small-angle branch (at `v = 0`, and where `√(v·v)` underflows): its limit is `2v/w`.
#
# **How it is checked:** relative to the vector's length — within 1e-9·`‖r‖` of the expected
# `r` (a tiny rotation must be as accurate, digit for digit, as a large one); at `θ = π` both
# `r` and `−r` count. The cases include the identity, `‖v‖ ≈ 1e-170`, `θ` from 1e-9 to 1e-5,
# `w = 0` and `w < 0`.

# %%
def to_rotvec(q):
    """The canonical rotation vector (r_x, r_y, r_z), θ in [0, π], of the unit quaternion ``q``."""
    raise NotImplementedError


# %% [markdown]
# ## Task 4 — integrate a gyro trace
#
# `omegas` holds N gyro samples `ω_0 … ω_{N−1}` (rad/s, body axes), each held for `dt`
# seconds. Starting from the unit quaternion `q0`, return the N + 1 attitudes
# `q_0 = q0, q_1, …, q_N` (a list of tuples, or an array of shape (N + 1, 4)) with the
# **exact** step for a constant rate: `q_{k+1} = q_k exp(ω_k dt / 2)`.
#
# **How it is checked:** each attitude compared as a rotation (`q` and `−q` count; length 1
# within 1e-9; within 1e-9 rad). The traces start from tilted attitudes, include samples at
# rest (`ω = 0`), a single step of π and 2000 samples. (A first-order step
# `q + ½ dt q (0, ω)` is not exact and is not unit length.)

# %%
def integrate_gyro(q0, omegas, dt):
    """The attitudes q_0 … q_N of the gyro trace ``omegas`` (N rows of 3 rates), from ``q0``."""
    raise NotImplementedError


# %% [markdown]
# ## Check your work from this notebook
#
# Save the notebook (Ctrl+S), then run a new cell holding
#
#     import quatlearn.exercise
#     quatlearn.exercise.check()
#
# It runs the public checks on the **saved** file, in the same sandbox as `quatlearn check`,
# and shows the report here; `quatlearn.exercise.check("from_rotvec")` checks one task. Grading
# skips a cell that holds only these lines, so you may leave it in.
