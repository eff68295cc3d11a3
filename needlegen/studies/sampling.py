"""The samples of a study: points of the unit cube, mapped through each parameter's distribution.

Unit samples U (N, d) in (0, 1): Latin hypercube (SciPy's ``qmc.LatinHypercube``), plain random
(NumPy's PCG64), or Saltelli's design for Sobol indices (SALib's ``sobol.sample``, no second-order
indices: N (d + 2) rows); all seeded, so the same study gives the same samples on any machine and
any number of workers. Each column is mapped through the inverse CDF of its parameter's
distribution (SciPy's ``ppf``): uniform(low, high), normal(mean, std), lognormal(median, sigma of
ln x), and the normal truncated to [low, high]. A grid is the Cartesian product of the axes, the
last parameter varying fastest.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .spec import Study, Varied

__all__ = ["unit_samples", "to_values", "samples", "salib_problem"]

#: unit samples are kept this far inside (0, 1), where every inverse CDF is finite
EDGE = 1e-12


def salib_problem(study: Study) -> dict:
    """SALib's problem: the parameters on the unit cube (the distributions are applied after)."""
    return {"num_vars": len(study.parameters), "names": list(study.names), "bounds": [[0.0, 1.0]] * len(study.names)}


def unit_samples(study: Study) -> np.ndarray:
    """U (runs, d) in (0, 1) for a study that is not a grid."""
    d, n = len(study.parameters), study.samples
    if study.method == "lhs":
        from scipy.stats import qmc

        U = qmc.LatinHypercube(d=d, seed=np.random.default_rng(study.seed)).random(n)
    elif study.method == "random":
        U = np.random.default_rng(study.seed).random((n, d))
    elif study.method == "sobol":
        import warnings

        from SALib.sample import sobol as saltelli

        with warnings.catch_warnings():  # SALib warns when N is not a power of 2 (convergence)
            warnings.simplefilter("ignore")
            U = saltelli.sample(salib_problem(study), n, calc_second_order=False, seed=study.seed)
    else:
        raise ValueError(f"no unit samples for method {study.method!r}")
    return np.clip(U, EDGE, 1.0 - EDGE)


def to_values(v: Varied, u: np.ndarray) -> np.ndarray:
    """The parameter's values at the unit samples u (its inverse CDF)."""
    from scipy import stats

    a = v.args
    if v.distribution == "uniform":
        return a[0] + u * (a[1] - a[0])
    if v.distribution == "normal":
        return stats.norm.ppf(u, loc=a[0], scale=a[1])
    if v.distribution == "lognormal":
        return stats.lognorm.ppf(u, s=a[1], scale=a[0])
    if v.distribution == "truncnormal":
        lo, hi = (a[2] - a[0]) / a[1], (a[3] - a[0]) / a[1]
        return stats.truncnorm.ppf(u, lo, hi, loc=a[0], scale=a[1])
    raise ValueError(f"unknown distribution {v.distribution!r}")


def samples(study: Study) -> np.ndarray:
    """X (runs, d): every run's parameter values, in the study's order."""
    if study.method == "grid":
        axes = np.meshgrid(*[np.array(v.values) for v in study.parameters], indexing="ij")
        return np.column_stack([a.ravel() for a in axes])
    U = unit_samples(study)
    return np.column_stack([to_values(v, U[:, j]) for j, v in enumerate(study.parameters)])
