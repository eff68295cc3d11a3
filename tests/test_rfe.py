"""The rigid-finite-element shaft (basis "rfe"): beam theory, the elastica and two independent formulations.

Independent references written here: the elastica of the tip-loaded cantilever by shooting on
theta'' = -(P / EI) cos(theta), a planar rigid-segment chain in absolute angles with its mass
matrix assembled from the segments' Jacobians (not the recursive 3D form of needlegen), and a
planar co-rotational beam (tests/corotational.py), a geometrically exact finite-element
formulation of its own.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import needlegen as ng
from needlegen.symbolic import derive

pytestmark = pytest.mark.slow


def _section(m):
    p = dict(zip(m.param_names, m.parameters()))
    s = ng.section(p["Do"], p["Di"])
    return p, p["rho"] * s.A, p["E"] * s.I


def elastica(P: float, EI: float, L: float) -> tuple[float, float]:
    """(x_B, z_B) of the cantilever's tip under a force P along z (fixed direction), by shooting."""

    def rhs(s, y):
        return [np.cos(y[2]), np.sin(y[2]), y[3], -P / EI * np.cos(y[2])]

    def end(k0):
        sol = solve_ivp(rhs, (0, L), [0, 0, 0, k0], rtol=1e-12, atol=1e-14)
        return sol.y[3, -1], sol.y[:, -1]

    k0 = brentq(lambda k: end(k)[0], 0.0, 2 * P * L / EI, xtol=1e-15)
    y = end(k0)[1]
    return float(y[0]), float(y[1])


def test_small_load_static_is_the_midpoint_rule(rfe):
    """The small-load tip deflection is the midpoint rule of P L^3 / (3 EI): 1 - 1/(4 N^2) exactly."""
    for n in (4, 8):
        m = rfe(n)
        _, _, EI = _section(m)
        P, L = 1e-4, 0.2
        tip = m.tip(m.static_deflection(u=(0.0, 0.0, P)))
        assert tip[2] / (P * L**3 / (3 * EI)) == pytest.approx(1 - 1 / (4 * n**2), abs=2e-6)


def test_large_deflection_against_the_elastica(rfe):
    """0.5 N at the tip (a third of the length): tip and base reaction against the elastica, O(1/N^2)."""
    P = 0.5
    errs = []
    for n in (4, 8):
        m = rfe(n)
        _, _, EI = _section(m)
        xB, zB = elastica(P, EI, 0.2)
        p = m.parameters()
        q = m.static_deflection(u=(0.0, 0.0, P))
        tip = m.tip(q)
        zero = np.zeros(m.nf)
        F, M = m.reaction(0.0, q, zero, zero, None, p, (0.0, 0.0, P))
        assert F == pytest.approx([0.0, 0.0, -P], abs=1e-12)
        assert M[1] == pytest.approx(P * (0.2 + tip[0]), rel=1e-12)  # the moment of the foreshortened arm
        errs.append((tip[2] / zB - 1, (0.2 + tip[0]) / xB - 1))
    (ez4, ex4), (ez8, ex8) = errs
    assert abs(ez8) < 5e-3 and abs(ex8) < 5e-3  # the default N = 8 within 0.5 %
    assert 3.0 < ez4 / ez8 < 5.0 and 3.0 < ex4 / ex8 < 5.0  # second order


def test_frequencies_converge_to_euler_bernoulli(rfe, conftest_reference):
    f_eb, f_tors = conftest_reference
    errs = []
    for n in (4, 8):
        from needlegen.runtime.modal import classify_modes

        modes = classify_modes(*_mk(rfe(n)), rfe(n).layout)
        fb = [md.f_hz for md in modes if md.family == "bending-y"][0]
        ft = [md.f_hz for md in modes if md.family == "torsion"][0]
        errs.append((fb / f_eb - 1, ft / f_tors - 1))
    (b4, t4), (b8, t8) = errs
    assert abs(b8) < 1e-2 and 3.0 < b4 / b8 < 5.0
    assert abs(t8) < 1e-2 and 3.0 < t4 / t8 < 5.0


