"""Exact sensitivities of the exponential step (needlegen/simulation/exp_sensitivity.py).

Every derivative is checked against central differences of the exponential step itself (the
discrete scheme), for a fixed, a translating and a rocking base, with parameters of the shaft,
the load and its time t_B (off the step grid), and initial values; the misfit's gradient against
differences of the misfit; t_B on a step time is refused with the reason."""

from __future__ import annotations

import numpy as np
import pytest

import needlegen as ng

ROCKING = ("0", "0.3*sin(2*pi*t)", "0")
WRT = ["E", "rho", "L", "F_B", "t_B", "mu", "g_z", "q0[0]", "qd0[1]"]
COLUMNS = ("Fz", "My", "tip_z", "Fx")


def _case(kind: str) -> ng.Case:
    base = ng.cases.paper_fixed if kind == "fixed" else ng.cases.paper_moving
    case = base(F_B=0.05, t_B=0.0504).with_time(name=kind, t_end=0.15, dt=1e-3, output_dt=1e-3)
    return case.with_time(euler_zyx=ROCKING) if kind == "rocking" else case


def _differences(model, case, name: str, rel: float = 1e-6) -> dict[str, np.ndarray]:
    """Central differences of the exponential step's outputs along one parameter or initial value."""
    if "[" in name:
        key, i = name[: name.index("[")], int(name[name.index("[") + 1 : -1])
        h = 1e-6

        def run(s):
            x = np.zeros(model.nf)
            x[i] = s
            return model.simulate(case, integrator="exponential", **{key: x})

        up, down = run(h), run(-h)
    else:
        v = float(model.parameters(case.params)[model.params.index[name]])
        h = rel * (abs(v) if v else 1.0)
        up = model.simulate(case, params={name: v + h}, integrator="exponential")
        down = model.simulate(case, params={name: v - h}, integrator="exponential")
    return {c: (up.column(c) - down.column(c)) / (2 * h) for c in COLUMNS}


def _check(model, case, wrt, tol):
    res = model.simulate(case, sensitivities=wrt, integrator="exponential")
    assert res.info["method"] == "exponential"
    plain = model.simulate(case, integrator="exponential")
    # the NumPy twin of the compiled loop: the same run to round-off
    np.testing.assert_allclose(res.column("Fz"), plain.column("Fz"), rtol=1e-9, atol=1e-12)
    for name in wrt:
        fd = _differences(model, case, name)
        for c in COLUMNS:
            scale = np.max(np.abs(fd[c]))
            if scale == 0.0:
                assert np.max(np.abs(res.sens[c][name])) < 1e-12, (name, c)
                continue
            err = np.max(np.abs(res.sens[c][name] - fd[c])) / scale
            assert err < tol, (name, c, err)


@pytest.mark.parametrize("kind", ["fixed", "moving", "rocking"])
def test_the_sensitivities_equal_central_differences(model4, kind):
    _check(model4, _case(kind), WRT, 1e-6)


@pytest.mark.slow
def test_the_sensitivities_of_an_element_model_on_a_rocking_base(fem_models):
    _check(fem_models(4), _case("rocking").with_time(t_end=0.08), ["E", "t_B", "rho", "q0[2]"], 1e-5)


def test_t_B_on_a_step_time_is_refused_with_the_reason(model4):
    case = _case("fixed").with_params(t_B=0.05)  # a step time of dt = 1 ms
    with pytest.raises(ng.ParameterError, match="falls on a step time"):
        model4.simulate(case, sensitivities=["t_B"], integrator="exponential")
    with pytest.raises(ng.ParameterError, match="t_B is the time of the step load"):
        model4.simulate(_case("fixed"), sensitivities=["t_B"], integrator="generalised-alpha")


def test_the_misfit_gradient_equals_differences_of_the_misfit(model4):
    case = _case("rocking")
    truth = model4.simulate(case, params={"E": 1.1 * 200e9, "F_B": 0.06}, integrator="exponential")
    measured = {"Fz": truth.column("Fz"), "tip_z": truth.column("tip_z")}
    weights = {"tip_z": 1e4}
    got = model4.misfit_gradient(case, measured, weights=weights, integrator="exponential")
    assert got.result.info["method"] == "exponential"

    def J(**kw):
        return model4.misfit_gradient(case, measured, weights=weights, integrator="exponential", **kw).J

    p0 = model4.parameters(case.params)
    for name in ("E", "F_B", "t_B", "L"):
        v = float(p0[model4.params.index[name]])
        h = 1e-6 * abs(v)
        fd = (J(params={name: v + h}) - J(params={name: v - h})) / (2 * h)
        assert got.gradient[name] == pytest.approx(fd, rel=1e-5), name
    z = np.zeros(model4.nf)
    z[1] = 1e-7
    fd = (J(q0=z) - J(q0=-z)) / 2e-7
    assert got.q0[1] == pytest.approx(fd, rel=1e-5)
    assert got.gradient["nu"] == 0.0  # the Rayleigh-Ritz shaft has no torsion
    on_grid = model4.misfit_gradient(case.with_params(t_B=0.05), measured, integrator="exponential")
    assert np.isnan(on_grid.gradient["t_B"]) and np.isfinite(on_grid.gradient["E"])


def test_a_diverging_run_is_refused_by_the_sensitivities_too(model4):
    case = _case("fixed")
    n = int(round(case.t_end / case.dt))
    U = np.zeros((n + 1, 3))
    U[20:, 1] = np.nan  # a tip input that is not a number from step 20
    with pytest.raises(ng.DivergenceError, match=r"diverged at t = 0\.02 s"):
        model4.simulate(case, inputs=U, integrator="exponential")
    with pytest.raises(ng.DivergenceError, match=r"diverged at t = 0\.02 s"):
        model4.simulate(case, inputs=U, sensitivities=["E"], integrator="exponential")


def test_t_B_outside_the_run_has_a_zero_derivative(model4):
    case = _case("fixed").with_params(t_B=1.0)  # after t_end = 0.15 s (and on the grid)
    res = model4.simulate(case, sensitivities=["t_B", "E"], integrator="exponential")
    assert not np.any(res.sens["Fz"]["t_B"]) and "t_B" in res.info["zero_sensitivities"]


@pytest.mark.slow
def test_the_sensitivities_of_a_model_that_takes_the_remainder_at_every_step(tmp_path):
    """A tip load of time and a tip spring (formula loads): the remainder at every step."""
    load = ng.PointLoad(("0", "0.01*sin(40*t) - k_s*uy", "0"))
    case = ng.Case(
        name="shaken",
        t_end=0.1,
        dt=1e-3,
        output_dt=1e-3,
        params={"F_B": 0.05, "t_B": 0.0504},
        tip_loads=(load,),
        extra_params=(ng.Parameter("k_s", "N/m", 5.0, "tip spring"),),
    )
    model = ng.load_for_case(case, modes=2, root=tmp_path)
    assert model.layout["exp_remainder_every_step"]
    _check(model, case, ["E", "t_B", "k_s", "F_B", "q0[1]"], 1e-6)
