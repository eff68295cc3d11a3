"""Top-level entry points: find, generate and load models."""

from __future__ import annotations

import logging
from pathlib import Path

from .cases import Case
from .runtime import Model
from .spec import ModelSpec
from .store import model_status, models_root

__all__ = ["load", "load_spec", "load_for_case"]

log = logging.getLogger("needlegen")


def load_spec(spec: ModelSpec, *, root: Path | None = None, regenerate: bool = False, generate: bool = True) -> Model:
    """Load the compiled model of ``spec``; generate it first when absent (needs SymPy and a C compiler).

    A stale model (made by another generator version) raises :class:`StaleModelError` unless
    ``regenerate=True``, which rebuilds it.
    """
    root = Path(root) if root else models_root()
    path = root / spec.model_id
    if path.exists() and not regenerate:
        return Model(path)  # refuses a stale or corrupt model, naming the fix
    if path.exists():
        st = model_status(path)
        if st.ok and not st.stale:
            return Model(path)
    elif not generate:
        from .errors import ModelNotFoundError

        raise ModelNotFoundError(
            f"no model {spec.model_id} under {root}; run `needlegen generate {spec.cli_args}`"
        )
    from .pipeline import generate as _generate

    log.info("generating model %s under %s", spec.model_id, root)
    _generate(spec, root=root, force=path.exists())
    return Model(path)


def load(
    basis: str = "ritz",
    modes: int = 4,
    *,
    elements: int = 0,
    segments: tuple[int, ...] = (),
    rotary_inertia: bool = False,
    root: Path | None = None,
    regenerate: bool = False,
) -> Model:
    """The compiled model with the standard loads: ``modes`` cantilever modes per bending plane
    (``basis="ritz"``) or ``elements`` beam elements (``basis="fem"``, optionally ``segments``
    and ``rotary_inertia``, see :class:`~needlegen.spec.ModelSpec`)."""
    return load_spec(_spec(basis, modes, elements, segments, rotary_inertia), root=root, regenerate=regenerate)


def _spec(basis, modes, elements, segments, rotary_inertia, case: Case | None = None) -> ModelSpec:
    if basis == "fem":
        shaft = {"elements": elements or 16, "segments": tuple(segments), "rotary_inertia": rotary_inertia}
    else:
        shaft = {"modes": modes}
    if case is not None:
        return case.model_spec(basis, **shaft)
    return ModelSpec(basis=basis, **shaft)


def load_for_case(
    case: Case,
    basis: str = "ritz",
    modes: int = 4,
    *,
    elements: int = 0,
    segments: tuple[int, ...] = (),
    rotary_inertia: bool = False,
    root: Path | None = None,
    regenerate: bool = False,
) -> Model:
    """The model a case needs (the standard one, or one with the case's compiled-in loads)."""
    spec = _spec(basis, modes, elements, segments, rotary_inertia, case=case)
    return load_spec(spec, root=root, regenerate=regenerate)
