"""Exact sensitivities of simulated outputs: forward (any parameters or initial values) and adjoint.

Forward: the compiled model with K sensitivity directions (``ModelSpec(sensitivity_directions=K)``,
generated on first use next to the plain model) steps the state x = [q, qd, qdd, a] and its
tangent dx/dtheta together. Each step's tangent solves the step's own linear system with its
Newton matrix, already factored for the update (implicit-function theorem; see
:func:`needlegen.codegen.functions._sensitivity_step`), so the result is the derivative of the discrete
fixed-step scheme itself, not of the continuous equations: it converges to the continuous
sensitivities as dt -> 0 at the scheme's order (a test compares it with CVODES). The outputs'
sensitivities are evaluated at the output samples only.

Adjoint: :func:`misfit_gradient` returns a least-squares misfit of the simulated outputs and its
gradient with respect to every parameter from one forward and one reverse sweep (CasADi's reverse
mode of the compiled step), whatever the number of parameters.

Both follow the run's integrator (``integrator``, default the case's; "auto" as in simulate):
under the exponential step the forward sensitivities are those of that scheme
(:mod:`needlegen.simulation.exp_sensitivity`), and the misfit's gradient comes from them, with
every parameter and initial value as a direction.

t_B, the time of the tip step load H(t - t_B): the generalised-alpha scheme samples the step at
the step times, so its outputs are piecewise constant in t_B (derivative zero almost everywhere,
undefined where t_B crosses a step time): not offered. The exponential step places the jump
exactly, so its outputs are differentiable in t_B wherever t_B falls between step times: offered
there. Initial values are named ``q0[i]`` and ``qd0[i]`` (coordinate i of ``model.layout["q"]``).
"""

from __future__ import annotations

import logging
import re
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import CaseError, ParameterError
from ..results.result import CSV_COLUMNS, SimulationResult
from .run import prepare, sweep

if TYPE_CHECKING:
    from ..runtime.model import Model
    from .cases import Case
    from .trajectory import Trajectory

__all__ = ["NOT_OFFERED", "MisfitResult", "simulate_sensitivities", "misfit_gradient", "OUTPUT_COLUMNS"]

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


