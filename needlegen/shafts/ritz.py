"""The Rayleigh-Ritz shaft: orthonormal cantilever bending modes in both transverse planes.

q_f[0:n] bend the shaft along y_f and q_f[n:2n] along z_f, with the modes phi_k(x / L) of
:mod:`needlegen.shafts.cantilever` (dimensionless; q_f in metres). No axial or torsional
flexibility and no rotary inertia of the slopes (Euler-Bernoulli). The symbolic basis is
:class:`needlegen.symbolic.ritz.RitzBasis`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .base import Option, Shaft

__all__ = ["Ritz", "MAX_MODES"]

MAX_MODES = 40


class Ritz(Shaft):
    name = "ritz"
    title = "Rayleigh-Ritz cantilever modes (bending in both planes)"
    options = (Option("modes", 4, "modes per bending plane", low=1, high=MAX_MODES, size=True),)
    bench_sizes = (1, 2, 4, 8, 12)
    id_format = "ritz-n{modes:02d}"

    @property
    def n_elastic(self) -> int:
        return 2 * self.modes

    def describe(self) -> str:
        return f"{self.modes}+{self.modes} modes"

    @property
    def cli_args(self) -> str:
        return f"--modes {self.modes}"

    def coordinate_names(self) -> list[str]:
        n = self.modes
        return [f"y-bending mode {k + 1} [m]" for k in range(n)] + [f"z-bending mode {k + 1} [m]" for k in range(n)]

    def coordinate_families(self) -> list[str]:
        return ["bending-y"] * self.modes + ["bending-z"] * self.modes

    def basis(self, symbolic_invariants: bool = False):
        from ..symbolic.ritz import RitzBasis

        return RitzBasis(self.modes, symbolic_invariants=symbolic_invariants)

    def equations_notes(self, symbol_values: Mapping[Any, float]) -> list[str]:
        n, nf = self.modes, self.n_elastic
        return [
            f"# q{0}..q{n - 1}: bending along y_f; q{n}..q{nf - 1}: bending along z_f [m]",
            "# Section: A_s = pi/4 (Do^2 - Di^2), I_s = pi/64 (Do^4 - Di^4); rho A_s per length; E I_s bending",
            "# Shape invariants (orthonormal cantilever modes phi_k, xi = x/L): a_k = int phi_k, b_k = int xi phi_k,",
            "#   int phi_k phi_l = delta_kl, int phi_k'' phi_l'' = beta_k^4 delta_kl, phi_k(1) = +-2",
            "# Values: " + ", ".join(f"{k} = {v:.12g}" for k, v in symbol_values.items()),
        ]
