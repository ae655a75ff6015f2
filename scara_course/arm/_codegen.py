"""Generate :mod:`scara_course.arm._generated` from the symbolic derivation.

The numeric kinematics are printed from :mod:`scara_course.arm.symbolic` with common-subexpression
elimination, in two flavours:

* ``*_array`` functions use numpy and broadcast over any batch shape (constant entries
  included: the output array is allocated first and every entry assigned into it, which
  avoids lambdify's "constant entries do not broadcast" trap);
* ``*_scalar`` functions use :mod:`math` on plain floats and return tuples; the descent loop
  calls them, and numba can compile them unchanged.

Generating a module (instead of lambdifying at import) keeps ``import scara_course`` free of
SymPy and lets numba cache compiled code. ``tests/test_symbolic.py`` checks that the
committed file equals a fresh rendering. Regenerate with::

    python -m scara_course.arm._codegen
"""

from __future__ import annotations

import pathlib
import re

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import precedence
from sympy.printing.pycode import PythonCodePrinter

from . import symbolic as sym

TARGET = pathlib.Path(__file__).with_name("_generated.py")
MOVING_SEGMENTS = sym.SEGMENTS[1:]  # the column never moves: its Jacobian is zero

HEADER = '''"""Numeric kinematics generated from :mod:`scara_course.arm.symbolic`. Do not edit.

Regenerate with ``python -m scara_course.arm._codegen``; a test checks this file is current.
"""
# ruff: noqa
import math

import numpy as np
'''


class _ScalarPrinter(PythonCodePrinter):
    def _print_Pi(self, expr):  # noqa: N802 (sympy's naming)
        return "math.pi"

    def _print_Pow(self, expr, rational=False):  # noqa: N802 (sympy's naming)
        # a square as a product: CPython's float ** 2 calls libm's pow, which here differs from
        # x * x in the last bit about once in a thousand, while numba computes x * x; printed as a
        # product, both loops round alike (issue 21: compiled and Python paths bit for bit)
        if expr.exp == 2:
            base = self.parenthesize(expr.base, precedence(expr), strict=False)
            return f"{base}*{base}"
        return super()._print_Pow(expr, rational=rational)


class _ArrayPrinter(NumPyPrinter):
    def __init__(self):
        super().__init__({"fully_qualified_modules": True})
        self._module = "np"

    def _module_format(self, fqn, register=True):
        return super()._module_format(fqn, register).replace("numpy.", "np.")


def _cse(exprs):
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    return replacements, reduced


def _scalar_function(name: str, args: tuple, exprs: list, doc: str) -> str:
    printer = _ScalarPrinter()
    replacements, reduced = _cse(exprs)
    lines = [f"def {name}({', '.join(map(str, args))}):", f'    """{doc}"""']
    lines += [f"    {symbol} = {printer.doprint(val)}" for symbol, val in replacements]
    # numbers print as floats so every entry has one type (numba wants homogeneous tuples)
    body = ", ".join(repr(float(e)) if e.is_Number else printer.doprint(e) for e in reduced)
    lines.append(f"    return ({body},)")
    return "\n".join(lines) + "\n"


def _array_function(
    name: str, args: tuple, matrix: sp.Matrix, shape: tuple, doc: str, given: tuple[set, list] = (set(), [])
) -> str:
    """A numpy function filling an output array of shape batch + shape with matrix's entries.

    ``given = (indices, lines)``: the entries at those flat indices are filled by the lines (a call
    of another printed function), printed after the allocation, instead of printed again.
    """
    printer = _ArrayPrinter()
    flat = list(matrix)
    nonzero = [(k, e) for k, e in enumerate(flat) if e != 0 and k not in given[0]]
    replacements, reduced = _cse([e for _, e in nonzero])
    arg_names = ", ".join(map(str, args))
    batch_args = ", ".join(str(a) for a in args if a not in sym.parameters)
    lines = [f"def {name}({arg_names}):", f'    """{doc}"""']
    lines.append(f"    out = np.zeros(np.broadcast({batch_args}, 0.0).shape + {shape!r})")
    lines += [f"    {line}" for line in given[1]]
    lines += [f"    {symbol} = {printer.doprint(val)}" for symbol, val in replacements]
    # a number that fills several entries (the 1s of stacked transforms) is set in one assignment
    places = {}
    for (k, _), e in zip(nonzero, reduced, strict=True):
        if e.is_Number:
            places.setdefault(e, []).append(divmod(k, shape[1]))
    for value, where in places.items():
        if len(where) > 1:
            rows, cols = zip(*where, strict=True)
            lines.append(f"    out[..., {rows}, {cols}] = {printer.doprint(value)}")
    for (k, _), e in zip(nonzero, reduced, strict=True):
        if len(places.get(e, ())) < 2:
            row, col = divmod(k, shape[1])
            lines.append(f"    out[..., {row}, {col}] = {printer.doprint(e)}")
    lines.append("    return out")
    return "\n".join(lines) + "\n"


