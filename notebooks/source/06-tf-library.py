# %% [markdown]
# # 06 · The tf library: Vector3, Quaternion, Transform, yaw and RPY helpers (slides 14–17)
#
# ROS's *tf* library manages the transforms between a robot's reference frames. Slides 14–17 show
# its C++ classes. `quatlearn.tf` mirrors them in Python with tf's names and tf's numbers, so the
# slides' code runs line by line — on top of quatlearn's derived, generated core.
#
# One convention changes here: **tf puts the real part last**, `tf::Quaternion(x, y, z, w)`, while
# the slides' formulas and quatlearn's core API use `(w, x, y, z)`. `quatlearn.to_xyzw` and
# `quatlearn.from_xyzw` convert. Everything else is as before: Hamilton product, active rotations,
# roll about $x$, pitch about $y$, yaw about $z$ with $q = q_z(\psi)\,q_y(\theta)\,q_x(\phi)$.

# %%
import math

import numpy as np
import sympy as sp
from figures import draw_frame, draw_points, draw_vector, figure_3d, show
from IPython.display import Math, display

import quatlearn as ql
from quatlearn import derive, tf
from quatlearn.derive import slides

rng = np.random.default_rng(14)  # every random number in this notebook comes from this seed
phi, theta, psi = sp.symbols("phi theta psi", real=True)
M_PI = math.pi


def homogeneous(transform: tf.Transform) -> sp.Matrix:
    """The 4×4 matrix [R t; 0 1] of a tf Transform, for display."""
    origin = list(transform.getOrigin())
    rows = [list(transform.getBasis().getRow(i)) + [origin[i]] for i in range(3)]
    return sp.Matrix(rows + [[0, 0, 0, 1]]).applyfunc(lambda v: sp.Float(v, 4) if v else 0)


def show_transform(transform: tf.Transform, title: str, point=(0.6, 0.5, 0.0)) -> None:
    """The world frame (dashed), the frame the transform moves it to, and a point p carried along."""
    fig, panels = figure_3d(title, "the same, seen from above", limit=1.0, center=(0.5, 0.4, 0.3))
    panels[1].view_init(elev=90, azim=-90)
    panels[1].set_proj_type("ortho")
    panels[1].set_zticks([])
    q = ql.from_xyzw(list(transform.getRotation()))            # tf is (x, y, z, w)
    origin = np.array(list(transform.getOrigin()))
    moved = np.array(list(transform * tf.Vector3(*point)))
    for ax in panels:
        draw_frame(ax, faded=True, label="", scale=0.7)
        draw_frame(ax, q, origin=origin, label="'", scale=0.7)
        draw_vector(ax, origin, color="gray", width=1.0, style=":")
        draw_points(ax, moved, color="tab:purple", label="t * p")
    show(fig)


# %% [markdown]
# ## Slide 14 — The tf library: Vector3, Quaternion, Transform
#
# > The *tf* library contains classes and functions designed to help perform and manage transforms
# > between different reference frames. Translation vectors are represented using the
# > *tf::Vector3* class. Rotations are represented as Quaternions using the *tf::Quaternion* class.
# > Complete transformations are represented using the *tf::Transform* class.
#
# A `Transform` is a rotation (its *basis*, a 3×3 matrix — slide 12's matrix of its quaternion)
# and a translation (its *origin*). Applied to a vector it rotates first, then translates:
# $t\,v = R\,v + \text{origin}$. As a single 4×4 matrix acting on $(v, 1)$:

# %%
v = tf.Vector3(1.0, 2.0, 3.0)
q = tf.Quaternion(0.0, 0.0, math.sin(0.25), math.cos(0.25))      # x, y, z, w: yaw 0.5 rad
transform = tf.Transform(q, tf.Vector3(0.5, 0.0, 0.0))
print(v, q, sep="\n")
display(Math(r"t = \begin{bmatrix} R & \text{origin} \\ 0 & 1 \end{bmatrix} = "
             + sp.latex(homogeneous(transform))))

