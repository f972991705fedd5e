# %% [markdown]
# # 04 · The equivalent rotation matrix (slides 11–12)
#
# Slide 10 rotates a point with two quaternion products. Slides 11 and 12 turn those products into
# one 3×3 matrix $R$, so that $P_B = R\,P_A$ — the rotation matrix of a quaternion, which is what
# most robotics code and ROS tf use underneath. Beyond the slides, the notebook also goes back from
# a rotation matrix to its quaternion (Shepperd's method), and shows why that needs four branches.
#
# Conventions as everywhere: `(w, x, y, z)`, Hamilton product, active rotation, so
# `to_matrix(q) @ v == rotate(q, v)`; the columns of $R$ are the images of the $x$, $y$, $z$ axes.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from figures import AXIS_COLORS, draw_frame, figure_3d, show
from IPython.display import Markdown, Math, display

import quatlearn as ql
from quatlearn import derive
from quatlearn.derive import slides

rng = np.random.default_rng(11)  # every random number in this notebook comes from this seed
w, x, y, z = sp.symbols("w x y z", real=True)
x_A, y_A, z_A = sp.symbols("x_A y_A z_A", real=True)
m = sp.Matrix(3, 3, lambda r, c: sp.Symbol(f"m{r}{c}", real=True))  # m00 … m22, row-major

# %% [markdown]
# ## Slide 11 — The sandwich as a product of matrices
#
# > Expressing the transformation as a matrix equation:
# > $P_B = \underbrace{[\,4\times4 \text{ matrix of } q_B^A\,]}_{q_B^A}\;
# > \underbrace{[\,4\times4 \text{ matrix of } P_A\,]}_{P_A}\;
# > \underbrace{(w, -x, -y, -z)^T}_{(q_B^A)^*}$.
# > This can be re-organized into a rotation matrix equation: $P_B = R_{q_B^A} P_A$.
#
# The two 4×4 matrices are slide 6's left-multiplication matrix $L(\cdot)$, filled with the
# components of $q$ and of the pure quaternion $P_A$; multiplying by them is multiplying by $q$
# and by $P_A$. Here are the three factors as the slide prints them:

# %%
q_factor, p_factor, star_factor = slides.slide_11_factors()
display(Math(r"P_B = " + sp.latex(q_factor) + sp.latex(p_factor) + sp.latex(star_factor)))

# %% [markdown]
# The `rotation-matrix` derivation builds the factors from slide 6's $L$ (and checks they are the
# slide's), multiplies them out, checks the product is slide 10's sandwich, and then — because
# every entry is linear in $P_A$ — reads off $R$ as the Jacobian with respect to $(x_A, y_A, z_A)$.
# It then proves $R^TR = \|q\|^4 I$ and $\det R = \|q\|^6$, so $R$ is a rotation exactly when $q$
# is a unit quaternion, and finally divides by $\|q\|^2$ to get a rotation for *any* non-zero $q$
# (what quatlearn's `to_matrix` and ROS tf use).

# %%
rotation_matrix = derive.get("rotation-matrix")
display(rotation_matrix)

# %% [markdown]
# Check the slide with numbers: the three printed factors, evaluated at a unit $q$ and a point, give
# $(0, P_B)$ — the same $P_B$ as `quatlearn.rotate` and as `to_matrix(q) @ P_A`.

# %%
factors = sp.lambdify([(w, x, y, z), (x_A, y_A, z_A)], q_factor * p_factor * star_factor)
q = ql.from_axis_angle([1.0, 2.0, 2.0], 2.0)
point = np.array([0.5, -1.0, 2.0])
product = np.ravel(factors(q, point))
assert np.isclose(product[0], 0.0, atol=1e-15)
assert np.allclose(product[1:], ql.rotate(q, point))
assert np.allclose(ql.to_matrix(q) @ point, ql.rotate(q, point))
print("L(q) L(P_A) q* =", product.round(12) + 0.0, " = (0, R P_A)")

# %% [markdown]
# *Try it.* Do the same with a non-unit quaternion, say $2q$: the product of the slide's factors is
# stretched by $\|q\|^2 = 4$, because $q^*$ is only the inverse of a unit quaternion.

# %%
# Try it: change the scale
print(np.ravel(factors(2 * q, point)).round(6), "vs", ql.rotate(q, point).round(6))

