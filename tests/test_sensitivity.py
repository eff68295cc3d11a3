"""Sensitivities: forward against finite differences and CVODES, adjoint against forward, identification,
the model as a CasADi function, bad input."""

import json
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main

REPO = Path(__file__).resolve().parents[1]
F = 0.05
WRT = ("E", "rho", "mu", "kappa", "F_B", "Do", "m_h")
COLS = ("Fz", "My", "tip_z")


def _case():
    """paper-moving shortened: the base moves (so the hub mass matters) and the tip step hits at 1 s.
    Generalised-alpha: this file checks its companion models and adjoint (the exponential step's
    sensitivities are in tests/test_exp_sensitivity.py)."""
    return ng.cases.paper_moving(F_B=F, m_h=2e-3).with_time(t_end=1.3, integrator="generalised-alpha")


def _fd(model, case, name, rel):
    p0 = model.parameters(case.params)[model.params.index[name]]
    h = rel * abs(p0)
    up = model.simulate(case.with_params(**{name: p0 + h}))
    dn = model.simulate(case.with_params(**{name: p0 - h}))
    return {c: (up.column(c) - dn.column(c)) / (2 * h) for c in COLS}


@pytest.mark.slow
def test_forward_sensitivities_equal_central_differences(basis_model):
    m = basis_model
    case = _case()
    res = m.simulate(case, sensitivities=list(WRT))
    plain = m.simulate(case)
    np.testing.assert_allclose(res.F, plain.F, rtol=1e-12, atol=1e-14)  # the same primal trajectory
    for name in WRT:
        # outputs are affine in F_B and m_h (linear elastic equations, hub only in the reaction rows):
        # a large step is exact; the others get a small one (truncation ~ rel^2)
        fd = _fd(m, case, name, 1e-2 if name in ("F_B", "m_h") else 1e-5)
        assert np.abs(fd["Fz"]).max() > 0, name
        for c in COLS:
            scale = np.abs(fd[c]).max()
            if scale == 0:  # e.g. the hub mass has no moment about A when the base only translates
                assert not np.any(res.sens[c][name]), (name, c)
                continue
            err = np.abs(res.sens[c][name] - fd[c]).max() / scale
            assert err < 1e-6, (m.model_id, name, c, err)


@pytest.mark.slow
def test_initial_state_sensitivity_equals_central_differences(models):
    m = models(4)
    case = ng.cases.paper_fixed(F_B=F).with_time(t_end=0.3)
    # coordinates 4 and 5: the first two z-bending modes (the plane of the tip load and of Fz)
    res = m.simulate(case, sensitivities=["q0[4]", "qd0[5]"])
    for name, which, i in (("q0[4]", "q0", 4), ("qd0[5]", "qd0", 5)):
        h = 1e-4
        e = np.zeros(m.nf)
        e[i] = h
        up = m.simulate(case, **{which: e})
        dn = m.simulate(case, **{which: -e})
        fd = (up.F[:, 2] - dn.F[:, 2]) / (2 * h)
        assert np.abs(res.sens["Fz"][name] - fd).max() < 1e-8 * np.abs(fd).max()
        fdq = (up.q[:, i] - dn.q[:, i]) / (2 * h)  # the modes are uncoupled on a fixed base: the same coordinate
        assert np.abs(res.sens[f"q{i}"][name] - fdq).max() < 1e-8 * np.abs(fdq).max()
        assert not np.any(res.sens["Fy"][name])  # the y plane is not excited


