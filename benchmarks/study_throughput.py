"""Runs per second of a study on Dask against a plain loop in one process (issue 14).

    python benchmarks/study_throughput.py [--samples 512] [--chunk 32] [--workers 1 2]

The study: paper-fixed (the seed paper's fixed-base case, 4+4 modes, its default dt = 1e-4 s and
3 s), E, Do and F_B sampled by Latin hypercube (examples/study.toml's distributions). The plain
loop calls ``model.simulate`` with the same samples one after the other in this process (after
one warm-up run) and keeps the same summaries. Each study runs in a fresh output folder; its
time is split into the cluster's start (and the model's shipping and first load on each worker)
and the chunks' run (from the first task submitted to the last part written). Two overheads per
run: Dask's scheduling, (workers x the chunks' wall time - their time inside the workers) / their
time inside the workers; and the worker's, (time inside the workers - the plain loop's) / the plain
loop's (the same runs, slower in a worker process that shares the cores with the scheduler,
the nannies and the client). Prints a table with the machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from dataclasses import replace

import needlegen as ng
from needlegen.studies import load_study, run_study
from needlegen.studies.outputs import summarise
from needlegen.studies.sampling import samples

HERE = os.path.dirname(os.path.abspath(__file__))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=512)
    ap.add_argument("--chunk", type=int, default=32)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = ap.parse_args(argv)
    study = load_study(os.path.join(HERE, "..", "examples", "study.toml"))
    study = replace(study, samples=args.samples, chunk=args.chunk)
    X = samples(study)
    case = ng.load_case(study.case)
    model = ng.load_for_case(case, **study.model)
    model.simulate(case)  # warm-up
    t0 = time.perf_counter()
    for x in X:
        res = model.simulate(case, params=dict(zip(study.names, map(float, x))))
        summarise(res, study.summaries)
    plain = (time.perf_counter() - t0) / len(X)
    print(
        f"needlegen study throughput on {platform.machine()} {platform.processor() or ''}, {os.cpu_count()} cores "
        f"(Python {platform.python_version()}); {len(X)} runs of paper-fixed (ritz-4, dt 1e-4 s, 3 s), chunks of "
        f"{study.chunk}"
    )
    print(f"{'path':<22} {'runs/s':>8} {'ms/run':>8} {'start s':>8} {'scheduling':>11} {'in worker':>10}")
    print(f"{'plain loop':<22} {1 / plain:8.1f} {1e3 * plain:8.2f} {'':>8} {'':>11} {'':>10}")
    for w in args.workers:
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            res = run_study(study, out=out, workers=w, report=False)
            total = time.perf_counter() - t0
        run, inside = res.info["run_seconds"], res.info["worker_seconds"]
        per = run / len(X)
        sched = (w * run - inside) / inside
        slower = (inside / len(X) - plain) / plain
        name = f"study, {w} worker(s)"
        print(f"{name:<22} {1 / per:8.1f} {1e3 * per:8.2f} {total - run:8.2f} {sched:11.1%} {slower:10.1%}")


if __name__ == "__main__":
    main()
