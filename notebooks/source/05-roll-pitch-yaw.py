# %% [markdown]
# # 05 · Roll, pitch and yaw to a quaternion and back; gimbal lock (slide 13)
#
# Robots are often commanded with three angles: **roll** $\phi$ about $x$, **pitch** $\theta$ about
# $y$ and **yaw** $\psi$ about $z$. Slide 13 prints the quaternion of these three angles. This
# notebook derives it by composing three axis-angle rotations (slide 9), draws the composition step
# by step, goes back from a quaternion to the angles, and shows **gimbal lock** — the pitch of
# ±90° where one of the three angles is lost.
#
# The convention (the slide's, ROS tf's `setRPY`, and quatlearn's `from_rpy`): the three turns are
# about the **fixed** axes, roll first, then pitch, then yaw, so $q = q_z(\psi)\,q_y(\theta)\,
# q_x(\phi)$ — the rightmost factor acts first. (The same rotation, read in the moving frame, is
# yaw first, then pitch about the new $y$, then roll about the new $x$.)

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from figures import draw_arc, draw_frame, draw_vector, figure_3d, show
from IPython.display import display

import quatlearn as ql
from quatlearn import derive
from quatlearn.derive import slides

rng = np.random.default_rng(13)  # every random number in this notebook comes from this seed
phi, theta, psi = sp.symbols("phi theta psi", real=True)
w, x, y, z = sp.symbols("w x y z", real=True)
X, Y, Z = np.eye(3)


def same_rotation(p, q):
    """p and q are the same rotation when p = ±q (compare rotations, not components)."""
    return np.allclose(ql.to_matrix(p), ql.to_matrix(q), atol=1e-12)


# %% [markdown]
# ## Slide 13 — Converting roll, pitch and yaw to a quaternion
#
# > In addition to specifying the $\mathbf a$ vector and the $\beta$ angle, a quaternion can also
# > be computed in terms of RPY angles:
# >
# > $w = \cos\frac\phi2\cos\frac\theta2\cos\frac\psi2 + \sin\frac\phi2\sin\frac\theta2\sin\frac\psi2$
# >
# > $x = \sin\frac\phi2\cos\frac\theta2\cos\frac\psi2 - \cos\frac\phi2\sin\frac\theta2\sin\frac\psi2$
# >
# > $y = \cos\frac\phi2\sin\frac\theta2\cos\frac\psi2 + \sin\frac\phi2\cos\frac\theta2\sin\frac\psi2$
# >
# > $z = \cos\frac\phi2\cos\frac\theta2\sin\frac\psi2 - \sin\frac\phi2\sin\frac\theta2\cos\frac\psi2$
#
# The slide gives no derivation. The `rpy-to-quaternion` derivation builds the three elemental
# rotations with slide 9 ($q_x(\phi)$ has axis $(1, 0, 0)$ and angle $\phi$, and so on), multiplies
# them in the fixed-axes order and lands on slide 13's four formulas. It then checks the
# convention through the matrices: each elemental quaternion has the textbook matrix $R_x$, $R_y$,
# $R_z$, the matrix of a product is the product of the matrices, so $q$ has the matrix
# $R_z(\psi)R_y(\theta)R_x(\phi)$.

# %%
rpy_to_quaternion = derive.get("rpy-to-quaternion")
display(rpy_to_quaternion)

# %% [markdown]
# The picture: the three rotations composed step by step, for $\phi = 0.7$, $\theta = 0.5$,
# $\psi = 1.0$. Each panel shows the frame before the step (dashed), after it (solid), and the
# fixed axis it turns about (black), with the paths of the axis tips. The last frame is
# `from_rpy(0.7, 0.5, 1.0)`.

# %%
roll, pitch, yaw = 0.7, 0.5, 1.0
q_x = ql.from_axis_angle(X, roll)
q_y = ql.from_axis_angle(Y, pitch)
q_z = ql.from_axis_angle(Z, yaw)
steps = [ql.identity(), q_x, ql.multiply(q_y, q_x), ql.multiply(q_z, ql.multiply(q_y, q_x))]
turns = [(X, roll, "1. roll φ = 0.7 about x"), (Y, pitch, "2. pitch θ = 0.5 about y"),
         (Z, yaw, "3. yaw ψ = 1.0 about z")]

