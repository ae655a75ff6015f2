"""Mutation tests: every check rejects every non-equivalent mutant of a hand-written right answer.

Each reference answer in ``reference_answers.py`` is parsed, and one small change at a time is
made to its body (the mutants): flip a sign, drop a term of a sum, swap + and -, * and /, swap
two arguments of a call, change an index by one, square or cube a factor, change a constant,
use degrees for radians, transpose, shift a count by one, swap sin and cos, swap min and max,
flip a comparison. Every mutant goes through the exercise's check; the check must reject it,
unless it is listed in ``EQUIVALENT`` with the reason it computes the same answer on every
valid input. The score per check is printed in the test output.
"""

from __future__ import annotations

import ast
import copy
import inspect
import textwrap

import numpy as np
import pytest
import reference_answers as ref

import scara_course as sc
from scara_course import checks
from scara_course.course.checks import _harness

OBSTACLES = sc.seed_obstacles().obstacles

# (exercise, reference answer, the check that judges it)
SUBJECTS = [
    ("forward_kinematics", ref.forward_kinematics, checks.check_forward_kinematics),
    ("inverse_kinematics", ref.inverse_kinematics, checks.check_inverse_kinematics),
    ("jacobian3", ref.jacobian3, lambda f: checks.check_jacobian(f, origin=3)),
    ("jacobian2", ref.jacobian2, lambda f: checks.check_jacobian(f, origin=2)),
    ("cycloidal", ref.cycloidal, checks.check_cycloidal),
    ("attractive_force", ref.attractive_force, checks.check_attractive_force),
    ("repulsive_force", ref.repulsive_force, checks.check_repulsive_force),
    ("attractive_torque", ref.attractive_torque, checks.check_torque),
    ("torque", ref.torque, lambda f: checks.check_torque(f, obstacles=OBSTACLES)),
    ("torque_loop", ref.torque_loop, lambda f: checks.check_torque(f, obstacles=OBSTACLES)),
    ("descent_step", ref.descent_step, checks.check_descent_step),
    ("segment_distance", ref.segment_distance, checks.check_segment_distance),
    (
        "link_point_jacobian_link1",
        ref.link_point_jacobian_link1,
        lambda f: checks.check_link_point_jacobian(f, link="link1"),
    ),
    (
        "link_point_jacobian_link2",
        ref.link_point_jacobian_link2,
        lambda f: checks.check_link_point_jacobian(f, link="link2"),
    ),
    (
        "link_point_jacobian_quill",
        ref.link_point_jacobian_quill,
        lambda f: checks.check_link_point_jacobian(f, link="quill"),
    ),
]

# mutants that compute the right answer on every valid input, with the reason (exercise -> description -> why)
_ONE_D = "np.transpose of a 1-D array is the array itself"
EQUIVALENT: dict[str, dict[str, str]] = {
    "forward_kinematics": {"line 6: return: transposed": _ONE_D},
    "inverse_kinematics": {
        "line 11: return: transposed": _ONE_D,
        "line 4: min(1.0, max(-1.0, c2)): arguments 1 and 2 swapped": "min is symmetric in its arguments",
        "line 4: max(-1.0, c2): arguments 1 and 2 swapped": "max is symmetric in its arguments",
    },
    "attractive_force": {"line 3: return: transposed": _ONE_D},
    "repulsive_force": {
        "line 5: rho > rho0: Gt -> GtE": "at rho = rho0 the force is zero either way (the bracket vanishes)",
        "line 6: return: transposed": _ONE_D,
        "line 6: return: negated": "-0 is 0",
        "line 7: return: transposed": _ONE_D,
    },
    "attractive_torque": {"line 5: return: transposed": _ONE_D},
    "torque": {
        "line 6: ETA[0]: index 0 -> 1": "the question's eta is (0.5, 0.5): the same gain for O2 and O3",
        "line 6: constant 0 -> -1": "ETA[-1] is ETA[1], and eta2 = eta3 = 0.5",
        "line 7: ETA[1]: index 1 -> 0": "the question's eta is (0.5, 0.5): the same gain for O2 and O3",
        "line 8: return: transposed": _ONE_D,
    },
    "torque_loop": {"line 12: return: transposed": _ONE_D},
    "descent_step": {"line 3: return: transposed": _ONE_D},
    "segment_distance": {
        "line 6: np.dot(p - a, d): arguments 1 and 2 swapped": "the dot product is symmetric",
        "line 7: min(1.0, max(0.0, s)): arguments 1 and 2 swapped": "min is symmetric in its arguments",
        "line 7: max(0.0, s): arguments 1 and 2 swapped": "max is symmetric in its arguments",
        "line 5: return: transposed": "np.transpose of a number is the number",
        "line 8: return: transposed": "np.transpose of a number is the number",
    },
}

