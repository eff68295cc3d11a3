"""The standard loads every model holds: the seed paper's tip step, a runtime tip-force input, gravity."""

from __future__ import annotations

from dataclasses import dataclass

from ..spec.parameters import Parameter
from .base import Load

__all__ = ["TipStep", "TipInput", "Gravity", "STANDARD_LOADS"]


@dataclass(frozen=True)
class TipStep(Load):
    """The seed paper's tip step F_B^f = [0, 0, F_B H(t - t_B)] in f (Martsopoulos et al. 2020, Fig. 2)."""

    kind = "tip-step"

    def parameters(self) -> tuple[Parameter, ...]:
        return (
            Parameter("F_B", "N", 0.5, "magnitude of the paper's tip step load F_B^f = [0, 0, F_B H(t - t_B)]"),
            Parameter("t_B", "s", 1.0, "time of the paper's tip step load"),
        )

    def generalized_force(self, ctx):
        import sympy as sp

        p = ctx.s.p
        return ctx.force(ctx.tip, sp.Matrix([0, 0, p["F_B"] * sp.Heaviside(ctx.s.t - p["t_B"], sp.S.Half)]))


@dataclass(frozen=True)
class TipInput(Load):
    """A tip force u (3,) [N] in F, a runtime input given per step (tissue models computed elsewhere)."""

    kind = "tip-input"

    def generalized_force(self, ctx):
        return ctx.force(ctx.tip, ctx.s.A.T * ctx.s.u)


@dataclass(frozen=True)
class Gravity(Load):
    """Gravity g in F on the shaft (rho A g per length, integrated exactly with the shape invariants) and the hub.

    Q = int rho A Lx^T (A^T g) dx + [m_h A^T g; 0; 0];  V = -(m + m_h) g . R - int rho A (A^T g) . u dx
    (:meth:`~needlegen.symbolic.loading.LoadContext.body_force`; on rigid bodies, at their centres of mass).
    """

    kind = "gravity"

    def parameters(self) -> tuple[Parameter, ...]:
        return (
            Parameter("g_x", "m/s^2", 0.0, "gravity, x component in the inertial frame F"),
            Parameter("g_y", "m/s^2", 0.0, "gravity, y component in F"),
            Parameter("g_z", "m/s^2", 0.0, "gravity, z component in F"),
        )

    def _g(self, ctx):
        import sympy as sp

        p = ctx.s.p
        return sp.Matrix([p["g_x"], p["g_y"], p["g_z"]])

    def generalized_force(self, ctx):
        g_f = ctx.s.A.T * self._g(ctx)
        Q = ctx.body_force(g_f)
        for i in range(3):
            Q[i] += ctx.s.p["m_h"] * g_f[i]
        return Q

    def potential(self, ctx):
        gF = self._g(ctx)
        g_f = ctx.s.A.T * gF
        mass = ctx.shaft_mass + ctx.s.p["m_h"]
        return -(mass * (gF.T * ctx.s.R)[0, 0]) + ctx.body_potential(g_f)


#: The loads of every model, in the order their virtual work is summed.
STANDARD_LOADS: tuple[Load, ...] = (TipStep(), TipInput(), Gravity())
