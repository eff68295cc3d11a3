"""Stage 2a, the shaft plugins: one module per discretisation, registered here.

Adding a discretisation: a :class:`~needlegen.shafts.base.Shaft` subclass (its options, coordinates,
families and symbolic basis) and one line in :data:`SHAFTS`, or :func:`register_shaft` from
outside the package. Nothing else in needlegen names a shaft.
"""

from __future__ import annotations

from typing import Any

from ..errors import SpecError
from .base import FAMILIES, Option, Shaft
from .fem import BeamElements
from .rfe import RigidElements
from .ritz import Ritz

__all__ = [
    "FAMILIES",
    "SHAFTS",
    "Option",
    "Shaft",
    "Ritz",
    "BeamElements",
    "RigidElements",
    "register_shaft",
    "shaft_class",
    "make_shaft",
]

#: basis name -> shaft plugin
SHAFTS: dict[str, type[Shaft]] = {
    Ritz.name: Ritz,
    BeamElements.name: BeamElements,
    RigidElements.name: RigidElements,
}


def register_shaft(cls: type[Shaft], *, replace: bool = False) -> type[Shaft]:
    """Make ``cls`` available as ``basis=cls.name`` everywhere (spec, CLI, loaders); returns ``cls``."""
    if not (isinstance(cls, type) and issubclass(cls, Shaft)) or not cls.name:
        raise SpecError(f"{cls!r} is not a Shaft subclass with a name")
    if not any(o.size for o in cls.options):
        raise SpecError(f"shaft {cls.name!r} needs one count option (Option(..., size=True))")
    if cls.name in SHAFTS and SHAFTS[cls.name] is not cls and not replace:
        raise SpecError(f"basis {cls.name!r} is already registered ({SHAFTS[cls.name].__name__}); pass replace=True")
    SHAFTS[cls.name] = cls
    return cls


def shaft_class(name: str) -> type[Shaft]:
    try:
        return SHAFTS[name]
    except (KeyError, TypeError):
        raise SpecError(f"unknown basis {name!r}; available: {', '.join(SHAFTS)}") from None


def make_shaft(basis: str | Shaft = "ritz", **options: Any) -> Shaft:
    """A shaft from its basis name and options (or the shaft itself, with options as changes)."""
    if isinstance(basis, Shaft):
        return basis.replace(**options) if options else basis
    cls = shaft_class(basis)
    known = {o.name for o in cls.options}
    for k in options:
        if k not in known:
            owners = [n for n, c in SHAFTS.items() if any(o.name == k for o in c.options)]
            hint = f"; it belongs to basis {' or '.join(repr(o) for o in owners)}" if owners else ""
            raise SpecError(f"{k!r} is not an option of basis {cls.name!r} (its options: {', '.join(known)}){hint}")
    return cls(**options)
