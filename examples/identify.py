"""Parameter identification from a measured reaction force, with exact sensitivities.

Simulates the seed paper's fixed-base case with known E, kappa and mu ("truth"), adds white noise
to Fz (the measurement), and recovers the three parameters with scipy.optimize.least_squares from
a wrong initial guess, once with the exact Jacobian of the residuals (forward sensitivities of the
discrete scheme) and once with finite differences (SciPy's '2-point'); prints iterations, model
evaluations and wall time of both.

    python examples/identify.py [--modes 4] [--noise 0.01] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import least_squares

import needlegen as ng

NAMES = ("E", "kappa", "mu")
TRUTH = {"E": 200e9, "kappa": 4.0e-5, "mu": 3.0}
GUESS = {"E": 180e9, "kappa": 6.0e-5, "mu": 5.0}


def measurement(model, case, noise: float, seed: int) -> np.ndarray:
    """Fz of the truth plus white noise of standard deviation noise * peak |Fz| [N]."""
    fz = model.simulate(case.with_params(**TRUTH)).F[:, 2]
    rng = np.random.default_rng(seed)
    return fz + noise * np.abs(fz).max() * rng.standard_normal(fz.size)


def identify(model, case, measured: np.ndarray, jac: str = "exact") -> dict:
    """Least-squares fit of E, kappa, mu to the measured Fz, in log-parameters theta = log(p / guess)
    (positive by construction; the Jacobian column of theta_j is p_j dFz/dp_j)."""
    scale = np.array([GUESS[n] for n in NAMES])
    cache: dict = {}

    def run(theta):
        key = tuple(theta)
        if key not in cache:
            vals = dict(zip(NAMES, np.exp(theta) * scale))
            if jac == "exact":
                res = model.simulate(case.with_params(**vals), sensitivities=list(NAMES))
                J = np.column_stack([res.sens["Fz"][n] * vals[n] for n in NAMES])
            else:
                res, J = model.simulate(case.with_params(**vals)), None
            cache.clear()
            cache[key] = (res.F[:, 2] - measured, J)
        return cache[key]

    t0 = time.perf_counter()
    sol = least_squares(
        lambda th: run(th)[0],
        np.zeros(len(NAMES)),
        jac=(lambda th: run(th)[1]) if jac == "exact" else "2-point",
        method="trf",
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
    )
    wall = time.perf_counter() - t0
    est = dict(zip(NAMES, np.exp(sol.x) * scale))
    return {
        "estimate": est,
        "rel_error": {n: est[n] / TRUTH[n] - 1 for n in NAMES},
        "nfev": int(sol.nfev),
        # model runs: with the exact Jacobian each evaluation carries its sensitivities; with
        # '2-point' every Jacobian costs one extra simulation per parameter
        "simulations": int(sol.nfev + (0 if jac == "exact" else len(NAMES) * (sol.njev or 0))),
        "njev": int(sol.njev) if sol.njev is not None else None,
        "wall_s": wall,
        "success": bool(sol.success),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, default=4)
    ap.add_argument("--noise", type=float, default=0.01, help="noise standard deviation / peak |Fz|")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    model = ng.load(modes=args.modes)
    case = ng.cases.paper_fixed(F_B=0.05)
    measured = measurement(model, case, args.noise, args.seed)
    print(f"truth {TRUTH}, initial guess {GUESS}, noise {args.noise:.1%} of peak |Fz|, {model.model_id}")
    for jac in ("exact", "2-point"):
        r = identify(model, case, measured, jac)
        errs = ", ".join(f"{n} {e:+.2e}" for n, e in r["rel_error"].items())
        print(
            f"{jac:>8} Jacobian: {r['nfev']:3d} residual evaluations, {r['njev']} Jacobians, "
            f"{r['simulations']} simulations, {r['wall_s']:.2f} s; relative errors {errs}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