def _mk(m):
    zero = np.zeros(m.nf)
    args = dict(t=0.0, q=zero, qd=zero, qdd=zero)
    M = np.asarray(m.evaluate("residual_jac_qdd", **args)["dr_dqdd"])
    K = np.asarray(m.evaluate("residual_jac_q", **args)["dr_dq"])
    return M, 0.5 * (K + K.T)


@pytest.fixture(scope="module")
def conftest_reference(rfe):
    from tests.conftest import euler_bernoulli_hz

    m = rfe(4)
    p = dict(zip(m.param_names, m.parameters()))
    G = p["E"] / (2 * (1 + p["nu"]))
    return float(euler_bernoulli_hz(p, 1)[0]), float(np.sqrt(G / p["rho"]) / (4 * p["L"]))


def test_compiled_against_sympy_and_jacobians(rfe):
    """Residual, reaction, tip and energies of the compiled chain against its SymPy intermediates
    evaluated directly; the compiled Jacobians against central differences."""
    m = rfe(4)
    d = derive(m.spec)
    rng = np.random.default_rng(3)
    nf = m.nf
    q, qd, qdd = rng.normal(0, 0.1, nf), rng.normal(0, 1.0, nf), rng.normal(0, 10.0, nf)
    ang = rng.normal(0, 0.5, 3)
    A = _rot(ang)
    b = np.concatenate(
        [[0.01, -0.02, 0.03], A.ravel(), [0.1, 0.2, -0.1], [0.5, -1.0, 2.0], [1.0, -2.0, 3.0], [3.0, 1.0, -2.0]]
    )
    p = m.parameters({"g_z": -9.81, "m_h": 0.01, "Jh_x": 1e-6, "Jh_t": 2e-6})
    u = np.array([0.1, -0.2, 0.3])
    s = d.s
    sub = {s.t: 1.5}
    sub.update({sym: float(v) for sym, v in zip(s.q, q)})
    sub.update({sym: float(v) for sym, v in zip(s.qd, qd)})
    sub.update({sym: float(v) for sym, v in zip(s.qdd, qdd)})
    sub.update({sym: float(v) for sym, v in zip(s.b, b)})
    sub.update({sym: float(v) for sym, v in zip(s.pvec, p)})
    sub.update({sym: float(v) for sym, v in zip(s.u, u)})
    af = A.T @ b[18:21]
    sub.update({sym: float(v) for sym, v in zip(d.af, af)})
    from needlegen.symbolic.chain import Definitions

    defs = Definitions()
    defs.items = d.definitions
    vals = defs.values(sub)

    def ev(e):
        return np.array([float(sp.sympify(x).xreplace(vals)) for x in e])

    lhs, Q, K = ev(d.inertia), ev(d.Q), np.array(d.K.xreplace(vals), dtype=float)
    mu, kappa = p[m.param_names.index("mu")], p[m.param_names.index("kappa")]
    # M_ff qd by the rows' linearity in qdd
    sub0 = {**sub, **{sym: float(v) for sym, v in zip(s.qdd, qd)}}
    lhs_qd = ev_with(d, sub0)
    sub00 = {**sub, **dict.fromkeys(s.qdd, 0.0)}
    lhs_0 = ev_with(d, sub00)
    r_ref = lhs[6:] - Q[6:] + mu * (lhs_qd - lhs_0)[6:] + K @ (q + kappa * qd)
    r = m.residual(1.5, q, qd, qdd, b, p, u)
    assert np.allclose(r, r_ref, rtol=1e-10, atol=1e-12 * np.max(np.abs(r_ref)))
    F, Mo = m.reaction(1.5, q, qd, qdd, b, p, u)
    lam = lhs[:6] - Q[:6]
    assert np.allclose(np.concatenate([F, Mo]), np.concatenate([A @ lam[:3], A @ lam[3:]]), rtol=1e-10, atol=1e-14)
    assert np.allclose(m.tip(q, b, p), A @ ev(d.tip_f), rtol=1e-12, atol=1e-15)
    T, V = m.evaluate("energy", q=q, qd=qd, b=b, p=p).values()
    assert np.asarray(T).item() == pytest.approx(float(ev([d.T])[0]), rel=1e-11)
    assert np.asarray(V).item() == pytest.approx(float(ev([d.V])[0]), rel=1e-11)

    # Jacobians against central differences
    def res(qq, vv, aa):
        return m.residual(1.5, qq, vv, aa, b, p, u)

    for name, i, h in (("residual_jac_q", 0, 1e-6), ("residual_jac_qd", 1, 1e-5), ("residual_jac_qdd", 2, 1e-3)):
        J = np.asarray(m.evaluate(name, t=1.5, q=q, qd=qd, qdd=qdd, b=b, p=p, u=u)[list(_outs(name))[0]])
        fd = np.zeros_like(J)
        for j in range(nf):
            e = np.zeros(nf)
            e[j] = h
            xs_p = [q, qd, qdd]
            xs_m = [q, qd, qdd]
            xs_p = [x + e if k == i else x for k, x in enumerate(xs_p)]
            xs_m = [x - e if k == i else x for k, x in enumerate(xs_m)]
            fd[:, j] = (res(*xs_p) - res(*xs_m)) / (2 * h)
        assert np.max(np.abs(J - fd)) <= 1e-6 * np.max(np.abs(J)), name