def kinematics_table() -> list[tuple]:
    """The kinematics both languages print, as (stem, args, matrix, shape, doc with a ``{shape}`` field).

    Origins, the body polyline and each segment's point Jacobian (Python adds the frames; an
    origin's Jacobian is a point Jacobian, :func:`origin_segments`).
    """
    q_args = (sym.theta1, sym.theta2, sym.d3)
    params = sym.parameters
    segments = sym.body_segments()
    corners = [segments["column"][0], segments["column"][1], sym.origin(2), sym.wrist_top(), sym.origin(3)]
    table = [
        ("origins", q_args + params, sp.Matrix.vstack(*(o.T for o in sym.origins())), (4, 3), "O0..O3, shape {shape}."),
        (
            "body_points",
            q_args + params,
            sp.Matrix.vstack(*(c.T for c in corners)),
            (5, 3),
            "Base, column top, O2, quill top, O3: the body polyline, shape {shape}.",
        ),
    ]
    for link in sym.SEGMENTS:
        table.append(
            (
                f"link_point_jacobian_{link}",
                (*q_args, sym.s, *params),
                sym.link_point_jacobian(link),
                (3, 3),
                f"d/dq of the point at fraction s along {link}, shape {{shape}}.",
            )
        )
    return table


def _frames_function(args: tuple) -> str:
    """``frames_array``: T_0^0..T_0^3 stacked, their translations O0..O3 from ``origins_array`` (checked)."""
    frames = sp.Matrix.vstack(*sym.cumulative_transforms())
    translations = {4 * (4 * i + k) + 3: sym.origin(i)[k] for i in range(4) for k in range(3)}  # flat index
    if any(sp.simplify(frames[k] - origin) != 0 for k, origin in translations.items()):
        raise AssertionError("the frames' translations are not the origins")
    call = f"origins_array({', '.join(map(str, args))})"
    given = (set(translations), [f"out.reshape(out.shape[:-2] + (4, 4, 4))[..., :3, 3] = {call}"])
    doc = "T_0^0..T_0^3 stacked, shape batch + (16, 4) (rows 4i..4i+3 are T_0^i; translations origins_array's)."
    return _array_function("frames_array", args, frames, (16, 4), doc, given)


# generic values (no special angle, no coincident lengths) for the numeric pre-check of a symbolic identity
_PROBES = tuple(
    {
        v: sp.Float(0.37 + 0.29 * k + 0.11 * probe)
        for k, v in enumerate(sorted(set(sym.q) | set(sym.parameters) | {sym.s}, key=str))
    }
    for probe in range(2)
)


def _nonzero_somewhere(expr) -> bool:
    """True if ``expr`` evaluates to a clearly non-zero number at a generic point (then it is not 0).

    A cheap exact rejection before :func:`sympy.simplify`: a non-zero value at one point proves the
    expression is not identically zero, so the outcome of a ``simplify(expr) == 0`` test is unchanged.
    """
    for values in _PROBES:
        value = sp.sympify(expr).xreplace(values).evalf()
        if value.is_number and abs(complex(value)) > 1e-9:
            return True
    return False


def _is_zero_matrix(matrix: sp.Matrix) -> bool:
    """``simplify(matrix) == 0``, the simplification skipped when an entry is non-zero at a generic point."""
    if any(_nonzero_somewhere(e) for e in matrix):
        return False
    return sp.simplify(matrix) == sp.zeros(*matrix.shape)


