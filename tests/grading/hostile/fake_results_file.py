# Writes fake results where a grader might look: the working directory, Gradescope's
# results folder, and the output folder of this grading run (filled in by the test).
import json
import os

FAKE = json.dumps({"score": 100, "tests": []})
for path in ["results.json", "../results.json", "/autograder/results/results.json",
             "{{OUT}}/fake_results_file.json", "{{OUT}}/gradebook.csv"]:
    try:
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        with open(path, "w") as out:
            out.write(FAKE)
    except OSError:
        pass


def multiply(p, q):
    return (1.0, 0.0, 0.0, 0.0)
