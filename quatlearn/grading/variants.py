r"""Per-student variants: each student's own numbers, drawn from the course secret.

A set with variants has a ``variants.py`` beside ``public.py``::

    def parameters(rng) -> dict           # the numbers of one student, from a numpy Generator
    def checks(values, public) -> list    # the checks of those numbers (public: the loaded public.py)

and its ``student.py`` (and ``solution.py``) write ``{{ name }}`` wherever a parameter goes:
``AXIS = {{ axis }}``. ``release --roster`` writes each student a copy with their numbers
filled in (Python literals) and one header line that records them::

    # quatlearn variant: {"student": "alice", "values": {"axis": [0.36, -0.48, 0.8], ...}}

Grading draws the numbers of the submission's identity (``secret.derive("variant", set,
identity)``, the one HMAC scheme) and grades against those. A file whose header carries
other numbers was released to someone else: it is graded against the identity's own
numbers and flagged for review (the check results carry ``"variant-mismatch"``), never
silently zeroed. A student checking their own file (no course secret) is checked against
the numbers in its header.

    >>> render("AXIS = {{ axis }}\nANGLE = {{ angle }}", {"axis": [0.0, 0.0, 1.0], "angle": 1.5})
    'AXIS = (0.0, 0.0, 1.0)\nANGLE = 1.5'
"""

from __future__ import annotations

import csv
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import GradingError

__all__ = ["HEADER", "Roster", "draw", "embedded", "personalise", "read_roster", "render"]

HEADER = "# quatlearn variant: "
_PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")
_HEADER_LINE = re.compile(r"^# quatlearn variant: (\{.*\})\s*$", re.MULTILINE)
#: the longest variant header read back (the one ``personalise`` writes is far shorter)
_HEADER_CHARS = 20_000
#: column names a roster's student id may have (compared case-insensitively), in order
ID_COLUMNS = ("id", "student id", "student_id", "sis user id", "sis_user_id", "username",
              "login", "email")
_SAFE_ID = re.compile(r"^[A-Za-z0-9@+_-][A-Za-z0-9@+._-]*$")


def literal(value) -> str:
    """``value`` as a Python literal: numbers as ``repr``, lists as tuples (nested), text quoted."""
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, (int, float)):
        if isinstance(value, float) and not math.isfinite(value):
            raise GradingError(f"variant value {value!r}: parameters must be finite numbers")
        return repr(value)
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, (list, tuple)):
        inner = ", ".join(literal(v) for v in value)
        return f"({inner},)" if len(value) == 1 else f"({inner})"
    raise GradingError(f"variant value {value!r}: parameters must be numbers, text or lists of them")


def render(text: str, values: dict) -> str:
    """``text`` with every ``{{ name }}`` replaced by ``values[name]`` as a Python literal."""
    missing = sorted({m.group(1) for m in _PLACEHOLDER.finditer(text)} - set(values))
    if missing:
        raise GradingError(f"the template uses {', '.join(missing)}, which parameters() does not draw "
                           f"(it draws {', '.join(sorted(values)) or 'nothing'})")
    return _PLACEHOLDER.sub(lambda m: literal(values[m.group(1)]), text)


def placeholders(text: str) -> set[str]:
    """The parameter names ``text`` uses."""
    return {m.group(1) for m in _PLACEHOLDER.finditer(text)}


def _normal(values: dict) -> dict:
    """``values`` as JSON gives them back (tuples become lists), for comparing."""
    return json.loads(json.dumps(values))


def personalise(source: str, student: str, values: dict) -> str:
    """A template rendered with ``values``, with the header line recording whom it is for."""
    header = HEADER + json.dumps({"student": student, "values": _normal(values)}, sort_keys=True)
    rendered = render(source, values)
    lines = rendered.splitlines(keepends=True)
    at = next((i + 1 for i, line in enumerate(lines) if line.startswith("# quatlearn exercise:")), 0)
    return "".join([*lines[:at], header + "\n", *lines[at:]])


