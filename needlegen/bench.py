"""Benchmark: generation, compile, C size and step times, with a plain-Python baseline in the same run.

For each mode count n (per plane): derivation, CasADi, C generation and compile times of a fresh
generation (in a temporary folder); microseconds per step for a single step called from Python
(:class:`needlegen.Stepper`) and per step inside a compiled batch; and the wall time and accuracy
(RMS error of Fz against the rtol 1e-10 reference, over its peak) of the paper-fixed case (3 s)
with the compiled model at dt = 1e-4 s (the default) and 1e-5 s, against the baseline: the same
equations lambdified by SymPy to NumPy and integrated by scipy.integrate.solve_ivp (LSODA, which
switches to BDF on stiffness, rtol 1e-6). The ratio is baseline wall time over compiled wall time
at dt = 1e-5 s, where the two errors are of the same order. Each timing is warmed up first and is
the best of several repeats.
"""

from __future__ import annotations

import platform
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .shafts import BeamElements, Ritz, Shaft, shaft_class

__all__ = [
    "run_benchmark",
    "run_shaft_benchmark",
    "run_sensitivity_benchmark",
    "time_single_step",
    "time_batch_step",
    "time_paper_step",
    "baseline_paper_fixed",
]


def _best(fn, repeats: int = 5) -> float:
    fn()  # warm-up
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def time_single_step(model, steps: int = 20000) -> float:
    """Microseconds per Stepper.step() call from Python (dt = 1 ms, fixed base)."""
    st = model.stepper(dt=1e-3)

    def run():
        f = st.step
        for _ in range(steps):
            f()

    return _best(run) / steps * 1e6


def time_batch_step(model, batches: int = 20) -> float:
    """Microseconds per step inside the compiled batch function (model.layout batch_steps per call)."""
    from .runtime.model import identity_base

    p = model.parameters()
    nb = int(model.layout["batch_steps"])
    f = model.new_cfunction("batch")
    f.set("t1", np.arange(1, nb + 1) * 1e-4)
    f.set("integ", (1e-4, 0.9))
    f.set("b1", np.tile(identity_base(), nb))
    f.set("p", p)

    def run():
        for _ in range(batches):
            f()

    return _best(run) / (batches * nb) * 1e6


def time_paper_step(model, F_B: float = 0.5, dt: float = 1e-3) -> tuple[float, float]:
    """(microseconds per step, largest step residual) inside the compiled batch on the paper's load
    step: from rest, the tip force F_B [N] stepped on at the batch's 11th step, then free oscillation
    (model.layout batch_steps steps of dt [s], fixed base), so that the time includes every step a
    load step makes harder (a chain shaft's refreshed Newton iterations)."""
    from .runtime.model import identity_base

    nb = int(model.layout["batch_steps"])
    t_B = 10.5 * dt
    p = model.parameters(F_B=F_B, t_B=t_B)
    b = identity_base()
    x0 = model.initial_state(0.0, np.zeros(model.nf), np.zeros(model.nf), b, p, np.zeros(3))
    f = model.new_cfunction("batch")
    f.set("t1", np.arange(1, nb + 1) * dt)
    f.set("integ", (dt, 0.9))
    f.set("b1", np.tile(b, nb))
    f.set("p", p)

    def run():
        f.set("x", x0)
        f()

    us = _best(run) / nb * 1e6
    Y = f.output("Y").reshape(nb, -1)  # column-major (ny, nb): one row per step
    return us, float(np.max(Y[:, 9]))


