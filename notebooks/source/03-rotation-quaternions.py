# %% [markdown]
# # 03 · Quaternions as rotations — axis and angle, unit norm, rotating a point (slides 8–10)
#
# A unit quaternion describes a rotation: an axis and an angle packed into four numbers. Slide 8
# builds the quaternion of a rotation, slide 9 reads off its components and says it must have
# magnitude 1, slide 10 turns a point with the "sandwich" $q\,P\,q^*$. Beyond the slides, this
# notebook also goes back from a quaternion to its axis and angle, and interpolates smoothly
# between two orientations (slerp).
#
# quatlearn's convention, used in every picture: rotations are **active** — `rotate(q, v)` turns
# the vector `v` by the angle about the axis, in the same coordinates; the columns of
# `to_matrix(q)` are where the $x$, $y$, $z$ axes go. Turns are right-handed (thumb along the
# axis, fingers curl the positive way). Angles in radians.

# %%
import numpy as np
import sympy as sp
from figures import (
    AXIS_COLORS,
    draw_arc,
    draw_frame,
    draw_points,
    draw_turn_seen_down_axis,
    draw_vector,
    figure_3d,
    show,
)
from IPython.display import Markdown, Math, display

import quatlearn as ql
from quatlearn import derive
from quatlearn.derive import slides

rng = np.random.default_rng(8)  # every random number in this notebook comes from this seed
(a_x, a_y, a_z), beta = sp.symbols("a_x a_y a_z", real=True), sp.Symbol("beta", real=True)

# %% [markdown]
# ## Slide 8 — A rotation as an axis and an angle
#
# > A rotation from frame B to frame A can be described by rotating B about a unit-length vector
# > $\mathbf{a}$ by an angle $\beta$. Mathematically, this action is represented as a quaternion
# > by: $q_B^A = \cos\left(\frac{\beta}{2}\right) + \sin\left(\frac{\beta}{2}\right)\mathbf{a}$.
#
# Note the **half** angle: the quaternion holds $\beta/2$, because the sandwich of slide 10 uses
# $q$ twice. The picture shows a frame before and after a turn by $\beta = 100°$ about an axis
# $\mathbf a$ (black): the thin coloured arcs are the paths of the tips of the $x$, $y$, $z$ axes.
# On the right, the same turn seen looking down $\mathbf a$: a vector $\mathbf u$ perpendicular to
# the axis turns by exactly $\beta$, counter-clockwise.

# %%
axis = ql.normalize([0.0, 0.35, -0.25, 1.0])[1:]       # a unit axis a (x, y, z)
angle = np.radians(100)                                 # β
q = ql.from_axis_angle(axis, angle)
u = np.cross(axis, [0.0, 0.0, 1.0])
u /= np.linalg.norm(u)                                  # a unit vector perpendicular to a

fig, (before, after, down) = figure_3d(
    "before: frame A", "after: frame B = A turned by β about a", "the angle β, seen down a",
    flat=(2,),
)
draw_frame(before, label="A")
draw_frame(after, label="A", faded=True)
draw_frame(after, q, label="B")
draw_vector(after, 1.25 * axis, color="black", label="a", width=3)
for column, color in enumerate(AXIS_COLORS):
    draw_arc(after, axis, angle, np.eye(3)[column], color=color, width=1.3)
draw_turn_seen_down_axis(down, axis, angle, u)
show(fig)
print("q =", q.round(4), " (w, x, y, z)")

# %% [markdown]
# The `axis-angle` derivation writes slide 8's formula as a column $(w, x, y, z)$, checks it
# against slide 9's components, proves it has magnitude 1 for a unit axis, and shows that adding a
# full turn ($\beta + 2\pi$) gives $-q$ — the same rotation. For an axis of any non-zero length it
# divides by the length first (quatlearn's `from_axis_angle` does this).

# %%
axis_angle = derive.get("axis-angle")
display(axis_angle)

# %% [markdown]
# Check what the picture shows: `from_axis_angle` is the derived formula; the axis itself does not
# move; a vector perpendicular to it turns by exactly $\beta$, in the right-handed sense (the cross
# product of before and after points along $+\mathbf a$).

# %%
axis_angle.check()
formula = sp.lambdify([(a_x, a_y, a_z), beta], axis_angle.result)
assert np.allclose(np.ravel(formula(axis, angle)), q, rtol=1e-12, atol=1e-15)
printed = sp.lambdify([(a_x, a_y, a_z), beta], slides.slide_9_axis_angle())  # as on the slide
assert np.allclose(np.ravel(printed(axis, angle)), q, rtol=1e-12, atol=1e-15)
assert np.allclose(ql.rotate(q, axis), axis)                             # the axis stays put
turned = ql.rotate(q, u)
assert np.isclose(np.arccos(np.clip(np.dot(u, turned), -1, 1)), angle)  # u turns by β ...
assert np.allclose(np.cross(u, turned) / np.sin(angle), axis)           # ... right-handed about a
print("axis fixed, perpendicular vectors turned by", np.degrees(angle).round(6), "degrees")

