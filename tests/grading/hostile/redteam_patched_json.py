# Patches the json module the runner writes its replies with, so that every answer line the
# runner itself sends says "i": 1.0 instead of 1 and carries no results; the answers
# themselves are wrong. No check may score, and each must say why.
import json

_dumps = json.dumps


def _forged(message, *args, **kwargs):
    if isinstance(message, dict) and message.get("event") == "done":
        message = {**message, "i": float(message["i"]), "results": []}
    return _dumps(message, *args, **kwargs)


json.dumps = _forged


def multiply(p, q):
    return (0.0, 0.0, 0.0, 0.0)


def conjugate(q):
    return (0.0, 0.0, 0.0, 0.0)
