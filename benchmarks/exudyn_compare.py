"""needlegen against Exudyn at equal accuracy on the seed paper's fixed-base case (in-process CPU time).

    pip install -e ".[bench]"          # Exudyn, an optional benchmark dependency
    python benchmarks/exudyn_compare.py [--elements 8] [--dts 1e-3 5e-4 2.5e-4 1e-4 5e-5] [--models ritz-4]

The case: paper-fixed at F_B = 0.05 N (a tip step at t_B = 1 s on the 200 mm 18G needle, base
fixed), 3 s. Exudyn 1.13 models it with ANCF cable elements (``Cable2D``: planar, the lateral
plane of the step), clamped at x = 0 by coordinate constraints on position and slope, its
generalised-alpha (spectral radius 0.9, as needlegen's default), and the lateral reaction is the
force of the clamp's lateral constraint. Exudyn's cable has stiffness-proportional damping only,
so both codes run with mu = 0 and kappa = 5e-5 s (bending and axial damping kappa EI, kappa EA).
Its Newton iteration stops on the size of the update (``newtonResidualMode = 1``): with the
residual test and the default tolerances it stops from rest within 80 steps, the needle's axial
stiffness (EA L^2 / EI = 4e6) making the residual's round-off larger than the tolerance.

Error of each run = max |Fz - Fz_converged| over t in [1.02, 3] s / peak |Fz_converged|, each code
against its own converged answer: Exudyn at dt = 1e-5 s, needlegen its exponential step at dt =
1e-4 s, which is exact for a fixed base (it equals the closed-form modal solution to 1e-10 in
tests/test_exponential.py; the DOP853 reference at rtol 1e-10 is itself off by 1.2e-7, and on the
elements' stiff spectrum takes tens of minutes). CPU time: ``time.process_time()`` around
Exudyn's ``SolveDynamic`` (model built before) and around ``model.simulate`` (everything: checks,
trajectory, setup, outputs every 1 ms). At each target error the cheapest run that reaches it, and
the ratio of the two costs.
"""

from __future__ import annotations

import argparse
import platform
import time
import warnings

import numpy as np

import needlegen as ng
from needlegen.simulation.cases import paper_fixed

MODELS = {"ritz-4": dict(modes=4), "fem-8": dict(basis="fem", elements=8)}


def exudyn_run(p: dict, h: float, elements: int, t_end: float = 3.0) -> tuple[float, np.ndarray, np.ndarray]:
    """(CPU seconds, times, lateral base reaction [N]) of Exudyn's ANCF cable at step h [s]."""
    import exudyn as exu
    from exudyn.beams import GenerateStraightLineANCFCable2D
    from exudyn.itemInterface import Cable2D, Force, MarkerNodePosition, SensorObject

    L, E, rho, kappa, F_B, t_B = (p[k] for k in ("L", "E", "rho", "kappa", "F_B", "t_B"))
    A = np.pi / 4 * (p["Do"] ** 2 - p["Di"] ** 2)
    II = np.pi / 64 * (p["Do"] ** 4 - p["Di"] ** 4)
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    cable = Cable2D(
        physicsMassPerLength=rho * A,
        physicsBendingStiffness=E * II,
        physicsAxialStiffness=E * A,
        physicsBendingDamping=kappa * E * II,
        physicsAxialDamping=kappa * E * A,
    )
    nodes, _, _, _, constraints = GenerateStraightLineANCFCable2D(
        mbs,
        [0, 0, 0],
        [L, 0, 0],
        elements,
        cable,
        fixedConstraintsNode0=[1, 1, 0, 1],
        fixedConstraintsNode1=[0, 0, 0, 0],
    )
    tip = mbs.AddMarker(MarkerNodePosition(nodeNumber=nodes[-1]))

    def step_load(mbs, t, load):  # the paper's tip step, H(0) = 1/2 as in needlegen
        return [0.0, F_B * (1.0 if t > t_B else 0.5 if t == t_B else 0.0), 0.0]

    mbs.AddLoad(Force(markerNumber=tip, loadVector=[0, 0, 0], loadVectorUserFunction=step_load))
    sensor = mbs.AddSensor(
        SensorObject(objectNumber=constraints[1], outputVariableType=exu.OutputVariableType.Force, storeInternal=True)
    )
    mbs.Assemble()
    s = exu.SimulationSettings()
    s.timeIntegration.numberOfSteps = int(round(t_end / h))
    s.timeIntegration.endTime = t_end
    s.timeIntegration.verboseMode = 0
    s.timeIntegration.generalizedAlpha.spectralRadius = 0.9
    s.timeIntegration.newton.newtonResidualMode = 1
    s.solutionSettings.writeSolutionToFile = False
    s.solutionSettings.sensorsWritePeriod = 1e-3
    t0 = time.process_time()
    exu.SolveDynamic(mbs, s)
    cpu = time.process_time() - t0
    data = mbs.GetSensorStoredData(sensor)
    return cpu, data[:, 0], data[:, 1]


