"""The interface a shaft's symbolic basis gives the derivation.

A basis describes the elastic displacement field u_e(x) = Phi(x) q_f of the shaft in the floating
frame and, where it has them, the elastic section rotations theta_e(x) = Theta(x) q_f: its shape
symbols, Phi and Theta in those symbols, Phi at the tip and at load quadrature points, the
integrals of rho A (rho I, rho J) times monomials in x and the shape symbols (the inertia shape
invariants), the stiffness matrix and, for geometric stiffening, the slope integrals G;
``bind`` attaches the runtime parameters (length, sections, materials).
:func:`needlegen.symbolic.virtual_work.derive` uses nothing else. A shaft plugin
(:class:`needlegen.shafts.base.Shaft`) makes its basis with ``shaft.basis()``.
"""

from __future__ import annotations

from typing import Protocol

import sympy as sp

__all__ = ["ShaftBasis", "tube_section"]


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

    # optional: (x, Phi) from A to B for drawing the shaft (default: A, the load points and B)
    def centreline_points(self) -> list[tuple[sp.Expr, sp.Matrix]]: ...

    # optional, for geometric stiffening (ModelSpec(stiffening=True)); a basis without them refuses it:
    # G(x) = int_0^x (Phi_y'^T Phi_y' + Phi_z'^T Phi_z') ds (nf, nf) [1/m]
    def slope_gram_tip(self) -> sp.Matrix: ...  # G(L)
    def slope_gram_mass(self) -> tuple[sp.Matrix, sp.Matrix]: ...  # int rho A G dx, int rho A x G dx
    def slope_gram_points(self, npts: int = 0) -> list[sp.Matrix]: ...  # G at the load_points(npts)


def tube_section(p: dict[str, sp.Symbol], symbolic: bool = False) -> dict[str, sp.Expr]:
    """The section of the uniform tube: A = pi/4 (Do^2 - Di^2), I = pi/64 (Do^4 - Di^4), J = 2 I and the
    products with rho, E and G = E / (2 (1 + nu)) [SI]; ``symbolic``: A and I as the symbols A_s, I_s
    (for display)."""
    if symbolic:
        A, I = sp.Symbol("A_s", positive=True), sp.Symbol("I_s", positive=True)
    else:
        A = sp.pi / 4 * (p["Do"] ** 2 - p["Di"] ** 2)
        I = sp.pi / 64 * (p["Do"] ** 4 - p["Di"] ** 4)
    J = 2 * I
    rho, E = p["rho"], p["E"]
    G = E / (2 * (1 + p["nu"]))
    return {
        "A": A,
        "I": I,
        "J": J,
        "rhoA": rho * A,
        "rhoI": rho * I,
        "rhoJ": rho * J,
        "EI": E * I,
        "GJ": G * J,
        "EA": E * A,
    }
