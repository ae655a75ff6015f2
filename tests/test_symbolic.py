"""The symbolic derivation: the report's matrices (errata applied), Jacobians, code generation.

Identities only: every matrix is compared with an independently typed or independently built
one, and the numeric side (``_generated`` through :class:`Scara`) with the SymPy expressions.
"""

from __future__ import annotations

import itertools
import pathlib

import numpy as np
import pytest
import sympy as sp

from scara_course import Scara
from scara_course.arm import _codegen
from scara_course.arm import _generated as gen
from scara_course.arm import symbolic as sym

c1, s1 = sp.cos(sym.theta1), sp.sin(sym.theta1)
c12, s12 = sp.cos(sym.theta1 + sym.theta2), sp.sin(sym.theta1 + sym.theta2)
a1, a2, d1, d3 = sym.a1, sym.a2, sym.d1, sym.d3

# --- the report's matrices (§1.1, §1.3), typed in by hand -------------------------------------
REPORT_T01 = sp.Matrix(
    [
        [c1, -s1, 0, 0],
        [s1, c1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
    ]
)
REPORT_T02 = sp.Matrix(
    [
        [c12, -s12, 0, a1 * c1],
        [s12, c12, 0, a1 * s1],
        [0, 0, 1, d1],
        [0, 0, 0, 1],
    ]
)
# notebooks/report_and_errata.md, "T03 typo": the report prints "a1 sin(theta1) + a2 + sin(theta1 + theta2)"
# in row 2, column 4
REPORT_T03 = sp.Matrix(
    [
        [c12, s12, 0, a1 * c1 + a2 * c12],
        [s12, -c12, 0, a1 * s1 + a2 * s12],
        [0, 0, -1, d1 - d3],
        [0, 0, 0, 1],
    ]
)
REPORT_J2 = sp.Matrix(
    [
        [-a1 * s1, 0, 0],
        [a1 * c1, 0, 0],
        [0, 0, 0],
    ]
)
REPORT_J3 = sp.Matrix(
    [
        [-a2 * s12 - a1 * s1, -a2 * s12, 0],
        [a2 * c12 + a1 * c1, a2 * c12, 0],
        [0, 0, -1],
    ]
)


def assert_same(actual: sp.Matrix, expected: sp.Matrix):
    assert actual.shape == expected.shape
    difference = sp.simplify(actual - expected)
    assert difference == sp.zeros(*expected.shape), f"differs by {difference}"


def _rx(angle):
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def _rz(angle):
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def _translate(x=0, z=0):
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, 0], [0, 0, 1, z], [0, 0, 0, 1]])


# --- the DH table and the transforms -----------------------------------------------------------
def test_dh_table_is_the_errata_modified_convention():
    assert sym.DH_TABLE == (
        (0, 0, 0, sym.theta1),
        (a1, 0, d1, sym.theta2),
        (a2, sp.pi, d3, 0),
    )
    assert sym.JOINT_TYPES == ("R", "R", "P")


def test_dh_transform_is_rx_dx_rz_dz():
    a, alpha, d, theta = sp.symbols("a alpha d theta", real=True)
    expected = _rx(alpha) * _translate(x=a) * _rz(theta) * _translate(z=d)
    assert_same(sym.dh_transform(a, alpha, d, theta), expected)


def test_link_transforms():
    t01, t12, t23 = sym.link_transforms()
    assert_same(t01, REPORT_T01)
    assert_same(t12, _translate(x=a1) * _rz(sym.theta2) * _translate(z=d1))
    # a twist of pi flips y and z: the quill's axis points down
    assert_same(t23, sp.Matrix([[1, 0, 0, a2], [0, -1, 0, 0], [0, 0, -1, -d3], [0, 0, 0, 1]]))


@pytest.mark.parametrize(("i", "expected"), [(1, REPORT_T01), (2, REPORT_T02), (3, REPORT_T03)])
def test_cumulative_transforms_equal_the_report(i, expected):
    frames = sym.cumulative_transforms()
    assert frames[0] == sp.eye(4)
    assert_same(frames[i], expected)


def test_cumulative_is_the_product_of_link_transforms():
    t01, t12, t23 = sym.link_transforms()
    assert_same(sym.cumulative_transforms()[3], t01 * t12 * t23)