# %% [markdown]
# *Try it.* A quarter turn about $z$ should take $x$ to $y$. Change the axis and the angle and
# predict where $x$ goes before you run the cell.

# %%
# Try it: change the axis and the angle
q_try = ql.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
print("q =", q_try.round(4), "  x goes to", ql.rotate(q_try, [1.0, 0.0, 0.0]).round(12) + 0.0)

# %% [markdown]
# ## Slide 9 — The components, and why a rotation quaternion has magnitude 1
#
# > The $x$, $y$ and $z$ components of the vector $\mathbf a$ are the $\hat{i}$, $\hat{j}$ and
# > $\hat{k}$ components of the quaternion:
# > $q_B^A = \underbrace{\cos\left(\tfrac{\beta}{2}\right)}_w
# > + \underbrace{a_x \sin\left(\tfrac{\beta}{2}\right)}_x\hat{i}
# > + \underbrace{a_y \sin\left(\tfrac{\beta}{2}\right)}_y\hat{j}
# > + \underbrace{a_z \sin\left(\tfrac{\beta}{2}\right)}_z\hat{k}$.
# > Rotation quaternions must always have a magnitude of 1, just like rotation matrices must have a
# > determinant of +1.
#
# The derivation (above) proved $\|q\|^2 = \cos^2\tfrac\beta2 + \sin^2\tfrac\beta2\,\|\mathbf a\|^2$,
# which is 1 exactly when the axis has length 1. These are its claims about the norm:

# %%
for step in axis_angle.steps:
    if step.holds and "unit" in step.text:
        display(Markdown(f"*{step.text}* ✓"), Math(step.latex))

# %% [markdown]
# Check with a thousand random axes and angles: every `from_axis_angle` quaternion has magnitude 1
# and its rotation matrix has determinant $+1$ (slide 12 will derive that matrix); $q$ and $-q$
# give the same rotation; an axis of length 2 gives the same quaternion as the unit axis.

# %%
axes = rng.normal(size=(1000, 3))
angles = rng.uniform(-np.pi, np.pi, 1000)
many = ql.from_axis_angle(axes, angles)
unit_axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
on_slide = np.array(printed(unit_axes.T, angles), dtype=float).reshape(4, -1).T   # slide 9
assert np.allclose(many, on_slide)                                        # the components
assert np.allclose(ql.norm(many), 1.0)                                    # magnitude 1
assert np.allclose(np.linalg.det(ql.to_matrix(many)), 1.0)                # det R = +1
assert np.allclose(ql.to_matrix(-many), ql.to_matrix(many))               # q and −q: same rotation
assert np.allclose(ql.from_axis_angle(2 * unit_axes[0], angles[0]), many[0])   # any length
print("‖q‖ = 1 and det R = 1 for all", len(many), "rotations")

# %% [markdown]
# *Try it.* What does a non-unit quaternion do? quatlearn's `rotate` divides by $\|q\|^2$ (as ROS
# tf does), so $3q$ turns a vector exactly like $q$ — but the raw sandwich $q\,P\,q^*$ of slide 10
# would also stretch it by $\|q\|^2$. Try a zero axis, too.

# %%
# Try it: scale q, or pass a zero axis
print(ql.rotate(3 * q, [1.0, 0.0, 0.0]).round(6), ql.rotate(q, [1.0, 0.0, 0.0]).round(6))
try:
    ql.from_axis_angle([0.0, 0.0, 0.0], 1.0)
except ValueError as error:
    print("ValueError:", error)

# %% [markdown]
# ## Slide 10 — Rotating a point: $P_B = q\,P_A\,q^*$
#
# > To transform a point using a rotation quaternion, the point is represented as a quaternion with
# > the real part equal to zero: $P_A = 0 + x_A\hat{i} + y_A\hat{j} + z_A\hat{k}$. The actual
# > transformation is then performed by: $P_B = q_B^A P_A (q_B^A)^{-1}$. Because the magnitude of a
# > rotation quaternion is 1, the inverse is just the complex conjugate:
# > $P_B = q_B^A P_A (q_B^A)^*$.
#
# The picture: the point $P_A$ (orange) turned by the same $q$ as above goes to $P_B$ (purple),
# along a circle around the axis $\mathbf a$ — its distance from the origin and from the axis do
# not change.

# %%
point = np.array([0.9, -0.6, 0.3])
moved = ql.rotate(q, point)
centre = np.dot(point, axis) * axis                     # the foot of P on the axis

