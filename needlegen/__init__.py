"""needlegen: real-time floating-frame dynamic models of surgical needles, generated from first principles.

Public API (the runtime never imports SymPy; generation does, on demand)::

    import needlegen as ng
    model = ng.load(basis="ritz", modes=4)           # or ng.load(ng.ModelSpec(...)), ng.load("fem", elements=8)
    res = model.simulate(ng.cases.paper_fixed())

The names below are imported on first use (PEP 562), so ``import needlegen`` (and the command
line's start) costs a few milliseconds; ``ng.load`` brings NumPy, CasADi and the runtime.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from . import _compat
from .errors import (
    CaseError,
    CompilerError,
    ConcurrentUseError,
    CorruptModelError,
    DivergenceError,
    EquilibriumError,
    ExpressionError,
    ModelExistsError,
    ModelNotFoundError,
    NeedlegenError,
    ParameterError,
    SpecError,
    StaleModelError,
    StoreError,
)

if TYPE_CHECKING:
    from .api import load, load_for_case, load_spec
    from .embed import export_c, export_fmu
    from .loads import Load, register_load
    from .loads.formula import DistributedLoad, PointLoad
    from .results.result import SimulationResult
    from .runtime.model import Model, Stepper, identity_base
    from .shafts import BeamElements, Ritz, Shaft, register_shaft
    from .simulation import cases
    from .simulation.cases import Case, case_to_toml, load_case
    from .simulation.equilibrium import Buckling, Equilibrium, buckling, equilibrium, tangent_modes
    from .simulation.sensitivity import MisfitResult, misfit_gradient, simulate_sensitivities
    from .simulation.trajectory import Trajectory
    from .spec.model import BASE_PARAMETERS, ModelSpec
    from .spec.needles import needle_parameters, section
    from .spec.parameters import Parameter
    from .store.folders import list_models, models_root
    from .studies import Study, StudyResult, load_study, read_results
    from .studies import run_study as study

__version__ = "0.1.0"

_compat.install()

#: the public names that are imported on first use, and the module of each
_LAZY: dict[str, str] = {
    **dict.fromkeys(("load", "load_for_case", "load_spec"), ".api"),
    **dict.fromkeys(("export_c", "export_fmu"), ".embed"),
    **dict.fromkeys(("Load", "register_load"), ".loads"),
    **dict.fromkeys(("DistributedLoad", "PointLoad"), ".loads.formula"),
    "SimulationResult": ".results.result",
    **dict.fromkeys(("Model", "Stepper", "identity_base"), ".runtime.model"),
    **dict.fromkeys(("BeamElements", "Ritz", "Shaft", "register_shaft"), ".shafts"),
    "cases": ".simulation.cases",  # the module itself
    **dict.fromkeys(("Case", "case_to_toml", "load_case"), ".simulation.cases"),
    **dict.fromkeys(("Buckling", "Equilibrium", "buckling", "equilibrium", "tangent_modes"), ".simulation.equilibrium"),
    **dict.fromkeys(("MisfitResult", "misfit_gradient", "simulate_sensitivities"), ".simulation.sensitivity"),
    "Trajectory": ".simulation.trajectory",
    **dict.fromkeys(("BASE_PARAMETERS", "ModelSpec"), ".spec.model"),
    **dict.fromkeys(("needle_parameters", "section"), ".spec.needles"),
    "Parameter": ".spec.parameters",
    **dict.fromkeys(("list_models", "models_root"), ".store.folders"),
    **dict.fromkeys(("Study", "StudyResult", "load_study", "read_results"), ".studies"),
    "study": ".studies",  # run_study
}


def __getattr__(name: str) -> Any:
    where = _LAZY.get(name)
    if where is None:
        raise AttributeError(f"module 'needlegen' has no attribute {name!r}")
    module = importlib.import_module(where, __name__)
    value = module if name == "cases" else getattr(module, "run_study" if name == "study" else name)
    globals()[name] = value  # once imported, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted({*__all__, "__version__"})


__all__ = [
    "BASE_PARAMETERS",
    "BeamElements",
    "Buckling",
    "Case",
    "CaseError",
    "CompilerError",
    "ConcurrentUseError",
    "CorruptModelError",
    "DistributedLoad",
    "DivergenceError",
    "Equilibrium",
    "EquilibriumError",
    "ExpressionError",
    "export_c",
    "export_fmu",
    "Load",
    "MisfitResult",
    "Model",
    "ModelExistsError",
    "ModelNotFoundError",
    "ModelSpec",
    "NeedlegenError",
    "Parameter",
    "ParameterError",
    "PointLoad",
    "Ritz",
    "Shaft",
    "SimulationResult",
    "SpecError",
    "StaleModelError",
    "StoreError",
    "Stepper",
    "Study",
    "StudyResult",
    "Trajectory",
    "buckling",
    "case_to_toml",
    "cases",
    "equilibrium",
    "generate",
    "identity_base",
    "list_models",
    "load",
    "load_case",
    "load_for_case",
    "load_spec",
    "load_study",
    "misfit_gradient",
    "models_root",
    "needle_parameters",
    "read_results",
    "register_load",
    "register_shaft",
    "section",
    "simulate_sensitivities",
    "tangent_modes",
    "study",
]


def generate(spec: ModelSpec, **kwargs):
    """Derive, code-generate and compile the model of ``spec`` (:func:`needlegen.codegen.pipeline.generate`)."""
    from .codegen.pipeline import generate as _generate

    return _generate(spec, **kwargs)
