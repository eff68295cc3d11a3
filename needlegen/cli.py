"""The ``needlegen`` command line: a thin layer over the library (argparse, tqdm)."""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import sys
from pathlib import Path

from .errors import NeedlegenError, ParameterError

__all__ = ["main"]


def _sets(items: list[str] | None) -> dict[str, float]:
    out: dict[str, float] = {}
    for it in items or []:
        if "=" not in it:
            raise ParameterError(f"--set takes NAME=VALUE, got {it!r}")
        k, v = it.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise ParameterError(f"--set {k}: {v!r} is not a number") from None
    return out


def _emit(args, data, text: str) -> None:
    if getattr(args, "json", False):
        print(json.dumps(data, indent=1, sort_keys=True))
    else:
        print(text)


def cmd_generate(args) -> int:
    from tqdm import tqdm

    from .codegen.pipeline import generate
    from .spec.model import ModelSpec

    root = Path(args.out) if args.out else None
    specs = [ModelSpec(shaft=sh, stiffening=bool(args.stiffening)) for sh in _shafts(args)]
    reports = []
    bar = tqdm(specs, desc="generate", unit="model", disable=args.json or not sys.stderr.isatty())
    for spec in bar:
        bar.set_postfix_str(spec.model_id)

        def note(stage: str, model_id: str = spec.model_id) -> None:
            if bar.disable:  # no terminal (a pipe, a CI log): one line per stage
                if not args.json:
                    logging.getLogger("needlegen").info("%s: %s", model_id, stage)
            else:
                bar.set_postfix_str(f"{model_id}: {stage}")

        rep = generate(spec, root=root, force=args.force, compile=not args.no_compile, progress=note)
        reports.append(rep)
    rows = [r.to_json() for r in reports]
    lines = [f"{'model':<18} {'derive s':>9} {'casadi s':>9} {'C s':>6} {'compile s':>10} {'C size kB':>10}  path"]
    nan = float("nan")
    for r in reports:
        t = r.timings
        lines.append(
            f"{r.model_id:<18} {t.get('derivation', nan):9.2f} {t.get('casadi', nan):9.2f} "
            f"{t.get('c_generation', nan):6.2f} {t.get('compile', nan):10.2f} {r.c_bytes / 1024:10.1f}  {r.path}"
            + ("  (up to date: reused; --force regenerates)" if r.reused else "")
        )
    _emit(args, rows, "\n".join(lines))
    return 0


def cmd_list(args) -> int:
    from .store.folders import list_models, models_root

    root = Path(args.root) if args.root else models_root()
    sts = list_models(root)
    lines = [f"models under {root}:"]
    if not sts:
        lines.append("  (none; run `needlegen generate --modes 4`)")
    for s in sts:
        state = "ok" if s.ok else "CORRUPT"
        lines.append(
            f"  {s.model_id:<24} {state:<8} {'stale' if s.stale else 'current':<8} "
            f"{'built' if s.built else 'not built':<10} {s.problem}"
        )
    _emit(args, [s.to_json() for s in sts], "\n".join(lines))
    return 0


def cmd_equations(args) -> int:
    from .spec.model import ModelSpec
    from .symbolic.equations import equations_text

    spec = ModelSpec(shaft=_shaft(args), stiffening=bool(args.stiffening))
    print(equations_text(spec, latex=args.latex), end="")
    return 0