# %% [markdown]
# Check: the tf quaternion is the core quaternion with its components reordered; tf's basis is
# `quatlearn.to_matrix`; `transform * v` is $R\,v + \text{origin}$, with $R\,v$ = `quatlearn.rotate`;
# and tf's quaternion product is the Hamilton product of slide 5.

# %%
core = ql.from_xyzw(list(q))                                      # (w, x, y, z)
assert np.allclose(core, ql.from_axis_angle([0, 0, 1], 0.5))
assert np.allclose(ql.to_xyzw(core), list(q))
basis = np.array([list(transform.getBasis().getRow(i)) for i in range(3)])
assert np.allclose(basis, ql.to_matrix(core))
assert np.allclose(list(transform * v), ql.rotate(core, list(v)) + [0.5, 0.0, 0.0])
p, r = ql.normalize(rng.normal(size=(2, 4)))
tf_product = tf.Quaternion(*ql.to_xyzw(p)) * tf.Quaternion(*ql.to_xyzw(r))
assert np.allclose(ql.from_xyzw(list(tf_product)), ql.multiply(p, r))
print("tf.Quaternion(x, y, z, w) is quatlearn's (w, x, y, z); Transform * v = R v + origin")

# %% [markdown]
# *Try it.* Make your own `Vector3` and `Quaternion` and apply the transform. Note that
# `tf.Quaternion()` with no arguments is the identity here (C++ tf leaves it uninitialised).

# %%
# Try it
print(tf.Quaternion(), transform * tf.Vector3(0.0, 0.0, 1.0))

# %% [markdown]
# ## Slide 15 — Populating a Transform: setOrigin and setRotation
#
# > *tf::Transform* classes are typically populated with the *setOrigin* and *setRotation* methods.
# > These methods take *tf::Vector3* and *tf::Quaternion* instances as arguments, respectively.
# >
# > ```cpp
# > // Declare a tf::Transform class instance
# > tf::Transform transform;
# > // Set the translation to 1 meter in x
# > transform.setOrigin(tf::Vector3(1, 0, 0));
# > // Set rotation to identity
# > transform.setRotation(tf::Quaternion(0, 0, 0, 1));
# > ```
#
# The same lines in Python — `::` becomes `.`, and the declaration becomes a call:

# %%
# Declare a tf::Transform class instance
transform = tf.Transform()
# Set the translation to 1 meter in x
transform.setOrigin(tf.Vector3(1, 0, 0))
# Set rotation to identity
transform.setRotation(tf.Quaternion(0, 0, 0, 1))
print(transform)

# %% [markdown]
# With the identity rotation the transform only moves things 1 m along $x$: the moved frame
# $x', y', z'$ (solid) is parallel to the world frame (dashed), and the point $p = (0.6, 0.5, 0)$,
# given in the moved frame, lands at `transform * p` $= (1.6, 0.5, 0)$ in the world.

# %%
show_transform(transform, "slide 15: origin (1, 0, 0), identity rotation")

# %%
assert transform.getOrigin() == tf.Vector3(*slides.SLIDE_15_ORIGIN)
assert list(transform.getRotation()) == list(slides.SLIDE_15_IDENTITY_XYZW)
assert transform * tf.Vector3(0, 1, 0) == tf.Vector3(1, 1, 0)
assert transform.inverse() * (transform * v) == v
print("Quaternion(0, 0, 0, 1) is the identity: w is last")

# %% [markdown]
# *Try it.* A common slip: `tf::Quaternion(1, 0, 0, 0)` is **not** the identity in tf — it is
# $x = 1$, a half turn about $x$. What does it do to the point $(0, 1, 0)$?

# %%
# Try it
transform_try = tf.Transform(tf.Quaternion(1, 0, 0, 0), tf.Vector3(1, 0, 0))
print(transform_try * tf.Vector3(0, 1, 0))

