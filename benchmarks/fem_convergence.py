"""Frequency convergence of the element basis: relative errors and observed rates against the closed forms.

    python benchmarks/fem_convergence.py [--elements 2 4 8 16 32]

Uses the element assembly of the generated models (tests/ check that the compiled matrices equal
it), so element counts need not be generated. Prints, per family (bending, axial, torsion) and
mode k = 1..3, the relative error f_N / f_exact - 1 and the observed order log2(e_N / e_2N).
"""

from __future__ import annotations

import argparse

import numpy as np
import sympy as sp

import needlegen as ng
from needlegen.runtime.modal import classify_modes, closed_form_hz
from needlegen.symbolic.fem import FemBasis


def matrices(n: int):
    spec = ng.ModelSpec(basis="fem", elements=n)
    table = spec.parameter_table()
    basis = FemBasis(spec)
    syms = {nm: sp.Symbol(nm, real=True) for nm in table.names}
    basis.bind(syms)
    sub = {syms[k]: v for k, v in table.defaults().items()}
    M = np.array(basis.elastic_mass().xreplace(sub).evalf(), dtype=float)
    K = np.array(basis.stiffness().xreplace(sub).evalf(), dtype=float)
    return M, K, table.defaults()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--elements", type=int, nargs="+", default=[2, 4, 8, 16, 32])
    args = ap.parse_args(argv)
    errs = {}
    for n in args.elements:
        M, K, pd = matrices(n)
        modes = classify_modes(M, K, {"basis": "fem", "n_elastic": 6 * n})
        for fam in ("bending-y", "axial", "torsion"):
            f = np.array([m.f_hz for m in modes if m.family == fam][:3])
            errs[(fam, n)] = f / closed_form_hz(fam, np.arange(1, f.size + 1), pd) - 1
    print(
        f"{'family':<10} {'N':>4} {'err k=1':>10} {'err k=2':>10} {'err k=3':>10} "
        f"{'order 1':>8} {'order 2':>8} {'order 3':>8}"
    )
    for fam in ("bending-y", "axial", "torsion"):
        prev = None
        for n in args.elements:
            e = errs[(fam, n)]
            e3 = np.full(3, np.nan)
            e3[: e.size] = e
            rate = np.log2(np.abs(prev) / np.abs(e3)) if prev is not None else np.full(3, np.nan)
            print(f"{fam:<10} {n:>4} " + " ".join(f"{v:10.2e}" for v in e3) + " " + " ".join(f"{r:8.2f}" for r in rate))
            prev = e3
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
