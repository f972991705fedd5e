# %% [markdown]
# # 02 · The product as a matrix; conjugate, magnitude and inverse (slides 6–7)
#
# Slide 6 writes the quaternion product as a 4×4 matrix times a column, which is how the
# rotation matrix of slide 12 will be found later. Slide 7 defines the conjugate, the magnitude
# and the inverse — and prints the inverse wrongly: this notebook shows the slide's formula
# failing and the derived one holding.
#
# As in every notebook: quaternions are `(w, x, y, z)`, the product is Hamilton's, each claim is
# checked by an `assert` cell, and each slide ends with a *Try it* cell.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from figures import show
from IPython.display import Math, display

import quatlearn as ql
from quatlearn import derive
from quatlearn.derive import slides

rng = np.random.default_rng(6)  # every random number in this notebook comes from this seed
w1, x1, y1, z1 = sp.symbols("w1 x1 y1 z1", real=True)
w2, x2, y2, z2 = sp.symbols("w2 x2 y2 z2", real=True)
w, x, y, z = sp.symbols("w x y z", real=True)

# %% [markdown]
# ## Slide 6 — The product as a matrix equation
#
# > It is helpful to represent a quaternion multiplication as a matrix equation:
# > $\begin{bmatrix} w_3 \\ x_3 \\ y_3 \\ z_3 \end{bmatrix} =
# > \begin{bmatrix} w_1 & -x_1 & -y_1 & -z_1 \\ x_1 & w_1 & -z_1 & y_1 \\
# > y_1 & z_1 & w_1 & -x_1 \\ z_1 & -y_1 & x_1 & w_1 \end{bmatrix}
# > \begin{bmatrix} w_2 \\ x_2 \\ y_2 \\ z_2 \end{bmatrix}$
# > — and the example of slide 5 becomes the same matrix with $y_1 = z_1 = 0$ times
# > $(w_2, 0, y_2, 0)$.
#
# Why a matrix at all? Every component of $q_1 q_2$ (slide 5) is *linear* in the components of
# $q_2$, so the product is a matrix $L(q_1)$ times the column $q_2$ — and that matrix is the
# Jacobian of the product with respect to $q_2$. The product is linear in $q_1$ too, which gives a
# second matrix $R(q_2)$ with $q_1 q_2 = R(q_2)\, q_1$ (not on the slide, but slide 11 needs both
# kinds of factor). That $L$ and $R$ commute is associativity in disguise.

# %%
product_matrix = derive.get("product-matrix")
display(product_matrix)

# %% [markdown]
# Check: the derived $L(q_1)$ is the slide's matrix entry by entry, and multiplying by it is the
# same as `quatlearn.multiply` — from the left with $L(q_1)$, from the right with $R(q_2)$ —
# at random quaternions.

# %%
product_matrix.check()                       # raises if any entry differs from slide 6
L = sp.lambdify([(w1, x1, y1, z1)], product_matrix.results["left"])
R = sp.lambdify([(w2, x2, y2, z2)], product_matrix.results["right"])
for p, q in rng.normal(size=(5, 2, 4)):
    assert np.allclose(L(p) @ q, ql.multiply(p, q), rtol=1e-12, atol=1e-12)
    assert np.allclose(R(q) @ p, ql.multiply(p, q), rtol=1e-12, atol=1e-12)
    assert np.allclose(L(p) @ R(q), R(q) @ L(p))          # associativity
example_matrix, example_column = slides.slide_6_example()
example = {w1: 2, x1: 3, y1: 0, z1: 0}
assert sp.Matrix(product_matrix.results["left"]).subs(example) == example_matrix.subs(example)
print("L(q1) q2 = R(q2) q1 = q1 q2, and the slide's example matrix is L(2 + 3i)")
display(Math(r"L(2 + 3i) = " + sp.latex(example_matrix.subs(example))))

# %% [markdown]
# *Try it.* $L(q)$ for a unit quaternion is an orthogonal matrix ($L^T L = I$), so multiplying by
# a unit quaternion keeps lengths. Check it for your own $q$, then for a non-unit one: what is
# $L^T L$ then?

# %%
# Try it: change q
q = ql.normalize([1.0, 2.0, -1.0, 0.5])
print(np.round(L(q).T @ L(q), 12))

# %% [markdown]
# ## Slide 7 — Conjugate, magnitude and inverse
#
# > The complex conjugate of a quaternion is defined by $q^* = w - x\hat{i} - y\hat{j} - z\hat{k}$.
# > Like any other vector, a quaternion's magnitude is $\|q\| = \sqrt{w^2 + x^2 + y^2 + z^2}$.
# > The inverse of a quaternion is computed using the complex conjugate and the magnitude:
# > $q^{-1} = \dfrac{q^*}{\|q\|}$.
#
# The conjugate and the magnitude are right. The inverse is not, unless $\|q\| = 1$: the
# derivation multiplies $q$ by its conjugate, finds $q\,q^* = \|q\|^2$ (a real number), and so
# $q^{-1} = q^*/\|q\|^2$. It then **refutes** the slide's $q^*/\|q\|$ (steps marked ✗) — with the
# counter-example $q = 2$, whose inverse is $\tfrac12$, not $1$ — and shows that for a unit
# quaternion the two agree, which is why the slip goes unnoticed in rotation code.