# %% [markdown]
# ## Slide 16 — A yaw of 90°: the quaternion directly, or createQuaternionFromYaw
#
# > To set the rotation to a yaw angle of 90°:
# > $w = \cos\frac\psi2 = 0.707,\ x = 0,\ y = 0,\ z = \sin\frac\psi2 = 0.707$.
# > Set the rotation using the quaternion directly:
# > `transform.setRotation(tf::Quaternion(0, 0, 0.707, 0.707));`
# > ... or by using a handy function:
# > `transform.setRotation(tf::createQuaternionFromYaw(M_PI / 2));`
#
# Slide 13's derived formula with $\phi = \theta = 0$ and $\psi = \pi/2$ gives the exact values —
# $0.707$ is $\sqrt2/2$ rounded to three digits:

# %%
rpy = derive.get("rpy-to-quaternion").result
yaw_90 = rpy.subs({phi: 0, theta: 0, psi: sp.pi / 2})
display(Math(r"(w, x, y, z) = " + sp.latex(yaw_90.T) + r" \approx " + sp.latex(yaw_90.T.evalf(3))))

# %% [markdown]
# Now set the rotation both ways, as the slide does. The picture shows the result: the moved frame
# is turned by 90° about $z$ — $x'$ points along the world's $y$, $y'$ along $-x$ — so the point
# $p = (0.6, 0.5, 0)$ of the moved frame lands at $(1 - 0.5,\ 0.6,\ 0)$.

# %%
transform.setRotation(tf.Quaternion(0, 0, 0.707, 0.707))
direct = tf.Transform(transform.getBasis(), transform.getOrigin())
transform.setRotation(tf.createQuaternionFromYaw(M_PI / 2))
show_transform(transform, "slide 16: origin (1, 0, 0), yaw 90°")

# %% [markdown]
# Check: `createQuaternionFromYaw(M_PI / 2)` is the exact $(0, 0, \sqrt2/2, \sqrt2/2)$. The slide's
# rounded `Quaternion(0, 0, 0.707, 0.707)` is not a unit quaternion ($0.707^2 \cdot 2 = 0.999698$),
# but `setRotation` divides by its squared length, as tf does, so both lines give the same exact
# 90° rotation: $x$ goes to $y$.

# %%
exact = tf.createQuaternionFromYaw(M_PI / 2)
assert np.allclose(list(exact), ql.to_xyzw(np.array(yaw_90, dtype=float).ravel()), atol=1e-16)
assert math.isclose(tf.Quaternion(*slides.SLIDE_16_YAW_90_XYZW).length2(), 0.999698)
for vector in (tf.Vector3(1, 0, 0), v):
    assert np.allclose(list(direct * vector), list(transform * vector), atol=1e-15)
assert np.allclose(list(transform.getBasis() * tf.Vector3(1, 0, 0)), [0, 1, 0], atol=1e-15)
print("both ways give the rotation\n", np.array([list(transform.getBasis().getRow(i)) for i in range(3)]).round(12) + 0.0)

# %% [markdown]
# *Try it.* tf's `getYaw` reads the yaw back. Try a yaw of 45°, or of 270° (what does `getYaw`
# return then?).

# %%
# Try it
print(tf.getYaw(tf.createQuaternionFromYaw(math.radians(270))))

# %% [markdown]
# ## Slide 17 — Roll, pitch and yaw with createQuaternionFromRPY
#
# > To set the rotation with roll-pitch-yaw angles of 0.2, 0.5, and 1.0 radians, either:
# > compute the corresponding quaternion parameter values using Slide 13 and apply directly, or use
# > another handy function: `transform.setRotation(tf::createQuaternionFromRPY(0.2, 0.5, 1.0));`
#
# Both ways, side by side: slide 13's formula evaluated at the three angles, and tf's function;
# the picture shows the frame the transform now produces, tilted by the roll and pitch and turned
# by the yaw.

