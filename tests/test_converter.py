"""SymPy -> CasADi converter: every supported function kind, and the free-symbol check."""

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from needlegen.codegen.to_casadi import to_casadi
from needlegen.errors import SpecError
from needlegen.spec.expressions import FUNCTIONS, build_casadi, build_sympy, parse

x, y = sp.symbols("x y", real=True)

EXPRS = [
    sp.sin(x),
    sp.cos(x),
    sp.tan(x),
    sp.exp(x),
    sp.log(y),
    sp.sqrt(y),
    sp.sinh(x),
    sp.cosh(x),
    sp.tanh(x),
    sp.asin(x / 3),
    sp.acos(x / 3),
    sp.atan(x),
    sp.atan2(x, y),
    sp.Abs(x),
    sp.sign(x),
    sp.Heaviside(x, sp.S.Half),
    sp.Min(x, y, 0.5),
    sp.Max(x, y),
    x**2,
    x**3,
    x**-1,
    x**-2,
    y ** sp.Rational(1, 2),
    y ** sp.Rational(-1, 2),
    y**1.7,
    y**x,
    sp.pi * x,
    sp.E * x,
    sp.Rational(3, 7) * x,
    sp.Piecewise((x, x > 0.5), (y, x <= -0.5), (x * y, True)),
    sp.Piecewise((1, sp.And(x > 0, y > 1)), (2, sp.Or(x < -1, y < 1.2)), (3, True)),
]


@pytest.mark.parametrize("expr", EXPRS, ids=[str(e) for e in EXPRS])
def test_converter_matches_sympy(expr):
    xs, ys = ca.SX.sym("x"), ca.SX.sym("y")
    (out,) = to_casadi([expr], {x: xs, y: ys})
    f = ca.Function("f", [xs, ys], [out])
    for xv, yv in [(0.3, 1.7), (-0.8, 0.9), (1.2, 2.5), (0.05, 1.1), (-2.0, 1.3)]:
        want = float(expr.subs({x: xv, y: yv}).evalf())
        assert float(f(xv, yv)) == pytest.approx(want, rel=1e-13, abs=1e-14)


def test_undeclared_symbol_is_named():
    z = sp.Symbol("zeta")
    with pytest.raises(SpecError, match="zeta"):
        to_casadi([x + z], {x: ca.SX.sym("x")})


def test_text_formulas_agree_in_both_backends():
    names = {"t", "k"}
    for name, nargs in FUNCTIONS.items():
        text = f"{name}({', '.join(['0.3*t + 0.1'] * nargs)}) * k + 2**t - t/3"
        tree = parse(text, names)
        ts, ks = sp.symbols("t k")
        se = build_sympy(tree, {"t": ts, "k": ks})
        tc, kc = ca.SX.sym("t"), ca.SX.sym("k")
        f = ca.Function("f", [tc, kc], [build_casadi(tree, {"t": tc, "k": kc})])
        for tv in (0.5, 1.5):
            assert float(f(tv, 2.0)) == pytest.approx(float(se.subs({ts: tv, ks: 2.0})), rel=1e-13)


def test_heaviside_is_one_half_at_zero_in_every_backend():
    tree = parse("heaviside(t - 1)", {"t"})
    assert float(build_sympy(tree, {"t": sp.Integer(1)})) == 0.5
    tc = ca.SX.sym("t")
    assert float(ca.Function("f", [tc], [build_casadi(tree, {"t": tc})])(1.0)) == 0.5
    (h,) = to_casadi([sp.Heaviside(x - 1, sp.S.Half)], {x: tc})
    assert float(ca.Function("g", [tc], [h])(np.array(1.0))) == 0.5
