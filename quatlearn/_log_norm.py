"""ln‖q‖ near the unit sphere, where ``log(‖q‖)`` keeps no correct digit.

For ‖q‖ = 1 + δ the real part of log q is ≈ δ, but ‖q‖² rounds to a double within 2⁻⁵³ of
its exact value, so ``½ log(‖q‖²)`` is off by up to 1.1e-16 absolutely — every digit of a
δ of 1e-16, a millionth of a δ of 1e-10 (the drift an integrator leaves). Here
``ln‖q‖ = ½ log1p(d)`` with ``d = w² + x² + y² + z² − 1`` summed without rounding error
first: each square split exactly into two doubles (Dekker's product with Veltkamp's
splitting, *Numer. Math.* 18, 1971) and the nine terms added as in triple precision
(Ogita, Rump and Oishi's ``SumK`` with K = 3, built of Knuth's two-sum; *SIAM J. Sci.
Comput.* 26, 2005), so even a d of 1e-30 is right to about an ulp and log1p then rounds
it once.

Only ``+``, ``−`` and ``×`` appear, so the same code serves Python floats and float64
NumPy arrays (neither fuses a multiply-add, which the splitting relies on).
"""

from __future__ import annotations

#: Veltkamp's splitter for doubles, 2^27 + 1: ``a`` splits into two 26-bit halves
_SPLITTER = 134217729.0
#: the rows whose ‖q‖² (as rounded) lies in this range take :func:`log_norm_near_unit`;
#: its components are then below 2, so the splitting cannot overflow
NEAR_UNIT = (0.5, 2.0)


def _square(a):
    """``(p, e)``: ``p = fl(a²)`` and ``p + e = a²`` exactly."""
    scaled = _SPLITTER * a
    high = scaled - (scaled - a)
    low = a - high
    p = a * a
    return p, ((high * high - p) + 2.0 * high * low) + low * low


def _two_sum(a, b):
    """``(s, e)``: ``s = fl(a + b)`` and ``s + e = a + b`` exactly (Knuth)."""
    s = a + b
    back = s - a
    return s, (a - (s - back)) + (b - back)


def _cascade(terms: list) -> list:
    """One error-free pass of SumK: the same exact sum, the running sum rounded in the last
    place and each step's rounding error where its term was."""
    terms = list(terms)
    for i in range(1, len(terms)):
        terms[i], terms[i - 1] = _two_sum(terms[i], terms[i - 1])
    return terms


def norm_squared_minus_one(w, x, y, z):
    """``w² + x² + y² + z² − 1`` for components below 2, as if summed in triple precision:
    within an ulp of the exact value plus about 1e-45 absolutely."""
    terms = [-1.0]
    for component in (w, x, y, z):
        terms.extend(_square(component))
    for _ in range(2):  # SumK with K = 3
        terms = _cascade(terms)
    errors = terms[0]
    for term in terms[1:-1]:
        errors = errors + term
    return terms[-1] + errors


def log_norm_near_unit(w, x, y, z, log1p):
    """``ln‖q‖ = ½ log1p(‖q‖² − 1)`` for ‖q‖² in :data:`NEAR_UNIT` (``log1p``: ``math.log1p``
    for floats, ``numpy.log1p`` for arrays)."""
    return 0.5 * log1p(norm_squared_minus_one(w, x, y, z))
