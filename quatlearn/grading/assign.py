r"""Exercise sets and submissions: find a set, load its checks, read a submission, release
the student-facing files.

A set is a folder ``exercises/<NN-topic>/`` holding::

    manifest.json   name, title, slides, and which quatlearn modules a submission may import
    student.py      the template (``# quatlearn exercise: <set>`` names its set), ``# %%`` cells
    student.ipynb   the same template as a notebook (``notebook_from_source(student.py)``)
    public.py       ``checks() -> list`` — the checks a student may run
    hidden.py       ``checks(rng, public) -> list`` — randomised from the instructor's seed
                    (not shipped); ``public`` is the loaded public.py, to share its builders
    solution.py     a reference submission (not shipped)

A submission is a ``.py`` file, an ``.ipynb`` notebook (code cells only; lines starting
with ``%`` or ``!`` dropped) or a folder holding one of them (plus helper modules).

    >>> exercise_set = find_set("01")
    >>> exercise_set.name, exercise_set.slides, exercise_set.allow
    ('01-fundamentals', (3, 4, 5), ())
    >>> notebook_source('{"cells": [{"cell_type": "code", "source": "%time\\nx = 1"}]}').source
    'pass\nx = 1\n'
"""

from __future__ import annotations

import ast
import importlib.util
import json
import os
import re
import shutil
import stat
from dataclasses import dataclass
from pathlib import Path

from ..errors import GradingError, UnknownNameError
from .run import Submission

__all__ = [
    "DEFAULT_SEED",
    "SEED_ENV",
    "STUDENT_FILES",
    "ExerciseSet",
    "find_set",
    "grading_seed",
    "list_sets",
    "list_submissions",
    "load_submission",
    "notebook_from_source",
    "notebook_source",
    "protect",
    "release",
    "scan_reference_use",
    "set_of_file",
]

#: the hidden-check seed when neither ``--seed`` nor ``QUATLEARN_GRADING_SEED`` is given
DEFAULT_SEED = 495595
SEED_ENV = "QUATLEARN_GRADING_SEED"
#: the files of a set that students get (``release``, the wheel); never solution/hidden
STUDENT_FILES = ("manifest.json", "student.py", "student.ipynb", "public.py")
PRIVATE_FILES = ("solution.py", "hidden.py")
MAX_SUBMISSION = 2 * 1024 * 1024
_MARKER = re.compile(r"^#\s*quatlearn exercise:\s*([\w.-]+)", re.MULTILINE)


