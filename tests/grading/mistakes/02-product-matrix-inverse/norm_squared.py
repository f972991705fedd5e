# Forgets the square root in the magnitude.
# expect: norm — unit and non-unit -> norm-squared
def norm(q):
    return sum(c * c for c in q)
