r"""The exponential map of SO(3) for rotation-vector joint coordinates, as polynomials (SymPy).

A joint's relative rotation is R = exp(theta~) with the rotation vector theta (axis times angle
t = |theta|; Rodrigues' formula; Bullo and Murray, 1995; Iserles et al., Acta Numerica 2000):

    R = I + c_0(s) theta~ + c_1(s) theta~^2,
    J_l = I + c_1(s) theta~ + c_2(s) theta~^2     (dR R^T = (J_l dtheta)~: the left Jacobian),

with s = t^2, c_0 = sin t / t, c_1 = (1 - cos t) / t^2, c_2 = (t - sin t) / t^3. These are entire
functions of s; they are written here as their Taylor polynomials in s, so that the generated code
has no division by t and no branch at the straight shaft (t = 0), and its derivatives are exact.
The 10-term series is exact to rounding for joint angles t < 1.5 rad (its remainder is below
1e-16 there; 2e-14 at 2 rad, 2e-10 at pi): a joint turns by the slope change over one cell,
well below that for any N that resolves the shape.

The angular velocity that the joint adds, in the components of the inboard body, is
w_rel = J_l theta_dot, and its rate

    d/dt (J_l theta_dot) = J_l theta_ddot + c_1' s_dot (theta x theta_dot)
                           + c_2' s_dot theta x (theta x theta_dot) + c_2 theta_dot x (theta x theta_dot),

s_dot = 2 theta . theta_dot, c_k' = d c_k / ds (the terms with theta_dot x theta_dot vanish).
"""

from __future__ import annotations

from collections.abc import Callable
from math import factorial

import sympy as sp

__all__ = ["N_TERMS", "exp_coefficients", "series"]

#: terms of the Taylor series in s = t^2 (exact to rounding for joint angles t < 1.5 rad)
N_TERMS = 10


def series(s: sp.Expr, coefficient: Callable[[int], sp.Rational]) -> sp.Expr:
    """sum_k coefficient(k) s^k, k < N_TERMS, in Horner form."""
    out: sp.Expr = sp.S.Zero
    for k in reversed(range(N_TERMS)):
        out = out * s + coefficient(k)
    return out


def _c(m: int, derivative: bool) -> Callable[[int], sp.Rational]:
    """Coefficients of c_m(s) = sum_k (-s)^k / (2k + m + 1)! or of its derivative in s."""
    if not derivative:
        return lambda k: sp.Rational((-1) ** k, factorial(2 * k + m + 1))
    return lambda k: sp.Rational((-1) ** (k + 1) * (k + 1), factorial(2 * k + m + 3))


def exp_coefficients(s: sp.Expr) -> dict[str, sp.Expr]:
    """c0, c1, c2 and the derivatives dc1 = c_1'(s), dc2 = c_2'(s) as polynomials in s (module docstring)."""
    return {
        "c0": series(s, _c(0, False)),
        "c1": series(s, _c(1, False)),
        "c2": series(s, _c(2, False)),
        "dc1": series(s, _c(1, True)),
        "dc2": series(s, _c(2, True)),
    }