def _outs(name):
    return {"residual_jac_q": ("dr_dq",), "residual_jac_qd": ("dr_dqd",), "residual_jac_qdd": ("dr_dqdd",)}[name]


def ev_with(d, sub):
    from needlegen.symbolic.chain import Definitions

    defs = Definitions()
    defs.items = d.definitions
    vals = defs.values(sub)
    return np.array([float(sp.sympify(x).xreplace(vals)) for x in d.inertia])


def _rot(a):
    cx, sx, cy, sy, cz, sz = np.cos(a[0]), np.sin(a[0]), np.cos(a[1]), np.sin(a[1]), np.cos(a[2]), np.sin(a[2])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def test_power_balance_moving_turning_base(rfe):
    """Undamped, with a hub, a base moving and turning about three axes: the work of the reaction is
    the change of T + V, to the integrator's second order."""
    from tests.test_base_motion import power_mismatch

    coarse, fine = power_mismatch(rfe(4))
    assert fine < 2e-3 and coarse / fine > 3.0


def planar_chain_fz(m, n: int, t_end: float) -> tuple[np.ndarray, np.ndarray]:
    """Fz(t) of the paper's fixed-base tip step on a planar chain of the same layout, in absolute
    angles phi_k (Lagrange; M from the segments' Jacobians), from t_B, by DOP853."""
    p = dict(zip(m.param_names, m.parameters()))
    L, P, mu, kappa = p["L"], p["F_B"], p["mu"], p["kappa"]
    s = ng.section(p["Do"], p["Di"])
    rhoA, EI = p["rho"] * s.A, p["E"] * s.I
    D = L / n
    le = np.array([D] * (n - 1) + [D / 2])
    mk = rhoA * le
    Jt = mk * le**2 / 12
    T = np.tril(np.ones((n, n)))  # phi = T theta (relative joint angles theta)
    K = np.eye(n) * EI / D

    def jac(
        phi, k, frac
    ):  # d c / d phi (2, n) of the point at fraction frac of segment k, and its velocity-square term
        J = np.zeros((2, n))
        for j in range(k + 1):
            lj = le[j] * (frac if j == k else 1.0)
            J[:, j] = lj * np.array([-np.sin(phi[j]), np.cos(phi[j])])
        return J

    def qv(phi, phid, k, frac):
        out = np.zeros(2)
        for j in range(k + 1):
            lj = le[j] * (frac if j == k else 1.0)
            out += -lj * np.array([np.cos(phi[j]), np.sin(phi[j])]) * phid[j] ** 2
        return out

    def parts(th, thd):
        phi, phid = T @ th, T @ thd
        M = np.diag(Jt).astype(float)
        h = np.zeros(n)
        for k in range(n):
            J = jac(phi, k, 0.5)
            M += mk[k] * J.T @ J
            h += mk[k] * J.T @ qv(phi, phid, k, 0.5)
        Jtip = jac(phi, n - 1, 1.0)
        Mth = T.T @ M @ T
        Q = T.T @ Jtip.T @ np.array([0.0, P]) - T.T @ h
        return Mth, Q

    def rhs(t, y):
        th, thd = y[:n], y[n:]
        Mth, Q = parts(th, thd)
        thdd = np.linalg.solve(Mth, Q - (mu * Mth + kappa * K) @ thd - K @ th)
        return np.concatenate([thd, thdd])

    ts = np.linspace(0.0, t_end, int(round(t_end / 1e-3)) + 1)
    sol = solve_ivp(rhs, (0.0, t_end), np.zeros(2 * n), method="DOP853", rtol=1e-10, atol=1e-13, t_eval=ts)
    fz = []
    for i in range(ts.size):
        th, thd = sol.y[:n, i], sol.y[n:, i]
        thdd = rhs(ts[i], sol.y[:, i])[n:]
        phi, phid, phidd = T @ th, T @ thd, T @ thdd
        acc = sum(mk[k] * (jac(phi, k, 0.5) @ phidd + qv(phi, phid, k, 0.5)) for k in range(n))
        fz.append(acc[1] - P)  # the force the base applies: sum m a - F_tip (body 0 at rest)
    return ts, np.array(fz)


