"""Readable equations of motion (``needlegen equations``): the SymPy derivation, printed."""

from __future__ import annotations

import sympy as sp

from ..spec.model import ModelSpec
from . import derive

__all__ = ["equations_text"]


def equations_text(spec: ModelSpec, latex: bool = False) -> str:
    """The derived M, h, Q, K, C and the reaction wrench (f-frame components) as text or LaTeX."""
    d = derive(spec, symbolic_invariants=True)
    s = d.s
    nf = spec.n_elastic
    fmt = sp.latex if latex else (lambda e: sp.sstr(sp.factor_terms(e)))
    what = spec.shaft.describe()
    basis_lines = spec.shaft.equations_notes(d.basis.symbol_values)
    lines = [
        f"# Equations of motion of {spec.model_id}: {what}",
        "# M(q) zdd + h(q, qd, omega) = Q_ext + Q_c - [0; 0; C qd + K q]",
        "# z = (R_f, pi, q_f): base translation (components in f), base rotation (in f), elastic coordinates",
        "# zdd = [a_f; alpha; qdd] with a_f = A^T Rdd (A: f -> F); omega = (w0, w1, w2), alpha = (al0, al1, al2) in f",
        *basis_lines,
        "# The reaction wrench (force, moment about A, on the shaft, in f) is lambda = (M zdd + h - Q_ext)[0:6];",
        "#   in F: F = A lambda[0:3], M = A lambda[3:6]. Heaviside(x) is 1/2 at x = 0.",
        "",
    ]
    nz = 6 + nf
    if d.M is None or d.h is None or d.C is None:  # a chain shaft: its recursion, intermediate by intermediate
        assert d.inertia is not None
        lines.append("## The recursion: named intermediates in order (c.*), then the rows M zdd + h (a_f = c.af)")
        lines += [f"{sym} = {fmt(e)}" for sym, e in d.definitions]
        lines += [f"(M zdd + h)[{i}] = {fmt(d.inertia[i])}" for i in range(nz)]
        lines += [f"Q[{i}] = {fmt(d.Q[i])}" for i in range(nz) if d.Q[i] != 0]
        lines += [f"K[{i},{i}] = {fmt(d.K[i, i])}" for i in range(nf)]
        lines += ["# C = mu M_ff(q) + kappa K", f"T = {fmt(d.T)}", f"V = {fmt(d.V)}"]
        return "\n".join(lines) + "\n"
    lines.append("## Mass matrix M (symmetric; upper triangle, non-zero entries)")
    for i in range(nz):
        for j in range(i, nz):
            if d.M[i, j] != 0:
                lines.append(f"M[{i},{j}] = {fmt(d.M[i, j])}")
    lines.append("")
    lines.append("## Quadratic-velocity vector h (Coriolis, centrifugal, gyroscopic), on the left side")
    lines += [f"h[{i}] = {fmt(d.h[i])}" for i in range(nz) if d.h[i] != 0]
    lines.append("")
    lines.append("## Generalised external forces Q_ext (tip step in f, tip input u in F, gravity g in F)")
    lines += [f"Q[{i}] = {fmt(d.Q[i])}" for i in range(nz) if d.Q[i] != 0]
    lines.append("")
    lines.append("## Stiffness K_ff and Rayleigh damping C_ff = mu M_ff + kappa K_ff (non-zero entries)")
    lines += [f"K[{i},{j}] = {fmt(d.K[i, j])}" for i in range(nf) for j in range(nf) if d.K[i, j] != 0]
    lines += [f"C[{i},{j}] = {fmt(d.C[i, j])}" for i in range(nf) for j in range(nf) if d.C[i, j] != 0]
    lines.append("")
    lines.append("## Reaction wrench lambda (f components): base on shaft")
    lam = (d.M * d.zdd() + d.h - d.Q)[:6, 0]
    names = ["F_x", "F_y", "F_z", "M_x", "M_y", "M_z"]
    lines += [f"lambda_{names[i]} = {fmt(sp.expand(lam[i]))}" for i in range(6)]
    lines.append("")
    lines.append("## Energies: kinetic T (absolute velocities) and potential V (strain + gravity)")
    lines.append(f"T = {fmt(d.T)}")
    lines.append(f"V = {fmt(d.V)}")
    _ = s
    return "\n".join(lines) + "\n"
