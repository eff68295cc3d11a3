"""A load plugin with an internal state, a memory and output columns, defined outside needlegen.

A Maxwell element (spring k_m in series with a dashpot c_m) holds the tip to a point fixed in the
floating frame, acting along z_f. The dashpot's elongation s is the internal state:

    F_z = -k_m (w_B - s),      c_m ds/dt = k_m (w_B - s),

with w_B the tip's elastic deflection along z_f: a first-order ODE integrated with the shaft.
The memory ``peak`` is the largest w_B the steps have reached (a running maximum, updated between
steps); the outputs are the element's force on the tip [N] and the peak [m]. Registered by the
tests with ``ng.register_load(MaxwellTip)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from needlegen import Load, Parameter


@dataclass(frozen=True)
class MaxwellTip(Load):
    kind = "maxwell-tip"
    state_names = ("s",)
    memory_names = ("peak",)
    output_names = ("maxwell_force", "peak_tip")

    def parameters(self):
        return (
            Parameter("k_m", "N/m", 5.0, "Maxwell spring stiffness"),
            Parameter("c_m", "N s/m", 0.5, "Maxwell dashpot coefficient"),
        )

    def _stretch(self, ctx):
        return ctx.tip.u[2] - ctx.state["s"]

    def generalized_force(self, ctx):
        import sympy as sp

        return ctx.force(ctx.tip, sp.Matrix([0, 0, -ctx.s.p["k_m"] * self._stretch(ctx)]))

    def state_rates(self, ctx):
        return [ctx.s.p["k_m"] / ctx.s.p["c_m"] * self._stretch(ctx)]

    def memory_update(self, ctx):
        import sympy as sp

        return [sp.Max(ctx.memory["peak"], ctx.tip.u[2])]

    def outputs(self, ctx):
        return [-ctx.s.p["k_m"] * self._stretch(ctx), ctx.memory["peak"]]


@dataclass(frozen=True)
class MaxwellTipState(MaxwellTip):
    """The same element without the memory (it has a continuous counterpart: the reference integrator)."""

    kind = "maxwell-tip-state"
    memory_names = ()
    output_names = ("maxwell_force",)

    def outputs(self, ctx):
        return [-ctx.s.p["k_m"] * self._stretch(ctx)]


@dataclass(frozen=True)
class CubicMaxwellTip(MaxwellTip):
    """A nonlinear element: spring force k_m d + k3_m d^3 (d = w_B - s) in series with the dashpot."""

    kind = "cubic-maxwell-tip"
    memory_names = ()
    output_names = ("cubic_force",)

    def parameters(self):
        return (
            Parameter("k_m", "N/m", 5.0, "linear spring stiffness"),
            Parameter("k3_m", "N/m^3", 5.0e4, "cubic spring stiffness"),
            Parameter("c_m", "N s/m", 0.5, "dashpot coefficient"),
        )

    def _force(self, ctx):
        d = self._stretch(ctx)
        return ctx.s.p["k_m"] * d + ctx.s.p["k3_m"] * d**3

    def generalized_force(self, ctx):
        import sympy as sp

        return ctx.force(ctx.tip, sp.Matrix([0, 0, -self._force(ctx)]))

    def state_rates(self, ctx):
        return [self._force(ctx) / ctx.s.p["c_m"]]

    def outputs(self, ctx):
        return [-self._force(ctx)]