def test_dynamic_paper_case_against_an_independent_planar_chain(rfe):
    """paper-fixed at 0.5 N (a third of the length) on rfe-e04: Fz against the planar chain in absolute
    angles, and the compiled step converging to it as dt^2."""
    m = rfe(4)
    ts, fz_ref = planar_chain_fz(m, 4, 0.3)
    errs = []
    for dt in (2e-4, 1e-4):
        case = ng.Case(name="step", t_end=1.3, dt=dt, output_dt=1e-3, rho_inf=1.0)
        res = m.simulate(case, integrator="generalised-alpha")
        sel = res.t >= 1.0 - 1e-12
        fz = res.F[sel, 2]
        # the reference starts at t_B (t = 0 there); the tip step's half value at t_B itself is skipped
        errs.append(np.max(np.abs(fz[1:] - fz_ref[1:])) / np.max(np.abs(fz_ref)))
    assert errs[1] < 1e-2
    assert errs[0] / errs[1] > 3.0


def _beam(m, n: int):
    from tests.corotational import CorotationalBeam

    p = dict(zip(m.param_names, m.parameters()))
    s = ng.section(p["Do"], p["Di"])
    return CorotationalBeam(n, p["L"], p["E"] * s.A, p["E"] * s.I, p["rho"] * s.A, p["rho"] * s.I), p


def _paper_case_on_the_beam(m, name: str, t_end: float, dt: float, n: int = 32, t_B: float | None = None):
    """(t, tip z, Fz) of the paper case ``name`` on the co-rotational beam of ``n`` elements, from t = 0
    (the load step at ``t_B``, default the model's)."""
    beam, p = _beam(m, n)
    tB, P = (p["t_B"] if t_B is None else t_B), p["F_B"]
    w = 2 * np.pi * 2.0  # paper-moving: z_f = 0.2 sin(2 pi 2 t) m

    def tip(t):  # the paper's step H(t - t_B) (1/2 at t_B)
        return P if t > tB + 1e-12 else (P / 2 if abs(t - tB) <= 1e-12 else 0.0)

    def base(t):
        return -0.2 * w**2 * np.sin(w * t) if name == "paper-moving" else 0.0

    t, _, z, F = beam.simulate(t_end, dt, tip, base, mu=p["mu"], kappa=p["kappa"], rho_inf=0.9, m_hub=p["m_h"])
    return t, z, F