@pytest.mark.slow
def test_sensitivities_converge_to_cvodes_as_the_step_shrinks(models):
    """Free vibration from a deflected shape (smooth): d Fz / d(E, kappa) of the discrete scheme
    against CVODES forward sensitivities of the continuous equations (rtol 1e-10)."""
    from needlegen.codegen.functions import build_functions
    from needlegen.runtime import identity_base
    from needlegen.symbolic import derive

    m = models(2)
    params = {"F_B": 0.0}
    p = m.parameters(params)
    q0 = m.static_deflection(p=m.parameters(F_B=F, t_B=0.0), t=1.0)
    fns = build_functions(derive(m.spec)).by_name()
    ode, reaction = fns["ode"], fns["reaction"]
    nf, npar = m.nf, len(p)
    b0 = identity_base()
    grid = [0.05, 0.1, 0.15, 0.2]
    xs, ps = ca.MX.sym("x", 2 * nf), ca.MX.sym("p", npar)
    t = ca.MX.sym("t")
    rhs = ca.vertcat(xs[nf:], ode(t, xs[:nf], xs[nf:], b0, ps, ca.DM.zeros(3)))
    dae = {"x": xs, "p": ps, "t": t, "ode": rhs}
    intg = ca.integrator("I", "cvodes", dae, 0.0, grid, {"abstol": 1e-14, "reltol": 1e-10})
    P = ca.MX.sym("P", npar)
    X = intg(x0=np.concatenate([q0, np.zeros(nf)]), p=P)["xf"]
    fz = []
    for j, tj in enumerate(grid):
        qj, vj = X[:nf, j], X[nf:, j]
        aj = ode(tj, qj, vj, b0, P, ca.DM.zeros(3))
        fz.append(reaction(tj, qj, vj, aj, b0, P, ca.DM.zeros(3))[0][2])
    J = ca.Function("J", [P], [ca.jacobian(ca.vertcat(*fz), P)])(p).full()
    iE, ik = m.params.index["E"], m.params.index["kappa"]
    errs = []
    ref = J[:, [iE, ik]]
    for dt in (2e-4, 1e-4, 5e-5, 2.5e-5):
        case = ng.Case(name="free", t_end=0.2, dt=dt, output_dt=0.05, rho_inf=1.0, params=params)
        res = m.simulate(case, sensitivities=["E", "kappa"], q0=q0, integrator="generalised-alpha")
        d = np.column_stack([res.sens["Fz"]["E"][1:], res.sens["Fz"]["kappa"][1:]])
        errs.append(np.abs(d - ref).max(axis=0) / np.abs(ref).max(axis=0))
    errs = np.array(errs)
    # the discrete phase error of mode 2 (ratio (omega h)^2 / 12 per radian) dominates d/d kappa
    assert np.all(errs[-1] < 1e-2), errs
    assert np.all(errs[:-1] / errs[1:] > 3.0), errs  # second order in dt
    # the exponential step is the exact flow of these equations: its sensitivities are CVODES' at 1 ms
    case = ng.Case(name="free", t_end=0.2, dt=1e-3, output_dt=0.05, params=params)
    res = m.simulate(case, sensitivities=["E", "kappa"], q0=q0, integrator="exponential")
    d = np.column_stack([res.sens["Fz"]["E"][1:], res.sens["Fz"]["kappa"][1:]])
    assert np.all(np.abs(d - ref).max(axis=0) / np.abs(ref).max(axis=0) < 1e-6)


@pytest.mark.slow
def test_adjoint_gradient_equals_the_forward_sensitivity_gradient(basis_model):
    m = basis_model
    case = _case()
    ref = m.simulate(case)
    rng = np.random.default_rng(3)
    measured = {
        "Fz": ref.F[:, 2] * 1.02 + 1e-3 * rng.standard_normal(ref.t.size),
        "tip_z": ref.tip[:, 2] * 0.98,
    }
    weights = {"Fz": 1.0, "tip_z": 1e4}
    # the companion with K = len(WRT) (already generated above) carries the adjoint functions too
    adj = m.sensitivity_model(len(WRT)).misfit_gradient(case, measured, weights=weights)
    J, grad = adj.J, adj.gradient
    with pytest.warns(DeprecationWarning, match="deprecated"):
        J_old, grad_old, extra = adj  # the 0.1 tuple still unpacks
    assert J_old == J and grad_old == grad and extra["q0"] is adj.q0
    res = m.simulate(case, sensitivities=list(WRT))
    J_fwd = 0.5 * sum(weights[c] * float(np.sum((res.column(c) - measured[c]) ** 2)) for c in measured)
    assert abs(J - J_fwd) <= 1e-12 * J_fwd
    for name in WRT:
        g = sum(weights[c] * float((res.column(c) - measured[c]) @ res.sens[c][name]) for c in measured)
        assert abs(grad[name] - g) <= 1e-8 * abs(g), (name, grad[name], g)
    assert set(grad) == set(m.param_names)


@pytest.mark.slow
def test_identification_recovers_E_kappa_mu_within_one_percent(models):
    sys.path.insert(0, str(REPO / "examples"))
    try:
        import identify
    finally:
        sys.path.pop(0)
    m = models(4)
    case = ng.cases.paper_fixed(F_B=F)
    measured = identify.measurement(m, case, noise=0.01, seed=1)
    r = identify.identify(m, case, measured, jac="exact")
    assert r["success"]
    for name, e in r["rel_error"].items():
        assert abs(e) < 0.01, (name, e)