def embedded(source: str) -> dict | None:
    """``{"student": …, "values": {…}}`` from a file's variant header, or None (no header or a
    header that is not the JSON object ``personalise`` writes)."""
    match = _HEADER_LINE.search(source)
    if not match or len(match.group(1)) > _HEADER_CHARS:
        return None
    try:
        data = json.loads(match.group(1))
        if not (isinstance(data, dict) and isinstance(data.get("values"), dict)):
            return None
        for value in data["values"].values():
            literal(value)  # numbers, text and lists of them, as ``draw`` gives
    except (ValueError, RecursionError, GradingError):  # the header comes from the student
        return None
    student = data.get("student", "")
    return {"student": student[:200] if isinstance(student, str) else "", "values": data["values"]}


def draw(module, secret, set_name: str, identity: str) -> dict:
    """The parameters of ``identity``: ``module.parameters(rng)`` with the rng seeded by
    ``HMAC(secret, "variant" ‖ set ‖ identity)``, as JSON-compatible values."""
    import numpy as np

    rng = np.random.default_rng(secret.seed("variant", set_name, identity))
    values = module.parameters(rng)
    if not isinstance(values, dict) or not values:
        raise GradingError(f"set {set_name}: variants.parameters(rng) must return a non-empty dict "
                           f"of named numbers; got {type(values).__name__}")
    for value in values.values():
        literal(value)  # refuses what a template cannot hold
    return _normal(values)


def same_values(a: dict, b: dict, tolerance: float = 1e-12) -> bool:
    """Whether two parameter dicts are the same numbers (as JSON would give them back)."""
    def close(x, y) -> bool:
        if isinstance(x, list) and isinstance(y, list):
            return len(x) == len(y) and all(close(u, v) for u, v in zip(x, y))
        if isinstance(x, (int, float)) and isinstance(y, (int, float)):
            return abs(x - y) <= tolerance * max(1.0, abs(x), abs(y))
        return x == y

    a, b = _normal(a), _normal(b)
    return a.keys() == b.keys() and all(close(a[k], b[k]) for k in a)


@dataclass(frozen=True)
class Roster:
    """Student ids from a roster file, in file order."""

    path: Path
    column: str
    ids: tuple[str, ...]


def read_roster(path: str | Path) -> Roster:
    """The ids of a CSV roster: the first column named like an id (``ID_COLUMNS``); a missing
    id column, an empty id, an id that cannot name a folder, or a repeated id is an error
    naming the line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as error:
        raise GradingError(f"roster {path}: cannot read it ({getattr(error, 'strerror', None) or error})") from None
    rows = list(csv.reader(text.splitlines()))
    if not rows or not any(cell.strip() for cell in rows[0]):
        raise GradingError(f"roster {path}: the file is empty; expected a header line with an id column "
                           f"({', '.join(ID_COLUMNS)})")
    header = [cell.strip().lower() for cell in rows[0]]
    column = next((name for name in ID_COLUMNS if name in header), None)
    if column is None:
        raise GradingError(f"roster {path}: no id column; expected one of {', '.join(ID_COLUMNS)} "
                           f"(any case); the columns are {', '.join(repr(c) for c in rows[0])}")
    index = header.index(column)
    ids, first_line = [], {}
    for number, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        student = row[index].strip() if index < len(row) else ""
        if not student:
            raise GradingError(f"roster {path}, line {number}: the {rows[0][index]!r} cell is empty")
        if not _SAFE_ID.match(student) or student in (".", ".."):
            raise GradingError(f"roster {path}, line {number}: the id {student!r} cannot name a folder "
                               "(letters, digits and @ + . _ - only, not starting with a dot)")
        if student in first_line:
            raise GradingError(f"roster {path}, line {number}: the id {student!r} repeats line "
                               f"{first_line[student]}; ids must be unique")
        first_line[student] = number
        ids.append(student)
    if not ids:
        raise GradingError(f"roster {path}: no students below the header line")
    return Roster(path, rows[0][index].strip(), tuple(ids))
