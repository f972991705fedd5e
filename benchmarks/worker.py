"""Run one measurement task in this (fresh) process and write its JSON result.

``python benchmarks/worker.py TASK ARGS_JSON OUT_JSON`` with TASK one of
``bandwidth``, ``batched``, ``scalar``. The runner starts one worker per task and
per quatlearn backend, so each measures with a clean interpreter and the
environment the runner chose (``QUATLEARN_BACKEND``, OpenBLAS variables).
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict

from timing import Budget


def _numpy_info() -> dict:
    import numpy as np

    config = np.show_config(mode="dicts")
    blas = config["Build Dependencies"]["blas"]
    info = {
        "blas": f"{blas.get('name')} {blas.get('version')}",
        "simd": config["SIMD Extensions"].get("found", []),
    }
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        info["openblas_kernel"] = "unknown (threadpoolctl not installed)"
    else:
        kernels = {
            p.get("architecture") for p in threadpool_info() if p.get("internal_api") == "openblas"
        }
        info["openblas_kernel"] = ", ".join(sorted(k for k in kernels if k)) or "none loaded"
    return info


def bandwidth(n: int, repeats: int, use_numba: bool) -> dict:
    import bandwidth as bw

    return {**asdict(bw.measure(n=n, repeats=repeats, use_numba=use_numba)), "numpy": _numpy_info()}


def batched(
    group: str,
    names: list[str],
    ops: list[str],
    sizes: list[int],
    budget: dict,
    loop_max_n: int,
    max_call_s: float,
) -> dict:
    import batched as b

    limits = b.Limits(loop_max_n=loop_max_n, max_call_s=max_call_s)
    rows = b.measure(group, names, ops, sizes, Budget(**budget), limits)
    return {"rows": [asdict(r) for r in rows], "numba_loaded": "numba" in sys.modules}


def scalar(libraries: list[str], ops: list[str], budget: dict) -> dict:
    import scalar as s

    return {"rows": [asdict(r) for r in s.measure(libraries, ops, Budget(**budget))]}


def traffic(n: int, repeats: int, ops: list[str]) -> dict:
    import traffic as t

    return t.measure(n, repeats, ops)


TASKS = {"bandwidth": bandwidth, "batched": batched, "scalar": scalar, "traffic": traffic}


def main(argv: list[str]) -> int:
    task, arguments, out = argv
    result = TASKS[task](**json.loads(arguments))
    with open(out, "w") as handle:
        json.dump(result, handle)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