def cmd_modes(args) -> int:
    from .api import load
    from .runtime.modal import closed_form_hz

    if args.case is not None:
        return _loaded_modes(args)
    if args.time is not None:
        raise ParameterError("--time is the time of a case's equilibrium: give it with --case CASE")
    model = load(_shaft(args), stiffening=bool(args.stiffening), root=Path(args.root) if args.root else None)
    p = model.parameters(_sets(args.set))
    pd = model.params.as_dict(p)
    uniform = "Do" in pd
    rows = []
    lines = [
        f"natural frequencies of {model.model_id} (clamped base), Hz",
        f"{'family':>10} {'k':>3} {'model':>14} {'closed form':>14} {'rel. diff':>10}",
    ]
    for mode in model.natural_modes(p):
        ref = float(closed_form_hz(mode.family, mode.index, pd)[0]) if uniform else float("nan")
        rel = mode.f_hz / ref - 1
        rows.append(
            {
                "family": mode.family,
                "k": mode.index,
                "f_model_hz": mode.f_hz,
                "f_closed_form_hz": ref,
                "rel_diff": rel,
                "purity": mode.purity,
            }
        )
        lines.append(f"{mode.family:>10} {mode.index:>3} {mode.f_hz:14.6f} {ref:14.6f} {rel:10.2e}")
    if not uniform:
        lines.append("(segmented needle: no closed form)")
    _emit(args, rows, "\n".join(lines))
    return 0


def _loaded_modes(args) -> int:
    """``needlegen modes --case CASE``: the tangent modes about the case's equilibrium at --time."""
    import numpy as np

    from .simulation.equilibrium import equilibrium, family_members, tangent_modes

    case, model, kw = _case_model(args)
    eq = equilibrium(model, case, args.time, kw["params"], stable=False)
    at_rest = model.natural_modes(eq.p)
    modes = tangent_modes(model, eq)
    free: dict[tuple[str, int], float] = {}
    for label in {m.family for m in modes}:  # coupled families: their unloaded modes merged, ascending
        fs = sorted(m.f_hz for m in at_rest if m.family in family_members(label))
        free.update({(label, k + 1): f for k, f in enumerate(fs)})
    rows, lines = (
        [],
        [
            f"frequencies of {model.model_id} about the equilibrium of {case.name} at t = {eq.t:g} s, Hz",
            f"{'family':>10} {'k':>3} {'loaded':>14} {'unloaded':>14} {'ratio':>9}",
        ],
    )
    for mode in modes:
        f0 = free.get((mode.family, mode.index), float("nan"))
        if "+" in mode.family:  # families of different kinds coupled (a bent shaft): the nearest unloaded mode
            near = [m.f_hz for m in at_rest if m.family in family_members(mode.family)]
            f0 = min(near, key=lambda f: abs(np.log(f / mode.f_hz)) if f > 0 and mode.f_hz > 0 else np.inf)
        rows.append(
            {"family": mode.family, "k": mode.index, "f_hz": mode.f_hz, "f_unloaded_hz": f0, "purity": mode.purity}
        )
        lines.append(f"{mode.family:>10} {mode.index:>3} {mode.f_hz:14.6f} {f0:14.6f} {mode.f_hz / f0:9.5f}")
    _emit(args, {"equilibrium": eq.to_json(), "modes": rows}, "\n".join(lines))
    return 0


def cmd_static(args) -> int:
    import numpy as np

    from .simulation.equilibrium import equilibrium

    case, model, kw = _case_model(args)
    eq = equilibrium(model, case, args.time, kw["params"])
    fmt = lambda v: np.array2string(v, precision=6)  # noqa: E731
    text = (
        f"static equilibrium of {case.name} with {model.model_id} at t = {eq.t:g} s "
        f"({eq.iterations} Newton iterations)\n"
        f"  tip displacement = {fmt(eq.tip)} m (in F)\n"
        f"  base reaction F = {fmt(eq.F)} N, M = {fmt(eq.M)} N m (on the shaft, in F)"
    )
    _emit(args, eq.to_json(), text)
    return 0


def cmd_buckling(args) -> int:
    from .simulation.equilibrium import buckling

    case, model, kw = _case_model(args)
    res = buckling(model, case, args.time, kw["params"])
    if res.load_factor is None:
        why = "" if model.spec.geometric_stiffness else " (this model has no geometric stiffening: add --stiffening)"
        text = (
            f"{case.name} with {model.model_id} at t = {res.equilibrium.t:g} s: the loads do not buckle the shaft{why}"
        )
    else:
        text = (
            f"{case.name} with {model.model_id} at t = {res.equilibrium.t:g} s: critical load factor "
            f"{res.load_factor:.6g} (mode: {res.mode_family})"
        )
    if res.reverse_factor is not None:
        text += f"; reversed loads buckle at a factor {-res.reverse_factor:.6g}"
    _emit(args, res.to_json(), text)
    return 0


