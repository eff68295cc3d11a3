"""The entry points: ``load`` a model (by spec or by shaft options), ``load_for_case``.

One rule for defaults: every option's default is its shaft's (``ng.load(basis="fem")`` and
``ModelSpec(basis="fem")`` are both 16 elements); everything after the spec is keyword-only.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

from .errors import SpecError
from .runtime.model import Model, load_spec
from .shafts.base import Shaft
from .simulation.cases import Case
from .spec.model import ModelSpec

__all__ = ["load", "load_spec", "load_for_case"]


def _spec_of(spec: ModelSpec | Shaft | str | None, options: dict[str, Any], case: Case | None = None) -> ModelSpec:
    if isinstance(spec, ModelSpec):
        if options:
            spec = spec.replace(**options)
        if case is not None:  # the case's loads on this spec's shaft, with its solver options
            solver = (
                "batch_steps",
                "newton_iterations",
                "quadrature_points",
                "linear_solver",
                "sensitivity_directions",
            )
            # stiffening: the case's where its file says (a spec cannot tell its default from a choice),
            # else the spec's
            stiff = spec.stiffening if case.stiffening is None or options.get("stiffening") is not None else None
            return case.model_spec(spec.shaft, stiffening=stiff).replace(**{k: getattr(spec, k) for k in solver})
        return spec
    basis = options.pop("basis", None)
    if spec is not None and basis is not None:
        raise SpecError("give the shaft once: load(spec_or_basis) or load(basis=...), not both")
    shaft = spec if spec is not None else (basis or "ritz")
    if case is not None:
        return case.model_spec(shaft, **options)
    return ModelSpec(shaft=shaft, **options)


def load(
    spec: ModelSpec | Shaft | str | None = None,
    *,
    rebuild: bool = False,
    root: Path | str | None = None,
    regenerate: bool | None = None,
    **options: Any,
) -> Model:
    """The compiled model of ``spec``: a :class:`~needlegen.spec.ModelSpec`, a
    :class:`~needlegen.shafts.base.Shaft`, or a basis name, with shaft and spec options as keywords
    (``load(basis="ritz", modes=4)``, ``load("fem", elements=8)``, ``load(spec)``).

    Generated and compiled on first use (needs SymPy and a C compiler); a stale or corrupt model
    is refused naming the fix unless ``rebuild=True`` (``regenerate`` is its deprecated name).
    """
    return load_spec(_spec_of(spec, dict(options)), root=root, rebuild=_rebuild(rebuild, regenerate))


def load_for_case(
    case: Case,
    spec: ModelSpec | Shaft | str | None = None,
    *,
    rebuild: bool = False,
    root: Path | str | None = None,
    regenerate: bool | None = None,
    **options: Any,
) -> Model:
    """The model a case needs: the standard one, or one with the case's compiled-in loads."""
    return load_spec(_spec_of(spec, dict(options), case=case), root=root, rebuild=_rebuild(rebuild, regenerate))


def _rebuild(rebuild: bool, regenerate: bool | None) -> bool:
    if regenerate is not None:
        warnings.warn("regenerate= is deprecated; use rebuild=", DeprecationWarning, stacklevel=3)
    return bool(rebuild or regenerate)