# %%
roll, pitch, yaw = slides.SLIDE_17_RPY
by_slide_13 = rpy.subs({phi: roll, theta: pitch, psi: yaw}).evalf(15)
display(Math(r"\text{slide 13 at } (0.2, 0.5, 1.0):\ (w, x, y, z) = " + sp.latex(by_slide_13.T)))
transform.setRotation(tf.createQuaternionFromRPY(0.2, 0.5, 1.0))
print(transform.getRotation())
show_transform(transform, "slide 17: origin (1, 0, 0), RPY (0.2, 0.5, 1.0)")

# %% [markdown]
# Check: tf's `createQuaternionFromRPY` is slide 13 (printed formula) and `quatlearn.from_rpy`,
# reordered to $(x, y, z, w)$; `Matrix3x3.getRPY` gives the angles back; and at a hundred random
# angles the helper agrees with the formula as printed on the slide.

# %%
printed = sp.lambdify([phi, theta, psi], slides.slide_13_rpy())     # slide 13 as printed
q_tf = tf.createQuaternionFromRPY(roll, pitch, yaw)
assert np.allclose(list(q_tf), ql.to_xyzw(np.ravel(printed(roll, pitch, yaw))))
assert np.allclose(list(q_tf), ql.to_xyzw(ql.from_rpy(roll, pitch, yaw)))
assert np.allclose(list(transform.getRotation()), list(q_tf))
assert np.allclose(tf.Matrix3x3(q_tf).getRPY(), (roll, pitch, yaw))
for angles in rng.uniform(-1.5, 1.5, (100, 3)):
    assert np.allclose(list(tf.createQuaternionFromRPY(*angles)),
                       ql.to_xyzw(np.ravel(printed(*angles))))
print("createQuaternionFromRPY(0.2, 0.5, 1.0) =", [round(c, 6) for c in q_tf])

# %% [markdown]
# *Try it.* Build the same rotation from three elemental quaternions with tf's product
# (`createQuaternionFromRPY(r, 0, 0)` is a pure roll, …). In which order must they be multiplied?

# %%
# Try it: change the order
q_roll = tf.createQuaternionFromRPY(0.2, 0, 0)
q_pitch = tf.createQuaternionFromRPY(0, 0.5, 0)
q_yaw = tf.createQuaternionFromRPY(0, 0, 1.0)
print(q_yaw * q_pitch * q_roll, "\n", q_tf)

# %% [markdown]
# ## Beyond the slides — Chaining transforms
#
# Frames form a tree (world → robot base → arm → gripper), and tf chains transforms by multiplying
# them: `t1 * t2` applies `t2` first. The inverse undoes a transform. A point given in the
# gripper's frame is found in the world by applying the chain:

# %%
base = tf.Transform(tf.createQuaternionFromYaw(M_PI / 2), tf.Vector3(1, 0, 0))
arm = tf.Transform(tf.createQuaternionFromRPY(0, -M_PI / 4, 0), tf.Vector3(0, 0, 0.5))
chain = base * arm
tip = tf.Vector3(0.3, 0, 0)
assert np.allclose(list(chain * tip), list(base * (arm * tip)))
identity = chain.inverse() * chain
assert np.allclose([list(identity.getBasis().getRow(i)) for i in range(3)], np.eye(3))
assert np.allclose(list(identity.getOrigin()), [0, 0, 0], atol=1e-15)
print("the gripper tip in the world:", chain * tip)

# %% [markdown]
# *Try it.* tf's `slerp` interpolates between two orientations (notebook 03 has the picture). Where
# is the halfway point between no rotation and a yaw of 90°?

# %%
# Try it
print(tf.Quaternion().slerp(tf.createQuaternionFromYaw(M_PI / 2), 0.5),
      tf.createQuaternionFromYaw(M_PI / 4))

# %% [markdown]
# **Next:** [07 · quaternions in ROS messages](07-ros-messages.ipynb).
# **Back:** [05 · roll, pitch and yaw](05-roll-pitch-yaw.ipynb).