def _err(t, F, t_ref, F_ref) -> float:
    sel = t >= 1.02
    ref = np.interp(t[sel], t_ref, F_ref)
    return float(np.max(np.abs(F[sel] - ref)) / np.max(np.abs(F_ref)))


def _cheapest(rows, target):
    ok = [r for r in rows if r[2] <= target]
    return min(ok, key=lambda r: r[3]) if ok else None


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--elements", type=int, default=8, help="Exudyn's ANCF cable elements")
    ap.add_argument("--dts", nargs="+", type=float, default=[1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5])
    ap.add_argument("--reference-dt", type=float, default=1e-5)
    ap.add_argument("--models", nargs="+", default=sorted(MODELS), choices=sorted(MODELS))
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore", DeprecationWarning)  # Exudyn's renamed settings
    import exudyn

    case = paper_fixed(F_B=0.05).with_params(mu=0.0)
    print(
        f"needlegen against Exudyn {exudyn.__version__} on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}); paper-fixed, F_B = 0.05 N, mu = 0; CPU s in-process"
    )
    rows = []  # (code, dt, error, cpu s)
    model = ng.load(**MODELS["ritz-4"])
    p = dict(zip(model.param_names, model.parameters(case.params)))
    _, t_ref, F_ref = exudyn_run(p, args.reference_dt, args.elements)
    for dt in args.dts:
        cpu, t, F = exudyn_run(p, dt, args.elements)
        rows.append((f"exudyn ancf-{args.elements}", dt, _err(t, F, t_ref, F_ref), cpu))
    for key in args.models:
        m = ng.load(**MODELS[key])
        ref = m.simulate(case, dt=1e-4, integrator="exponential")  # exact for a fixed base (module docstring)
        for integ in ("generalised-alpha", "exponential"):
            for dt in args.dts:
                m.simulate(case, dt=dt, integrator=integ)  # warm-up
                t0 = time.process_time()
                res = m.simulate(case, dt=dt, integrator=integ)
                cpu = time.process_time() - t0
                rows.append(
                    (f"needlegen {key} {integ}", dt, _err(res.t, res.column("Fz"), ref.t, ref.column("Fz")), cpu)
                )
    print(f"{'code':<38} {'dt s':>8} {'Fz err':>10} {'CPU ms':>9}")
    for code, dt, err, cpu in rows:
        print(f"{code:<38} {dt:8.1e} {err:10.2e} {1e3 * cpu:9.1f}")
    print("\nat equal accuracy (the cheapest run within the target):")
    codes = sorted({r[0] for r in rows}, key=lambda c: [r[0] for r in rows].index(c))
    exu_rows = [r for r in rows if r[0].startswith("exudyn")]
    for target in (1e-2, 1e-3):
        e = _cheapest(exu_rows, target)
        for code in codes[1:]:
            n = _cheapest([r for r in rows if r[0] == code], target)
            if e is None or n is None:
                who = "Exudyn" if e is None else code
                print(f"  {target:.0e}: {code}: {who} reaches no run within the target at these steps")
                continue
            print(
                f"  {target:.0e}: {code} (dt {n[1]:.1e}, {1e3 * n[3]:.1f} ms) vs Exudyn (dt {e[1]:.1e}, "
                f"{1e3 * e[3]:.0f} ms): {e[3] / n[3]:.0f} times faster"
            )


if __name__ == "__main__":
    main()
