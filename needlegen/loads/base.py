"""The load plugin interface: what a force on the shaft owns.

A load plugin is a subclass of :class:`Load` registered under its ``kind``
(:func:`needlegen.loads.register_load`). It owns

- its runtime parameters (:meth:`Load.parameters`), its JSON form in the model spec and, when
  it has one, its case-file table (``[[loads.<table>]]``, :meth:`Load.from_case`);
- its virtual work: the generalised force Q (6 + nf) it adds to the equations of motion, built
  from the kinematics of the loaded points that the derivation hands it
  (:class:`needlegen.symbolic.loading.LoadContext`: position, velocity, tangent of the tip and
  of quadrature points, the virtual-displacement map) and, optionally, a potential energy;
- optional **internal states** z (:attr:`Load.state_names`): first-order ODEs dz/dt = g(...)
  (:meth:`Load.state_rates`), integrated with the shaft, implicitly, in the same step (friction
  bristles, viscoelastic tissue, damage);
- optional **discrete memory** m (:attr:`Load.memory_names`), updated after each converged step
  from the new state (:meth:`Load.memory_update`; a tissue track, a ruptured membrane) and
  constant during a step;
- the **named output columns** it adds to results and CSV (:attr:`Load.output_names`,
  :meth:`Load.outputs`).

The derivation methods receive SymPy objects; load modules import SymPy inside them only, so
that the runtime (which rebuilds specs from metadata) never imports it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from ..errors import CaseError, SpecError

if TYPE_CHECKING:
    from ..spec.parameters import Parameter
    from ..symbolic.loading import LoadContext

__all__ = ["Load"]


class Load:
    """A force on the shaft (a plugin). Subclasses are frozen dataclasses or otherwise immutable."""

    #: registry key and the ``kind`` of the load's JSON
    kind: ClassVar[str] = ""
    #: the case-file array of tables this kind reads (``[[loads.<table>]]``), or None
    table: ClassVar[str | None] = None
    #: internal states (first-order ODEs, integrated implicitly with the shaft)
    state_names: tuple[str, ...] = ()
    #: discrete memory (updated between steps)
    memory_names: tuple[str, ...] = ()
    #: output columns added to results and CSV
    output_names: tuple[str, ...] = ()

    # ------------------------------------------------------------------ identity and checks
    def parameters(self) -> tuple[Parameter, ...]:
        """The runtime parameters this load introduces (name, unit, default, doc)."""
        return ()

    def validate(self, symbols: set[str]) -> None:
        """Check the load against the names formulas may use; raise :class:`SpecError`."""

    def to_json(self) -> dict[str, Any]:
        """JSON of the load in the spec (with its ``kind``); the default suits loads without fields."""
        return {"kind": self.kind}

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> Load:
        return cls(**{k: v for k, v in d.items() if k != "kind"})

    @classmethod
    def from_case(cls, table: Mapping[str, Any], where: str) -> Load:
        """The load of one ``[[loads.<table>]]`` entry of a case file; :class:`CaseError` naming ``where``."""
        raise CaseError(f"{where}: loads of kind {cls.kind!r} cannot be given in case files")

    def to_case(self) -> dict[str, Any]:
        """The case-file table of this load (inverse of :meth:`from_case`)."""
        raise SpecError(f"loads of kind {self.kind!r} have no case-file form")  # pragma: no cover

    # ------------------------------------------------------------------ derivation (SymPy)
    def generalized_force(self, ctx: LoadContext):
        """Q (6 + nf, 1): the load's virtual work delta W = Q . delta z, z = (R_f, pi, q_f)."""
        raise NotImplementedError  # pragma: no cover

    def potential(self, ctx: LoadContext):
        """Potential energy of a conservative load [J] (0 for others)."""
        return 0

    def state_rates(self, ctx: LoadContext) -> list:
        """dz/dt for each internal state, in terms of ctx (states in ``ctx.state``)."""
        return []

    def memory_update(self, ctx: LoadContext) -> list:
        """The memory after a converged step, from the new state and the old memory (``ctx.memory``)."""
        return []

    def outputs(self, ctx: LoadContext) -> list:
        """The values of :attr:`output_names` at a state (after the step; ``ctx.memory`` the memory before it)."""
        return []

    def initial_state(self, ctx: LoadContext) -> list:
        """Initial values of the internal states (of t, q, qd, b, p at the start; default 0)."""
        return []

    def initial_memory(self, ctx: LoadContext) -> list:
        """Initial values of the memory (default 0)."""
        return []