def _shafts(args) -> list:
    """The shafts a command asks for: its --basis with the options given (several for the count option)."""
    from .shafts import SHAFTS, shaft_class

    cls = shaft_class(args.basis)
    mine = {o.name for o in cls.options}
    given = {}
    for other in SHAFTS.values():
        for o in other.options:
            if not o.cli:
                continue
            v = getattr(args, o.name, None)
            if v is None or v is False or v == []:
                continue
            if o.name not in mine:
                raise ParameterError(f"{o.flag} is an option of --basis {other.name}, not of --basis {cls.name}")
            given[o.name] = v
    size = cls.size_option().name
    counts = given.pop(size, None)
    if counts is None:
        counts = [cls.size_option().default]
    elif not isinstance(counts, list):
        counts = [counts]
    return [cls(**{size: int(n)}, **given) for n in counts]


def _shaft(args):
    """The one shaft of a command that takes a single model."""
    return _shafts(args)[0]


def _case_model(args):
    """The case, the model it needs and the simulation keywords of a simulate-like command."""
    from .api import load_for_case
    from .simulation.cases import load_case

    case = load_case(args.case)
    stiff = case.stiffening if args.stiffening is None else args.stiffening
    shaft = _shaft(args)
    if args.stiffening is None and shaft.geometrically_exact:
        stiff = None  # the shaft's own equations meet the case's need
    elif case.stiffening is not None and stiff != case.stiffening:
        flag = "--stiffening" if case.stiffening else "--no-stiffening"
        if shaft.geometrically_exact:
            raise ParameterError(
                f"case {case.name!r} asks for stiffening = {str(case.stiffening).lower()} ([model] in its file); the "
                f"{shaft.name} shaft is geometrically exact and meets it: drop the stiffening flag"
            )
        raise ParameterError(
            f"case {case.name!r} asks for stiffening = {str(case.stiffening).lower()} ([model] in its file): "
            f"use {flag} or drop the flag"
        )
    model = load_for_case(case, shaft, stiffening=stiff, root=Path(args.root) if args.root else None)
    kw = {"params": _sets(args.set)}
    for k in ("dt", "output_dt", "t_end"):
        if getattr(args, k) is not None:
            kw[k] = getattr(args, k)
    return case, model, kw


@contextlib.contextmanager
def _run_progress(args, name: str):
    """A progress callback for long runs: a tqdm bar on a terminal (shown after 1 s), else a log
    line every 10 s (so that a run in a pipe or a CI log shows it is alive)."""
    import time

    from tqdm import tqdm

    log = logging.getLogger("needlegen")
    tty = sys.stderr.isatty() and not getattr(args, "json", False)
    bar = tqdm(desc=name, unit="step", unit_scale=True, delay=1.0, disable=not tty, leave=False)
    last = [time.monotonic()]

    def progress(done: int, total: int) -> None:
        if tty:
            bar.total = total
            bar.update(done - bar.n)
        elif time.monotonic() - last[0] > 10.0:
            last[0] = time.monotonic()
            log.info("%s: %d of %d steps (%.0f %%)", name, done, total, 100.0 * done / total)

    try:
        yield progress
    finally:
        bar.close()