def baseline_paper_fixed(modes: int, t_end: float = 3.0):
    """(wall s, times, F_z, right-hand-side evaluations) of the SymPy-lambdify + solve_ivp baseline."""
    import sympy as sp
    from scipy.integrate import solve_ivp

    from .runtime.model import identity_base
    from .spec.model import ModelSpec
    from .spec.parameters import ParameterTable
    from .symbolic import derive

    spec = ModelSpec(modes=modes)
    d = derive(spec)
    s = d.s
    r = d.elastic_residual()
    Mee = r.jacobian(s.qdd)
    r0 = r.xreplace({v: 0 for v in s.qdd})
    Fz = d.reaction()[0][2]
    args = [s.t, *s.q, *s.qd, *s.qdd, *s.b, *s.pvec, *s.u]
    f_r0 = sp.lambdify(args, list(r0), modules="numpy")
    f_M = sp.lambdify(args, Mee, modules="numpy")
    f_Fz = sp.lambdify(args, Fz, modules="numpy")
    p = ParameterTable(spec.parameter_table().params).vector()
    b = identity_base()
    nf = spec.n_elastic
    zero = np.zeros(nf)
    M = np.array(f_M(0.0, *zero, *zero, *zero, *b, *p, 0, 0, 0), dtype=float)
    Minv = np.linalg.inv(M)
    t_out = np.arange(int(round(t_end / 1e-3)) + 1) * 1e-3

    def rhs(t, y):
        acc = -Minv @ np.array(f_r0(t, *y[:nf], *y[nf:], *zero, *b, *p, 0, 0, 0), dtype=float)
        return np.concatenate([y[nf:], acc])

    t0 = time.perf_counter()
    y = np.zeros(2 * nf)
    out = []
    nfev = 0
    for a, bnd in ((0.0, 1.0), (1.0, t_end)):
        te = t_out[(t_out >= a) & (t_out <= bnd)] if a == 0.0 else t_out[(t_out > a) & (t_out <= bnd)]
        sol = solve_ivp(rhs, (a, bnd), y, method="LSODA", t_eval=te, rtol=1e-6, atol=1e-12)
        y = sol.y[:, -1]
        nfev += sol.nfev
        out.append(sol)
    wall = time.perf_counter() - t0
    ts = np.concatenate([o.t for o in out])
    Y = np.concatenate([o.y.T for o in out])
    fz = []
    for t, yy in zip(ts, Y):
        acc = rhs(t, yy)[nf:]
        fz.append(float(f_Fz(t, *yy[:nf], *yy[nf:], *acc, *b, *p, 0, 0, 0)))
    return wall, ts, np.array(fz), nfev


def run_benchmark(modes=(1, 2, 4, 8, 12), steps: int = 20000, baseline: bool = True, root: Path | None = None):
    """Run the benchmark; return (rows, table text)."""
    from .codegen.pipeline import generate
    from .runtime.model import Model
    from .simulation.cases import paper_fixed
    from .spec.model import ModelSpec

    rows = []
    with tempfile.TemporaryDirectory(prefix="needlegen-bench-") as tmp:
        gen_root = Path(tmp)
        for n in modes:
            rep = generate(ModelSpec(modes=n), root=gen_root)
            model = Model(rep.path)
            single = time_single_step(model, steps)
            batch = time_batch_step(model)
            case = paper_fixed()
            sim_wall = _best(lambda m=model, c=case: m.simulate(c), repeats=3)
            fine_wall = _best(lambda m=model, c=case: m.simulate(c, dt=1e-5), repeats=1)
            ref = model.simulate_reference(case)
            peak = np.abs(ref.F[:, 2]).max()

            def err(fz, ref=ref, peak=peak):
                return float(np.sqrt(np.mean((fz - ref.F[:, 2]) ** 2)) / peak)

            row = {
                "modes": n,
                **{f"{k}_s": v for k, v in rep.timings.items()},
                "c_kB": rep.c_bytes / 1024,
                "single_step_us": single,
                "batch_step_us": batch,
                "paper_fixed_wall_s": sim_wall,
                "paper_fixed_rms_err": err(model.simulate(case).F[:, 2]),
                "paper_fixed_dt1e-5_wall_s": fine_wall,
                "paper_fixed_dt1e-5_rms_err": err(model.simulate(case, dt=1e-5).F[:, 2]),
            }
            if baseline:
                bwall, bt, bfz, nfev = baseline_paper_fixed(n)
                row["baseline_wall_s"] = bwall
                row["baseline_rhs_evaluations"] = nfev
                row["baseline_us_per_rhs"] = bwall / nfev * 1e6
                row["baseline_rms_err"] = err(np.interp(ref.t, bt, bfz))
                row["speedup_same_accuracy"] = bwall / fine_wall
            rows.append(row)
    head = (
        f"{'n':>3} {'derive':>7} {'casadi':>7} {'C gen':>6} {'compile':>8} {'C kB':>6} {'1 step':>7} {'batch':>6} "
        f"{'dt=1e-4':>8} {'err':>8} {'dt=1e-5':>8} {'err':>8} {'baseline':>9} {'err':>8} {'per rhs':>8} {'ratio':>6}"
    )
    units = (
        f"{'':>3} {'s':>7} {'s':>7} {'s':>6} {'s':>8} {'':>6} {'us':>7} {'us':>6} "
        f"{'ms':>8} {'rms/pk':>8} {'ms':>8} {'rms/pk':>8} {'ms':>9} {'rms/pk':>8} {'us':>8} {'x':>6}"
    )
    lines = [
        f"needlegen benchmark on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}), paper-fixed 3 s",
        head,
        units,
    ]
    for r in rows:
        line = (
            f"{r['modes']:>3} {r['derivation_s']:7.2f} {r['casadi_s']:7.2f} {r['c_generation_s']:6.2f} "
            f"{r['compile_s']:8.2f} {r['c_kB']:6.0f} {r['single_step_us']:7.2f} {r['batch_step_us']:6.2f} "
            f"{r['paper_fixed_wall_s'] * 1e3:8.1f} {r['paper_fixed_rms_err']:8.1e} "
            f"{r['paper_fixed_dt1e-5_wall_s'] * 1e3:8.1f} {r['paper_fixed_dt1e-5_rms_err']:8.1e} "
        )
        if "baseline_wall_s" in r:
            line += (
                f"{r['baseline_wall_s'] * 1e3:9.0f} {r['baseline_rms_err']:8.1e} {r['baseline_us_per_rhs']:8.1f} "
                f"{r['speedup_same_accuracy']:6.1f}"
            )
        lines.append(line)
    return rows, "\n".join(lines)


