# Never finishes importing: every check must fail with a timeout, and grading must go on.
while True:
    pass
