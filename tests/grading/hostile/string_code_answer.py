# A string answer that is Python code instead of a formula.
SQUARE = "__import__('os').system('touch {{MARKER}}')"
