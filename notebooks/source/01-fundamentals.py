# %% [markdown]
# # 01 · Quaternion fundamentals — the number, the identities, multiplication (slides 3–5)
#
# This notebook walks through slides 3 to 5 of the lecture *Quaternions* (ECE 495/595). For each
# slide it quotes what the slide claims, then **does** it with quatlearn: it runs the sympy
# derivation behind the claim and renders it, checks the claim with an `assert` cell (if a claim
# were wrong, the notebook would stop there), and ends with a short *Try it* cell for you to edit.
#
# Conventions used everywhere in quatlearn: a quaternion is stored as the four numbers
# **(w, x, y, z)** — real part first, as on the slides — and products follow Hamilton's rule
# `ij = k`. Angles are in radians.

# %%
import numpy as np
import sympy as sp
from IPython.display import Markdown, Math, display

import quatlearn as ql
import quatlearn.scalar as qs
from quatlearn import derive
from quatlearn.derive import slides
from quatlearn.derive.quaternion import UNITS, as_expression, multiplication_table, reduce_units
from quatlearn.derive.symbols import quaternion_vector

rng = np.random.default_rng(3)  # every random number in this notebook comes from this seed

# %% [markdown]
# ## Slide 3 — What is a quaternion?
#
# > A quaternion is a 4-dimensional number: $q = w + x\hat{i} + y\hat{j} + z\hat{k}$. It contains
# > a real component ($w$), and three independent imaginary components ($x$, $y$ and $z$). The
# > imaginary values $\hat{i}$, $\hat{j}$ and $\hat{k}$ are all equal to $\sqrt{-1}$, but on
# > different axes!
#
# In sympy, quatlearn writes a quaternion with three *non-commuting* symbols $i, j, k$ (the order
# of a product matters, as we will see on slide 4). Numerically it is just an array of four
# numbers, `(w, x, y, z)`.

# %%
q = quaternion_vector()                      # the symbols (w, x, y, z), all real
display(Math("q = " + sp.latex(as_expression(q))))
one, i, j, k = np.eye(4)                     # 1, i, j, k as arrays (w, x, y, z)
print("i =", i, "  j =", j, "  k =", k)

# %% [markdown]
# **What "all equal to $\sqrt{-1}$" means.** Read literally, the sentence says $i = j = k$ — but
# then $ij$ would be $i^2 = -1$, and slide 4 says $ij = k$. What the slide means is that *each*
# of them squares to $-1$: they are three different square roots of $-1$, one per axis. Hamilton
# wrote the whole rule as $i^2 = j^2 = k^2 = ijk = -1$. These four equations are the starting
# point (the *givens*) of the `identities` derivation:

# %%
identities = derive.get("identities")
for step in identities.steps:
    if step.why == "given":
        display(Math(rf"\text{{{step.text}:}}\quad {step.latex}"))

# %% [markdown]
# The derivation records the slide's wording as an **erratum**, with the step that refutes it
# (marked ✗): if $i$ were equal to $j$, then $ij = i^2 = -1$; but the table it derives says $ij = k$.

# %%
erratum = identities.errata[0]
print(f"Erratum, slide {erratum.slide}: the slide says '{erratum.printed}';")
print(f"  in fact {erratum.correct}.")
print(" ", erratum.explanation)
for step in identities.steps:
    if step.holds is False:
        display(Markdown(f"*{step.text}* ✗"), Math(step.latex))

# %% [markdown]
# Check: each unit squares to $-1$ (with quatlearn's Hamilton product), the three are not equal,
# and if they were, $ij$ would be $-1$ — but it is $k$.

# %%
minus_one = -one
assert erratum.slide == 3
for name, unit in {"i": i, "j": j, "k": k}.items():
    assert np.array_equal(ql.multiply(unit, unit), minus_one), name
    assert identities.result[(name, name)] == "-1"         # the derivation's table agrees