@dataclass(frozen=True)
class ExerciseSet:
    """One exercise set: its manifest, and the checks it loads from its folder."""

    name: str
    title: str
    path: Path
    slides: tuple[int, ...] = ()
    allow: tuple[str, ...] = ()
    forbid: tuple[str, ...] = ()
    #: attribute names a submission may not use anywhere (methods of allowed classes that
    #: are the set's answer key, e.g. tf's ``setRPY``)
    forbid_attributes: tuple[str, ...] = ()
    timeout: float = 3.0
    template: str = "student.py"

    @classmethod
    def from_folder(cls, path: Path) -> ExerciseSet:
        manifest = Path(path) / "manifest.json"
        try:
            data = json.loads(manifest.read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            raise GradingError(f"{path} is not an exercise set: cannot read {manifest.name}: {error}") from None
        return cls(
            name=str(data.get("name", Path(path).name)), title=str(data.get("title", "")),
            path=Path(path).resolve(), slides=tuple(data.get("slides", ())),
            allow=tuple(data.get("allow", ())), forbid=tuple(data.get("forbid", ())),
            forbid_attributes=tuple(data.get("forbid_attributes", ())),
            timeout=float(data.get("timeout", 3.0)), template=str(data.get("template", "student.py")),
        )

    @property
    def has_hidden(self) -> bool:
        return (self.path / "hidden.py").is_file()

    def public_checks(self) -> list:
        return list(self._module("public").checks())

    def hidden_checks(self, seed: int) -> list:
        """The hidden checks for ``seed`` (empty where the folder has no hidden.py);
        ``hidden.checks(rng, public)`` gets the public module to share its check builders."""
        if not self.has_hidden:
            return []
        import numpy as np

        checks = list(self._module("hidden").checks(np.random.default_rng(seed), self._module("public")))
        for check in checks:
            check.hidden = True
        return checks

    def checks(self, seed: int, hidden: bool = True) -> list:
        checks = self.public_checks() + (self.hidden_checks(seed) if hidden else [])
        names = [c.name for c in checks]
        clashes = sorted({n for n in names if names.count(n) > 1})
        if clashes:
            raise GradingError(f"set {self.name}: check names must be unique; repeated: {clashes}")
        return checks

    def _module(self, part: str):
        path = self.path / f"{part}.py"
        if not path.is_file():
            raise GradingError(f"set {self.name} has no {part}.py in {self.path}")
        name = f"quatlearn_exercise_{re.sub(r'[^0-9A-Za-z]', '_', self.name)}_{part}"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module


def _roots() -> list[Path]:
    package = Path(__file__).resolve().parent.parent
    return [Path.cwd() / "exercises", package.parent / "exercises", package / "exercises"]


def list_sets() -> list[ExerciseSet]:
    """Every set found under the search roots (./exercises, the source tree, the package)."""
    found: dict[str, ExerciseSet] = {}
    for root in _roots():
        if root.is_dir():
            for folder in sorted(root.iterdir()):
                if (folder / "manifest.json").is_file() and folder.name not in found:
                    found[folder.name] = ExerciseSet.from_folder(folder)
    return list(found.values())


def find_set(name: str) -> ExerciseSet:
    """A set by folder path, by name (``01-fundamentals``) or by unique prefix (``01``)."""
    path = Path(name)
    if (path / "manifest.json").is_file():
        return ExerciseSet.from_folder(path)
    sets = list_sets()
    exact = [s for s in sets if s.name == name or s.path.name == name]
    if exact:
        return exact[0]
    prefixed = [s for s in sets if s.name.startswith(name)]
    if len(prefixed) == 1:
        return prefixed[0]
    raise UnknownNameError("exercise set", name, [s.name for s in sets])


def set_of_file(path: str | os.PathLike) -> str | None:
    """The set named by a ``# quatlearn exercise: <set>`` line in a .py or .ipynb file."""
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")[:MAX_SUBMISSION]
    except OSError:
        return None
    if str(path).endswith(".ipynb"):
        text = text.replace("\\n", "\n").replace('"', "\n")
    match = _MARKER.search(text)
    return match.group(1) if match else None


def grading_seed(seed: int | None = None) -> tuple[int, str]:
    """The hidden-check seed and where it came from (``--seed``, the environment, default)."""
    if seed is not None:
        return int(seed), "--seed"
    if os.environ.get(SEED_ENV):
        try:
            return int(os.environ[SEED_ENV]), SEED_ENV
        except ValueError:
            raise GradingError(f"{SEED_ENV} must be an integer; got {os.environ[SEED_ENV]!r}") from None
    return DEFAULT_SEED, "the documented default"


# -- submissions ------------------------------------------------------------------------------


def list_submissions(folder: str | os.PathLike) -> dict[str, Path]:
    """Each ``.py``, ``.ipynb`` or sub-folder of ``folder`` by its stem; a clash is an error."""
    folder = Path(folder)
    found: dict[str, Path] = {}
    for entry in sorted(folder.iterdir()):
        if entry.name.startswith((".", "_")):
            continue
        if not (entry.is_dir() or entry.suffix in (".py", ".ipynb")):
            continue
        stem = entry.name if entry.is_dir() else entry.stem
        if stem in found:
            raise GradingError(f"two submissions are both called {stem!r}: "
                               f"{found[stem].name} and {entry.name}; rename one")
        found[stem] = entry
    return found


def load_submission(path: str | os.PathLike, template: str = "student.py") -> Submission:
    """Read a submission; raise GradingError only when the file cannot be read at all."""
    path = Path(path)
    if path.is_dir():
        return _load_folder(path, template)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise GradingError(f"cannot read submission {path}: {error.strerror or error}") from None
    name = path.stem
    if len(data) > MAX_SUBMISSION:
        return Submission("", name, problem=f"the file is larger than {MAX_SUBMISSION // 2**20} MB")
    text = data.decode("utf-8", errors="replace")
    if path.suffix == ".ipynb":
        return notebook_source(text, name)
    return Submission(text, name)


def _load_folder(path: Path, template: str) -> Submission:
    stem = Path(template).stem
    candidates = [path / f"{stem}.py", path / f"{stem}.ipynb"]
    chosen = next((c for c in candidates if c.is_file()), None)
    if chosen is None:
        files = sorted(p for p in path.iterdir() if p.suffix in (".py", ".ipynb"))
        if len(files) != 1:
            listing = ", ".join(p.name for p in files) or "none"
            return Submission("", path.name, problem=(
                f"expected {stem}.py or {stem}.ipynb (or a single .py/.ipynb file) in the "
                f"submission; found: {listing}"))
        chosen = files[0]
    loaded = load_submission(chosen)
    helpers = tuple(
        (p.name, p.read_text(encoding="utf-8", errors="replace"))
        for p in sorted(path.glob("*.py")) if p != chosen and p.stat().st_size <= MAX_SUBMISSION
    )
    return Submission(loaded.source, path.name, loaded.line_map, helpers, loaded.problem)


def notebook_source(text: str, name: str = "submission") -> Submission:
    """The code cells of a notebook as one Python source, with a line map to cell numbers.

    Lines starting with ``%`` or ``!`` (IPython magics and shell escapes) become ``pass``;
    ``from __future__`` imports move to the top, where Python requires them.
    """
    try:
        notebook = json.loads(text)
    except ValueError as error:
        return Submission("", name, problem=f"the notebook is not valid JSON ({error}); "
                                            "open it in Jupyter and save it again")
    cells = notebook.get("cells") if isinstance(notebook, dict) else None
    if not isinstance(cells, list):
        return Submission("", name, problem="the notebook has no list of cells (is it a Jupyter notebook?)")
    future, body = [], []
    for number, cell in enumerate(cells, 1):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        source = cell.get("source", "")
        source = "".join(source) if isinstance(source, list) else str(source)
        for index, line in enumerate(source.splitlines(), 1):
            place = f"cell {number}, line {index}"
            stripped = line.lstrip()
            if stripped.startswith(("%", "!")):
                line = line[: len(line) - len(stripped)] + "pass"
            if line.startswith("from __future__ import"):
                future.append((line, place))
                line = ""
            body.append((line, place))
    lines = future + body
    return Submission("\n".join(text for text, _ in lines) + "\n", name,
                      tuple(place for _, place in lines))


def notebook_from_source(source: str) -> dict:
    """A Jupyter notebook (nbformat 4) from a ``# %%`` percent-format Python file.

    ``# %% [markdown]`` cells become Markdown (their ``# `` prefixes removed); a leading
    module docstring becomes the first Markdown cell. Deterministic, so that a test can
    compare a committed ``student.ipynb`` with its ``student.py``.
    """
    cells: list[tuple[str, list[str]]] = []
    kind, lines = "code", []
    for line in source.splitlines():
        if line.startswith("# %%"):
            if any(l.strip() for l in lines):
                cells.append((kind, lines))
            kind, lines = ("markdown" if "[markdown]" in line else "code"), []
            continue
        if kind == "markdown":
            line = line[2:] if line.startswith("# ") else line.lstrip("#")
        lines.append(line)
    if any(l.strip() for l in lines):
        cells.append((kind, lines))
    out = []
    for index, (kind, body) in enumerate(cells):
        while body and not body[-1].strip():
            body = body[:-1]
        while body and not body[0].strip():
            body = body[1:]
        text = [line + "\n" for line in body]
        if text:
            text[-1] = text[-1].rstrip("\n")
        cell = {"cell_type": kind, "id": f"cell-{index + 1}", "metadata": {}, "source": text}
        if kind == "code":
            cell.update(execution_count=None, outputs=[])
        out.append(cell)
    return {
        "cells": out,
        "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
                     "language_info": {"name": "python"}},
        "nbformat": 4,
        "nbformat_minor": 5,
    }