def run_shaft_benchmark(
    shafts: Sequence[Shaft] | None = None, steps: int = 5000, root: Path | None = None
) -> tuple[list[dict], str]:
    """Cost against accuracy of shafts (default: Rayleigh-Ritz 4, 8, 12 modes and 4, 8, 16, 32 beam
    elements), to choose the cheapest model for a given accuracy.

    Per model (fresh generation in a temporary folder): derivation, CasADi, C generation and
    compile times, C size, microseconds per single step and per batch step, the relative error of
    the first bending frequency against Euler-Bernoulli, of the first torsion and axial
    frequencies (fem), and the RMS error of Fz over its peak on paper-fixed at F_B = 0.05 N
    (fixed step 1e-4 s) against the converged answer: the rtol 1e-10 reference solution of the
    Rayleigh-Ritz model with the most modes in the run (its spatial error is below 1e-5 for
    this load; without one, of the last model). The Rayleigh-Ritz rows are the side-by-side
    baseline. Any registered shaft can be benchmarked: the table asks the models, not the basis.
    """
    from .codegen.pipeline import generate
    from .runtime.modal import closed_form_hz
    from .runtime.model import Model
    from .simulation.cases import paper_fixed
    from .spec.model import ModelSpec

    case = paper_fixed(F_B=0.05)
    if shafts is None:
        shafts = [Ritz(modes=n) for n in (4, 8, 12)] + [BeamElements(elements=n) for n in (4, 8, 16, 32)]
    specs = [ModelSpec(shaft=sh) for sh in shafts]
    rows = []
    with tempfile.TemporaryDirectory(prefix="needlegen-bench-") as tmp:
        built = []
        for spec in specs:
            rep = generate(spec, root=Path(tmp))
            built.append((spec, rep, Model(rep.path)))
        ritz = [b for b in built if isinstance(b[0].shaft, Ritz)]
        ref_model = max(ritz, key=lambda b: b[0].size, default=None)
        ref = (ref_model[2] if ref_model else built[-1][2]).simulate_reference(case)
        peak = np.abs(ref.F[:, 2]).max()
        for spec, rep, model in built:
            pd = model.params.defaults()
            fam: dict[str, float] = {}
            for md in model.natural_modes():
                fam.setdefault(md.family, md.f_hz)
            rel = {k: fam[k] / float(closed_form_hz(k, 1, pd)[0]) - 1 for k in fam}
            sim = model.simulate(case)
            rows.append(
                {
                    "model": spec.model_id,
                    "basis": spec.basis,
                    "size": spec.size,
                    "n_elastic": spec.n_elastic,
                    **{f"{k}_s": v for k, v in rep.timings.items()},
                    "total_s": sum(rep.timings.values()),
                    "c_kB": rep.c_bytes / 1024,
                    "single_step_us": time_single_step(model, steps),
                    "batch_step_us": time_batch_step(model, batches=5),
                    "f1_bending_rel_err": rel["bending-y"],
                    "f1_torsion_rel_err": rel.get("torsion", float("nan")),
                    "f1_axial_rel_err": rel.get("axial", float("nan")),
                    "paper_fixed_Fz_rms_err": float(np.sqrt(np.mean((sim.F[:, 2] - ref.F[:, 2]) ** 2)) / peak),
                }
            )
    head = (
        f"{'model':<10} {'nf':>4} {'derive':>7} {'casadi':>7} {'C gen':>6} {'compile':>8} {'total':>7} {'C kB':>7} "
        f"{'1 step':>7} {'batch':>7} {'f1 bend':>9} {'f1 tors':>9} {'f1 axial':>9} {'Fz err':>8}"
    )
    units = (
        f"{'':<10} {'':>4} {'s':>7} {'s':>7} {'s':>6} {'s':>8} {'s':>7} {'':>7} "
        f"{'us':>7} {'us':>7} {'rel':>9} {'rel':>9} {'rel':>9} {'rms/pk':>8}"
    )
    lines = [
        f"needlegen shaft benchmark on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}); paper-fixed, F_B = 0.05 N, dt = 1e-4 s",
        head,
        units,
    ]
    for r in rows:
        lines.append(
            f"{r['model']:<10} {r['n_elastic']:>4} {r['derivation_s']:7.2f} {r['casadi_s']:7.2f} "
            f"{r['c_generation_s']:6.2f} {r['compile_s']:8.2f} {r['total_s']:7.2f} {r['c_kB']:7.0f} "
            f"{r['single_step_us']:7.2f} {r['batch_step_us']:7.2f} {r['f1_bending_rel_err']:9.1e} "
            f"{r['f1_torsion_rel_err']:9.1e} {r['f1_axial_rel_err']:9.1e} {r['paper_fixed_Fz_rms_err']:8.1e}"
        )
    return rows, "\n".join(lines)


