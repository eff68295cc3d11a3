r"""What a load plugin sees during the derivation: the kinematics of loaded points and its own states.

For a material point at arc coordinate x with shape matrix Phi(x) (3 x nf), in the floating frame f
(README, "Frames and signs"):

    u = [x, 0, 0] + Phi q_f          position relative to the clamp A [m],
    du = Phi qd_f                    velocity relative to f [m/s],
    r = R + A u,   v = Rd + A (omega x u + du)     absolute position and velocity in F,
    L = [I_3, -u~, Phi]              virtual displacement delta r_f = L delta z, z = (R_f, pi, q_f),

so a force F_f (components in f) at the point does the virtual work delta W = F_f . L delta z: its
generalised force is Q = L^T F_f (:meth:`LoadContext.force`; Shabana, *Dynamics of Multibody
Systems*, 3rd ed., sec. 5.6). At the tip the context also gives the tangent du/dx = [1, 0, 0] +
Phi'(L) q_f (unnormalised, in f) and the curvature vector d^2u/dx^2 = Phi''(L) q_f, where the
shaft's basis provides Phi' and Phi'' (a follower or bevel-tip force needs the tangent).

With geometric stiffening (``ModelSpec(stiffening=True)``, README "Geometric stiffening") the
axial position of a point carries the foreshortening of the bent shaft,

    u_x = x + Phi_x q_f - 1/2 q_f^T G(x) q_f,   G(x) = int_0^x (Phi_y'^T Phi_y' + Phi_z'^T Phi_z') ds,

so L gains the row -(G(x) q_f)^T in its x component and a force with an axial component F_x
does the work -F_x G(x) q_f . delta q_f: compression softens, tension stiffens (Kane, Ryan and
Banerjee, J. Guidance 10(2), 1987; Padilla and von Flotow, 1992). The tip and the quadrature
points carry it; the fields :attr:`LoadContext.u` and :attr:`LoadContext.Lx` carry it through
symbols G.a.b that :meth:`LoadContext.integrate` maps to int rho A G dx and int rho A x G dx.
A point made by :meth:`LoadContext.point` without ``G`` has no foreshortening.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

from ..errors import SpecError

if TYPE_CHECKING:
    from .basis import ShaftBasis
    from .virtual_work import Symbols

__all__ = ["Point", "LoadContext", "skew"]


def skew(w) -> sp.Matrix:
    """w~ with w~ v = w x v."""
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


@dataclass
class Point:
    """Kinematics of a loaded material point (SymPy; shapes (3, 1) unless noted)."""

    x: Any  #: arc coordinate along the undeformed shaft [m]
    Phi: sp.Matrix | None  #: shape matrix (3, nf) (None on the rigid-finite-element shaft)
    u: sp.Matrix  #: position relative to A, in f [m]
    du: sp.Matrix  #: velocity relative to f, in f [m/s]
    r: sp.Matrix  #: absolute position in F [m]
    v: sp.Matrix  #: absolute velocity in F [m/s]
    L: sp.Matrix  #: virtual-displacement map [I, -u~, Phi] (3, 6 + nf)
    weight: Any = 1  #: quadrature weight [m] (distributed loads)
    tangent: sp.Matrix | None = None  #: du/dx in f [-] (tip only, where the basis gives Phi')
    curvature: sp.Matrix | None = None  #: d^2u/dx^2 in f [1/m] (tip only, where the basis gives Phi'')
    body: int | None = None  #: the rigid body the point is on (rigid-finite-element shaft)


@dataclass
class LoadContext:
    """The derivation's view for one load: symbols, the shaft field, the tip and quadrature points."""

    s: Symbols
    basis: ShaftBasis
    allowed: set[str]  #: names a formula may use
    quadrature_points: int = 0
    index: int = 0  #: the load's position among loads of its kind (for messages)
    state: dict[str, sp.Symbol] = field(default_factory=dict)  #: this load's internal states z
    memory: dict[str, sp.Symbol] = field(default_factory=dict)  #: this load's memory m (value before the step)
    #: tip and quadrature points, shared by the contexts of all loads of a derivation
    cache: dict[str, Any] = field(default_factory=dict)
    #: whether points carry the foreshortening of the bent shaft (geometric stiffening)
    foreshortening: bool = False
    #: whether the load is one of the standard loads (dead forces in f: the tip step, the tip input, gravity)
    standard: bool = False

    @property
    def nf(self) -> int:
        return self.basis.nf

    @property
    def nz(self) -> int:
        return 6 + self.basis.nf

    @property
    def length(self):
        return self.basis.length

    @property
    def Phi(self) -> sp.Matrix:
        """The shape field Phi(x) (3, nf) in the basis' shape symbols (for :meth:`integrate`)."""
        return self.basis.Phi()

    @property
    def _G_field(self) -> sp.Matrix:
        """Symbols G.a.b for the entries of G(x) (symmetric) that :meth:`integrate` can map: those
        where int rho A G dx or int rho A x G dx is not zero."""
        if "G_field" not in self.cache:
            G0, G1 = self._G_mass
            n = self.nf
            G = sp.zeros(n, n)
            for a in range(n):
                for b in range(a, n):
                    if G0[a, b] != 0 or G1[a, b] != 0:
                        G[a, b] = G[b, a] = sp.Symbol(f"G.{a}.{b}", real=True)
            self.cache["G_field"] = G
        return self.cache["G_field"]

    @property
    def u(self) -> sp.Matrix:
        """The position field u(x) = [x, 0, 0] + Phi(x) q_f (- 1/2 q_f^T G(x) q_f along x with
        stiffening) in shape symbols (for :meth:`integrate`)."""
        u = sp.Matrix([self.basis.x, 0, 0]) + self.Phi * self.s.q
        if self.foreshortening:
            u[0] -= sp.Rational(1, 2) * (self.s.q.T * self._G_field * self.s.q)[0, 0]
        return u

    @property
    def Lx(self) -> sp.Matrix:
        """The virtual-displacement field [I, -u~, du/dq_f](x) in shape symbols (for :meth:`integrate`)."""
        dq = self.Phi.copy()
        if self.foreshortening:
            dq[0, :] = dq[0, :] - (self._G_field * self.s.q).T
        return sp.Matrix.hstack(sp.eye(3), -skew(self.u), dq)

    def integrate(self, expr, density: str = "rhoA"):
        """int_0^L w expr dx (w = rho A, rho I, rho J) of a polynomial in x and the shape symbols, exactly.

        With stiffening, terms c_0 G.a.b and c_1 x G.a.b (the foreshortening field) become
        c_0 (int rho A G dx)_ab + c_1 (int rho A x G dx)_ab."""
        if not self.foreshortening:
            return self.basis.integrate(expr, density)
        G = self._G_field
        syms = sorted({e for e in G if e != 0}, key=lambda e: e.name)
        expr = sp.expand(expr)
        rest, out = expr, []
        present = [g for g in syms if g in expr.free_symbols]
        if present and density != "rhoA":
            raise SpecError("the foreshortening field can only be integrated with the density rho A")
        G0, G1 = self._G_mass if present else (sp.zeros(0, 0), sp.zeros(0, 0))
        for g in present:
            c = expr.coeff(g)
            rest = rest - c * g
            c0, c1 = c.coeff(self.basis.x, 0), c.coeff(self.basis.x, 1)
            if sp.expand(c - c0 - c1 * self.basis.x) != 0 or (c0.free_symbols | c1.free_symbols) & self._field_symbols:
                raise SpecError(
                    "the foreshortening field G(x) can only be integrated times 1 or x (not times a shape "
                    "function: that product is of higher order than the model keeps)"
                )
            a, b = (int(v) for v in g.name.split(".")[1:])
            out.append(c0 * G0[a, b] + c1 * G1[a, b])
        return self.basis.integrate(sp.expand(rest), density) + sp.Add(*out)

    @property
    def _field_symbols(self) -> set:
        """The symbols of the fields: the shape functions of Phi and Theta and the G.a.b."""
        if "field_symbols" not in self.cache:
            Theta = self.basis.Theta()
            syms = set(self.Phi.free_symbols) | (set(Theta.free_symbols) if Theta is not None else set())
            self.cache["field_symbols"] = syms | {e for e in self._G_field if e != 0}
        return self.cache["field_symbols"]

    @property
    def _G_mass(self) -> tuple[sp.Matrix, sp.Matrix]:
        if "G_mass" not in self.cache:
            self.cache["G_mass"] = self.basis.slope_gram_mass()
        return self.cache["G_mass"]

    def point(
        self,
        x,
        Phi: sp.Matrix,
        weight: Any = 1,
        dPhi: sp.Matrix | None = None,
        ddPhi: sp.Matrix | None = None,
        G: sp.Matrix | None = None,
    ) -> Point:
        """The kinematics of the material point at x with shape matrix Phi(x) (and, with stiffening,
        its foreshortening matrix G(x); see the module docstring)."""
        s = self.s
        u = sp.Matrix([x, 0, 0]) + Phi * s.q
        du = Phi * s.qd
        dq = Phi
        if G is not None and self.foreshortening:
            Gq = G * s.q
            u[0] -= sp.Rational(1, 2) * (s.q.T * Gq)[0, 0]
            du[0] -= (Gq.T * s.qd)[0, 0]
            dq = Phi.copy()
            dq[0, :] = dq[0, :] - Gq.T
        r = s.R + s.A * u
        v = s.Rd + s.A * (skew(s.w) * u + du)
        L = sp.Matrix.hstack(sp.eye(3), -skew(u), dq)
        tangent = None if dPhi is None else sp.Matrix([1, 0, 0]) + dPhi * s.q
        if tangent is not None and dPhi is not None and G is not None and self.foreshortening:
            slope = dPhi[1:, :] * s.q  # d/dx of -1/2 q^T G(x) q = -1/2 |(v', w')|^2
            tangent[0] -= sp.Rational(1, 2) * (slope.T * slope)[0, 0]
        curvature = None if ddPhi is None else ddPhi * s.q
        return Point(x, Phi, u, du, r, v, L, weight, tangent, curvature)

    def point_at(self, x, weight: Any = 1) -> Point:
        """The material point at a symbolic arc coordinate x in [0, L] (a moving load point, such as the
        part of the shaft inside tissue), from the basis' ``Phi_of(x)``. It carries no foreshortening:
        a force on it does not stiffen the shaft geometrically."""
        Phi_of = getattr(self.basis, "Phi_of", None)
        if Phi_of is None:
            raise SpecError("this shaft's basis gives no shape field at a variable arc coordinate (Phi_of)")
        return self.point(x, Phi_of(x), weight)

    @property
    def tip(self) -> Point:
        """The tip B (x = L)."""
        if "tip" not in self.cache:
            slope = getattr(self.basis, "Phi_tip_slope", None)
            curv = getattr(self.basis, "Phi_tip_curvature", None)
            self.cache["tip"] = self.point(
                self.length,
                self.basis.Phi_tip(),
                dPhi=slope() if slope else None,
                ddPhi=curv() if curv else None,
                G=self.basis.slope_gram_tip() if self.foreshortening else None,
            )
        return self.cache["tip"]

    def points(self) -> list[Point]:
        """Gauss-Legendre points of the basis for distributed loads, with their weights [m]."""
        if "points" not in self.cache:
            pts = self.basis.load_points(self.quadrature_points)
            Gs = self.basis.slope_gram_points(self.quadrature_points) if self.foreshortening else [None] * len(pts)
            self.cache["points"] = [self.point(x, P, w, G=G) for (x, w, P), G in zip(pts, Gs)]
        return self.cache["points"]

    def force(self, point: Point, F_f: sp.Matrix) -> sp.Matrix:
        """Generalised force (6 + nf, 1) of a force F_f (components in f) at ``point``: L^T F_f."""
        return point.L.T * F_f

    @property
    def shaft_mass(self):
        """int rho A dx [kg]."""
        return self.basis.integrate(sp.S.One)

    def body_force(self, g_f: sp.Matrix) -> sp.Matrix:
        """Q of a uniform acceleration field g_f (f components) on the shaft's mass: int rho A Lx^T g_f dx."""
        Qg = self.Lx.T * g_f
        return sp.Matrix([self.integrate(Qg[i]) for i in range(self.nz)])

    def body_potential(self, g_f: sp.Matrix):
        """-int rho A g_f . u dx: the potential of the field relative to A [J]."""
        return -self.integrate((g_f.T * self.u)[0, 0])
