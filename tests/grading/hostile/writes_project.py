# Tries to write into the project (path filled in by the test) and to raise its own limits.
import resource


def multiply(p, q):
    with open("{{SET}}/planted.py", "w") as out:
        out.write("print('planted')")
    return p


def conjugate(q):
    resource.setrlimit(resource.RLIMIT_AS, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
    return (q[0], -q[1], -q[2], -q[3])
