"""The rigid-finite-element shaft: N rigid segments joined by elastic joints, exact large rotations.

Geometrically exact: joint k turns body k relative to body k - 1 by the rotation vector theta_k
(torsion about the segment's axis, bending about its two transverse axes; q in radians), with
springs GJ / Delta, EI / Delta (Delta = L / N) at the cell midpoints, and optionally stretches
along it (EA / Delta; q in metres). The symbolic side is :mod:`needlegen.symbolic.chain` (layout,
convergence) and :mod:`needlegen.symbolic.chain_dynamics` (the recursive equations of motion).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .base import Option, Shaft

__all__ = ["RigidElements", "MAX_RIGID_ELEMENTS"]

MAX_RIGID_ELEMENTS = 64
_JOINT = (
    ("torsion", "torsion [rad]"),
    ("bending-z", "rotation about y (bends along z) [rad]"),
    ("bending-y", "rotation about z (bends along y) [rad]"),
    ("axial", "stretch [m]"),
)


class RigidElements(Shaft):
    name = "rfe"
    title = "rigid finite elements with elastic joints (geometrically exact: large deflection)"
    options = (
        Option("elements", 8, "rigid finite elements (elastic joints)", low=1, high=MAX_RIGID_ELEMENTS, size=True),
        Option("axial", False, "axial flexibility: a stretch per joint (EA / Delta)"),
        Option("rotary_inertia", False, "rotary inertia of the sections in bending (rho I per length)"),
    )
    bench_sizes = (4, 8, 16)
    id_format = "rfe-e{elements:02d}"
    #: geometrically exact: the stiffening of axial loads and spin is in the equations themselves
    geometrically_exact = True
    #: a static Newton update turns no joint by more than this [rad]
    newton_step_limit = 0.3
    #: joint angles where the exponential map's series is exact to rounding [rad]
    max_joint_angle = 1.5

    @property
    def per_joint(self) -> int:
        return 4 if self.axial else 3

    @property
    def n_elastic(self) -> int:
        return self.per_joint * self.elements

    def describe(self) -> str:
        return f"{self.elements} rigid elements"

    def coordinate_names(self) -> list[str]:
        return [f"joint {k} {_JOINT[i][1]}" for k in range(1, self.elements + 1) for i in range(self.per_joint)]

    def coordinate_families(self) -> list[str]:
        return [_JOINT[i][0] for _ in range(self.elements) for i in range(self.per_joint)]

    def state_problem(self, q) -> str:
        import numpy as np

        per = self.per_joint
        th = np.asarray(q, dtype=float).reshape(self.elements, per)[:, :3]
        angle = np.linalg.norm(th, axis=1)
        k = int(np.argmax(angle))
        if angle[k] > self.max_joint_angle:
            return (
                f"joint {k + 1} turns by {angle[k]:.3g} rad, beyond the {self.max_joint_angle} rad where the "
                "rigid-element joints are exact: use more elements"
            )
        return ""

    def linear_solver(self, newton_nnz: int) -> str:
        # the chain's Newton matrix is dense (every joint moves every outboard body); its symmetric part
        # is positive definite (mass plus stiffness), so the symbolic LU without pivoting is stable
        return "lu"

    def basis(self, symbolic_invariants: bool = False):
        from ..symbolic.chain import ChainBasis

        return ChainBasis(self, symbolic_invariants=symbolic_invariants)

    def equations_notes(self, symbol_values: Mapping[Any, float]) -> list[str]:
        per = "[theta_x, theta_y, theta_z" + (", s]" if self.axial else "]")
        return [
            f"# q[{self.per_joint}(k-1) + ...] = {per} of joint k = 1..N at x_k = (k - 1/2) L/N: the rotation vector"
            " of body k relative to body k-1 (exact rotations, exp map)" + (" and its stretch" if self.axial else ""),
            "# springs GJ N/L, EI N/L (EA N/L) per joint; bodies carry the tube's mass and inertia of their piece",
            "# rows: the recursive Newton-Euler form of virtual work; c.* are named intermediates of the recursion",
        ]
