"""Accuracy against step size of the fixed-step integrators, side by side, and the cost of a run.

    python benchmarks/integrators_1khz.py [--models ritz-4 fem-8] [--dts 1e-3 5e-4 2.5e-4 1e-4]
                                          [--cases paper-fixed paper-moving rocking rocking-moving]

Cases: paper-fixed and paper-moving at F_B = 0.05 N, and both with the base rocking by
0.3 sin(2 pi t) rad about y_f (ZYX pitch; issue 9's rotating case). Error: max |Fz - Fz_ref| over t in [1.02, 3] s
divided by the peak |Fz_ref|, against the reference (DOP853 at rtol 1e-10 with restarts at the
step time); tip_z likewise. Each run is timed once after a warm-up run (wall time of
``model.simulate``, output every 1 ms). Prints a table with the machine.
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

import needlegen as ng
from needlegen.simulation.cases import paper_fixed, paper_moving

MODELS = {"ritz-4": dict(modes=4), "ritz-12": dict(modes=12), "fem-8": dict(basis="fem", elements=8)}
ROCKING = ("0", "0.3*sin(2*pi*t)", "0")
CASES = {
    "paper-fixed": lambda: paper_fixed(F_B=0.05),
    "paper-moving": lambda: paper_moving(F_B=0.05),
    "rocking": lambda: paper_fixed(F_B=0.05).with_time(name="rocking", euler_zyx=ROCKING),
    "rocking-moving": lambda: paper_moving(F_B=0.05).with_time(name="rocking-moving", euler_zyx=ROCKING),
}


def _err(res, ref, col: str) -> float:
    sel = ref.t >= 1.02
    a, b = res.column(col), ref.column(col)
    return float(np.max(np.abs(a[sel] - b[sel])) / np.max(np.abs(b)))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", default=["ritz-4", "fem-8"], choices=sorted(MODELS))
    ap.add_argument("--dts", nargs="+", type=float, default=[1e-3, 5e-4, 2.5e-4, 1e-4])
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    args = ap.parse_args(argv)
    print(
        f"needlegen integrators on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}); F_B = 0.05 N, error over [1.02, 3] s / peak"
    )
    print(f"{'model':<8} {'case':<15} {'dt s':>8} {'integrator':<18} {'Fz err':>10} {'tip_z err':>10} {'run ms':>8}")
    for key in args.models:
        model = ng.load(**MODELS[key])
        for case in (CASES[name]() for name in args.cases):
            ref = model.simulate_reference(case)
            for dt in args.dts:
                for method in ("generalised-alpha", "exponential"):
                    model.simulate(case, dt=dt, integrator=method)  # warm-up
                    t0 = time.perf_counter()
                    res = model.simulate(case, dt=dt, integrator=method)
                    ms = 1e3 * (time.perf_counter() - t0)
                    print(
                        f"{key:<8} {case.name:<15} {dt:8.1e} {method:<18} {_err(res, ref, 'Fz'):10.2e} "
                        f"{_err(res, ref, 'tip_z'):10.2e} {ms:8.1f}",
                        flush=True,
                    )


if __name__ == "__main__":
    main()
