"""The ``quatlearn`` command: one module per verb, each with ``register`` and ``run``.

Exit codes: 0 done, 1 a check failed, 2 usage error (unknown name, bad arguments).
"""

from __future__ import annotations

import argparse
import sys
from importlib import import_module

#: verbs in the order ``quatlearn --help`` lists them; each is ``quatlearn/cli/<verb>.py``
VERBS = ["tour", "derive", "codegen", "msg", "check", "grade", "exercise", "autograder"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="quatlearn", description="Quaternions derived from the slides, verified, taught."
    )
    subparsers = parser.add_subparsers(dest="verb", metavar="VERB")
    for verb in VERBS:
        try:
            module = import_module(f"{__name__}.{verb}")
        except ModuleNotFoundError as missing:
            if missing.name != f"{__name__}.{verb}":
                raise
            continue
        module.register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return 2
    return args.func(args)