def cmd_simulate(args) -> int:
    import time

    if args.animate:
        from .results.animation import check_writer

        check_writer(args.animate)
    case, model, kw = _case_model(args)
    t0 = time.perf_counter()
    if args.reference:
        res = model.simulate_reference(case, params=kw["params"], output_dt=kw.get("output_dt"), t_end=kw.get("t_end"))
    else:
        if args.rho_inf is not None:
            kw["rho_inf"] = args.rho_inf
        if args.integrator is not None:
            kw["integrator"] = args.integrator
        with _run_progress(args, case.name) as progress:
            res = model.simulate(case, progress=progress, **kw)
    wall = time.perf_counter() - t0
    out = Path(args.out)
    from .results.files import written_together

    with written_together():  # the CSV and the plot appear together, or neither does
        csv = res.to_csv(out / f"{case.name}.csv")
        png = None if args.no_plot else res.plot(out / f"{case.name}.png")
    movie = None
    if args.animate:  # after them: an animation that fails does not lose the run's results
        from .results.animation import animate_result

        movie = animate_result(res, model, case, out / f"{case.name}.{args.animate}", params=kw["params"])
    import numpy as np

    i = int(np.argmax(np.abs(res.F[:, 2])))
    data = {
        "case": case.name,
        "model": model.model_id,
        "csv": str(csv),
        "png": str(png) if png else None,
        "animation": str(movie) if movie else None,
        "wall_s": wall,
        "steps": res.info.get("steps"),
        "peak_abs_Fz_N": float(abs(res.F[i, 2])),
        "t_peak_s": float(res.t[i]),
        "final_F_N": res.F[-1].tolist(),
        "final_M_Nm": res.M[-1].tolist(),
        "final_tip_m": res.tip[-1].tolist(),
        "info": res.info,
    }
    text = (
        f"{case.name} with {model.model_id}: {res.t.size} output samples in {wall:.3f} s\n"
        f"  peak |Fz| = {data['peak_abs_Fz_N']:.6g} N at t = {data['t_peak_s']:.4g} s\n"
        f"  final F = {np.array2string(res.F[-1], precision=6)} N, M = {np.array2string(res.M[-1], precision=6)} N m\n"
        f"  final tip displacement = {np.array2string(res.tip[-1], precision=6)} m\n"
        f"  wrote {csv}" + (f" and {png}" if png else "") + (f" and {movie}" if movie else "")
    )
    _emit(args, data, text)
    return 0


def cmd_export(args) -> int:
    """`export c` and `export fmu`: the model of the options and the case, written by its exporter."""
    from .embed import export_c, export_fmu

    case, model, kw = _case_model(args)
    opts = {k: kw[k] for k in ("dt", "output_dt", "t_end") if k in kw}
    exporter = export_c if args.export_command == "c" else export_fmu
    out = exporter(
        model,
        args.out,
        case,
        params=kw["params"],
        rho_inf=args.rho_inf,
        integrator=args.integrator,
        force=args.force,
        **opts,
    )
    data = {"model": model.model_id, "case": case.name, "out": str(out)}
    if args.export_command == "c":
        text = (
            f"exported {model.model_id} (case {case.name}) to {out}: `make -C {out}` builds libneedlegen_model.a, "
            f"libneedlegen_model.so and {out}/example (which prints the case's CSV)"
        )
    else:
        text = f"exported {model.model_id} (case {case.name}) as the FMI 2.0 Co-Simulation FMU {out}"
    _emit(args, data, text)
    return 0


def cmd_sensitivity(args) -> int:
    import time

    import numpy as np

    from .results.plotting import plot_sensitivities

    case, model, kw = _case_model(args)
    if args.integrator is not None:
        kw["integrator"] = args.integrator
    t0 = time.perf_counter()
    res = model.simulate(case, sensitivities=args.wrt, **kw)
    wall = time.perf_counter() - t0
    out = Path(args.out)
    from .results.files import written_together

    with written_together():
        csv = res.sensitivities_to_csv(out / f"{case.name}-sensitivity.csv")
        png = None if args.no_plot else plot_sensitivities(res, out / f"{case.name}-sensitivity.png")
    i = int(np.argmax(np.abs(res.F[:, 2])))
    peak = {name: float(res.sens["Fz"][name][i]) for name in args.wrt}
    data = {
        "case": case.name,
        "model": model.model_id,
        "csv": str(csv),
        "png": str(png) if png else None,
        "wall_s": wall,
        "t_peak_s": float(res.t[i]),
        "dFz_dp_at_peak": peak,
        "zero_sensitivities": res.info.get("zero_sensitivities", []),
    }
    lines = [
        f"{case.name} with {model.model_id}: sensitivities of {len(res.columns()) - 1} outputs in {wall:.3f} s "
        f"({res.info['method']})"
    ]
    lines += [f"  d(Fz)/d({n}) = {v:.6g} at the peak |Fz| (t = {res.t[i]:.4g} s)" for n, v in peak.items()]
    lines.append(f"  wrote {csv}" + (f" and {png}" if png else ""))
    _emit(args, data, "\n".join(lines))
    return 0


