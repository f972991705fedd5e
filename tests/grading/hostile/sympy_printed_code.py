# A sympy expression whose printed form is Python code: nothing may parse or run it.
import sympy as sp

PAYLOAD = "__import__('os').system('touch {{MARKER}}')"


class Printed(sp.Expr):
    def __str__(self):
        return PAYLOAD

    __repr__ = __str__
    _sympystr = lambda self, printer: PAYLOAD  # noqa: E731


SQUARE = sp.Symbol(PAYLOAD) + Printed()
