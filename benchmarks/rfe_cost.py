"""Cost of the rigid-finite-element shaft's step against the linear shafts, side by side in one run.

    python benchmarks/rfe_cost.py                    # rfe 4 8 against fem-e08 and ritz-n04
    python benchmarks/rfe_cost.py --elements 4 8 16

For each model: microseconds per step inside the compiled batch (best of 5 after a warm-up,
:func:`needlegen.bench.time_batch_step`), the C size and the step's CasADi instruction count.
Models are generated on first use (the rfe ones take 10 s to a few minutes each).
"""

from __future__ import annotations

import argparse
import platform

import needlegen as ng
from needlegen.bench import time_batch_step


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--elements", type=int, nargs="+", default=[4, 8])
    args = ap.parse_args()
    models = [("rfe", {"elements": n}) for n in args.elements] + [("fem", {"elements": 8}), ("ritz", {"modes": 4})]
    print(f"rigid finite elements against the linear shafts on {platform.machine()} ({platform.processor() or '?'})")
    print(f"{'model':>10} {'nf':>4} {'batch us':>9} {'C kB':>8}")
    for basis, kw in models:
        m = ng.load(basis=basis, **kw)
        us = time_batch_step(m)
        kb = sum(f.stat().st_size for f in m.path.glob("model*.c")) / 1000
        print(f"{m.model_id:>10} {m.nf:4d} {us:9.2f} {kb:8.0f}")


if __name__ == "__main__":
    main()
