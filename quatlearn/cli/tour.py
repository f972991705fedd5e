"""``quatlearn tour``: walk through the slides in order, each claim next to its derivation.

For every slide group: what the slide claims, what sympy derives, and ✓ or the erratum.
"""

from __future__ import annotations

import argparse

import sympy as sp
from rich.console import Console
from rich.panel import Panel

from .. import derive
from ..errors import DerivationError, SlideMismatchError

#: (slides, what the slide says), in slide order; the derivations are looked up by slide
CLAIMS = (
    ((3, 4), "i, j, k each square to −1, and multiply like a cross product: ij = k, ji = −k, …"),
    ((5,), "Multiplying two quaternions gives a quaternion; the identities resolve i j."),
    ((6,), "The product is a matrix equation: (w3, x3, y3, z3) = M(q1) (w2, x2, y2, z2)."),
    ((7,), "Conjugate q* = w − xi − yj − zk, ‖q‖ = √(w²+x²+y²+z²), q⁻¹ = q*/‖q‖."),
    ((8, 9), "A turn by β about the unit axis a is cos(β/2) + sin(β/2) a, of magnitude 1."),
    ((10,), "A point P turns as P_B = q P_A q⁻¹ = q P_A q* for a unit q."),
    ((11, 12), "The sandwich as a matrix product gives the 3×3 rotation matrix R_q."),
    ((13,), "Roll, pitch and yaw give w, x, y, z by the four half-angle formulas."),
)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("tour", help="Walk through the slides with their derivations.")
    parser.set_defaults(func=run)


def _for_slides(slides: tuple[int, ...]) -> list[derive.Derivation]:
    return [d for d in map(derive.get, derive.names()) if set(d.slides) & set(slides)]


def _summary(result) -> str:
    if isinstance(result, dict):
        return ", ".join(f"{''.join(pair)} = {value}" for pair, value in result.items())
    return sp.pretty(result, use_unicode=True)


def run(args: argparse.Namespace) -> int:
    console = Console()
    failed = 0
    for slides, claim in CLAIMS:
        for derivation in _for_slides(slides):
            try:
                derivation.check()
                verdict = "[green]✓ the derivation agrees with the slide[/]"
            except (SlideMismatchError, DerivationError) as error:
                failed += 1
                verdict = f"[red]✗ {error}[/]"
            body = [
                f"[bold]The slide says:[/] {claim}",
                f"[bold]Derived in {len(derivation.steps)} steps[/] (`quatlearn derive {derivation.name}`):",
                _summary(derivation.result),
                verdict,
            ]
            body += [
                f"[yellow]Erratum, slide {e.slide}:[/] the slide prints {e.printed}, but the "
                f"derivation gives {e.correct}. {e.explanation} {e.counterexample}"
                for e in derivation.errata
            ]
            title = f"Slide {slides[0]}" + (f"–{slides[-1]}" if len(slides) > 1 else "")
            console.print(Panel("\n".join(body), title=f"{title}: {derivation.title}", expand=False), highlight=False)
    beyond = [derive.get(n) for n in derive.names() if not derive.get(n).slides]
    console.print(
        "[bold]Beyond the slides:[/] " + ", ".join(f"{d.name} ({d.title})" for d in beyond)
        + ". Next: `quatlearn derive NAME`, the notebooks in notebooks/, and `quatlearn codegen`."
    )
    return 1 if failed else 0
