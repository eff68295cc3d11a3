"""The shaft bases the derivation knows, and the interface each provides.

A basis describes the elastic displacement field u_e(x) = Phi(x) q_f of the shaft in the floating
frame and, where it has them, the elastic section rotations theta_e(x) = Theta(x) q_f: its shape
symbols, Phi and Theta in those symbols, Phi at the tip and at load quadrature points, the
integrals of rho A (rho I, rho J) times monomials in x and the shape symbols (the inertia shape
invariants), and the stiffness matrix; ``bind`` attaches the runtime parameters (length,
sections, materials). :func:`needlegen.symbolic.virtual_work.derive` uses nothing else, so a new
discretisation (finite elements, rigid elements) is a new class here and one entry in
:data:`BASES` (and :data:`needlegen.spec.BASES`).
"""

from __future__ import annotations

from typing import Protocol

import sympy as sp

from ..errors import SpecError
from ..spec import ModelSpec
from .fem import FemBasis
from .ritz import RitzBasis

__all__ = ["ShaftBasis", "BASES", "make_basis"]


class ShaftBasis(Protocol):
    n: int
    nf: int
    x: sp.Symbol
    symbol_values: dict
    length: sp.Expr  # free length L [m] (after bind)
    section: dict  # section properties of a uniform shaft, for display (after bind)
    rotary_inertia: bool

    def bind(self, p: dict[str, sp.Symbol]) -> None: ...
    def Phi(self) -> sp.Matrix: ...  # (3, nf) in the shape symbols
    def Theta(self) -> sp.Matrix | None: ...  # (3, nf) section rotations, or None
    def Phi_tip(self) -> sp.Matrix: ...  # (3, nf) numeric
    def load_points(self, npts: int = 0) -> list[tuple[sp.Expr, sp.Expr, sp.Matrix]]: ...  # (x, weight, Phi)
    def integrate(self, expr: sp.Expr, density: str = "rhoA") -> sp.Expr: ...
    def stiffness(self) -> sp.Matrix: ...


BASES = {
    "ritz": lambda spec, symbolic_invariants: RitzBasis(spec.modes, symbolic_invariants=symbolic_invariants),
    "fem": lambda spec, symbolic_invariants: FemBasis(spec, symbolic_invariants=symbolic_invariants),
}


def make_basis(spec: ModelSpec, symbolic_invariants: bool = False) -> ShaftBasis:
    try:
        factory = BASES[spec.basis]
    except KeyError:
        raise SpecError(f"no derivation for basis {spec.basis!r}; available: {', '.join(BASES)}") from None
    return factory(spec, symbolic_invariants)
