"""Simulation of a case with a loaded model: compiled batches of fixed steps, or the reference."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .errors import CaseError, DivergenceError
from .results import SimulationResult

if TYPE_CHECKING:
    from .cases import Case
    from .runtime import Model
    from .trajectory import Trajectory

__all__ = ["simulate", "simulate_reference"]


@dataclass
class Run:
    """A fixed-step run, checked and prepared: case, parameters, time grid, inputs, initial values."""

    case: Case
    p: np.ndarray
    dt: float
    every: int  #: internal steps per output sample
    n: int  #: internal steps
    times: np.ndarray  #: (n + 1,) internal step times [s]
    rho: float
    traj: Trajectory
    U: np.ndarray  #: (n + 1, 3) tip force input in F at every step time [N]
    q0: np.ndarray
    qd0: np.ndarray

    def chunks(self, Nb: int):
        """(k, m): steps k + 1 .. k + m, in whole batches of Nb, then the remainder one step at a time."""
        k = 0
        while k < self.n:
            m = Nb if self.n - k >= Nb else 1
            yield k, m
            k += m


def _prepare(model: Model, case, params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory) -> Run:
    """The checks and defaults every fixed-step run shares (:func:`simulate` and the sensitivities)."""
    case, p, dt, every, n, times = _setup(model, case, params, dt, output_dt, t_end)
    rho = case.rho_inf if rho_inf is None else float(rho_inf)
    if not 0.0 <= rho <= 1.0:
        raise CaseError(f"rho_inf must lie in [0, 1], got {rho}")
    if inputs is None:
        U = np.zeros((n + 1, 3))
    else:
        U = np.ascontiguousarray(inputs, dtype=float)
        if U.shape != (n + 1, 3):
            raise CaseError(f"inputs must have shape ({n + 1}, 3), got {U.shape}")
    nf = model.nf
    q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
    qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
    return Run(case, p, dt, every, n, times, rho, trajectory or case.trajectory(), U, q0, qd0)


def _setup(model: Model, case: Case | None, params, dt, output_dt, t_end):
    from .cases import Case

    case = case or Case(name="custom")
    need = case.model_spec(**model.spec.shaft())
    if need.structure_key() != model.spec.structure_key():
        raise CaseError(
            f"case {case.name!r} needs a model with its own loads ({need.model_id}); "
            f"this model is {model.model_id}: load it with needlegen.load_for_case(case)"
        )
    values = {**case.params, **(params or {})}
    p = model.parameters(values)
    dt = float(dt or case.dt)
    output_dt = float(output_dt or case.output_dt)
    t_end = float(t_end or case.t_end)
    if not dt > 0:
        raise CaseError(f"dt must be > 0 s, got {dt}")
    n = int(round(t_end / dt))
    every = int(round(output_dt / dt))
    if every < 1 or abs(every * dt - output_dt) > 1e-9 * output_dt:
        raise CaseError(f"output_dt = {output_dt} s must be a whole multiple of dt = {dt} s")
    if abs(n * dt - t_end) > 1e-6 * t_end:
        raise CaseError(f"t_end = {t_end} s must be a whole multiple of dt = {dt} s")
    times = np.arange(n + 1) * dt
    return case, p, dt, every, n, times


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
) -> SimulationResult:
    """Fixed-step generalised-alpha simulation of ``case`` (compiled batches of steps).

    ``inputs`` (n_steps + 1, 3) [N]: optional tip force in F at every internal step time.
    ``trajectory``: a :class:`~needlegen.trajectory.Trajectory` replacing the case's base motion.
    Raises :class:`DivergenceError` naming the time and state if a step fails.
    """
    run = _prepare(model, case, params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    case, p, dt, every, n, times = run.case, run.p, run.dt, run.every, run.n, run.times
    rho, traj, U, q0, qd0 = run.rho, run.traj, run.U, run.q0, run.qd0
    nf = model.nf
    b0 = traj.kinematics(times[:1])[0]
    u0 = U[0]
    x = model.initial_state(times[0], q0, qd0, b0, p, u0)
    # only the output samples are kept (every `every`-th step); memory does not grow with n / every
    n_out = n // every
    Xs = np.empty((n_out + 1, 4 * nf))
    Ys = np.empty((n_out + 1, 10))
    Xs[0] = x
    F0, M0 = model.reaction(times[0], q0, qd0, x[2 * nf : 3 * nf], b0, p, u0)
    Ys[0, :3], Ys[0, 3:6], Ys[0, 6:9], Ys[0, 9] = F0, M0, model.tip(q0, b0), 0.0
    Nb = int(model.layout["batch_steps"])
    integ = np.array([dt, rho])
    batch = model.new_cfunction("batch")
    step = model.new_cfunction("step")
    for f in (batch, step):
        f.inputs[2][:] = integ
        f.inputs[4][:] = p
        f.inputs[5][:] = 0.0
    L = float(p[model.params.index["L"]])
    max_res = 0.0
    block = 64 * Nb  # base kinematics are evaluated a block of steps at a time (bounded memory)
    Bblk, blk0 = np.empty((0, 24)), 1
    for k, m in run.chunks(Nb):
        f = batch if m == Nb else step
        idx = np.arange(k + 1, k + 1 + m)
        if idx[-1] >= blk0 + len(Bblk):
            blk0 = k + 1
            Bblk = traj.kinematics(np.arange(blk0, min(n, k + block) + 1) * dt)
        f.inputs[0][:] = x
        f.inputs[1][:] = idx * dt
        f.inputs[3][:] = Bblk[k + 1 - blk0 : k + 1 - blk0 + m].ravel()
        f.inputs[5][:] = U[k + 1 : k + 1 + m].ravel()
        f()
        Xseg = f.outputs[0].reshape(m, 4 * nf)
        Yseg = f.outputs[1].reshape(m, 10)
        bad = ~(np.isfinite(Yseg).all(axis=1) & np.isfinite(Xseg).all(axis=1))
        bad |= Yseg[:, 9] > 1e-6
        bad |= np.linalg.norm(Yseg[:, 6:9], axis=1) > 10 * L
        if bad.any():
            i = int(np.argmax(bad))
            before = Xseg[i - 1] if i > 0 else x
            raise DivergenceError(
                f"simulation of {case.name!r} diverged at t = {idx[i] * dt:.6g} s (step {idx[i]}, dt = {dt} s): "
                f"y = {np.array2string(Yseg[i], precision=4)}, state before = {np.array2string(before, precision=4)}; "
                "reduce dt, lower rho_inf or check the loads"
            )
        max_res = max(max_res, float(Yseg[:, 9].max()))
        keep = idx % every == 0
        Xs[idx[keep] // every] = Xseg[keep]
        Ys[idx[keep] // every] = Yseg[keep]
        x = Xseg[-1].copy()
    return SimulationResult(
        case=case.name,
        model_id=model.model_id,
        t=times[::every],
        F=Ys[:, :3],
        M=Ys[:, 3:6],
        tip=Ys[:, 6:9],
        q=Xs[:, :nf],
        qd=Xs[:, nf : 2 * nf],
        info={"dt": dt, "rho_inf": rho, "steps": n, "max_residual": max_res, "method": "generalised-alpha"},
    )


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

    Restarts at the case's breakpoints (default: the standard step time t_B).
    """
    from .reference import integrate_reference

    case, p, _, _, _, _ = _setup(model, case, params, None, output_dt, t_end)  # checks case, params, times
    output_dt = float(output_dt or case.output_dt)
    t_end = float(t_end or case.t_end)
    n_out = int(round(t_end / output_dt))
    t_out = np.arange(n_out + 1) * output_dt
    nf = model.nf
    traj = trajectory or case.trajectory()
    ode = model.cfunction("ode")
    ode_jac = model.cfunction("ode_jac")
    for f in (ode, ode_jac):
        f.inputs[4][:] = p
        f.inputs[5][:] = 0.0
    u = np.zeros(3)
    J = np.zeros((2 * nf, 2 * nf))
    J[:nf, nf:] = np.eye(nf)
    counter = {"rhs": 0, "jac": 0}

    def rhs(t, y):
        counter["rhs"] += 1
        ode.inputs[0][0] = t
        ode.inputs[1][:] = y[:nf]
        ode.inputs[2][:] = y[nf:]
        ode.inputs[3][:] = traj.at(t)
        ode()
        return np.concatenate([y[nf:], ode.outputs[0]])

    def jac(t, y):
        counter["jac"] += 1
        f = ode_jac
        f.inputs[0][0] = t
        f.inputs[1][:] = y[:nf]
        f.inputs[2][:] = y[nf:]
        f.inputs[3][:] = traj.at(t)
        f()
        J[nf:, :nf] = f.outputs[0].reshape(nf, nf, order="F")
        J[nf:, nf:] = f.outputs[1].reshape(nf, nf, order="F")
        return J.copy()

    q0 = np.zeros(nf) if q0 is None else np.asarray(q0, float)
    qd0 = np.zeros(nf) if qd0 is None else np.asarray(qd0, float)
    bp = case.breakpoints if case.breakpoints is not None else (float(p[model.params.index["t_B"]]),)
    L = float(p[model.params.index["L"]])
    Y = integrate_reference(
        rhs, jac, np.concatenate([q0, qd0]), t_out, bp, rtol=rtol, atol=rtol * 1e-3 * L, method=method
    )
    F = np.empty((t_out.size, 3))
    M = np.empty((t_out.size, 3))
    tip = np.empty((t_out.size, 3))
    for i, t in enumerate(t_out):
        b = traj.at(t)
        qq, vv = Y[i, :nf], Y[i, nf:]
        acc = model.acceleration(t, qq, vv, b, p, u)
        F[i], M[i] = model.reaction(t, qq, vv, acc, b, p, u)
        tip[i] = model.tip(qq, b)
    return SimulationResult(
        case=case.name,
        model_id=model.model_id,
        t=t_out,
        F=F,
        M=M,
        tip=tip,
        q=Y[:, :nf],
        qd=Y[:, nf:],
        info={
            "method": method,
            "rtol": rtol,
            "rhs_evaluations": counter["rhs"],
            "jacobian_evaluations": counter["jac"],
        },
    )