# %% [markdown]
# ## Slide 12 — The equivalent rotation matrix
#
# > This yields the equivalent rotation matrix, which is defined in terms of the individual
# > quaternion components:
# > $R_{q_B^A} = \begin{bmatrix} w^2 + x^2 - y^2 - z^2 & 2(xy - wz) & 2(xz + wy) \\
# > 2(xy + wz) & w^2 - x^2 + y^2 - z^2 & 2(-wx + yz) \\
# > 2(xz - wy) & 2(wx + yz) & w^2 - x^2 - y^2 + z^2 \end{bmatrix}$
#
# The derivation reached exactly this matrix (`check()` compares it entry by entry). For a unit
# quaternion the diagonal is often written with $w^2 = 1 - x^2 - y^2 - z^2$ substituted; and for
# any non-zero $q$, dividing by $\|q\|^2$ gives a rotation:

# %%
rotation_matrix.check()
results = rotation_matrix.results
display(Markdown("*derived, as on slide 12:*"), Math(r"R = " + sp.latex(results["matrix"])))
display(Markdown("*the same for a unit $q$:*"), Math(r"R = " + sp.latex(results["matrix_unit"])))

# %% [markdown]
# The picture: the columns of $R$ are where the axes go. Left, the frame before (dashed) and after
# the rotation $q$ (solid), each new axis labelled by the column of $R$ it is; right, the entries
# of $R$, with each column coloured like its axis.

# %%
matrix = ql.to_matrix(q)
fig, (frames, table) = figure_3d("axes before (dashed) and after", "R = to_matrix(q)",
                                 flat=(1,))
draw_frame(frames, faded=True)
for column, (name, color) in enumerate(zip(("R[:,0]", "R[:,1]", "R[:,2]"), AXIS_COLORS)):
    tip = matrix[:, column]
    frames.quiver(0, 0, 0, *tip, color=color, linewidth=2.2, arrow_length_ratio=0.12)
    frames.text(*(1.12 * tip), name, color=color, fontsize=9)
table.set_xlim(-0.5, 2.5)
table.set_ylim(2.6, -0.9)
for row in range(3):
    for column in range(3):
        table.text(column, row, f"{matrix[row, column]:+.3f}", ha="center", va="center",
                   fontsize=12, color=AXIS_COLORS[column])
for column, name in enumerate("xyz"):
    table.text(column, -0.6, f"image of {name}", ha="center", fontsize=9, color=AXIS_COLORS[column])
show(fig)

# %% [markdown]
# Check slide 12 with numbers, for a thousand random quaternions *of any length*: the slide's
# matrix divided by $\|q\|^2$ is `to_matrix(q)`, a proper rotation ($R^TR = I$, $\det R = 1$) that
# rotates vectors exactly like `rotate`; for unit quaternions the slide's matrix needs no division.
# An independent library, SciPy, agrees (it stores quaternions as $(x, y, z, w)$).

# %%
printed = sp.lambdify([(w, x, y, z)], slides.slide_12_rotation_matrix())   # as on slide 12
qs = rng.normal(size=(1000, 4))
vectors = rng.normal(size=(1000, 3))
matrices = ql.to_matrix(qs)
for q_i, R_i in zip(qs[:100], matrices[:100]):
    assert np.allclose(printed(q_i) / ql.norm(q_i) ** 2, R_i)               # slide 12 / ‖q‖²
    assert np.allclose(printed(q_i / ql.norm(q_i)), R_i)                     # unit q: slide 12
assert np.allclose(np.swapaxes(matrices, -1, -2) @ matrices, np.eye(3))     # RᵀR = I
assert np.allclose(np.linalg.det(matrices), 1.0)                            # det R = 1
assert np.allclose(np.einsum("nij,nj->ni", matrices, vectors), ql.rotate(qs, vectors))
try:
    from scipy.spatial.transform import Rotation
except ImportError:  # SciPy is optional: the check above does not need it
    Rotation = None
if Rotation is not None:
    assert np.allclose(Rotation.from_quat(ql.to_xyzw(ql.normalize(qs))).as_matrix(), matrices)
print("to_matrix(q) is slide 12 divided by ‖q‖²: a rotation for all", len(qs), "quaternions")

# %% [markdown]
# *Try it.* Predict the matrix of a quarter turn about $z$ (columns: where $x$, $y$, $z$ go) and
# check. Then try a half turn about $x$.

# %%
# Try it
print(ql.to_matrix(ql.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)).round(12) + 0.0)

