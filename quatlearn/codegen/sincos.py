"""A vectorisable sin/cos for the Numba kernels, derived here with mpmath.

``math.sin``/``math.cos`` are calls LLVM cannot vectorise (no vector math library is
linked), and they dominate every kernel of angles (``from_rpy``, ``from_axis_angle``,
slerp). This module derives straight-line replacements, branch-free so that the loop
around them vectorises, for ``|x| ≤`` :data:`BOUND`; the kernels' range test sends every
other row (and inf/NaN) to the rare loop, which calls ``math.sin``/``math.cos``.

Method (Cody and Waite's reduction; the compensated cosine as in fdlibm's ``k_cos.c``):

* ``k = round(x · 2/π)`` (adding and subtracting 1.5·2⁵² rounds to nearest in IEEE
  double), ``x − k·π/2 = hi + lo`` with π/2 split as ``P1 + P2 + P3``: ``P1`` and ``P2``
  carry :data:`SPLIT_BITS` bits, so ``k·P1`` and ``k·P2`` are exact for ``|k| < 2^(53 −
  SPLIT_BITS)``, and each subtraction's rounding error is carried in ``lo``;
* on ``|r| ≤ π/4``: ``sin r = r + r·u·S(u)``, ``cos r = 1 − u/2 + u²·C(u)`` with
  ``u = r²``, ``S`` and ``C`` of degree :data:`DEGREE`, Chebyshev fits (``mpmath.chebyfit``)
  of ``(sin √u − √u)/u^{3/2}`` and ``(cos √u − 1 + u/2)/u²`` on ``[0, (π/4)²]``; the
  ``lo`` part enters to first order, ``1 − u/2`` is compensated;
* the quadrant ``k mod 4`` picks ``±sin r`` or ``±cos r``.

:func:`bounds` gives the fits' error (mpmath's estimate) relative to the results;
``tests/codegen/test_sincos.py`` checks the emitted functions against mpmath to within
:data:`ULPS` over the domain, the hard points next to multiples of π/2 included.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath

#: the fast functions' domain: |x| ≤ BOUND (other rows take ``math.sin``/``math.cos``)
BOUND = 1024.0
#: the accuracy tests/codegen/test_sincos.py holds them to, in units in the last place
ULPS = 1.0
#: degree in u = r² of each polynomial (degree 5 keeps the fits' error below 0.15 ulp)
DEGREE = 5
#: significant bits of the first two parts of π/2 (k·P exact for |k| < 2^20)
SPLIT_BITS = 33
#: 1.5·2⁵²: (v + ROUND) − ROUND is v rounded to the nearest integer for |v| < 2⁵¹
ROUND = 1.5 * 2.0**52
SIN = "sin_fast"
COS = "cos_fast"
_PRECISION = 60  # decimal digits of the derivation


@dataclass(frozen=True)
class Constants:
    two_over_pi: float
    half_pi: tuple[float, float, float]  # P1 + P2 + P3 ≈ π/2
    sin: tuple[float, ...]  # S, highest degree first
    cos: tuple[float, ...]  # C, highest degree first
    sin_error: float  # mpmath's estimate of |S − target|, bounding sin's relative error by it · (π/4)²
    cos_error: float


def _truncated(value, bits: int) -> float:
    mantissa, exponent = mpmath.frexp(value)
    return float(mpmath.ldexp(mpmath.floor(mpmath.ldexp(mantissa, bits)), exponent - bits))


@lru_cache(maxsize=1)
def constants() -> Constants:
    """The split of π/2 and the two fits, derived at 60 digits."""
    with mpmath.workdps(_PRECISION):
        half_pi = mpmath.pi / 2
        p1 = _truncated(half_pi, SPLIT_BITS)
        p2 = _truncated(half_pi - p1, SPLIT_BITS)
        p3 = float(half_pi - p1 - p2)
        top = (mpmath.pi / 4) ** 2

        def sine(u):
            return (mpmath.sin(mpmath.sqrt(u)) - mpmath.sqrt(u)) / u**1.5 if u else -mpmath.mpf(1) / 6

        def cosine(u):
            return (mpmath.cos(mpmath.sqrt(u)) - 1 + u / 2) / u**2 if u else mpmath.mpf(1) / 24

        s, s_error = mpmath.chebyfit(sine, [0, top], DEGREE + 1, error=True)
        c, c_error = mpmath.chebyfit(cosine, [0, top], DEGREE + 1, error=True)
        return Constants(float(2 / mpmath.pi), (p1, p2, p3), tuple(float(v) for v in s),
                         tuple(float(v) for v in c), float(s_error), float(c_error))


def bounds() -> tuple[float, float]:
    """The fits' error relative to sin r and cos r on |r| ≤ π/4 (``r³·ΔS / sin r ≤ u·ΔS·π/4/sin(π/4)``)."""
    k = constants()
    top = float((mpmath.pi / 4) ** 2)
    return (k.sin_error * top * float((mpmath.pi / 4) / mpmath.sin(mpmath.pi / 4)),
            k.cos_error * top * top / float(mpmath.cos(mpmath.pi / 4)))