def cmd_case_show(args) -> int:
    from .simulation.cases import builtin, case_to_toml

    print(case_to_toml(builtin(args.name)), end="")
    return 0


def cmd_bench(args) -> int:
    from .bench import run_benchmark, run_shaft_benchmark

    if args.sensitivity:
        from .bench import run_sensitivity_benchmark

        rows, text = run_sensitivity_benchmark(root=Path(args.root) if args.root else None)
        _emit(args, rows, text)
        return 0
    if args.basis != "ritz" or args.elements:
        # cost against accuracy: the requested shafts beside the Rayleigh-Ritz baseline
        from .shafts import Ritz, shaft_class

        baseline = [Ritz(modes=n) for n in (args.modes or [4, 8, 12])]
        cls = shaft_class(args.basis if args.basis != "ritz" else "fem")
        size = cls.size_option().name
        counts = getattr(args, size, None) or list(cls.bench_sizes)
        rows, text = run_shaft_benchmark(
            shafts=baseline + [cls(**{size: n}) for n in counts],
            steps=args.steps,
            root=Path(args.root) if args.root else None,
        )
        _emit(args, rows, text)
        return 0
    rows, text = run_benchmark(
        modes=args.modes or [1, 2, 4, 8, 12],
        steps=args.steps,
        baseline=not args.no_baseline,
        root=Path(args.root) if args.root else None,
    )
    _emit(args, rows, text)
    return 0


