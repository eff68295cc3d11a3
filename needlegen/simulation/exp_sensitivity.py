"""Exact forward sensitivities of the exponential step: the derivative of the discrete scheme itself.

The exponential step (:mod:`needlegen.runtime.exponential`) is, between step points, the exact
flow of z' = A z + B (g_lin(t) + rho_lin(t)), where g_lin is the tabulated forcing held to first
order (with the tip step's jump in place) and rho_lin the remainder's linear interpolant of
Cox and Matthews' scheme. Its derivative with respect to a parameter or an initial value theta
is therefore the same scheme applied to the tangent s = dz/dtheta of the augmented system, with
the exact derivatives of every matrix of the setup:

    s_k = Phi s_{k-1} + dPhi z_{k-1} + dW0 w_{k-1} + dW1 w_k + dc + dJ_k
          (+ the remainder's share: ds_a = G0 dr0 + dG0 r0, then G1 (dr1 - dr0) + dG1 (r1 - r0)),

    dr = (J_ode(b) - A2) s + dqdd/dtheta - dA2 z - dGw w - dgk - H(t - t_B) dgB,

where the derivatives of Phi, G0, G1 (and of the tip step's share of its own step) are Frechet
derivatives of the Van Loan exponential, expm_frechet(E, dE) with dE = [[dA h, dF h, 0], 0, 0]
(Al-Mohy and Higham, SIAM J. Matrix Anal. Appl. 30:1639-1657, 2009; SciPy's ``expm_frechet``).
The derivatives of the model's matrices come from the compiled ``residual_jac_p``: the
equations r = M qdd + C qd + K q - f are linear in (q, qd, qdd), so dM, dC, dK and df act through
r_p(q, qd, qdd) = dM qdd + dC qd + dK q - f_p, and

    dA2 z = -M^-1 (r_p(q, qd, A2 z) - r_p(0, 0, 0)),   dg = -M^-1 r_p(0, 0, g)   (at rest),
    dqdd/dtheta = -M^-1 r_p(q, qd, qdd)                 (at a state, with qdd = M^-1 f).

The outputs' sensitivities use the exact Jacobians of ``exp_out`` (``exp_out_jac``). The tip
step's time t_B, which the generalised-alpha scheme samples at the step times, is placed exactly
by this scheme, so its derivative exists whenever t_B falls strictly between two step times:
d/dt_B of the jump's share G0(tau) gB of its step is -e^{A tau} B gB (tau = t_kj - t_B), and
nothing else depends on t_B.

The tangents are stepped in NumPy alongside a NumPy twin of the compiled loop (the same formulas;
the state agrees with the compiled run to round-off), every direction at once.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import DivergenceError, ParameterError
from ..runtime.divergence import RUNAWAY_LENGTHS, one_line
from ..runtime.exponential import ExpSetup, exponential_setup, one_blas_thread

if TYPE_CHECKING:
    from ..runtime.model import Model
    from .run import Run

__all__ = ["exponential_sensitivities", "t_B_differentiable"]


def t_B_differentiable(su: ExpSetup, steps: int) -> str | None:
    """None when the discrete outputs of a run of ``steps`` steps are differentiable in t_B (its
    derivative is zero when the jump falls before the run or after it), else why not."""
    if not 1 <= su.k_jump <= steps:
        return None
    if not 1e-9 * su.h < su.tau < (1.0 - 1e-9) * su.h:  # on a step time, to the times' rounding
        return (
            f"t_B = {su.t_B:g} s falls on a step time, where the outputs are not differentiable in t_B (its "
            "one-sided derivatives differ); sensitivities with respect to t_B are not offered there: move t_B "
            "off the step grid"
        )
    return None


class _Calls:
    """The compiled functions the tangents need, at fixed p (ctypes buffers reused)."""

    def __init__(self, model: Model, p: np.ndarray, dp: np.ndarray):
        self.fns = {nm: model.new_cfunction(nm) for nm in ("exp_force", "ode_jac", "residual_jac_p", "exp_out_jac")}
        self.out = model.new_cfunction("exp_out")
        for f in (*self.fns.values(), self.out):
            f.set("p", p)
        self.dp, self.p, self.model = dp, p, model
        self.nf = model.nf
        sig = model.meta["functions"]["residual_jac_p"]["outputs"][0]
        self.sparse_r_p = sig["nnz"] != int(np.prod(sig["shape"]))

    def _set(self, f, t, q, qd, b, u, qdd=None):
        f.input("t")[0] = t
        f.set("q", q)
        f.set("qd", qd)
        f.set("b", b)
        f.set("u", u)
        if qdd is not None:
            f.set("qdd", qdd)

    def force(self, t, q, qd, b, u) -> np.ndarray:
        f = self.fns["exp_force"]
        self._set(f, t, q, qd, b, u)
        f()
        return f.output("f").copy()

    def jac_z(self, t, q, qd, b, u) -> np.ndarray:
        """d qdd / d[q, qd] (nf, 2 nf) at b (linear equations: independent of the state)."""
        f = self.fns["ode_jac"]
        self._set(f, t, q, qd, b, u)
        f()
        nf = self.nf
        return np.hstack(
            [f.output("dqdd_dq").reshape(nf, nf, order="F"), f.output("dqdd_dqd").reshape(nf, nf, order="F")]
        )

    def r_p(self, t, q, qd, qdd, b, u) -> np.ndarray:
        """dr/dp dp (nf, K) at a state."""
        if self.sparse_r_p:  # stored sparse (element models): densified by the model
            ev = self.model.evaluate("residual_jac_p", t=t, q=q, qd=qd, qdd=qdd, b=b, p=self.p, u=u)
            return ev["dr_dp"] @ self.dp
        f = self.fns["residual_jac_p"]
        self._set(f, t, q, qd, b, u, qdd)
        f()
        return f.output("dr_dp").reshape(self.nf, -1, order="F") @ self.dp

    def outputs(self, t, q, qd, qdd, b, u):
        """y (9,) and its Jacobians in q, qd, qdd (9, nf each) and dy/dp dp (9, K)."""
        f = self.out
        self._set(f, t, q, qd, b, u, qdd)
        f()
        y = f.output("y").copy()
        j = self.fns["exp_out_jac"]
        self._set(j, t, q, qd, b, u, qdd)
        j()
        ny, nf = y.size, self.nf
        Jq, Jqd, Jqdd = (j.output(nm).reshape(ny, nf, order="F") for nm in ("dy_dq", "dy_dqd", "dy_dqdd"))
        return y, Jq, Jqd, Jqdd, j.output("dy_dp").reshape(ny, -1, order="F") @ self.dp


def _frechet(A: np.ndarray, Bm: np.ndarray, h: float, dA: np.ndarray, dB: np.ndarray):
    """(e^{A h}, dPhi, dG0, dG1) of the Van Loan exponential of (A, B) over h, differentiated along
    (dA, dB) (each (K, ...)): Frechet derivatives of expm, one direction at a time."""
    from scipy.linalg import expm_frechet

    n, m = Bm.shape
    N = n + 2 * m
    E = np.zeros((N, N))
    E[:n, :n] = A * h
    E[:n, n : n + m] = Bm * h
    E[n : n + m, n + m :] = np.eye(m)
    K = len(dA)
    dPhi, dG0, dG1 = np.zeros((K, n, n)), np.zeros((K, n, m)), np.zeros((K, n, m))
    eA = np.eye(n)
    with one_blas_thread():
        for k in range(K):
            dE = np.zeros((N, N))
            dE[:n, :n] = dA[k] * h
            dE[:n, n : n + m] = dB[k] * h
            if not np.any(dE):
                continue
            F, L = expm_frechet(E, dE)
            eA = F[:n, :n]
            dPhi[k], dG0[k], dG1[k] = L[:n, :n], L[:n, n : n + m], L[:n, n + m :]
        if not K or not np.any(dA):
            from scipy.linalg import expm

            eA = expm(A * h)
    return eA, dPhi, dG0, dG1


def exponential_sensitivities(
    model: Model,
    run: Run,
    dq0: np.ndarray,
    dqd0: np.ndarray,
    dp: np.ndarray,
    t_B_column: int | None = None,
    t_B_strict: bool = True,
):
    """States and outputs of the run under the exponential step and their derivatives along K
    directions (seeds dq0, dqd0 (nf, K), dp (npar, K)); ``t_B_column``: the direction that is t_B
    (its share of the jump added; where t_B falls on a step time, a ParameterError, or with
    ``t_B_strict=False`` NaN in that direction). Returns X (rows, 2 nf), Y (rows, 9), DX (rows,
    K, 2 nf), DY (rows, K, 9) at the output samples. A step that gives a value that is not finite,
    or a tip beyond the divergence test's distance, raises the compiled loop's DivergenceError."""
    nf, n = model.nf, 2 * model.nf
    p, h, times, every = run.p, run.dt, run.times, run.every
    K = dp.shape[1]
    Ball = run.traj.kinematics(times)
    U = run.U
    su = exponential_setup(model, p, h, float(times[0]), Ball[0], run.traj.rotates, U[0])
    undefined = None  # the t_B direction where it has no derivative (t_B_strict=False): NaN
    if t_B_column is not None:
        why = t_B_differentiable(su, run.n)
        if why and t_B_strict:
            raise ParameterError(why)
        undefined = t_B_column if why else None
    within_step = 1 <= su.k_jump <= run.n  # the jump's own step is in the run
    m, live, rem, kj = su.m, list(su.live), su.remainder, su.k_jump
    calls = _Calls(model, p, dp)
    Minv = np.linalg.inv(su.Mff)
    A2, g = su.A2, su.F[nf:]
    Gw, gk, gB = g[:, :m], g[:, m], g[:, m + 1]
    # ---- the setup's derivatives (K directions)
    t0, bs = float(times[0]), su.bs
    z0v, u0v = np.zeros(nf), np.zeros(3)
    R00 = calls.r_p(t0, z0v, z0v, z0v, bs, su.us)  # the linear part's derivatives: at its own input
    dA2 = np.zeros((K, nf, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1.0
        dA2[:, :, j] = (-Minv @ (calls.r_p(t0, e[:nf], e[nf:], A2 @ e, bs, su.us) - R00)).T
    bw = np.concatenate([bs, u0v])
    bw[live] = 0.0
    tm, tp = np.nextafter(su.t_B, -np.inf), np.nextafter(su.t_B, np.inf)
    Rk = calls.r_p(tm, z0v, z0v, gk, bw[:24], bw[24:])
    dg = np.zeros((K, nf, m + 2))
    for j, idx in enumerate(live):
        bu = bw.copy()
        bu[idx] = 1.0
        dg[:, :, j] = (-Minv @ (calls.r_p(tm, z0v, z0v, gk + Gw[:, j], bu[:24], bu[24:]) - Rk)).T
    dg[:, :, m] = (-Minv @ Rk).T
    dg[:, :, m + 1] = (-Minv @ (calls.r_p(tp, z0v, z0v, gk + gB, bw[:24], bw[24:]) - Rk)).T
    dA = np.zeros((K, n, n))
    dA[:, nf:] = dA2
    dF = np.zeros((K, n, m + 2))
    dF[:, nf:] = dg
    dG0B = dG1B = None
    if su.G0B is not None and su.G1B is not None:  # with a remainder
        Bv = np.zeros((n, nf))
        Bv[nf:] = np.eye(nf)
        _, dPhi, dG0B, dG1B = _frechet(su.A, Bv, h, dA, np.zeros((K, n, nf)))
        dG0F = dG0B @ g + su.G0B @ dg
        dG1F = dG1B @ g + su.G1B @ dg
    else:
        _, dPhi, dG0F, dG1F = _frechet(su.A, su.F, h, dA, dF)
    if 0.0 < su.tau < h:  # as the setup's within (t_B on a step time to rounding: no t_B direction)
        eAt, _, dW, _ = _frechet(su.A, su.F[:, m + 1 :], su.tau, dA, dF[:, :, m + 1 :])
        dwithin = dW[:, :, 0].copy()
        if t_B_column is not None and within_step:
            dwithin[t_B_column] -= eAt @ su.F[:, m + 1]  # d/dt_B G0(tau) gB = -e^{A tau} B gB
    else:
        dwithin = dG0F[:, :, m + 1] if su.tau >= h else np.zeros((K, n))
    G0F, G1F, Phi = su.G0F, su.G1F, su.Phi
    W0, W1 = G0F[:, :m] - G1F[:, :m], G1F[:, :m]
    dW0, dW1 = dG0F[:, :, :m] - dG1F[:, :, :m], dG1F[:, :, :m]
    c, dc = G0F[:, m], dG0F[:, :, m]
    Js = (c, c + su.within, c + G0F[:, m + 1])
    dJs = (dc, dc + dwithin, dc + dG0F[:, :, m + 1])
    A0, w0, a0 = bs[3:12], bs[15:18], bs[21:24]

    def rotates(b) -> bool:  # as the compiled loop's ng_orientation: not as at the setup
        turning = np.any(b[15:18] != w0) or np.any(b[21:24] != a0) or np.any(np.abs(b[3:12] - A0) > 1e-12)
        return rem == 2 or bool(turning)

    def H(t) -> float:
        return 1.0 if t > su.t_B else (0.0 if t < su.t_B else 0.5)

    def qdd_of(t, z, b, u):
        return Minv @ calls.force(t, z[:nf], z[nf:], b, u)

    def remainder(t, z, S, b, u):
        q, qd = z[:nf], z[nf:]
        qdd = qdd_of(t, z, b, u)
        w = np.concatenate([b, u])[live]
        r = qdd - A2 @ z - (Gw @ w + gk + H(t) * gB)
        dqdd = calls.jac_z(t, q, qd, b, u) @ S - Minv @ calls.r_p(t, q, qd, qdd, b, u)
        dr = dqdd - A2 @ S - np.einsum("kij,j->ik", dA2, z) - (np.einsum("kij,j->ik", dg[:, :, :m], w) + dg[:, :, m].T)
        return r, dr - H(t) * dg[:, :, m + 1].T

    rows = run.n // every + 1
    X, Y = np.empty((rows, n)), np.empty((rows, 9))
    DX, DY = np.empty((rows, K, n)), np.empty((rows, K, 9))

    def output(r, t, z, S, b, u):
        q, qd = z[:nf], z[nf:]
        qdd = qdd_of(t, z, b, u)
        sqdd = calls.jac_z(t, q, qd, b, u) @ S - Minv @ calls.r_p(t, q, qd, qdd, b, u)
        y, Jq, Jqd, Jqdd, Jp = calls.outputs(t, q, qd, qdd, b, u)
        X[r], Y[r], DX[r] = z, y, S.T
        DY[r] = (Jq @ S[:nf] + Jqd @ S[nf:] + Jqdd @ sqdd + Jp).T

    runaway = RUNAWAY_LENGTHS * float(p[model.params.index["L"]])

    def diverged(k: int, before: np.ndarray) -> None:  # the compiled loop's test and message
        raise DivergenceError(
            f"the exponential step diverged at t = {times[k]:.6g} s (step {k}, dt = {h} s): a value is not finite "
            f"or the tip ran beyond {RUNAWAY_LENGTHS:g} free lengths; state before = {one_line(before)}; check the "
            "inputs, parameters and loads (on a base turning fast, reduce dt: the step takes the change of its "
            "rates explicitly)"
        )

    z = np.concatenate([run.q0, run.qd0]).astype(float)
    zprev = z
    S = np.vstack([dq0, dqd0]).astype(float)
    output(0, times[0], z, S, Ball[0], U[0])
    bu = np.hstack([Ball, U])
    with np.errstate(all="ignore"):  # a value that is not finite is the divergence test's, below
        for k in range(1, run.n + 1):
            wl, wj = bu[k - 1, live], bu[k, live]
            i = 0 if k < kj else (1 if k == kj else 2)
            zl = Phi @ z + W0 @ wl + W1 @ wj + Js[i]
            Sl = Phi @ S + np.einsum("kij,j->ik", dPhi, z) + np.einsum("kij,j->ik", dW0, wl)
            Sl += np.einsum("kij,j->ik", dW1, wj) + dJs[i].T
            rot_l, rot_j = rotates(Ball[k - 1]), rotates(Ball[k])
            if rot_l or rot_j:
                assert su.G0B is not None and su.G1B is not None and dG0B is not None and dG1B is not None
                zero = (np.zeros(nf), np.zeros((nf, K)))
                r0, dr0 = remainder(times[k - 1], z, S, Ball[k - 1], U[k - 1]) if rot_l else zero
                a = zl + su.G0B @ r0
                Sa = Sl + su.G0B @ dr0 + np.einsum("kij,j->ik", dG0B, r0)
                r1, dr1 = remainder(times[k], a, Sa, Ball[k], U[k]) if rot_j else zero
                z = a + su.G1B @ (r1 - r0)
                S = Sa + su.G1B @ (dr1 - dr0) + np.einsum("kij,j->ik", dG1B, r1 - r0)
            else:
                z, S = zl, Sl
            if not np.isfinite(np.sum(z)):
                diverged(k, zprev)
            if k % every == 0:
                output(k // every, times[k], z, S, Ball[k], U[k])
                y = Y[k // every]
                if not np.all(np.isfinite(y)) or y[6] ** 2 + y[7] ** 2 + y[8] ** 2 > runaway**2:
                    diverged(k, zprev)
            zprev = z
    if undefined is not None:
        DX[:, undefined] = np.nan
        DY[:, undefined] = np.nan
    return X, Y, DX, DY
