"""Sympy expressions as a whitelisted JSON tree: how symbolic answers leave the sandbox.

A tree is a JSON list whose first item names the node::

    ["Add", ["Symbol", "w"], ["Mul", ["Integer", "2"], ["Symbol", "x"]]]     # w + 2*x
    ["Rational", "1", "2"]    ["Float", "0.5"]    ["pi"]    ["cos", ["Symbol", "beta"]]
    ["Tuple", t1, t2, ...]    ["Matrix", 3, 3, t00, t01, ...]                  # row-major

``to_tree`` runs in the child on the student's objects; ``from_tree`` runs in the trusted
process and in the equivalence worker and only ever calls the constructors named in
``FUNCTIONS`` / the leaf table below, with symbol names checked against the names the
exercise declares. ``from_text`` turns a student's *string* answer into a tree by walking
Python's ``ast`` with the same whitelist, so text is never given to ``sympify``/``eval``.

This module imports nothing from quatlearn (the child loads it by path) and imports sympy
only when a tree is built.
"""

from __future__ import annotations

import ast
import math
import re

__all__ = [
    "FUNCTIONS",
    "TreeError",
    "from_text",
    "from_tree",
    "symbol_names",
    "to_tree",
    "validate",
]

#: sympy function name -> number of arguments it takes (None: any number >= 1)
FUNCTIONS: dict[str, int | None] = {
    "sin": 1, "cos": 1, "tan": 1, "cot": 1, "sec": 1, "csc": 1,
    "asin": 1, "acos": 1, "atan": 1, "atan2": 2,
    "sinh": 1, "cosh": 1, "tanh": 1,
    "exp": 1, "log": 1, "Abs": 1, "sign": 1, "re": 1, "im": 1, "conjugate": 1,
    "Min": None, "Max": None,
}
_OPERATORS = {"Add": None, "Mul": None, "Pow": 2}
_LEAVES = {"pi", "E", "I", "oo", "-oo", "zoo", "nan"}
_CONTAINERS = {"Tuple", "Matrix"}
_TEXT_CONSTANTS = {"pi": ["pi"], "E": ["E"], "I": ["I"], "oo": ["oo"]}
_TEXT_MODULES = {"sp", "sympy", "math", "np", "numpy"}
_TEXT_ALIASES = {"sqrt": "sqrt", "arctan2": "atan2", "arcsin": "asin", "arccos": "acos",
                 "arctan": "atan", "abs": "Abs", "Abs": "Abs"}

SYMBOL_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,39}\Z")
_DECIMAL = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d{1,4})?\Z")
MAX_NODES = 20_000
MAX_DEPTH = 200
MAX_DIGITS = 300
MAX_TEXT = 20_000


class TreeError(ValueError):
    """A tree (or a text answer) that is not a whitelisted expression; says what is wrong."""


# -- child side: sympy / Python objects -> tree ----------------------------------------------


def to_tree(obj) -> list:
    """The tree of a sympy expression, matrix, number or tuple of them (raises TreeError)."""
    count = [0]
    return _to_tree(obj, count, 0)


def _to_tree(obj, count, depth) -> list:
    count[0] += 1
    if count[0] > MAX_NODES or depth > MAX_DEPTH:
        raise TreeError(f"expression too large (more than {MAX_NODES} nodes or {MAX_DEPTH} levels)")
    if isinstance(obj, bool):
        raise TreeError("a bool is not an expression")
    if isinstance(obj, int):
        return _integer(obj)
    if isinstance(obj, float):
        if not math.isfinite(obj):
            return ["nan"] if math.isnan(obj) else (["oo"] if obj > 0 else ["-oo"])
        return ["Float", repr(obj)]
    if isinstance(obj, (tuple, list)):
        return ["Tuple", *(_to_tree(item, count, depth + 1) for item in obj)]
    kind = type(obj).__name__
    module = type(obj).__module__ or ""
    if not module.startswith("sympy"):
        raise TreeError(f"a {kind} is not a sympy expression")
    if hasattr(obj, "shape") and hasattr(obj, "tolist") and len(obj.shape) == 2:
        rows, cols = obj.shape
        entries = [_to_tree(item, count, depth + 1) for row in obj.tolist() for item in row]
        return ["Matrix", int(rows), int(cols), *entries]
    if kind == "Quaternion" and hasattr(obj, "a"):  # sympy.algebras.Quaternion
        return ["Tuple", *(_to_tree(c, count, depth + 1) for c in (obj.a, obj.b, obj.c, obj.d))]
    if kind in ("Tuple", "tuple"):
        return ["Tuple", *(_to_tree(item, count, depth + 1) for item in obj.args)]
    if getattr(obj, "is_Symbol", False):
        return ["Symbol", str(obj.name)]
    if getattr(obj, "is_Integer", False):
        return _integer(int(obj))
    if getattr(obj, "is_Rational", False):
        return ["Rational", str(int(obj.p)), str(int(obj.q))]
    if getattr(obj, "is_Float", False):
        return ["Float", str(obj)]
    leaf = {"Pi": "pi", "Exp1": "E", "ImaginaryUnit": "I", "Infinity": "oo",
            "NegativeInfinity": "-oo", "ComplexInfinity": "zoo", "NaN": "nan"}.get(kind)
    if leaf:
        return [leaf]
    if kind in _OPERATORS or kind in FUNCTIONS:
        return [kind, *(_to_tree(arg, count, depth + 1) for arg in obj.args)]
    raise TreeError(f"sympy {kind} is not supported in answers (use {', '.join(sorted(FUNCTIONS))})")