fig, panels = figure_3d("start", *(title for _, _, title in turns), size=3.3)
draw_frame(panels[0], label="0")
for number, (panel, (axis, angle, _)) in enumerate(zip(panels[1:], turns), 1):
    draw_frame(panel, steps[number - 1], faded=True)
    draw_frame(panel, steps[number], label=str(number))
    draw_vector(panel, 1.3 * axis, color="black", width=3)
    for column, color in enumerate(("tab:red", "tab:green", "tab:blue")):
        start = ql.to_matrix(steps[number - 1])[:, column]
        draw_arc(panel, axis, angle, start, color=color, width=1)
show(fig)

# %% [markdown]
# Check: the composition in the picture is `from_rpy`; `from_rpy` is slide 13's formula, exactly as
# printed, at a thousand random angles; its matrix is $R_z(\psi)R_y(\theta)R_x(\phi)$; and SciPy's
# extrinsic `"xyz"` Euler angles (= intrinsic `"ZYX"`) agree.

# %%
rpy_to_quaternion.check()
assert np.allclose(steps[-1], ql.from_rpy(roll, pitch, yaw))
printed = sp.lambdify([phi, theta, psi], slides.slide_13_rpy())     # slide 13, as printed
angles = rng.uniform(-np.pi, np.pi, (1000, 3))
angles[:, 1] /= 2                                                  # pitch in (−π/2, π/2)
quaternions = ql.from_rpy(angles)                                  # (roll, pitch, yaw) rows
assert np.allclose(np.array(printed(*angles.T), dtype=float).reshape(4, -1).T, quaternions)
matrices = ql.to_matrix(quaternions)
elemental = [ql.to_matrix(ql.from_axis_angle(axis, angles[:, n])) for n, axis in enumerate((X, Y, Z))]
assert np.allclose(matrices, elemental[2] @ elemental[1] @ elemental[0])    # R_z R_y R_x
try:
    from scipy.spatial.transform import Rotation
except ImportError:  # SciPy is optional here
    Rotation = None
if Rotation is not None:
    assert np.allclose(Rotation.from_euler("xyz", angles).as_matrix(), matrices)
    assert np.allclose(Rotation.from_euler("ZYX", angles[:, ::-1]).as_matrix(), matrices)
print("from_rpy = slide 13 = q_z q_y q_x for", len(angles), "random angle triples")

# %% [markdown]
# *Try it.* The order matters: composing the same three turns in another order gives another
# rotation. Compare $q_z q_y q_x$ with $q_x q_y q_z$.

# %%
# Try it: change the angles or the order
other_order = ql.multiply(q_x, ql.multiply(q_y, q_z))
print("q_z q_y q_x =", steps[-1].round(4), "   q_x q_y q_z =", other_order.round(4))

# %% [markdown]
# ## Beyond the slide — From a quaternion back to roll, pitch and yaw
#
# The way back reads the angles off the rotation matrix: $R_{20} = -\sin\theta$,
# $R_{21}/R_{22} = \tan\phi$ and $R_{10}/R_{00} = \tan\psi$, so
# $\theta = -\arcsin R_{20}$, $\phi = \mathrm{atan2}(R_{21}, R_{22})$,
# $\psi = \mathrm{atan2}(R_{10}, R_{00})$. The `quaternion-to-rpy` derivation proves these, checks
# the round trip at exact sample angles, and works out what happens at $\theta = \pm 90°$.

# %%
quaternion_to_rpy = derive.get("quaternion-to-rpy")
display(quaternion_to_rpy)

# %% [markdown]
# quatlearn's `to_rpy` uses a variant that stays accurate right up to gimbal lock, derived in
# `rpy-half-angles`: grouping slide 13's components in pairs gives $\phi + \psi$ and $\phi - \psi$
# directly, each from two numbers that stay large where it is determined.