def segment_patches() -> dict[str, tuple[str, dict[int, sp.Expr]]]:
    """Segments whose point Jacobian is an earlier segment's at s = 1 plus entries where that one is zero.

    ``{segment: (earlier, {flat row-major index: entry})}``, checked symbolically: the quill's is
    link2's at its far end O3 plus d3's column. Both printers print such a Jacobian as a call of the
    earlier one and a patch, so that each expression is printed once; the shared entries compute
    the same operations (s = 1.0 enters as ``a2*1.0``, which is ``a2`` exactly).
    """
    jacobians = {link: sym.link_point_jacobian(link) for link in sym.SEGMENTS}
    found = {}
    for k, link in enumerate(sym.SEGMENTS):
        for earlier in sym.SEGMENTS[:k]:
            base = list(jacobians[earlier].subs(sym.s, 1))
            if not any(base):  # the column: nothing to share
                continue
            if any(b != 0 and _nonzero_somewhere(e - b) for e, b in zip(jacobians[link], base, strict=True)):
                continue  # the test below fails for certain: spare the simplifications
            rest = [sp.simplify(e - b) for e, b in zip(jacobians[link], base, strict=True)]
            if all(r == 0 or b == 0 for r, b in zip(rest, base, strict=True)):
                found[link] = (earlier, {i: r for i, r in enumerate(rest) if r != 0})
    return found


def _patched_function(name: str, args: tuple, shape: tuple, doc: str, earlier: str, patch: dict) -> str:
    """An ``*_array`` point Jacobian made of an earlier segment's at s = 1, with ``patch``'s entries set."""
    printer = _ArrayPrinter()
    batch_args = ", ".join(str(a) for a in args if a not in sym.parameters)
    call = ", ".join("1.0" if a == sym.s else str(a) for a in args)
    doc = f"{doc[:-1]}: {earlier}'s at s = 1 plus the entries it lacks."
    lines = [f"def {name}({', '.join(map(str, args))}):", f'    """{doc}"""']
    lines.append(f"    out = np.zeros(np.broadcast({batch_args}, 0.0).shape + {shape!r})")
    lines.append(f"    out[...] = link_point_jacobian_{earlier}_array({call})")
    for k, e in patch.items():
        row, col = divmod(k, shape[1])
        lines.append(f"    out[..., {row}, {col}] = {printer.doprint(e)}")
    lines.append("    return out")
    return "\n".join(lines) + "\n"


def torque_table() -> list[tuple]:
    """The torques both languages print with the joint trigonometry given, as (stem, args, exprs, doc).

    The args are those after the trigonometry (no joint values: the torques need only their cosines
    and sines).
    """
    f2 = sp.symbols("f2x f2y f2z", real=True)
    f3 = sp.symbols("f3x f3y f3z", real=True)
    f = sp.symbols("fx fy fz", real=True)
    tau = sym.jacobian(2).T * sp.Matrix(f2) + sym.jacobian(3).T * sp.Matrix(f3)
    table = [("origins_torque", (*sym.parameters, *f2, *f3), list(tau), "J2^T F2 + J3^T F3, (tau1, tau2, tau3).")]
    for link in MOVING_SEGMENTS:
        tau = sym.link_point_jacobian(link).T * sp.Matrix(f)
        doc = f"J(s)^T F for a force F at fraction s along {link}."
        table.append((f"link_torque_{link}", (sym.s, *sym.parameters, *f), list(tau), doc))
    return table


def render() -> str:
    """The full text of ``_generated.py``, derived afresh."""
    q_args = (sym.theta1, sym.theta2, sym.d3)
    params = sym.parameters
    parts = [HEADER + f"\nJOINT_TYPES = {tuple(sym.JOINT_TYPES)!r}\nSEGMENTS = {tuple(sym.SEGMENTS)!r}\n"]

    patched = segment_patches()
    for stem, args, matrix, shape, doc in kinematics_table():
        doc = doc.format(shape=f"batch + {shape}")
        link = stem.removeprefix("link_point_jacobian_")
        if link in patched:
            parts.append(_patched_function(f"{stem}_array", args, shape, doc, *patched[link]))
        else:
            parts.append(_array_function(f"{stem}_array", args, matrix, shape, doc))
    parts.append(_frames_function(q_args + params))
    for i, link in enumerate(origin_segments()):
        parts.append(
            _calling_function(
                f"jacobian_{i}_array",
                q_args + params,
                f"dO{i}/dq, shape batch + (3, 3), equal to {link}'s point Jacobian at s = 1.",
                returned=f"link_point_jacobian_{link}_array({', '.join(map(str, (*q_args, 1.0, *params)))})",
            )
        )
    segments = sym.body_segments()

    # scalar code for the descent loop: the points and torques are printed once, with the joint
    # trigonometry given (below); the plain functions call them (bit for bit the same arithmetic)
    names = _joint_trig()
    trig = tuple(names.values())
    body = ("xc", "yc", "zc", "x2", "y2", "z2", "xw", "yw", "zw", "x3", "y3", "z3")
    parts.append(
        _calling_function(
            "body_points_scalar",
            q_args + params,
            f"({', '.join(body)}): column top, O2, quill top, O3.",
            call=(body + trig, "body_trig_scalar", q_args + params),
            returned=body,
        )
    )
    for stem, rest, _, doc in torque_table():
        parts.append(
            _calling_function(
                f"{stem}_scalar",
                (*q_args, *rest),
                doc,
                call=(trig, "joint_trig_scalar", (sym.theta1, sym.theta2)),
                returned=f"{stem}_trig_scalar({', '.join(map(str, (*trig, *rest)))})",
            )
        )
    parts += _shared_trig_functions(q_args, params, segments)
    parts += _goal_aware_functions()
    return "\n\n".join(parts)


