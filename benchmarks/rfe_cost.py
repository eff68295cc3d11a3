"""Cost and accuracy of the rigid-finite-element shaft against the linear shafts, side by side in one run.

    python benchmarks/rfe_cost.py                    # rfe 4 8 16 against fem 1 2 4 8 and ritz 4
    python benchmarks/rfe_cost.py --rfe 4 8 --fem 2 8

For each model: microseconds per step inside the compiled batch (best of 5 after a warm-up,
dt = 1 ms): at rest (:func:`needlegen.bench.time_batch_step`) and through the paper's 0.5 N load
step and the oscillation after it (:func:`needlegen.bench.time_paper_step`, which includes the
steps where a chain shaft refreshes its Newton iteration; with the largest relative residual of
those steps); with ``--portable`` also at rest for a library built for the baseline x86-64
(``NEEDLEGEN_PORTABLE=1``) beside the default x86-64-v3 one; the C size, and its accuracy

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
    for basis, kw in models:
        portable = float("nan")
        if args.portable:
            os.environ["NEEDLEGEN_PORTABLE"] = "1"
            portable = time_batch_step(ng.load(basis=basis, **kw))
            del os.environ["NEEDLEGEN_PORTABLE"]
        m = ng.load(basis=basis, **kw)
        us = time_batch_step(m)
        paper_us, res = time_paper_step(m)
        kb = sum(f.stat().st_size for f in Path(m.path).glob("model*.c")) / 1000
        small = m.tip(m.static_deflection(u=(0.0, 0.0, 0.05)))[2] / (0.05 * L**3 / (3 * EI)) - 1
        f_small = min(md.f_hz for md in ng.tangent_modes(m, ng.equilibrium(m, case, params={"F_B": 0.05})))
        big = m.tip(m.static_deflection(u=(0.0, 0.0, 0.5)))[2] / zB - 1
        modes = ng.tangent_modes(m, ng.equilibrium(m, case))
        f_big = next(md.f_hz for md in modes if md.family in ("bending-z", "bending"))
        print(
            f"{m.model_id:>10} {m.nf:4d} {us:8.2f} {paper_us:8.2f} {res:8.1e} {portable:8.2f} {kb:7.0f} "
            f"{small:10.1e} {f_small / f_eb - 1:9.1e} {big:9.1e} {f_big / f_loaded - 1:9.1e}"
        )


if __name__ == "__main__":
    main()
