"""Save the outputs a refactoring must not change, and compare two saved snapshots.

    python benchmarks/snapshot.py save OUT.npz      # in the tree before and after a change
    python benchmarks/snapshot.py compare A.npz B.npz

Saved: paper-fixed and paper-moving (F, M, tip, q) on ritz-n04, fem-e04 and ritz-n08; forward
sensitivities of Fz, My and tip_z with respect to E, kappa and q0[1] and the adjoint misfit and
gradient (paper-fixed at F_B = 0.05 N, 1.2 s) on ritz-n04 and fem-e04. ``compare`` prints the
largest difference relative to each array's peak. Works with needlegen 0.1 and later.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def save(path: str) -> None:
    import needlegen as ng

    data: dict[str, np.ndarray] = {}
    shafts = (("ritz4", {"modes": 4}), ("fem4", {"basis": "fem", "elements": 4}), ("ritz8", {"modes": 8}))
    for tag, kw in shafts:
        m = ng.load(**kw)
        for case in (ng.cases.paper_fixed(), ng.cases.paper_moving()):
            r = m.simulate(case)
            for name in ("F", "M", "tip", "q"):
                data[f"{tag}-{case.name}-{name}"] = getattr(r, name)
        if tag == "ritz8":
            continue
        c = ng.cases.paper_fixed(F_B=0.05).with_time(t_end=1.2)
        r = m.simulate(c, sensitivities=["E", "kappa", "q0[1]"])
        for col in ("Fz", "My", "tip_z"):
            for name in ("E", "kappa", "q0[1]"):
                data[f"{tag}-sens-{col}-{name}"] = r.sens[col][name]
        adj = m.misfit_gradient(c, {"Fz": r.F[:, 2] * 1.01})
        J, grad = (adj.J, adj.gradient) if hasattr(adj, "J") else (adj[0], adj[1])
        data[f"{tag}-J"] = np.array([J])
        data[f"{tag}-grad"] = np.array([grad[k] for k in sorted(grad)])
    np.savez(path, **data)
    print(f"saved {len(data)} arrays to {path}")


def compare(a_path: str, b_path: str) -> int:
    a, b = np.load(a_path), np.load(b_path)
    missing = sorted(set(a.files) ^ set(b.files))
    worst = 0.0
    for k in sorted(set(a.files) & set(b.files)):
        scale = float(np.abs(a[k]).max()) or 1.0
        d = float(np.abs(a[k] - b[k]).max()) / scale
        worst = max(worst, d)
        if d:
            print(f"{k:32s} {d:.2e}")
    extra = f"; missing: {missing}" if missing else ""
    print(f"{len(a.files)} arrays, largest difference / peak: {worst:.3g}{extra}")
    return 1 if missing else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("save")
    s.add_argument("out")
    c = sub.add_parser("compare")
    c.add_argument("a")
    c.add_argument("b")
    args = ap.parse_args()
    if args.cmd == "save":
        save(args.out)
        return 0
    return compare(args.a, args.b)


if __name__ == "__main__":
    sys.exit(main())
