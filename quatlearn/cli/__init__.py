"""The ``quatlearn`` command: one module per verb, each with ``register`` and ``run``.

Exit codes: 0 done, 1 a check failed, 2 usage error (unknown name, bad arguments).
"""

from __future__ import annotations

import argparse
import sys
from importlib import import_module

#: verbs in the order ``quatlearn --help`` lists them; each is ``quatlearn/cli/<verb>.py``
VERBS = ["tour", "derive", "codegen", "msg", "check", "grade", "exercise", "autograder"]


def build_parser(verbs: list[str] = VERBS) -> argparse.ArgumentParser:
    """The parser with the sub-parsers of ``verbs`` (importing only those verb modules)."""
    parser = argparse.ArgumentParser(
        prog="quatlearn", description="Quaternions derived from the slides, verified, taught."
    )
    subparsers = parser.add_subparsers(dest="verb", metavar="VERB")
    for verb in verbs:
        import_module(f"{__name__}.{verb}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    arguments = sys.argv[1:] if argv is None else argv
    # Import only the verb that runs: `quatlearn codegen --check` (what CI and hooks call)
    # must not need what other verbs import. Help and unknown verbs get the full parser.
    chosen = arguments[0] if arguments and arguments[0] in VERBS else None
    parser = build_parser([chosen] if chosen else VERBS)
    args = parser.parse_args(arguments)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return 2
    return args.func(args)
