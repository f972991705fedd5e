# A syntax error on line 7.
def multiply(p, q):
    return p


def conjugate(q):
    return (q[0], -q[1] -q[2], -q[3]
