"""What every printer here shares: squares as products, reciprocals as divisions."""

from __future__ import annotations

from sympy.printing.precedence import PRECEDENCE


class SquaresAsProducts:
    """Print ``x**2`` as ``x*x`` and ``x**-1`` as ``1/x`` (IEEE-identical, and faster)."""

    #: how the literal one is written in the target language
    one = "1"

    def _print_Pow(self, expr, **settings):
        base, exponent = expr.as_base_exp()
        if exponent == 2:
            factor = self.parenthesize(base, PRECEDENCE["Mul"])
            return f"{factor}*{factor}"
        if exponent == -1:
            return f"{self.one}/{self.parenthesize(base, PRECEDENCE['Pow'])}"
        return super()._print_Pow(expr, **settings)
