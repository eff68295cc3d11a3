"""Deprecated module paths of needlegen 0.1 (a flat package), kept importable for one release.

``import needlegen.params`` still works and returns :mod:`needlegen.spec.parameters`, with a
:class:`DeprecationWarning` naming the new path. The table below is the whole mapping.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings
from types import ModuleType

__all__ = ["MOVED", "install"]

#: old module -> new module (both absolute)
MOVED: dict[str, str] = {
    "needlegen.params": "needlegen.spec.parameters",
    "needlegen.expressions": "needlegen.spec.expressions",
    "needlegen.needles": "needlegen.spec.needles",
    "needlegen.bases": "needlegen.shafts.cantilever",
    "needlegen.bases.ritz": "needlegen.shafts.cantilever",
    "needlegen.symbolic.bases": "needlegen.symbolic.basis",
    "needlegen.equations": "needlegen.symbolic.equations",
    "needlegen.casadi_ops": "needlegen.codegen.linalg",
    "needlegen.to_casadi": "needlegen.codegen.to_casadi",
    "needlegen.integrators": "needlegen.codegen.integrators",
    "needlegen.functions": "needlegen.codegen.functions",
    "needlegen.pipeline": "needlegen.codegen.pipeline",
    "needlegen.build": "needlegen.store.build",
    "needlegen.modal": "needlegen.runtime.modal",
    "needlegen.cases": "needlegen.simulation.cases",
    "needlegen.trajectory": "needlegen.simulation.trajectory",
    "needlegen.simulate": "needlegen.simulation.simulate",
    "needlegen.reference": "needlegen.simulation.reference",
    "needlegen.sensitivity": "needlegen.simulation.sensitivity",
    "needlegen.plotting": "needlegen.results.plotting",
}


class _MovedFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Resolves an old module path to the module at its new path (the same object)."""

    def find_spec(self, fullname, path=None, target=None):  # noqa: ANN001 - importlib protocol
        if fullname not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec) -> ModuleType:  # noqa: ANN001
        new = MOVED[spec.name]
        warnings.warn(f"{spec.name} is deprecated; import {new}", DeprecationWarning, stacklevel=2)
        return importlib.import_module(new)

    def exec_module(self, module: ModuleType) -> None:
        return None


def install() -> None:
    """Put the finder first on sys.meta_path (idempotent)."""
    if not any(isinstance(f, _MovedFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _MovedFinder())
