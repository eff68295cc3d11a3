"""Compiled C functions against direct evaluation of the SymPy derivation; Jacobians against FD."""

import numpy as np
import pytest
import sympy as sp

from needlegen.symbolic import derive

from .conftest import quat_to_A


def _random_point(m, rng, t=None):
    nf = m.nf
    # typical sizes per coordinate: element axial displacements are tiny next to the deflections
    # (EA / (E I / L^2) ~ 1e6), slopes ~ 10 deflection / L
    scale = np.ones(nf) if m.basis == "ritz" else np.tile([1e-3, 1.0, 1.0, 1.0, 5.0, 5.0], nf // 6)
    e = rng.normal(size=4)
    e /= np.linalg.norm(e)
    A = quat_to_A(e)
    pd = m.params.defaults()
    vals = {k: v * (1 + 0.2 * rng.uniform(-1, 1)) for k, v in pd.items()}
    vals.update(
        {"g_x": rng.normal() * 3, "g_y": rng.normal() * 3, "g_z": -9.81, "m_h": 2e-3, "Jh_x": 1e-7, "Jh_t": 3e-7}
    )
    p = m.parameters(vals)
    return {
        "t": float(rng.uniform(0, 2) if t is None else t),
        "q": rng.normal(size=nf) * 1e-2 * scale,
        "qd": rng.normal(size=nf) * 0.3 * scale,
        "qdd": rng.normal(size=nf) * 20 * scale,
        "e": e,
        "A": A,
        "R": rng.normal(size=3) * 0.1,
        "Rd": rng.normal(size=3),
        "w": rng.normal(size=3) * 2,
        "Rdd": rng.normal(size=3) * 10,
        "al": rng.normal(size=3) * 20,
        "u": rng.normal(size=3) * 0.1,
        "p": p,
    }


def _b(x):
    return np.concatenate([x["R"], x["A"].ravel(), x["Rd"], x["w"], x["Rdd"], x["al"]])


def _subs(d, x):
    s = d.s
    out = {s.t: x["t"]}
    for name in ("q", "qd", "qdd", "R", "Rd", "w", "Rdd", "al", "u"):
        out.update({sym: float(v) for sym, v in zip(getattr(s, name), x[name])})
    out.update({s.A[i, j]: float(x["A"][i, j]) for i in range(3) for j in range(3)})
    out.update({sym: float(v) for sym, v in zip(s.pvec, x["p"])})
    return out


def _ev(expr, sub) -> np.ndarray:
    M = sp.Matrix(expr) if not isinstance(expr, sp.Expr) else sp.Matrix([expr])
    return np.array(M.xreplace(sub).evalf(30), dtype=float)


def _close(a, b, rtol=1e-10):
    a, b = np.asarray(a, float).ravel(), np.asarray(b, float).ravel()
    scale = max(np.max(np.abs(b)), 1e-300)
    assert np.max(np.abs(a - b)) <= rtol * scale, np.max(np.abs(a - b)) / scale


def _model(models, fem_models, basis, n):
    if basis.endswith("-stiff"):  # geometric stiffening (the committed ritz-n04-stiff, fem-e04-stiff)
        import needlegen as ng

        return ng.load(basis=basis.split("-")[0], stiffening=True, **{_SIZE[basis.split("-")[0]]: n})
    return models(n) if basis == "ritz" else fem_models(n)


_SIZE = {"ritz": "modes", "fem": "elements"}


@pytest.mark.parametrize(
    "basis, n",
    [
        ("ritz", 1),
        ("ritz", 4),
        ("ritz-stiff", 4),
        pytest.param("fem", 4, marks=pytest.mark.slow),
        pytest.param("fem-stiff", 4, marks=pytest.mark.slow),
    ],
)
def test_compiled_equals_sympy_at_random_states(models, fem_models, basis, n):
    m = _model(models, fem_models, basis, n)
    d = derive(m.spec)
    rng = np.random.default_rng(n)
    for t in (0.5, 1.0, 1.7):  # before, at and after the step
        x = _random_point(m, rng, t=t)
        sub = _subs(d, x)
        b = _b(x)
        args = (x["t"], x["q"], x["qd"], x["qdd"], b, x["p"], x["u"])
        _close(m.residual(*args), _ev(d.elastic_residual(), sub))
        F, M = m.reaction(*args)
        Fs, Ms = d.reaction()
        _close(F, _ev(Fs, sub))
        _close(M, _ev(Ms, sub))
        Fr, Mr = d.reaction_from_rows()  # the invariant form of the wrench equals the rows of M zdd + h - Q
        _close(F, _ev(Fr, sub))
        _close(M, _ev(Mr, sub))
        _close(m.tip(x["q"], b, x["p"]), _ev(d.tip_F(), sub))
        T, V = m.energy(x["q"], x["qd"], b, x["p"])
        _close([T], _ev(d.T, sub))
        _close([V], _ev(d.V, sub))
        Mf = _ev(d.M, sub)
        _close(m.evaluate("mass_f", q=x["q"], p=x["p"])["M"], Mf)
        # full system: velocity coordinates [Rd_F, omega_f, qd]; M = T M_f T^T, T = diag(A, I, I)
        qfull = np.concatenate([x["R"], x["e"], x["q"]])
        vfull = np.concatenate([x["Rd"], x["w"], x["qd"]])
        Tm = np.eye(6 + m.nf)
        Tm[:3, :3] = x["A"]
        _close(m.mass_matrix(qfull, x["p"]), Tm @ Mf @ Tm.T)
        sub0 = {**sub, **{sym: 0.0 for sym in (*d.s.Rdd, *d.s.al)}}
        Q, h = _ev(d.Q, sub0).ravel(), _ev(d.h, sub0).ravel()
        K, C = _ev(d.K, sub).reshape(m.nf, m.nf), _ev(d.C, sub).reshape(m.nf, m.nf)
        f = Tm @ (Q - h)
        f[6:] -= C @ x["qd"] + K @ x["q"]
        _close(m.force(x["t"], qfull, vfull, x["p"], x["u"]), f)


@pytest.mark.parametrize(
    "basis, n",
    [
        ("ritz", 1),
        ("ritz", 4),
        ("ritz", 12),
        ("fem", 4),
        ("ritz-stiff", 4),
        ("fem-stiff", 4),
        pytest.param("fem", 16, marks=pytest.mark.slow),
    ],
)
def test_mass_matrix_is_symmetric_positive_definite(models, fem_models, basis, n):
    m = _model(models, fem_models, basis, n)
    rng = np.random.default_rng(0)
    # the stiffened mass matrix holds the foreshortening to second order (M[R, q] = -e1 (m_0 q)^T
    # without its fourth-order partner), positive definite for the small slopes the theory is for:
    # the random states are scaled to slopes of a few per cent there
    small = 0.1 if basis.endswith("-stiff") else 1.0
    for _ in range(5):
        x = _random_point(m, rng)
        M = m.mass_matrix(np.concatenate([x["R"], x["e"], small * x["q"]]), x["p"])
        assert np.max(np.abs(M - M.T)) <= 1e-14 * np.max(np.abs(M))
        assert np.linalg.eigvalsh(M).min() > 0


def _fd(f, x0, h):
    cols = []
    for i in range(x0.size):
        e = np.zeros_like(x0)
        e[i] = h[i]
        cols.append((np.asarray(f(x0 + e)).ravel(order="F") - np.asarray(f(x0 - e)).ravel(order="F")) / (2 * h[i]))
    return np.column_stack(cols)


def _param_steps(m, p):
    """Central-difference steps: relative 1e-5 in general; large for the parameters every function is
    affine in (loads, gravity, hub inertia, damping), where central differences are exact but for
    round-off and a small step would only amplify the round-off of the large elastic forces."""
    typical = {"g_x": 1.0, "g_y": 1.0, "g_z": 1.0, "m_h": 1e-3, "Jh_x": 1e-7, "Jh_t": 1e-7, "Di": 1e-4}
    affine = {"g_x", "g_y", "g_z", "F_B", "m_h", "Jh_x", "Jh_t", "mu", "kappa"}
    return np.array(
        [
            (0.1 if nm in affine else 1e-5) * (abs(v) if v != 0 else typical.get(nm, 1.0))
            for nm, v in zip(m.param_names, p)
        ]
    )


def _check_jac(J, Jfd, rtol=1e-6):
    J = np.asarray(J).reshape(Jfd.shape, order="F") if np.asarray(J).size == Jfd.size else J
    scale = np.max(np.abs(Jfd), axis=0, keepdims=True)
    scale = np.maximum(scale, 1e-12 * np.max(np.abs(Jfd)) + 1e-300)
    err = np.abs(J - Jfd) / scale
    assert np.max(err) < rtol, np.max(err)


@pytest.mark.parametrize("basis, n", [("ritz", 2), ("ritz", 4), ("fem", 4), ("ritz-stiff", 4), ("fem-stiff", 4)])
def test_generated_jacobians_equal_central_finite_differences(models, fem_models, basis, n):
    m = _model(models, fem_models, basis, n)
    rng = np.random.default_rng(10 + n)
    x = _random_point(m, rng, t=1.5)
    b = _b(x)
    t, q, qd, qdd, p, u = x["t"], x["q"], x["qd"], x["qdd"], x["p"], x["u"]
    call = m._call
    # the elastic residual and the ODE are affine in q, qd and qdd for the standard loads: central
    # differences are exact but for round-off, so the steps are large (round-off of the stiff
    # element forces divided by a small step would dominate); a curvature would show as a mismatch
    hq, hv, ha = np.full(m.nf, 1e-3), np.full(m.nf, 1.0), np.full(m.nf, 100.0)
    hp = _param_steps(m, p)
    _check_jac(
        call("residual_jac_q", t, q, qd, qdd, b, p, u)[0], _fd(lambda z: m.residual(t, z, qd, qdd, b, p, u), q, hq)
    )
    _check_jac(
        call("residual_jac_qd", t, q, qd, qdd, b, p, u)[0], _fd(lambda z: m.residual(t, q, z, qdd, b, p, u), qd, hv)
    )
    _check_jac(
        call("residual_jac_qdd", t, q, qd, qdd, b, p, u)[0], _fd(lambda z: m.residual(t, q, qd, z, b, p, u), qdd, ha)
    )
    _check_jac(
        call("residual_jac_p", t, q, qd, qdd, b, p, u)[0], _fd(lambda z: m.residual(t, q, qd, qdd, b, z, u), p, hp)
    )
    jq, jv = call("ode_jac", t, q, qd, b, p, u)
    _check_jac(jq, _fd(lambda z: m.acceleration(t, z, qd, b, p, u), q, hq))
    _check_jac(jv, _fd(lambda z: m.acceleration(t, q, z, b, p, u), qd, hv))
    qf = np.concatenate([x["R"], x["e"], q])
    vf = np.concatenate([x["Rd"], x["w"], qd])
    hqf = np.full(qf.size, 1e-6)
    hvf = np.full(vf.size, 1e-3)  # f is quadratic in v: central differences are exact but for round-off
    _check_jac(call("mass_jac_q", qf, p)[0], _fd(lambda z: m.mass_matrix(z, p), qf, hqf))
    _check_jac(call("mass_jac_p", qf, p)[0], _fd(lambda z: m.mass_matrix(qf, z), p, hp))
    _check_jac(call("force_jac_q", t, qf, vf, p, u)[0], _fd(lambda z: m.force(t, z, vf, p, u), qf, hqf))
    _check_jac(call("force_jac_v", t, qf, vf, p, u)[0], _fd(lambda z: m.force(t, qf, z, p, u), vf, hvf))
    _check_jac(call("force_jac_p", t, qf, vf, p, u)[0], _fd(lambda z: m.force(t, qf, vf, z, u), p, hp))