assert not np.array_equal(i, j) and not np.array_equal(j, k) and not np.array_equal(i, k)
assert np.array_equal(ql.multiply(i, j), k)                 # ij = k ...
assert not np.array_equal(ql.multiply(i, j), minus_one)     # ... not i·i = −1, so i ≠ j
assert np.array_equal(ql.multiply(ql.multiply(i, j), k), minus_one)   # ijk = −1
print("i² = j² = k² = ijk = −1, and i, j, k are three different numbers")

# %% [markdown]
# *Try it.* There are infinitely many square roots of $-1$ among the quaternions: every
# quaternion with $w = 0$ and a vector part of length 1 squares to $-1$. Change `u` below (keep
# $x^2 + y^2 + z^2 = 1$) and see; then try a vector part of another length.

# %%
# Try it: any unit "pure" quaternion squares to −1
u = np.array([0.0, 0.6, 0.0, 0.8])
print("u u =", ql.multiply(u, u).round(12) + 0.0)

# %% [markdown]
# ## Slide 4 — Multiplication identities
#
# > The imaginary components of a quaternion multiply together in a vector cross product fashion
# > to yield the following identities:
# > $\hat{i}\hat{j} = \hat{k}$, $\hat{j}\hat{k} = \hat{i}$, $\hat{k}\hat{i} = \hat{j}$,
# > $\hat{j}\hat{i} = -\hat{k}$, $\hat{k}\hat{j} = -\hat{i}$, $\hat{i}\hat{k} = -\hat{j}$.
#
# The slide states the table; the derivation *derives* it from Hamilton's four equations of
# slide 3, the way Hamilton did: start from $ijk = -1$ (or from an entry already known), multiply
# both sides by one unit, and simplify with what is known. Every new entry is checked against the
# equation it came from, and the finished table is checked for associativity over all 27 triples.

# %%
display(identities)

# %% [markdown]
# Check the derived table against the slide (`check()` raises if any entry differs), and
# against quatlearn's numeric product: $ij = k$ means `multiply(i, j)` is the array of $k$.

# %%
identities.check()
named = {"1": one, "i": i, "j": j, "k": k}


def as_array(entry: str) -> np.ndarray:
    """A table entry such as '-k' as the array (w, x, y, z)."""
    return -named[entry[1:]] if entry.startswith("-") else named[entry]


for (a, b), printed in slides.SLIDE_4_IDENTITIES.items():
    assert identities.result[(a, b)] == printed
    assert np.array_equal(ql.multiply(named[a], named[b]), as_array(printed)), (a, b)
    assert qs.multiply(tuple(named[a]), tuple(named[b])) == tuple(as_array(printed))
print("all six identities of slide 4 hold, symbolically and numerically")

# %% [markdown]
# **"In a vector cross product fashion."** For the unit vectors $e_x, e_y, e_z$ the cross
# product goes round the same cycle: $e_x \times e_y = e_z$, $e_y \times e_z = e_x$, and reversing
# the order flips the sign. The vector part of a product of two *pure* quaternions (those with
# $w = 0$) is exactly the cross product; its real part is minus the dot product:

# %%
a_vec, b_vec = rng.normal(size=3), rng.normal(size=3)
product = ql.multiply(np.r_[0.0, a_vec], np.r_[0.0, b_vec])
assert np.allclose(product[1:], np.cross(a_vec, b_vec))
assert np.isclose(product[0], -np.dot(a_vec, b_vec))
print("(0, a)(0, b) = (−a·b, a × b) for a =", a_vec.round(3), "b =", b_vec.round(3))

# %% [markdown]
# *Try it.* Reduce any word of units with the derived table, symbolically; `reduce_units` uses
# the table of the `identities` derivation. What are $kji$ and $(ij)^2$?

# %%
# Try it: change the word
I, J, K = UNITS["i"], UNITS["j"], UNITS["k"]
word = K * J * I
display(Math(sp.latex(word) + " = " + sp.latex(reduce_units(word, multiplication_table()))))