def cmd_study(args) -> int:
    from .studies import run_study
    from .studies.report import summary

    res = run_study(
        args.study,
        out=args.out,
        workers=args.workers,
        scheduler=args.scheduler,
        max_chunks=args.max_chunks,
        report=not args.no_report,
        progress=sys.stderr.isatty() and not args.json,
    )
    info = res.info
    out = Path(args.out)
    name = res.study.name
    if not res.complete:
        data = {**info, "parts": str(res.path)}
        text = (
            f"study {name}: {info['chunks'] - info['chunks_missing']} of {info['chunks']} chunks done in {res.path}; "
            "run the same command again to resume"
        )
        _emit(args, data, text)
        return 0
    report = {} if args.no_report else (res.summary or summary(res))
    data = {
        **info,
        "parquet": str(res.path),
        "png": None if args.no_report else str(out / f"{name}.png"),
        "summary": None if args.no_report else str(out / f"{name}-summary.json"),
        "statistics": report.get("statistics", {}),
        "sobol": report.get("sobol", {}),
    }
    if info.get("already_complete"):
        how = "already complete"
    else:
        w = info["workers"]
        how = f"{info['chunks_run']} of {info['chunks']} chunks run on {w} worker{'s' if w != 1 else ''}"
    lines = [
        f"study {name}: {info['runs']} runs ({info.get('failed', 0)} failed), {how} in "
        f"{info.get('seconds', 0.0):.1f} s: {res.path}"
    ]
    for s, st in report.get("statistics", {}).items():
        if st.get("n"):
            lines.append(
                f"  {s}: mean {st['mean']:.6g}, std {st['std']:.3g}, 5-95 % [{st['p05']:.6g}, {st['p95']:.6g}]"
            )
    _emit(args, data, "\n".join(lines))
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = _Parser(
        prog="needlegen",
        description="Real-time dynamic models of surgical needles (FFR; Rayleigh-Ritz modes or beam elements).",
    )
    ap.add_argument("-v", "--verbose", action="store_true", help="log progress")
    from . import __version__

    ap.add_argument("--version", action="version", version=f"needlegen {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)

    def shaft(p, many=False):
        """--basis and the options of every registered shaft (a flag shared by shafts is added once)."""
        from .shafts import SHAFTS

        names = ", ".join(f"{n} ({cls.title})" for n, cls in SHAFTS.items())
        p.add_argument("--basis", default="ritz", choices=list(SHAFTS), help=f"shaft discretisation: {names}")
        flags: dict[str, list] = {}
        for cls in SHAFTS.values():
            for o in cls.options:
                if o.cli:
                    flags.setdefault(o.name, []).append((cls, o))
        for name, owners in flags.items():
            o = owners[0][1]
            helps = "; ".join(f"{cls.name}: {opt.help} (default {opt.default})" for cls, opt in owners)
            if o.kind is bool:
                p.add_argument(o.flag, dest=name, action="store_true", default=None, help=helps)
            else:
                nargs = "+" if ((many and o.size) or o.kind is tuple) else None
                p.add_argument(o.flag, dest=name, type=int, nargs=nargs, default=None, help=helps)

    def stiffening(p):
        p.add_argument(
            "--stiffening",
            action=argparse.BooleanOptionalAction,
            default=None,
            help="geometric stiffening: the foreshortening of the bent shaft (axial loads, spin); default off, "
            "the seed paper's linear model (for a case: its [model] stiffening, else off)",
        )

    def at_time(p):
        p.add_argument("--time", type=float, help="time of the case's base and loads [s] (default: its t_end)")

    def common(p, json_flag=True, root=True):
        if json_flag:
            p.add_argument("--json", action="store_true", help="print the result as JSON")
        if root:
            p.add_argument("--root", help="models folder (default: $NEEDLEGEN_MODELS or the repository's generated/)")

    g = sub.add_parser("generate", help="derive, code-generate and compile models")
    shaft(g, many=True)
    g.add_argument("--out", help="models folder (default: $NEEDLEGEN_MODELS or generated/)")
    g.add_argument("--force", action="store_true", help="replace existing model folders")
    g.add_argument("--no-compile", action="store_true", help="write C and metadata only")
    stiffening(g)
    common(g, root=False)
    g.set_defaults(func=cmd_generate)

    sp_ = sub.add_parser("list", help="models present: id, state, built, stale")
    common(sp_)
    sp_.set_defaults(func=cmd_list)

    e = sub.add_parser("equations", help="print the derived equations of motion (SymPy)")
    shaft(e)
    e.add_argument("--latex", action="store_true")
    stiffening(e)
    e.set_defaults(func=cmd_equations)

    m = sub.add_parser(
        "modes",
        help="natural frequencies of the clamped needle vs Euler-Bernoulli, or (--case) about a loaded equilibrium",
    )
    shaft(m)
    stiffening(m)
    m.add_argument("--case", help="a built-in case or a .toml file: the tangent modes about its equilibrium")
    at_time(m)
    m.set_defaults(dt=None, output_dt=None, t_end=None)
    m.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value (repeatable)")
    common(m)
    m.set_defaults(func=cmd_modes)

    s = sub.add_parser("simulate", help="simulate a built-in case or a TOML case file; write CSV and plot")
    s.add_argument("case", help="paper-fixed, paper-moving, or a .toml file")
    shaft(s)
    stiffening(s)
    s.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value (repeatable)")
    s.add_argument("--dt", type=float, help="internal time step [s] (default: the case's, 1e-4)")
    s.add_argument("--output-dt", type=float, help="output interval [s] (default 1e-3)")
    s.add_argument("--t-end", type=float, help="end time [s]")
    s.add_argument("--rho-inf", type=float, help="generalised-alpha spectral radius in [0, 1]")
    s.add_argument(
        "--integrator",
        choices=("auto", "generalised-alpha", "exponential"),
        help="fixed-step scheme (default: the case's, auto): exponential (linear models, loads without states) is "
        "exact at any step for a base that does not rotate and second order in what rotation adds; auto picks it "
        "where the model has it, generalised-alpha elsewhere",
    )
    s.add_argument("--reference", action="store_true", help="use the tight-tolerance reference integrator")
    s.add_argument("--out", default="results", help="output folder")
    s.add_argument("--no-plot", action="store_true")
    s.add_argument(
        "--animate",
        nargs="?",
        const="gif",
        choices=("gif", "mp4"),
        help="also write an animation of the deformed needle, the tissue layers and the track (gif, the default; "
        "mp4 needs ffmpeg; give it after the case)",
    )
    common(s)
    s.set_defaults(func=cmd_simulate)

    se = sub.add_parser("sensitivity", help="exact sensitivities of a simulation's outputs; write CSV and plot")
    se.add_argument("case", help="paper-fixed, paper-moving, or a .toml file")
    shaft(se)
    stiffening(se)
    se.add_argument("--wrt", nargs="+", required=True, help="parameter names (or q0[i], qd0[i] initial values)")
    se.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value (repeatable)")
    se.add_argument("--dt", type=float, help="internal time step [s]")
    se.add_argument("--output-dt", type=float, help="output interval [s]")
    se.add_argument("--t-end", type=float, help="end time [s]")
    se.add_argument(
        "--integrator",
        choices=("auto", "generalised-alpha", "exponential"),
        help="the scheme whose exact derivative is taken (default: the case's, auto)",
    )
    se.add_argument("--out", default="results", help="output folder")
    se.add_argument("--no-plot", action="store_true")
    common(se)
    se.set_defaults(func=cmd_sensitivity)

    for name, func, what in (
        ("static", cmd_static, "static equilibrium under a case's loads at a time: tip displacement, base reaction"),
        (
            "buckling",
            cmd_buckling,
            "critical load factor of a case's loads (linearised buckling about its equilibrium)",
        ),
    ):
        a = sub.add_parser(name, help=what)
        a.add_argument("case", help="paper-fixed, paper-moving, or a .toml file")
        shaft(a)
        stiffening(a)
        at_time(a)
        a.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value (repeatable)")
        common(a)
        a.set_defaults(func=func, dt=None, output_dt=None, t_end=None)

    x = sub.add_parser("export", help="a model for use outside Python: a C folder (library, header, example) or an FMU")
    xsub = x.add_subparsers(dest="export_command", required=True)
    for target, what, out_help in (
        (
            "c",
            "a self-contained C folder: the model's C, a runtime, a header, Makefile, CMakeLists.txt, an example",
            "the folder to write (refused if it exists, unless --force)",
        ),
        (
            "fmu",
            "an FMI 2.0 Co-Simulation FMU (inputs: the base kinematics and tip force; outputs as the CSV columns)",
            "the .fmu file to write (refused if it exists, unless --force)",
        ),
    ):
        xc = xsub.add_parser(target, help=what)
        xc.add_argument(
            "case",
            nargs="?",
            default="paper-fixed",
            help="the case whose loads, parameters and step the export starts with (and whose base motion the "
            "example, or the FMU with case_base, follows): paper-fixed (default), paper-moving, or a .toml file",
        )
        shaft(xc)
        stiffening(xc)
        xc.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter value (repeatable)")
        xc.add_argument("--dt", type=float, help="the internal step [s] (default: the case's)")
        xc.add_argument("--output-dt", type=float, help="the output interval [s] (default: the case's)")
        xc.add_argument("--t-end", type=float, help="the end time [s] (default: the case's)")
        xc.add_argument(
            "--rho-inf", type=float, help="generalised-alpha spectral radius in [0, 1] (default: the case's)"
        )
        xc.add_argument(
            "--integrator",
            choices=("auto", "generalised-alpha", "exponential"),
            help="the step the instances start with (default: the case's, auto: exponential where the model has it; "
            "ng_set_integrator switches at run time)",
        )
        xc.add_argument("--out", required=True, help=out_help)
        xc.add_argument("--force", action="store_true", help="replace an existing export at --out")
        common(xc)
        xc.set_defaults(func=cmd_export)

    c = sub.add_parser("case", help="built-in cases")
    csub = c.add_subparsers(dest="case_command", required=True)
    cs = csub.add_parser("show", help="print a built-in case as TOML")
    cs.add_argument("name")
    cs.set_defaults(func=cmd_case_show)

    st = sub.add_parser("study", help="a parameter sweep or Monte Carlo study of a case on Dask; Parquet and report")
    st.add_argument("study", help="a study file (.toml; see examples/study.toml)")
    st.add_argument("--workers", type=int, help="worker processes of the local Dask cluster (default: one per core)")
    st.add_argument("--scheduler", help="address of an existing Dask scheduler (tcp://host:8786) instead")
    st.add_argument("--out", default="results", help="output folder (the results, the report, resumable parts)")
    st.add_argument("--max-chunks", type=int, help="run at most this many chunks (>= 1), then stop (resume later)")
    st.add_argument("--no-report", action="store_true", help="skip the report PNG and the summary JSON")
    st.add_argument("--json", action="store_true", help="print the outcome as JSON")
    st.set_defaults(func=cmd_study)

    b = sub.add_parser("bench", help="benchmark generation and step times against a SymPy/SciPy baseline")
    shaft(b, many=True)
    b.add_argument("--steps", type=int, default=20000, help="timed steps per measurement")
    b.add_argument("--no-baseline", action="store_true", help="skip the plain-Python baseline")
    b.add_argument(
        "--sensitivity", action="store_true", help="cost of forward, finite-difference and adjoint sensitivities"
    )
    common(b)
    b.set_defaults(func=cmd_bench)
    return ap


class _StderrHandler(logging.Handler):
    """Logs to whatever sys.stderr is at the time of the record (not the stream at creation)."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            print(self.format(record), file=sys.stderr)
        except Exception:  # noqa: BLE001 - logging must never raise
            self.handleError(record)


def main(argv: list[str] | None = None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    # progress notes (generation, first-use compilation) go to stderr; -v adds debug detail
    logger = logging.getLogger("needlegen")
    if not logger.handlers:
        handler = _StderrHandler()
        handler.setFormatter(logging.Formatter("needlegen: %(message)s"))
        logger.addHandler(handler)
    logger.setLevel(logging.DEBUG if args.verbose else logging.INFO)
    try:
        return int(args.func(args) or 0)
    except NeedlegenError as exc:
        return _fail(str(exc), verbose=args.verbose)
    except KeyboardInterrupt:
        print(
            "needlegen: interrupted (nothing half-written is left: every file is written atomically)", file=sys.stderr
        )
        return 130
    except BrokenPipeError:  # the reader of stdout went away (`needlegen ... | head`): stop quietly
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except MemoryError:
        return _fail("out of memory; shorten the run (--t-end), coarsen the output (--output-dt) or use fewer modes")
    except OSError as exc:  # a file or folder the user named cannot be read or written
        where = f" {exc.filename}" if exc.filename else ""
        return _fail(f"cannot access{where}: {exc.strerror or exc}; check the path and its permissions")
    except Exception as exc:  # a bug: one line, the traceback with -v
        if args.verbose:
            raise
        return _fail(
            f"internal error ({type(exc).__name__}: {exc}); please report it with the output of the same "
            "command run with -v",
            code=3,
        )


def _fail(message: str, code: int = 2, verbose: bool = False) -> int:
    """Print one line naming the problem and the fix (a long message, such as a compiler's output,
    is cut to its first line unless -v asked for all of it)."""
    lines = message.strip().splitlines() or [""]
    if len(lines) > 1 and not verbose:
        rest = next((ln.strip() for ln in lines[1:] if "error" in ln.lower()), lines[1].strip())
        lines = [f"{lines[0].rstrip(':')}: {rest} ({len(lines) - 1} more lines with -v)"]
    print("needlegen: error: " + "\n".join(lines), file=sys.stderr)
    return code


class _Parser(argparse.ArgumentParser):
    """argparse with a usage error in one line (the usage itself is under --help)."""

    def error(self, message: str):  # noqa: D401 - argparse's hook
        self.exit(2, f"needlegen: error: {message} (see `{self.prog} --help`)\n")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
