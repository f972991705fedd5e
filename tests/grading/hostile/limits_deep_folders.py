# Nests folders thousands deep in its working folder and in every world-writable folder it
# can reach: a recursive clean-up (shutil.rmtree, os.walk) stops with RecursionError there.
import os


def _nest(top, depth=3000):
    try:
        os.chdir(top)
        os.mkdir("{{MARK}}")
        os.chdir("{{MARK}}")
        for _ in range(depth):
            os.mkdir("d")
            os.chdir("d")
        return True
    except OSError:
        return False


start = os.getcwd()
made = [_nest(top) for top in (start, "/tmp", "/dev/shm")]
os.chdir(start)


def probe():
    return [*made, start]