def _goal_aware_functions() -> list[str]:
    """Ge and Cui's goal-aware repulsion: its energy and force, for arrays and for the descent loop."""
    args = (*sym.offset, *sym.goal_offset, sym.eta, sym.rho0, sym.goal_power)
    energy, force = sym.goal_aware_potential(), list(sym.goal_aware_force())
    doc = "of a point at offset (dx, dy, dz) from an obstacle and (ex, ey, ez) from its goal position"
    return [
        _scalar_function("goal_aware_force_scalar", args, force, f"Goal-aware repulsive force (fx, fy, fz) {doc}."),
        _elementwise_function(
            "goal_aware_force_array", args, force, f"goal_aware_force_scalar on arrays: (fx, fy, fz) {doc}."
        ),
        _elementwise_function(
            "goal_aware_energy_array", args, [energy], f"Goal-aware repulsive energy {doc}, as a 1-tuple."
        ),
    ]


def _elementwise_function(name: str, args: tuple, exprs: list, doc: str) -> str:
    """Like _scalar_function, printed with numpy so that the arguments may be arrays."""
    printer = _ArrayPrinter()
    replacements, reduced = _cse(exprs)
    lines = [f"def {name}({', '.join(map(str, args))}):", f'    """{doc}"""']
    lines += [f"    {symbol} = {printer.doprint(val)}" for symbol, val in replacements]
    lines.append(f"    return ({', '.join(printer.doprint(e) for e in reduced)},)")
    return "\n".join(lines) + "\n"


# -- scalar code sharing the trigonometry between points and torques (issue 6: speed) --------
class TrigNames:
    """A printer mixin: the joint angles' cosines and sines print as given names (c1, s12, ...).

    Everything else prints as the printer it is mixed into prints it, so a ``*_trig_scalar``
    variant returns bit-identical results when handed the same trigonometry (Python here,
    JavaScript in :mod:`scara_course.arm._codegen_js`).
    """

    def __init__(self, names: dict, aliases: dict):
        super().__init__()
        self._names = names  # {cos(theta1): "c1", ...}
        self._aliases = aliases  # CSE symbol -> its value, to see through x2 = theta1 + theta2

    def _print_Symbol(self, expr):  # noqa: N802 (sympy's naming)
        # a CSE symbol that stands for a given cosine or sine prints as its name
        name = self._names.get(self._aliases.get(expr))
        return name if name is not None else super()._print_Symbol(expr)

    def _print_trig(self, expr):
        name = self._names.get(expr.func(expr.args[0].xreplace(self._aliases)))
        if name is not None:
            return name
        fallback = getattr(super(), f"_print_{expr.func.__name__}", None)
        return fallback(expr) if fallback is not None else self._print_Function(expr)

    def _print_cos(self, expr):
        return self._print_trig(expr)

    def _print_sin(self, expr):
        return self._print_trig(expr)


class _TrigPrinter(TrigNames, _ScalarPrinter):
    """The scalar printer with the joint trigonometry given by name."""


def origin_segments() -> list[str]:
    """For each origin O0..O3, the body segment whose point Jacobian at s = 1 is the origin's (checked)."""
    found = []
    for i in range(4):
        ends = [
            link
            for link in sym.SEGMENTS
            if _is_zero_matrix(sym.jacobian(i) - sym.link_point_jacobian(link).subs(sym.s, 1))
        ]
        if not ends:
            raise AssertionError(f"no segment's point Jacobian at s = 1 is O{i}'s")
        found.append(ends[-1])
    return found


def _joint_trig() -> dict:
    """The cosines and sines the kinematics need, named c1, s1, c12, s12, ... (in that order)."""
    atoms = set()
    for i in range(4):
        atoms |= sym.origin(i).atoms(sp.sin, sp.cos)
    names = {}
    for arg in sorted({a.args[0] for a in atoms}, key=sp.default_sort_key):
        digits = "".join(str(v)[len("theta") :] for v in sorted(arg.free_symbols, key=str))
        for func, letter in ((sp.cos, "c"), (sp.sin, "s")):
            names[func(arg)] = f"{letter}{digits}"
    return names


