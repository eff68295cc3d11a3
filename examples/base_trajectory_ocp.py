"""The model as a CasADi function inside an optimal control problem (casadi.Opti + IPOPT).

Choose the handle's motion along z_F (piecewise-constant acceleration, n intervals of dt) that
moves the needle tip by `target` metres in n dt seconds and brings the needle to rest there
(base at rest, elastic deflection and its rate small), while the reaction force on the handle
stays within +-f_max, with the smallest mean squared acceleration. The needle dynamics are the
model's own discrete step (`model.casadi_function("step")`, the same scheme as the compiled
simulation) called on symbolic MX: IPOPT gets its exact derivatives from CasADi.

    python examples/base_trajectory_ocp.py [--modes 2] [--n 60] [--dt 5e-3] [--target 0.05] [--fmax 0.003]
"""

from __future__ import annotations

import argparse

import casadi as ca
import numpy as np

import needlegen as ng


def solve(model, n: int = 60, dt: float = 5e-3, target: float = 0.05, f_max: float = 3e-3, rho_inf: float = 0.9):
    step = model.casadi_function("step")  # (x, t1, integ, b1, p, u1) -> (x1, y1)
    init = model.casadi_function("init")  # (t, q, qd, b, p, u) -> x0
    nf = model.nf
    p = model.parameters(F_B=0.0)
    opti = ca.Opti()
    acc = opti.variable(n)  # base acceleration along z_F on each interval [m/s^2]
    eye = ca.DM.eye(3).reshape((9, 1))

    def base(z, vz, az):
        return ca.vertcat(0, 0, z, eye, 0, 0, vz, ca.DM.zeros(3), 0, 0, az, ca.DM.zeros(3))

    x = init(0.0, ca.DM.zeros(nf), ca.DM.zeros(nf), base(0, 0, 0), p, ca.DM.zeros(3))
    z, vz = 0, 0
    Fz, tips = [], []
    for k in range(n):
        vz_new = vz + dt * acc[k]
        z = z + dt * (vz + vz_new) / 2  # exact for piecewise-constant acceleration
        vz = vz_new
        x, y = step(x, (k + 1) * dt, ca.vertcat(dt, rho_inf), base(z, vz, acc[k]), p, ca.DM.zeros(3))
        Fz.append(y[2])
        tips.append(y[8])
    Fz = ca.vertcat(*Fz)
    opti.minimize(ca.sumsqr(acc) / n)
    opti.subject_to(opti.bounded(-f_max, Fz, f_max))
    # tip position in F at the end: base z plus the elastic tip deflection; at rest
    opti.subject_to(z + tips[-1] == target)
    opti.subject_to(vz == 0)
    opti.subject_to(opti.bounded(-1e-6, x[:nf], 1e-6))
    opti.subject_to(opti.bounded(-1e-4, x[nf : 2 * nf], 1e-4))
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes", "max_iter": 300})
    sol = opti.solve()
    a = np.array(sol.value(acc)).ravel()
    return {
        "acceleration": a,
        "Fz": np.array(sol.value(Fz)).ravel(),
        "final_tip_z": float(sol.value(z + tips[-1])),
        "final_base_velocity": float(sol.value(vz)),
        "iterations": int(sol.stats()["iter_count"]),
        "status": sol.stats()["return_status"],
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, default=2)
    ap.add_argument("--n", type=int, default=60)
    ap.add_argument("--dt", type=float, default=5e-3)
    ap.add_argument("--target", type=float, default=0.05)
    ap.add_argument("--fmax", type=float, default=3e-3)
    args = ap.parse_args(argv)
    r = solve(ng.load(modes=args.modes), args.n, args.dt, args.target, args.fmax)
    print(
        f"{r['status']} after {r['iterations']} IPOPT iterations: final tip z = {r['final_tip_z'] * 1e3:.4f} mm, "
        f"peak |Fz| = {np.abs(r['Fz']).max():.4g} N (limit {args.fmax} N), "
        f"peak |a| = {np.abs(r['acceleration']).max():.3g} m/s^2"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
