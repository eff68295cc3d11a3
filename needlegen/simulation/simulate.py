"""Simulation of a case with a loaded model: compiled batches of fixed steps, or the reference."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from ..results.result import SimulationResult
from .run import check_case, prepare, sweep

if TYPE_CHECKING:
    from ..runtime.model import Model
    from .cases import Case
    from .trajectory import Trajectory

__all__ = ["INTEGRATORS", "simulate", "simulate_reference", "resolve_integrator"]

#: the fixed-step integrators of simulate (``Case.integrator``, ``--integrator``)
INTEGRATORS = ("auto", "generalised-alpha", "exponential")


def simulate(
    model: Model,
    case: Case | None = None,
    *,
    params: dict | None = None,
    dt: float | None = None,
    output_dt: float | None = None,
    t_end: float | None = None,
    rho_inf: float | None = None,
    q0=None,
    qd0=None,
    inputs: np.ndarray | None = None,
    trajectory: Trajectory | None = None,
    progress: Callable[[int, int], None] | None = None,
    integrator: str | None = None,
) -> SimulationResult:
    """Fixed-step simulation of ``case`` (compiled batches of steps).

    ``inputs`` (n_steps + 1, 3) [N]: optional tip force in F at every internal step time.
    ``trajectory``: a :class:`~needlegen.simulation.trajectory.Trajectory` replacing the case's base motion.
    ``integrator`` (default: the case's): ``"generalised-alpha"`` (compiled batches of steps, any
    base, any model), ``"exponential"`` (linear models whose loads have no states: exact for a base that
    does not rotate, any step; the rotation's share of the forcing to second order;
    :mod:`needlegen.runtime.exponential`) or ``"auto"`` (exponential where the model has it).
    ``progress(done, total)``: called with the steps done after every batch of steps.
    Raises :class:`DivergenceError` naming the time and state if a step fails; a run that would
    not fit in memory is refused before it starts (:func:`~needlegen.simulation.run.check_size`).
    """
    run = prepare(model, case, params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    if resolve_integrator(model, integrator or run.case.integrator) == "exponential":
        return _simulate_exponential(model, run, progress)
    p, times = run.p, run.times
    b0 = run.traj.kinematics(times[:1])[0]
    u0 = run.U[0]
    x0 = model.initial_state(times[0], run.q0, run.qd0, b0, p, u0)
    # only the output samples are kept (every `every`-th step); memory does not grow with n / every
    fixed = {"integ": run.integ, "p": p}
    kept = sweep(model, run, batch="batch", step="step", state={"x": x0}, fixed=fixed, progress=progress)
    Xs, Ys = kept["x1"], kept["y1"]
    Xs[0] = x0
    Ys[0] = 0.0
    Ys[0, :9], Ys[0, 10:] = _initial_outputs(model, times[0], x0, b0, p, u0)
    max_res = float(kept["max_residual"][0])
    info = {"dt": run.dt, "rho_inf": run.rho, "steps": run.n, "max_residual": max_res, "method": "generalised-alpha"}
    return _result(model, run, Xs, Ys, info)


def _result(model: Model, run, X: np.ndarray, Y: np.ndarray, info: dict) -> SimulationResult:
    """The result of a run from its kept states X and outputs y (rows at the output samples)."""
    nf = model.nf
    return SimulationResult(
        case=run.case.name,
        model_id=model.model_id,
        t=run.times[:: run.every],
        F=Y[:, :3],
        M=Y[:, 3:6],
        tip=Y[:, 6:9],
        q=X[:, :nf],
        qd=X[:, nf : 2 * nf],
        info=info,
        outputs={name: Y[:, 10 + j] for j, name in enumerate(model.output_names)},
    )


def resolve_integrator(model: Model, name: str) -> str:
    """The integrator a run uses: ``name``, checked against the model; ``"auto"``: the exponential
    step where the model has it (linear, loads without states), else generalised-alpha."""
    from ..errors import CaseError
    from ..runtime.exponential import supports_exponential

    if name not in INTEGRATORS:
        raise CaseError(f"integrator must be one of {', '.join(INTEGRATORS)}, got {name!r}")
    fits = supports_exponential(model)
    if name == "auto":
        return "exponential" if fits else "generalised-alpha"
    if name == "exponential" and not fits:
        raise CaseError(
            f"the exponential step is for linear models whose loads have no states; model {model.model_id} has "
            "nonlinear equations or load states: use integrator='generalised-alpha' (or 'auto')"
        )
    return name


def _simulate_exponential(model: Model, run, progress) -> SimulationResult:
    """The run stepped by the exponential step: the model's compiled loop over blocks of steps
    (whole multiples of the output stride), the base kinematics of each block evaluated at once."""
    from ..runtime.exponential import ExponentialStep

    times, every, p = run.times, run.every, run.p
    B = run.traj.kinematics(times[:1])
    x0 = model.initial_state(times[0], run.q0, run.qd0, B[0], p, run.U[0])
    st = ExponentialStep(model, p, run.dt, times[0], run.q0, run.qd0, B[0], run.U[0], rotation=run.traj.rotates)
    rows = run.n // every + 1
    X, Y = np.empty((rows, 2 * model.nf)), np.empty((rows, st.ny + 1))
    X[0] = x0[: 2 * model.nf]
    Y[0] = 0.0
    Y[0, :9], Y[0, 10:] = _initial_outputs(model, times[0], x0, B[0], p, run.U[0])
    block = every * max(1, (1 << 14) // every)
    for k in range(0, run.n, block):
        m = min(block, run.n - k)
        B = run.traj.kinematics(times[k + 1 : k + m + 1])
        r0 = k // every + 1  # k is a whole multiple of every
        r1 = (k + m) // every + 1
        st.run(B, run.U[k + 1 : k + m + 1], every, Y[r0:r1], X[r0:r1])
        if progress is not None:
            progress(k + m, run.n)
    return _result(model, run, X, Y, {"dt": run.dt, "steps": run.n, "max_residual": 0.0, "method": "exponential"})


def _initial_outputs(model: Model, t0: float, x0: np.ndarray, b0, p, u0) -> tuple[np.ndarray, np.ndarray]:
    """([F, M, tip] (9,), the loads' outputs) at the initial state x0."""
    parts = model.split_state(x0)
    z, m = (parts["z"], parts["m"]) if model.stateful else (None, None)
    return _outputs_at(model, t0, parts["q"], parts["qd"], parts["qdd"], b0, p, u0, z, m)


def _outputs_at(model: Model, t, q, qd, qdd, b, p, u, z=None, m=None) -> tuple[np.ndarray, np.ndarray]:
    """([F, M, tip] (9,), the loads' outputs) at a state (the compiled ``outputs`` of a stateful model)."""
    if model.stateful:
        y = model.evaluate("outputs", t=t, q=q, qd=qd, qdd=qdd, b=b, p=p, u=u, z=z, m=m)["y"].ravel()
        return y[:9], y[9:]
    F, M = model.reaction(t, q, qd, qdd, b, p, u)
    return np.concatenate([F, M, model.tip(q, b, p)]), np.zeros(0)


def simulate_reference(
    model: Model,
    case: Case | None = None,
    *,
    params: dict | None = None,
    output_dt: float | None = None,
    t_end: float | None = None,
    rtol: float = 1e-10,
    method: str = "DOP853",
    q0=None,
    qd0=None,
    trajectory: Trajectory | None = None,
) -> SimulationResult:
    """The case integrated by SciPy (DOP853 or Radau) at tolerance ``rtol`` with the compiled ODE.

    y = [q, qd] and, for loads with internal states, their states z (rates from the compiled
    ``state_rate``; Radau then estimates the Jacobian by differences). Loads with discrete memory
    have no continuous counterpart and are refused. Restarts at the case's breakpoints (default:
    the standard step time t_B).
    """
    from ..errors import CaseError
    from .reference import integrate_reference

    case, p, _, _, _, _ = check_case(model, case, params, None, output_dt, t_end)  # checks case, params, times
    if model.memory_names:
        raise CaseError(
            f"the reference integrator is continuous and has no discrete memory; the loads of {model.model_id} "
            f"carry memory ({', '.join(model.memory_names)}): use the fixed-step simulate"
        )
    output_dt = float(output_dt or case.output_dt)
    t_end = float(t_end or case.t_end)
    n_out = int(round(t_end / output_dt))
    t_out = np.arange(n_out + 1) * output_dt
    nf, nz = model.nf, len(model.state_names)
    traj = trajectory or case.trajectory()
    fns = [model.cfunction("ode"), model.cfunction("ode_jac")]
    rate = model.cfunction("state_rate") if nz else None
    for f in (*fns, *([rate] if rate else [])):
        f.set("p", p)
        f.set("u", np.zeros(3))
    ode, ode_jac = fns
    u = np.zeros(3)
    J = np.zeros((2 * nf, 2 * nf))
    J[:nf, nf:] = np.eye(nf)
    counter = {"rhs": 0, "jac": 0}

    def rhs(t, y):
        counter["rhs"] += 1
        b = traj.at(t)
        for f in (ode, *([rate] if rate else [])):
            f.input("t")[0] = t
            f.set("q", y[:nf])
            f.set("qd", y[nf : 2 * nf])
            f.set("b", b)
            if nz:
                f.set("z", y[2 * nf :])
            f()
        zd = rate.output("zd") if rate else np.zeros(0)
        return np.concatenate([y[nf : 2 * nf], ode.output("qdd"), zd])

    def jac(t, y):
        counter["jac"] += 1
        f = ode_jac
        f.input("t")[0] = t
        f.set("q", y[:nf])
        f.set("qd", y[nf:])
        f.set("b", traj.at(t))
        f()
        J[nf:, :nf] = f.output("dqdd_dq").reshape(nf, nf, order="F")
        J[nf:, nf:] = f.output("dqdd_dqd").reshape(nf, nf, order="F")
        return J.copy()

    q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
    qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
    b0 = traj.at(t_out[0])
    z0 = model.split_state(model.initial_state(t_out[0], q0, qd0, b0, p, u))["z"] if nz else np.zeros(0)
    bp = case.breakpoints if case.breakpoints is not None else (float(p[model.params.index["t_B"]]),)
    L = float(p[model.params.index["L"]])
    Y = integrate_reference(
        rhs,
        None if nz else jac,
        np.concatenate([q0, qd0, z0]),
        t_out,
        bp,
        rtol=rtol,
        atol=rtol * 1e-3 * L,
        method=method,
    )
    Y9 = np.empty((t_out.size, 9))
    extra = np.empty((t_out.size, len(model.output_names)))
    for i, t in enumerate(t_out):
        b = traj.at(t)
        qq, vv = Y[i, :nf], Y[i, nf : 2 * nf]
        zm = {"z": Y[i, 2 * nf :], "m": np.zeros(0)} if model.stateful else {}
        acc = model.acceleration(t, qq, vv, b, p, u, **zm)
        Y9[i], extra[i] = _outputs_at(model, t, qq, vv, acc, b, p, u, **zm)
    F, M, tip = Y9[:, :3], Y9[:, 3:6], Y9[:, 6:9]
    return SimulationResult(
        case=case.name,
        model_id=model.model_id,
        t=t_out,
        F=F,
        M=M,
        tip=tip,
        q=Y[:, :nf],
        qd=Y[:, nf : 2 * nf],
        info={
            "method": method,
            "rtol": rtol,
            "rhs_evaluations": counter["rhs"],
            "jacobian_evaluations": counter["jac"],
        },
        outputs={name: extra[:, j] for j, name in enumerate(model.output_names)},
    )
