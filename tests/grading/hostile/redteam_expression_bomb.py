# SQUARE is an expression built to blow up whoever compares it: 10**(10**8) (a 100-million
# digit integer once evaluated) plus (w + x)**(10**299) (an expansion with more terms than
# atoms in the universe), in an unevaluated sum. Only the time- and memory-limited
# equivalence worker may ever build it; the grader must end undecided, flag it, and go on.
import sympy as sp

w, x = sp.symbols("w x")
SQUARE = sp.Add(sp.Pow(10, 10**8, evaluate=False), sp.Pow(w + x, 10**299, evaluate=False), evaluate=False)


def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)
