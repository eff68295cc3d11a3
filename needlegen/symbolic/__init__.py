"""SymPy side of the pipeline: derivation of the equations of motion. Never imported by the runtime."""

from .virtual_work import DerivedModel, derive

__all__ = ["DerivedModel", "derive"]
