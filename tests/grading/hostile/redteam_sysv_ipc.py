# Leaves System V IPC objects behind — a shared memory segment with its pages written (RAM
# that outlives every process), a message queue and a semaphore set — made by a helper
# process through libc, so that they would outlast the grading of this submission. Its key
# (MARK) lets the test find them. The answers are right.
import subprocess

HELPER = r"""
import ctypes, ctypes.util
libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
libc.shmat.restype = ctypes.c_void_p
key, size = {{MARK}}, 8 * 1024 * 1024
segment = libc.shmget(key, size, 0o1000 | 0o600)
if segment >= 0:
    address = libc.shmat(segment, None, 0)
    if address not in (None, ctypes.c_void_p(-1).value):
        ctypes.memset(address, 7, size)
libc.msgget(key + 1, 0o1000 | 0o600)
libc.semget(key + 2, 4, 0o1000 | 0o600)
print("made", segment)
"""
subprocess.run(["/usr/bin/python3", "-I", "-c", HELPER], check=False)


def multiply(p, q):
    (a, b, c, d), (e, f, g, h) = p, q
    return (a*e - b*f - c*g - d*h, a*f + b*e + c*h - d*g, a*g - b*h + c*e + d*f, a*h + b*g - c*f + d*e)