# %%
inverse = derive.get("inverse")
display(inverse)

# %% [markdown]
# Check it numerically, next to each other, at $q = 1 + 2i + 3j + 4k$ (so $\|q\| = \sqrt{30}$):
# the slide's formula, exactly as printed (transcribed in `quatlearn.derive.slides`), gives
# $q\,q^{-1} = \sqrt{30}$ instead of $1$. The derived inverse — `quatlearn.inverse` — gives $1$.

# %%
inverse.check()                              # the derived inverse is q*/‖q‖²
erratum = inverse.errata[0]
assert erratum.slide == 7
print(f"Erratum, slide {erratum.slide}: the slide prints {erratum.printed}; derived: {erratum.correct}")
print("Counter-example:", erratum.counterexample)

slide_inverse = sp.lambdify([(w, x, y, z)], slides.slide_7_inverse())   # as printed: q*/‖q‖
q = np.array([1.0, 2.0, 3.0, 4.0])
with_slide = ql.multiply(q, np.ravel(slide_inverse(q)))
with_derived = ql.multiply(q, ql.inverse(q))
print("q · (q*/‖q‖)  =", with_slide.round(6), "  <- the slide's inverse: not 1")
print("q · (q*/‖q‖²) =", with_derived.round(12) + 0.0, "  <- quatlearn.inverse")
assert not np.allclose(with_slide, [1, 0, 0, 0])                  # the slide's formula fails
assert np.isclose(with_slide[0], np.sqrt(30))                     # it is off by ‖q‖
assert np.allclose(with_derived, [1, 0, 0, 0], atol=1e-15)        # the derived one holds
assert np.allclose(ql.multiply(ql.inverse(q), q), [1, 0, 0, 0], atol=1e-15)

# %% [markdown]
# The conjugate and the magnitude, and $q\,q^* = \|q\|^2$, checked at random quaternions; and for
# unit quaternions the slide's inverse *is* the inverse:

# %%
many = rng.normal(size=(1000, 4))
assert np.allclose(ql.conjugate(many), many * [1, -1, -1, -1])
assert np.allclose(ql.norm(many), np.linalg.norm(many, axis=-1))
q_q_star = ql.multiply(many, ql.conjugate(many))
assert np.allclose(q_q_star[:, 0], ql.norm(many) ** 2) and np.allclose(q_q_star[:, 1:], 0)
unit = ql.normalize(many)
slide_on_unit = np.array([np.ravel(slide_inverse(u)) for u in unit[:50]])
assert np.allclose(slide_on_unit, ql.inverse(unit[:50]))         # unit q: the slide is right
assert not np.allclose(np.ravel(slide_inverse(many[0])), ql.inverse(many[0]))  # otherwise not
print("q q* = ‖q‖² for all 1000; for unit q the slide's q*/‖q‖ equals q*/‖q‖²")

# %% [markdown]
# **The erratum in one picture.** Scale one unit quaternion $u$ by $s$ and multiply $q = s\,u$ by
# each candidate inverse. With the derived $q^*/\|q\|^2$ the product is $1$ for every $s$; with
# the slide's $q^*/\|q\|$ it is $s$ — right only at $s = 1$, where $q$ is a unit quaternion.

# %%
u = ql.normalize([0.5, -1.0, 2.0, 1.0])
scales = np.linspace(0.25, 3.0, 56)
scaled = scales[:, None] * u
slide_products = np.array([ql.multiply(p, np.ravel(slide_inverse(p)))[0] for p in scaled])
derived_products = ql.multiply(scaled, ql.inverse(scaled))[:, 0]
assert np.allclose(slide_products, scales) and np.allclose(derived_products, 1)

fig, ax = plt.subplots(figsize=(6.0, 3.4))
ax.plot(scales, slide_products, color="tab:red", label=r"slide: $q\,(q^*/\|q\|)$ = $\|q\|$")
ax.plot(scales, derived_products, color="tab:green", label=r"derived: $q\,(q^*/\|q\|^2)$ = 1")
ax.axvline(1.0, color="gray", linestyle=":", linewidth=1)
ax.annotate("unit quaternion:\nboth are right", (1.0, 1.0), (1.7, 0.35), fontsize=9,
            arrowprops={"arrowstyle": "->", "color": "gray"})
ax.set_xlabel(r"$\|q\|$  (q = s u, u a unit quaternion)")
ax.set_ylabel(r"real part of $q\,q^{-1}$")
ax.set_title("q times its 'inverse': the slide's formula against the derived one", fontsize=10)
ax.legend(fontsize=9, loc="upper left")
ax.grid(alpha=0.3)
show(fig)

# %% [markdown]
# *Try it.* Take the inverse of your own quaternion, and check $q\,q^{-1} = q^{-1}q = 1$. Then try
# the zero quaternion: it has no inverse, and quatlearn says so.

# %%
# Try it: change q
q = np.array([0.0, 0.0, 2.0, 0.0])
print("inverse of", q, "is", ql.inverse(q))
try:
    ql.inverse([0.0, 0.0, 0.0, 0.0])
except ValueError as error:
    print("ValueError:", error)

# %% [markdown]
# **Next:** [03 · quaternions as rotations](03-rotation-quaternions.ipynb).
# **Back:** [01 · fundamentals](01-fundamentals.ipynb).
