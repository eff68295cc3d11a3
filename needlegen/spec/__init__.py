"""Stage 1, what to generate: the model spec (:mod:`.model`), the runtime parameters (:mod:`.parameters`),
safe formulas (:mod:`.expressions`) and needle presets (:mod:`.needles`).

The plugins (shafts, loads) build on the parameters and formulas; the model spec builds on the
plugins, so this package's names are resolved on first use rather than imported here.
"""

from __future__ import annotations

from typing import Any

__all__ = ["BASE_PARAMETERS", "DistributedLoad", "ModelSpec", "Parameter", "ParameterTable", "PointLoad"]
#: names resolved from the model module (the last five as in needlegen 0.1's needlegen.spec)
_MODEL: tuple[str, ...] = ("BASE_PARAMETERS", "ModelSpec", "DistributedLoad", "PointLoad", "BASES", "MAX_MODES")
_MODEL += ("MAX_ELEMENTS", "LOAD_SYMBOLS")


def __getattr__(name: str) -> Any:
    if name in _MODEL:
        from . import model

        return getattr(model, name)
    if name in ("Parameter", "ParameterTable"):
        from . import parameters

        return getattr(parameters, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
