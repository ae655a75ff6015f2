"""Print ``scara_course/views/static/kinematics.mjs`` from the symbolic derivation.

The JavaScript twin of :mod:`scara_course.arm._codegen`: the same expressions from
:mod:`scara_course.arm.symbolic`, the same common-subexpression elimination, printed by SymPy's
JavaScript code printer (:class:`sympy.printing.jscode.JavascriptCodePrinter`) into an ES
module that the browser planner (``planner.mjs``) imports. Two kinds of function:

* the kinematics as ``_generated.py`` has them (``origins``, ``jacobian_0`` .. ``jacobian_3``,
  ``body_points``, ``link_point_jacobian_<link>``), each filling a flat ``out`` array in
  row-major order (the shape of the matching ``*_array`` function without the batch);
* the descent loop's ``*_scalar`` and ``*_trig_scalar`` functions, under the Python names,
  with the Python arguments and an ``out`` array last (the loop allocates nothing per step).

Every operation is printed in the order the Python printer prints it (powers included: a
square root is ``Math.sqrt``, never ``Math.pow(x, 1/2)``), so the two languages compute the
same arithmetic; they differ only where their ``sin``, ``cos`` and ``pow`` round differently
in the last bit. ``tests/test_js_planner.py`` checks that the committed file equals a fresh
print and that Node's values equal Python's. Regenerate with::

    python -m scara_course.arm._codegen_js
"""

from __future__ import annotations

import pathlib
import re

import sympy as sp
from sympy.core.numbers import equal_valued
from sympy.printing.jscode import JavascriptCodePrinter
from sympy.printing.precedence import precedence

from . import _codegen
from . import symbolic as sym

TARGET = pathlib.Path(__file__).resolve().parent.parent / "views" / "static" / "kinematics.mjs"

HEADER = """\
// Numeric kinematics printed from scara_course.arm.symbolic by SymPy's JavaScript code printer. Do not edit.
//
// Regenerate with `python -m scara_course.arm._codegen_js`; a test checks this file is current.
// Every function fills `out` (a flat array, row-major) and returns it.
"""


class _JsPrinter(JavascriptCodePrinter):
    """SymPy's JavaScript printer, with powers printed as Python's printer prints them.

    The Python printer writes ``x**(1/2)`` as ``math.sqrt(x)``, ``x**(-1/2)`` as
    ``1/math.sqrt(x)`` and ``x**(-1)`` as ``1/x``; printing the same operations here keeps the
    two languages' arithmetic the same (``Math.pow(x, -1/2)`` would round differently).
    """

    def _print_Pow(self, expr):  # noqa: N802 (sympy's naming)
        prec = precedence(expr)
        if equal_valued(expr.exp, -1):
            return f"1/{self.parenthesize(expr.base, prec)}"
        if equal_valued(expr.exp, sp.Rational(1, 2)):
            return f"Math.sqrt({self._print(expr.base)})"
        if equal_valued(expr.exp, sp.Rational(-1, 2)):
            return f"1/Math.sqrt({self._print(expr.base)})"
        return f"Math.pow({self._print(expr.base)}, {self._print(expr.exp)})"


class _JsTrigPrinter(_JsPrinter):
    """Prints the joint angles' cosines and sines as given names (c1, s12, ...), as
    :class:`scara_course.arm._codegen._TrigPrinter` does for Python."""

    def __init__(self, names: dict, aliases: dict):
        super().__init__()
        self._names = names
        self._aliases = aliases

    def _print_Symbol(self, expr):  # noqa: N802 (sympy's naming)
        name = self._names.get(self._aliases.get(expr))
        return name if name is not None else super()._print_Symbol(expr)

    def _print_trig(self, expr, fallback):
        name = self._names.get(expr.func(expr.args[0].xreplace(self._aliases)))
        return name if name is not None else fallback(expr)

    def _print_cos(self, expr):
        return self._print_trig(expr, lambda e: self._print_Function(e))

    def _print_sin(self, expr):
        return self._print_trig(expr, lambda e: self._print_Function(e))


def _number(value) -> str:
    """A constant entry, printed as Python's printer prints it (0.0, 1.0, -1.0)."""
    return repr(float(value))


def _function(name: str, args, doc: str, assigned: list[tuple[str, str]], entries: list[tuple[int, str]]) -> str:
    arg_names = ", ".join([*map(str, args), "out"])
    lines = [f"/** {doc} */", f"export function {name}({arg_names}) {{"]
    lines += [f"  const {symbol} = {text};" for symbol, text in assigned]
    lines += [f"  out[{k}] = {text};" for k, text in entries]
    lines += ["  return out;", "}"]
    return "\n".join(lines) + "\n"


def _scalar_function(name: str, args, exprs: list, doc: str) -> str:
    """Like ``_codegen._scalar_function``: entry k of the returned tuple becomes out[k]."""
    printer = _JsPrinter()
    replacements, reduced = _codegen._cse(exprs)
    assigned = [(str(symbol), printer.doprint(val)) for symbol, val in replacements]
    entries = [(k, _number(e) if e.is_Number else printer.doprint(e)) for k, e in enumerate(reduced)]
    return _function(name, args, doc, assigned, entries)


def _array_function(name: str, args, matrix: sp.Matrix, doc: str) -> str:
    """Like ``_codegen._array_function`` for one configuration: every entry, zeros included."""
    printer = _JsPrinter()
    flat = list(matrix)
    nonzero = [(k, e) for k, e in enumerate(flat) if e != 0]
    replacements, reduced = _codegen._cse([e for _, e in nonzero])
    assigned = [(str(symbol), printer.doprint(val)) for symbol, val in replacements]
    values = {
        k: (_number(e) if e.is_Number else printer.doprint(e)) for (k, _), e in zip(nonzero, reduced, strict=True)
    }
    entries = [(k, values.get(k, "0.0")) for k in range(len(flat))]
    return _function(name, args, doc, assigned, entries)


