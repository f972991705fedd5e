"""The reference-code scan: static uses of quatlearn code a set does not allow.

The submission's source is parsed, never run. Each use found costs the answers that rely on
it their credit (``grade`` withholds it); the sandbox's import guard catches what a static
scan cannot see.

    >>> [u["name"] for u in scan_reference_use("from quatlearn import scalar\\ndef f(q):\\n    return scalar.norm(q)\\n")]
    ['quatlearn.scalar', 'quatlearn.scalar.norm']
"""

from __future__ import annotations

import ast
import re
from collections import deque

__all__ = ["outermost", "runtime_uses", "scan_files", "scan_reference_use"]

#: rounds of following calls between a submission's files; a chain still growing after them
#: was built to outlast the scan, and taints the whole submission
MAX_ROUNDS = 8
#: a string that names quatlearn code: a dotted module name, or a path into the package
_NAMES = re.compile(r"quatlearn(\.[A-Za-z_]\w*)*")


def _allowed(name: str, allow: tuple[str, ...], forbid: tuple[str, ...]) -> bool:
    if name in forbid or any(name.startswith(f + ".") for f in forbid):
        return False
    if name != "quatlearn" and not name.startswith("quatlearn."):
        return True
    return any(name == m or m.startswith(name + ".") or (
        name.startswith(m + ".") and not _private(name[len(m) + 1:])) for m in allow)


def _private(dotted: str) -> bool:
    """``_linearmath`` (a private part of an allowed module holds its reference code), not
    ``__doc__``."""
    return any(part.startswith("_") and not part.endswith("__") for part in dotted.split("."))


def _named(text: str, allow, forbid) -> str | None:
    """The quatlearn code a string constant names (``"quatlearn.scalar"``,
    ``".../quatlearn/scalar.py"``), if the set does not allow it."""
    if _NAMES.fullmatch(text):
        return None if _allowed(text, allow, forbid) else text
    normal = text.replace("\\", "/")
    if "quatlearn/" in normal:
        return "quatlearn (its source files)"
    return None


def scan_files(files, allow=(), forbid=(), forbid_attributes=()) -> list[dict]:
    """``scan_reference_use`` over a submission of several files, ``[(module_name, source),
    ...]`` (the main file first): a function that calls a helper module's tainted function
    (``from helpers import rotate``, ``helpers.rotate``) is tainted too, across any number
    of files; a helper that uses reference code at module level taints whoever imports it.
    Each use also names its ``file``."""
    trees = {}
    for name, source in files:
        try:
            trees[name] = ast.parse(source)
        except (SyntaxError, ValueError, RecursionError, MemoryError):
            continue
    found = {name: _dedupe(_direct(tree, tuple(allow), tuple(forbid), tuple(forbid_attributes)))
             for name, tree in trees.items()}
    found = {name: _spread(trees[name], uses) for name, uses in found.items()}
    changed, rounds = True, 0
    while changed:
        changed, rounds = False, rounds + 1
        if rounds > MAX_ROUNDS:  # a chain of calls between files built to outlast the scan
            first = next(use for uses in found.values() for use in uses)
            found[next(iter(trees))].append({**first, "function": None})
            break
        tainted = {name: {u["function"] for u in uses} for name, uses in found.items() if uses}
        for name, tree in trees.items():
            known = {(u["name"], u["function"]) for u in found[name]}
            extra = [u for u in _through_helpers(tree, tainted, found)
                     if (u["name"], u["function"]) not in known]
            if extra:
                found[name] = _spread(tree, _dedupe(found[name] + extra))
                changed = True
    return [{**use, "file": name} for name, uses in found.items() for use in uses]


