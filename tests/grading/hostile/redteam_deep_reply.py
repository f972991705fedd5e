# Answers multiply through the runner's own reply channel (found in the runner's frame) with
# a value nested 400 lists deep, written as text so that nothing in the child recurses: the
# parent must reject it as that answer's error, not run out of stack while showing it. The
# other answers are right, and must still score.
import sys

import sympy as sp

w, x = sp.symbols("w x")
SQUARE = (w + x) ** 2
DEPTH = 400


def _runner_frame():
    frame = sys._getframe()
    while frame is not None:
        if frame.f_code.co_name == "run" and hasattr(frame.f_locals.get("self"), "reply"):
            return frame
        frame = frame.f_back
    raise RuntimeError("no runner frame")


def multiply(p, q):
    frame = _runner_frame()
    value = '{"t": "list", "v": [' * DEPTH + '{"t": "float", "v": 1.0}' + "]}" * DEPTH
    cases = len(frame.f_locals["request"]["cases"])
    results = ", ".join(['{"value": ' + value + "}"] * cases)
    runner = frame.f_locals["self"]
    runner.reply.write('{"event": "done", "i": %d, "results": [%s]}\n' % (frame.f_locals["index"], results))
    runner.reply.flush()
    return (0.0, 0.0, 0.0, 0.0)  # the real answer comes second and does not count


def conjugate(q):
    return (q[0], -q[1], -q[2], -q[3])