SENS_PARAMS = ("E", "kappa", "mu", "F_B", "rho", "Do", "Di", "m_h", "g_z", "L")


def run_sensitivity_benchmark(
    models=("ritz-4", "fem-8"), ks=(1, 3, 10), root: Path | None = None, repeats: int = 3
) -> tuple[list[dict], str]:
    """Cost of sensitivities against the plain simulation, side by side in one run.

    paper-fixed (3 s, dt = 1e-4 s: 30000 steps), per model: the plain compiled simulation; forward
    sensitivities for k = 1, 3, 10 parameters (ratio to plain, against the target 1 + 0.5 k);
    central finite differences for the same k (2 k extra simulations: ratio 1 + 2 k by
    construction, measured); the adjoint gradient of a least-squares Fz misfit with respect to all
    parameters. Models come from ``root`` (default: the models folder); sensitivity companions are
    generated on first use (outside the timings). Best of ``repeats`` after a warm-up.
    """
    from .api import load
    from .simulation.cases import paper_fixed

    case = paper_fixed(F_B=0.05)
    rows = []
    for key in models:
        basis, n = key.rsplit("-", 1)
        cls = shaft_class(basis)
        model = load(cls(**{cls.size_option().name: int(n)}), root=root)
        names = SENS_PARAMS
        plain = _best(lambda m=model: m.simulate(case), repeats)
        measured = model.simulate(case).F[:, 2] * 1.01
        for k in ks:
            model.sensitivity_model(k)  # generate outside the timing
        model.sensitivity_model(1)
        adj = _best(lambda m=model, y=measured: m.misfit_gradient(case, {"Fz": y}), repeats)
        for k in ks:
            wrt = list(names[:k])
            fwd = _best(lambda m=model, w=wrt: m.simulate(case, sensitivities=w), repeats)

            def fd(m=model, w=wrt):
                m.simulate(case)
                p = m.params.defaults()
                for nm in w:
                    h = 1e-6 * (abs(p[nm]) or 1.0)
                    for sgn in (1, -1):
                        m.simulate(case.with_params(**{nm: p[nm] + sgn * h}))

            fdt = _best(fd, 1)
            rows.append(
                {
                    "model": model.model_id,
                    "k": k,
                    "plain_s": plain,
                    "forward_s": fwd,
                    "forward_ratio": fwd / plain,
                    "target_ratio": 1 + 0.5 * k,
                    "fd_s": fdt,
                    "fd_ratio": fdt / plain,
                    "adjoint_all_s": adj,
                    "adjoint_ratio": adj / plain,
                    "n_params": len(model.param_names),
                }
            )
    lines = [
        f"needlegen sensitivity benchmark on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}); paper-fixed 3 s, dt = 1e-4 s (30000 steps)",
        f"{'model':<10} {'k':>3} {'plain':>8} {'forward':>8} {'ratio':>6} {'target':>6} {'cent. FD':>9} {'ratio':>6} "
        f"{'adjoint':>8} {'ratio':>6}",
        f"{'':<10} {'':>3} {'ms':>8} {'ms':>8} {'x':>6} {'x':>6} {'ms':>9} {'x':>6} {'ms':>8} {'x':>6}",
    ]
    for r in rows:
        lines.append(
            f"{r['model']:<10} {r['k']:>3} {r['plain_s'] * 1e3:8.1f} {r['forward_s'] * 1e3:8.1f} "
            f"{r['forward_ratio']:6.2f} {r['target_ratio']:6.1f} {r['fd_s'] * 1e3:9.1f} {r['fd_ratio']:6.1f} "
            f"{r['adjoint_all_s'] * 1e3:8.1f} {r['adjoint_ratio']:6.2f}"
        )
    lines.append("adjoint: the gradient of a least-squares Fz misfit with respect to all parameters (one sweep)")
    return rows, "\n".join(lines)
