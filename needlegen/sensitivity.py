"""Exact sensitivities of simulated outputs: forward (any parameters or initial values) and adjoint.

Forward: the compiled model with K sensitivity directions (``ModelSpec(sensitivity_directions=K)``,
generated on first use next to the plain model) steps the state x = [q, qd, qdd, a] and its
tangent dx/dtheta together. Each step's tangent solves the step's own linear system with its
Newton matrix, already factored for the update (implicit-function theorem; see
:func:`needlegen.functions._sensitivity_step`), so the result is the derivative of the discrete
fixed-step scheme itself, not of the continuous equations: it converges to the continuous
sensitivities as dt -> 0 at the scheme's order (a test compares it with CVODES). The outputs'
sensitivities are evaluated at the output samples only.

Adjoint: :func:`misfit_gradient` returns a least-squares misfit of the simulated outputs and its
gradient with respect to every parameter from one forward and one reverse sweep (CasADi's reverse
mode of the compiled step), whatever the number of parameters.

Not offered: t_B, the time of the tip step load H(t - t_B). The fixed-step scheme samples the
step at the step times, so its outputs are piecewise constant in t_B: the derivative is zero
almost everywhere and undefined where t_B crosses a step time. Initial values are named
``q0[i]`` and ``qd0[i]`` (coordinate i of ``model.layout["q"]``).
"""

from __future__ import annotations

import logging
import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from .errors import CaseError, DivergenceError, ParameterError
from .results import CSV_COLUMNS, SimulationResult

if TYPE_CHECKING:
    from .cases import Case
    from .runtime import Model
    from .trajectory import Trajectory

__all__ = ["NOT_OFFERED", "simulate_sensitivities", "misfit_gradient", "OUTPUT_COLUMNS"]

log = logging.getLogger("needlegen")

#: Parameters whose sensitivities are refused, and why.
NOT_OFFERED = {
    "t_B": (
        "t_B is the time of the step load H(t - t_B): the fixed-step scheme samples it at the step times, "
        "so the outputs are piecewise constant in t_B (derivative zero almost everywhere, undefined where "
        "t_B crosses a step time); sensitivities with respect to t_B are not offered"
    ),
}
#: Output columns of y (the step's outputs) in order.
OUTPUT_COLUMNS = CSV_COLUMNS[1:]
_INITIAL = re.compile(r"^(q0|qd0)\[(\d+)\]$")


def _directions(model: Model, wrt: Sequence[str]):
    """Seeds (dq0, dqd0, dp), each (size, K), for the named directions; errors name the problem."""
    if not wrt:
        raise ParameterError("no sensitivities requested: name parameters (e.g. E) or initial values (q0[0])")
    if len(set(wrt)) != len(wrt):
        raise ParameterError(f"sensitivities requested twice: {sorted(n for n in wrt if list(wrt).count(n) > 1)}")
    nf, names = model.nf, model.param_names
    K = len(wrt)
    dq0, dqd0, dp = np.zeros((nf, K)), np.zeros((nf, K)), np.zeros((len(names), K))
    dep = model.layout.get("depends_on_p")
    for k, name in enumerate(wrt):
        m = _INITIAL.match(name)
        if m:
            i = int(m.group(2))
            if i >= nf:
                raise ParameterError(f"{name}: this model has {nf} elastic coordinates (0..{nf - 1})")
            (dq0 if m.group(1) == "q0" else dqd0)[i, k] = 1.0
            continue
        if name in NOT_OFFERED:
            raise ParameterError(NOT_OFFERED[name])
        if name not in model.params.index:
            raise ParameterError(
                f"unknown parameter {name!r} for sensitivities; this model has {', '.join(names)} "
                "(and initial values q0[i], qd0[i])"
            )
        j = model.params.index[name]
        if dep is not None and not dep[j]:
            raise ParameterError(
                f"model {model.model_id} does not depend on {name!r} at all (for example the Rayleigh-Ritz basis "
                "has no torsion, so nu does not enter it): its sensitivities would be identically zero"
            )
        dp[j, k] = 1.0
    return dq0, dqd0, dp


