"""Stage 2b, the load plugins: one module per kind of load, registered here.

Every model holds :data:`~needlegen.loads.standard.STANDARD_LOADS` (the seed paper's tip step,
the runtime tip input, gravity); a spec adds its own loads (``ModelSpec(loads=...)``). Adding a
kind: a :class:`~needlegen.loads.base.Load` subclass and one line in :data:`LOADS`, or
:func:`register_load` from outside the package.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import SpecError
from .base import Load
from .formula import LOAD_SYMBOLS, DistributedLoad, PointLoad
from .standard import STANDARD_LOADS, Gravity, TipInput, TipStep
from .tissue import Layer, Tissue

__all__ = [
    "LOADS",
    "LOAD_SYMBOLS",
    "STANDARD_LOADS",
    "DistributedLoad",
    "Gravity",
    "Layer",
    "Load",
    "PointLoad",
    "TipInput",
    "TipStep",
    "Tissue",
    "load_class",
    "load_from_json",
    "register_load",
]

#: load kind -> load plugin
LOADS: dict[str, type[Load]] = {
    TipStep.kind: TipStep,
    TipInput.kind: TipInput,
    Gravity.kind: Gravity,
    PointLoad.kind: PointLoad,
    DistributedLoad.kind: DistributedLoad,
    Tissue.kind: Tissue,
}


def register_load(cls: type[Load], *, replace: bool = False) -> type[Load]:
    """Make load kind ``cls.kind`` available to specs, metadata and case files; returns ``cls``."""
    if not (isinstance(cls, type) and issubclass(cls, Load)) or not cls.kind:
        raise SpecError(f"{cls!r} is not a Load subclass with a kind")
    if cls.kind in LOADS and LOADS[cls.kind] is not cls and not replace:
        raise SpecError(f"load kind {cls.kind!r} is already registered ({LOADS[cls.kind].__name__}); pass replace=True")
    LOADS[cls.kind] = cls
    return cls


def load_class(kind: str) -> type[Load]:
    try:
        return LOADS[kind]
    except (KeyError, TypeError):
        raise SpecError(f"unknown load kind {kind!r}; available: {', '.join(LOADS)}") from None


def load_from_json(d: Mapping[str, Any]) -> Load:
    return load_class(d["kind"]).from_json(d)
