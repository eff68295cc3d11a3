"""The curvature a bevelled needle cuts, against its closed form, at several resolutions.

Deep in tissue of lateral modulus k a bevel whose face is at alpha to the axis, cutting with the
axial force F, cuts a circle of curvature kappa = F cot(alpha) / (E I beta), beta = (k / (4 E I))^(1/4)
(derived in needlegen/loads/tissue.py). This script inserts a 300 mm needle (the reference tube;
L is a parameter) 150 mm further into gel of 100 kN/m^2 from 100 mm deep, fits the curvature of
the tip's path between 140 and 240 mm depth, and prints it against kappa for each resolution
(modes per plane, tissue points, track nodes), step and force given on the command line:

    python examples/bevel_curvature.py                       # the README's table (slow: one model each)
    python examples/bevel_curvature.py --modes 12 --points 16 --nodes 65 --cutting 0.005

Models are generated under the models root (NEEDLEGEN_MODELS, as for every needlegen command).
"""

from __future__ import annotations

import argparse
import itertools
import math
import platform
from dataclasses import replace

import numpy as np

import needlegen as ng
from needlegen.loads import Layer, Tissue

K = 1e5  # N/m^2
ALPHA = math.radians(30.0)
SURFACE = 0.2  # m, in F: the needle (L = 0.3 m) starts 100 mm deep
L = 0.3


def case_for(points: int, nodes: int, cutting: float, dt: float, stiffening: bool):
    gel = Tissue(
        surface_point=(SURFACE, 0.0, 0.0),
        surface_normal=(-1.0, 0.0, 0.0),
        layers=(Layer("gel", finite=False),),
        points_per_layer=points,
        track_nodes=nodes,
        bevel=True,
    )
    values = {"F_B": 0.0, "L": L, "gel_stiffness": K, "gel_damping": 20.0, "gel_cutting": cutting}
    values.update(bevel_angle=ALPHA, bevel_roll=0.0)
    base = ng.load_case("paper-fixed")
    return replace(
        base,
        name="bevel-curvature",
        loads=(gel,),
        params=values,
        position=("0.01*t", "0", "0"),
        euler_zyx=("0", "0", "0"),
        t_end=15.0,
        dt=dt,
        output_dt=1e-2,
        stiffening=stiffening or None,
    )


def path_curvature(res, depths=(0.14, 0.24)) -> float:
    """The curvature [1/m] of the tip's path fitted by a parabola over the depths."""
    x = 0.01 * res.t + L + res.tip[:, 0]
    y = res.tip[:, 1]
    sel = (x - SURFACE > depths[0]) & (x - SURFACE < depths[1])
    c = np.polyfit(x[sel], y[sel], 2)
    slope = np.polyval(np.polyder(c), x[sel].mean())
    return 2 * c[0] / (1 + slope**2) ** 1.5


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, nargs="+", default=[8, 12, 16])
    ap.add_argument("--points", type=int, nargs="+", default=[16])
    ap.add_argument("--nodes", type=int, nargs="+", default=[33, 65])
    ap.add_argument("--cutting", type=float, default=0.005, help="cutting force F [N] (default 5 mN: small slopes)")
    ap.add_argument("--dt", type=float, nargs="+", default=[1e-3])
    ap.add_argument("--stiffening", action="store_true")
    args = ap.parse_args()
    print(f"# bevel curvature, {platform.machine()}, needlegen {ng.__version__}; F = {args.cutting} N")
    print("| modes | points | nodes | dt [s] | kappa [1/m] | closed form [1/m] | error |")
    print("|---|---|---|---|---|---|---|")
    for n, pts, nodes in itertools.product(args.modes, args.points, args.nodes):
        case = case_for(pts, nodes, args.cutting, args.dt[0], args.stiffening)
        model = ng.load_for_case(case, modes=n)
        pd = model.params.as_dict(model.parameters(case.params))
        EI = pd["E"] * ng.section(pd["Do"], pd["Di"]).I
        beta = (K / (4 * EI)) ** 0.25
        kappa = args.cutting / math.tan(ALPHA) / (EI * beta)
        for dt in args.dt:
            found = path_curvature(model.simulate(replace(case, dt=dt)))
            print(f"| {n} | {pts} | {nodes} | {dt:g} | {found:.6g} | {kappa:.6g} | {found / kappa - 1:+.2%} |")


if __name__ == "__main__":
    main()
