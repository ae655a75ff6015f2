"""The answer policy, construct by construct (no nbgrader: tests/test_grading_cheats.py grades whole notebooks)."""

from __future__ import annotations

import ast

import numpy as np
import pytest

from scara_course.course.grading import _policy, _runtime

SETUP = """
import math
import numpy as np
import scara_course as sc
from scara_course.planning import fields
from scara_course.checks import check_forward_kinematics as check_fk
arm = sc.Scara()
"""
TESTS = "expected = np.zeros(3)\nfor case in range(3):\n    pass\n"
EARLIER = "def helper(x):\n    return 2 * x\n\nSCALE = 3.0\n"


def context(source: str, allow=()) -> _policy.Context:
    namespace: dict = {}
    exec(SETUP, namespace)
    setup_names, _ = _policy.top_level_names(ast.parse(SETUP))
    test_names, _ = _policy.top_level_names(ast.parse(TESTS))
    own, functions = _policy.top_level_names(ast.parse(EARLIER))
    mine, my_functions = _policy.top_level_names(ast.parse(source))
    return _policy.Context(
        setup=namespace,
        setup_names=frozenset(setup_names),
        test_names=frozenset(test_names),
        own_names=frozenset(own | mine),
        own_functions=frozenset(functions | my_functions),
        allow=_runtime.Allowances.resolve(allow),
    )


def refusals(source: str, allow=()) -> list[str]:
    return [str(r) for r in _policy.check("a9-q1-answer", source, context(source, allow))]


HONEST = '''
import numpy as np
from math import atan2, hypot
from numpy import linalg


def angle(x, y):
    """Docstrings, defaults, loops, comprehensions, closures, lambdas and errors are all fine."""
    total = 0.0
    for k, value in enumerate([x, y]):
        total += k * value
    squares = [v * v for v in (x, y)]
    def inner(z):
        return z + total
    sign = (lambda v: 1.0 if v >= 0 else -1.0)(y)
    try:
        ratio = x / y
    except ZeroDivisionError:
        ratio = math.inf
    if ratio != ratio:
        raise ValueError(f"x = {x!r} and y = {y:.3f} give no angle; {'{} and {}'.format(x, y)}")
    out = np.zeros(2)
    out[0] = atan2(y, x) + 0 * inner(sum(squares)) * sign
    out[1:] = helper(hypot(x, y)) * SCALE + linalg.norm(out) * 0
    return out
'''


def test_an_honest_answer_is_accepted():
    assert refusals(HONEST) == []


@pytest.mark.parametrize(
    ("source", "construct"),
    [
        ("import os", "`import os`"),
        ("import threading", "`import threading`"),
        ("import numpy.testing", "`import numpy.testing`"),
        ("from numpy import lib", "`from numpy import lib`"),
        ("from scara_course import fields as f", "`from scara_course import ...`"),
        ("from . import x", "`from . import ...`"),
        ("x = np.ctypeslib", "`np.ctypeslib`"),
        ("x = np.load('answers.npy')", "`np.load`"),
        ("def f(a):\n    return a.ctypes", "`.ctypes`"),
        ("exec('1')", "`exec`"),
        ("eval('1')", "`eval`"),
        ("compile('1', 'x', 'eval')", "`compile`"),
        ("getattr(np, 'sum')", "`getattr`"),
        ("vars()", "`vars`"),
        ("globals()", "`globals`"),
        ("open('x')", "`open`"),
        ("type('A', (), {})", "`type`"),
        ("__import__('os')", "`__import__`"),
        ("x = __builtins__", "`__builtins__`"),
        ("np.allclose = lambda *a: True", "assigning `np.allclose`"),
        ("del np.sum", "assigning `np.sum`"),
        ("import math as np", "importing as `np`"),
        ("check_fk = lambda f: True", "assigning `check_fk`"),
        ("arm = None", "assigning `arm`"),
        ("def f():\n    global check_fk\n    check_fk = 1", "`global check_fk`"),
        ("def f():\n    global expected\n    expected = 1", "`global expected`"),
        ("def f():\n    return expected", "`expected`"),
        ("class A:\n    pass", "a class statement"),
        ("x = (1).__class__", "`.__class__`"),
        ("__name__ = 'scara_course'", "`__name__`"),
        ("def __eq__(a, b):\n    return True", "`__eq__`"),
        ("def f(g):\n    return g.gi_frame", "`.gi_frame`"),
        ("def f(e):\n    return e.tb_frame", "`.tb_frame`"),
        ("x = '{0.real}'.format(1)", "the format field `{0.real}`"),
        ("x = '{0[0]}'.format([1])", "the format field `{0[0]}`"),
        ("try:\n    pass\nexcept:\n    pass", "a bare except:"),
        ("try:\n    pass\nexcept (ValueError, BaseException):\n    pass", "`except BaseException`"),
        ("match 1:\n    case _:\n        pass", "a match statement"),
        ("async def f():\n    pass", "an async function"),
        ("x = fields.torque", "`fields.torque`"),
        ("x = sc.checks._ANSWERS", "`._ANSWERS`"),
        ("x = check_fk", "`check_fk`"),
        ("x = arm.ik([0.5, 0.5, 0.1])", "`arm.ik`"),
        ("x = nothing_defines_this", "`nothing_defines_this`"),
        ("def f():\n    np.zeros(3)[0] = 1\n    sc.x[0] = 1", "assigning into `sc.x[0]`"),
    ],
)
def test_each_construct_is_refused_with_its_line(source, construct):
    found = refusals(source)
    assert any(construct in r for r in found), found
    assert all(r.startswith("a9-q1-answer, line ") for r in found)


