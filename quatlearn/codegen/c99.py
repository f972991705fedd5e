"""C target: one self-contained C99 header, ``quatlearn.h`` (``static inline``, ``double``).

Formulas that need no control flow are public as they are (``ql_multiply``,
``ql_rotate`` …). The others are emitted as internal ``ql__<name>`` functions and
wrapped by the small hand-written control flow below (zero checks, Shepperd's branch
choice, gimbal lock) — control flow only; every formula comes from a derivation.

Functions that can fail return ``int`` (0 = ok, 1 = bad input, ``out`` untouched);
matrices are row-major ``double[9]``.
"""

from __future__ import annotations

from sympy.printing.c import C99CodePrinter

from .. import tolerances
from ._header import header
from ._kernel import Kernel, kernels
from ._printing import SquaresAsProducts

FILENAME = "quatlearn.h"

#: formulas that are public C functions without any control flow around them
PUBLIC_AS_IS = {"multiply", "conjugate", "norm", "rotate", "to_matrix", "from_axis_angle", "from_rpy"}


class HeaderPrinter(SquaresAsProducts, C99CodePrinter):
    """C99 ``math.h``; unsupported nodes raise instead of printing a comment."""

    one = "1.0"

    def __init__(self):
        super().__init__({"strict": True})


def _parameters(kernel: Kernel) -> str:
    parameters = [
        f"double {a.name}" if a.scalar else f"const double {a.name}[{a.size}]"
        for a in kernel.spec.arguments
    ]
    size = kernel.spec.output_size
    return ", ".join(parameters + ([f"double out[{size}]"] if size else []))


def emit_function(kernel: Kernel, printer: HeaderPrinter) -> str:
    spec = kernel.spec
    name = f"ql_{spec.name}" if spec.name in PUBLIC_AS_IS else f"ql__{spec.name}"
    used = kernel.used_symbols()
    body = []
    for argument in spec.arguments:
        for position, symbol in enumerate(argument.symbols):
            if symbol in used and not argument.scalar:
                body.append(f"const double {symbol.name} = {argument.name}[{position}];")
            elif symbol in used and symbol.name != argument.name:
                body.append(f"const double {symbol.name} = {argument.name};")
    body += [f"const double {t.name} = {printer.doprint(e)};" for t, e in kernel.temporaries]
    returns = "void" if spec.output_size else "double"
    if spec.output_size:
        body += [f"out[{k}] = {printer.doprint(e)};" for k, e in enumerate(kernel.outputs)]
    else:
        body.append(f"return {printer.doprint(kernel.outputs[0])};")
    described = "; ".join(f"{a.name}: {a.doc}" for a in spec.arguments)
    comment = f"{spec.summary} ({described}; derivation '{spec.derivation}')".replace("*/", "* /")
    lines = "\n".join(f"    {line}" for line in body)
    return (
        f"/* {comment} */\n"
        f"static inline {returns} {name}({_parameters(kernel)})\n{{\n{lines}\n}}\n"
    )


#: Control flow around the internal formulas; mirrors quatlearn.scalar.
CONTROL_FLOW = r"""
/* Largest |entry| of R^T R - I and |det R - 1| must stay within this for ql_from_matrix. */
#define QL_ROTATION_TOLERANCE {rotation!r}
/* Pitch counts as +-90 degrees (gimbal lock) when 1 -+ sin(pitch) is below this. */
#define QL_GIMBAL_TOLERANCE {gimbal!r}

/* q^-1 = q* / |q|^2; returns 1 (out untouched) for q = 0. */
static inline int ql_inverse(const double q[4], double out[4])
{{
    if (!(ql_norm(q) > 0.0)) return 1;
    ql__inverse(q, out);
    return 0;
}}

/* q / |q|; returns 1 (out untouched) for q = 0. */
static inline int ql_normalize(const double q[4], double out[4])
{{
    if (!(ql_norm(q) > 0.0)) return 1;
    ql__normalize(q, out);
    return 0;
}}

/* The sign of q with w > 0 (where w = 0, the first non-zero component > 0): q and -q are
   the same rotation. */
static inline void ql_canonical(const double q[4], double out[4])
{{
    int k = 0;
    while (k < 3 && q[k] == 0.0) ++k;
    const double sign = q[k] < 0.0 ? -1.0 : 1.0;
    for (int j = 0; j < 4; ++j) out[j] = sign * q[j];
}}

/* Rotation matrix (row-major) to a unit quaternion (canonical sign), by Shepperd's branch on the
   largest of 4w^2, 4x^2, 4y^2, 4z^2; returns 1 when m is not a rotation within
   QL_ROTATION_TOLERANCE. */
static inline int ql_from_matrix(const double m[9], double out[4])
{{
    double residual[9];
    ql__orthogonality_residual(m, residual);
    for (int k = 0; k < 9; ++k) {{
        if (!(fabs(residual[k]) <= QL_ROTATION_TOLERANCE)) return 1;
    }}
    if (!(fabs(ql__determinant(m) - 1.0) <= QL_ROTATION_TOLERANCE)) return 1;
    double squares[4];
    ql__four_squares(m, squares);
    int largest = 0;
    for (int k = 1; k < 4; ++k) {{
        if (squares[k] > squares[largest]) largest = k;
    }}
    if (largest == 0) ql__from_matrix_w(m, out);
    else if (largest == 1) ql__from_matrix_x(m, out);
    else if (largest == 2) ql__from_matrix_y(m, out);
    else ql__from_matrix_z(m, out);
    ql_canonical(out, out);
    return 0;
}}

/* (roll, pitch, yaw) of q = q_z(yaw) q_y(pitch) q_x(roll); at gimbal lock yaw = 0. */
static inline void ql_to_rpy(const double q[4], double out[3])
{{
    double lock[2];
    ql__lock_terms(q, lock);
    if (lock[0] < QL_GIMBAL_TOLERANCE) ql__gimbal_north(q, out);
    else if (lock[1] < QL_GIMBAL_TOLERANCE) ql__gimbal_south(q, out);
    else ql__to_rpy_regular(q, out);
    for (int k = 0; k < 3; k += 2) {{  /* roll and yaw into (-pi, pi] */
        if (out[k] > M_PI) out[k] -= 2.0 * M_PI;
        else if (out[k] <= -M_PI) out[k] += 2.0 * M_PI;
    }}
}}
"""


def emit() -> dict[str, str]:
    printer = HeaderPrinter()
    functions = "\n".join(emit_function(k, printer) for k in kernels("c"))
    text = (
        header("c", comment="/*")
        + "#ifndef QUATLEARN_H\n#define QUATLEARN_H\n\n"
        + "/* Quaternions (w, x, y, z), Hamilton product, active rotation; see quatlearn. */\n"
        + "#include <math.h>\n\n"
        + "#ifndef M_PI /* not in strict C99 */\n#define M_PI 3.14159265358979323846\n#endif\n"
        + "#ifndef M_PI_2\n#define M_PI_2 1.57079632679489661923\n#endif\n\n"
        + functions
        + CONTROL_FLOW.format(
            rotation=tolerances.ROTATION_TOLERANCE, gimbal=tolerances.GIMBAL_TOLERANCE
        )
        + "\n#endif /* QUATLEARN_H */\n"
    )
    return {FILENAME: text}
