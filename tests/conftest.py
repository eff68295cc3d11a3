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
