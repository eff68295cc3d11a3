"""needlegen: real-time floating-frame dynamic models of surgical needles, generated from first principles.

Public API (the runtime never imports SymPy; generation does, on demand)::

    import needlegen as ng
    model = ng.load(basis="ritz", modes=4)
    res = model.simulate(ng.cases.paper_fixed())
"""

from __future__ import annotations

from . import cases
from .api import load, load_for_case, load_spec
from .cases import Case, case_to_toml, load_case
from .errors import (
    CaseError,
    CompilerError,
    CorruptModelError,
    DivergenceError,
    ExpressionError,
    ModelExistsError,
    ModelNotFoundError,
    NeedlegenError,
    ParameterError,
    SpecError,
    StaleModelError,
)
from .needles import needle_parameters, section
from .params import BASE_PARAMETERS, Parameter
from .results import SimulationResult
from .runtime import Model, Stepper, identity_base
from .sensitivity import misfit_gradient, simulate_sensitivities
from .spec import DistributedLoad, ModelSpec, PointLoad
from .store import list_models, models_root
from .trajectory import Trajectory

__version__ = "0.1.0"

__all__ = [
    "BASE_PARAMETERS",
    "Case",
    "CaseError",
    "CompilerError",
    "CorruptModelError",
    "DistributedLoad",
    "DivergenceError",
    "ExpressionError",
    "Model",
    "ModelExistsError",
    "ModelNotFoundError",
    "ModelSpec",
    "NeedlegenError",
    "Parameter",
    "ParameterError",
    "PointLoad",
    "SimulationResult",
    "SpecError",
    "StaleModelError",
    "Stepper",
    "Trajectory",
    "case_to_toml",
    "cases",
    "identity_base",
    "list_models",
    "load",
    "load_case",
    "load_for_case",
    "load_spec",
    "misfit_gradient",
    "models_root",
    "needle_parameters",
    "section",
    "simulate_sensitivities",
]


def generate(spec: ModelSpec, **kwargs):
    """Generate (derive, code-generate, compile) the model of ``spec``; see :func:`needlegen.pipeline.generate`."""
    from .pipeline import generate as _generate

    return _generate(spec, **kwargs)


__all__.append("generate")