def _directions(model: Model, wrt: Sequence[str], allow_t_B: bool = False):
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
        if name in NOT_OFFERED and not (allow_t_B and name == "t_B"):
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
    integrator: str | None = None,
) -> SimulationResult:
    """The simulation of :func:`needlegen.simulation.simulate.simulate` and, in ``res.sens[column][name]``,
    the derivative of every output column (Fx..tip_z, q0..) with respect to each name in ``wrt``
    (arrays over the output times, units of the column per unit of the parameter), exact for the
    run's integrator (``integrator``, default the case's)."""
    args = (params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    if _integrator(model, case, integrator) == "exponential":
        return _exponential_sensitivities(model, case, wrt, args)
    dq0s, dqd0s, dps = _directions(model, wrt)
    K = len(wrt)
    sm = model.sensitivity_model(K)
    run = prepare(sm, case, *args, "sens_step")
    case, p, dt, every, n, times = run.case, run.p, run.dt, run.every, run.n, run.times
    rho, U, q0, qd0 = run.rho, run.U, run.q0, run.qd0
    nx = int(np.prod(sm.meta["functions"]["step"]["inputs"][0]["shape"]))
    b0 = run.traj.kinematics(times[:1])[0]
    x = sm.initial_state(times[0], q0, qd0, b0, p, U[0])
    dx = sm._call("init_sens", times[0], q0, qd0, b0, p, U[0], dq0s, dqd0s, dps)[0].reshape(nx, K, order="F")
    kept = sweep(
        sm,
        run,
        batch="sens_batch",
        step="sens_step",
        state={"x": x, "dx": dx},
        fixed={"integ": run.integ, "p": p, "dp": dps},
        what="sensitivity simulation",
    )
    Xs, Bout = kept["x1"], kept["b1"]
    DXs = kept["dx1"].reshape(-1, K, nx)
    Xs[0], DXs[0], Bout[0] = x, dx.T, b0
    t_out = times[::every]
    Y, DY = _outputs(sm, Xs, DXs, t_out, Bout, p, dps, U[::every])
    info = {"dt": dt, "rho_inf": rho, "steps": n, "method": "generalised-alpha"}
    return _sensitivity_result(model, run, wrt, Xs, Y, DXs, DY, info, sm.output_names)


def _integrator(model: Model, case: Case | None, integrator: str | None) -> str:
    from .cases import Case
    from .simulate import resolve_integrator

    return resolve_integrator(model, integrator or (case or Case(name="custom")).integrator)


def _sensitivity_result(
    model: Model, run, wrt, X, Y, DX, DY, info: dict, output_names=(), quiet: bool = False
) -> SimulationResult:
    """The result of a sensitivity run: states X (rows, >= 2 nf) and outputs Y (rows, 9 + loads')
    at the output samples, their derivatives DX (rows, K, .) and DY (rows, K, .) along ``wrt``."""
    nf, p = model.nf, run.p
    res = SimulationResult(
        case=run.case.name,
        model_id=model.model_id,
        t=run.times[:: run.every],
        F=Y[:, :3],
        M=Y[:, 3:6],
        tip=Y[:, 6:9],
        q=X[:, :nf],
        qd=X[:, nf : 2 * nf],
        info={**info, "wrt": list(wrt)},
        outputs={name: Y[:, 9 + j] for j, name in enumerate(output_names)},
    )
    sens: dict[str, dict[str, np.ndarray]] = {}
    for c, col in enumerate((*OUTPUT_COLUMNS, *output_names)):
        sens[col] = {name: DY[:, k, c] for k, name in enumerate(wrt)}
    for i in range(nf):
        sens[f"q{i}"] = {name: DX[:, k, i] for k, name in enumerate(wrt)}
    zero = [name for k, name in enumerate(wrt) if not np.any(DY[:, k]) and not np.any(DX[:, k, :nf])]
    if zero and not quiet:
        log.warning("the outputs of %s do not depend on %s in this case (sensitivities are 0)", run.case.name, zero)
    res.info["zero_sensitivities"] = zero
    res.sens = sens
    res.param_values = {name: float(p[model.params.index[name]]) for name in wrt if name in model.params.index}
    return res


def _exponential_sensitivities(model: Model, case: Case | None, wrt: Sequence[str], args: tuple) -> SimulationResult:
    """simulate_sensitivities under the exponential step (:mod:`.exp_sensitivity`)."""
    from .exp_sensitivity import exponential_sensitivities

    dq0s, dqd0s, dps = _directions(model, wrt, allow_t_B=True)
    run = prepare(model, case, *args)
    t_col = list(wrt).index("t_B") if "t_B" in wrt else None
    X, Y, DX, DY = exponential_sensitivities(model, run, dq0s, dqd0s, dps, t_col)
    info = {"dt": run.dt, "steps": run.n, "method": "exponential"}
    return _sensitivity_result(model, run, wrt, X, Y, DX, DY, info)


def _columns(model: Model) -> tuple[str, ...]:
    """The output columns with sensitivities: Fx..tip_z, then the loads' outputs."""
    return (*OUTPUT_COLUMNS, *model.output_names)


def _outputs(sm: Model, X, DX, t, B, p, dps, U):
    """y (n, ny) and dy (n, K, ny) at the output samples (ny = 9 + the loads' outputs), by the compiled map."""
    n, K, nx = DX.shape
    f = sm.new_cfunction("sens_out_map")
    C = int(sm.layout["sens_out_chunk"])
    f.set("p", p)
    f.set_matrix("dp", dps)
    ny = int(np.prod(sm.meta["functions"]["sens_out_map"]["outputs"][0]["shape"])) // int(sm.layout["sens_out_chunk"])
    Y, DY = np.empty((n, ny)), np.empty((n, K, ny))
    for s in range(0, n, C):
        e = min(n, s + C)
        pad = C - (e - s)

        def cols(a, s=s, e=e, pad=pad):
            return np.concatenate([a[s:e], np.repeat(a[e - 1 : e], pad, axis=0)]) if pad else a[s:e]

        f.set("x1", cols(X))
        f.set("dx1", cols(DX))
        f.set("t1", cols(t))
        f.set("b1", cols(B))
        f.set("u1", cols(U))
        f()
        Y[s:e] = f.output("y1").reshape(C, ny)[: e - s]
        DY[s:e] = f.output("dy1").reshape(C, K, ny)[: e - s]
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
    integrator: str | None = None,
) -> MisfitResult:
    """J = 1/2 sum_c w_c sum_i (y_c(t_i) - measured_c[i])^2 over output columns c (Fx..tip_z) at the
    output times t_i, and dJ/dp for every parameter, by one forward and one reverse sweep.

    Returns a :class:`MisfitResult` (J, the gradient by parameter name, dJ/dq0, dJ/dqd0 and the
    simulation). The gradient is exact for the discrete scheme of the run's integrator
    (``integrator``, default the case's): for generalised-alpha by the adjoint (equal to the forward
    sensitivities' gradient to round-off: a test checks it to 1e-8); for the exponential step from
    its forward sensitivities along every parameter and initial value (dJ/dt_B where it exists,
    NaN where t_B falls on a step time).
    """
    args = (params, dt, output_dt, t_end, rho_inf, q0, qd0, inputs, trajectory)
    if _integrator(model, case, integrator) == "exponential":
        return _exponential_misfit(model, case, measured, weights, args)
    sm = model if model.spec.sensitivity_directions else model.sensitivity_model(1)
    run = prepare(sm, case, *args, "step", "all")
    case, p, dt, every, n, times = run.case, run.p, run.dt, run.every, run.n, run.times
    rho, U, q0, qd0 = run.rho, run.U, run.q0, run.qd0
    columns = _columns(sm)
    # the step's y is [F, M, tip, res, load outputs]: the index of each output column in it
    y_index = {c: (i if i < 9 else i + 1) for i, c in enumerate(columns)}
    cols, w = _measured(columns, y_index, measured, weights, n // every + 1)
    nf = sm.nf
    x0 = sm.initial_state(times[0], q0, qd0, run.traj.kinematics(times[:1])[0], p, U[0])
    nx = x0.size
    # forward sweep, every state kept
    kept = sweep(
        sm,
        run,
        batch="batch",
        step="step",
        state={"x": x0},
        fixed={"integ": run.integ, "p": p},
        keep="all",
        what="forward sweep",
    )
    X, Y, B = kept["x1"], kept["y1"], kept["b1"]
    X[0], Y[0] = x0, 0.0
    B[0] = run.traj.kinematics(times[:1])[0]
    ny = Y.shape[1]
    Nb = int(sm.layout["batch_steps"])
    K0 = sm.spec.sensitivity_directions
    y0 = sm._call("sens_out", X[0], np.zeros((nx, K0)), times[0], B[0], p, np.zeros((len(p), K0)), U[0])[0]
    y0 = y0.ravel()
    Y[0, :9], Y[0, 10:] = y0[:9], y0[9:]
    # objective and its gradient with respect to the outputs at the output steps
    Ybar = np.zeros((n + 1, ny))
    J = 0.0
    for ci, m_c in cols.items():
        e = Y[::every, ci] - m_c
        wc = w.get(ci, 1.0)
        J += 0.5 * wc * float(e @ e)
        Ybar[::every, ci] = wc * e
    # reverse sweep: single steps at the end first, then the full batches backwards
    xbar, pbar = np.zeros(nx), np.zeros(len(p))
    ab, as_ = sm.new_cfunction("adj_batch"), sm.new_cfunction("adj_step")
    for f in (ab, as_):
        f.set("integ", run.integ)
        f.set("p", p)
    n_full = (n // Nb) * Nb
    k = n
    while k > 0:
        m = 1 if k > n_full else Nb
        f = as_ if m == 1 else ab
        rev = np.arange(k, k - m, -1)  # steps k, k-1, ..., k-m+1 (step j goes from j-1 to j)
        f.set("xbar", xbar)
        f.set("pbar", pbar)
        f.set("x", X[rev - 1])
        f.set("t1", times[rev])
        f.set("b1", B[rev])
        f.set("u1", U[rev])
        f.set("x1", X[rev])
        f.set("y1", Y[rev])
        f.set("ybar", Ybar[rev])
        f()
        xbar, pbar = f.output("xbar0").copy(), f.output("pbar1").copy()
        k -= m
    xb0, pb0 = sm._call("out_adj", X[0], times[0], B[0], p, U[0], np.delete(Ybar[0], 9))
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
        outputs={name: Y[::every, 10 + j] for j, name in enumerate(sm.output_names)},
    )
    return MisfitResult(J, grad, gq.ravel(), gv.ravel(), res)


@dataclass(frozen=True)
class MisfitResult:
    """What :func:`misfit_gradient` returns. Unpacks, deprecated, as the old tuple (J, gradient, extra)."""

    J: float  #: the misfit, 1/2 sum w (y - measured)^2 [output units^2]
    gradient: dict[str, float]  #: dJ/dp by parameter name
    q0: np.ndarray  #: dJ/dq0 (nf,)
    qd0: np.ndarray  #: dJ/dqd0 (nf,)
    result: SimulationResult  #: the forward simulation

    def _legacy(self) -> tuple[float, dict[str, float], dict]:
        return self.J, self.gradient, {"q0": self.q0, "qd0": self.qd0, "result": self.result}

    def __iter__(self):
        warnings.warn("unpacking misfit_gradient's result is deprecated; use .J, .gradient, .q0", DeprecationWarning, 2)
        return iter(self._legacy())

    def __getitem__(self, i: int):
        warnings.warn("indexing misfit_gradient's result is deprecated; use .J, .gradient, .q0", DeprecationWarning, 2)
        return self._legacy()[i]


def _measured(columns, y_index: dict[str, int], measured: dict, weights: dict | None, rows: int):
    """The measured columns by their index in y, checked, and their weights (default 1)."""
    cols: dict[int, np.ndarray] = {}
    for c, arr in measured.items():
        if c not in columns:
            raise ParameterError(f"measured column {c!r} is not an output; use {', '.join(columns)}")
        arr = np.asarray(arr, dtype=float)
        if arr.shape != (rows,):
            raise CaseError(f"measured[{c!r}] has shape {arr.shape}; the output times need ({rows},)")
        cols[y_index[c]] = arr
    if not cols:
        raise ParameterError("misfit_gradient needs at least one measured output column")
    for c in weights or {}:
        if c not in columns:
            raise ParameterError(f"weight for {c!r}, which is not an output; use {', '.join(columns)}")
    return cols, {y_index[c]: float(v) for c, v in (weights or {}).items()}


def _exponential_misfit(model: Model, case: Case | None, measured: dict, weights: dict | None, args) -> MisfitResult:
    """misfit_gradient under the exponential step: its forward sensitivities along every parameter the
    model depends on and every initial value (dJ/dt_B NaN where t_B falls on a step time)."""
    from .exp_sensitivity import exponential_sensitivities

    run = prepare(model, case, *args)
    nf, names = model.nf, model.param_names
    dep = model.layout.get("depends_on_p") or [True] * len(names)
    wrt = [nm for j, nm in enumerate(names) if dep[j]]
    wrt += [f"q0[{i}]" for i in range(nf)] + [f"qd0[{i}]" for i in range(nf)]
    dq0s, dqd0s, dps = _directions(model, wrt, allow_t_B=True)
    t_col = wrt.index("t_B") if "t_B" in wrt else None
    X, Y, DX, DY = exponential_sensitivities(model, run, dq0s, dqd0s, dps, t_col, t_B_strict=False)
    cols, w = _measured(OUTPUT_COLUMNS, {c: i for i, c in enumerate(OUTPUT_COLUMNS)}, measured, weights, len(Y))
    J, g = 0.0, np.zeros(len(wrt))
    for ci, m_c in cols.items():
        e = Y[:, ci] - m_c
        wc = w.get(ci, 1.0)
        J += 0.5 * wc * float(e @ e)
        g += wc * (DY[:, :, ci].T @ e)
    grad = {nm: 0.0 for nm in names}
    grad.update({nm: float(g[k]) for k, nm in enumerate(wrt) if nm in grad})
    info = {"dt": run.dt, "steps": run.n, "method": "exponential"}
    res = _sensitivity_result(model, run, wrt, X, Y, DX, DY, info, quiet=True)
    res.sens = {}
    return MisfitResult(J, grad, g[-2 * nf : -nf].copy(), g[-nf:].copy(), res)