_SWAPS = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult}
_COMPARE_FLIPS = {ast.Gt: ast.GtE, ast.GtE: ast.Gt, ast.Lt: ast.LtE, ast.LtE: ast.Lt}
_COMPARE_REVERSE = {
    ast.Gt: ast.Lt,
    ast.GtE: ast.LtE,
    ast.Lt: ast.Gt,
    ast.LtE: ast.GtE,
    ast.Eq: ast.NotEq,
    ast.NotEq: ast.Eq,
}
_FUNCTION_SWAPS = {"sin": "cos", "cos": "sin", "min": "max", "max": "min", "atan2": "atan2"}


def _call_name(node: ast.Call) -> str:
    func = node.func
    return func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""


def _degrees(node: ast.expr) -> ast.expr:
    return ast.Call(ast.Attribute(ast.Name("math", ast.Load()), "degrees", ast.Load()), [node], [])


class _Sites(ast.NodeVisitor):
    """Every (node, kind, replacement) one small change can make, in source order."""

    def __init__(self):
        self.sites: list[tuple[str, ast.AST, ast.AST | list]] = []

    def add(self, description, node, replacement):
        self.sites.append((description, node, replacement))

    def generic_visit(self, node):
        line = getattr(node, "lineno", None)
        where = f"line {line}: " if line is not None else ""
        text = ast.unparse(node) if isinstance(node, ast.expr) else ""
        if isinstance(node, ast.BinOp):
            op = type(node.op)
            if op in _SWAPS:
                self.add(
                    f"{where}{text}: {op.__name__} -> {_SWAPS[op].__name__}",
                    node,
                    ast.BinOp(node.left, _SWAPS[op](), node.right),
                )
            if op in (ast.Add, ast.Sub):
                self.add(f"{where}{text}: drop the right term", node, node.left)
                self.add(
                    f"{where}{text}: drop the left term",
                    node,
                    node.right if op is ast.Add else ast.UnaryOp(ast.USub(), node.right),
                )
            if op in (ast.Mult, ast.Div):
                self.add(f"{where}{text}: drop the factor {ast.unparse(node.right)}", node, node.left)
                if op is ast.Mult:
                    self.add(f"{where}{text}: drop the factor {ast.unparse(node.left)}", node, node.right)
                for side in ("left", "right"):
                    factor = getattr(node, side)
                    if isinstance(factor, ast.Constant) and factor.value in (0, 1):
                        continue  # 1 ** 2 is 1: not a mutant
                    for power in (2, 3):
                        changed = copy.copy(node)
                        setattr(changed, side, ast.BinOp(factor, ast.Pow(), ast.Constant(power)))
                        self.add(f"{where}{text}: {ast.unparse(factor)} ** {power}", node, changed)
            if op is ast.Pow:
                self.add(
                    f"{where}{text}: power + 1",
                    node,
                    ast.BinOp(node.left, ast.Pow(), ast.BinOp(node.right, ast.Add(), ast.Constant(1))),
                )
            if op is ast.MatMult:
                self.add(
                    f"{where}{text}: transpose dropped/added on the left",
                    node,
                    ast.BinOp(_toggle_transpose(node.left), ast.MatMult(), node.right),
                )
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            self.add(f"{where}{text}: sign dropped", node, node.operand)
        elif (
            isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool)
        ):
            value = node.value
            for new in {value + 1, 2 * value if value else -1, 0 if value else 1}:
                if new != value:
                    self.add(f"{where}constant {value!r} -> {new!r}", node, ast.Constant(type(value)(new)))
        elif isinstance(node, ast.Compare) and len(node.ops) == 1:
            op = type(node.ops[0])
            if op in _COMPARE_FLIPS:
                self.add(
                    f"{where}{text}: {op.__name__} -> {_COMPARE_FLIPS[op].__name__}",
                    node,
                    ast.Compare(node.left, [_COMPARE_FLIPS[op]()], node.comparators),
                )
            if op in _COMPARE_REVERSE:
                self.add(
                    f"{where}{text}: {op.__name__} -> {_COMPARE_REVERSE[op].__name__}",
                    node,
                    ast.Compare(node.left, [_COMPARE_REVERSE[op]()], node.comparators),
                )
        elif isinstance(node, ast.Call):
            name = _call_name(node)
            if name in ("sin", "cos", "min", "max") and isinstance(node.func, ast.Attribute | ast.Name):
                changed = copy.copy(node)
                func = copy.copy(node.func)
                if isinstance(func, ast.Attribute):
                    func.attr = _FUNCTION_SWAPS[name]
                else:
                    func.id = _FUNCTION_SWAPS[name]
                changed.func = func
                self.add(f"{where}{text}: {name} -> {_FUNCTION_SWAPS[name]}", node, changed)
            if name in ("sin", "cos") and node.args:
                self.add(
                    f"{where}{text}: degrees for radians",
                    node,
                    ast.Call(node.func, [_degrees(node.args[0])], node.keywords),
                )
            if name == "atan2":
                self.add(f"{where}{text}: an angle in degrees", node, _degrees(node))
            for k in range(len(node.args)):
                for m in range(k + 1, len(node.args)):
                    args = list(node.args)
                    args[k], args[m] = args[m], args[k]
                    if ast.dump(args[k]) != ast.dump(args[m]):
                        self.add(
                            f"{where}{text}: arguments {k + 1} and {m + 1} swapped",
                            node,
                            ast.Call(node.func, args, node.keywords),
                        )
            if name in ("linspace", "range", "arange", "zeros") and node.args:
                for delta in (1, -1):
                    args = list(node.args)
                    op = ast.Add() if delta > 0 else ast.Sub()
                    args[-1] = ast.BinOp(args[-1], op, ast.Constant(1))
                    self.add(f"{where}{text}: count off by {delta:+d}", node, ast.Call(node.func, args, node.keywords))
        elif (
            isinstance(node, ast.Subscript)
            and isinstance(node.slice, ast.Constant)
            and isinstance(node.slice.value, int)
        ):
            for delta in (1, -1):
                if 0 <= node.slice.value + delta <= 2:
                    self.add(
                        f"{where}{text}: index {node.slice.value} -> {node.slice.value + delta}",
                        node,
                        ast.Subscript(node.value, ast.Constant(node.slice.value + delta), node.ctx),
                    )
        elif isinstance(node, ast.Attribute) and node.attr == "T":
            self.add(f"{where}{text}: .T dropped", node, node.value)
        elif isinstance(node, ast.Return) and node.value is not None:
            self.add(
                f"{where}return: transposed",
                node,
                ast.Return(
                    ast.Call(ast.Attribute(ast.Name("np", ast.Load()), "transpose", ast.Load()), [node.value], [])
                ),
            )
            self.add(f"{where}return: negated", node, ast.Return(ast.UnaryOp(ast.USub(), node.value)))
        elif isinstance(node, ast.Tuple) and isinstance(node.ctx, ast.Load) and len(node.elts) == 2:
            self.add(f"{where}{text}: swapped", node, ast.Tuple(node.elts[::-1], ast.Load()))
        elif isinstance(node, ast.List) and len(node.elts) == 3 and all(isinstance(e, ast.List) for e in node.elts):
            columns = [[row.elts[j] for row in node.elts] for j in range(3)]
            self.add(
                f"{where}matrix transposed",
                node,
                ast.List([ast.List(list(col), ast.Load()) for col in columns], ast.Load()),
            )
            for a, b in ((0, 1), (1, 2)):
                rows = list(node.elts)
                rows[a], rows[b] = rows[b], rows[a]
                self.add(f"{where}rows {a} and {b} swapped", node, ast.List(rows, ast.Load()))
                swapped = [list(row.elts) for row in node.elts]
                for row in swapped:
                    row[a], row[b] = row[b], row[a]
                self.add(
                    f"{where}columns {a} and {b} swapped",
                    node,
                    ast.List([ast.List(row, ast.Load()) for row in swapped], ast.Load()),
                )
        super().generic_visit(node)


