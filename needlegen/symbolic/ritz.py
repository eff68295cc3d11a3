"""The Rayleigh-Ritz basis on the SymPy side: shape symbols and their shaft integrals.

The elastic displacement field in the floating frame f is u_e(x) = Phi(x) q_f with

    Phi(x) = [[0 ... 0 | 0 ... 0],
              [psi_1 .. psi_n | 0 ... 0],      (bending along y_f: q_f[0:n])
              [0 ... 0 | psi_1 .. psi_n]]      (bending along z_f: q_f[n:2n])

psi_k(x) = phi_k(x / L) the orthonormal cantilever modes of :mod:`needlegen.shafts.cantilever`
(dimensionless; q_f in metres). Integrals over the uniform shaft of rho A times a monomial in x
and the psi_k are the inertia shape invariants (Shabana, *Dynamics of Multibody Systems*, 3rd ed.,
sec. 5.5), evaluated once by quadrature:

    int rho A dx = rho A L,   int rho A x dx = rho A L^2 / 2,   int rho A x^2 dx = rho A L^3 / 3,
    int rho A psi_k dx = rho A L a_k,    int rho A x psi_k dx = rho A L^2 b_k,
    int rho A psi_k psi_l dx = rho A L c_kl  (c = identity: the modes are orthonormal),
    int E I psi_k'' psi_l'' dx = (E I / L^3) k_kl  (k = diag(b_k^4)).

Off-diagonal c_kl and k_kl vanish analytically; their quadrature values (below 1e-12 relative)
are set to exact zeros so that the generated code keeps the structural sparsity.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..errors import SpecError
from ..shafts.cantilever import CantileverModes
from .basis import tube_section

__all__ = ["RitzBasis"]

ZERO_TOL = 1e-12


class RitzBasis:
    """Shape symbols, Phi(x) and the invariant table of ``n`` cantilever modes per plane."""

    rotary_inertia = False

    def __init__(self, n: int, symbolic_invariants: bool = False):
        self.n = n
        self.nf = 2 * n
        self.x = sp.Symbol("x", real=True)
        self.psi = [sp.Symbol(f"psi{k + 1}", real=True) for k in range(n)]
        self.modes = CantileverModes(n)
        inv = self.modes.invariants()
        c, kk = inv["c"].copy(), inv["k"].copy()
        off = ~np.eye(n, dtype=bool)
        c[off & (np.abs(c) < ZERO_TOL)] = 0.0
        scale = np.sqrt(np.outer(np.diag(kk), np.diag(kk)))
        kk[off & (np.abs(kk) < ZERO_TOL * scale)] = 0.0
        self.numeric = {"a": inv["a"], "b": inv["b"], "c": c, "k": kk, "tip": inv["tip"], "tip_slope": inv["tip_slope"]}
        self.symbolic_invariants = symbolic_invariants
        if symbolic_invariants:
            # readable form: a_k, b_k, beta_k named; c = I and k = diag(beta^4) by orthonormality
            a = [sp.Symbol(f"a{k + 1}") for k in range(n)]
            b = [sp.Symbol(f"b{k + 1}") for k in range(n)]
            beta = [sp.Symbol(f"beta{k + 1}") for k in range(n)]
            self.inv = {
                "a": a,
                "b": b,
                "c": sp.eye(n),
                "k": sp.diag(*[bb**4 for bb in beta]),
                "tip": [sp.Integer(int(round(v))) for v in inv["tip"]],  # phi_k(1) = +-2 exactly
            }
            self.symbol_values = {
                **{a[k]: float(inv["a"][k]) for k in range(n)},
                **{b[k]: float(inv["b"][k]) for k in range(n)},
                **{beta[k]: float(self.modes.b[k]) for k in range(n)},
            }
        else:
            to = sp.Float
            self.inv = {
                "a": [to(v) for v in self.numeric["a"]],
                "b": [to(v) for v in self.numeric["b"]],
                "c": sp.Matrix(n, n, lambda i, j: to(c[i, j]) if c[i, j] != 0 else sp.S.Zero),
                "k": sp.Matrix(n, n, lambda i, j: to(kk[i, j]) if kk[i, j] != 0 else sp.S.Zero),
                "tip": [to(v) for v in self.numeric["tip"]],
            }
            self.symbol_values = {}
        self._psi_index = {s: k for k, s in enumerate(self.psi)}

    # ------------------------------------------------------------------ section
    def bind(self, p: dict[str, sp.Symbol]) -> None:
        """Attach the runtime parameters of the uniform shaft (section formulas or, for display, symbols)."""
        self.length = L = p["L"]
        sec = tube_section(p, self.symbolic_invariants)
        self.section = {k: sec[k] for k in ("A", "I", "J", "rhoA", "rhoI", "rhoJ", "EI")}
        self._L = L

    # ------------------------------------------------------------------ fields
    def Theta(self) -> None:
        """No elastic section rotations: bending rotary inertia is neglected, torsion not modelled."""
        return None

    def Phi(self) -> sp.Matrix:
        """Phi(x) (3 x nf) in the shape symbols."""
        n = self.n
        P = sp.zeros(3, self.nf)
        for k in range(n):
            P[1, k] = self.psi[k]
            P[2, n + k] = self.psi[k]
        return P

    def Phi_tip(self) -> sp.Matrix:
        """Phi(L) (3 x nf): psi_k(L) = phi_k(1)."""
        n = self.n
        P = sp.zeros(3, self.nf)
        for k in range(n):
            P[1, k] = self.inv["tip"][k]
            P[2, n + k] = self.inv["tip"][k]
        return P

    def Phi_tip_slope(self) -> sp.Matrix:
        """dPhi/dx at the tip (3 x nf): psi_k'(L) = phi_k'(1) / L (after bind)."""
        n = self.n
        P = sp.zeros(3, self.nf)
        for k in range(n):
            P[1, k] = sp.Float(self.numeric["tip_slope"][k]) / self._L
            P[2, n + k] = sp.Float(self.numeric["tip_slope"][k]) / self._L
        return P

    def Phi_tip_curvature(self) -> sp.Matrix:
        """d^2 Phi/dx^2 at the tip (3 x nf): phi_k''(1) / L^2, which vanishes for cantilever modes (free end)."""
        n = self.n
        P = sp.zeros(3, self.nf)
        for k, v in enumerate(self.modes.eval_exact(1.0, 2)):
            if abs(v) > 1e-9 * float(self.modes.b[k]) ** 2:  # pragma: no cover - zero by the boundary condition
                P[1, k] = P[2, n + k] = sp.Float(v) / self._L**2
        return P

    def Phi_at(self, xi: Sequence[float] | np.ndarray) -> list[sp.Matrix]:
        """Phi at nondimensional points xi (numeric 3 x nf matrices)."""
        out = []
        n = self.n
        for x in np.asarray(xi, dtype=float).tolist():
            vals = self.modes.eval_exact(x)
            P = sp.zeros(3, self.nf)
            for k in range(n):
                P[1, k] = sp.Float(vals[k])
                P[2, n + k] = sp.Float(vals[k])
            out.append(P)
        return out

    def centreline_points(self) -> list[tuple[sp.Expr, sp.Matrix]]:
        """(x, Phi(x)) at 4 n + 1 equally spaced points from A to B (for drawing the deformed shaft)."""
        xi = np.linspace(0.0, 1.0, 4 * self.n + 1)
        return [(sp.Float(v) * self._L, P) for v, P in zip(xi.tolist(), self.Phi_at(xi))]

    def Phi_of(self, x) -> sp.Matrix:
        """Phi at a symbolic arc coordinate x in [0, L] (3 x nf): the modes in the stable form of
        :meth:`needlegen.shafts.cantilever.CantileverModes.eval_exact` (exponentials of non-positive
        arguments only), psi_k(x) = (c_k e^{b_k (xi - 1)} + (1 + s_k) e^{-b_k xi}) / 2 - cos b_k xi
        + s_k sin b_k xi, xi = x / L, with one exponential per mode: e^{b (xi - 1)} = e^{-b} / e^{-b xi}
        (both factors at most 1 in size and each correct to rounding, so the quotient is too)."""
        n = self.n
        xi = x / self._L
        P = sp.zeros(3, self.nf)
        modes = self.modes
        for k, (b, s, cp) in enumerate(zip(modes.b.tolist(), modes.sigma.tolist(), modes._c_plus.tolist())):
            bx = sp.Float(b) * xi
            en = sp.exp(-bx)
            grow = sp.Float(cp * math.exp(-b)) / en
            P[1, k] = P[2, n + k] = (grow + sp.Float(1 + s) * en) / 2 - sp.cos(bx) + sp.Float(s) * sp.sin(bx)
        return P

    def stiffness(self) -> sp.Matrix:
        """K_ff = int E I Phi''^T Phi'' dx (nf x nf), block diagonal over the two planes."""
        Kb = (self.section["EI"] / self._L**3) * self.inv["k"]
        return sp.diag(Kb, Kb)

    # ------------------------------------------------------------------ foreshortening
    def _planes(self, g: np.ndarray, scale) -> sp.Matrix:
        """blockdiag(g, g) * scale (nf x nf): the same slope integrals in both bending planes."""
        n = self.n
        G = sp.zeros(self.nf, self.nf)
        for k in range(n):
            for m in range(n):
                G[k, m] = G[n + k, n + m] = sp.Float(float(g[k, m])) * scale
        return G

    def slope_gram_tip(self) -> sp.Matrix:
        """G(L) = int_0^L Phi'^T Phi' dx [1/m] (the y and z slopes): gam / L per plane."""
        return self._planes(self.modes.slope_integrals()["gam"], 1 / self._L)

    def slope_gram_mass(self) -> tuple[sp.Matrix, sp.Matrix]:
        """(int rho A G dx [kg/m], int rho A x G dx [kg]) = (rho A gam0, rho A L gam1) per plane."""
        si = self.modes.slope_integrals()
        rhoA = self.section["rhoA"]
        return self._planes(si["gam0"], rhoA), self._planes(si["gam1"], rhoA * self._L)

    def slope_gram_points(self, npts: int = 0) -> list[sp.Matrix]:
        """G(x) = int_0^x Phi'^T Phi' ds at the points of :meth:`load_points` (same order) [1/m]."""
        xi, _ = self.load_quadrature(npts)
        at = self.modes.slope_integrals(xi.tolist())["at"]
        return [self._planes(g, 1 / self._L) for g in at]

    def load_points(self, npts: int = 0) -> list[tuple[sp.Expr, sp.Expr, sp.Matrix]]:
        """Quadrature points for distributed loads: (x, weight, Phi(x)), x = xi L."""
        xi, wq = self.load_quadrature(npts)
        return [(sp.Float(xg) * self._L, sp.Float(wg) * self._L, P) for xg, wg, P in zip(xi, wq, self.Phi_at(xi))]

    def load_quadrature(self, npts: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Gauss-Legendre nodes and weights on [0, 1] for distributed loads (0: resolve the last mode)."""
        from ..shafts.cantilever import gauss_legendre

        return gauss_legendre(npts or int(np.ceil(self.modes.b[-1] / 2.0)) + 20, 1)

    # ------------------------------------------------------------------ integration
    def integrate(self, expr: sp.Expr, density: str = "rhoA") -> sp.Expr:
        """int_0^L w expr dx, w = rho A (or rho I, rho J: ``density``), expr a polynomial in x and the psi_k.

        The polynomial is expanded; each monomial x^i psi_k psi_l is replaced by its invariant.
        Raises :class:`SpecError` for a monomial outside the table (degree > 2).
        """
        expr = sp.expand(expr)
        if expr == 0:
            return sp.S.Zero
        groups: dict[tuple, list] = {}
        for term in sp.Add.make_args(expr):
            xp = 0
            ps: list[int] = []
            coeff = []
            for fac in sp.Mul.make_args(term):
                base, e = fac.as_base_exp()
                if base == self.x:
                    xp += int(e)
                elif base in self._psi_index:
                    ps += [self._psi_index[base]] * int(e)
                else:
                    coeff.append(fac)
            groups.setdefault((xp, tuple(sorted(ps))), []).append(sp.Mul(*coeff))
        out = []
        for key in sorted(groups, key=lambda k: (k[0], len(k[1]), k[1])):
            val = self._invariant(key, self.section[density], self._L)
            if val != 0:
                out.append(val * sp.Add(*groups[key]))
        return sp.Add(*out)

    def _invariant(self, key: tuple, rhoA: sp.Expr, L: sp.Expr) -> sp.Expr:
        xp, ps = key
        inv = self.inv
        if not ps:
            return rhoA * L ** (xp + 1) / (xp + 1)
        if len(ps) == 1 and xp == 0:
            return rhoA * L * inv["a"][ps[0]]
        if len(ps) == 1 and xp == 1:
            return rhoA * L**2 * inv["b"][ps[0]]
        if len(ps) == 2 and xp == 0:
            return rhoA * L * inv["c"][ps[0], ps[1]]
        raise SpecError(f"no invariant for the monomial x^{xp} psi{[p + 1 for p in ps]}")  # pragma: no cover