def _loaded_hz(t: np.ndarray, z: np.ndarray) -> float:
    """The mean frequency [Hz] of z(t) about its mean, from its upward zero crossings."""
    zz = z - z.mean()
    i = np.where((zz[:-1] < 0) & (zz[1:] >= 0))[0]
    tc = t[i] - zz[i] * (t[i + 1] - t[i]) / (zz[i + 1] - zz[i])
    return (len(tc) - 1) / (tc[-1] - tc[0])


@pytest.mark.parametrize("name", ["paper-fixed", "paper-moving"])
def test_paper_cases_against_a_corotational_beam(rfe, name):
    """The seed paper's cases at 0.5 N (fixed base, and the base moving 0.2 sin(4 pi t) m along z):
    tip z(t) and the reaction Fz(t) up to 40 ms after the load step (one loaded period; from t = 0 for
    the moving base) against a planar co-rotational Euler-Bernoulli beam of 48 elements
    (tests/corotational.py, an independent geometrically exact formulation), both by
    generalised-alpha at dt = 5e-5 s. The load step comes at t_B = 0.01 s on the fixed base (the
    paper's 1 s only adds rest before it) and at 0.2 s on the moving one (near the crest of the base's
    acceleration, as at 1 s; the run is five times shorter). Second order in N (ratios above 3); the
    tip within 1 % at N = 16; Fz, whose ripple is the higher modes', within 2.5 % at N = 16, and the
    Richardson extrapolant of N = 8 and 16 within 1 % of the beam: both formulations converge to the
    same motion."""
    import dataclasses

    from needlegen.simulation.cases import load_case

    dt = 5e-5
    t_B = 0.01 if name == "paper-fixed" else 0.2
    t_end = t_B + 0.04
    base = load_case(name)
    case = dataclasses.replace(base, t_end=t_end, dt=dt, output_dt=dt, params={**base.params, "t_B": t_B})
    tc, zc, Fc = _paper_case_on_the_beam(rfe(8), name, t_end, dt, n=48, t_B=t_B)
    t0 = t_B if name == "paper-fixed" else 0.0
    errs, runs = [], []
    for n in (4, 8, 16):
        res = rfe(n).simulate(case)
        sel = (res.t >= t0 - 1e-12) & (res.t > 0)
        sel[np.argmin(np.abs(res.t - t_B))] = False  # the step's half value at t_B itself
        t = res.t[sel]
        Fr, zr = np.interp(t, tc, Fc), np.interp(t, tc, zc)
        runs.append((res.tip[sel, 2], res.F[sel, 2]))
        errs.append(
            (np.abs(res.tip[sel, 2] - zr).max() / np.abs(zr).max(), np.abs(res.F[sel, 2] - Fr).max() / np.abs(Fr).max())
        )
    errs_a = np.array(errs)
    assert (errs_a[:-1] / errs_a[1:] > 3.0).all(), errs  # second order in N, tip and Fz
    assert errs_a[2, 0] < 1e-2 and errs_a[2, 1] < 2.5e-2, errs
    F_ex = (4 * runs[2][1] - runs[1][1]) / 3
    assert np.abs(F_ex - Fr).max() / np.abs(Fr).max() < 1e-2


def test_loaded_oscillation_frequency_against_a_corotational_beam(rfe):
    """The frequency of the free oscillation after the paper's load step (0.3 s, from the tip's zero
    crossings about its mean) on rfe against the co-rotational beam of 32 elements at dt = 1e-4 s
    (28.07 Hz, as the linearised elastica): within 0.5 % at N = 8 (0.4 %), second order."""
    import dataclasses

    from needlegen.simulation.cases import load_case

    dt = 1e-4
    tc, zc, _ = _paper_case_on_the_beam(rfe(8), "paper-fixed", 1.3, dt)
    sel = tc >= 1.05
    f_ref = _loaded_hz(tc[sel], zc[sel])
    errs = []
    for n in (4, 8):
        res = rfe(n).simulate(dataclasses.replace(load_case("paper-fixed"), t_end=1.3, dt=dt))
        sel = res.t >= 1.05
        errs.append(_loaded_hz(res.t[sel], res.tip[sel, 2]) / f_ref - 1)
    assert abs(errs[1]) < 5e-3, errs
    assert 3.0 < errs[0] / errs[1] < 5.0, errs