def _toggle_transpose(node: ast.expr) -> ast.expr:
    if isinstance(node, ast.Attribute) and node.attr == "T":
        return node.value
    return ast.Attribute(node, "T", ast.Load())


class _Replace(ast.NodeTransformer):
    def __init__(self, target, replacement):
        self.target, self.replacement = target, replacement

    def visit(self, node):
        if node is self.target:
            return self.replacement
        return super().visit(node)


def _sites(tree) -> list:
    sites = _Sites()
    for statement in tree.body[0].body:  # the body only: the signature is the exercise's
        sites.visit(statement)
    return sites.sites


def mutants(func):
    """(description, mutated function) for every site of func's body, each mutant one change."""
    source = textwrap.dedent(inspect.getsource(func))
    tree = ast.parse(source)
    seen = {ast.unparse(tree)}
    for k in range(len(_sites(tree))):
        copied = copy.deepcopy(tree)  # the k-th site of a fresh copy: the same node, found by position
        description, node, replacement = _sites(copied)[k]
        code = ast.unparse(ast.fix_missing_locations(_Replace(node, replacement).visit(copied)))
        if code in seen:
            continue
        seen.add(code)
        namespace = dict(vars(ref))
        exec(compile(code, f"<mutant of {func.__name__}: {description}>", "exec"), namespace)
        yield description, namespace[func.__name__]