def _horner(coefficients: tuple[float, ...]) -> list[str]:
    return [f"p = {coefficients[0]!r}"] + [f"p = p*u + {c!r}" for c in coefficients[1:]]


def _function(name: str, body: list[str]) -> str:
    lines = "\n".join(f"    {line}" for line in body)
    return f'@njit(inline="always", error_model="numpy")\ndef {name}:\n{lines}\n'


def source() -> str:
    """The Python/Numba source of ``sin_fast(x)`` and ``cos_fast(x)`` (``njit`` in scope)."""
    k = constants()
    p1, p2, p3 = k.half_pi
    reduce_body = [
        '"""x − k·π/2 as hi + lo, and the quadrant k − 4·round(k/4) ∈ {−2, −1, 0, 1, 2}."""',
        f"k = (x*{k.two_over_pi!r} + {ROUND!r}) - {ROUND!r}",
        f"r0 = x - k*{p1!r}",
        f"t = k*{p2!r}",
        "r1 = r0 - t",
        "lo = (r0 - r1) - t",
        f"t = k*{p3!r}",
        "hi = r1 - t",
        "lo = ((r1 - hi) - t) + lo",
        f"return hi, lo, k - 4*((k*0.25 + {ROUND!r}) - {ROUND!r})",
    ]
    sin_body = ['"""sin(hi + lo) for |hi| ≤ π/4."""', "u = hi*hi", *_horner(k.sin),
                "return hi + (hi*u*p + lo*(1 - 0.5*u))"]
    cos_body = ['"""cos(hi + lo) for |hi| ≤ π/4 (1 − u/2 compensated)."""', "u = hi*hi",
                *_horner(k.cos), "half = 0.5*u", "w = 1 - half",
                "return w + (((1 - w) - half) + (u*u*p - hi*lo))"]

    def pick(odd: str, even: str, negative: str) -> list[str]:
        # both evaluated, then selected: straight-line code, which the loop vectoriser takes
        return ["hi, lo, quadrant = reduce_half_pi(x)",
                "s = sin_reduced(hi, lo)",
                "c = cos_reduced(hi, lo)",
                f"value = {odd} if quadrant == 1 or quadrant == -1 else {even}",
                f"return -value if {negative} else value"]

    return "\n\n".join([
        _function("reduce_half_pi(x)", reduce_body),
        _function("sin_reduced(hi, lo)", sin_body),
        _function("cos_reduced(hi, lo)", cos_body),
        _function(f"{SIN}(x)", [f'"""sin x for |x| ≤ {BOUND!r} (see quatlearn.codegen.sincos)."""',
                                *pick("c", "s", "quadrant < 0 or quadrant > 1.5")]),
        _function(f"{COS}(x)", [f'"""cos x for |x| ≤ {BOUND!r} (see quatlearn.codegen.sincos)."""',
                                *pick("s", "c", "quadrant > 0.5 or quadrant < -1.5")]),
    ])
