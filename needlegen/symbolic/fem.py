r"""The finite-element basis: 3D Euler-Bernoulli frame elements of a clamped, possibly stepped shaft.

The shaft [0, L] is cut into N elements, grouped into segments (element counts per segment from
the clamp A); segment k has its own length, section and material, all runtime parameters. The
element e spans [x0_e, x0_e + l_e] with l_e = len_k / n_k in its segment k; xi = (x - x0_e) / l_e.

Nodes j = 0..N, node 0 at the clamp (all its coordinates zero). Node j >= 1 carries six
coordinates, node-major (the assembled matrices are banded, half-bandwidth 11):

    q[6 (j - 1) + 0..5] = [u_j, v_j, w_j, phi_j, v'_j, w'_j]
    axial [m], y deflection [m], z deflection [m], torsion angle about x_f [rad],
    slopes dv/dx and dw/dx [-]   (bending rotations: theta_z = v', theta_y = -w').

Shape functions on an element (Przemieniecki, *Theory of Matrix Structural Analysis*, 1968,
sec. 5.3 and 11.3; Cook et al., *Concepts and Applications of FEA*, 4th ed., sec. 2.4):

    axial and torsion, linear:  N1 = 1 - xi, N2 = xi,
    bending, cubic Hermite:     H1 = 1 - 3 xi^2 + 2 xi^3,  H2 = l (xi - 2 xi^2 + xi^3),
                                H3 = 3 xi^2 - 2 xi^3,      H4 = l (-xi^2 + xi^3),

so the fields in f are u_e(x) = Phi(x) q with rows (u, v, w), and the section rotations are
theta(x) = Theta(x) q with rows (phi, -w', v'). Each global shape function is a symbol here;
:meth:`FemBasis.integrate` maps x^i g_a g_b (i <= 2) to its exact integral, summed over the
elements where both functions live: int_0^1 (x0 + l xi)^i f_a(xi) f_b(xi) l dxi, with the local
polynomials integrated in rational arithmetic (so the invariants are exact and reproducible).
The element stiffness comes from the same integrals of derivatives:

    K = sum_e int ( EA u'^2 + GJ phi'^2 + EI (v''^2 + w''^2) ) dx    (virtual work of the strains),

which reproduces the textbook element matrices (EA/l [[1,-1],[-1,1]], EI/l^3 [[12, 6l, ...]]),
a test checks this. The consistent mass matrix and every FFR inertia invariant come from the
same integrals of rho A, rho I and rho J (:mod:`needlegen.symbolic.virtual_work`).
"""

from __future__ import annotations

from functools import cache
from typing import TYPE_CHECKING

import sympy as sp

from ..errors import SpecError

if TYPE_CHECKING:
    from ..shafts.fem import BeamElements

__all__ = ["FemBasis", "LOCAL"]

_xi = sp.Symbol("xi")
#: Local functions on [0, 1]: name -> (polynomial in xi, power of l that multiplies it).
LOCAL: dict[str, tuple[sp.Expr, int]] = {
    "N1": (1 - _xi, 0),
    "N2": (_xi, 0),
    "H1": (1 - 3 * _xi**2 + 2 * _xi**3, 0),
    "H2": (_xi - 2 * _xi**2 + _xi**3, 1),
    "H3": (3 * _xi**2 - 2 * _xi**3, 0),
    "H4": (-(_xi**2) + _xi**3, 1),
}
# x-derivatives: d/dx = (1/l) d/dxi
for _nm in list(LOCAL):
    _f, _pw = LOCAL[_nm]
    LOCAL["d" + _nm] = (sp.diff(_f, _xi), _pw - 1)
    LOCAL["dd" + _nm] = (sp.diff(_f, _xi, 2), _pw - 2)

#: Global function kinds -> (local function on the element left of the node, on the element right of it).
KINDS = {
    "N": ("N2", "N1"),  # hat function of an axial or torsion node value
    "Hv": ("H3", "H1"),  # Hermite function of a node deflection
    "Hs": ("H4", "H2"),  # Hermite function of a node slope
}
DOF = {"u": 0, "v": 1, "w": 2, "phi": 3, "dv": 4, "dw": 5}