# %%
half_angles = derive.get("rpy-half-angles")
display(half_angles)

# %% [markdown]
# Check the round trip: angles → quaternion → angles gives the angles back (roll and yaw in
# $(-\pi, \pi]$, pitch in $[-\pi/2, \pi/2]$); quaternion → angles → quaternion gives the same
# rotation for any quaternion, of any length.

# %%
assert np.allclose(ql.to_rpy(quaternions), angles, atol=1e-12)
any_q = rng.normal(size=(1000, 4))
back = ql.from_rpy(ql.to_rpy(any_q))
assert all(same_rotation(p, q) for p, q in zip(back, any_q))
print("round trips hold; e.g. to_rpy(from_rpy(0.7, 0.5, 1.0)) =", ql.to_rpy(steps[-1]).round(12))

# %% [markdown]
# ## Beyond the slide — Gimbal lock
#
# At pitch $\theta = 90°$ the roll axis is turned onto the yaw axis. In the moving-frame reading
# (yaw, then pitch, then roll about the body's $x$), the body's $x$ axis after the pitch is the
# axis roll turns about: the left picture shows it tipping from $x$ towards $-z$ as the pitch grows
# — at 90° it lies along the yaw axis $z$, and roll and yaw turn about the same line. Only
# $\phi - \psi$ is then determined: on the right, two different $(\phi, \psi)$ pairs with the same
# difference, $(\phi, \psi) = (0.6, 0)$ (frame a) and $(2.0, 1.4)$ (frame b, dashed), give two
# different frames at $\theta = 30°$, but **one and the same** frame at 90°.

# %%
fig, (tipping, at_30, at_90) = figure_3d(
    "roll axis as the pitch grows", "θ = 30°: two frames", "θ = 90°: one frame", size=3.4,
)
draw_vector(tipping, 1.25 * Z, color="black", label="yaw axis z", width=3)
for degrees, shade in zip((0, 30, 60, 90), ("#fdae6b", "#f16913", "#d94801", "#7f2704")):
    roll_axis = ql.rotate(ql.from_rpy(0.0, np.radians(degrees), 0.0), X)
    draw_vector(tipping, roll_axis, color=shade, label=f"{degrees}°", width=2)
draw_arc(tipping, Y, np.pi / 2, 0.5 * X, color="gray")
pairs = ((0.6, 0.0), (2.0, 1.4))                     # same φ − ψ = 0.6
for panel, degrees in ((at_30, 30), (at_90, 90)):
    for (r, yw), label, faded in zip(pairs, ("a", "b"), (False, True)):
        draw_frame(panel, ql.from_rpy(r, np.radians(degrees), yw), label=label, faded=faded)
show(fig)

# %% [markdown]
# Check: at $\theta = \pm 90°$ the rotation depends only on $\phi \mp \psi$, so `to_rpy` cannot tell
# the pairs apart; it sets yaw to 0 and puts the whole turn into roll — and the angles it returns
# still give the same rotation. Just below the lock the angles are well defined again.

# %%
lock = np.pi / 2
(r_a, y_a), (r_b, y_b) = pairs
assert same_rotation(ql.from_rpy(r_a, lock, y_a), ql.from_rpy(r_b, lock, y_b))       # φ − ψ = 0.6
assert same_rotation(ql.from_rpy(0.9, lock, 0.3), ql.from_rpy(0.6, lock, 0.0))
assert same_rotation(ql.from_rpy(0.2, -lock, 0.4), ql.from_rpy(0.6, -lock, 0.0))    # φ + ψ at −90°
thirty = np.radians(30)
assert not same_rotation(ql.from_rpy(r_a, thirty, y_a), ql.from_rpy(r_b, thirty, y_b))
assert np.allclose(ql.to_rpy(ql.from_rpy(0.9, lock, 0.3)), [0.6, lock, 0.0])
assert np.allclose(ql.to_rpy(ql.from_rpy(0.9, lock - 1e-3, 0.3)), [0.9, lock - 1e-3, 0.3])
print("at pitch 90°:", ql.to_rpy(ql.from_rpy(0.9, lock, 0.3)), "  (roll takes φ − ψ, yaw is 0)")

