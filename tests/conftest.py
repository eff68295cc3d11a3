"""Shared fixtures: compiled models (built once per session from generated/) and helpers."""

from __future__ import annotations

import numpy as np
import pytest

import needlegen as ng
from needlegen.bases.ritz import cantilever_roots


@pytest.fixture(scope="session")
def models():
    cache: dict[int, ng.Model] = {}

    def get(n: int) -> ng.Model:
        if n not in cache:
            cache[n] = ng.load(modes=n)
        return cache[n]

    return get


@pytest.fixture(scope="session")
def model4(models):
    return models(4)


@pytest.fixture(scope="session")
def fem_models():
    cache: dict[int, ng.Model] = {}

    def get(n: int) -> ng.Model:
        if n not in cache:
            cache[n] = ng.load(basis="fem", elements=n)
        return cache[n]

    return get


#: the small model of each basis that the shared (basis-parametrised) tests run on
SHARED = {"ritz": 4, "fem": 4}


@pytest.fixture(scope="session", params=sorted(SHARED))
def basis_model(request, models, fem_models):
    """The small committed model of each basis: ritz-n04 and fem-e04."""
    return models(SHARED["ritz"]) if request.param == "ritz" else fem_models(SHARED["fem"])


def fem_matrices(n: int, values: dict | None = None, segments=(), rotary_inertia: bool = False):
    """(M_ff, K_ff) [kg, N/m] of an n-element shaft, assembled from the element integrals in NumPy.

    The same integrals the generated models use (a test ties them to the compiled matrices); for
    element counts that are not generated (frequency convergence up to N = 32).
    """
    import sympy as sp

    from needlegen.symbolic.fem import FemBasis

    spec = ng.ModelSpec(basis="fem", elements=n, segments=tuple(segments), rotary_inertia=rotary_inertia)
    table = spec.parameter_table()
    vals = {**table.defaults(), **(values or {})}
    basis = FemBasis(spec)
    syms = {nm: sp.Symbol(nm, real=True) for nm in table.names}
    basis.bind(syms)
    sub = {syms[k]: v for k, v in vals.items()}
    M = np.array(basis.elastic_mass().xreplace(sub).evalf(), dtype=float)
    K = np.array(basis.stiffness().xreplace(sub).evalf(), dtype=float)
    return M, K


def section_props(p: dict) -> tuple[float, float]:
    """(rho A [kg/m], E I [N m^2]) from a parameter dict, by the tube formulas."""
    s = ng.section(p["Do"], p["Di"])
    return p["rho"] * s.A, p["E"] * s.I


def euler_bernoulli_hz(p: dict, n: int) -> np.ndarray:
    """f_k = (beta_k L)^2 sqrt(E I / (rho A L^4)) / (2 pi), k = 1..n (shared/reference/needle-18g.md)."""
    rhoA, EI = section_props(p)
    b = cantilever_roots(n)
    return b**2 * np.sqrt(EI / (rhoA * p["L"] ** 4)) / (2 * np.pi)


def base_vector(R=(0, 0, 0), A=np.eye(3), Rd=(0, 0, 0), w=(0, 0, 0), Rdd=(0, 0, 0), al=(0, 0, 0)) -> np.ndarray:
    return np.concatenate([R, np.asarray(A).ravel(), Rd, w, Rdd, al]).astype(float)


def random_rotation(rng) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return quat_to_A(q)


def quat_to_A(e) -> np.ndarray:
    e0, e1, e2, e3 = e
    return np.array(
        [
            [1 - 2 * (e2**2 + e3**2), 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
            [2 * (e1 * e2 + e0 * e3), 1 - 2 * (e1**2 + e3**2), 2 * (e2 * e3 - e0 * e1)],
            [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), 1 - 2 * (e1**2 + e2**2)],
        ]
    )