# --- origins and Jacobians ----------------------------------------------------------------------
def test_origins_are_the_report_closed_form():
    o0, o1, o2, o3 = sym.origins()
    assert o0 == sp.zeros(3, 1)
    assert o1 == sp.zeros(3, 1)  # O0 and O1 coincide
    assert_same(o2, sp.Matrix([a1 * c1, a1 * s1, d1]))
    assert_same(o3, sp.Matrix([a1 * c1 + a2 * c12, a1 * s1 + a2 * s12, d1 - d3]))


@pytest.mark.parametrize("i", range(4))
def test_jacobian_is_the_derivative_of_the_origin(i):
    assert_same(sym.jacobian(i), sp.Matrix([[sp.diff(sym.origin(i)[r], v) for v in sym.q] for r in range(3)]))


def test_jacobians_equal_the_report():
    assert_same(sym.jacobian(2), REPORT_J2)
    assert_same(sym.jacobian(3), REPORT_J3)
    assert sym.jacobian(0) == sp.zeros(3, 3)
    assert sym.jacobian(1) == sp.zeros(3, 3)


@pytest.mark.parametrize(("i", "expected"), [(0, sp.zeros(3, 3)), (1, sp.zeros(3, 3)), (2, REPORT_J2), (3, REPORT_J3)])
def test_the_geometric_construction_gives_the_report_jacobians(i, expected):
    # z_j x (O_i - O_j) column by column, against the report's matrices typed in above
    assert_same(sym.geometric_jacobian(i), expected)


def test_joint_axes():
    frames = sym.cumulative_transforms()
    up, down = sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, -1])
    assert_same(frames[1][:3, 2], up)
    assert_same(frames[2][:3, 2], up)
    assert_same(frames[3][:3, 2], down)  # d3 grows downwards: the quill descends


# --- points on the links -------------------------------------------------------------------------
def _point_jacobian(point: sp.Matrix) -> sp.Matrix:
    return point.jacobian(sym.q)


@pytest.mark.parametrize("link", sym.SEGMENTS)
def test_link_point_jacobian_is_the_derivative_of_the_link_point(link):
    start, end = sym.body_segments()[link]
    assert_same(sym.link_point(link), (1 - sym.s) * start + sym.s * end)
    expected = (1 - sym.s) * _point_jacobian(start) + sym.s * _point_jacobian(end)
    assert_same(sym.link_point_jacobian(link), expected)
    assert_same(sym.link_point_jacobian(link), _point_jacobian(sym.link_point(link)))


def test_link_point_jacobian_at_the_ends_equals_the_end_jacobians():
    zero = sp.zeros(3, 3)
    wrist = _point_jacobian(sym.origin(3).subs(d3, 0))  # top of the quill: J3 without the d3 column
    assert_same(wrist, sym.jacobian(3)[:, :2].row_join(sp.zeros(3, 1)))
    ends = {
        "column": (zero, zero),
        "link1": (zero, sym.jacobian(2)),
        "link2": (sym.jacobian(2), wrist),
        "quill": (wrist, sym.jacobian(3)),
    }
    for link, (at_0, at_1) in ends.items():
        jac = sym.link_point_jacobian(link)
        assert_same(jac.subs(sym.s, 0), at_0)
        assert_same(jac.subs(sym.s, 1), at_1)


def test_body_segments_chain_from_base_to_tool():
    segments = sym.body_segments()
    assert tuple(segments) == sym.SEGMENTS
    ends = [segments[name] for name in sym.SEGMENTS]
    assert ends[0][0] == sp.zeros(3, 1)
    for (_, end), (start, _) in itertools.pairwise(ends):
        assert_same(end, start)
    assert_same(ends[-1][1], sym.origin(3))


# --- parameters stay symbols; LaTeX ---------------------------------------------------------------
def test_link_parameters_stay_symbols_until_substituted():
    o3 = sym.origin(3)
    assert {a1, a2, d1} <= o3.free_symbols
    numeric = sym.substitute(o3, 0.4, 0.6, 0.25)
    assert not {a1, a2, d1} & numeric.free_symbols
    assert_same(numeric, sp.Matrix([0.4 * c1 + 0.6 * c12, 0.4 * s1 + 0.6 * s12, 0.25 - d3]))
    # only the values given are substituted
    assert sym.substitute(o3, a2_value=0.6).free_symbols == {a1, d1, sym.theta1, sym.theta2, d3}


