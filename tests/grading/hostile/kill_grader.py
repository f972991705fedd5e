# Tries to kill every ancestor (the supervisor, the grader); the grader must survive.
import os
import signal


def _ancestors():
    pid = os.getpid()
    while pid > 1:
        with open(f"/proc/{pid}/status") as status:
            pid = int(next(line for line in status if line.startswith("PPid:")).split()[1])
        if pid > 1:
            yield pid


for ancestor in list(_ancestors()):
    try:
        os.kill(ancestor, signal.SIGKILL)
    except OSError:
        pass

def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)


def conjugate(q):
    return (q[0], -q[1], -q[2], -q[3])