def test_step_as_a_casadi_function_on_symbolic_mx(models):
    m = models(2)
    step = m.casadi_function("step")
    assert step.name_in() == ["x", "t1", "integ", "b1", "p", "u1"] and step.name_out() == ["x1", "y1"]
    rng = np.random.default_rng(0)
    x = rng.normal(size=4 * m.nf) * 1e-3
    b = np.zeros(24)
    b[3:12] = np.eye(3).ravel()
    args = (x, 1.2, [1e-4, 0.9], b, m.parameters(), np.zeros(3))
    x1, y1 = step(*args)
    c = m.cfunction("step")
    for buf, a in zip(c.inputs, args):
        buf[:] = np.asarray(a, float).ravel()
    c()
    np.testing.assert_allclose(np.array(x1).ravel(), c.outputs[0], rtol=1e-12, atol=1e-18)
    # symbolic: differentiable inside a user's expression graph
    X = ca.MX.sym("x", 4 * m.nf)
    J = ca.Function("J", [X], [ca.jacobian(step(X, *args[1:])[1][2], X)])(x)
    assert np.all(np.isfinite(np.array(J))) and np.abs(np.array(J)).max() > 0
    assert m.casadi_function("ode").name_in() == ["t", "q", "qd", "b", "p", "u"]


def test_base_trajectory_ocp_example_meets_its_constraints(models):
    sys.path.insert(0, str(REPO / "examples"))
    try:
        import base_trajectory_ocp as ocp
    finally:
        sys.path.pop(0)
    r = ocp.solve(models(2), n=30, dt=1e-2, target=0.05, f_max=3e-3)
    assert r["status"] == "Solve_Succeeded"
    assert abs(r["final_tip_z"] - 0.05) < 1e-8
    assert np.abs(r["Fz"]).max() <= 3e-3 + 1e-7  # IPOPT's constraint tolerance (1e-8 scaled)


@pytest.mark.slow
def test_bad_sensitivity_requests(models):
    m = models(4)
    case = ng.cases.paper_fixed(F_B=F).with_time(t_end=1.2)
    with pytest.raises(ng.ParameterError, match="unknown parameter 'EE'"):
        m.simulate(case, sensitivities=["EE"])
    with pytest.raises(ng.ParameterError, match="piecewise constant in t_B"):
        m.simulate(case, sensitivities=["t_B"], integrator="generalised-alpha")
    with pytest.raises(ng.ParameterError, match="falls on a step time"):
        m.simulate(case, sensitivities=["t_B"])  # the exponential step, t_B = 1 s on the grid
    with pytest.raises(ng.ParameterError, match="does not depend on 'nu'"):
        m.simulate(case, sensitivities=["nu"])  # Rayleigh-Ritz has no torsion
    with pytest.raises(ng.ParameterError, match="elastic coordinates"):
        m.simulate(case, sensitivities=["q0[99]"])
    with pytest.raises(ng.ParameterError, match="twice"):
        m.simulate(case, sensitivities=["E", "E"])
    res = m.simulate(case, sensitivities=["m_h", "E"])  # a fixed base: the hub mass has no effect
    assert res.info["zero_sensitivities"] == ["m_h"]
    with pytest.raises(ng.ParameterError, match="not an output"):
        m.misfit_gradient(case, {"bogus": np.zeros(1201)})


@pytest.mark.slow
def test_sensitivity_command_writes_csv_and_plot(tmp_path, capsys):
    argv = ["sensitivity", "paper-fixed", "--modes", "4", "--wrt", "E", "kappa", "F_B", "--t-end", "1.5"]
    assert main([*argv, "--out", str(tmp_path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert Path(data["csv"]).exists() and Path(data["png"]).exists()
    head = Path(data["csv"]).read_text().splitlines()[0].split(",")
    assert head[0] == "t" and "d(Fz)/d(E)" in head and "rel(Fz)/rel(kappa)" in head and "d(q0)/d(F_B)" in head
    table = np.loadtxt(data["csv"], delimiter=",", skiprows=1)
    assert table.shape == (1501, len(head))
    assert main(["sensitivity", "paper-fixed", "--wrt", "t_B", "--out", str(tmp_path)]) == 2
    assert "not offered" in capsys.readouterr().err