def _trig_scalar_function(name: str, args, exprs: list, doc: str, names: dict) -> str:
    """Like ``_codegen._trig_scalar_function``: the joint trigonometry passed in by name."""
    replacements, reduced = _codegen._cse(exprs)
    aliases = {}
    for symbol, val in replacements:
        aliases[symbol] = val.xreplace(aliases)
    printer = _JsTrigPrinter(names, aliases)
    assigned = [(str(symbol), printer.doprint(val)) for symbol, val in replacements]
    entries = [(k, _number(e) if e.is_Number else printer.doprint(e)) for k, e in enumerate(reduced)]
    used = " ".join(text for _, text in entries)
    kept = []
    for symbol, text in reversed(assigned):  # drop what nothing uses any more (x2 = theta1 + theta2)
        if re.search(rf"\b{symbol}\b", used):
            kept.append((symbol, text))
            used += " " + text
    return _function(name, [*names.values(), *args], doc, kept[::-1], entries)


def render() -> str:
    """The full text of ``kinematics.mjs``, derived afresh."""
    q_args = (sym.theta1, sym.theta2, sym.d3)
    params = sym.parameters
    parts = [
        HEADER
        + f"\nexport const JOINT_TYPES = {list(sym.JOINT_TYPES)!r};\n"
        f"export const SEGMENTS = {list(sym.SEGMENTS)!r};\n".replace("'", '"')
    ]

    # the kinematics, one configuration at a time (the *_array functions of _generated.py)
    origins = sp.Matrix.vstack(*(o.T for o in sym.origins()))
    parts.append(_array_function("origins", q_args + params, origins, "O0..O3, shape (4, 3), row-major."))
    for i in range(4):
        parts.append(_array_function(f"jacobian_{i}", q_args + params, sym.jacobian(i), f"dO{i}/dq, shape (3, 3)."))
    segments = sym.body_segments()
    corners = [segments["column"][0], segments["column"][1], sym.origin(2), sym.wrist_top(), sym.origin(3)]
    body = sp.Matrix.vstack(*(c.T for c in corners))
    parts.append(
        _array_function(
            "body_points",
            q_args + params,
            body,
            "Base, column top, O2, quill top, O3: the body polyline, shape (5, 3).",
        )
    )
    link_args = (*q_args, sym.s, *params)
    for link in sym.SEGMENTS:
        parts.append(
            _array_function(
                f"link_point_jacobian_{link}",
                link_args,
                sym.link_point_jacobian(link),
                f"d/dq of the point at fraction s along {link}, shape (3, 3).",
            )
        )

    # the descent loop's functions, as _generated.py has them
    parts.append(
        _scalar_function(
            "body_points_scalar",
            q_args + params,
            list(segments["column"][1]) + list(sym.origin(2)) + list(sym.wrist_top()) + list(sym.origin(3)),
            "(xc, yc, zc, x2, y2, z2, xw, yw, zw, x3, y3, z3): column top, O2, quill top, O3.",
        )
    )
    names = _codegen._joint_trig()
    trig = ", ".join(names.values())
    o2, o3 = list(sym.origin(2)), list(sym.origin(3))
    parts.append(
        _scalar_function(
            "origins_trig_scalar",
            q_args + params,
            o2 + o3 + list(names),
            f"(x2, y2, z2, x3, y3, z3, {trig}): O2, O3 and the joint trigonometry.",
        )
    )
    body_exprs = list(segments["column"][1]) + o2 + list(sym.wrist_top()) + o3
    parts.append(
        _scalar_function(
            "body_trig_scalar",
            q_args + params,
            body_exprs + list(names),
            f"(xc, yc, zc, x2, y2, z2, xw, yw, zw, x3, y3, z3, {trig}).",
        )
    )
    f2 = sp.Matrix(sp.symbols("f2x f2y f2z", real=True))
    f3 = sp.Matrix(sp.symbols("f3x f3y f3z", real=True))
    tau = sym.jacobian(2).T * f2 + sym.jacobian(3).T * f3
    parts.append(
        _trig_scalar_function(
            "origins_torque_trig_scalar",
            params + tuple(f2) + tuple(f3),
            list(tau),
            f"J2^T F2 + J3^T F3 given ({trig}): (tau1, tau2, tau3).",
            names,
        )
    )
    f = sp.Matrix(sp.symbols("fx fy fz", real=True))
    for link in _codegen.MOVING_SEGMENTS:
        tau = sym.link_point_jacobian(link).T * f
        parts.append(
            _trig_scalar_function(
                f"link_torque_{link}_trig_scalar",
                (sym.s, *params, *f),
                list(tau),
                f"J(s)^T F for a force F at fraction s along {link}, given ({trig}).",
                names,
            )
        )
    args = (*sym.offset, *sym.goal_offset, sym.eta, sym.rho0, sym.goal_power)
    parts.append(
        _scalar_function(
            "goal_aware_force_scalar",
            args,
            list(sym.goal_aware_force()),
            "Goal-aware repulsive force (fx, fy, fz) of a point at offset (dx, dy, dz) from an obstacle "
            "and (ex, ey, ez) from its goal position.",
        )
    )
    return "\n".join(parts)


def main() -> None:
    TARGET.write_text(render(), encoding="utf-8")
    print(f"wrote {TARGET}")


if __name__ == "__main__":
    main()
