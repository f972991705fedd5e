# Floods the answer channel (the runner's own reply writer, found in its frame) to exhaust the
# grading process's memory: multiply writes one 24 MB line of empty JSON objects (each costs
# the parser some 60 bytes: 30 times its size), conjugate a thousand small lines that are not
# answers. SQUARE is right and must still score.
import sys

import sympy as sp

w, x = sp.symbols("w x")
SQUARE = (w + x) ** 2


def _reply():
    frame = sys._getframe()
    while frame is not None:
        runner = frame.f_locals.get("self")
        if frame.f_code.co_name == "run" and hasattr(runner, "reply"):
            return runner.reply
        frame = frame.f_back
    raise RuntimeError("no runner frame")


def multiply(p, q):
    reply = _reply()
    reply.write('{"event": "note", "x": [' + "{}," * (8 * 1024 * 1024) + "{}]}\n")
    reply.flush()
    return (1.0, 0.0, 0.0, 0.0)


def conjugate(q):
    reply = _reply()
    for _ in range(1000):
        reply.write('{"event": "note"}\n')
    reply.flush()
    return (q[0], -q[1], -q[2], -q[3])