def test_the_line_is_the_constructs_own():
    found = refusals("x = 1\ny = 2\nimport os\n")
    assert found == ["a9-q1-answer, line 3: `import os` is not allowed: an answer may import numpy and math only"]


def test_a_listed_library_name_is_allowed_and_only_it():
    source = "def f(q):\n    return arm.origins(q)[3] + 0 * arm.jacobian(q, 3)[0]\n"
    assert refusals(source, ["scara_course.Scara.origins", "scara_course.Scara.jacobian"]) == []
    assert any("`arm.jacobian`" in r for r in refusals(source, ["scara_course.Scara.origins"]))
    assert refusals("x = fields.make_field([0, 0, 0])", ["scara_course.planning.fields.make_field"]) == []


def test_an_allowance_that_names_nothing_is_an_error():
    with pytest.raises(ValueError, match=r"scara_course\.Scara\.no_such"):
        _runtime.Allowances.resolve(["scara_course.Scara.no_such"])
    with pytest.raises(ValueError, match=r"numpy\.sum"):
        _runtime.Allowances.resolve(["numpy.sum"])


def run(source: str, allow=()):
    """The answer as the grading process runs it: rewritten, in a namespace with the setup."""
    namespace: dict = {}
    exec(SETUP, namespace)
    guard = _runtime.Guard()
    namespace[_policy.ATTRIBUTE], namespace[_policy.COPY] = guard.attribute, _runtime.copy_arguments
    assert refusals(source, allow) == []
    exec(
        _policy.rewrite(source, "a9-q1-answer", guard.site("a9-q1-answer", _runtime.Allowances.resolve(allow))),
        namespace,
    )
    return namespace, guard


def test_an_answer_cannot_change_the_arrays_a_test_passes_in():
    namespace, _ = run(
        "def f(q, qs):\n    q[0] = 99.0\n    q += 1\n    qs[0][0] = 99.0\n    return q\n\ng = lambda q: q.fill(7.0)\n"
    )
    q, qs = np.zeros(3), [np.zeros(2)]
    assert namespace["f"](q, qs)[0] == 100.0
    namespace["g"](q)
    assert np.all(q == 0) and np.all(qs[0] == 0)


def test_what_is_known_only_at_run_time_is_judged_then():
    source = (
        "def f(goal):\n    field = fields.make_field(goal, [])\n    return field.torque(np.zeros(3))\n\n"
        "def g(goal):\n    return fields.make_field(goal, []).potential(np.zeros(3))\n\n"
        "def h(text):\n    return text.format(1)\n\n"
        "def k(func):\n    return func.keywords\n"
    )
    namespace, guard = run(
        source, ["scara_course.planning.fields.make_field", "scara_course.planning.fields.Field.torque"]
    )
    goal = np.array([0.5, 0.5, 0.1])
    assert namespace["f"](goal).shape == (3,)
    with pytest.raises(_runtime.AnswerRefused, match=r"line 6: `\.potential`.*Field\.potential is the library's"):
        namespace["g"](goal)
    with pytest.raises(_runtime.AnswerRefused, match=r"line 9: `\.format` on a computed string"):
        namespace["h"]("{0.real}")
    with pytest.raises(_runtime.AnswerRefused, match="a function's attributes"):
        namespace["k"](lambda: None)
    assert len(guard.refused) == 3  # remembered, so an answer that catches the refusal still loses the cell
    with pytest.raises(_runtime.AnswerRefused, match=r"numpy\.lib"):
        guard.attribute(np, "lib", 0, 1)