@cache
def _moment(k: int, fa: str | None, fb: str | None) -> sp.Rational:
    """int_0^1 xi^k f_a f_b dxi, exact."""
    e = _xi**k
    for f in (fa, fb):
        if f is not None:
            e = e * LOCAL[f][0]
    return sp.integrate(sp.expand(e), (_xi, 0, 1))


@cache
def _partial(fa: str, fb: str, xg: float) -> sp.Float:
    """int_0^xg f_a f_b dxi (a point inside the element), in rational arithmetic, then rounded."""
    poly = sp.Poly(sp.expand(LOCAL[fa][0] * LOCAL[fb][0]), _xi).integrate()
    return sp.Float(poly.eval(sp.Rational(xg)), 17)


class FemBasis:
    """Global shape symbols, Phi and Theta, exact element integrals and the assembled stiffness."""

    def __init__(self, shaft: BeamElements, symbolic_invariants: bool = False):
        self.N = shaft.elements
        self.n = shaft.elements
        self.nf = 6 * self.N
        self.x = sp.Symbol("x", real=True)
        self.segments = tuple(shaft.segments) if shaft.segments else (self.N,)
        self.rotary_inertia = shaft.rotary_inertia
        self.symbolic_invariants = symbolic_invariants
        self.symbol_values: dict = {}
        # global function symbols g[kind][j], j = 1..N (names with a dot cannot clash with parameters)
        self.g = {kd: {j: sp.Symbol(f"{kd}.{j}", real=True) for j in range(1, self.N + 1)} for kd in KINDS}
        self.gd = {kd: {j: sp.Symbol(f"d{kd}.{j}", real=True) for j in range(1, self.N + 1)} for kd in KINDS}
        self._info: dict[sp.Symbol, tuple[str, int, bool]] = {}
        for kd in KINDS:
            for j in range(1, self.N + 1):
                self._info[self.g[kd][j]] = (kd, j, False)
                self._info[self.gd[kd][j]] = (kd, j, True)
        self.bound = False

    # ------------------------------------------------------------------ sections
    def bind(self, p: dict[str, sp.Symbol]) -> None:
        """Attach the runtime parameters: element lengths, positions and section properties."""
        S = len(self.segments)
        self.length = p["L"]
        if S == 1:
            lens = [p["L"]]
            mats = [{nm: p[nm] for nm in ("Do", "Di", "E", "nu", "rho")}]
        else:
            lens = [p[f"len_{k}"] for k in range(1, S)]
            lens.append(p["L"] - sp.Add(*lens))
            mats = [{nm: p[f"{nm}_{k}"] for nm in ("Do", "Di", "E", "nu", "rho")} for k in range(1, S + 1)]
        self.seg_sections = []
        for k, m in enumerate(mats):
            if self.symbolic_invariants and S == 1:
                A, I = sp.Symbol("A_s", positive=True), sp.Symbol("I_s", positive=True)
            else:
                A = sp.pi / 4 * (m["Do"] ** 2 - m["Di"] ** 2)
                I = sp.pi / 64 * (m["Do"] ** 4 - m["Di"] ** 4)
            J = 2 * I
            G = m["E"] / (2 * (1 + m["nu"]))
            self.seg_sections.append(
                {
                    "A": A,
                    "I": I,
                    "J": J,
                    "rhoA": m["rho"] * A,
                    "rhoI": m["rho"] * I,
                    "rhoJ": m["rho"] * J,
                    "EA": m["E"] * A,
                    "EI": m["E"] * I,
                    "GJ": G * J,
                    "length": lens[k],
                }
            )
        self.elem = []  # (l_e, x0_e, section)
        x0 = sp.S.Zero
        for k, ne in enumerate(self.segments):
            sec = self.seg_sections[k]
            le = sec["length"] / ne
            for i in range(ne):
                self.elem.append((le, x0 + i * le, sec))
            x0 = x0 + sec["length"]
        self.section = dict(self.seg_sections[0]) if S == 1 else {}
        self._cache: dict = {}
        self.bound = True

    # ------------------------------------------------------------------ fields
    def idx(self, j: int, dof: str) -> int:
        """Index in q of coordinate ``dof`` (u, v, w, phi, dv, dw) of node j (1..N)."""
        return 6 * (j - 1) + DOF[dof]

    def Phi(self) -> sp.Matrix:
        P = sp.zeros(3, self.nf)
        for j in range(1, self.N + 1):
            P[0, self.idx(j, "u")] = self.g["N"][j]
            P[1, self.idx(j, "v")] = self.g["Hv"][j]
            P[1, self.idx(j, "dv")] = self.g["Hs"][j]
            P[2, self.idx(j, "w")] = self.g["Hv"][j]
            P[2, self.idx(j, "dw")] = self.g["Hs"][j]
        return P

    def Theta(self) -> sp.Matrix:
        """Section rotations in f: torsion phi always; the bending rotations (-w', v') with rotary inertia."""
        P = sp.zeros(3, self.nf)
        for j in range(1, self.N + 1):
            P[0, self.idx(j, "phi")] = self.g["N"][j]
            if self.rotary_inertia:
                P[1, self.idx(j, "w")] = -self.gd["Hv"][j]
                P[1, self.idx(j, "dw")] = -self.gd["Hs"][j]
                P[2, self.idx(j, "v")] = self.gd["Hv"][j]
                P[2, self.idx(j, "dv")] = self.gd["Hs"][j]
        return P

    def Phi_tip(self) -> sp.Matrix:
        P = sp.zeros(3, self.nf)
        for r, dof in enumerate("uvw"):
            P[r, self.idx(self.N, dof)] = sp.S.One
        return P

    def Phi_tip_slope(self) -> sp.Matrix:
        """dPhi/dx at the tip (3 x nf): u' of the last (linear) element, the node slopes v', w'."""
        P = sp.zeros(3, self.nf)
        le = self.elem[-1][0]
        P[0, self.idx(self.N, "u")] = 1 / le
        if self.N > 1:
            P[0, self.idx(self.N - 1, "u")] = -1 / le
        P[1, self.idx(self.N, "dv")] = sp.S.One
        P[2, self.idx(self.N, "dw")] = sp.S.One
        return P

    def Phi_tip_curvature(self) -> sp.Matrix:
        """d^2 Phi/dx^2 at the tip (3 x nf): the Hermite functions' second derivatives at the last element's end."""
        P = sp.zeros(3, self.nf)
        le = self.elem[-1][0]
        for j, side in ((self.N - 1, 1), (self.N, 0)):  # left node: right-side functions, right node: left-side
            if j == 0:
                continue
            for row, (dof, slope) in ((1, ("v", "dv")), (2, ("w", "dw"))):
                for d, kd in ((dof, "Hv"), (slope, "Hs")):
                    f, pw = LOCAL["dd" + KINDS[kd][side]]
                    P[row, self.idx(j, d)] = f.subs(_xi, 1) * le**pw
        return P

    def element_Phi(self, e: int, xi) -> sp.Matrix:
        """Phi (3 x nf) at the local coordinate ``xi`` (a number or a SymPy expression in [0, 1]) of element e."""
        le = self.elem[e][0]
        P = sp.zeros(3, self.nf)
        for j, side in ((e, 1), (e + 1, 0)):  # left node uses its right-side function
            if j == 0:
                continue
            vals = {}
            for kd in KINDS:
                f, pw = LOCAL[KINDS[kd][side]]
                val = f.subs(_xi, xi)
                vals[kd] = (sp.Float(float(val)) if val.is_number else val) * le**pw
            P[0, self.idx(j, "u")] = vals["N"]
            P[1, self.idx(j, "v")] = vals["Hv"]
            P[1, self.idx(j, "dv")] = vals["Hs"]
            P[2, self.idx(j, "w")] = vals["Hv"]
            P[2, self.idx(j, "dw")] = vals["Hs"]
        return P

    def load_points(self, npts: int = 0) -> list[tuple[sp.Expr, sp.Expr, sp.Matrix]]:
        """Gauss-Legendre points per element: (x, weight, Phi(x)) with symbolic element lengths.

        ``npts`` points per element (0: 4, exact for cubic loads times cubic shape functions).
        """
        from ..shafts.cantilever import gauss_legendre

        xi, wq = gauss_legendre(npts or 4, 1)
        out = []
        for e, (le, x0, _sec) in enumerate(self.elem):
            for xg, wg in zip(xi.tolist(), wq.tolist()):
                out.append((x0 + sp.Float(xg) * le, sp.Float(wg) * le, self.element_Phi(e, sp.Float(xg))))
        return out

    def centreline_points(self) -> list[tuple[sp.Expr, sp.Matrix]]:
        """(x, Phi(x)) at the quarter points of every element and the tip (for drawing the deformed shaft)."""
        out = []
        for e, (le, x0, _sec) in enumerate(self.elem):
            for xi in (0.0, 0.25, 0.5, 0.75):
                out.append((x0 + sp.Float(xi) * le, self.element_Phi(e, sp.Float(xi))))
        le, x0, _sec = self.elem[-1]
        out.append((x0 + le, self.element_Phi(self.N - 1, sp.Float(1.0))))
        return out

    def Phi_of(self, x) -> sp.Matrix:
        """Phi at a symbolic arc coordinate x in [0, L] (3 x nf): each entry piecewise over the elements
        (a Piecewise on x; the element ends are runtime parameters)."""
        local = [self.element_Phi(e, (x - x0) / le) for e, (le, x0, _sec) in enumerate(self.elem)]
        ends = [x0 + le for le, x0, _sec in self.elem]
        P = sp.zeros(3, self.nf)
        for i in range(3):
            for j in range(self.nf):
                live = [e for e in range(self.N) if local[e][i, j] != 0]
                if not live:
                    continue
                pieces = [(sp.S.Zero, x < ends[live[0] - 1])] if live[0] > 0 else []
                pieces += [(local[e][i, j], x < ends[e] if e < self.N - 1 else True) for e in live]
                if live[-1] < self.N - 1:
                    pieces.append((sp.S.Zero, True))
                P[i, j] = sp.Piecewise(*pieces)
        return P

    # ------------------------------------------------------------------ integration
    def _local(self, sym: sp.Symbol, e: int) -> str | None:
        """Name of the local function of global function ``sym`` on element e, or None (zero there)."""
        kd, j, deriv = self._info[sym]
        if e == j - 1:
            name = KINDS[kd][0]
        elif e == j:
            name = KINDS[kd][1]
        else:
            return None
        return ("d" + name) if deriv else name

    def _elements_of(self, syms: tuple[sp.Symbol, ...]) -> range | list[int]:
        if not syms:
            return range(self.N)
        es = None
        for s in syms:
            j = self._info[s][1]
            mine = {e for e in (j - 1, j) if e < self.N}
            es = mine if es is None else es & mine
        return sorted(es or ())

    def _element_integral(self, e: int, xp: int, syms: tuple[sp.Symbol, ...], density: str) -> sp.Expr:
        le, x0, sec = self.elem[e]
        local = [self._local(s, e) for s in syms]
        fs = [f for f in local if f is not None]
        if len(fs) != len(local):
            return sp.S.Zero
        pw = sum(LOCAL[f][1] for f in fs) + 1  # + 1: dx = l dxi
        fa = fs[0] if fs else None
        fb = fs[1] if len(fs) > 1 else None
        # (x0 + l xi)^xp = sum_k C(xp, k) x0^(xp - k) l^k xi^k
        tot = sp.Add(*[sp.binomial(xp, k) * x0 ** (xp - k) * le**k * _moment(k, fa, fb) for k in range(xp + 1)])
        return sec[density] * le**pw * tot

    def integrate(self, expr: sp.Expr, density: str = "rhoA") -> sp.Expr:
        """int_0^L w(x) expr dx with w = rho A, rho I or rho J (``density``) per element.

        ``expr`` is a polynomial in x and the global shape symbols of degree <= 2 in the symbols.
        """
        if not self.bound:  # pragma: no cover
            raise SpecError("FemBasis.bind(p) must be called before integrate")
        expr = sp.sympify(expr)
        if expr == 0:
            return sp.S.Zero
        # expand in a sparse polynomial ring (much faster than Expr.expand for these bilinear forms)
        gens = sorted(expr.free_symbols, key=lambda s: s.name)
        if not gens:
            gens = [self.x]
        R = sp.polys.rings.ring(gens, sp.QQ)[0]
        poly = R.from_expr(expr)
        shape_pos = [i for i, g in enumerate(gens) if g in self._info]
        x_pos = [i for i, g in enumerate(gens) if g == self.x]
        other = [i for i, g in enumerate(gens) if g not in self._info and g != self.x]
        groups: dict[tuple, list] = {}
        for monom, coeff in poly.terms():
            xp = sum(monom[i] for i in x_pos)
            ps: list[sp.Symbol] = []
            for i in shape_pos:
                ps += [gens[i]] * monom[i]
            if len(ps) > 2:
                raise SpecError(f"no invariant for a product of {len(ps)} shape functions")  # pragma: no cover
            c = sp.Rational(coeff.numerator, coeff.denominator) if coeff != 1 else sp.S.One
            rest = sp.Mul(c, *[gens[i] ** monom[i] for i in other if monom[i]])
            key = (xp, tuple(sorted(ps, key=lambda s: s.name)))
            groups.setdefault(key, []).append(rest)
        out = []
        for key in sorted(groups, key=lambda k: (k[0], len(k[1]), [s.name for s in k[1]])):
            val = self._invariant(key, density)
            if val != 0:
                out.append(val * sp.Add(*groups[key]))
        return sp.Add(*out)

    def _invariant(self, key: tuple, density: str) -> sp.Expr:
        ck = (key, density)
        if ck not in self._cache:
            xp, syms = key
            self._cache[ck] = sp.Add(*[self._element_integral(e, xp, syms, density) for e in self._elements_of(syms)])
        return self._cache[ck]

    # ------------------------------------------------------------------ stiffness
    def stiffness(self) -> sp.Matrix:
        """K_ff from the strain energy: EA u'^2 + GJ phi'^2 + EI (v''^2 + w''^2), element by element."""
        K = sp.zeros(self.nf, self.nf)
        fields = (
            ((("u", "N"),), "d", "EA"),
            ((("phi", "N"),), "d", "GJ"),
            ((("v", "Hv"), ("dv", "Hs")), "dd", "EI"),
            ((("w", "Hv"), ("dw", "Hs")), "dd", "EI"),
        )
        return self._assemble(K, fields)

    def elastic_mass(self) -> sp.Matrix:
        """M_ff = int rho A Phi^T Phi + Theta^T diag(rho J, rho I, rho I) Theta dx, element by element.

        The same matrix as the elastic block of the derivation's mass matrix (which integrates the
        expanded products instead); kept as an independent assembly for the tests and for frequency
        studies at element counts that are not generated.
        """
        M = sp.zeros(self.nf, self.nf)
        fields = [
            ((("u", "N"),), "", "rhoA"),
            ((("v", "Hv"), ("dv", "Hs")), "", "rhoA"),
            ((("w", "Hv"), ("dw", "Hs")), "", "rhoA"),
            ((("phi", "N"),), "", "rhoJ"),
        ]
        if self.rotary_inertia:
            fields += [((("v", "Hv"), ("dv", "Hs")), "d", "rhoI"), ((("w", "Hv"), ("dw", "Hs")), "d", "rhoI")]
        return self._assemble(M, fields)

    def _assemble(self, Mat: sp.Matrix, fields) -> sp.Matrix:
        for e, (le, _x0, sec) in enumerate(self.elem):
            for dofs, prefix, weight in fields:
                ent = []
                for j, side in ((e, 1), (e + 1, 0)):
                    if j == 0:
                        continue
                    for dof, kd in dofs:
                        ent.append((self.idx(j, dof), prefix + KINDS[kd][side]))
                for ia, fa in ent:
                    for ib, fb in ent:
                        pw = LOCAL[fa][1] + LOCAL[fb][1] + 1
                        Mat[ia, ib] += sec[weight] * le**pw * _moment(0, fa, fb)
        return Mat

    # ------------------------------------------------------------------ foreshortening
    def _slope_functions(self, e: int) -> list[tuple[int, str]]:
        """(index in q, local derivative function) of the slopes v' and w' on element e, plane by plane."""
        out = []
        for plane in (("v", "dv"), ("w", "dw")):
            for j, side in ((e, 1), (e + 1, 0)):  # left node: its right-side functions
                if j == 0:
                    continue
                out += [
                    (self.idx(j, plane[0]), "d" + KINDS["Hv"][side]),
                    (self.idx(j, plane[1]), "d" + KINDS["Hs"][side]),
                ]
        return out

    def _slope_gram(self, weights) -> sp.Matrix:
        """sum_e int_0^1 c_e(xi) Phi'^T Phi' l dxi over the y and z slopes, with c_e = sum_k c_ek xi^k
        (``weights(e)`` gives the c_ek); exact, from the local polynomials."""
        G = sp.zeros(self.nf, self.nf)
        for e, (le, _x0, _sec) in enumerate(self.elem):
            coeffs = weights(e)
            fn = self._slope_functions(e)
            half = len(fn) // 2
            for plane in (fn[:half], fn[half:]):
                for ia, fa in plane:
                    for ib, fb in plane:
                        pw = LOCAL[fa][1] + LOCAL[fb][1] + 1
                        val = sp.Add(*[c * _moment(k, fa, fb) for k, c in enumerate(coeffs)])
                        G[ia, ib] += le**pw * val
        return G

    def slope_gram_tip(self) -> sp.Matrix:
        """G(L) = int_0^L (v'-slopes^T v'-slopes + w'-slopes^T w'-slopes) dx [1/m]: the element geometric
        stiffness matrices per unit axial force (Przemieniecki 1968, sec. 15.2), assembled."""
        return self._slope_gram(lambda e: [sp.S.One])

    def slope_gram_mass(self) -> tuple[sp.Matrix, sp.Matrix]:
        """(int rho A G dx [kg/m], int rho A x G dx [kg]), by parts: int_0^L W_i(s) Phi'^T Phi' ds with
        W_i(s) = int_s^L rho A x^i dx (the mass, and its first moment, outboard of s)."""
        outboard0, outboard1 = [], []
        m0 = m1 = sp.S.Zero
        for le, x0, sec in reversed(self.elem):
            outboard0.append(m0)
            outboard1.append(m1)
            m0 = m0 + sec["rhoA"] * le
            m1 = m1 + sec["rhoA"] * ((x0 + le) ** 2 - x0**2) / 2
        outboard0.reverse()
        outboard1.reverse()

        def w0(e):
            le, _x0, sec = self.elem[e]
            return [sec["rhoA"] * le + outboard0[e], -sec["rhoA"] * le]

        def w1(e):
            le, x0, sec = self.elem[e]
            ra = sec["rhoA"]
            return [ra * ((x0 + le) ** 2 - x0**2) / 2 + outboard1[e], -ra * x0 * le, -ra * le**2 / 2]

        return self._slope_gram(w0), self._slope_gram(w1)

    def slope_gram_points(self, npts: int = 0) -> list[sp.Matrix]:
        """G(x) at the points of :meth:`load_points` (same order) [1/m]: the whole elements inboard of
        the point and the part of its own element up to it."""
        from ..shafts.cantilever import gauss_legendre

        xi, _ = gauss_legendre(npts or 4, 1)
        out = []
        inboard = sp.zeros(self.nf, self.nf)
        for e, (le, _x0, _sec) in enumerate(self.elem):
            fn = self._slope_functions(e)
            half = len(fn) // 2
            for xg in xi.tolist():
                G = inboard.copy()
                for plane in (fn[:half], fn[half:]):
                    for ia, fa in plane:
                        for ib, fb in plane:
                            pw = LOCAL[fa][1] + LOCAL[fb][1] + 1
                            G[ia, ib] += le**pw * _partial(fa, fb, xg)
                out.append(G)
            inboard += self._slope_gram(lambda k, e=e: [sp.S.One] if k == e else [])
        return out

    def node_positions(self) -> list[sp.Expr]:
        """x of nodes 0..N [m] (symbolic in the segment lengths)."""
        return [sp.S.Zero] + [x0 + le for le, x0, _ in self.elem]
