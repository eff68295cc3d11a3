"""Stage 3, SymPy -> CasADi -> C: the model's named functions, its time step, the C text and metadata.

Imports SymPy and CasADi's code generator; the runtime never imports this package.
"""

from __future__ import annotations

import warnings
from typing import Any

#: names that lived in the 0.1 module needlegen.codegen, and where they are now
_MOVED = {
    "write_model": ("needlegen.store.files", "write_model"),
    "CASADI_FILE": ("needlegen.store.files", "CASADI_FILE"),
    "generator_hash": ("needlegen.store.hashing", "generator_hash"),
    "render": ("needlegen.codegen.render", "render"),
    "RenderedModel": ("needlegen.codegen.render", "RenderedModel"),
}


def __getattr__(name: str) -> Any:
    if name in _MOVED:
        import importlib

        module, attr = _MOVED[name]
        warnings.warn(f"needlegen.codegen.{name} is deprecated; use {module}.{attr}", DeprecationWarning, stacklevel=2)
        return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