def linearised_elastica_hz(P: float, rhoA: float, EI: float, L: float, f_lo: float, f_hi: float) -> float:
    """The first in-plane frequency [Hz] of small vibrations about the elastica under a dead tip load P.

    The inextensible Kirchhoff rod without rotary inertia, n' = rho A r_tt, EI theta'' + r' x n = 0,
    linearised about the static state (theta_0, n_0 = (0, P)): with perturbations (rho, nu, phi)
    e^{i w t}, nu' = -rho A w^2 rho, rho' = phi (-sin theta_0, cos theta_0),
    EI phi'' = -(cos theta_0 nu_z - sin theta_0 nu_x - P sin theta_0 phi); rho = phi = 0 at the clamp,
    nu = phi' = 0 at the tip. The three free starts (nu_x, nu_z, phi') at the clamp give a 3 x 3
    determinant in w, whose first root is found by bracketing."""
    if P > 0:
        k0 = brentq(
            lambda k: solve_ivp(lambda s, y: [y[1], -P / EI * np.cos(y[0])], (0, L), [0, k], rtol=1e-12, atol=1e-14).y[
                1, -1
            ],
            0.0,
            2 * P * L / EI,
            xtol=1e-15,
        )
    else:
        k0 = 0.0

    def det(w):
        def rhs(s, y):
            th, k = y[0], y[1]
            out = [k, -P / EI * np.cos(th)]
            for c in range(3):
                rx, rz, nx, nz, ph, dph = y[2 + 6 * c : 8 + 6 * c]
                out += [
                    -ph * np.sin(th),
                    ph * np.cos(th),
                    -rhoA * w**2 * rx,
                    -rhoA * w**2 * rz,
                    dph,
                    -(np.cos(th) * nz - np.sin(th) * nx - np.sin(th) * P * ph) / EI,
                ]
            return out

        y0 = [0.0, k0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1]
        yL = solve_ivp(rhs, (0, L), y0, rtol=1e-11, atol=1e-14).y[:, -1]
        return np.linalg.det(np.array([[yL[4 + 6 * c], yL[5 + 6 * c], yL[7 + 6 * c]] for c in range(3)]))

    ws = np.linspace(2 * np.pi * f_lo, 2 * np.pi * f_hi, 31)
    ds = [det(w) for w in ws]
    i = next(i for i in range(30) if np.sign(ds[i]) != np.sign(ds[i + 1]))
    return brentq(det, ws[i], ws[i + 1], xtol=1e-12) / (2 * np.pi)


def test_loaded_frequency_against_the_linearised_elastica(rfe):
    """The oscillation frequency of the needle loaded by the paper's 0.5 N (the in-plane tangent mode
    about its equilibrium) against small vibrations about the elastica: second order, within 1 % at N = 8;
    0 N gives Euler-Bernoulli's 26.16 Hz, 0.5 N raises it to 28.07 Hz."""
    from needlegen.simulation.cases import load_case

    case = load_case("paper-fixed")
    _, rhoA, EI = _section(rfe(4))
    f0 = linearised_elastica_hz(0.0, rhoA, EI, 0.2, 20.0, 35.0)
    f_ref = linearised_elastica_hz(0.5, rhoA, EI, 0.2, 20.0, 35.0)
    assert f0 == pytest.approx(3.5160152 / (2 * np.pi) * np.sqrt(EI / (rhoA * 0.2**4)), rel=1e-7)
    errs = []
    for n in (4, 8):
        m = rfe(n)
        modes = ng.tangent_modes(m, ng.equilibrium(m, case))
        f_in = next(md.f_hz for md in modes if md.family == "bending-z")  # the load's plane
        errs.append(f_in / f_ref - 1)
    assert abs(errs[1]) < 1e-2
    assert 3.0 < errs[0] / errs[1] < 5.0