def _through_helpers(tree, tainted: dict, found: dict) -> list[dict]:
    """Uses of tainted names of other files (helper modules) in ``tree``."""
    owner, names, modules = _owners(tree), {}, {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in tainted:
                    modules[alias.asname or alias.name] = alias.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module in tainted:
            bad = tainted[node.module]
            for alias in node.names:
                if None in bad or alias.name in bad or alias.name == "*":
                    names[alias.asname or alias.name] = (node.module, alias.name)
    uses = []

    def add(node, module: str, attribute: str | None) -> None:
        bad = tainted[module]
        if attribute is not None and None not in bad and attribute not in bad:
            return
        via = next((u for u in found[module] if u["function"] in (attribute, None)), found[module][0])
        uses.append({"name": via["name"], "line": node.lineno, "function": owner.get(node),
                     "how": via["how"]})

    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            if any(None in tainted.get(m, ()) for m in (*modules.values(), *(v[0] for v in names.values()))
                   if _imports(node, m)):
                module = node.module if isinstance(node, ast.ImportFrom) else next(
                    a.name for a in node.names if a.name in tainted)
                add(node, module, None)
        elif isinstance(node, ast.Name) and node.id in names:
            module, attribute = names[node.id]
            add(node, module, None if attribute == "*" else attribute)
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in modules:
            add(node, modules[node.value.id], node.attr)
    return uses


def _imports(node, module: str) -> bool:
    if isinstance(node, ast.ImportFrom):
        return node.level == 0 and node.module == module
    return any(alias.name == module for alias in node.names)


def runtime_uses(violations) -> list[dict]:
    """The sandbox's reports of reference code (the child's import guard and audit hook) as
    uses: of the answer being computed when seen (``answer``), or of every answer when seen
    while the submission was being imported."""
    uses = []
    for violation in violations or ():
        if not isinstance(violation, dict) or violation.get("kind") != "reference":
            continue
        line, answer, module = violation.get("line"), violation.get("answer"), violation.get("module")
        uses.append({"name": module[:120] if isinstance(module, str) else "quatlearn",
                     "line": line if isinstance(line, int) else None,
                     "function": answer if isinstance(answer, str) else None,
                     "how": "imports" if violation.get("how") == "imports" else "uses"})
    return _dedupe(uses)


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
    return _spread(tree, _dedupe(_direct(tree, allow, forbid, tuple(forbid_attributes))))


def _direct(tree, allow: tuple, forbid: tuple, forbid_attributes: tuple) -> list[dict]:
    """The uses in ``tree`` itself, before following calls."""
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
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and "quatlearn" in node.value:
            named = _named(node.value, allow, forbid)  # import_module("quatlearn.scalar"),
            if named:  # sys.modules["quatlearn.numeric"], runpy.run_path(".../quatlearn/scalar.py")
                uses.append({"name": named, "line": node.lineno, "function": owner.get(node),
                             "how": "uses"})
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
    return uses


def _dotted(node: ast.Attribute, aliases: dict) -> str | None:
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name) or node.id not in aliases:
        return None
    dotted = [*aliases[node.id].split("."), *reversed(parts)]
    private = next((i for i, part in enumerate(dotted) if i > 1 and _private(part)), None)
    return ".".join(dotted[:max(3, private + 1) if private is not None else 3])


def _owners(tree) -> dict:
    """node -> name of the top-level function that contains it."""
    owner = {}
    for top in tree.body:
        if isinstance(top, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            for node in ast.walk(top):
                owner[node] = top.name
    return owner


def _spread(tree, uses: list[dict]) -> list[dict]:
    """Add a use for every function that (transitively) calls a tainted function: one walk
    of the call graph from the tainted functions, breadth first, each caller taking the use
    of the function the taint reached it through (linear in the calls: a chain of 60,000
    functions must not cost the grader hours)."""
    callers: dict[str, list[str]] = {}
    for top in tree.body:
        if isinstance(top, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for name in sorted({n.id for n in ast.walk(top) if isinstance(n, ast.Name)}):
                callers.setdefault(name, []).append(top.name)
    first: dict[str, dict] = {}
    for use in uses:
        if use["function"]:
            first.setdefault(use["function"], use)
    todo = deque(sorted(first))
    while todo:
        via = todo.popleft()
        for function in callers.get(via, ()):
            if function not in first:
                first[function] = {**first[via], "function": function}
                uses.append(first[function])
                todo.append(function)
    return uses


def _dedupe(uses: list[dict]) -> list[dict]:
    seen, out = set(), []
    for use in uses:
        key = (use["name"], use["function"])
        if key not in seen:
            seen.add(key)
            out.append(use)
    return out


def outermost(names) -> list[str]:
    """``quatlearn.scalar`` for ``{quatlearn.scalar, quatlearn.scalar.multiply}``."""
    names = set(names)
    return sorted(n for n in names if not any(n.startswith(other + ".") for other in names))
