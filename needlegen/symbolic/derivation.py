"""derive(spec): the equations of motion of any shaft, by the kind of its symbolic basis.

A basis with a shape field (Rayleigh-Ritz, finite elements) is derived by the shape invariants of
:mod:`needlegen.symbolic.virtual_work`; a chain of rigid bodies (``kind = "chain"``, the
rigid-finite-element shaft) by the recursion of :mod:`needlegen.symbolic.chain_dynamics`. Both
give a :class:`~needlegen.symbolic.virtual_work.DerivedModel`.
"""

from __future__ import annotations

from ..spec.model import ModelSpec
from .chain_dynamics import derive_chain
from .virtual_work import DerivedModel, derive_field

__all__ = ["derive"]


def derive(spec: ModelSpec, symbolic_invariants: bool = False) -> DerivedModel:
    """The derived equations of ``spec`` (SymPy; ``symbolic_invariants``: named section and shape
    symbols, for display)."""
    if getattr(spec.shaft.basis(symbolic_invariants), "kind", "field") == "chain":
        return derive_chain(spec, symbolic_invariants)
    return derive_field(spec, symbolic_invariants)
