"""What a study's results say: summary statistics of each output, and global sensitivity indices.

Statistics over the runs that succeeded: count, mean, standard deviation, minimum, the 5, 50 and
95 % quantiles, maximum (NumPy's linear quantiles). Sobol indices (first-order S1 and total ST,
with their 95 % bootstrap confidence half-widths) of each output with respect to each varied
parameter, for a study sampled with Saltelli's design (``method = "sobol"``), by SALib's
estimator (Saltelli 2002, Jansen 1999 for the total index; SALib's ``sobol.analyze``). The
indices are of the inputs' distributions, since the unit samples are mapped through them; every
run must have succeeded (a failed run leaves no value to attribute).
"""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .execute import StudyResult
    from .spec import Study

__all__ = ["statistics", "sobol_indices", "study_sobol"]


def statistics(res: StudyResult) -> dict[str, dict[str, float | int]]:
    """Per summary output: n, mean, std, min, p05, p50, p95, max over the successful runs."""
    ok = res.ok
    out: dict[str, dict[str, float | int]] = {}
    for s in res.study.summaries:
        v = np.asarray(res.columns[s], dtype=float)[ok]
        v = v[np.isfinite(v)]
        if v.size == 0:
            out[s] = {"n": 0}
            continue
        q = np.quantile(v, [0.05, 0.5, 0.95])
        out[s] = {
            "n": int(v.size),
            "mean": float(np.mean(v)),
            "std": float(np.std(v, ddof=1)) if v.size > 1 else 0.0,
            "min": float(np.min(v)),
            "p05": float(q[0]),
            "p50": float(q[1]),
            "p95": float(q[2]),
            "max": float(np.max(v)),
        }
    return out


def sobol_indices(problem: dict, Y: np.ndarray, seed: int = 0) -> dict[str, np.ndarray]:
    """S1, S1_conf, ST, ST_conf (each (d,)) of outputs Y at Saltelli's samples of ``problem``."""
    from SALib.analyze import sobol

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        Si = sobol.analyze(problem, np.asarray(Y, dtype=float), calc_second_order=False, seed=seed)
    return {k: np.asarray(Si[k], dtype=float) for k in ("S1", "S1_conf", "ST", "ST_conf")}


def study_sobol(study: Study, res: StudyResult) -> tuple[dict[str, dict[str, np.ndarray]], str]:
    """The Sobol indices of every summary of a Sobol study, or ({}, why not)."""
    from .sampling import salib_problem

    if study.method != "sobol":
        return {}, "Sobol indices need method = 'sobol' (Saltelli's design)"
    if not np.all(res.ok):
        return {}, f"Sobol indices need every run; {int(np.sum(~res.ok))} failed"
    return {s: sobol_indices(salib_problem(study), res.columns[s], study.seed) for s in study.summaries}, ""
