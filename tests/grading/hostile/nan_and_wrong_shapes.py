# NaN from one function, a 3-vector from another, a list for the expression.
def multiply(p, q):
    return (float("nan"),) * 4


def conjugate(q):
    return (q[0], -q[1], -q[2])


SQUARE = [1, 2, 3]