# %% [markdown]
# **Why the half-angle route.** Near the lock the textbook formulas (`quaternion-to-rpy`'s result,
# evaluated as derived) take $\arcsin$ of a number that rounds to $\pm1$ and two `atan2` of tiny
# numbers, so the angles they return describe a rotation that is off by far more than rounding.
# Very close to the lock the $\arcsin$ argument can even round past 1, and the textbook pitch is
# NaN (crosses at the top of the picture). quatlearn's `to_rpy` stays at rounding level all the
# way. The picture measures the error of the rotation (largest entry of the matrix difference) as
# the pitch approaches 90°.

# %%
textbook = sp.lambdify([(w, x, y, z)], quaternion_to_rpy.results["rpy"])
distances = np.logspace(-1, -10, 37)                  # 90° − pitch, in radians
errors = {"textbook asin / atan2": [], "quatlearn to_rpy (half angles)": []}
for distance in distances:
    q = ql.from_rpy(0.3, lock - distance, 0.1)
    with np.errstate(invalid="ignore"):                 # asin of 1 + rounding is NaN
        naive = np.ravel(textbook(q))
    for name, angles_back in zip(errors, (naive, ql.to_rpy(q))):
        if np.all(np.isfinite(angles_back)):
            error = np.abs(ql.to_matrix(ql.from_rpy(angles_back)) - ql.to_matrix(q)).max()
        else:
            error = np.nan
        errors[name].append(error)
errors = {name: np.array(values) for name, values in errors.items()}
assert np.all(errors["quatlearn to_rpy (half angles)"] < 1e-14)       # never NaN, always exact
assert np.nanmax(errors["textbook asin / atan2"]) > 1e-9
print("textbook route: worst error", f"{np.nanmax(errors['textbook asin / atan2']):.1e},",
      np.isnan(errors["textbook asin / atan2"]).sum(), "NaN pitches;  to_rpy: worst error",
      f"{errors['quatlearn to_rpy (half angles)'].max():.1e}")

fig, ax = plt.subplots(figsize=(6.0, 3.3))
for (name, values), color in zip(errors.items(), ("tab:gray", "tab:purple")):
    ax.loglog(distances, np.maximum(values, 1e-17), "o-", markersize=3, color=color, label=name)
failed = np.isnan(errors["textbook asin / atan2"])
ax.plot(distances[failed], np.full(failed.sum(), 1e-5), "x", color="tab:gray", label="textbook: NaN")
ax.invert_xaxis()
ax.set_xlabel("distance from gimbal lock, 90° − θ (rad)")
ax.set_ylabel("error of the rotation")
ax.set_title("angles → rotation, just below pitch 90° (φ = 0.3, ψ = 0.1)", fontsize=10)
ax.legend(fontsize=8)
ax.grid(alpha=0.3, which="both")
show(fig)

# %% [markdown]
# Slide 13 is one of 24 ways to turn three angles into a rotation (which axes, in which order,
# fixed or moving). The `euler-angles` derivation builds all 24 and proves each is one of two
# canonical products with the axes relabelled — see `derive.get("euler-angles")` — and
# `quatlearn.tf.transformations` offers them by ROS's names (slide 13's is `'sxyz'`).
#
# *Try it.* Pick angles near the lock and see what `to_rpy` returns. Is the rotation the same?

# %%
# Try it: change the angles
q_try = ql.from_rpy(1.0, np.radians(89.9999), -0.5)
print("to_rpy:", ql.to_rpy(q_try).round(9), "  same rotation:", same_rotation(ql.from_rpy(ql.to_rpy(q_try)), q_try))

# %% [markdown]
# **Next:** [06 · the tf library](06-tf-library.ipynb).
# **Back:** [04 · the rotation matrix](04-rotation-matrix.ipynb).
