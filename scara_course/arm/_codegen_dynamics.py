"""Generate :mod:`scara_course.arm._generated_dynamics` from :mod:`scara_course.arm.symbolic_dynamics`.

Same approach as :mod:`scara_course._codegen` (common subexpressions, numpy functions that fill an
output array allocated first, so constant entries broadcast over a batch). A test checks the
committed file equals a fresh rendering. Regenerate with::

    python -m scara_course.arm._codegen_dynamics
"""

from __future__ import annotations

import pathlib

import sympy as sp

from . import symbolic as sym
from . import symbolic_dynamics as dyn
from ._codegen import _ArrayPrinter, _cse

TARGET = pathlib.Path(__file__).with_name("_generated_dynamics.py")

HEADER = '''"""Numeric dynamics generated from :mod:`scara_course.arm.symbolic_dynamics`. Do not edit.

Regenerate with ``python -m scara_course.arm._codegen_dynamics``; a test checks this file is current.
"""
# ruff: noqa
import numpy as np
'''


def _function(name: str, batch_args: tuple, matrix: sp.Matrix, shape: tuple, doc: str) -> str:
    printer = _ArrayPrinter()
    args = (*batch_args, *sym.parameters, *dyn.DYNAMIC_PARAMETERS)
    flat = list(matrix)
    nonzero = [(k, e) for k, e in enumerate(flat) if e != 0]
    replacements, reduced = _cse([e for _, e in nonzero])
    lines = [f"def {name}({', '.join(map(str, args))}):", f'    """{doc}"""']
    lines.append(f"    out = np.zeros(np.broadcast({', '.join(map(str, batch_args))}, 0.0).shape + {shape!r})")
    lines += [f"    {symbol} = {printer.doprint(val)}" for symbol, val in replacements]
    for (k, _), e in zip(nonzero, reduced, strict=True):
        index = divmod(k, shape[1]) if len(shape) == 2 else (k,)
        lines.append(f"    out[..., {', '.join(map(str, index))}] = {printer.doprint(e)}")
    lines.append("    return out")
    return "\n".join(lines) + "\n"


def render() -> str:
    """The text of the generated module."""
    q, qd, qdd = tuple(sym.q), tuple(dyn.qd), tuple(dyn.qdd)
    M, C, g = dyn.mass_matrix(), dyn.coriolis_matrix(), dyn.gravity_vector()
    tau = sp.simplify(M * dyn.qdd + C * dyn.qd + g)
    parts = [
        HEADER,
        f"PARAMETERS = {tuple(map(str, dyn.DYNAMIC_PARAMETERS))!r}\n",
        _function("mass_matrix_array", q, M, (3, 3), "M(q), shape batch + (3, 3)."),
        _function("coriolis_matrix_array", q + qd, C, (3, 3), "C(q, qd), shape batch + (3, 3)."),
        _function("gravity_array", q, g, (3,), "g(q), shape batch + (3,)."),
        _function("inverse_dynamics_array", q + qd + qdd, tau, (3,), "M qdd + C qd + g, shape batch + (3,)."),
    ]
    return "\n\n".join(parts)


def main() -> None:
    TARGET.write_text(render())
    print(f"wrote {TARGET}")


if __name__ == "__main__":
    main()