# -- reference code ---------------------------------------------------------------------------


def _allowed(name: str, allow: tuple[str, ...], forbid: tuple[str, ...]) -> bool:
    if name in forbid or any(name.startswith(f + ".") for f in forbid):
        return False
    if name != "quatlearn" and not name.startswith("quatlearn."):
        return True
    return any(name == m or name.startswith(m + ".") or m.startswith(name + ".") for m in allow)


def scan_reference_use(source: str, allow=(), forbid=(), forbid_attributes=()) -> list[dict]:
    """Static uses of quatlearn code the set does not allow, found by parsing (never running)
    the source: imports, ``quatlearn.x`` attributes, ``__import__``/``import_module`` calls,
    and any attribute named in ``forbid_attributes``.

    Each use is ``{"name", "line", "function", "how"}`` (``how``: "imports" or "uses"),
    ``function`` being the enclosing function
    (``None`` at module level), after following calls between the submission's own
    functions: a helper that uses reference code taints every function calling it.
    """
    allow, forbid = tuple(allow), tuple(forbid)
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return []  # the child reports syntax errors
    aliases, uses = {}, []
    owner = _owners(tree)
    for node in ast.walk(tree):
        found = []
        if isinstance(node, ast.Import):
            for alias in node.names:
                found.append(alias.name)
                if alias.name.startswith("quatlearn"):
                    if alias.asname:  # import quatlearn.numeric as qn
                        aliases[alias.asname] = alias.name
                    else:  # import quatlearn.numeric binds the name quatlearn
                        aliases["quatlearn"] = "quatlearn"
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            for alias in node.names:
                full = f"{node.module}.{alias.name}"
                found.append(node.module if node.module.startswith("quatlearn") and alias.name == "*" else full)
                if node.module.startswith("quatlearn"):
                    aliases[alias.asname or alias.name] = full
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            called = ast.unparse(node.func) if hasattr(ast, "unparse") else ""
            if called.endswith(("__import__", "import_module")) and isinstance(node.args[0].value, str):
                found.append(node.args[0].value)
        for name in found:
            if not _allowed(name, allow, forbid):
                uses.append({"name": name, "line": node.lineno, "function": owner.get(node),
                             "how": "imports"})
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            dotted = _dotted(node, aliases)
            if dotted and not _allowed(dotted, allow, forbid):
                uses.append({"name": dotted, "line": node.lineno, "function": owner.get(node),
                             "how": "uses"})
            elif node.attr in forbid_attributes:
                uses.append({"name": f".{node.attr}()", "line": node.lineno,
                             "function": owner.get(node), "how": "uses"})
    return _spread(tree, _dedupe(uses))


