"""Shared fixtures and helpers: a models root of the session's own, compiled models, reference formulas.

Isolation: every test session works in its own models root (a temporary folder, exported as
NEEDLEGEN_MODELS so that subprocesses use it too), seeded with copies of the committed models of
generated/; nothing is written into the checkout. Compiled libraries are reused across sessions
from a cache outside the checkout ($NEEDLEGEN_TEST_CACHE, default ~/.cache/needlegen/test-libraries):
a library's name is a key over its sources, compiler, flags and CasADi version, so a cached one
is only ever used for exactly what it was built from. Under pytest-xdist (`-n auto`) the workers
share the controller's root (the store's locks make concurrent generation and builds safe, as for
any two processes), so each model is generated and compiled once a session.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis.configuration import set_hypothesis_home_dir

import needlegen as ng
from needlegen.shafts.cantilever import cantilever_roots

REPO = Path(__file__).resolve().parents[1]
# Hypothesis keeps its examples and constants outside the checkout (its default is ./.hypothesis)
set_hypothesis_home_dir(str(Path.home() / ".cache" / "needlegen" / "hypothesis"))
#: set by the controller for its xdist workers (they inherit its environment)
_SHARED = "NEEDLEGEN_TEST_SESSION_ROOT"
_WORKER = "PYTEST_XDIST_WORKER" in os.environ
_ROOT = (
    Path(os.environ[_SHARED])
    if _WORKER and _SHARED in os.environ
    else Path(tempfile.mkdtemp(prefix="needlegen-test-models-"))
)
_CACHE = Path(os.environ.get("NEEDLEGEN_TEST_CACHE", Path.home() / ".cache" / "needlegen" / "test-libraries"))


def _seed_models_root() -> None:
    for src in sorted((REPO / "generated").iterdir()):
        if not (src / "metadata.json").is_file():
            continue
        dst = _ROOT / src.name
        shutil.copytree(src, dst, ignore=shutil.ignore_patterns("build", ".gitignore"))
        cached = _CACHE / src.name
        for lib in sorted(cached.glob("libmodel-*.so")) if cached.is_dir() else []:
            if lib.with_suffix(".json").exists():  # a library with its build record
                (dst / "build").mkdir(exist_ok=True)
                shutil.copy2(lib, dst / "build" / lib.name)
                shutil.copy2(lib.with_suffix(".json"), dst / "build" / lib.with_suffix(".json").name)


def pytest_configure(config):
    os.environ["NEEDLEGEN_MODELS"] = str(_ROOT)
    if not _WORKER:  # the controller (or a plain session) seeds the root; workers use it
        os.environ[_SHARED] = str(_ROOT)
        _seed_models_root()


def pytest_unconfigure(config):
    # keep the libraries built in this session for the next one, then remove the session's root
    if _WORKER:
        return
    try:
        for d in _ROOT.iterdir():
            build = d / "build"
            if (REPO / "generated" / d.name).is_dir() and build.is_dir():
                (_CACHE / d.name).mkdir(parents=True, exist_ok=True)
                for lib in build.glob("libmodel-*.so"):
                    rec = lib.with_suffix(".json")
                    if rec.exists() and not (_CACHE / d.name / rec.name).exists():
                        shutil.copy2(lib, _CACHE / d.name / lib.name)
                        shutil.copy2(rec, _CACHE / d.name / rec.name)
    except OSError:
        pass
    shutil.rmtree(_ROOT, ignore_errors=True)


@pytest.fixture(scope="session")
def models_root() -> Path:
    """The session's models root (NEEDLEGEN_MODELS)."""
    return _ROOT


def _loader(count: str, **options):
    """n -> the model of ``options`` with ``count`` = n (the shaft's size option), each loaded once."""
    cache: dict[int, ng.Model] = {}

    def get(n: int) -> ng.Model:
        if n not in cache:
            cache[n] = ng.load(**options, **{count: n})
        return cache[n]

    return get


@pytest.fixture(scope="session")
def models():
    return _loader("modes")


@pytest.fixture(scope="session")
def model4(models):
    return models(4)


@pytest.fixture(scope="session")
def fem_models():
    return _loader("elements", basis="fem")


@pytest.fixture(scope="session")
def rfe():
    """n -> the rigid-finite-element model of n elements."""
    return _loader("elements", basis="rfe")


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
    basis = FemBasis(spec.shaft)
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
    """f_k = (beta_k L)^2 sqrt(E I / (rho A L^4)) / (2 pi), k = 1..n (docs/reference-needle.md)."""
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
