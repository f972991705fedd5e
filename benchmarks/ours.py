"""quatlearn's batched API as two contenders: writing into ``out=``, and allocating.

The backend is whatever ``QUATLEARN_BACKEND`` selects in this process (the runner
starts one process per backend). With ``out=`` the buffer is allocated once, before
timing, and touched by the warm-up call, so the timed calls move only the bytes
the operation needs.

>>> [c.name for c in contenders("numba")]            # doctest: +SKIP
['quatlearn[numba] out=', 'quatlearn[numba]']
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from cases import Case, Inputs
from peers import Contender

#: op -> (quatlearn function name, inputs it takes, result shape after N)
_SIGNATURES: dict[str, tuple[str, Callable[[Inputs], tuple], tuple[int, ...]]] = {
    "product": ("multiply", lambda d: (d.p, d.q), (4,)),
    "rotate": ("rotate", lambda d: (d.q, d.v), (3,)),
    "to_matrix": ("to_matrix", lambda d: (d.q,), (3, 3)),
    "from_rpy": ("from_rpy", lambda d: (d.roll, d.pitch, d.yaw), (4,)),
    "conjugate": ("conjugate", lambda d: (d.q,), (4,)),
    "normalize": ("normalize", lambda d: (d.q,), (4,)),
}


def _case_factory(ql, op: str, with_out: bool) -> Callable[[Inputs], Case]:
    name, arguments, shape = _SIGNATURES[op]
    function = getattr(ql, name)

    def prepare(d: Inputs) -> Case:
        args = arguments(d)
        if not with_out:
            return Case(lambda: function(*args))
        out = np.empty((d.n, *shape))
        return Case(lambda: function(*args, out=out))

    return prepare


def contenders(backend: str) -> list[Contender]:
    """quatlearn with ``out=`` and allocating (ImportError when quatlearn lacks the API)."""
    import quatlearn as ql

    missing = {
        op: f"quatlearn has no {name}()"
        for op, (name, _, _) in _SIGNATURES.items()
        if not hasattr(ql, name)
    }
    if len(missing) == len(_SIGNATURES):
        raise ImportError("quatlearn has no batched API yet (no multiply, rotate, ...)")
    available = [op for op in _SIGNATURES if op not in missing]
    return [
        Contender(
            f"quatlearn[{backend}]" + (" out=" if with_out else ""),
            {op: _case_factory(ql, op, with_out) for op in available},
            notes=missing,
        )
        for with_out in (True, False)
    ]
