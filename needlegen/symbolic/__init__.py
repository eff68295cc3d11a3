"""SymPy side of the pipeline: derivation of the equations of motion. Never imported by the runtime."""

from .derivation import derive
from .virtual_work import DerivedModel

__all__ = ["DerivedModel", "derive"]
