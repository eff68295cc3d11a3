"""The finite-element shaft: 3D Euler-Bernoulli frame elements, optionally in segments (stepped needles).

Nodes j = 1..N carry [u, v, w, phi, v', w'] (axial, y and z deflection [m], torsion [rad], slopes
[-]), node-major, so the matrices are banded (half-bandwidth 11) and the Newton matrix is solved
by the symbolic banded LU. Segments (element counts from the clamp) have their own length,
section and material as runtime parameters. The symbolic basis is
:class:`needlegen.symbolic.fem.FemBasis`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import SpecError
from ..spec.parameters import Parameter, segmented_shaft_parameters
from .base import Option, Shaft

__all__ = ["BeamElements", "MAX_ELEMENTS"]

MAX_ELEMENTS = 64
#: the six coordinates of a node, with units
DOF_NAMES = (
    "u (axial) [m]",
    "v (y) [m]",
    "w (z) [m]",
    "phi (torsion) [rad]",
    "v' (slope dv/dx) [-]",
    "w' (slope dw/dx) [-]",
)
#: family of each of the six coordinates of a node
_NODE_FAMILIES = ("axial", "bending-y", "bending-z", "torsion", "bending-y", "bending-z")


class BeamElements(Shaft):
    name = "fem"
    title = "3D Euler-Bernoulli frame elements (axial, torsion, bending; stepped needles)"
    options = (
        Option("elements", 16, "finite elements", low=1, high=MAX_ELEMENTS, size=True),
        Option("segments", (), "element counts per segment from the clamp (empty: uniform)", cli=False),
        Option("rotary_inertia", False, "rotary inertia of the bending slopes (Rayleigh beam)"),
    )
    bench_sizes = (4, 8, 16, 32)
    id_format = "fem-e{elements:02d}"
    sparse_matrices = True

    def check(self) -> None:
        if self.segments and sum(self.segments) != self.elements:
            raise SpecError(
                f"segments {list(self.segments)} hold {sum(self.segments)} elements, "
                f"but elements = {self.elements}; make them add up"
            )

    @property
    def n_segments(self) -> int:
        return len(self.segments) if self.segments else 1

    @property
    def n_elastic(self) -> int:
        return 6 * self.elements

    def describe(self) -> str:
        return f"{self.elements} elements"

    def parameters(self) -> list[Parameter]:
        if self.n_segments == 1:
            return super().parameters()
        return segmented_shaft_parameters(self.n_segments)

    def coordinate_names(self) -> list[str]:
        return [f"node {j} {w}" for j in range(1, self.elements + 1) for w in DOF_NAMES]

    def coordinate_families(self) -> list[str]:
        return [_NODE_FAMILIES[i % 6] for i in range(self.n_elastic)]

    def layout(self) -> dict[str, Any]:
        return {"elements": self.elements, "segments": list(self.segments) or [self.elements]}

    def linear_solver(self, newton_nnz: int) -> str:
        return "lu"  # banded: symbolic LU without pivoting, O(n b^2)

    def basis(self, symbolic_invariants: bool = False):
        from ..symbolic.fem import FemBasis

        return FemBasis(self, symbolic_invariants=symbolic_invariants)

    def equations_notes(self, symbol_values: Mapping[Any, float]) -> list[str]:
        return [
            "# q[6(j-1) + 0..5] = [u_j, v_j, w_j, phi_j, v'_j, w'_j] of node j = 1..N (node 0 clamped)",
            "# Section (one segment): A_s = pi/4 (Do^2 - Di^2), I_s = pi/64 (Do^4 - Di^4), J = 2 I_s, G = E/(2(1+nu))",
            "# Element integrals of linear (axial, torsion) and cubic Hermite (bending) shape functions, exact",
        ]