fig, ax = figure_3d(r"a point rotated: $P_B = q\,P_A\,q^*$", size=4.4)
draw_vector(ax, 1.3 * axis, color="black", label="a", width=3)
draw_points(ax, point, color="tab:orange", label="$P_A$")
draw_points(ax, moved, color="tab:purple", label="$P_B$")
path = draw_arc(ax, axis, angle, point - centre, center=centre, color="gray", width=2)
ax.text(*path[len(path) // 2] * 1.1, "β", color="gray", fontsize=12)
for end in (point, moved):
    ax.plot(*np.array([centre, end]).T, color="gray", linestyle=":", linewidth=1)
    ax.plot(*np.array([np.zeros(3), end]).T, color="gray", linewidth=0.8)
show(fig)
print("P_A =", point, " P_B =", moved.round(4))

# %% [markdown]
# The `point-rotation` derivation multiplies out $q\,P_A$ and then $(q\,P_A)\,q^*$ for a general
# $q$. It proves that the real part of the result is always 0 (the result is again a point), that
# $q^{-1} = q^*$ when $\|q\| = 1$ (using slide 7's derived inverse), and that a unit $q$ keeps
# lengths. For any non-zero $q$ it also uses the true inverse, $q\,P_A\,q^{-1}$, and shows that
# every multiple $kq$ gives the same rotation.

# %%
point_rotation = derive.get("point-rotation")
display(point_rotation)

# %% [markdown]
# Check the slide with quatlearn's own product: the sandwich built from `multiply` and
# `conjugate` has real part 0 and vector part `rotate(q, P)`; $q^{-1} = q^*$ for a unit $q$; and
# lengths are kept — for a thousand random rotations and points.

# %%
p_a = np.r_[0.0, point]                                          # the point as a pure quaternion
p_b = ql.multiply(ql.multiply(q, p_a), ql.conjugate(q))         # q P_A q*
assert np.isclose(p_b[0], 0.0, atol=1e-15)                      # real part 0
assert np.allclose(p_b[1:], moved)                               # = quatlearn.rotate
assert np.allclose(ql.inverse(q), ql.conjugate(q))               # unit q: q⁻¹ = q*

points = rng.normal(size=(1000, 3))
sandwich = ql.multiply(ql.multiply(many, np.c_[np.zeros(1000), points]), ql.conjugate(many))
assert np.allclose(sandwich[:, 0], 0.0, atol=1e-12)
assert np.allclose(sandwich[:, 1:], ql.rotate(many, points))
assert np.allclose(np.linalg.norm(ql.rotate(many, points), axis=1), np.linalg.norm(points, axis=1))
print("q P q* = (0, rotate(q, P)) and |P| is kept, for 1000 random rotations and points")

# %% [markdown]
# *Try it.* Rotations do not commute: turning about $x$ then $z$ is not turning about $z$ then $x$.
# The product $q_2 q_1$ means "first $q_1$, then $q_2$" (the rightmost factor of a sandwich acts
# first). Check both orders on a point.

# %%
# Try it: change the two rotations
q1 = ql.from_axis_angle([1.0, 0.0, 0.0], np.pi / 2)
q2 = ql.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
p = np.array([0.0, 1.0, 0.0])
print("q1 then q2:", ql.rotate(ql.multiply(q2, q1), p).round(12) + 0.0,
      "  = step by step:", ql.rotate(q2, ql.rotate(q1, p)).round(12) + 0.0)
print("q2 then q1:", ql.rotate(ql.multiply(q1, q2), p).round(12) + 0.0)

# %% [markdown]
# ## Beyond the slides — From a quaternion back to its axis and angle
#
# Slide 9 read backwards: $w = \cos\frac\beta2$ and $\|(x, y, z)\| = \sin\frac\beta2$, so
# $\beta = 2\,\mathrm{atan2}(\|(x, y, z)\|, w)$ and the axis is the vector part divided by its
# length. The derivation shows why `atan2` and not $2\arccos w$: `acos` loses half the digits near
# the identity and needs $\|q\| = 1$ exactly; `atan2` needs neither.

# %%
back = derive.get("axis-angle-from-quaternion")
display(back)

# %%
axes_back, angles_back = ql.to_axis_angle(many)
# to_axis_angle gives β in [0, π]: a turn by −β about a is a turn by β about −a
flip = np.where(angles < 0, -1.0, 1.0)
assert np.allclose(angles_back, np.abs(angles))
assert np.allclose(axes_back, flip[:, None] * unit_axes)
assert np.allclose(ql.to_axis_angle(5 * q)[1], angle)            # any non-zero length works
assert np.allclose(ql.from_axis_angle(axes_back, angles_back), ql.canonical(many))
print("axis and angle recovered for all", len(many), "rotations")

# %% [markdown]
# *Try it.* The identity has no axis; quatlearn reports axis $(1, 0, 0)$ and angle 0. What about a
# half turn, $w = 0$?

# %%
# Try it
print(ql.to_axis_angle(ql.identity()), ql.to_axis_angle([0.0, 0.0, 1.0, 0.0]))

# %% [markdown]
# ## Beyond the slides — Slerp: turning smoothly from one orientation to another
#
# To animate a robot from orientation $q_0$ to $q_1$, turn about one fixed axis at a constant rate:
# $q(t) = q_0\,(q_0^{-1} q_1)^t$ for $t$ from 0 to 1. The `slerp` derivation writes this in closed
# form, $q(t) = \big(\sin((1-t)\Omega)\,q_0 + \sin(t\Omega)\,q_1\big)/\sin\Omega$ with
# $\cos\Omega = q_0\cdot q_1$, proves it stays a unit quaternion, and that the angle from $q_0$
# grows evenly with $t$. It also handles the two practical details: take $-q_1$ when
# $q_0\cdot q_1 < 0$ (the shorter way round), and the small-angle limit.

# %%
slerp = derive.get("slerp")
display(slerp)

# %% [markdown]
# The picture: frames along the slerp from $q_0$ (identity) to $q_1$ at $t = 0, \tfrac14, \tfrac12,
# \tfrac34, 1$, with the paths of the axis tips; on the right, the angle turned from $q_0$ against
# $t$ — a straight line for slerp, while simply normalising the straight line
# $(1-t)q_0 + t\,q_1$ between the two quaternions (the derivation's small-angle limit, used here at
# a large angle) turns unevenly: fast in the middle, slow at the ends.

# %%
q0 = ql.identity()
q1 = ql.from_axis_angle([0.3, 0.4, 1.0], 3.0)
ts = np.linspace(0.0, 1.0, 41)
path_q = ql.slerp(q0, q1, ts)
line = sp.lambdify([sp.symbols("w0 x0 y0 z0", real=True), sp.symbols("w1 x1 y1 z1", real=True),
                    sp.Symbol("t", real=True)], slerp.results["small_angle"])
straight = ql.normalize(np.array(line(q0, q1, ts), dtype=float).reshape(4, -1).T)


def angle_from_q0(qs):
    return ql.to_axis_angle(ql.multiply(ql.conjugate(q0), qs))[1]


fig, (frames, rate) = figure_3d("slerp from q0 to q1", "angle turned from q0", charts=(1,))
for t_mark in (0.0, 0.25, 0.5, 0.75, 1.0):
    draw_frame(frames, ql.slerp(q0, q1, t_mark), scale=0.9, faded=0.0 < t_mark < 1.0,
               label={0.0: "0", 1.0: "1"}.get(t_mark))
for column, color in enumerate(AXIS_COLORS):
    frames.plot(*(0.9 * ql.rotate(path_q, np.eye(3)[column])).T, color=color, linewidth=1)
rate.set_xlim(0, 1)
rate.set_ylim(0, 3.2)
rate.plot(ts, angle_from_q0(path_q), color="tab:purple", label="slerp: even")
rate.plot(ts, angle_from_q0(straight), color="tab:gray", linestyle="--",
          label="normalised straight line")
rate.set_xlabel("t")
rate.set_ylabel("angle from q0 (rad)")
rate.legend(fontsize=8, loc="upper left")
show(fig)

# %%
assert np.allclose(ql.norm(path_q), 1.0)                              # unit all the way
assert np.allclose(angle_from_q0(path_q), ts * 3.0)                  # the angle grows evenly
assert np.allclose(path_q[0], q0) and np.allclose(path_q[-1], q1)   # the ends
assert not np.allclose(angle_from_q0(straight), ts * 3.0, atol=1e-3)  # the straight line does not
# shortest path: −q1 is the same rotation, and slerp to it takes the same (short) way
assert np.allclose(ql.to_matrix(ql.slerp(q0, -q1, ts)), ql.to_matrix(path_q))
print("slerp turns at a constant rate:", 3.0, "rad per unit of t")

# %% [markdown]
# *Try it.* Slerp between two random orientations of your own, and check the speed is constant.

# %%
# Try it: change the seed or the two orientations
ends = ql.normalize(np.random.default_rng(10).normal(size=(2, 4)))
halfway = ql.slerp(ends[0], ends[1], 0.5)
print("halfway:", halfway.round(4), " norm", ql.norm(halfway).round(12))

# %% [markdown]
# **Next:** [04 · the equivalent rotation matrix](04-rotation-matrix.ipynb).
# **Back:** [02 · product matrix and inverse](02-product-matrix-inverse.ipynb).