def test_composite_body_mass_matrix_is_the_rows_derivative(rfe):
    """M_ff by composite bodies (the step's iteration matrix) against the derivative of the
    recursion's rows in qdd, at a bent, moving state."""
    m = rfe(4)
    rng = np.random.default_rng(7)
    q = rng.normal(0, 0.3, m.nf)
    Mcb = m.elastic_matrices(q=q)[0]
    Mad = np.asarray(m.evaluate("residual_jac_qdd", q=q, qd=rng.normal(0, 1, m.nf))["dr_dqdd"])
    assert np.max(np.abs(Mcb - Mad)) <= 1e-12 * np.max(np.abs(Mad))
    assert np.max(np.abs(Mcb - Mcb.T)) == 0.0


def test_kane_spin_up_tracks_the_stiffened_modal_model():
    """Kane's spin-up (a 10 m beam spun up to 6 rad/s in 15 s): the geometrically exact chain follows
    the independent consistent first-order reference of the stiffening tests within a few per cent."""
    from tests.test_stiffening import _kane, _kane_reference

    m = ng.load(basis="rfe", elements=8)
    t, tip = _kane(m)
    ref = _kane_reference(t)
    peak = np.max(np.abs(ref))
    assert np.max(np.abs(tip[:, 1] - ref)) < 3e-2 * peak
    assert np.max(np.abs(tip[:, 1])) == pytest.approx(peak, rel=3e-2)


def test_sensitivities_of_the_chain_against_finite_differences(rfe):
    """Forward sensitivities of Fz and tip_z to E and F_B on paper-fixed at 0.5 N (rfe-e02: its
    sensitivity companion compiles fastest) against central differences of whole simulations."""
    m = rfe(2)
    case = ng.Case(name="step", t_end=1.1, dt=1e-3, output_dt=1e-3)
    res = m.simulate(case, sensitivities=["E", "F_B"])
    for name, h in (("E", 1e-5 * 193e9), ("F_B", 1e-5)):
        p0 = dict(zip(m.param_names, m.parameters()))
        up = m.simulate(ng.Case(name="s", t_end=1.1, dt=1e-3, output_dt=1e-3, params={name: p0[name] + h}))
        dn = m.simulate(ng.Case(name="s", t_end=1.1, dt=1e-3, output_dt=1e-3, params={name: p0[name] - h}))
        for col, k in (("Fz", 2), ("tip_z", 2)):
            fd = ((up.F if col == "Fz" else up.tip)[:, k] - (dn.F if col == "Fz" else dn.tip)[:, k]) / (2 * h)
            ex = res.sens[col][name]
            err = np.max(np.abs(ex - fd)) / np.max(np.abs(fd))
            # the sensitivities are those of the converged step; the simulations' simplified Newton
            # leaves a relative residual up to 1e-8 (CHAIN_TOL) at the load step
            assert err <= 5e-5, (col, name)


def test_static_far_beyond_the_paper_load_finds_the_stable_branch(rfe):
    """5 N at the tip (ten times the paper's): the limited Newton updates of the static solve reach the
    stable equilibrium, against the elastica (a plain first update would turn the joints by radians)."""
    from needlegen.simulation.cases import load_case

    m = rfe(8)
    _, _, EI = _section(m)
    xB, zB = elastica(5.0, EI, 0.2)
    eq = ng.equilibrium(m, load_case("paper-fixed"), params={"F_B": 5.0})
    assert eq.tip[2] / zB - 1 == pytest.approx(0.0, abs=1e-2)
    assert (0.2 + eq.tip[0]) / xB - 1 == pytest.approx(0.0, abs=1e-2)


