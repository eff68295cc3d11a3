"""The shaft bases the derivation knows, and the interface each provides.

A basis describes the elastic displacement field u_e(x) = Phi(x) q_f of the shaft in the floating
frame: its shape symbols, Phi(x) in those symbols, Phi at the tip and at quadrature points, the
integrals of rho A times monomials in x and the shape symbols (the inertia shape invariants), and
the stiffness matrix. :func:`needlegen.symbolic.virtual_work.derive` uses nothing else, so a new
discretisation (finite elements, rigid elements) is a new class here and one entry in
:data:`BASES` (and :data:`needlegen.spec.BASES`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import sympy as sp

from ..errors import SpecError
from ..spec import ModelSpec
from .ritz import RitzBasis

__all__ = ["ShaftBasis", "BASES", "make_basis"]


class ShaftBasis(Protocol):
    n: int
    nf: int
    x: sp.Symbol
    symbol_values: dict

    def Phi(self) -> sp.Matrix: ...  # (3, nf) in the shape symbols
    def Phi_tip(self) -> sp.Matrix: ...  # (3, nf) numeric
    def Phi_at(self, xi) -> list[sp.Matrix]: ...  # numeric (3, nf) at nondimensional points
    def integrate(self, expr: sp.Expr, rhoA: sp.Expr, L: sp.Expr) -> sp.Expr: ...
    def stiffness(self, EI: sp.Expr, L: sp.Expr) -> sp.Matrix: ...
    def load_quadrature(self, npts: int = 0) -> tuple[np.ndarray, np.ndarray]: ...


BASES = {"ritz": lambda spec, symbolic_invariants: RitzBasis(spec.modes, symbolic_invariants=symbolic_invariants)}


def make_basis(spec: ModelSpec, symbolic_invariants: bool = False) -> ShaftBasis:
    try:
        factory = BASES[spec.basis]
    except KeyError:
        raise SpecError(f"no derivation for basis {spec.basis!r}; available: {', '.join(BASES)}") from None
    return factory(spec, symbolic_invariants)