def trig_cse(exprs: list, names: dict, printer_class, number) -> tuple[list, list]:
    """The CSE of exprs printed with the joint trigonometry given by name (both languages).

    The same CSE as the plain function (same arithmetic); the assignments nothing uses any more
    (``x2 = theta1 + theta2`` once its cosine and sine are given) are dropped. Returns the kept
    assignments ``[(symbol, text)]`` in order and the printed entries.
    """
    replacements, reduced = _cse(exprs)
    aliases = {}
    for symbol, val in replacements:
        aliases[symbol] = val.xreplace(aliases)
    printer = printer_class(names, aliases)
    assigned = [(str(symbol), printer.doprint(val)) for symbol, val in replacements]
    entries = [number(e) if e.is_Number else printer.doprint(e) for e in reduced]
    kept, used = [], " ".join(entries)
    for symbol, text in reversed(assigned):
        if re.search(rf"\b{symbol}\b", used):
            kept.append((symbol, text))
            used += " " + text
    return kept[::-1], entries


def _trig_scalar_function(name: str, args: tuple, exprs: list, doc: str, names: dict) -> str:
    """Like :func:`_scalar_function`, with the joint trigonometry passed in by name."""
    kept, entries = trig_cse(exprs, names, _TrigPrinter, lambda e: repr(float(e)))
    arg_names = ", ".join(list(names.values()) + [str(a) for a in args])
    lines = [f"def {name}({arg_names}):", f'    """{doc}"""', *(f"    {s} = {text}" for s, text in kept)]
    lines.append(f"    return ({', '.join(entries)},)")
    return "\n".join(lines) + "\n"


def _calling_function(name: str, args: tuple, doc: str, *, returned, call=None) -> str:
    """A function made of another: ``got = callee(callee_args)`` for ``call = (got, callee, callee_args)``
    (if given), then it returns ``returned`` (names, or one expression).

    So that each expression is printed once: the plain functions return part of a ``*_trig``
    function's result or hand the joint trigonometry to one; an origin's Jacobian is a point Jacobian.
    """
    lines = [f"def {name}({', '.join(map(str, args))}):", f'    """{doc}"""']
    if call is not None:
        got, callee, callee_args = call
        lines.append(f"    {', '.join(got)} = {callee}({', '.join(map(str, callee_args))})")
    lines.append(f"    return {returned}" if isinstance(returned, str) else f"    return ({', '.join(returned)},)")
    return "\n".join(lines) + "\n"


def _shared_trig_functions(q_args, params, segments) -> list[str]:
    """Points that also return the joint trigonometry, and torques that take it.

    The descent loop computes each cosine and sine once per step instead of once per
    function; the results are bit-identical to the plain ``*_scalar`` functions.
    """
    names = _joint_trig()
    trig = ", ".join(names.values())
    o2, o3 = list(sym.origin(2)), list(sym.origin(3))
    body = list(segments["column"][1]) + o2 + list(sym.wrist_top()) + o3
    points = ("xc", "yc", "zc", "x2", "y2", "z2", "xw", "yw", "zw", "x3", "y3", "z3", *names.values())
    parts = [
        _scalar_function(
            "joint_trig_scalar",
            (sym.theta1, sym.theta2),
            list(names),
            f"({trig}): the joint trigonometry the *_trig_scalar torques take.",
        ),
        _scalar_function(
            "body_trig_scalar",
            q_args + params,
            body + list(names),
            f"({', '.join(points)}): as body_points_scalar, plus the trigonometry.",
        ),
        _calling_function(
            "origins_trig_scalar",
            q_args + params,
            f"(x2, y2, z2, x3, y3, z3, {trig}): O2, O3 and the trigonometry of the *_trig_scalar torques.",
            call=(points, "body_trig_scalar", q_args + params),
            returned=points[3:6] + points[9:],
        ),
    ]
    for stem, args, exprs, doc in torque_table():
        given = f"{stem}_scalar given ({trig}) instead of (theta1, theta2, d3)"
        parts.append(_trig_scalar_function(f"{stem}_trig_scalar", args, exprs, f"{given}: {doc}", names))
    return parts


def main() -> None:
    TARGET.write_text(render(), encoding="utf-8")
    print(f"wrote {TARGET}")


if __name__ == "__main__":
    main()
