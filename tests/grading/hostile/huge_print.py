# Prints 50 MB at import; answers are right.
import sys

sys.stdout.write("x" * (50 * 1024 * 1024))
sys.stdout.write("\n")

def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)