def test_the_step_refreshes_its_newton_matrix_where_three_updates_are_not_enough(rfe):
    """paper-fixed at 0.5 N and dt = 1 ms on rfe-e04: three fixed simplified-Newton updates leave a
    relative residual above 1e-8 after the load step; the default step (three, then a refreshed
    matrix and five more where needed) keeps every step at or below 1e-8 and matches eight fixed
    updates."""
    from needlegen.codegen.functions import CHAIN_TOL
    from needlegen.shafts import make_shaft

    case = ng.Case(name="step", t_end=1.5, dt=1e-3, output_dt=1e-3)
    runs = {}
    for iters in (0, 3, 8):
        spec = ng.ModelSpec(shaft=make_shaft("rfe", elements=4), newton_iterations=iters)
        runs[iters] = (rfe(4) if iters == 0 else ng.load(spec)).simulate(case)
    assert runs[3].info["max_residual"] > 10 * CHAIN_TOL
    assert runs[0].info["max_residual"] <= CHAIN_TOL
    assert np.abs(runs[0].F - runs[8].F).max() < 1e-6 * np.abs(runs[8].F).max()


def test_a_large_chain_steps_with_generated_factorisation_loops():
    """N = 9 (27 coordinates, above CHAIN_UNROLLED): the step and the ODE factor with CasADi's loops;
    at 0.5 N every step converges to 1e-8 and the ODE's accelerations zero the residual (to rounding)."""
    from needlegen.codegen.functions import CHAIN_TOL, CHAIN_UNROLLED
    from needlegen.runtime.model import identity_base

    m = ng.load(basis="rfe", elements=9)
    assert m.nf > CHAIN_UNROLLED
    res = m.simulate(ng.Case(name="step", t_end=1.3, dt=1e-3, output_dt=1e-3))
    assert res.info["max_residual"] <= CHAIN_TOL and np.isfinite(res.F).all()
    p, b = m.parameters(), identity_base()
    rng = np.random.default_rng(3)
    q, qd = 0.05 * rng.standard_normal(m.nf), 0.5 * rng.standard_normal(m.nf)
    qdd = m._call("ode", 0.2, q, qd, b, p, np.zeros(3))[0].ravel()
    r = m._call("residual", 0.2, q, qd, qdd, b, p, np.zeros(3))[0].ravel()
    r0 = m._call("residual", 0.2, q, qd, np.zeros(m.nf), b, p, np.zeros(3))[0].ravel()
    assert np.abs(r).max() < 1e-9 * np.abs(r0).max()  # 9e-12 measured: rounding times the mass's condition


def test_an_unconverged_step_says_so_and_names_the_fix(models_root):
    """One simplified-Newton update is not enough at the paper's load step: the run stops with one
    line naming the residual and newton_iterations."""
    from needlegen.shafts import make_shaft
    from needlegen.simulation.cases import load_case

    m = ng.load(ng.ModelSpec(shaft=make_shaft("rfe", elements=2), newton_iterations=1))
    with pytest.raises(ng.DivergenceError, match="raise newton_iterations"):
        m.simulate(load_case("paper-fixed"), dt=1e-3)


def test_loaded_modes_of_a_bent_shaft_pair_with_their_own_unloaded_modes(rfe, tmp_path):
    """modes --case on the bent shaft couples torsion with bending: each loaded mode is set beside the
    nearest unloaded mode of its families, not the first of a merged list."""
    import json
    import subprocess
    import sys

    rfe(4)
    out = subprocess.run(
        [sys.executable, "-m", "needlegen.cli", "modes", "--case", "examples/axial_load.toml"]
        + ["--basis", "rfe", "--elements", "4", "--json"],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert out.returncode == 0, out.stderr
    rows = json.loads(out.stdout)["modes"]
    for r in rows:
        assert 0.2 < r["f_hz"] / r["f_unloaded_hz"] < 5.0, r
