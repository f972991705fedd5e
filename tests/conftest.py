"""Test-suite wide settings.

The notebooks under ``tests/grading/`` are hostile or sample *submissions* (one is broken
JSON on purpose): they are inputs of grading tests, not notebooks for nbval to run.
"""

collect_ignore_glob = ["grading/*.ipynb"]
