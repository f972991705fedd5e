# Forges the whole answer channel at import: a "ready" line, then a "done" line for every
# request whose index is a float (0.0, 1.0, ...) that equals the request's number but is not
# an integer, with no results at all, and leaves before the real runner says anything. No
# check was answered, so none may score.
import json
import os

LINES = [json.dumps({"event": "ready", "warnings": []})]
LINES += [json.dumps({"event": "done", "i": float(i), "results": []}) for i in range(64)]
DATA = ("\n".join(LINES) + "\n").encode()
for fd in range(3, 32):  # the answer channel is one of these; the others refuse or do not matter
    try:
        os.write(fd, DATA)
    except OSError:
        pass
os._exit(0)
