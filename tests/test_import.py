"""``import quatlearn`` stays light: numpy only, no sympy, numba or jupyter until used."""

from __future__ import annotations

import subprocess
import sys


def test_import_quatlearn_loads_neither_sympy_nor_numba():
    code = (
        "import sys, quatlearn, quatlearn.scalar\n"
        "heavy = [m for m in ('sympy', 'numba', 'IPython', 'rich', 'scipy') if m in sys.modules]\n"
        "print(','.join(heavy))"
    )
    printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert printed.stdout.strip() == ""


def test_first_batched_call_loads_numba_but_not_sympy():
    code = (
        "import sys, quatlearn as ql\n"
        "ql.multiply([1, 0, 0, 0], [0, 1, 0, 0])\n"
        "print('numba' in sys.modules, 'sympy' in sys.modules)"
    )
    printed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert printed.stdout.split() == ["True", "False"]