def _integer(value: int) -> list:
    text = str(value)
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise TreeError(f"integer with more than {MAX_DIGITS} digits")
    return ["Integer", text]


# -- child side: text -> tree (a safe parser, no eval) ---------------------------------------


def from_text(text: str) -> list:
    """Parse a student's text answer such as ``"w**2 + x*sin(beta/2)"`` into a tree.

    Only numbers, names, ``+ - * / **``, calls of whitelisted functions (optionally as
    ``sp.sin``) and tuples are accepted; anything else raises TreeError naming it.
    """
    if not isinstance(text, str):
        raise TreeError("not a string")
    if len(text) > MAX_TEXT:
        raise TreeError(f"text answer longer than {MAX_TEXT} characters")
    try:
        node = ast.parse(text.strip(), mode="eval").body
    except (SyntaxError, ValueError, RecursionError, MemoryError) as error:
        raise TreeError(f"not a formula: {error.__class__.__name__}") from None
    return _text_node(node, [0], 0)


def _text_node(node, count, depth) -> list:
    count[0] += 1
    if count[0] > MAX_NODES or depth > MAX_DEPTH:
        raise TreeError("formula too large")
    recurse = lambda child: _text_node(child, count, depth + 1)
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return to_tree(node.value)
    if isinstance(node, ast.Name):
        if node.id in _TEXT_CONSTANTS:
            return list(_TEXT_CONSTANTS[node.id])
        if SYMBOL_NAME.match(node.id):
            return ["Symbol", node.id]
        raise TreeError(f"name {node.id!r} is not a symbol")
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        inner = recurse(node.operand)
        return ["Mul", ["Integer", "-1"], inner] if isinstance(node.op, ast.USub) else inner
    if isinstance(node, ast.BinOp):
        left, right = recurse(node.left), recurse(node.right)
        if isinstance(node.op, ast.Add):
            return ["Add", left, right]
        if isinstance(node.op, ast.Sub):
            return ["Add", left, ["Mul", ["Integer", "-1"], right]]
        if isinstance(node.op, ast.Mult):
            return ["Mul", left, right]
        if isinstance(node.op, ast.Div):
            return ["Mul", left, ["Pow", right, ["Integer", "-1"]]]
        if isinstance(node.op, ast.Pow):
            return ["Pow", left, right]
        raise TreeError(f"operator {type(node.op).__name__} is not allowed")
    if isinstance(node, (ast.Tuple, ast.List)):
        return ["Tuple", *(recurse(item) for item in node.elts)]
    if isinstance(node, ast.Call) and not node.keywords:
        name = _called_name(node.func)
        if name != "sqrt" and name not in FUNCTIONS:
            raise TreeError(f"calling {name} is not allowed; allowed: sqrt, {', '.join(sorted(FUNCTIONS))}")
        args = [recurse(arg) for arg in node.args]
        if name == "sqrt":
            if len(args) != 1:
                raise TreeError("sqrt takes one argument")
            return ["Pow", args[0], ["Rational", "1", "2"]]
        return [name, *args]
    if isinstance(node, ast.Constant):
        raise TreeError(f"the constant {str(node.value)[:40]!r} is not allowed in a formula")
    raise TreeError(
        f"{type(node).__name__} is not allowed in a formula "
        "(use numbers, symbols, + - * / **, and functions such as sin, cos, sqrt)"
    )


def _called_name(func) -> str:
    if isinstance(func, ast.Name):
        return _TEXT_ALIASES.get(func.id, func.id)
    if (isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name)
            and func.value.id in _TEXT_MODULES):
        return _TEXT_ALIASES.get(func.attr, func.attr)
    return ast.unparse(func)[:60]