def score(exercise, func, check):
    """(killed, survivors, equivalent) over the mutants of func."""
    killed, survivors, equivalent = [], [], []
    with _harness._quietly():
        for description, mutant in mutants(func):
            with np.errstate(all="ignore"):
                result = check(mutant)
            if description in EQUIVALENT.get(exercise, {}):
                equivalent.append((description, bool(result)))
            elif result:
                survivors.append(description)
            else:
                killed.append(description)
    return killed, survivors, equivalent


SCORES: dict[str, tuple[int, int, int]] = {}


@pytest.mark.parametrize(("exercise", "func", "check"), SUBJECTS, ids=[s[0] for s in SUBJECTS])
def test_every_mutant_of_a_right_answer_is_rejected(exercise, func, check, capsys):
    with _harness._quietly():
        assert check(func), f"the reference answer itself fails: {exercise}"
    killed, survivors, equivalent = score(exercise, func, check)
    SCORES[exercise] = (len(killed), len(survivors), len(equivalent))
    total = len(killed) + len(survivors)
    with capsys.disabled():  # the score is part of the test output, in CI too
        print(
            f"\nmutation score {exercise}: {len(killed)}/{total} rejected"
            f" ({100 * len(killed) / max(total, 1):.0f}%), {len(equivalent)} equivalent"
        )
    assert total >= 10, "too few mutants: the mutation operators do not reach this answer"
    assert not survivors, f"{exercise}: mutants the check accepts:\n  " + "\n  ".join(survivors)
    for description, accepted in equivalent:
        assert accepted, f"{exercise}: {description!r} is listed as equivalent but the check rejects it"
