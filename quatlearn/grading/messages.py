"""Everything a student reads about their submission, worded in one place.

Values are shown in full — every number as Python prints it (``repr``: the shortest text that
reads back to the same float, so two printed values that look alike are alike), arrays of up
to 16 entries (4×4) whole — never cut mid-number:

    >>> show((0.1 + 0.2, -0.0, 2))
    '(0.30000000000000004, 0.0, 2)'
    >>> describe(None)
    'None (is a return statement missing?)'

Notes about the sandbox itself (which isolation applied, what the sandbox user cannot read)
are for the instructor's log, not for this summary.
"""

from __future__ import annotations

import signal

from . import _wire

__all__ = ["OUTPUT_MARK", "SHOWN_ENTRIES", "death", "describe", "error_message", "import_message", "printed_section",
           "show", "summary"]

#: the most entries of an array or a tuple shown whole
SHOWN_ENTRIES = 16


def show(value) -> str:
    """Exact text of an argument or a result (see the module docstring)."""
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        if getattr(value, "size", 0) > SHOWN_ENTRIES:
            return f"<array of shape {tuple(value.shape)}>"
        return f"array({show(value.tolist())})" if value.shape else show(value.tolist())
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, float):
        return repr(value + 0.0)  # + 0.0 shows -0.0 as 0.0
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (tuple, list)):
        if _count(value) > SHOWN_ENTRIES and len(value) > 1:
            return f"<{type(value).__name__} of {len(value)} items>"
        inner = ", ".join(show(v) for v in value)
        return f"({inner}{',' if len(value) == 1 else ''})" if isinstance(value, tuple) else f"[{inner}]"
    if isinstance(value, _wire.Expr):
        return "<sympy expression>"
    if isinstance(value, _wire.Message):
        if _count(value) > SHOWN_ENTRIES:
            return f"<{value.type_name} message of {len(value.fields)} fields>"
        return f"{value.type_name}({', '.join(f'{k}={show(v)}' for k, v in value.fields.items())})"
    try:
        return repr(value)[:200]
    except Exception:  # noqa: BLE001 — a decoded value is plain data, but never fail a message
        return f"<{type(value).__name__}>"


def _count(value) -> int:
    if isinstance(value, (tuple, list)):
        return sum(_count(v) for v in value)
    if isinstance(value, _wire.Message):
        return sum(_count(v) for v in value.fields.values())
    return 1


def describe(value) -> str:
    """What kind of thing ``value`` is, for "returned …; expected …" messages."""
    if value is None:
        return "None (is a return statement missing?)"
    if isinstance(value, bool):
        return f"a bool ({value})"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, _wire.Expr):
        return "a sympy expression (expected numbers: evaluate it with float())"
    if isinstance(value, _wire.Other):
        return f"a {value.type_name} object"
    if isinstance(value, _wire.Message):
        return f"a {value.type_name} message"
    if isinstance(value, (tuple, list)):
        return f"a {type(value).__name__} of {len(value)} values"
    return f"a {type(value).__name__}"


def error_message(error: dict, answer: str, place: str, memory_mb: int) -> str:
    """A case that raised, in words a student can act on; ``place`` is where in their file."""
    kind, message = error.get("type", "Error"), error.get("message", "")
    if kind == "NotImplementedError":
        return "not implemented yet (it raises NotImplementedError)"
    if kind == "Missing":
        return f"{answer} is not defined in your file"
    if kind == "MemoryError":
        return f"exceeded the memory limit ({memory_mb} MB)"
    if kind == "SystemExit":
        return f"called {message} — return the answer instead of exiting"
    if kind == "ImportError" and ("reference code" in message or "not allowed in this set" in message):
        return message
    where = f" at {place}" if place else ""
    return f"raised {kind}{where}: {message}" if message else f"raised {kind}{where}"


def import_message(info: dict, place: str, memory_mb: int) -> str:
    """"SyntaxError at line 12: invalid syntax" and the like, for an import that failed."""
    kind = str(info.get("type", "Error"))
    message = str(info.get("message", ""))
    if kind in ("SyntaxError", "IndentationError", "TabError"):
        text = f"{kind} at {place}: {message}" if place else f"{kind}: {message}"
        if info.get("text"):
            text += f"\n    {str(info['text']).strip()}"
        return text
    if kind == "MemoryError":
        return f"exceeded the memory limit ({memory_mb} MB) while importing the submission"
    where = f" at {place}" if place else ""
    return f"importing the submission raised {kind}{where}: {message}"


def death(status: dict, file_mb: int) -> str:
    """Why a worker ended without answering, in words a student can act on."""
    number = status.get("signal")
    if isinstance(number, int):
        if number == getattr(signal, "SIGXCPU", -1):
            return "exceeded the CPU time limit"
        if number == getattr(signal, "SIGXFSZ", -1):
            return f"exceeded the file size limit ({file_mb} MB)"
        try:
            name = signal.Signals(number).name
        except ValueError:
            name = f"signal {number}"
        return f"the process was killed by {name}"
    code = status.get("code")
    if code == 70:
        return "the grader's sandbox process failed (an internal error; the log has details)"
    if isinstance(code, int):
        return f"the process exited with code {code} (os._exit or a crash) before answering"
    return "the process ended before answering"


#: the mark in front of every line a student's program printed
OUTPUT_MARK = "│ "


def printed_section(text: str) -> str:
    """What the student's program printed, as its own section: a header, then every line
    behind ``OUTPUT_MARK`` (control characters as escapes, a carriage return or form feed
    starting a marked line of its own), so that nothing printed can look like a line of the
    grader's report."""
    lines = text.splitlines() or [""]
    shown = ["".join(c if c.isprintable() or c == "\t" else c.encode("unicode_escape").decode("ascii")
                     for c in line) for line in lines]
    return (f"Your program printed (every line of its output is marked {OUTPUT_MARK.strip()}):\n"
            + "\n".join(OUTPUT_MARK + line for line in shown))


def summary(set_name: str, score: float, max_score: float, hidden: int, *, import_error: str = "",
            events=(), notes=(), reference: str = "", allowed: str = "", output_note: str = "",
            killed: int = 0, inconclusive: bool = False) -> str:
    """The paragraph under a submission's checks: score, and what happened while it ran."""
    lines = [f"{set_name}: {score:g} / {max_score:g} points"
             + (f" ({hidden} hidden check{'' if hidden == 1 else 's'})" if hidden else "")]
    if import_error:
        lines.append(f"Your file could not be imported: {import_error}")
    lines += [f"- {event}" for event in events]
    lines += [f"- notebook: {note}" for note in notes]
    if reference:
        lines.append("Uses quatlearn's reference code, which earns no credit in this exercise "
                     f"(allowed quatlearn modules: {allowed or 'none'}): {reference}")
    if output_note:
        lines.append(output_note)
    if killed:
        lines.append(f"{killed} leftover processes were killed after grading.")
    if inconclusive:
        lines.append("Some answers could not be decided automatically and are flagged for review.")
    return "\n".join(lines)