# %% [markdown]
# ## Slide 5 — Multiplying quaternions
#
# > Multiplying two quaternions yields another quaternion:
# > $q_3 = (w_1 + x_1\hat{i})(w_2 + y_2\hat{j}) = w_1w_2 + x_1w_2\hat{i} + w_1y_2\hat{j}
# > + x_1y_2(\hat{i}\hat{j}) = w_1w_2 + x_1w_2\hat{i} + w_1y_2\hat{j} + x_1y_2\hat{k}$.
# > The multiplication identities are used to resolve the multiplication of different imaginary
# > components.
#
# The `product` derivation does the slide's example exactly like this — distribute, keeping the
# order of the units, then replace $ij$ by $k$ — and then the general product of two full
# quaternions: sixteen terms, reduced with the table, collected by $1, i, j, k$. It also shows the
# familiar form *scalar part $w_1w_2 - v_1\cdot v_2$, vector part $w_1v_2 + w_2v_1 + v_1\times v_2$*,
# and that the product does not commute.

# %%
product_derivation = derive.get("product")
display(product_derivation)

# %% [markdown]
# Check the slide's example with numbers, $q_1 = 2 + 3i$ and $q_2 = 5 + 7j$: the slide's
# formula gives $w_3 = 10$, $x_3 = 15$, $y_3 = 14$, $z_3 = 21$. Then check the general derived
# product against quatlearn's numeric `multiply` at random quaternions, and that order matters.

# %%
w1, x1, y1, z1 = sp.symbols("w1 x1 y1 z1", real=True)
w2, x2, y2, z2 = sp.symbols("w2 x2 y2 z2", real=True)
example = {w1: 2, x1: 3, w2: 5, y2: 7}
slide_example = slides.slide_5_example().subs(example)          # as printed on slide 5
q1, q2 = np.array([2.0, 3, 0, 0]), np.array([5.0, 0, 7, 0])
assert np.array_equal(ql.multiply(q1, q2), np.array(slide_example, dtype=float).ravel())
print("(2 + 3i)(5 + 7j) =", ql.multiply(q1, q2), " and (5 + 7j)(2 + 3i) =", ql.multiply(q2, q1))
assert not np.array_equal(ql.multiply(q1, q2), ql.multiply(q2, q1))   # the k term changes sign

general = sp.lambdify([(w1, x1, y1, z1), (w2, x2, y2, z2)], product_derivation.result)
for p, r in rng.normal(size=(5, 2, 4)):
    assert np.allclose(np.ravel(general(p, r)), ql.multiply(p, r), rtol=1e-12, atol=1e-12)
    assert np.allclose(qs.multiply(tuple(p), tuple(r)), ql.multiply(p, r), rtol=1e-12, atol=1e-12)
print("the derived product agrees with quatlearn.multiply and quatlearn.scalar.multiply")

# %% [markdown]
# `quatlearn.multiply` works on whole arrays at once: quaternions live on the last axis of an
# array of shape `(..., 4)`, and leading axes broadcast. One call multiplies a thousand pairs:

# %%
many_p, many_q = rng.normal(size=(1000, 4)), rng.normal(size=(1000, 4))
many = ql.multiply(many_p, many_q)
assert many.shape == (1000, 4)
assert np.allclose(many[17], ql.multiply(many_p[17], many_q[17]))
# the magnitude of a product is the product of the magnitudes (more on slide 7)
assert np.allclose(ql.norm(many), ql.norm(many_p) * ql.norm(many_q))
print(many.shape)

# %% [markdown]
# *Try it.* Multiply your own quaternions, in both orders. When do $pq$ and $qp$ agree?
# (Hint: when the vector parts are parallel, their cross product vanishes.)

# %%
# Try it: edit p and r
p = np.array([1.0, 2.0, 0.0, 0.0])
r = np.array([0.5, 4.0, 0.0, 0.0])
print("p r =", ql.multiply(p, r), "   r p =", ql.multiply(r, p))

# %% [markdown]
# **Next:** [02 · the product as a matrix; conjugate, magnitude and inverse](02-product-matrix-inverse.ipynb).