# -- trusted side: validate and rebuild -------------------------------------------------------


def validate(tree) -> None:
    """Raise TreeError unless ``tree`` is a well-formed whitelisted tree within the size caps."""
    todo, seen = [(tree, 0)], 0
    while todo:
        node, depth = todo.pop()
        seen += 1
        if seen > MAX_NODES or depth > MAX_DEPTH:
            raise TreeError("expression too large")
        if not isinstance(node, list) or not node or not isinstance(node[0], str):
            raise TreeError("malformed expression tree")
        head, args = node[0], node[1:]
        if head == "Symbol":
            if len(args) != 1 or not isinstance(args[0], str) or not SYMBOL_NAME.match(args[0]):
                raise TreeError(f"bad symbol name {str(args[:1])[:60]}")
        elif head == "Integer":
            if len(args) != 1 or not _is_int_text(args[0]):
                raise TreeError("bad integer")
        elif head == "Rational":
            if len(args) != 2 or not all(_is_int_text(a) for a in args) or args[1].lstrip("-") == "0":
                raise TreeError("bad rational")
        elif head == "Float":
            if len(args) != 1 or not isinstance(args[0], str) or len(args[0]) > 64:
                raise TreeError("bad float")
            if not _DECIMAL.match(args[0]):
                raise TreeError("bad float")
        elif head in _LEAVES:
            if args:
                raise TreeError(f"{head} takes no arguments")
        elif head == "Matrix":
            if len(args) < 2 or not all(type(a) is int and 0 < a <= 16 for a in args[:2]):
                raise TreeError("bad matrix shape")
            if len(args) - 2 != args[0] * args[1]:
                raise TreeError("matrix entries do not match its shape")
            todo.extend((child, depth + 1) for child in args[2:])
        elif head == "Tuple":
            todo.extend((child, depth + 1) for child in args)
        elif head in _OPERATORS or head in FUNCTIONS:
            arity = {**_OPERATORS, **FUNCTIONS}[head]
            if (arity is None and not args) or (arity is not None and len(args) != arity):
                raise TreeError(f"{head} with {len(args)} arguments")
            todo.extend((child, depth + 1) for child in args)
        else:
            raise TreeError(f"{head[:40]!r} is not an allowed expression node")


def _is_int_text(text) -> bool:
    return (
        isinstance(text, str)
        and len(text) <= MAX_DIGITS + 1
        and text.lstrip("-").isdigit()
        and text.isascii()
    )


def symbol_names(tree) -> set[str]:
    """Names of the symbols a (valid) tree uses."""
    names, todo = set(), [tree]
    while todo:
        node = todo.pop()
        if node[0] == "Symbol":
            names.add(node[1])
        elif node[0] == "Matrix":
            todo.extend(node[3:])
        elif node[0] not in ("Integer", "Rational", "Float"):
            todo.extend(node[1:])
    return names


def from_tree(tree, symbols: dict, *, evaluate: bool = True):
    """Rebuild a validated tree with sympy, mapping symbol names through ``symbols``.

    ``symbols`` maps each allowed name to the sympy Symbol to use (the reference's own, so
    that assumptions match); a name outside it raises TreeError listing the allowed names.
    With ``evaluate=False`` nothing is simplified or multiplied out while building, which
    keeps huge powers such as ``10**10**10`` from being computed.
    """
    import sympy as sp

    validate(tree)
    unknown = symbol_names(tree) - set(symbols)
    if unknown:
        allowed = ", ".join(sorted(symbols)) or "none"
        raise TreeError(f"unknown symbol(s) {', '.join(sorted(unknown))}; this answer may use {allowed}")
    leaves = {"pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo, "-oo": -sp.oo,
              "zoo": sp.zoo, "nan": sp.nan}

    def build(node):
        head, args = node[0], node[1:]
        if head == "Symbol":
            return symbols[args[0]]
        if head == "Integer":
            return sp.Integer(int(args[0]))
        if head == "Rational":
            return sp.Rational(int(args[0]), int(args[1]))
        if head == "Float":  # read as the decimal the student wrote: 0.1 means 1/10
            return sp.Float(args[0], 50)
        if head in leaves:
            return leaves[head]
        if head == "Tuple":
            return sp.Tuple(*(build(a) for a in args))
        if head == "Matrix":
            rows, cols = args[0], args[1]
            return sp.ImmutableMatrix(rows, cols, [build(a) for a in args[2:]])
        parts = [build(a) for a in args]
        if head in ("Add", "Mul", "Pow"):
            return getattr(sp, head)(*parts, evaluate=evaluate)
        return getattr(sp, head)(*parts, evaluate=evaluate)

    return build(tree)