# %% [markdown]
# ## Beyond the slides — From a rotation matrix back to a quaternion
#
# The diagonal and the off-diagonal sums of $R$ give every product of two components:
# $1 + \operatorname{tr}R = 4w^2$, $m_{21} - m_{12} = 4wx$, and so on. Solving for $w$ first and
# dividing the rest by $4w$ works — except near a half turn, where $w \to 0$. Shepperd's method
# has four branches, one per component, and takes the branch of the *largest* component, whose
# divisor is then at least 2. The `matrix-to-quaternion` derivation proves every identity it
# uses, solves each branch, and tests each at exact rational rotations (half turns included).

# %%
to_quaternion = derive.get("matrix-to-quaternion")
display(to_quaternion)

# %% [markdown]
# The picture: turn about an axis from 0 to 360° and watch the four squares $4w^2, 4x^2, 4y^2,
# 4z^2$, read off the matrix with the derived `four_squares`. $4w^2$ falls to 0 at the half turn
# (180°), where the $w$-branch would divide by zero; the largest square — the branch quatlearn's
# `from_matrix` takes — is never below 1.

# %%
four = sp.lambdify([m], to_quaternion.results["four_squares"])
turn_axis = np.array([0.3, 0.5, 0.8])
turn_angles = np.linspace(0.0, 2 * np.pi, 181)
squares = np.array([np.ravel(four(R.ravel())) for R in ql.to_matrix(ql.from_axis_angle(turn_axis,
                                                                               turn_angles))])
fig, ax = plt.subplots(figsize=(6.4, 3.2))
for column, (name, color) in enumerate(zip("wxyz", ("black", *AXIS_COLORS))):
    ax.plot(np.degrees(turn_angles), squares[:, column], color=color, label=f"4{name}²")
ax.plot(np.degrees(turn_angles), squares.max(axis=1), color="orange", linewidth=5, alpha=0.35,
        label="largest: the branch used")
ax.axhline(1.0, color="gray", linestyle=":", linewidth=1)
ax.set_xticks(range(0, 361, 45))
ax.set_xlabel("angle turned about a = (0.3, 0.5, 0.8) (degrees)")
ax.set_title("Shepperd's method: the four squares along a full turn", fontsize=10)
ax.legend(fontsize=8, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.2))
ax.grid(alpha=0.3)
show(fig)

# %% [markdown]
# Check: `from_matrix` gives back every quaternion (up to the sign, which it chooses so that
# $w \ge 0$) — including exact half turns; at a half turn the single $w$-branch breaks down
# (it divides by $4w = 0$), and `from_matrix` refuses a matrix that is not a rotation.

# %%
assert squares.max(axis=1).min() >= 1.0 - 1e-12                 # the chosen divisor is ≥ 2
unit = ql.normalize(qs)
half_turns = ql.from_axis_angle(rng.normal(size=(100, 3)), np.pi)  # w = 0
for batch in (unit, half_turns):
    assert np.allclose(ql.from_matrix(ql.to_matrix(batch)), ql.canonical(batch), atol=1e-12)
w_branch = sp.lambdify([m], to_quaternion.results["branch_w"])
with np.errstate(divide="ignore", invalid="ignore"):
    naive = np.ravel(w_branch(ql.to_matrix([0.0, 1.0, 0.0, 0.0]).ravel()))   # half turn about x
assert not np.all(np.isfinite(naive))
assert np.allclose(ql.from_matrix(ql.to_matrix([0.0, 1.0, 0.0, 0.0])), [0, 1, 0, 0])
try:
    ql.from_matrix(np.diag([1.0, 1.0, -1.0]))                     # a mirror, not a rotation
except ValueError as error:
    print("ValueError:", error)
else:
    raise AssertionError("from_matrix accepted a reflection")
print("w-branch alone at a half turn:", naive, "  from_matrix:", ql.from_matrix(np.diag([1.0, -1, -1])))

# %% [markdown]
# *Try it.* Build a rotation matrix by hand (say, the columns $y, z, x$: a turn of 120° about
# $(1, 1, 1)$) and find its quaternion and its axis and angle.

# %%
# Try it: edit the matrix (it must be a rotation)
by_hand = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
q_hand = ql.from_matrix(by_hand)
axis_hand, angle_hand = ql.to_axis_angle(q_hand)
print("q =", q_hand.round(6), " axis", axis_hand.round(6), " angle", np.degrees(angle_hand).round(6))

# %% [markdown]
# **Next:** [05 · roll, pitch and yaw](05-roll-pitch-yaw.ipynb).
# **Back:** [03 · quaternions as rotations](03-rotation-quaternions.ipynb).
