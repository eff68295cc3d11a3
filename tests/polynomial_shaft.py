"""A third shaft, defined outside needlegen in one module: polynomial Rayleigh-Ritz functions.

psi_a(x) = (x / L)^(a + 1), a = 1..n, in each bending plane (xi^2, xi^3, ... satisfy the clamp's
conditions psi(0) = psi'(0) = 0). With n >= 2 the static tip-load deflection, a cubic, is exact;
the frequencies are Rayleigh-Ritz upper bounds. The integrals are exact:

    int_0^L rho A x^i psi_a psi_b dx = rho A L^(i+1) / (i + p_a + p_b + 1),   p_a = a + 1,
    int_0^L E I psi_a'' psi_b'' dx = E I / L^3 p_a (p_a - 1) p_b (p_b - 1) / (p_a + p_b - 3).

Registered by the tests with one line, ``ng.register_shaft(Polynomial)``; nothing else in
needlegen is edited for it.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from needlegen.shafts import Option, Shaft


class PolynomialBasis:
    """The SymPy basis (needlegen.symbolic.basis.ShaftBasis) of n polynomial functions per plane."""

    rotary_inertia = False

    def __init__(self, n: int):
        self.n = n
        self.nf = 2 * n
        self.x = sp.Symbol("x", real=True)
        self.psi = [sp.Symbol(f"psi{a + 1}", real=True) for a in range(n)]
        self.power = {s: a + 2 for a, s in enumerate(self.psi)}
        self.symbol_values: dict = {}

    def bind(self, p):
        self.length = L = p["L"]
        A = sp.pi / 4 * (p["Do"] ** 2 - p["Di"] ** 2)
        I = sp.pi / 64 * (p["Do"] ** 4 - p["Di"] ** 4)
        self.section = {"A": A, "I": I, "J": 2 * I, "rhoA": p["rho"] * A, "rhoI": p["rho"] * I}
        self.section["rhoJ"] = 2 * self.section["rhoI"]
        self._EI = p["E"] * I
        self._L = L

    def Phi(self):
        P = sp.zeros(3, self.nf)
        for a, s in enumerate(self.psi):
            P[1, a] = s
            P[2, self.n + a] = s
        return P

    def Theta(self):
        return None

    def Phi_tip(self):
        P = sp.zeros(3, self.nf)
        for a in range(self.n):
            P[1, a] = P[2, self.n + a] = sp.S.One
        return P

    def load_points(self, npts=0):
        xi, w = np.polynomial.legendre.leggauss(npts or self.n + 6)
        out = []
        for xg, wg in zip(((xi + 1) / 2).tolist(), (w / 2).tolist()):
            P = sp.zeros(3, self.nf)
            for a in range(self.n):
                P[1, a] = P[2, self.n + a] = sp.Float(xg ** (a + 2))
            out.append((sp.Float(xg) * self._L, sp.Float(wg) * self._L, P))
        return out

    def integrate(self, expr, density="rhoA"):
        expr = sp.expand(expr)
        out = []
        for term in sp.Add.make_args(expr):
            if term == 0:
                continue
            xp, pw, coeff = 0, 0, []
            for fac in sp.Mul.make_args(term):
                base, e = fac.as_base_exp()
                if base == self.x:
                    xp += int(e)
                elif base in self.power:
                    pw += self.power[base] * int(e)
                else:
                    coeff.append(fac)
            out.append(sp.Mul(*coeff) * self.section[density] * self._L ** (xp + 1) / (xp + pw + 1))
        return sp.Add(*out)

    def stiffness(self):
        n = self.n
        Kb = sp.zeros(n, n)
        for a in range(n):
            for b in range(n):
                pa, pb = a + 2, b + 2
                Kb[a, b] = self._EI / self._L**3 * sp.Rational(pa * (pa - 1) * pb * (pb - 1), pa + pb - 3)
        return sp.diag(Kb, Kb)


class Polynomial(Shaft):
    name = "poly"
    title = "polynomial Ritz functions (x/L)^2, (x/L)^3, ... (a test plugin)"
    options = (Option("terms", 2, "polynomial terms per bending plane", low=1, high=6, size=True),)
    id_format = "poly-t{terms:02d}"

    @property
    def n_elastic(self) -> int:
        return 2 * self.terms

    def coordinate_names(self) -> list[str]:
        n = self.terms
        return [f"y (x/L)^{a + 2} [m]" for a in range(n)] + [f"z (x/L)^{a + 2} [m]" for a in range(n)]

    def coordinate_families(self) -> list[str]:
        return ["bending-y"] * self.terms + ["bending-z"] * self.terms

    def basis(self, symbolic_invariants: bool = False):
        return PolynomialBasis(self.terms)
