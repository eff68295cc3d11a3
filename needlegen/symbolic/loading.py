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
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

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
    Phi: sp.Matrix  #: shape matrix (3, nf)
    u: sp.Matrix  #: position relative to A, in f [m]
    du: sp.Matrix  #: velocity relative to f, in f [m/s]
    r: sp.Matrix  #: absolute position in F [m]
    v: sp.Matrix  #: absolute velocity in F [m/s]
    L: sp.Matrix  #: virtual-displacement map [I, -u~, Phi] (3, 6 + nf)
    weight: Any = 1  #: quadrature weight [m] (distributed loads)
    tangent: sp.Matrix | None = None  #: du/dx in f [-] (tip only, where the basis gives Phi')
    curvature: sp.Matrix | None = None  #: d^2u/dx^2 in f [1/m] (tip only, where the basis gives Phi'')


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
    def u(self) -> sp.Matrix:
        """The position field u(x) = [x, 0, 0] + Phi(x) q_f in shape symbols (for :meth:`integrate`)."""
        return sp.Matrix([self.basis.x, 0, 0]) + self.Phi * self.s.q

    @property
    def Lx(self) -> sp.Matrix:
        """The virtual-displacement field [I, -u~, Phi](x) in shape symbols (for :meth:`integrate`)."""
        return sp.Matrix.hstack(sp.eye(3), -skew(self.u), self.Phi)

    def integrate(self, expr, density: str = "rhoA"):
        """int_0^L w expr dx (w = rho A, rho I, rho J) of a polynomial in x and the shape symbols, exactly."""
        return self.basis.integrate(expr, density)

    def point(
        self, x, Phi: sp.Matrix, weight: Any = 1, dPhi: sp.Matrix | None = None, ddPhi: sp.Matrix | None = None
    ) -> Point:
        s = self.s
        u = sp.Matrix([x, 0, 0]) + Phi * s.q
        du = Phi * s.qd
        r = s.R + s.A * u
        v = s.Rd + s.A * (skew(s.w) * u + du)
        L = sp.Matrix.hstack(sp.eye(3), -skew(u), Phi)
        tangent = None if dPhi is None else sp.Matrix([1, 0, 0]) + dPhi * s.q
        curvature = None if ddPhi is None else ddPhi * s.q
        return Point(x, Phi, u, du, r, v, L, weight, tangent, curvature)

    @property
    def tip(self) -> Point:
        """The tip B (x = L)."""
        if "tip" not in self.cache:
            slope = getattr(self.basis, "Phi_tip_slope", None)
            curv = getattr(self.basis, "Phi_tip_curvature", None)
            self.cache["tip"] = self.point(
                self.length, self.basis.Phi_tip(), dPhi=slope() if slope else None, ddPhi=curv() if curv else None
            )
        return self.cache["tip"]

    def points(self) -> list[Point]:
        """Gauss-Legendre points of the basis for distributed loads, with their weights [m]."""
        if "points" not in self.cache:
            pts = self.basis.load_points(self.quadrature_points)
            self.cache["points"] = [self.point(x, P, w) for x, w, P in pts]
        return self.cache["points"]

    def force(self, point: Point, F_f: sp.Matrix) -> sp.Matrix:
        """Generalised force (6 + nf, 1) of a force F_f (components in f) at ``point``: L^T F_f."""
        return point.L.T * F_f
