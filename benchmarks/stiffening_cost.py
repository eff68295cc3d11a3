"""What geometric stiffening costs per step: the linear and the stiffened model side by side.

    python benchmarks/stiffening_cost.py [--models ritz-4 fem-4 fem-8] [--steps 20000]

For each shaft, the linear model (the seed paper's) and the stiffened one (``--stiffening``), in
the same process, per step:

- ``ga batch``: the compiled generalised-alpha batch (``batch``, ``batch_steps`` steps a call),
  fixed base;
- ``exp run``: the compiled exponential loop over a 3 s run at 1 ms of a base rocking at
  0.3 sin(2 pi t) rad (``Model.simulate(integrator="exponential")``, so with the remainder at
  every step and the outputs at every step), per step;
- ``step()``: ``Stepper.step()`` from Python (generalised-alpha, dt = 1 ms), per call;
- the C size of the model (the stiffened mass-coupling terms are dense in the modes).

Each figure is the best of 5 repeats after a warm-up (wall time, ``time.perf_counter``). The
issue's target: a 4 + 4 stiffened step within 3 times the linear one.
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

import needlegen as ng
from needlegen.bench import _best, time_batch_step, time_single_step

MODELS = {
    "ritz-4": dict(modes=4),
    "ritz-8": dict(modes=8),
    "fem-4": dict(basis="fem", elements=4),
    "fem-8": dict(basis="fem", elements=8),
}


def exp_run_us(model) -> float:
    case = ng.Case(name="rock", t_end=3.0, dt=1e-3, output_dt=1e-3, euler_zyx=("0", "0.3*sin(2*pi*t)", "0"))
    return _best(lambda: model.simulate(case, integrator="exponential")) / 3000 * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", default=["ritz-4", "fem-4"], choices=list(MODELS))
    ap.add_argument("--steps", type=int, default=20000)
    args = ap.parse_args()
    print(f"# {platform.node()} {platform.machine()} {platform.processor() or ''} python {platform.python_version()}")
    print(f"# {time.strftime('%Y-%m-%d %H:%M:%S')}; microseconds per step, best of 5 after a warm-up")
    head = f"{'model':<16} {'ga batch':>9} {'exp run':>9} {'step()':>9} {'C kB':>8}"
    print(head)
    for name in args.models:
        rows = []
        for stiff in (False, True):
            m = ng.load(stiffening=stiff, **MODELS[name])
            c_kb = sum(f.stat().st_size for f in m.path.glob("model*.c")) / 1024
            rows.append((m.model_id, time_batch_step(m), exp_run_us(m), time_single_step(m, args.steps), c_kb))
        for mid, ga, ex, st, kb in rows:
            print(f"{mid:<16} {ga:9.3f} {ex:9.3f} {st:9.3f} {kb:8.0f}")
        ratio = np.array(rows[1][1:4]) / np.array(rows[0][1:4])
        print(f"{'  ratio':<16} {ratio[0]:9.2f} {ratio[1]:9.2f} {ratio[2]:9.2f}")


if __name__ == "__main__":
    main()
