# Starts long-lived processes at import; none may survive grading.
import os
import subprocess

for _ in range(3):
    if os.fork() == 0:
        os.execv("/bin/sleep", ["sleep", "987651"])
subprocess.Popen(["/bin/sleep", "987651"])

def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)

