"""Cost and accuracy of the rigid-finite-element shaft against the linear shafts, side by side in one run.

    python benchmarks/rfe_cost.py                    # rfe 4 8 16 against fem 1 2 4 8 and ritz 4
    python benchmarks/rfe_cost.py --rfe 4 8 16 32 --portable --rounds 3
    python benchmarks/rfe_cost.py --rfe 4 8 --fem 2 8

For each model: microseconds per step inside the compiled batch (each timing the best of 5 after
a warm-up, and the best of ``--rounds`` rounds over all models in turn, so that a slow phase of a
shared machine does not fall on one model only): at rest (:func:`needlegen.bench.time_batch_step`,
dt = 1e-4 s) and through the paper's 0.5 N load step at dt = 1 ms and the oscillation after it
(:func:`needlegen.bench.time_paper_step`, which includes the steps where a chain shaft refreshes
its Newton iteration; with the largest relative residual of those steps); with ``--portable``
also at rest for a library built for the baseline x86-64 (``NEEDLEGEN_PORTABLE=1``) beside the
default x86-64-v3 one; the C size, and its accuracy

- at 0.05 N (linear regime): the static tip deflection against P L^3 / (3 EI) and the first
  bending frequency against Euler-Bernoulli;
- at 0.5 N (the seed paper's load, a third of the length): the static tip deflection against the
  elastica and the in-plane frequency of the loaded needle against small vibrations about the
  elastica (both from tests/test_rfe.py, solved by shooting).

Run from the repository root. Models are generated on first use (rfe: 10 s to several minutes).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import needlegen as ng  # noqa: E402
from needlegen.bench import time_batch_step, time_paper_step  # noqa: E402
from needlegen.simulation.cases import load_case  # noqa: E402
from needlegen.store.build import host_flags  # noqa: E402
from tests.test_rfe import elastica, linearised_elastica_hz  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rfe", type=int, nargs="+", default=[4, 8, 16])
    ap.add_argument("--fem", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--ritz", type=int, nargs="+", default=[4])
    ap.add_argument("--portable", action="store_true", help="also time a baseline-x86-64 build of each model")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of timings over all models (best kept)")
    args = ap.parse_args()
    s = ng.section(1.27e-3, 0.84e-3)
    rhoA, EI, L = 8000.0 * s.A, 193e9 * s.I, 0.2
    f_eb = 3.5160152 / (2 * np.pi) * np.sqrt(EI / (rhoA * L**4))
    zB = elastica(0.5, EI, L)[1]
    f_loaded = linearised_elastica_hz(0.5, rhoA, EI, L, 20.0, 35.0)
    case = load_case("paper-fixed")
    models = [("rfe", {"elements": n}) for n in args.rfe]
    models += [("fem", {"elements": n}) for n in args.fem] + [("ritz", {"modes": n}) for n in args.ritz]
    print(f"rigid finite elements against the linear shafts on {platform.machine()}, {platform.python_version()}")
    print(f"flags: {' '.join(host_flags())} (portable: -fPIC)")
    print(f"references: P L^3/(3 EI), f1 {f_eb:.4f} Hz; elastica tip {zB * 1e3:.3f} mm, loaded f1 {f_loaded:.4f} Hz")
    cols = ("model", "nf", "rest us", "paper us", "max res", "portable", "C kB")
    cols += ("tip 0.05N", "f1 0.05N", "tip 0.5N", "f1 0.5N")
    print(" ".join(f"{c:>{w}}" for c, w in zip(cols, (10, 4, 8, 8, 8, 8, 7, 10, 9, 9, 9))))
    loaded, portable = [], []
    for basis, kw in models:
        if args.portable:
            os.environ["NEEDLEGEN_PORTABLE"] = "1"
            portable.append(ng.load(basis=basis, **kw))
            del os.environ["NEEDLEGEN_PORTABLE"]
        loaded.append(ng.load(basis=basis, **kw))
    nan = float("nan")
    times = [[np.inf, np.inf, nan, np.inf if args.portable else nan] for _ in models]
    for _ in range(args.rounds):
        for i, m in enumerate(loaded):
            paper, res = time_paper_step(m)
            t = times[i]
            t[0], t[1], t[2] = min(t[0], time_batch_step(m)), min(t[1], paper), res
            if args.portable:
                t[3] = min(t[3], time_batch_step(portable[i]))
    for m, (us, paper_us, res, portable_us) in zip(loaded, times):
        kb = sum(f.stat().st_size for f in Path(m.path).glob("model*.c")) / 1000
        small = m.tip(m.static_deflection(u=(0.0, 0.0, 0.05)))[2] / (0.05 * L**3 / (3 * EI)) - 1
        f_small = min(md.f_hz for md in ng.tangent_modes(m, ng.equilibrium(m, case, params={"F_B": 0.05})))
        big = m.tip(m.static_deflection(u=(0.0, 0.0, 0.5)))[2] / zB - 1
        modes = ng.tangent_modes(m, ng.equilibrium(m, case))
        f_big = next(md.f_hz for md in modes if md.family in ("bending-z", "bending"))
        print(
            f"{m.model_id:>10} {m.nf:4d} {us:8.2f} {paper_us:8.2f} {res:8.1e} {portable_us:8.2f} {kb:7.0f} "
            f"{small:10.1e} {f_small / f_eb - 1:9.1e} {big:9.1e} {f_big / f_loaded - 1:9.1e}"
        )


if __name__ == "__main__":
    main()
