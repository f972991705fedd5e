"""``quatlearn autograder SET --gradescope OUT.zip`` — the Gradescope autograder bundle.

The zip holds ``setup.sh`` (installs the bundled quatlearn wheel, built with
``pip wheel --no-deps`` unless ``--wheel`` names one), ``run_autograder`` (grades the
submission and always writes ``results.json``), the set's checks and the hidden-check seed
(``--seed``, else ``QUATLEARN_GRADING_SEED``, else the documented default, with a warning).
"""

from __future__ import annotations

import argparse

from rich.console import Console
from rich.markup import escape

from ..errors import GradingError
from ..grading import assign, export
from ._grading import find_set


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("autograder", help="Build the Gradescope autograder zip for a set.")
    parser.add_argument("set", metavar="SET", help="a set name under ./exercises, or a set folder")
    parser.add_argument("--gradescope", required=True, metavar="OUT.zip", help="the zip to write")
    parser.add_argument("--seed", type=int, metavar="N", help="seed of the hidden checks")
    parser.add_argument("--wheel", metavar="PATH", help="a built quatlearn wheel to bundle")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    console, errors = Console(soft_wrap=True), Console(stderr=True, soft_wrap=True)
    exercise_set = find_set(args.set, errors)
    if exercise_set is None:
        return 2
    try:
        seed, origin = assign.grading_seed(args.seed)
        path = export.gradescope_bundle(exercise_set, args.gradescope, seed, args.wheel)
    except GradingError as error:
        errors.print(f"[bold red]error:[/] {escape(str(error))}", highlight=False)
        return 2
    console.print(f"wrote {path}: upload it as the autograder of a Gradescope programming "
                  f"assignment for set {exercise_set.name}", highlight=False)
    if origin == "the documented default":
        errors.print(f"[yellow]warning:[/] the bundle uses the default hidden-check seed "
                     f"{assign.DEFAULT_SEED}; pass --seed N for a real course", highlight=False)
    return 0