def _dotted(node: ast.Attribute, aliases: dict) -> str | None:
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name) or node.id not in aliases:
        return None
    return ".".join([aliases[node.id], *reversed(parts)][:3])


def _owners(tree) -> dict:
    """node -> name of the top-level function that contains it."""
    owner = {}
    for top in tree.body:
        if isinstance(top, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            for node in ast.walk(top):
                owner[node] = top.name
    return owner


def _spread(tree, uses: list[dict]) -> list[dict]:
    """Add a use for every function that (transitively) calls a tainted function."""
    calls = {}
    for top in tree.body:
        if isinstance(top, (ast.FunctionDef, ast.AsyncFunctionDef)):
            calls[top.name] = {n.id for n in ast.walk(top) if isinstance(n, ast.Name)}
    tainted = {u["function"] for u in uses if u["function"]}
    changed = True
    while changed:
        changed = False
        for function, names in calls.items():
            if function not in tainted and names & tainted:
                tainted.add(function)
                via = next(iter(sorted(names & tainted)))
                first = next(u for u in uses if u["function"] == via)
                uses.append({**first, "function": function})
                changed = True
    return uses


def _dedupe(uses: list[dict]) -> list[dict]:
    seen, out = set(), []
    for use in uses:
        key = (use["name"], use["function"])
        if key not in seen:
            seen.add(key)
            out.append(use)
    return out


# -- files --------------------------------------------------------------------------------------


def protect(exercise_set: ExerciseSet) -> list[Path]:
    """Make ``solution.py`` and ``hidden.py`` readable by their owner only (0600), so that the
    sandbox uid cannot read them; return the files changed. A no-op unless run as root."""
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        return []
    changed = []
    for name in PRIVATE_FILES:
        path = exercise_set.path / name
        if path.is_file() and path.stat().st_mode & (stat.S_IRWXG | stat.S_IRWXO):
            path.chmod(0o600)
            changed.append(path)
    return changed


def release(out: str | os.PathLike, sets: list[ExerciseSet]) -> list[Path]:
    """Copy the student-facing files of ``sets`` to ``out/<set>/``; return the files written."""
    written = []
    for exercise_set in sets:
        target = Path(out) / exercise_set.path.name
        target.mkdir(parents=True, exist_ok=True)
        for name in STUDENT_FILES:
            source = exercise_set.path / name
            if source.is_file():
                shutil.copyfile(source, target / name)
                written.append(target / name)
    return written