def simulate_sensitivities(
    model: Model,
    case: Case | None,
    wrt: Sequence[str],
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
    """The simulation of :func:`needlegen.simulate.simulate` and, in ``res.sens[column][name]``,
    the derivative of every output column (Fx..tip_z, q0..) with respect to each name in ``wrt``
    (arrays over the output times, units of the column per unit of the parameter)."""
    from .simulate import _prepare

    dq0s, dqd0s, dps = _directions(model, wrt)
    K = len(wrt)
    sm = model.sensitivity_model(K)
    run = _prepare(sm, case, params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    case, p, dt, every, n, times = run.case, run.p, run.dt, run.every, run.n, run.times
    rho, traj, U, q0, qd0 = run.rho, run.traj, run.U, run.q0, run.qd0
    nf = sm.nf
    nx = 4 * nf
    b0 = traj.kinematics(times[:1])[0]
    x = sm.initial_state(times[0], q0, qd0, b0, p, U[0])
    dx = sm._call("init_sens", times[0], q0, qd0, b0, p, U[0], dq0s, dqd0s, dps)[0].reshape(nx, K, order="F")
    n_out = n // every
    Xs = np.empty((n_out + 1, nx))
    DXs = np.empty((n_out + 1, K, nx))
    Bout = np.empty((n_out + 1, 24))
    Xs[0], DXs[0], Bout[0] = x, dx.T, b0
    Nb = int(sm.layout["batch_steps"])
    integ = np.array([dt, rho])
    batch, step = sm.new_cfunction("sens_batch"), sm.new_cfunction("sens_step")
    for f in (batch, step):
        f.inputs[3][:] = integ
        f.inputs[5][:] = p
        f.inputs[6][:] = dps.ravel(order="F")
    for k, m in run.chunks(Nb):
        f = batch if m == Nb else step
        idx = np.arange(k + 1, k + 1 + m)
        B = traj.kinematics(idx * dt)
        f.inputs[0][:] = x
        f.inputs[1][:] = dx.ravel(order="F")
        f.inputs[2][:] = idx * dt
        f.inputs[4][:] = B.ravel()
        f.inputs[7][:] = U[k + 1 : k + 1 + m].ravel()
        f()
        Xseg = f.outputs[0].reshape(m, nx)
        DXseg = f.outputs[1].reshape(m, K, nx)
        if not (np.isfinite(Xseg).all() and np.isfinite(DXseg).all()):
            i = int(np.argmax(~(np.isfinite(Xseg).all(axis=1) & np.isfinite(DXseg).all(axis=(1, 2)))))
            raise DivergenceError(
                f"sensitivity simulation of {case.name!r} diverged at t = {idx[i] * dt:.6g} s (dt = {dt} s); "
                "reduce dt or check the loads"
            )
        keep = idx % every == 0
        Xs[idx[keep] // every] = Xseg[keep]
        DXs[idx[keep] // every] = DXseg[keep]
        Bout[idx[keep] // every] = B[keep]
        x, dx = Xseg[-1].copy(), DXseg[-1].T.copy()
    t_out = times[::every]
    Y, DY = _outputs(sm, Xs, DXs, t_out, Bout, p, dps, U[::every])
    res = SimulationResult(
        case=case.name,
        model_id=model.model_id,
        t=t_out,
        F=Y[:, :3],
        M=Y[:, 3:6],
        tip=Y[:, 6:9],
        q=Xs[:, :nf],
        qd=Xs[:, nf : 2 * nf],
        info={"dt": dt, "rho_inf": rho, "steps": n, "method": "generalised-alpha", "wrt": list(wrt)},
    )
    sens: dict[str, dict[str, np.ndarray]] = {}
    for c, col in enumerate(OUTPUT_COLUMNS):
        sens[col] = {name: DY[:, k, c] for k, name in enumerate(wrt)}
    for i in range(nf):
        sens[f"q{i}"] = {name: DXs[:, k, i] for k, name in enumerate(wrt)}
    zero = [name for k, name in enumerate(wrt) if not np.any(DY[:, k]) and not np.any(DXs[:, k, :nf])]
    if zero:
        log.warning("the outputs of %s do not depend on %s in this case (sensitivities are 0)", case.name, zero)
    res.info["zero_sensitivities"] = zero
    res.sens = sens
    res.param_values = {name: float(p[model.params.index[name]]) for name in wrt if name in model.params.index}
    return res


def _outputs(sm: Model, X, DX, t, B, p, dps, U):
    """y (n, 9) and dy (n, K, 9) at the output samples, by the compiled map in chunks."""
    from .functions import SENS_OUT_CHUNK

    n, K, nx = DX.shape
    f = sm.new_cfunction("sens_out_map")
    C = SENS_OUT_CHUNK
    f.inputs[4][:] = p
    f.inputs[5][:] = dps.ravel(order="F")
    Y, DY = np.empty((n, 9)), np.empty((n, K, 9))
    for s in range(0, n, C):
        e = min(n, s + C)
        pad = C - (e - s)

        def cols(a, s=s, e=e, pad=pad):
            return np.concatenate([a[s:e], np.repeat(a[e - 1 : e], pad, axis=0)]) if pad else a[s:e]

        f.inputs[0][:] = cols(X).ravel()
        f.inputs[1][:] = cols(DX).ravel()
        f.inputs[2][:] = cols(t)
        f.inputs[3][:] = cols(B).ravel()
        f.inputs[6][:] = cols(U).ravel()
        f()
        Y[s:e] = f.outputs[0].reshape(C, 9)[: e - s]
        DY[s:e] = f.outputs[1].reshape(C, K, 9)[: e - s]
    return Y, DY


def misfit_gradient(
    model: Model,
    case: Case | None,
    measured: dict[str, np.ndarray],
    *,
    weights: dict[str, float] | None = None,
    params: dict | None = None,
    dt: float | None = None,
    output_dt: float | None = None,
    t_end: float | None = None,
    rho_inf: float | None = None,
    q0=None,
    qd0=None,
    inputs: np.ndarray | None = None,
    trajectory: Trajectory | None = None,
) -> tuple[float, dict[str, float], dict]:
    """J = 1/2 sum_c w_c sum_i (y_c(t_i) - measured_c[i])^2 over output columns c (Fx..tip_z) at the
    output times t_i, and dJ/dp for every parameter, by one forward and one reverse sweep.

    Returns (J, {parameter: dJ/dp}, extra) with extra = {"q0": dJ/dq0, "qd0": dJ/dqd0, "result": the
    simulation}. The gradient is exact for the discrete scheme (equal to the forward sensitivities'
    gradient to round-off: a test checks it to 1e-8).
    """
    from .simulate import _prepare

    sm = model if model.spec.sensitivity_directions else model.sensitivity_model(1)
    run = _prepare(sm, case, params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    case, p, dt, every, n, times = run.case, run.p, run.dt, run.every, run.n, run.times
    rho, U, q0, qd0 = run.rho, run.U, run.q0, run.qd0
    cols = {}
    for c, arr in measured.items():
        if c not in OUTPUT_COLUMNS:
            raise ParameterError(f"measured column {c!r} is not an output; use {', '.join(OUTPUT_COLUMNS)}")
        arr = np.asarray(arr, dtype=float)
        if arr.shape != (n // every + 1,):
            raise CaseError(f"measured[{c!r}] has shape {arr.shape}; the output times need ({n // every + 1},)")
        cols[OUTPUT_COLUMNS.index(c)] = arr
    if not cols:
        raise ParameterError("misfit_gradient needs at least one measured output column")
    w = {OUTPUT_COLUMNS.index(c): float(v) for c, v in (weights or {}).items()}
    nf = sm.nf
    nx = 4 * nf
    B = run.traj.kinematics(times)
    x0 = sm.initial_state(times[0], q0, qd0, B[0], p, U[0])
    # forward sweep, every state kept
    X, Y = np.empty((n + 1, nx)), np.zeros((n + 1, 10))
    X[0] = x0
    Nb = int(sm.layout["batch_steps"])
    integ = np.array([dt, rho])
    fb, fs = sm.new_cfunction("batch"), sm.new_cfunction("step")
    for f in (fb, fs):
        f.inputs[2][:] = integ
        f.inputs[4][:] = p
    for k, m in run.chunks(Nb):
        f = fb if m == Nb else fs
        f.inputs[0][:] = X[k]
        f.inputs[1][:] = times[k + 1 : k + 1 + m]
        f.inputs[3][:] = B[k + 1 : k + 1 + m].ravel()
        f.inputs[5][:] = U[k + 1 : k + 1 + m].ravel()
        f()
        X[k + 1 : k + 1 + m] = f.outputs[0].reshape(m, nx)
        Y[k + 1 : k + 1 + m] = f.outputs[1].reshape(m, 10)
    if not np.isfinite(X).all():
        raise DivergenceError(f"forward sweep of {case.name!r} diverged; reduce dt or check the loads")
    K0 = sm.spec.sensitivity_directions
    y0 = sm._call("sens_out", X[0], np.zeros((nx, K0)), times[0], B[0], p, np.zeros((len(p), K0)), U[0])[0]
    y0 = y0.ravel()
    Y[0, :9] = y0
    # objective and its gradient with respect to the outputs at the output steps
    Ybar = np.zeros((n + 1, 10))
    J = 0.0
    for c, m_c in cols.items():
        e = Y[::every, c] - m_c
        wc = w.get(c, 1.0)
        J += 0.5 * wc * float(e @ e)
        Ybar[::every, c] = wc * e
    # reverse sweep: single steps at the end first, then the full batches backwards
    xbar, pbar = np.zeros(nx), np.zeros(len(p))
    ab, as_ = sm.new_cfunction("adj_batch"), sm.new_cfunction("adj_step")
    for f in (ab, as_):
        f.inputs[4][:] = integ
        f.inputs[6][:] = p
    n_full = (n // Nb) * Nb
    k = n
    while k > 0:
        m = 1 if k > n_full else Nb
        f = as_ if m == 1 else ab
        rev = np.arange(k, k - m, -1)  # steps k, k-1, ..., k-m+1 (step j goes from j-1 to j)
        f.inputs[0][:] = xbar
        f.inputs[1][:] = pbar
        f.inputs[2][:] = X[rev - 1].ravel()
        f.inputs[3][:] = times[rev]
        f.inputs[5][:] = B[rev].ravel()
        f.inputs[7][:] = U[rev].ravel()
        f.inputs[8][:] = X[rev].ravel()
        f.inputs[9][:] = Y[rev].ravel()
        f.inputs[10][:] = Ybar[rev].ravel()
        f()
        xbar, pbar = f.outputs[0].copy(), f.outputs[1].copy()
        k -= m
    xb0, pb0 = sm._call("out_adj", X[0], times[0], B[0], p, U[0], Ybar[0, :9])
    xbar = xbar + xb0.ravel()
    pbar = pbar + pb0.ravel()
    gq, gv, gp = sm._call("init_adj", times[0], q0, qd0, B[0], p, U[0], xbar)
    pbar = pbar + gp.ravel()
    grad = {name: float(pbar[i]) for i, name in enumerate(model.param_names)}
    res = SimulationResult(
        case=case.name,
        model_id=model.model_id,
        t=times[::every],
        F=Y[::every, :3],
        M=Y[::every, 3:6],
        tip=Y[::every, 6:9],
        q=X[::every, :nf],
        qd=X[::every, nf : 2 * nf],
        info={"dt": dt, "rho_inf": rho, "steps": n, "method": "generalised-alpha"},
    )
    return J, grad, {"q0": gq.ravel(), "qd0": gv.ravel(), "result": res}
