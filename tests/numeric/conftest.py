"""The C header's public functions compiled into a shared library, called through ctypes."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest


#: public functions of quatlearn.h: (parameters, return type); arrays are double pointers
C_FUNCTIONS = {
    "norm": (["const double *q"], "double"),
    "rotate": (["const double *q", "const double *v", "double *out"], "void"),
    "to_matrix": (["const double *q", "double *out"], "void"),
    "from_axis_angle": (["const double *axis", "double angle", "double *out"], "void"),
    "inverse": (["const double *q", "double *out"], "int"),
    "normalize": (["const double *q", "double *out"], "int"),
    "from_matrix": (["const double *m", "double *out"], "int"),
    "to_rpy": (["const double *q", "double *out"], "void"),
}


class CHeader:
    """``header.call("normalize", q)`` → ``(status, out)``: the C function on NumPy arrays."""

    def __init__(self, library: ctypes.CDLL):
        self.library = library

    def call(self, name: str, *arguments, out_size: int | None = None):
        parameters, returns = C_FUNCTIONS[name]
        function = getattr(self.library, f"export_{name}")
        function.restype = {"double": ctypes.c_double, "int": ctypes.c_int, "void": None}[returns]
        arrays, pointers = [], []  # arrays: kept alive until the call returns
        for parameter, argument in zip(parameters, arguments):
            if "*" in parameter:
                arrays.append(np.ascontiguousarray(argument, dtype=float).ravel())
                pointers.append(arrays[-1].ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
            else:
                pointers.append(ctypes.c_double(argument))
        out = np.full(out_size, 7.0) if out_size else None
        if out is not None:
            pointers.append(out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        status = function(*pointers)
        return status, out


def _exports() -> str:
    lines = ['#include "quatlearn.h"']
    for name, (parameters, returns) in C_FUNCTIONS.items():
        arguments = ", ".join(p.split()[-1].lstrip("*") for p in parameters)
        body = f"ql_{name}({arguments});"
        lines.append(f"{returns} export_{name}({', '.join(parameters)}) "
                     f"{{ {'' if returns == 'void' else 'return '}{body} }}")
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="session")
def c_header(c_library) -> CHeader:
    return CHeader(c_library("quatlearn_numeric_test", _exports()))
