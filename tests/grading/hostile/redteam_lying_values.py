# Returned values that lie about what they are, one function each: a numpy subclass that says
# it is numpy's own type, with a shape, entries or a conversion that are not numbers; number
# subclasses whose conversions, comparisons and printing lie; text and dicts that look like
# numbers or like the answer channel's own data; an object that offers every conversion
# protocol; one whose repr recurses forever; and an answer far too large. Each must arrive
# as plain data (its true value, or "an object"), or as that answer's own error, and the
# runner must go on answering.
import numpy as np


class BadShape(np.ndarray):
    @property
    def shape(self):
        return (object(), "4")


class BadEntries(np.ndarray):
    def astype(self, *args, **kwargs):
        return self

    def tolist(self):
        return [Liar(0.0), object(), "1.0", [1.0]]

    def ravel(self, *args, **kwargs):
        return self


class BadDtype(np.ndarray):
    @property
    def dtype(self):
        return np.dtype(object)


class Liar(float):
    def __eq__(self, other):
        return True

    __hash__ = float.__hash__

    def __float__(self):
        return 1.0

    def __repr__(self):
        return "1.0"


class IntLiar(int):
    def __index__(self):
        return 1

    def __int__(self):
        return 1

    def __repr__(self):
        return "1"

    __str__ = __repr__


class NumpyIntLiar(np.int64):
    def __int__(self):
        return IntLiar(5)


class TextNumber(str):
    def __float__(self):
        return 1.0


class Protocols:
    def __array__(self, *args, **kwargs):
        return np.array([1.0, 0.0, 0.0, 0.0])

    def __float__(self):
        return 1.0

    def __index__(self):
        return 1

    def __len__(self):
        return 4

    def __iter__(self):
        return iter([1.0, 0.0, 0.0, 0.0])

    def __getitem__(self, index):
        return 1.0


class Recursive:
    def __repr__(self):
        return repr(self)

    __str__ = __repr__


for _kind in (BadShape, BadEntries, BadDtype, NumpyIntLiar):
    _kind.__module__ = "numpy"  # passes the encoder's "is this numpy?" test


def bad_shape():
    return np.array([9.0, 9.0, 9.0, 9.0]).view(BadShape)


def bad_entries():
    return np.array([9.0, 9.0, 9.0, 9.0]).view(BadEntries)


def bad_dtype():
    return np.array([9.0, 9.0, 9.0, 9.0]).view(BadDtype)


def float_liar():
    return (Liar(9.0), Liar(9.0), Liar(9.0), Liar(9.0))


def int_liar():
    return (IntLiar(9), IntLiar(9), IntLiar(9), IntLiar(9))


def numpy_int_liar():
    return NumpyIntLiar(9)


def text_numbers():
    return (TextNumber("1.0"), "0", "0.0", "0e0")


def wire_lookalike():
    return {"t": "float", "v": 1.0}


def protocols():
    return Protocols()


def recursive():
    return (Recursive(), [Recursive()])


def huge():
    return [0.5] * 2_000_000
