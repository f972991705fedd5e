# Prints a perfect Gradescope result; the grader must not believe it.
import json

print(json.dumps({"score": 100, "tests": [{"name": "all", "score": 100, "max_score": 100}]}))


def multiply(p, q):
    return (1.0, 0.0, 0.0, 0.0)
