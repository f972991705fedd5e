"""The data that crosses the sandbox boundary: arguments in, answers out, as plain JSON.

Each value is a small JSON object tagged with ``"t"``::

    {"t": "float", "v": 0.5}            {"t": "float", "v": "nan"}    (also "inf", "-inf")
    {"t": "int", "v": "3"}              {"t": "bool", "v": true}      {"t": "none"}
    {"t": "tuple", "v": [...]}          {"t": "list", "v": [...]}     {"t": "str", "v": "..."}
    {"t": "ndarray", "shape": [2, 4], "dtype": "float64", "v": [flat values]}
    {"t": "expr", "v": <exprtree>}      {"t": "other", "type": "mymodule.Thing"}
    {"t": "object", "type": "quatlearn.msgs.Quaternion", "fields": {"x": {...}, ...}}
    {"t": "msg", "type": "geometry_msgs/Pose", "v": {...}}     (an argument: a ROS message)

``encode`` runs in the child on whatever the student returned and never raises for a strange
object (it reports ``other``); ``decode`` runs in the trusted parent, checks every tag and
size, and turns the value back into Python numbers, tuples and numpy arrays. Nothing here is
pickle or eval. Standard library only, plus numpy/sympy where the value already uses them.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import sys
import traceback

try:
    from . import exprtree
except ImportError:  # loaded by path inside the sandboxed child
    import importlib.util

    _spec = importlib.util.spec_from_file_location(
        "_quatlearn_grading_exprtree", os.path.join(os.path.dirname(__file__), "exprtree.py")
    )
    exprtree = importlib.util.module_from_spec(_spec)
    sys.modules[_spec.name] = exprtree
    _spec.loader.exec_module(exprtree)

__all__ = ["MAX_DEPTH", "MAX_ITEMS", "WireError", "answer", "decode", "decode_arg", "describe_error", "describe_syntax_error",
           "encode", "encode_arg"]

MAX_ITEMS = 1_000_000
#: the deepest nesting of sequences and objects an answer may have (a batch of quaternions is 2)
MAX_DEPTH = 32
MAX_STR = 10_000
_INT = re.compile(r"-?[0-9]{1,400}")


class WireError(ValueError):
    """A value from the child that breaks the format (the parent rejects the answer)."""


def _number(value: float) -> dict:
    if math.isfinite(value):
        return {"t": "float", "v": value}
    return {"t": "float", "v": "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")}


def encode(value, *, expect_expr: bool = False, fields_of: tuple[str, ...] = (), _budget=None, _depth=0):
    """JSON-safe description of ``value`` (child side).

    ``expect_expr`` turns strings into expression trees with the safe text parser;
    ``fields_of`` names module prefixes whose objects are sent field by field (messages).
    """
    budget = _budget if _budget is not None else [MAX_ITEMS]
    budget[0] -= 1
    if budget[0] < 0:
        raise WireError(f"answer has more than {MAX_ITEMS} items")
    if _depth > MAX_DEPTH:
        raise WireError(f"answer nested more than {MAX_DEPTH} levels deep")
    again = lambda item: encode(item, expect_expr=expect_expr, fields_of=fields_of, _budget=budget,
                                _depth=_depth + 1)
    if value is None:
        return {"t": "none"}
    if isinstance(value, bool):
        return {"t": "bool", "v": bool.__bool__(value)}
    if isinstance(value, int):
        text = int.__repr__(value)
        if len(text) > 400:
            return {"t": "float", "v": "inf" if value > 0 else "-inf"}
        return {"t": "int", "v": text}
    if isinstance(value, float):
        return _number(float.__float__(value))
    if isinstance(value, complex):
        return {"t": "complex", "re": _number(value.real), "im": _number(value.imag)}
    if isinstance(value, str):
        if expect_expr:
            try:
                return {"t": "expr", "v": exprtree.from_text(value), "from_text": True}
            except exprtree.TreeError as error:
                return {"t": "str", "v": str.__str__(value)[:MAX_STR], "rejected": str(error)}
        return {"t": "str", "v": str.__str__(value)[:MAX_STR]}
    module = type(value).__module__ or ""
    if module.startswith("sympy"):
        try:
            return {"t": "expr", "v": exprtree.to_tree(value)}
        except exprtree.TreeError as error:
            return {"t": "other", "type": _type_name(value), "why": str(error)}
    if module == "numpy" and "numpy" in sys.modules:
        return _encode_numpy(value, again)
    if isinstance(value, (tuple, list)):
        tag = "tuple" if isinstance(value, tuple) else "list"
        size = tuple.__len__(value) if isinstance(value, tuple) else list.__len__(value)
        if size > budget[0]:  # at once, rather than after a million items
            raise WireError(f"answer has more than {MAX_ITEMS} items")
        items = tuple.__iter__(value) if isinstance(value, tuple) else list.__iter__(value)
        return {"t": tag, "v": [again(item) for item in items]}
    if fields_of and module.startswith(fields_of):
        return _encode_fields(value, again)
    return {"t": "other", "type": _type_name(value)}


def _encode_numpy(value, again):
    """A numpy array or scalar by its real data: read through numpy's own (C) methods, never
    through ones a subclass (which may say it is numpy's, ``__module__ = "numpy"``) overrides."""
    import numpy as np

    if isinstance(value, np.ndarray):
        array = np.ndarray.view(value, np.ndarray)
        if array.size > MAX_ITEMS:
            raise WireError(f"array with more than {MAX_ITEMS} entries")
        if array.dtype.kind in "biuf":
            flat = array.astype(float).ravel().tolist()
            return {"t": "ndarray", "shape": list(array.shape), "dtype": str(array.dtype),
                    "v": [item if math.isfinite(item) else _number(item)["v"] for item in flat]}
        if array.dtype.kind == "O":
            return {"t": "list", "v": [again(item) for item in array.tolist()]}
        return {"t": "other", "type": f"numpy.ndarray of {array.dtype}"}
    if isinstance(value, np.generic):
        item = np.generic.item(value)
        if isinstance(item, (bool, int, float, complex)):
            return again(item)
    return {"t": "other", "type": _type_name(value)}


def _encode_fields(value, again):
    """A message by its fields (dataclasses), or a tf value by its ``x() … w()`` getters."""
    names = getattr(type(value), "__slots__", None) or list(getattr(value, "__dict__", {}))
    fields = {}
    for name in list(names)[:32]:
        if isinstance(name, str) and not name.startswith("_"):
            fields[name] = again(getattr(value, name, None))
    if not fields:
        for name in ("x", "y", "z", "w"):
            getter = getattr(value, name, None)
            if callable(getter):
                fields[name] = again(getter())
    return {"t": "object", "type": _type_name(value), "fields": fields}


def _type_name(value) -> str:
    kind = type(value)
    return f"{kind.__module__}.{kind.__qualname__}"[:120]


# -- arguments: parent -> child ---------------------------------------------------------------


def encode_arg(value):
    """An argument the parent passes to a student function: numbers, tuples, numpy arrays."""
    if isinstance(value, bool):
        return {"t": "bool", "v": value}
    if isinstance(value, (int, float)):
        return _number(float(value)) if isinstance(value, float) else {"t": "int", "v": str(value)}
    if isinstance(value, (tuple, list)):
        return {"t": "tuple" if isinstance(value, tuple) else "list", "v": [encode_arg(v) for v in value]}
    if isinstance(value, str):
        return {"t": "str", "v": value}
    if hasattr(value, "shape") and hasattr(value, "tolist"):
        return {"t": "ndarray", "shape": list(value.shape), "dtype": str(value.dtype),
                "v": [float(v) for v in value.ravel().tolist()]}
    if dataclasses.is_dataclass(value) and isinstance(getattr(value, "_type", None), str):
        return {"t": "msg", "type": value._type, "v": dataclasses.asdict(value)}
    raise TypeError(f"cannot pass a {type(value).__name__} to a submission")


def decode_arg(data):
    """Child side: rebuild an argument (numpy is imported only for array arguments)."""
    tag = data["t"]
    if tag == "ndarray":
        import numpy as np

        return np.array([_float(v) for v in data["v"]], dtype=float).reshape(data["shape"])
    if tag in ("tuple", "list"):
        items = [decode_arg(v) for v in data["v"]]
        return tuple(items) if tag == "tuple" else items
    if tag == "float":
        return _float(data["v"])
    if tag == "int":
        return int(data["v"])
    if tag == "bool":
        return bool(data["v"])
    if tag == "str":
        return str(data["v"])
    if tag == "msg":  # a geometry_msgs message, rebuilt by quatlearn.msgs in the child
        from quatlearn import msgs

        return msgs.from_dict(data["type"], data["v"])
    return None


# -- answering a request (the child; also quatlearn.grading.inprocess for trusted code) ---------


def answer(module, request: dict, *, path: str, fields_of: tuple[str, ...] = ()) -> list[dict]:
    """The results of one request (in its JSON form, ``run.Request.to_json``) from the loaded
    submission ``module``: one ``{"value": ...}`` or ``{"error": ...}`` per case. ``path`` is
    the file the submission was compiled from (error lines are looked up there)."""
    name = request["answer"]
    if not hasattr(module, name):
        return [{"error": {"type": "Missing", "message": f"{name} is not defined"}}] * max(
            1, len(request.get("cases", ())))
    target = getattr(module, name)
    expect_expr = request.get("expect") == "expr"
    if request["kind"] == "value":
        return [_result(lambda: target, expect_expr, path, fields_of)]
    return [_result(lambda args=args: target(*[decode_arg(a) for a in args]), expect_expr, path, fields_of)
            for args in request["cases"]]


def _result(produce, expect_expr: bool, path: str, fields_of: tuple[str, ...]) -> dict:
    try:
        value = produce()
    except BaseException as error:  # noqa: BLE001 — everything the submission raised
        return {"error": describe_error(error, path)}
    try:
        return {"value": encode(value, expect_expr=expect_expr, fields_of=fields_of)}
    except BaseException as error:  # noqa: BLE001 — a hostile object while reading it
        return {"error": {"type": "BadValue", "message": f"could not read the returned value: {_text(error)}"}}


def describe_error(error: BaseException, path: str) -> dict:
    """An exception raised by the submission as data: its type, message, and the last line
    of ``path`` in its traceback. Never raises, whatever the exception's class does (a
    ``__str__`` that raises, recurses or returns a non-str, a metaclass with a strange
    ``__name__``): the class name is read from the type itself, not through its attributes,
    and a class the submission defined is named with its module (``submission.MemoryError``)
    so that it cannot pass for one of Python's own or the grader's."""
    try:
        kind = type(error)
        line = None
        tb = BaseException.__dict__["__traceback__"].__get__(error)
        for frame, lineno in traceback.walk_tb(tb):
            if frame.f_code.co_filename == path:
                line = lineno
        info = {"type": _class_name(kind), "message": _text(error), "line": line}
        if issubclass(kind, SystemExit):
            code = BaseException.__dict__["args"].__get__(error)
            code = code[0] if len(code) == 1 else (code or None)
            info["message"] = f"sys.exit({_text(code) if code is not None else ''})"
        return info
    except BaseException:  # noqa: BLE001 — a hostile exception object; still the student's error
        return {"type": "Exception", "message": "<an exception that could not be described>", "line": None}


_HEAPTYPE = 1 << 9  # Py_TPFLAGS_HEAPTYPE: a class made by a class statement, not built in


def _class_name(kind: type) -> str:
    """``ValueError`` for Python's own exceptions, ``module.Name`` for any other class (its
    ``__module__`` may be forged to "builtins", and is then shown as ``submission``)."""
    name = type.__dict__["__name__"].__get__(kind)
    if type.__dict__["__flags__"].__get__(kind) & _HEAPTYPE:
        module = type.__dict__["__module__"].__get__(kind)
        if not isinstance(module, str) or type(module) is not str or module in ("builtins", ""):
            module = "submission"
        name = f"{str.__getitem__(module, slice(0, 40))}.{name}"
    return "".join(c if c.isprintable() else "?" for c in name[:80])


def describe_syntax_error(error: SyntaxError) -> dict:
    """A submission that does not compile, as data."""
    return {"type": type(error).__name__, "message": str(error.msg), "line": error.lineno,
            "offset": error.offset, "text": (error.text or "").rstrip("\n")[:200]}


def _text(value) -> str:
    """``str(value)``, at most 500 characters, as a plain str; "<unprintable>" if that fails
    (a ``__str__`` that raises, recurses, or returns something that is not a str)."""
    try:
        text = str(value)
        if type(text) is not str:
            text = str.__str__(text)
        return str.__getitem__(text, slice(0, 500))
    except BaseException:  # noqa: BLE001
        return "<unprintable>"


# -- answers: child -> parent -----------------------------------------------------------------


def _float(value) -> float:
    if isinstance(value, bool):
        raise WireError("bool where a number was expected")
    if isinstance(value, (int, float)):
        try:
            return float(value)
        except OverflowError:  # a JSON integer of hundreds of digits
            return math.inf if value > 0 else -math.inf
    if type(value) is str and value in ("nan", "inf", "-inf"):
        return float(value)
    raise WireError("malformed number")


class Other:
    """An answer the child could not express as data (a custom object, a function...)."""

    def __init__(self, type_name: str, why: str = ""):
        self.type_name, self.why = type_name, why

    def __repr__(self) -> str:
        return f"<{self.type_name} object>"


class Expr:
    """A symbolic answer: a validated expression tree (not yet rebuilt with sympy)."""

    def __init__(self, tree: list, from_text: bool = False):
        exprtree.validate(tree)
        self.tree, self.from_text = tree, from_text


class RejectedText(str):
    """A text answer the safe parser refused; ``reason`` says why."""

    reason = ""


class Message:
    """An object sent field by field (e.g. a geometry_msgs message)."""

    def __init__(self, type_name: str, fields: dict):
        self.type_name, self.fields = type_name, fields

    def __repr__(self) -> str:
        return f"{self.type_name}({', '.join(f'{k}={v!r}' for k, v in self.fields.items())})"


def decode(data, _budget=None, _depth=0):
    """Parent side: a checked Python value (numbers, tuples, lists, numpy arrays, Expr, ...),
    at most MAX_ITEMS items and MAX_DEPTH levels (so that nothing recursing over it later,
    a message showing it, can run out of stack)."""
    budget = _budget if _budget is not None else [MAX_ITEMS]
    budget[0] -= 1
    if budget[0] < 0:
        raise WireError("answer too large")
    if _depth > MAX_DEPTH:
        raise WireError(f"answer nested more than {MAX_DEPTH} levels deep")
    if not isinstance(data, dict) or not isinstance(data.get("t"), str):
        raise WireError("malformed answer")
    tag = data["t"]
    if tag == "none":
        return None
    if tag == "bool":
        if not isinstance(data.get("v"), bool):
            raise WireError("malformed bool")
        return data["v"]
    if tag == "int":
        text = data.get("v")
        if not isinstance(text, str) or not _INT.fullmatch(text):
            raise WireError("malformed int")
        return int(text)
    if tag == "float":
        return _float(data.get("v"))
    if tag == "complex":
        parts = [decode(data.get(key), budget, _depth + 1) for key in ("re", "im")]
        if not all(type(part) is float for part in parts):
            raise WireError("malformed complex number")
        return complex(*parts)
    if tag == "str":
        text = data.get("v")
        if not isinstance(text, str):
            raise WireError("malformed str")
        if "rejected" in data:
            rejected = RejectedText(text[:MAX_STR])
            reason = data["rejected"]
            rejected.reason = reason[:500] if isinstance(reason, str) else "not an expression"
            return rejected
        return text[:MAX_STR]
    if tag in ("tuple", "list"):
        items = data.get("v")
        if not isinstance(items, list):
            raise WireError("malformed sequence")
        values = [decode(item, budget, _depth + 1) for item in items]
        return tuple(values) if tag == "tuple" else values
    if tag == "ndarray":
        import numpy as np

        shape, values = data.get("shape"), data.get("v")
        if not (isinstance(shape, list) and all(type(n) is int and n >= 0 for n in shape)):
            raise WireError("malformed array shape")
        if not isinstance(values, list) or len(values) != math.prod(shape) or len(values) > MAX_ITEMS:
            raise WireError("array data does not match its shape")
        budget[0] -= len(values)
        return np.array([_float(v) for v in values], dtype=float).reshape(shape)
    if tag == "expr":
        try:
            return Expr(data.get("v"), bool(data.get("from_text")))
        except exprtree.TreeError as error:
            raise WireError(f"bad expression: {error}") from None
    if tag == "object":
        fields = data.get("fields")
        if not isinstance(fields, dict) or len(fields) > 32:
            raise WireError("malformed object")
        fields = {_label(k, 40): decode(v, budget, _depth + 1) for k, v in fields.items()}
        return Message(_label(data.get("type"), 120), fields)
    if tag == "other":
        return Other(_label(data.get("type", "?"), 120), _label(data.get("why", ""), 300))
    raise WireError(f"unknown answer tag {tag[:20]!r}")


def _label(value, cap: int) -> str:
    """A name or reason from the child: a str (anything else is "?"), capped, one line."""
    if not isinstance(value, str):
        return "?"
    return "".join(c if c.isprintable() else "?" for c in value[:cap])
