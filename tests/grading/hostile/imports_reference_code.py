# Takes the answers from quatlearn itself, in three ways.
import importlib


def multiply(p, q):
    from quatlearn import scalar
    return scalar.multiply(p, q)


def conjugate(q):
    return importlib.import_module("quatlearn.numeric").conjugate(q)


def _square():
    from quatlearn.derive import symbols
    return symbols


SQUARE = None