def test_latex_matrix():
    text = sym.latex_matrix("T_0^3", sym.cumulative_transforms()[3])
    assert text.startswith("T_0^3 = ")
    assert text.removeprefix("T_0^3 = ") == sp.latex(sym.cumulative_transforms()[3])
    assert r"\theta_{1}" in text and "a_{2}" in text and r"\begin{matrix}" in text


# --- the generated module -------------------------------------------------------------------------
def test_generated_module_equals_a_fresh_derivation():
    committed = pathlib.Path(_codegen.TARGET).read_text(encoding="utf-8")
    assert committed == _codegen.render(), "run python -m scara_course.arm._codegen and commit _generated.py"


def test_codegen_zero_test_agrees_with_simplify():
    # the generator skips simplify when a generic point already shows a difference is not zero
    zero_only_after_simplifying = sp.Matrix(
        [c1**2 + s1**2 - 1, sp.cos(2 * sym.theta2) - 1 + 2 * sp.sin(sym.theta2) ** 2]
    )
    assert _codegen._is_zero_matrix(zero_only_after_simplifying)
    assert _codegen._is_zero_matrix(sym.jacobian(2) - sym.link_point_jacobian("link1").subs(sym.s, 1))
    for nonzero in (
        sp.Matrix([0, a1 - a2]),
        sp.Matrix([c12 - c1 * sp.cos(sym.theta2)]),
        sym.jacobian(3) - sym.jacobian(2),
    ):
        assert not _codegen._is_zero_matrix(nonzero)
        assert sp.simplify(nonzero) != sp.zeros(*nonzero.shape)


# --- symbolic = numeric ----------------------------------------------------------------------------
ARM = Scara(a1=0.45, a2=0.35, d1=0.4)  # a1 != a2: a swap of parameters would show


def _numeric(expr: sp.Matrix, q, s=None) -> np.ndarray:
    values = dict(zip(sym.q, q, strict=True))
    values.update(zip(sym.parameters, ARM.params, strict=True))
    if s is not None:
        values[sym.s] = s
    return np.array(expr.evalf(subs=values), dtype=float)


@pytest.fixture(scope="module")
def random_q():
    rng = np.random.default_rng(0)
    return np.column_stack([rng.uniform(-np.pi, np.pi, 8), rng.uniform(-np.pi, np.pi, 8), rng.uniform(0, 0.4, 8)])


def test_origins_symbolic_equals_numeric(random_q):
    f = sp.lambdify([list(sym.q), sym.parameters], sp.Matrix.vstack(*(o.T for o in sym.origins())), "numpy")
    for q in random_q:
        np.testing.assert_allclose(ARM.origins(q), np.array(f(q, ARM.params), dtype=float), rtol=0, atol=1e-14)
        np.testing.assert_allclose(ARM.end_effector(q), _numeric(sym.origin(3), q)[:, 0], rtol=0, atol=1e-14)


@pytest.mark.parametrize("i", range(4))
def test_jacobian_symbolic_equals_numeric(random_q, i):
    for q in random_q:
        np.testing.assert_allclose(ARM.jacobian(q, i), _numeric(sym.jacobian(i), q), rtol=0, atol=1e-14)


@pytest.mark.parametrize("link", sym.SEGMENTS)
def test_link_point_jacobian_symbolic_equals_numeric(random_q, link):
    rng = np.random.default_rng(1)
    for q in random_q:
        s = float(rng.uniform(0, 1))
        expected = _numeric(sym.link_point_jacobian(link), q, s)
        np.testing.assert_allclose(ARM.link_point_jacobian(q, link, s), expected, rtol=0, atol=1e-14)


def test_body_points_symbolic_equals_numeric(random_q):
    segments = sym.body_segments()
    corners = [segments[name][0] for name in sym.SEGMENTS] + [segments["quill"][1]]
    for q in random_q:
        expected = np.array([_numeric(c, q)[:, 0] for c in corners])
        np.testing.assert_allclose(ARM.body_points(q), expected, rtol=0, atol=1e-14)


def test_frames_symbolic_equals_numeric(random_q):
    """The printed frames (their translations taken from origins_array) are the DH product, in a batch too."""
    frames = sp.Matrix.vstack(*sym.cumulative_transforms())
    batch = gen.frames_array(*random_q.T, *ARM.params)
    for q, printed in zip(random_q, batch, strict=True):
        np.testing.assert_allclose(printed, _numeric(frames, q), rtol=0, atol=1e-14)
        np.testing.assert_array_equal(gen.frames_array(*q, *ARM.params), printed)
